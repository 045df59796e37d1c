"""Other people walking in the home: the crowd the care robot must not drive into.

The home simulates one person in detail (:mod:`carebook.home.person`: routines,
reminders, objects).  A :class:`Passerby` is simpler — a body of the same size that
walks back and forth along a line of way points at its own speed (``0``: it stands) —
so scenarios can put several people in a corridor or a doorway.  Like the person, a
passerby sees the robot and gives way (:class:`~carebook.home.give_way.GiveWay`: waits,
then steps aside or walks round; makes room for a robot heading at them, even one who
stands; turns round early where the robot stands at the end of the line), and its
contacts with the robot are logged by the home's
:class:`~carebook.home.contacts.ContactMonitor`.

:func:`add_passerby` creates one in a home and has the home move it after every step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from carebook.home.bullet import pb
from carebook.home.give_way import GiveWay, GiveWayOptions
from carebook.home.person import BODY_HEIGHT, BODY_RADIUS

if TYPE_CHECKING:
    from carebook.home.world import Home


STEP_ASIDE_SPEED = 0.5  # [m/s] how fast one who stands steps aside for the robot


class Passerby:
    """A person walking ``waypoints`` back and forth at ``speed`` [m/s] (see the module).

    The walk starts at ``start`` (default the first way point), heads for the first way
    point, and from the last turns back; until the clock shows ``leave_at`` [s] the
    passerby stands where it starts.
    """

    def __init__(self, home: Home, name: str, waypoints: Sequence[tuple[float, float]],
                 speed: float, give_way: GiveWayOptions | None = None,
                 start: tuple[float, float] | None = None, leave_at: float = -math.inf
                 ) -> None:
        if speed < 0 or not math.isfinite(speed):
            raise ValueError(f"a passerby's speed must be a finite number >= 0, not {speed}")
        if len(waypoints) < 1:
            raise ValueError("a passerby needs at least one way point")
        self.home, self.name, self.speed = home, name, float(speed)
        self.route = [np.asarray(p, dtype=float) for p in waypoints]
        self.position = np.asarray(start if start is not None else waypoints[0], dtype=float)
        self.leave_at = leave_at
        self.velocity = np.zeros(2)
        self.give_way = GiveWay(home, give_way)
        self._path = list(self.route)
        self._forward = True
        self._time = home.clock.now  # [s] of the last update
        c = home.client
        length = BODY_HEIGHT - 2 * BODY_RADIUS - 0.25
        shape = pb.createCollisionShape(pb.GEOM_CAPSULE, radius=BODY_RADIUS, height=length,
                                        physicsClientId=c)
        visual = pb.createVisualShape(pb.GEOM_CAPSULE, radius=BODY_RADIUS, length=length,
                                      rgbaColor=[0.45, 0.55, 0.85, 1], physicsClientId=c)
        self._z = (BODY_HEIGHT - 0.25) / 2
        self.body = pb.createMultiBody(0, shape, visual, [*self.position, self._z],
                                       physicsClientId=c)
        home.bodies[name] = self.body

    def catch_up(self) -> None:
        """Walk for the time since the last update (the home's clock may have jumped)."""
        now = self.home.clock.now
        dt, self._time = now - self._time, now
        if dt > 0:
            self.update(dt)

    def update(self, dt: float) -> None:
        """Walk for ``dt`` [s], giving way to the robot."""
        before, budget = self.position.copy(), dt * self.speed
        if self.home.clock.now < self.leave_at:
            budget = 0.0
        aside = self.give_way.make_room(self.position, self.velocity)
        if aside is not None:  # step aside (even one who stands), then stand there
            self._step_to(aside, dt * max(self.speed, STEP_ASIDE_SPEED))
            budget = 0.0
        turns = 0
        while budget > 1e-12 and self.speed > 0:
            if not self._path:  # turn round at the end of the line
                turns += 1
                if turns > 2:  # at one end, the robot on the other: stand this step
                    break
                self._forward = not self._forward
                ordered = self.route if self._forward else self.route[::-1]
                self._path = list(ordered[1:]) or [ordered[0]]
                if len(self.route) == 1:
                    break
            target = self._path[0]
            delta = target - self.position
            dist = float(np.hypot(*delta))
            if dist < 1e-9 or (self._turning_point(target)
                               and self.give_way.gap(target) < self.give_way.options.keep):
                # reached, or the end of the line is where the robot stands: turn round
                self._path.pop(0)
                continue
            step = min(dist, budget)
            new = self.position + delta / dist * step
            if not self.give_way.allows(self.position, new):
                aside = self.give_way.spot_aside(self.position, delta)
                if aside is None:
                    break  # wait
                self._path.insert(0, aside)
                continue
            self.position, budget = new, budget - step
            if dist - step <= 1e-9:
                self._path.pop(0)
        self._place(before, dt)

    def _turning_point(self, target: np.ndarray) -> bool:
        """True if ``target`` is an end of the walker's line (where they turn round)."""
        return any(float(np.hypot(*(target - end))) < 1e-9
                   for end in (self.route[0], self.route[-1]))

    def _step_to(self, spot: np.ndarray, reach: float) -> None:
        """Up to ``reach`` metres towards ``spot`` if the step keeps clear of the robot."""
        delta = spot - self.position
        dist = float(np.hypot(*delta))
        if dist > 1e-9:
            new = self.position + delta / dist * min(dist, reach)
            if self.give_way.allows(self.position, new):
                self.position = new

    def _place(self, before: np.ndarray, dt: float) -> None:
        """The body where the walker now is, facing the way they moved."""
        self.velocity = (self.position - before) / dt if dt > 0 else np.zeros(2)
        heading = math.atan2(self.velocity[1], self.velocity[0]) if self.velocity.any() else 0.0
        pb.resetBasePositionAndOrientation(self.body, [*self.position, self._z],
                                           pb.getQuaternionFromEuler([0, 0, heading]),
                                           physicsClientId=self.home.client)


def add_passerby(home: Home, name: str, waypoints: Sequence[tuple[float, float]],
                 speed: float, give_way: GiveWayOptions | None = None,
                 start: tuple[float, float] | None = None, leave_at: float = -math.inf
                 ) -> Passerby:
    """A :class:`Passerby` in ``home`` (its arguments are the class's), moved after every
    step and watched for contacts with the robot.

    Raises
    ------
    ValueError
        If ``name`` is already a body of the home, ``speed`` is negative or there are
        no way points.
    """
    if name in home.bodies:
        raise ValueError(f"there is already a body named {name!r}")
    walker = Passerby(home, name, waypoints, speed, give_way, start, leave_at)
    home.on_step(lambda h: walker.catch_up())
    home.contacts.watch(name, walker.body, lambda: walker.velocity)
    return walker
