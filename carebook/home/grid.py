"""Top-down occupancy grid of a layout, for the robot's navigation.

Seed 001 §3.1: "the 3D map is top-down projected and transformed into a weighted
global 2D cost-map to be used for robot navigation".  Here the projection is exact:
the grid is rasterised from the layout's walls, furniture footprints and closed door
leaves.  ``grid[iy, ix]`` is True where occupied; the centre of cell ``(iy, ix)`` is at
``origin + resolution * (ix + 0.5, iy + 0.5)``.  Inflation by the robot's radius is
left to the navigation skill.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from carebook.home.doors import leaf_box
from carebook.home.layout import Layout


@dataclass(frozen=True)
class OccupancyGrid:
    """A boolean occupancy grid; unpacks as ``grid, origin, resolution``."""

    grid: np.ndarray  # (ny, nx) bool, True = occupied
    origin: tuple[float, float]  # [m] world (x, y) of the corner of cell (0, 0)
    resolution: float  # [m] cell size

    def __iter__(self) -> Iterator:
        return iter((self.grid, self.origin, self.resolution))

    @property
    def shape(self) -> tuple[int, int]:
        return self.grid.shape

    def world_to_cell(self, x: float, y: float) -> tuple[int, int]:
        """``(iy, ix)`` of the cell containing world point ``(x, y)``."""
        return (int(np.floor((y - self.origin[1]) / self.resolution)),
                int(np.floor((x - self.origin[0]) / self.resolution)))

    def cell_to_world(self, iy: int, ix: int) -> tuple[float, float]:
        """World ``(x, y)`` of the centre of cell ``(iy, ix)``."""
        return (self.origin[0] + (ix + 0.5) * self.resolution,
                self.origin[1] + (iy + 0.5) * self.resolution)

    def occupied(self, x: float, y: float) -> bool:
        """True if the point is in an occupied cell (outside the grid counts as occupied)."""
        iy, ix = self.world_to_cell(x, y)
        ny, nx = self.grid.shape
        return not (0 <= iy < ny and 0 <= ix < nx) or bool(self.grid[iy, ix])


def occupancy_grid(layout: Layout, resolution: float = 0.05, closed_doors: list[str] = (),
                   margin: float = 0.5, open_doors: list[str] = ()) -> OccupancyGrid:
    """Rasterise ``layout`` at ``resolution`` [m], grown by ``margin`` [m] on every side.

    ``closed_doors`` fill their gap (as thick as the wall); the leaves of
    ``open_doors`` are drawn where they stand open (:func:`carebook.home.doors.leaf_box`:
    a hinged leaf at right angles to the wall, a sliding one beside the gap).  A door in
    neither list is an empty gap.
    """
    if resolution <= 0:
        raise ValueError("resolution must be positive")
    x0, y0, x1, y1 = layout.bounds(margin)
    nx, ny = int(np.ceil((x1 - x0) / resolution)), int(np.ceil((y1 - y0) / resolution))
    xs = x0 + (np.arange(nx) + 0.5) * resolution
    ys = y0 + (np.arange(ny) + 0.5) * resolution
    gx, gy = np.meshgrid(xs, ys)
    grid = np.zeros((ny, nx), dtype=bool)
    grow = resolution / 2  # a cell is occupied if any part of it overlaps an obstacle
    for wall in layout.wall_segments():
        _fill_rect(grid, gx, gy, wall.center, wall.half_extents[:2], grow)
    for f in layout.furniture.values():
        poly = np.array(f.footprint())
        inside = np.ones_like(grid)
        for (ax, ay), (bx, by) in zip(poly, np.roll(poly, -1, axis=0), strict=True):
            length = float(np.hypot(bx - ax, by - ay))
            inside &= ((bx - ax) * (gy - ay) - (by - ay) * (gx - ax)) / length >= -grow
        grid |= inside
    for name in closed_doors:
        door = layout.doors[name]
        half = (door.width / 2, layout.walls.thickness / 2)
        _fill_rect(grid, gx, gy, door.at, half if door.axis == "x" else half[::-1], grow)
    for name in open_doors:
        leaf = leaf_box(layout, layout.doors[name], True)
        _fill_rect(grid, gx, gy, leaf.center, leaf.half, grow)
    return OccupancyGrid(grid, (float(x0), float(y0)), float(resolution))


def _fill_rect(grid: np.ndarray, gx: np.ndarray, gy: np.ndarray, center: tuple[float, float],
               half: tuple[float, float], grow: float) -> None:
    grid |= ((np.abs(gx - center[0]) < half[0] + grow)
             & (np.abs(gy - center[1]) < half[1] + grow))
