"""How a walking person reacts to the care robot in their way: wait, then step aside.

People in the simulated home are moved kinematically, so nothing in pybullet stops a
person from walking through the robot.  Real people — and people with dementia, who may
hesitate longer — stop before a robot that blocks their way and, if it stays, step to
the side to let it pass (the social-force picture of Helbing and Molnár, Phys. Rev. E 51,
1995: a repulsion from obstacles in the walking direction).  :class:`GiveWay` is that
rule for one walker:

* a step that would bring the walker within ``keep`` metres of the robot's outline
  *and* closer than they are now is not taken — the walker waits (walking away from the
  robot, or past it at a distance, is always allowed);
* after waiting ``patience`` seconds the walker looks for a way round: a point beside
  the robot, or a spot ``aside`` metres to the left or right of their way (the side
  away from the robot first), free of walls and furniture in the home's occupancy grid
  and reached without closing in on the robot, and walks there before walking on;
* a walker the robot is heading for — standing, walking slowly ahead of it, or coming
  towards it — who has had it within ``notice`` metres for ``patience`` seconds makes
  room (:meth:`GiveWay.make_room`): steps up to ``aside`` metres to the side of the
  robot's way they are on (as far as the walls let them, and at least ``min_step``: in
  a doorway there is no room to make, and they walk on) and stands there until the
  robot has passed or ``wait_aside`` seconds have gone by (and anew if the robot turns
  their way again), as people do for one another in a narrow corridor.  A walker who
  does not keep clear (``keep = -inf``) does not make room either.

The robot is seen as the disc of its base (``Robot.footprint_radius``) around its base
pose: a person judges the robot's body, not its arm.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from carebook.home.world import Home


@dataclass(frozen=True)
class GiveWayOptions:
    """What a walker keeps from the robot and how long they wait before stepping aside."""

    keep: float = 0.15  # [m] gap to the robot's outline a walker does not walk into
    patience: float = 1.5  # [s] waiting before stepping aside
    aside: float = 0.45  # [m] how far a walker steps to the side
    body_radius: float = 0.2  # [m] the walker's own radius
    notice: float = 1.0  # [m] gap at which a walker the robot heads for notices it
    heading_cone: float = math.radians(35.0)  # [rad] "heads for": the walker within this
    wait_aside: float = 20.0  # [s] standing aside at most this long
    min_step: float = 0.25  # [m] a step aside shorter than this makes no room: walk on


class GiveWay:
    """The give-way rule of one walker in ``home`` (see the module docstring)."""

    def __init__(self, home: Home, options: GiveWayOptions | None = None) -> None:
        self.home = home
        self.options = options or GiveWayOptions()
        self.waiting_since: float | None = None
        self.waits = 0  # times the walker stopped for the robot
        self.steps_aside = 0
        self.made_room = 0  # times the walker stepped aside for the robot heading at them
        self._noticed_since: float | None = None
        self._aside: tuple[np.ndarray, np.ndarray, float] | None = None  # spot, way, since
        self._grid = None

    def gap(self, position: np.ndarray) -> float:
        """Distance [m] from a walker at ``position`` to the robot's base outline."""
        robot = self.home.robot
        x, y, _ = robot.base_pose()
        return (math.hypot(position[0] - x, position[1] - y) - robot.footprint_radius
                - self.options.body_radius)

    def allows(self, position: np.ndarray, new_position: np.ndarray) -> bool:
        """True if stepping from ``position`` to ``new_position`` keeps clear of the robot;
        False starts (or continues) a wait."""
        after = self.gap(new_position)
        if after >= self.options.keep or after >= self.gap(position) - 1e-9:
            self.waiting_since = None
            return True
        if self.waiting_since is None:
            self.waiting_since = self.home.clock.now
            self.waits += 1
        return False

    def spot_aside(self, position: np.ndarray, heading: np.ndarray) -> np.ndarray | None:
        """Where to step once the wait has lasted ``patience``; ``None`` while still
        waiting or when no way is free.

        Tried in order, the side away from the robot first: a point beside the robot
        (to walk round it), then a point up to ``aside`` metres to the side of
        ``heading`` (the farthest that is free);
        each must be reachable in a straight line free of walls and furniture and
        without coming closer to the robot than the walker is now (or ``keep``).
        """
        o = self.options
        if self.waiting_since is None or self.home.clock.now - self.waiting_since < o.patience:
            return None
        norm = float(np.hypot(*heading))
        if norm < 1e-9:
            return None
        position = np.asarray(position, dtype=float)
        left = np.array([-heading[1], heading[0]]) / norm
        robot = np.asarray(self.home.robot.base_pose()[:2])
        sides = (left, -left) if float(left @ (position - robot)) >= 0 else (-left, left)
        around = self.home.robot.footprint_radius + o.body_radius + o.keep + 0.1
        candidates = [robot + around * side for side in sides]
        candidates += [position + k * o.aside * side for side in sides
                       for k in (1.0, 0.75, 0.5, 0.3)]  # as far to the side as is free
        floor = min(o.keep, self.gap(position)) - 1e-6
        for spot in candidates:
            along = [position + s * (spot - position) for s in np.linspace(0.0, 1.0, 6)]
            if self._free(position, spot) and min(self.gap(p) for p in along) >= floor:
                self.waiting_since = None
                self.steps_aside += 1
                return spot
        return None

    def make_room(self, position: np.ndarray, velocity: np.ndarray | None = None
                  ) -> np.ndarray | None:
        """Where the walker at ``position`` (walking at ``velocity`` [m/s]) stands aside
        for the robot heading at them: the spot (walk there, then stand) while making
        room, ``None`` otherwise (walk on).  One who crosses the robot's way walks on.
        """
        o = self.options
        if o.keep == -math.inf:
            return None
        position = np.asarray(position, dtype=float)
        x, y, yaw = self.home.robot.base_pose()
        robot = np.array([x, y])
        now = self.home.clock.now
        way = np.array([math.cos(yaw), math.sin(yaw)])
        if self._aside is not None:
            spot, aside_way, since = self._aside
            passed = (float((robot - position) @ aside_way) > 0.0
                      and self.gap(position) > o.keep)
            if passed or now - since > o.wait_aside:
                self._aside = None
                return None
            if float(way @ aside_way) > math.cos(math.pi / 4) or now - since < o.patience:
                return spot
            # the robot turned their way again (into the doorway they stepped back into):
            # make room anew, across its new heading
            self._aside = None
        ahead = position - robot
        bearing = math.atan2(float(way[0] * ahead[1] - way[1] * ahead[0]), float(way @ ahead))
        speed = 0.0 if velocity is None else float(np.hypot(*velocity))
        crossing = speed > 0.05 and abs(float(way @ velocity)) < math.cos(math.pi / 4) * speed
        if self.gap(position) > o.notice or abs(bearing) > o.heading_cone or crossing:
            self._noticed_since = None
            return None
        if self._noticed_since is None:
            self._noticed_since = now
        if now - self._noticed_since < o.patience:
            return None
        side = np.array([-way[1], way[0]]) * (1.0 if bearing >= 0 else -1.0)
        for k in (1.0, 0.8, 0.6, 0.4, 0.25):  # as far to the side as is free
            spot = position + k * o.aside * side
            if k * o.aside < o.min_step - 1e-9:
                break  # no room to make here (a doorway, a wall at their side)
            if self._free(position, spot):
                self._aside = (spot, way, now)
                self._noticed_since = None
                self.made_room += 1
                return spot
        return None

    def skip(self, position: np.ndarray, path: list) -> bool:
        """True if the walker's next way point stands where the robot is (within
        ``keep`` of it) and the one after it can be walked to straight: then it is the
        one to head for."""
        if len(path) < 2 or self.gap(np.asarray(path[0], dtype=float)) >= self.options.keep:
            return False
        return self._free(np.asarray(position, dtype=float), np.asarray(path[1], dtype=float))

    def _free(self, start: np.ndarray, spot: np.ndarray) -> bool:
        """No wall or furniture within the body radius along ``start → spot``."""
        if self._grid is None:
            self._grid = self.home.occupancy_grid()
        r = self.options.body_radius
        ring = r * np.c_[np.cos(np.arange(8) * math.pi / 4), np.sin(np.arange(8) * math.pi / 4)]
        for s in np.linspace(0.0, 1.0, 5):
            centre = start + s * (spot - start)
            if any(self._grid.occupied(*p) for p in np.vstack([centre, centre + ring])):
                return False
        return True
