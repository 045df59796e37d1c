"""A seeded synthetic floor plan: rooms, doors and furniture on an occupancy grid.

Used by tests and by ``carebook bench navigation --layout synthetic``, so the planners can
be exercised without the pybullet home (:mod:`carebook.home`).  A square home is split
by one long wall into two wings, each wing by a cross wall into two rooms; the rooms
form a ring of four doors (so a blocked door always has a detour); furniture blocks are
scattered away from the doors.  The same seed always gives the same plan.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Door:
    """A doorway: its centre, the axis of the wall it is in, and its width."""

    x: float  # [m]
    y: float  # [m]
    wall_axis: str  # "x" (the wall runs along x) or "y"
    width: float  # [m]


@dataclass(frozen=True)
class FloorPlan:
    """An occupancy grid with its origin, resolution, doors and free-space samples."""

    static: np.ndarray  # (rows, cols) bool, True where occupied
    resolution: float  # [m]
    origin: tuple[float, float] = (0.0, 0.0)  # [m] corner of cell (0, 0)
    doors: list[Door] = field(default_factory=list)


def synthetic_home(
    seed: int = 0,
    size: float = 10.0,  # [m] side of the square home
    resolution: float = 0.05,  # [m]
    wall: float = 0.10,  # [m] wall thickness
    door_width: float = 0.90,  # [m]
    furniture: int = 6,
) -> FloorPlan:
    """Generate a four-room home (see the module docstring) from ``seed``."""
    rng = np.random.default_rng(seed)
    n = round(size / resolution)
    grid = np.zeros((n, n), dtype=bool)

    def cells(metres: float) -> int:
        return round(metres / resolution)

    t = max(cells(wall), 1)
    grid[:t, :] = grid[-t:, :] = grid[:, :t] = grid[:, -t:] = True
    doors: list[Door] = []
    clear: list[tuple[int, int]] = []  # door centres (row, col) to keep furniture away

    def door_in(lo: int, hi: int) -> int:
        half = cells(door_width / 2)
        return int(rng.integers(lo + half + t, hi - half - t))

    # a cross wall along x in each wing, with one door each
    split = cells(size * rng.uniform(0.4, 0.6))
    crosses = []
    for lo, hi in ((0, split), (split + t, n)):
        cross = cells(size * rng.uniform(0.35, 0.65))
        crosses.append(cross)
        grid[cross : cross + t, lo:hi] = True
        d = door_in(lo, hi)
        grid[cross : cross + t, d - cells(door_width / 2) : d + cells(door_width / 2)] = False
        doors.append(Door(d * resolution, (cross + t / 2) * resolution, "x", door_width))
        clear.append((cross, d))
    # the long wall along y at x = split, with a door below and one above the cross walls,
    # so that the four rooms form a ring and every door has a detour
    grid[:, split : split + t] = True
    for lo, hi in ((0, min(crosses)), (max(crosses) + t, n)):
        d = door_in(lo, hi)
        grid[d - cells(door_width / 2) : d + cells(door_width / 2), split : split + t] = False
        doors.append(Door((split + t / 2) * resolution, d * resolution, "y", door_width))
        clear.append((d, split))
    # furniture: rectangles at least 1.2 m from every door centre
    placed = 0
    while placed < furniture:
        h, w = cells(rng.uniform(0.4, 1.2)), cells(rng.uniform(0.4, 1.2))
        r, c = int(rng.integers(t, n - t - h)), int(rng.integers(t, n - t - w))
        centre = np.array([r + h / 2, c + w / 2])
        nearest = min(float(np.hypot(*(centre - np.array(p)))) for p in clear) * resolution
        if nearest < 1.2 + max(h, w) * resolution / 2:
            continue
        grid[r : r + h, c : c + w] = True
        placed += 1
    return FloorPlan(grid, resolution, (0.0, 0.0), doors)
