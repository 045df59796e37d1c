"""Contacts and near misses between the care robot and the people in the home.

After every step :class:`ContactMonitor` asks pybullet for the closest points between
the robot's body (every link: base, column, arm) and each watched person's body
(:func:`carebook.home.proximity.closest_gaps`, ``getClosestPoints`` — the kinematic
robot and the people are static to pybullet's solver, so its contact manifolds never
pair them).  One *encounter* runs from the moment the gap falls below ``near_miss``
until it rises above it again; it is logged as one :class:`ContactEvent`:

* ``kind`` is ``"contact"`` if the gap reached zero (touching or overlapping),
  ``"near_miss"`` otherwise;
* ``cause`` says who was moving towards whom at the moment of contact (for a near miss:
  at the closest approach): the speed of the robot's closest point (``v`` and ``ω`` of
  its base) and of the person along the line between their closest points.  The robot
  is the cause whenever it was closing the gap faster than ``moving`` — even if the
  person was too — since a care robot must not drive into anyone; ``"person"`` when only
  the person was; ``"none"`` when neither was (a body placed there).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from carebook.home.proximity import closest_gaps

if TYPE_CHECKING:
    from carebook.home.robot import Robot

CAUSES = ("robot", "person", "none")


@dataclass(frozen=True)
class ContactEvent:
    """One encounter of the robot with a person (see the module docstring)."""

    time: float  # [s] when the gap fell below the near-miss distance
    end: float  # [s] when it rose above it again (the current time if still open)
    person: str  # the watched body's name
    kind: str  # "contact" or "near_miss"
    gap: float  # [m] smallest gap of the encounter (<= 0: touching)
    cause: str  # "robot", "person" or "none"
    robot_speed: float  # [m/s] robot closing the gap at the moment that decided the cause
    person_speed: float  # [m/s] person closing the gap at that moment


@dataclass
class _Encounter:
    start: float
    gap: float
    contact: bool
    robot_speed: float
    person_speed: float


class ContactMonitor:
    """Watches the robot against people's bodies and logs :class:`ContactEvent` s.

    Parameters
    ----------
    robot
        The care robot.
    near_miss
        Gap [m] under which an approach counts as an encounter (a near miss).
    moving
        Closing speed [m/s] above which a body counts as moving towards the other.
    """

    def __init__(self, robot: Robot, near_miss: float = 0.05, moving: float = 0.01) -> None:
        self.robot, self.near_miss, self.moving = robot, near_miss, moving
        self._watched: dict[str, tuple[int, Callable[[], np.ndarray]]] = {}
        self._open: dict[str, _Encounter] = {}
        self._closed: list[ContactEvent] = []
        self._now = 0.0

    def watch(self, name: str, body: int, velocity: Callable[[], np.ndarray]) -> None:
        """Watch ``body`` (a person's), whose world ``(vx, vy)`` [m/s] ``velocity()`` gives."""
        self._watched[name] = (body, velocity)

    def unwatch(self, name: str) -> None:
        self._watched.pop(name, None)
        self._close(name)

    def poll(self, now: float) -> None:
        """Measure the gaps after a step; open, update and close encounters."""
        self._now = now
        bodies = {body: name for name, (body, _) in self._watched.items()}
        gaps = closest_gaps(self.robot, tuple(bodies), self.near_miss)
        for body, name in bodies.items():
            if body not in gaps:
                self._close(name)
                continue
            gap, on_robot, normal = gaps[body]
            robot_speed, person_speed = self._closing_speeds(name, on_robot, normal)
            e = self._open.get(name)
            if e is None:
                self._open[name] = _Encounter(now, gap, gap <= 0.0, robot_speed, person_speed)
                continue
            if e.contact:
                e.gap = min(e.gap, gap)
            elif gap <= 0.0 or gap < e.gap:  # first contact, or a closer approach
                e.gap, e.contact = gap, gap <= 0.0
                e.robot_speed, e.person_speed = robot_speed, person_speed

    def events(self, kind: str | None = None, cause: str | None = None) -> list[ContactEvent]:
        """Encounters so far (the open ones up to now), oldest first, filtered."""
        out = self._closed + [self._event(n, e, self._now) for n, e in self._open.items()]
        return sorted((e for e in out if (kind is None or e.kind == kind)
                       and (cause is None or e.cause == cause)), key=lambda e: e.time)

    def _closing_speeds(self, name: str, on_robot: np.ndarray, normal: np.ndarray
                        ) -> tuple[float, float]:
        """How fast the robot's and the person's closest points close the gap [m/s]."""
        x, y, yaw = self.robot.base_pose()
        v, w = self.robot.command
        r = on_robot[:2] - (x, y)
        robot_vel = v * np.array([math.cos(yaw), math.sin(yaw)]) + w * np.array([-r[1], r[0]])
        towards = normal[:2] / max(float(np.hypot(*normal[:2])), 1e-9)  # robot → person
        other_vel = np.asarray(self._watched[name][1](), dtype=float)[:2]
        return float(robot_vel @ towards), float(-(other_vel @ towards))

    def _event(self, name: str, e: _Encounter, end: float) -> ContactEvent:
        if e.robot_speed > self.moving:
            cause = "robot"
        elif e.person_speed > self.moving:
            cause = "person"
        else:
            cause = "none"
        return ContactEvent(e.start, end, name, "contact" if e.contact else "near_miss",
                            e.gap, cause, e.robot_speed, e.person_speed)

    def _close(self, name: str) -> None:
        e = self._open.pop(name, None)
        if e is not None:
            self._closed.append(self._event(name, e, self._now))
