"""The simulated home: a pybullet world built from a layout, with everything in it.

:class:`Home` owns one pybullet client in DIRECT mode (no GUI, no global connection)
and builds from a :class:`~carebook.home.layout.Layout`: floor, walls with door gaps,
the front door's leaf, furniture as boxes, the small objects (pill box, cup), the
charging station, the care robot (:mod:`carebook.home.robot`) and the person
(:mod:`carebook.home.person`).  The smart-home sensors report to the hub
(:mod:`carebook.home.sensors`), the semantic map (seed 001 §3.1) follows the objects,
and the clock (:mod:`carebook.home.clock`) is the only time there is.

A step (``options.dt``) moves the person and the robot, runs one physics step and
polls the sensors.  :meth:`Home.advance` repeats steps, but jumps straight to the next
thing that happens when nothing moves, so hours of a quiet evening cost little.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable, Collection
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from carebook.home.behaviour import BehaviourProfile, Intention, make_routine, profile, scenario
from carebook.home.bullet import pb
from carebook.home.clock import Clock, Schedule, duration
from carebook.home.contacts import ContactMonitor
from carebook.home.doors import initially_open, leaf_box
from carebook.home.errors import HomeError
from carebook.home.grid import OccupancyGrid, occupancy_grid
from carebook.home.layout import Layout, load_layout
from carebook.home.paths import RouteGraph
from carebook.home.person import BODY_RADIUS as PERSON_RADIUS
from carebook.home.person import Person
from carebook.home.robot import Robot, RobotOptions
from carebook.home.semantic_map import SemanticMap
from carebook.home.sensors import ContactSensor, Hub, MotionSensor, SensorOptions

#: [m] how far a small object is put into the surface it rests on: Bullet makes a contact
#: only once two bodies overlap, so an object put even a hair above the surface falls
#: freely through it for a whole step (g dt² = 2.45 cm at the home's 50 ms) and creeps
#: back out over seconds
REST_OVERLAP = 1e-4


@dataclass(frozen=True)
class HomeOptions:
    """Step, physics, routine horizon, sensor and robot options of a :class:`Home`."""

    dt: float = 0.05  # [s] simulated time per step
    physics: bool = True  # run a pybullet step each step (gravity, contacts, motors)
    gravity: float = -9.81  # [m/s^2]
    routine_hours: float = 24.0  # [h] how far ahead a profile's routine is drawn
    sensors: SensorOptions = field(default_factory=SensorOptions)
    robot: RobotOptions = field(default_factory=RobotOptions)


class Home:
    """One simulated home: world, robot, person, sensors, hub, semantic map and clock.

    Parameters
    ----------
    layout
        A layout name (``"default"``, ``"apartment"``), a path, or a parsed layout.
    seed
        Seeds every random draw (the person's routine and answers, sensor dropouts).
    start
        Start time, ``"HH:MM"`` or seconds since midnight of day 0.
    behaviour
        Behaviour profile (``"early"``, ``"middle"``, ``"late"``) used for the routine
        and for answering reminders.
    script
        A scripted scenario name (:data:`carebook.home.behaviour.SCENARIOS`) or a list
        of intentions; replaces the profile's drawn routine.
    """

    def __init__(self, layout: str | Path | Layout = "default", *, seed: int = 0,
                 start: str | float = "19:00", behaviour: str | BehaviourProfile = "middle",
                 script: str | list[Intention] | None = None,
                 options: HomeOptions | None = None) -> None:
        self.layout = layout if isinstance(layout, Layout) else load_layout(layout)
        self.options = options or HomeOptions()
        self.seed = seed
        person_seed, hub_seed, routine_seed = np.random.SeedSequence(seed).spawn(3)
        self.clock = Clock.at(start)
        self.schedule = Schedule(tuple(self.layout.medication_times), self.layout.night)
        behaviour_profile = profile(behaviour)  # a bad name fails before pybullet starts
        if script is None:
            t0 = self.clock.now
            intentions = make_routine(behaviour_profile, self.schedule, t0,
                                      t0 + self.options.routine_hours * 3600,
                                      np.random.default_rng(routine_seed))
        else:
            intentions = scenario(script) if isinstance(script, str) else list(script)
        self.bodies: dict[str, int] = {}
        self._listeners: list[Callable[[Home], None]] = []
        self._open: dict[str, bool] = initially_open(self.layout)
        self.front_door = next((d for d, door in self.layout.doors.items() if door.exterior),
                               next(iter(self._open), ""))
        self._held: set[str] = set()
        self._obstacles: set[str] = set()
        self.last_grasped_from: dict[str, np.ndarray] = {}
        self.client = c = pb.connect(pb.DIRECT)
        # Neither a failure while building nor a home dropped unclosed leaks the client.
        self._finalizer = weakref.finalize(self, pb.disconnect, physicsClientId=c)
        try:
            pb.setGravity(0, 0, self.options.gravity, physicsClientId=c)
            pb.setTimeStep(self.options.dt, physicsClientId=c)
            self._build_static()
            self.robot = Robot(c, self.layout.robot_start, self.options.robot)
            self.bodies["robot"] = self.robot.body
            self.routes = RouteGraph(self.layout)
            self.person = Person(self, behaviour_profile, np.random.default_rng(person_seed),
                                 intentions)
            self.bodies["person"] = self.person.body
            self.bodies["person_hand"] = self.person.hand_body
            #: robot-person contacts and near misses, logged after every step
            self.contacts = ContactMonitor(self.robot)
            self.contacts.watch("person", self.person.body, lambda: self.person.velocity)
            self.hub = Hub(seed=int(hub_seed.generate_state(1)[0]))
            self.sensors: dict[str, MotionSensor | ContactSensor] = {}
            for spec in self.layout.sensors:
                sensor = (MotionSensor(spec, self.layout, self.options.sensors)
                          if spec.kind == "motion" else ContactSensor(spec))
                self.sensors[spec.id] = sensor
                self.hub.register(spec.id, spec.kind, sensor.value)
            self.semantic_map = SemanticMap.from_layout(self.layout, self.robot.footprint_radius)
            self._poll()
        except BaseException:
            self.close()
            raise

    # -- building ------------------------------------------------------------------------
    def _box(self, name: str, center: tuple[float, float, float],
             half: tuple[float, float, float], color: tuple[float, ...], mass: float = 0.0,
             yaw: float = 0.0, collide: bool = True, cylinder: bool = False) -> int:
        """A box (or an upright cylinder of radius ``half[0]``) body named ``name``.

        A cylinder collides as its bounding box: Bullet's cylinder-on-box contact is not
        stable at the home's 50 ms step (a cup resting within ~0.2 m of a table's edge
        sinks through it and walks), its box-on-box contact is."""
        c = self.client
        shape = ({"shapeType": pb.GEOM_CYLINDER, "radius": half[0]} if cylinder
                 else {"shapeType": pb.GEOM_BOX, "halfExtents": half})
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=c) \
            if collide else -1
        vis = pb.createVisualShape(**shape, length=2 * half[2], physicsClientId=c,
                                   rgbaColor=[*color[:3], color[3] if len(color) > 3 else 1.0])
        body = pb.createMultiBody(mass, col, vis, center,
                                  pb.getQuaternionFromEuler([0, 0, yaw]), physicsClientId=c)
        self.bodies[name] = body
        return body

    def _build_static(self) -> None:
        layout = self.layout
        x0, y0, x1, y1 = layout.bounds(margin=2.0)
        self._box("floor", ((x0 + x1) / 2, (y0 + y1) / 2, -0.05), ((x1 - x0) / 2, (y1 - y0) / 2,
                  0.05), (0.55, 0.6, 0.5))
        tints = [(0.93, 0.9, 0.85), (0.85, 0.9, 0.93), (0.9, 0.93, 0.85), (0.93, 0.87, 0.9)]
        for i, room in enumerate(layout.rooms.values()):
            rx0, ry0, rx1, ry1 = room.rect
            self._box(f"floor-{room.name}", ((rx0 + rx1) / 2, (ry0 + ry1) / 2, 0.0005),
                      ((rx1 - rx0) / 2, (ry1 - ry0) / 2, 0.0005), tints[i % len(tints)],
                      collide=False)
        for i, wall in enumerate(layout.wall_segments()):
            hx, hy, hz = wall.half_extents
            self._box(f"wall-{i}", (*wall.center, hz), (hx, hy, hz), (0.92, 0.92, 0.9))
        for f in layout.furniture.values():
            half = (f.size[0] / 2, f.size[1] / 2, f.size[2] / 2)
            self._box(f.name, (*f.center, half[2]), half, f.color, yaw=f.yaw)
        for name, is_open in self._open.items():  # every leaf, in its starting state
            box = leaf_box(layout, layout.doors[name], is_open)
            closed = leaf_box(layout, layout.doors[name], False)
            self._box(f"door-{name}", (*closed.center, box.height / 2),
                      (*closed.half, box.height / 2), (0.55, 0.35, 0.2))
            self._place_leaf(name)
        sx, sy, syaw = layout.charging_station
        back = (sx - 0.45 * math.cos(syaw), sy - 0.45 * math.sin(syaw))
        self._box("charging_station", (*back, 0.15), (0.08, 0.25, 0.15), (0.2, 0.7, 0.3),
                  yaw=syaw)
        for obj in layout.objects.values():
            f = layout.furniture[obj.on]
            pos = (f.center[0] + obj.offset[0], f.center[1] + obj.offset[1],
                   f.height + obj.size[2] / 2 - REST_OVERLAP)
            self._box(obj.name, pos, tuple(s / 2 for s in obj.size), obj.color, obj.mass,
                      cylinder=obj.shape != "box")
            self._at_rest(obj.name)

    def _at_rest(self, name: str) -> None:
        """Let a small object fall asleep once it is still, so that it stays put (no
        rocking and walking at the coarse step) until something touches it and wakes it."""
        pb.changeDynamics(self.bodies[name], -1,
                          activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING,
                          physicsClientId=self.client)

    # -- doors ----------------------------------------------------------------------------
    def door_open(self, door: str) -> bool:
        """True if a door is open (doorways without a leaf are always open)."""
        return self._open.get(door, True)

    def set_door(self, door: str, is_open: bool) -> None:
        """Open or close a door leaf (the contact sensor sees it at the next poll).

        Raises
        ------
        HomeError
            If the door has no leaf, or (closing) the robot or the person stands in its
            gap: nothing is changed then.
        """
        if door not in self._open:
            raise HomeError(f"door {door!r} has no leaf; doors with leaves: "
                            f"{', '.join(self._open) or 'none'}")
        if not is_open and self._open[door]:
            in_the_way = self.in_doorway(door)
            if in_the_way:
                raise HomeError(f"cannot close door {door!r}: the {in_the_way} stands in it")
        self._open[door] = bool(is_open)
        self._place_leaf(door)

    def open_door(self, door: str) -> None:
        """Open a door's leaf (:meth:`set_door`)."""
        self.set_door(door, True)

    def close_door(self, door: str) -> None:
        """Close a door's leaf (:meth:`set_door`); refused while someone stands in it."""
        self.set_door(door, False)

    def door_state(self, door: str) -> str:
        """``"open"`` or ``"closed"``; a doorway without a leaf is always ``"open"``.

        Raises
        ------
        HomeError
            If the layout has no door of that name.
        """
        if door not in self.layout.doors:
            raise HomeError(f"unknown door {door!r}; doors: {', '.join(self.layout.doors)}")
        return "open" if self.door_open(door) else "closed"

    def in_doorway(self, door: str) -> str | None:
        """``"robot"`` or ``"person"`` if either's body overlaps the door's closed leaf."""
        gap = leaf_box(self.layout, self.layout.doors[door], False)
        x, y, _ = self.robot.base_pose()
        if gap.contains(x, y, margin=self.robot.footprint_radius):
            return "robot"
        if gap.contains(*self.person.position, margin=PERSON_RADIUS):
            return "person"
        return None

    def _place_leaf(self, door: str) -> None:
        """Put the leaf's body where its state says (an open hinged leaf is the closed
        box turned a quarter; a sliding one is the same box moved along the wall)."""
        d = self.layout.doors[door]
        box, closed = leaf_box(self.layout, d, self._open[door]), leaf_box(self.layout, d, False)
        yaw = 0.0 if box.half == closed.half else math.pi / 2
        pb.resetBasePositionAndOrientation(self.bodies[f"door-{door}"],
                                           (*box.center, box.height / 2),
                                           pb.getQuaternionFromEuler([0, 0, yaw]),
                                           physicsClientId=self.client)

    def door_between(self, p: tuple, q: tuple) -> str | None:
        """The leaf door crossed by the route edge p→q, if any."""
        door = self.routes.door_edges.get((p, q))
        return door if door in self._open else None

    # -- obstacles the map does not know ------------------------------------------------------
    def add_obstacle(self, name: str, at: tuple[float, float], half: tuple[float, float],
                     height: float = 1.0) -> int:
        """Put a box on the floor that is not in the layout (a moved chair, a parcel in a
        doorway); returns its body id, also in ``home.bodies[name]``.

        The occupancy grid and the semantic map are built from the layout, so they do
        not show it: the robot learns of it only through its sensors (seed 001 §4.1.2).

        Parameters
        ----------
        name
            A new body name.
        at
            Centre ``(x, y)`` of the footprint [m].
        half
            Half extents ``(hx, hy)`` of the footprint [m].
        height
            Height of the box [m].
        """
        if name in self.bodies:
            raise ValueError(f"there is already a body named {name!r}")
        self._obstacles.add(name)
        return self._box(name, (at[0], at[1], height / 2), (half[0], half[1], height / 2),
                         (0.8, 0.5, 0.2))

    def remove_obstacle(self, name: str) -> None:
        """Take away a box put there by :meth:`add_obstacle`."""
        if name not in self._obstacles:
            raise KeyError(f"{name!r} is not an added obstacle; added: {sorted(self._obstacles)}")
        self._obstacles.discard(name)
        pb.removeBody(self.bodies.pop(name), physicsClientId=self.client)

    # -- small objects -----------------------------------------------------------------------
    def object_position(self, name: str) -> np.ndarray:
        pos, _ = pb.getBasePositionAndOrientation(self.bodies[name], physicsClientId=self.client)
        return np.array(pos)

    def object_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """The object's true world ``(position, quaternion xyzw)`` (the simulation's truth)."""
        pos, quat = pb.getBasePositionAndOrientation(self.bodies[name],
                                                    physicsClientId=self.client)
        return np.array(pos), np.array(quat)

    def grasp_object(self, name: str) -> None:
        """Someone holds the object: it follows :meth:`carry_object`, collisions off."""
        self.last_grasped_from[name] = self.object_position(name)
        self._held.add(name)
        pb.setCollisionFilterGroupMask(self.bodies[name], -1, 0, 0, physicsClientId=self.client)

    def carry_object(self, name: str, position: np.ndarray) -> None:
        c, body = self.client, self.bodies[name]
        pb.resetBasePositionAndOrientation(body, list(position), [0, 0, 0, 1], physicsClientId=c)
        pb.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=c)

    def place_object(self, name: str, at: tuple[float, float] | None = None,
                     on: str | None = None, yaw: float = 0.0) -> str | None:
        """Put an object down at ``at`` (x, y) or on furniture ``on``, turned by ``yaw``
        [rad] about the vertical; returns the parent.

        The object rests on the furniture under it (or the floor), and the semantic map's
        parent of the object is updated (seed 001 §3.1).
        """
        layout = self.layout
        if on is not None:
            at = layout.furniture[on].center if at is None else at
        if at is None:
            raise ValueError("give a position `at` or a furniture name `on`")
        parent = on or self.semantic_map.supporting_object(at[0], at[1])
        spec = layout.objects[name]
        z = (layout.furniture[parent].height if parent else 0.0) + spec.size[2] / 2 \
            - REST_OVERLAP
        c, body = self.client, self.bodies[name]
        pb.resetBasePositionAndOrientation(body, [at[0], at[1], z],
                                           pb.getQuaternionFromEuler([0, 0, yaw]),
                                           physicsClientId=c)
        pb.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=c)
        pb.setCollisionFilterGroupMask(body, -1, 1, 0xFFFF, physicsClientId=c)
        self._at_rest(name)
        self._held.discard(name)
        self.semantic_map.move_small_object(name, (at[0], at[1], z), parent)
        return parent

    def sync_semantic_map(self) -> None:
        """Re-read every small object's pose and update its parent in the semantic map."""
        for name in self.layout.objects:
            if name not in self._held:
                pos = self.object_position(name)
                parent = self.semantic_map.supporting_object(pos[0], pos[1], pos[2])
                self.semantic_map.move_small_object(name, tuple(pos), parent)

    # -- time -----------------------------------------------------------------------------
    def on_step(self, callback: Callable[[Home], None]) -> Callable[[], None]:
        """Call ``callback(home)`` after every step (and after each idle jump of
        :meth:`advance`); returns an unsubscribe function."""
        self._listeners.append(callback)
        return lambda: self._listeners.remove(callback)

    def step(self, dt: float | None = None) -> None:
        """One simulation step of ``dt`` [s] (default ``options.dt``)."""
        dt = self.options.dt if dt is None else dt
        self.clock.advance(dt)
        self.person.update(dt)
        self.robot.update(dt)
        if self.options.physics:
            if dt != self.options.dt:
                pb.setTimeStep(dt, physicsClientId=self.client)
            pb.stepSimulation(physicsClientId=self.client)
            if dt != self.options.dt:
                pb.setTimeStep(self.options.dt, physicsClientId=self.client)
            self.robot.after_physics()
        self._after_step()

    def advance(self, seconds: float) -> None:
        """Run the home for ``seconds`` (finite, ``>= 0``) of simulated time.

        While the person and robot are still, the clock jumps to the next thing that
        will happen (an intention, a sensor timeout, a delayed delivery, a fault's start
        or end).

        Raises
        ------
        HomeError
            If ``seconds`` is negative or not a finite number.
        """
        end = self.clock.now + duration(seconds)
        while self.clock.now < end - 1e-9:
            if self.person.busy or self.robot.moving or self._held:
                self.step(min(self.options.dt, end - self.clock.now))
                continue
            wake = min(self.person.next_wake(), self.hub.next_delivery(),
                       self.hub.next_fault_change(self.clock.now), end,
                       *(s.next_change() for s in self.sensors.values()
                         if isinstance(s, MotionSensor)))
            if wake > self.clock.now + self.options.dt:
                self.clock.advance(wake - self.clock.now)
                self.person.update(0.0)
                self._after_step()
            else:
                self.step(min(self.options.dt, end - self.clock.now))

    def advance_to(self, time: str | float) -> None:
        """Run until the clock next shows ``time`` (:meth:`Clock.next_showing`).

        ``"HH:MM"`` is the next such time of day, now or later (``"01:00"`` at 23:00 runs
        to 01:00 tomorrow); a number is an absolute time [s since midnight of day 0].

        Raises
        ------
        HomeError
            If ``time`` is not a time of day, or an absolute time that has passed.
        """
        self.advance(self.clock.next_showing(time) - self.clock.now)

    def _after_step(self) -> None:
        self.contacts.poll(self.clock.now)
        self._poll()
        for callback in list(self._listeners):
            callback(self)

    def _poll(self) -> None:
        now = self.clock.now
        where = self.person.position  # (as floats: comparing numpy scalars is slow)
        movers = [(float(where[0]), float(where[1]))] if self.person.moving else []
        if self.options.sensors.motion_detects_robot and self.robot.moving:
            movers.append(self.robot.base_pose()[:2])
        for sensor in self.sensors.values():
            if isinstance(sensor, MotionSensor):
                changes = sensor.poll(now, movers)
            else:
                changes = sensor.poll(now, self.door_open(sensor.door))
            for t, value in changes:
                self.hub.report(t, sensor.id, value)
        self.hub.deliver(now)

    # -- geometry for navigation -------------------------------------------------------------
    def occupancy_grid(self, resolution: float = 0.05,
                       doors_closed: bool | Collection[str] | None = None,
                       margin: float = 0.5) -> OccupancyGrid:
        """Top-down occupancy of walls, furniture and door leaves, closed in their gap
        or open beside it (:mod:`carebook.home.doors`).

        ``doors_closed=None`` uses the doors' current state, ``True`` / ``False`` draws
        every leaf closed / open, a collection of names draws those closed and the rest
        open.  Unpacks as ``grid, origin, resolution``.
        """
        if doors_closed is None:
            closed = [d for d, is_open in self._open.items() if not is_open]
        elif isinstance(doors_closed, bool):
            closed = list(self._open) if doors_closed else []
        else:
            closed = [d for d in self._open if d in set(doors_closed)]
        return occupancy_grid(self.layout, resolution, closed_doors=closed, margin=margin,
                              open_doors=[d for d in self._open if d not in closed])

    # -- lifetime -------------------------------------------------------------------------------
    def close(self) -> None:
        """Disconnect this home's pybullet client (again: nothing happens)."""
        self._finalizer()
        self.client = -1

    def __enter__(self) -> Home:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        return (f"Home({self.layout.name!r}, t={self.clock}, person in {self.person.room}, "
                f"robot at {tuple(round(v, 2) for v in self.robot.base_pose())})")
