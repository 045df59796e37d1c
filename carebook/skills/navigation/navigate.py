"""The navigate skill: door-aware global planning + DWA in the simulated home (seed 001 §4.1).

:class:`Navigator` wraps one :class:`carebook.home.Home`.  Its cost map is the home's
top-down occupancy grid inflated by the robot's footprint
(:func:`~.home_geometry.home_costmap`).  A navigation

1. chooses the parking pose for the task (:mod:`~.parking`) — next to the person, in
   front of a table or shelf, or at the charging station — trying candidates closest
   first until one has a path;
2. backs straight off a surface the robot docked at, when it stands in the inflated
   zone (:mod:`~.backing_out`), then plans on the static map with the door-aware
   planner (:mod:`~.door_planner`: D* Lite while the doorways are as built, the door
   graph while one is blocked; no path: ``goal_unreachable``);
3. every ``control_period`` of *simulated* time runs one DWA update towards a local goal
   a little way along the path, and every ``replan_period`` (5 Hz, §4.1.2) folds the
   laser scan into the cost map and repairs the plan from the robot's cell; an
   empty ``V_safe`` stops the robot and forces a replan, and a path that stays cut (a
   person in the only doorway, or standing on the goal: detail ``goal occupied``) for
   ``blocked_patience`` ends in ``blocked``; a path cut by a door leaf the laser sees
   closed in its gap ends at once in ``door_shut``, naming the door (a closed door on
   the way that leaves another way open is driven around, and listed in
   ``NavigationOutcome.doors_shut``); every replan is kept in the outcome's
   ``replan_log`` and told to the listeners of :meth:`Navigator.listen`
   (:mod:`~.replan_log`: the episode log's ``nav_replan`` and ``nav_drive`` events);
4. turns in place to the parking heading and checks, against the simulation's ground
   truth, that the robot really stands where it meant to (``localisation_error``: the
   seed's four failures from a wrong parking orientation).

Localisation error is injectable (:class:`LocalisationError`): the robot then believes
it stands ``lateral`` metres beside and ``rotational`` radians off its true pose — drawn
once per navigation from the seed's ±5 cm / ±2°.  The two-step strategies of §4.1.1
(grasp, release) are :meth:`Navigator.approach_for_grasp` and
:meth:`Navigator.approach_for_release`.  Every rate, tolerance and gain is a field of
:class:`~.options.NavigationOptions` (in :mod:`~.options`, re-exported here).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
from scipy import ndimage

from carebook.home.layout import OUTSIDE
from carebook.skills.navigation import dwa
from carebook.skills.navigation.backing_out import BackOut, back_out
from carebook.skills.navigation.costmap import disc_points
from carebook.skills.navigation.door_graph import DoorGraph
from carebook.skills.navigation.door_planner import DoorAwarePlanner
from carebook.skills.navigation.grid_graph import GridGraph
from carebook.skills.navigation.home_geometry import (
    door_gap_cells,
    door_lines,
    doors_seen_shut,
    home_costmap,
    robot_footprint,
)
from carebook.skills.navigation.options import LocalisationError, NavigationOptions
from carebook.skills.navigation.parking import (
    ParkingResult,
    ParkingTarget,
    ParkingTask,
    largest_clear_spot,
    select_parking,
    select_person_parking,
)
from carebook.skills.navigation.people_tracks import PeopleTracks
from carebook.skills.navigation.replan_log import Listener, Replan, ReplanRecorder
from carebook.skills.navigation.targets import surface_reach, surface_target

if TYPE_CHECKING:
    from carebook.home import Home

__all__ = ["LocalisationError", "NavigationOptions", "NavigationOutcome", "Navigator"]


@dataclass(frozen=True)
class NavigationOutcome:
    """What a navigation did; ``reason`` is ``succeeded``, ``blocked``, ``door_shut``,
    ``goal_unreachable`` or ``localisation_error``."""

    reason: str
    goal: np.ndarray  # (3,) parking pose aimed at [m, m, rad]
    final_pose: np.ndarray  # (3,) true pose at the end
    believed_pose: np.ndarray  # (3,) where the robot thinks it is
    duration: float  # [s] simulated
    travelled: float  # [m]
    replans: int
    stops: int  # StopAndReplan events (V_safe empty)
    trajectory: np.ndarray  # (n, 3) true poses, one per control period
    path: np.ndarray  # (m, 2) the last global path [m]
    detail: str = ""
    parking: ParkingResult | None = None
    door_graph_plans: int = 0  # replans answered by the door graph (a doorway was blocked)
    doors_shut: tuple[str, ...] = ()  # doors the laser saw shut on the way (names)
    replan_log: tuple[Replan, ...] = ()  # every replan of the drive (:mod:`~.replan_log`)
    backed_out: float = 0.0  # [m] straight drive off a surface first (:mod:`~.backing_out`)
    hard_stops: int = 0  # control periods in which something was inside the stop margin
    back_offs: int = 0  # times the robot got nowhere and backed off (``stuck_time``)

    @property
    def succeeded(self) -> bool:
        return self.reason == "succeeded"


class Navigator:
    """The navigate skill on one home (see the module docstring).

    Parameters
    ----------
    home
        A :class:`carebook.home.Home`; the navigator drives ``home.robot`` and advances
        ``home``'s clock.
    options
        Rates, tolerances, sub-options and the injected localisation error.
    """

    def __init__(self, home: Home, options: NavigationOptions | None = None) -> None:
        self.home = home
        self.options = options or NavigationOptions()
        self.costmap = home_costmap(home, self.options.costmap)
        self.graph = GridGraph(self.costmap.cost, self.costmap.resolution)
        #: The doorways' gates and exact gate-to-gate costs, shared by every navigation.
        self.doors = DoorGraph(self.graph, door_lines(self.costmap, home.layout.doors.values()))
        free = np.isfinite(self.costmap.cost)
        _, self._nearest_free = ndimage.distance_transform_edt(~free, return_indices=True)
        self._static_points = self.costmap.obstacle_points(sensed=False)
        self._gaps = door_gap_cells(self.costmap, home.layout)
        self._seen_shut: set[str] = set()
        #: people around the robot, tracked over the last scans (their predicted motion)
        self.people = PeopleTracks(self._static_points)
        self._count = 0  # navigations so far (indexes the localisation error draws)
        self._bias = (0.0, 0.0)
        self._listeners: list[Listener] = []
        self._recorder = ReplanRecorder([])
        self._backed_out = BackOut("clear")

    def listen(self, callback: Listener) -> Callable[[], None]:
        """Call ``callback(event, data)`` for the replans of every drive (``nav_replan``,
        ``nav_drive``: :mod:`~.replan_log`); returns an unsubscribe function."""
        self._listeners.append(callback)
        return lambda: self._listeners.remove(callback)

    # -- targets -------------------------------------------------------------------------

    def go_to_person(self) -> NavigationOutcome:
        """Park outside the person's personal space, in front of them, facing them.

        When nothing in front of them fits (a corner, facing a wall), the fallbacks of
        :func:`~.parking.select_person_parking` are tried; ``outcome.parking.strategy``
        says which was used, and after ``ask_to_turn`` the robot asks the person to
        turn towards it (``person.turn_towards``).
        """
        person = self.home.person
        x, y = (float(v) for v in person.position[:2])
        target = ParkingTarget(x, y, float(person.yaw), ParkingTask.PERSON,
                               self.options.parking.facing_sector,
                               radius=self.options.person_extent)
        outcome = self.approach(target)
        if outcome.succeeded and outcome.parking.strategy == "ask_to_turn":
            rx, ry, _ = self.home.robot.base_pose()
            self.home.robot.say("Could you turn towards me, please?", self.home.clock.now)
            person.turn_towards((rx, ry))
        return outcome

    def go_to_furniture(self, name: str, task: ParkingTask = ParkingTask.SURFACE,
                        look_for: str | list[str] | None = None) -> NavigationOutcome:
        """Park in front of a table, shelf or counter with what must be seen in range.

        The ring is measured to the farthest of ``look_for`` (default: the small
        objects the semantic map puts on it), so every one is within the detector's
        1.5 m (§4.1.1); on an empty surface, to its near edge.
        """
        return self.approach(surface_target(self.home, name, task, look_for,
                                            self.options.surface_margin))

    def go_to_charging_station(self) -> NavigationOutcome:
        """Drive to the charging station pose of the layout."""
        x, y, yaw = self.home.layout.charging_station
        return self.navigate_to((x, y, yaw))

    def approach_for_grasp(self, surface: str, obj: str) -> list[NavigationOutcome]:
        """Two-step grasp parking (§4.1.1): in front of the surface, then within reach
        of the object once it is seen (its simulated position stands in for detection)."""
        return self._two_step(surface, ParkingTask.GRASP,
                              lambda: self.home.object_position(obj)[:2])

    def approach_for_release(self, surface: str) -> list[NavigationOutcome]:
        """Two-step release parking (§4.1.1): in front of the surface, then within reach
        of the centre of its largest clear part."""
        def clear_spot() -> np.ndarray:
            outline = np.array(self.home.layout.furniture[surface].footprint())
            names = self.home.semantic_map.objects_on(surface)
            objects = np.array([self.home.object_position(n)[:2] for n in names]).reshape(-1, 2)
            return largest_clear_spot(outline, objects)

        return self._two_step(surface, ParkingTask.RELEASE, clear_spot)

    def _two_step(self, surface: str, task: ParkingTask,
                  spot: Callable[[], np.ndarray]) -> list[NavigationOutcome]:
        """Park in front of ``surface``; once there, park for ``task`` within reach of the
        point ``spot()`` looked up then, with the accuracy grasping needs."""
        first = self.go_to_furniture(surface, ParkingTask.SURFACE)
        if not first.succeeded:
            return [first]
        x, y = (float(v) for v in spot())
        o = self.options
        reach = surface_reach(self.home, surface, x, y, o.surface_margin)
        target = ParkingTarget(x, y, 0.0, task, math.pi, radius=reach)
        return [first, self.approach(target, accuracy=(o.grasp_accuracy, o.grasp_yaw_accuracy))]

    def approach(self, target: ParkingTarget,
                 accuracy: tuple[float, float] | None = None) -> NavigationOutcome:
        """Select the parking pose for ``target`` and drive there; when the way to a
        candidate is unreachable or stays cut, try the next closest one."""
        self.forget_sightings()  # parking is judged on the map, not on old scans
        result = self.parking_for(target)
        tried = result.ranked[: self.options.candidates_tried]
        if not tried:
            return self._outcome("goal_unreachable", np.r_[target.x, target.y, target.theta],
                                 detail="no parking pose fits", parking=result)
        outcome = None
        for pose in tried:  # closest first; the next one if no path leads there
            outcome = self.navigate_to(pose.pose, accuracy=accuracy)
            if outcome.reason not in {"goal_unreachable", "blocked"}:  # door_shut: no way
                break
        return replace(outcome, parking=result)

    def parking_for(self, target: ParkingTarget,
                    person_xy: tuple[float, float] | None = None) -> ParkingResult:
        """The parking poses for ``target`` among the static map and the person (at
        ``person_xy``, default where the person is: the pose P_h is tracked, §3.3);
        with the person fallbacks for a :attr:`ParkingTask.PERSON` target."""
        xy = self.home.person.position if person_xy is None else person_xy
        person = disc_points(np.asarray(xy, dtype=float), self.options.person_outline)
        obstacles = np.vstack([self._static_points, person])
        robot_xy = np.array(self.home.robot.base_pose()[:2])
        select = select_person_parking if target.task is ParkingTask.PERSON else select_parking
        return select(target, robot_xy, obstacles, self.options.parking,
                      is_free=self._parkable, footprint_radius=self.home.robot.footprint_radius)

    # -- driving -------------------------------------------------------------------------

    def navigate_to(self, goal: tuple[float, float, float] | np.ndarray,
                    accuracy: tuple[float, float] | None = None) -> NavigationOutcome:
        """Drive to ``goal = (x, y, yaw)`` with global replanning and DWA in between."""
        o, home = self.options, self.home
        goal = np.asarray(goal, dtype=float)
        accuracy = accuracy or (o.parking_accuracy, o.parking_yaw_accuracy)
        self._bias = (o.localisation_error.draw(self._count)
                      if o.localisation_error else (0.0, 0.0))
        self._count += 1
        self.forget_sightings()
        self.people.reset()
        self._hard_stops = self._back_offs = 0
        if not self.costmap.is_free(goal[:2]):
            return self._outcome("goal_unreachable", goal, detail="goal is in an obstacle")
        started, origin = home.clock.now, np.array(home.robot.base_pose())
        self._backed_out = back_out(self, o.back_out)  # docked at a surface: off it first
        planner = DoorAwarePlanner(self.graph, self.doors, self._start_cell(),
                                   self.costmap.cell_id(goal[:2]))
        path = planner.plan()
        self._door_plans, self._seen_shut = 0, set()
        if path is None:
            return self._outcome("goal_unreachable", goal, detail="no path in the static map")
        self._recorder = ReplanRecorder(self._listeners)
        self._record(planner, path, "start", 0)
        t0, travelled, replans, stops = started, self._backed_out.distance, 1, 0
        cut_since: float | None = None
        waypoints = self.costmap.cell_centre(path.cells)
        trajectory = [origin, np.array(home.robot.base_pose())][not self._backed_out.moved:]
        velocity, next_replan = (0.0, 0.0), t0 + o.replan_period
        polygon = robot_footprint(home.robot, o.arm_ring)
        mark, back_off_until = (t0, trajectory[0]), -math.inf  # last progress; backing off
        while True:
            now = home.clock.now
            if now - t0 > o.timeout:
                return self._end("blocked", goal, t0, travelled, replans, stops, trajectory,
                                 waypoints, accuracy, "timeout")
            believed = self.believed_pose()
            scan = home.robot.laser_scan(now)
            hits = self.close_range_points(scan, believed)
            movers = self.people.step(now, scan, tuple(believed)) if o.predict_people else None
            # (half a control period of slack: the clock rounds its time, so ``now``
            # may land an ulp short of ``next_replan`` and stretch a period to three)
            due = now >= next_replan - o.control_period / 2
            if due or (velocity == (0.0, 0.0) and stops):
                next_replan = now + o.replan_period
                replans += 1
                changed = self._sense(planner, believed, scan)
                planner.move_to(self._start_cell())
                path = planner.plan()
                self._door_plans += planner.answered_by == "door_graph"
                self._record(planner, path, "periodic" if due else "stopped", changed)
                shut = self.shut_doors() if planner.answered_by == "door_graph" else []
                self._seen_shut.update(shut)
                if path is None and shut:
                    return self._end("door_shut", goal, t0, travelled, replans, stops,
                                     trajectory, waypoints, accuracy,
                                     "the way is shut by door " + ", ".join(map(repr, shut)))
                if path is None:
                    cut_since = now if cut_since is None else cut_since
                    if now - cut_since > o.blocked_patience:
                        cut = "path cut" if self.costmap.is_free(goal[:2]) else "goal occupied"
                        return self._end("blocked", goal, t0, travelled, replans, stops,
                                         trajectory, waypoints, accuracy, cut)
                else:
                    cut_since, waypoints = None, self.costmap.cell_centre(path.cells)
            remaining = float(np.hypot(*(goal[:2] - believed[:2])))
            if remaining < o.approach_distance:
                break
            if cut_since is not None:  # waiting for the way to reopen is no dead end
                mark = (now, trajectory[-1])
            mark, stuck = self._progress(mark, trajectory[-1], now)
            if stuck:
                back_off_until = now + o.back_off_time
                self._back_offs += 1
            backing_off = now < back_off_until
            if (cut_since is not None and not backing_off
                    and self._free_run(waypoints, believed) < o.queue_distance):
                command = None  # cut close ahead: wait (drive on to queue behind a far cut)
            else:
                limit = max(o.min_speed_limit, min(o.dwa.max_speed, o.slow_down * remaining))
                step = dwa.evaluate(believed, velocity, self._local_goal(waypoints, believed),
                                    hits, polygon,
                                    replace(o.dwa, max_speed=limit, period=o.control_period),
                                    movers=movers, escape=backing_off,
                                    path=self._path_ahead(waypoints, believed))
                command = step.command
                self._hard_stops += step.hard_stop
            if command is None:
                stops += cut_since is None
                home.robot.stop()
                velocity = (0.0, 0.0)
            else:
                home.robot.drive(*command)
                velocity = command
            before = np.array(home.robot.base_pose())
            self._advance(o.control_period)
            trajectory.append(np.array(home.robot.base_pose()))
            travelled += float(np.hypot(*(trajectory[-1][:2] - before[:2])))
        travelled += self._final_approach(goal[:2], polygon)
        self._turn_to(goal[2])
        trajectory.append(np.array(home.robot.base_pose()))
        return self._end("succeeded", goal, t0, travelled, replans, stops, trajectory,
                         waypoints, accuracy)

    def shut_doors(self) -> list[str]:
        """Doors the laser sees shut now (:func:`~.home_geometry.doors_seen_shut`)."""
        return doors_seen_shut(self.costmap, self._gaps, self.home.layout,
                               self.home.person.position[:2], self.options.door_seen_shut,
                               self.options.person_outline)
    def close_range_points(self, scan: object, believed: np.ndarray) -> np.ndarray:
        """The laser's returns and the proximity ring's (what lies inside the laser's
        minimum range, :mod:`carebook.home.proximity`) as world points."""
        points = scan.points(tuple(believed))
        if not self.options.close_range_sensing:
            return points
        ring = self.home.robot.proximity_scan(scan.time)
        return np.vstack([points, ring.points(tuple(believed))])

    def _progress(self, mark: tuple[float, np.ndarray], pose: np.ndarray, now: float
                  ) -> tuple[tuple[float, np.ndarray], bool]:
        """The last pose that counted as progress, and whether the robot has now got
        nowhere (moved and turned too little) for ``stuck_time``."""
        o = self.options
        since, then = mark
        turned = abs(math.remainder(float(pose[2] - then[2]), 2 * math.pi))
        if float(np.hypot(*(pose[:2] - then[:2]))) > o.stuck_distance or turned > o.stuck_turn:
            return (now, pose), False
        if now - since > o.stuck_time:
            return (now, pose), True
        return mark, False

    def _free_run(self, waypoints: np.ndarray, believed: np.ndarray) -> float:
        """How far [m] the last path runs from the robot before a lethal cell."""
        nearest = int(np.argmin(np.hypot(*(waypoints - believed[:2]).T)))
        ahead = waypoints[nearest:]
        row, col = self.costmap.world_to_cell(ahead)
        blocked = ~np.isfinite(self.costmap.cost[row, col])
        steps = np.r_[0.0, np.cumsum(np.hypot(*np.diff(ahead, axis=0).T))]
        return float(steps[np.argmax(blocked)]) if blocked.any() else math.inf

    def _parkable(self, xy: np.ndarray) -> bool:
        """A parking position: free in the cost map and indoors (the grid's margin
        beyond the outer walls is free space too, but no place to park)."""
        return self.costmap.is_free(xy) and self.home.layout.room_at(*xy) != OUTSIDE

    def forget_sightings(self) -> None:
        """Drop what the laser marked in earlier navigations (cost map and graph)."""
        self.graph.set_costs(*self.costmap.clear_sensed())  # (the door graph listens)

    def believed_pose(self) -> np.ndarray:
        """The robot's own pose estimate: the true pose shifted by the localisation error."""
        x, y, yaw = self.home.robot.base_pose()
        lateral, rotational = self._bias
        return np.array([x - lateral * math.sin(yaw), y + lateral * math.cos(yaw),
                         _wrap(yaw + rotational)])

    def _sense(self, planner: DoorAwarePlanner, believed: np.ndarray, scan: object) -> int:
        """Fold a laser scan into the cost map and hand the changed cells to the planner;
        return how many directed edges changed."""
        angles = scan.angles + believed[2]
        ends = believed[:2] + scan.ranges[:, None] * np.c_[np.cos(angles), np.sin(angles)]
        cells, costs = self.costmap.update_from_scan(believed[:2], ends, scan.hits >= 0)
        return planner.update_costs(cells, costs)

    def _record(self, planner: DoorAwarePlanner, path: object, cause: str,
                changed: int) -> None:
        """Log one replan of the current drive (:mod:`~.replan_log`)."""
        cost = None if path is None else self.graph.metres(path.cost)
        self._recorder.record(self.home.clock.now, cause, changed, planner.expanded, cost,
                              planner.answered_by)

    def _start_cell(self) -> int:
        """The robot's cell, or the nearest free one if it stands in an inflated zone."""
        row, col = self.costmap.world_to_cell(self.believed_pose()[:2])
        rows, cols = self.costmap.shape
        row, col = int(np.clip(row, 0, rows - 1)), int(np.clip(col, 0, cols - 1))
        if not np.isfinite(self.costmap.cost[row, col]):  # e.g. next to the person
            w = self.options.start_search
            r0, c0 = max(row - w, 0), max(col - w, 0)
            window = np.isfinite(self.costmap.cost[r0 : row + w + 1, c0 : col + w + 1])
            if window.any():
                free_r, free_c = np.nonzero(window)
                k = int(np.argmin((free_r + r0 - row) ** 2 + (free_c + c0 - col) ** 2))
                return int(free_r[k] + r0) * cols + int(free_c[k] + c0)
            row, col = self._nearest_free[0][row, col], self._nearest_free[1][row, col]
        return int(row) * cols + int(col)

    def _path_ahead(self, waypoints: np.ndarray, believed: np.ndarray) -> np.ndarray:
        """The global path's points from the one nearest the robot to twice the local
        goal's distance ahead (the DWA's path term)."""
        nearest = int(np.argmin(np.hypot(*(waypoints - believed[:2]).T)))
        cells = int(2 * self.options.lookahead / self.costmap.options.resolution) + 1
        return waypoints[max(0, nearest - 2): nearest + cells]

    def _local_goal(self, waypoints: np.ndarray, believed: np.ndarray) -> np.ndarray:
        """The path point ``lookahead`` metres past the one nearest the robot — or, round
        a corner, the farthest one before it in straight sight: the segment from the
        robot to it crosses no lethal cell of the cost map, so heading for it does not
        cut the corner onto a doorframe or a box (the nearest point ahead otherwise)."""
        nearest = int(np.argmin(np.hypot(*(waypoints - believed[:2]).T)))
        steps = np.r_[0.0, np.cumsum(np.hypot(*np.diff(waypoints[nearest:], axis=0).T))]
        ahead = int(np.searchsorted(steps, self.options.lookahead))
        last = min(nearest + ahead, len(waypoints) - 1)
        fractions = np.linspace(0.0, 1.0, 16)[:, None]
        for k in range(last, nearest, -1):
            line = believed[:2] + fractions * (waypoints[k] - believed[:2])
            row, col = self.costmap.world_to_cell(line[1:])
            if np.isfinite(self.costmap.cost[row, col]).all():
                return waypoints[k]
        return waypoints[min(nearest + 1, len(waypoints) - 1)]

    def _final_approach(self, xy: np.ndarray, polygon: np.ndarray) -> float:
        """Turn towards the last few centimetres and drive them straight (a differential
        drive cannot converge on a point with DWA arcs alone); returns the distance."""
        o, travelled = self.options, 0.0
        for _ in range(o.approach_tries):
            believed = self.believed_pose()
            gap = xy - believed[:2]
            remaining = float(np.hypot(*gap))
            if remaining < o.goal_tolerance:
                break
            bearing = math.atan2(gap[1], gap[0])
            error = _wrap(bearing - believed[2])
            if abs(error) > o.approach_turn:
                if remaining < o.spin_skip * o.goal_tolerance:
                    break  # not worth a spin for a few millimetres
                self._turn_to(bearing)
                continue
            hits = self.close_range_points(self.home.robot.laser_scan(self.home.clock.now),
                                           believed)
            local = dwa.to_robot_frame(believed, hits)
            speed = min(o.dwa.max_speed, remaining * math.cos(error) / o.control_period)
            ttc = dwa.time_to_collision(polygon, local, np.array([speed]), np.zeros(1))[0]
            if ttc * speed < remaining:
                break  # something stands in the last few centimetres
            before = np.array(self.home.robot.base_pose())
            self.home.robot.drive(speed, 0.0)
            self._advance(o.control_period)
            self.home.robot.stop()
            travelled += float(np.hypot(*(np.array(self.home.robot.base_pose())[:2] - before[:2])))
        return travelled

    def _turn_to(self, yaw: float) -> None:
        o = self.options
        full_turn = int(2 * math.pi / (o.dwa.max_yaw_rate * o.control_period))
        for _ in range(full_turn + o.turn_extra_periods):
            error = _wrap(yaw - self.believed_pose()[2])
            if abs(error) < o.heading_tolerance:
                break
            rate = float(np.clip(o.turn_gain * error, -o.dwa.max_yaw_rate, o.dwa.max_yaw_rate))
            if abs(rate) < o.min_turn_rate:
                rate = math.copysign(o.min_turn_rate, error)
            most = abs(error) / o.control_period  # do not overshoot in one period
            rate = float(np.clip(rate, -most, most))
            self.home.robot.drive(0.0, rate)
            self._advance(o.control_period)
        self.home.robot.stop()

    def _advance(self, seconds: float) -> None:
        dt = self.home.options.dt
        for _ in range(max(1, round(seconds / dt))):
            self.home.step(dt)

    def _end(self, reason: str, goal: np.ndarray, t0: float, travelled: float, replans: int,
             stops: int, trajectory: list, waypoints: np.ndarray,
             accuracy: tuple[float, float], detail: str = "") -> NavigationOutcome:
        self.home.robot.stop()
        true = np.array(self.home.robot.base_pose())
        if reason == "succeeded":
            off = float(np.hypot(*(true[:2] - goal[:2])))
            turn = abs(_wrap(true[2] - goal[2]))
            if off > accuracy[0] or turn > accuracy[1]:
                reason = "localisation_error"
                detail = f"parked {off * 100:.1f} cm and {math.degrees(turn):.1f}° off"
        duration = self.home.clock.now - t0
        self._recorder.finish(self.home.clock.now, reason, goal, duration)
        return NavigationOutcome(reason, goal, true, self.believed_pose(), duration,
                                 travelled, replans, stops, np.array(trajectory), waypoints,
                                 detail, door_graph_plans=self._door_plans,
                                 doors_shut=tuple(sorted(self._seen_shut)),
                                 replan_log=tuple(self._recorder.replans),
                                 backed_out=self._backed_out.distance,
                                 hard_stops=self._hard_stops, back_offs=self._back_offs)

    def _outcome(self, reason: str, goal: np.ndarray, detail: str = "",
                 parking: ParkingResult | None = None) -> NavigationOutcome:
        pose = np.array(self.home.robot.base_pose())
        return NavigationOutcome(reason, np.asarray(goal, dtype=float), pose,
                                 self.believed_pose(), 0.0, 0.0, 0, 0, pose[None, :],
                                 np.zeros((0, 2)), detail, parking)


def _wrap(angle: float) -> float:
    """``angle`` [rad] wrapped into ``[-π, π]``."""
    return math.remainder(angle, math.tau)
