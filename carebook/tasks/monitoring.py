"""Task: monitor the medication intake (seed 001 §3.2–3.3, §5 "monitor the progress of
the medication adherence activity").

``monitor_intake(home, ...)`` parks the robot where its camera sees the supporting
surface with the pill box and the cup and the place where the person stands to take the
medication, then runs the perception loop (:class:`~carebook.skills.perception.
IntakeWatcher`) until every action/object triplet of the intake has been seen
(``medication_taken``), or the person has walked off after starting, or the time is
up (``medication_not_taken``).  The outcome's reason names what was seen and what is
missing; its detail holds the figures for the episode log.  A watch that saw no intake
is *inconclusive* (``detail["conclusive"]`` false) when the tracked person came to the
table's objects while the robot was still driving to watch: the intake may have been
over before the watch began (:class:`UnwatchedVisits`).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from carebook.skills.navigation.navigate import Navigator
from carebook.skills.perception.camera import camera_pose, clear_view, look_at, robot_camera
from carebook.skills.perception.watch import IntakeWatcher, WatchOptions, WatchReport
from carebook.tasks.contract import Outcome

if TYPE_CHECKING:
    from carebook.home import Home

TAKEN, NOT_TAKEN = "medication_taken", "medication_not_taken"
LEFT_AFTER = 8.0  # [s] the person this long away from the surface after starting: done
AWAY = 1.8  # [m] from the surface's centre counts as away
POSES_TRIED = 4  # monitoring poses tried, best view first, before the watch gives up
#: [m] the tracked person came this close to the pill box or the cup while the robot was
#: still on its way to watch (beyond the person's 0.95 m reach): a negative watch then
#: says nothing, the intake may have happened before it began
UNWATCHED_VISIT = 1.2


def monitoring_pose(home: Home, surface: str, spot: str = "medication_spot"
                    ) -> tuple[float, float, float]:
    """The surface's parking pose (semantic map) from which the camera, aimed at the
    surface, sees most of it and of a person standing at ``spot``
    (the first of :func:`monitoring_poses`)."""
    return monitoring_poses(home, surface, spot)[0]


def monitoring_poses(home: Home, surface: str, spot: str = "medication_spot"
                     ) -> list[tuple[float, float, float]]:
    """The surface's parking poses (semantic map), best view first: how much of the
    surface and of a person standing at ``spot`` the camera sees, aimed at the surface.

    Each candidate is scored on the robot's model: the robot is placed there, the head
    aimed, the points projected; the robot is put back afterwards.
    """
    robot = home.robot
    saved_pose, saved_joints = robot.base_pose(), robot.joint_positions()
    surface_points = np.array(home.semantic_map.large_objects[surface].supporting_surface)
    centre = surface_points.mean(axis=0) + np.array([0.0, 0.0, 0.25])
    targets = [*surface_points]
    if spot in home.layout.spots:
        x, y = home.layout.spots[spot]
        targets += [np.array([x, y, z]) for z in (0.8, 1.2, 1.5)]
    targets = np.array(targets)
    camera = robot_camera(robot)
    scored = []
    try:
        for pose in home.semantic_map.parking_poses(surface):
            robot.set_base_pose(pose.x, pose.y, pose.theta)
            clear_view(robot)
            look_at(robot, centre)
            position, rotation = camera_pose(robot)
            seen = camera.visible(targets, (position, rotation))
            score = seen.sum() - 0.1 * float(np.linalg.norm(targets[:, :2].mean(axis=0)
                                                            - position[:2]))
            scored.append((-float(score), len(scored), (pose.x, pose.y, pose.theta)))
    finally:
        robot.set_base_pose(*saved_pose)
        robot.set_joint_positions(saved_joints)
    if not scored:
        raise ValueError(f"{surface!r} has no parking poses in the semantic map")
    return [pose for *_, pose in sorted(scored)]


def watch_intake(home: Home, surface: str = "kitchen_table", *, timeout: float = 180.0,
                 seed: int = 0, navigate: bool = True, options: WatchOptions | None = None,
                 navigator: Navigator | None = None) -> tuple[Outcome, WatchReport | None]:
    """Monitor the intake and return the outcome with the full perception report.

    Parameters
    ----------
    surface
        The supporting surface where the pill box and the cup stand.
    timeout
        Simulated seconds to watch at most [s].
    seed
        Seeds the camera's noise.
    navigate
        Drive to a monitoring pose first (otherwise the robot watches from where it is):
        the best view of :func:`monitoring_poses` the robot reaches, trying up to
        :data:`POSES_TRIED` of them (the person may stand on the best one).
    navigator
        The navigator to drive with (default: a new one on ``home``).
    """
    closest = None
    if navigate:
        navigator = navigator or Navigator(home)
        reasons = []
        visits = UnwatchedVisits(home, surface)
        try:
            for goal in monitoring_poses(home, surface)[:POSES_TRIED]:
                drive = navigator.navigate_to(goal)
                reasons.append(drive.reason)
                if drive.succeeded:
                    break
            else:
                return Outcome(NOT_TAKEN, f"the robot could not reach a pose to watch the "
                               f"{surface} ({', '.join(reasons)})", {"observed": False}), None
        finally:
            closest = visits.stop()
    watcher = IntakeWatcher(home, surface, seed, options)
    started_at = home.clock.now
    found = watcher.start()
    centre = watcher.workspace.outline.mean(axis=0)
    end = home.clock.now + timeout
    away_since = None
    while home.clock.now < end - 1e-9:
        watcher.watch(min(1.0, end - home.clock.now))
        if watcher.recogniser.positive:
            break
        started = bool(watcher.recogniser.sightings)
        estimate = watcher.tracker.history[-1] if watcher.tracker.history else None
        far = (estimate is None or not watcher.tracker.tracking
               or math.dist((estimate.x, estimate.y), centre) > AWAY)
        away_since = (away_since or home.clock.now) if started and far else None
        if away_since is not None and home.clock.now - away_since >= LEFT_AFTER:
            break
    report = watcher.report()
    seen = [str(s.triplet) for s in report.seen]
    unseen = closest is not None and closest <= UNWATCHED_VISIT
    detail = {"observed": True, "seen": seen, "missing": report.missing,
              "frames": len(report.frames), "detected": sorted(found),
              "events": [(e.time, e.object, e.change) for e in report.events],
              "watch_started": round(started_at, 3), "conclusive": report.positive or not unseen,
              "closest_unwatched_m": None if closest is None else round(closest, 3)}
    if report.positive:
        return Outcome(TAKEN, "every step of the intake was seen: " + ", ".join(seen),
                       detail), report
    if not seen:
        why = "the person did not come to take the medication"
    else:
        why = f"seen: {', '.join(seen)}; missing: {', '.join(report.missing)}"
    if unseen:
        why += (f"; but the person was {closest:.1f} m from the {surface.replace('_', ' ')}'s "
                "objects before the watch began: the intake may have gone unseen")
    return Outcome(NOT_TAKEN, why, detail), report


class UnwatchedVisits:
    """The closest the tracked person (their pose P_h is tracked, seed 001 §3.3) comes to
    the small objects on ``surface`` from now until :meth:`stop`: while the robot drives
    to its monitoring pose nobody watches the intake (§3.2's monitor starts once parked)."""

    def __init__(self, home: Home, surface: str) -> None:
        self.home = home
        names = home.semantic_map.objects_on(surface)
        self.objects = np.array([home.object_position(n)[:2] for n in names]).reshape(-1, 2)
        self.closest = math.inf
        self._stop = home.on_step(self._track) if len(self.objects) else (lambda: None)

    def _track(self, home: Home) -> None:
        gap = float(np.hypot(*(self.objects - home.person.position[:2]).T).min())
        self.closest = min(self.closest, gap)

    def stop(self) -> float | None:
        """Stop tracking; the closest distance [m] (``None`` if nothing was tracked)."""
        self._stop()
        return None if math.isinf(self.closest) else self.closest


def monitor_intake(home: Home, surface: str = "kitchen_table", *, timeout: float = 180.0,
                   seed: int = 0, navigate: bool = True) -> Outcome:
    """The ``monitor_intake`` task: ``medication_taken`` or ``medication_not_taken``,
    with the reason (see :func:`watch_intake`)."""
    return watch_intake(home, surface, timeout=timeout, seed=seed, navigate=navigate)[0]
