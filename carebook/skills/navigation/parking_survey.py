"""How often parking next to a person needs a fallback, over seeded person poses.

Seed 001 §4.1.1 parks in front of the person, outside the 1.2 m personal space.  In a
home a person often stands in a corner or faces a wall, and then no such pose fits; the
navigate skill falls back (:func:`~.parking.select_person_parking`: a wider ring, a side
approach, asking the person to turn).  :func:`survey_person_parking` draws person poses
where a person can stand — uniformly over the rooms' floor, off the furniture, facing
any way — and counts which strategy each one needed and how many still have no pose.
Selection only: nothing is driven, so a few hundred poses take seconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from carebook.home.layout import OUTSIDE
from carebook.skills.navigation.parking import PERSON_STRATEGIES, ParkingTarget, ParkingTask

if TYPE_CHECKING:
    from carebook.skills.navigation.navigate import Navigator


@dataclass(frozen=True)
class ParkingSurvey:
    """Counts of the strategy each surveyed person pose needed (``none``: no pose fits)."""

    layout: str
    seed: int
    poses: int
    used: dict[str, int] = field(default_factory=dict)  # strategy -> poses

    def share(self, strategy: str) -> float:
        """Fraction of the poses that used ``strategy`` (``"none"``: still failed)."""
        return self.used.get(strategy, 0) / self.poses if self.poses else 0.0

    @property
    def without_fallback_failing(self) -> float:
        """Fraction with no pose in the front ring: the seed's method alone fails there."""
        return 1.0 - self.share("ring")


def person_poses(navigator: Navigator, count: int, seed: int,
                 wall_margin: float = 0.25) -> np.ndarray:
    """``count`` person poses ``(x, y, yaw)`` drawn uniformly where a person can stand:
    inside a room ``wall_margin`` [m] from its walls and off the (grown) furniture."""
    home, rng = navigator.home, np.random.default_rng(seed)
    rooms = list(home.layout.rooms.values())
    areas = np.array([(r.rect[2] - r.rect[0]) * (r.rect[3] - r.rect[1]) for r in rooms])
    poses: list[tuple[float, float, float]] = []
    while len(poses) < count:
        room = rooms[int(rng.choice(len(rooms), p=areas / areas.sum()))]
        x0, y0, x1, y1 = room.rect
        x = float(rng.uniform(x0 + wall_margin, x1 - wall_margin))
        y = float(rng.uniform(y0 + wall_margin, y1 - wall_margin))
        yaw = float(rng.uniform(-math.pi, math.pi))
        if home.layout.room_at(x, y) != OUTSIDE and not home.routes.blocked(x, y):
            poses.append((x, y, yaw))
    return np.array(poses)


def survey_person_parking(navigator: Navigator, count: int = 200, seed: int = 0
                          ) -> ParkingSurvey:
    """Select parking next to ``count`` seeded person poses; count the strategies used.

    Parameters
    ----------
    navigator
        A navigator on the home to survey (its static map and parking options are used).
    count
        Number of person poses.
    seed
        Seeds the poses.

    Returns
    -------
    ParkingSurvey
        ``used[strategy]`` for every strategy of
        :data:`~.parking.PERSON_STRATEGIES`, and ``used["none"]``.
    """
    o = navigator.options
    used = dict.fromkeys((*PERSON_STRATEGIES, "none"), 0)
    for x, y, yaw in person_poses(navigator, count, seed):
        target = ParkingTarget(x, y, yaw, ParkingTask.PERSON, o.parking.facing_sector,
                               radius=o.person_extent)
        result = navigator.parking_for(target, person_xy=(x, y))
        used[result.strategy if result.ranked else "none"] += 1
    return ParkingSurvey(navigator.home.layout.name, seed, count, used)
