"""The weighted global 2-D cost map (seed 001 §4.1.1, "a cost-map" in configuration space).

A top-down occupancy grid of the home (default 5 cm cells) is turned into traversal costs
for the planners by *inflation*: with the Euclidean distance transform
(:func:`scipy.ndimage.distance_transform_edt`) every cell gets its distance ``d`` to the
nearest obstacle, and

* ``d < robot_radius + safety_margin``: the robot's footprint would touch an obstacle —
  the cell is *lethal* (cost ``inf``), which puts the planners in configuration space;
* ``d < inflation_radius``: a soft cost ``1 + weight · ((R − d) / (R − r))²`` keeps paths
  off walls and doorframes;
* farther away: cost ``1``.

Obstacles are kept in two layers: the *static* map (walls, furniture; from the home) and
the *sensed* layer (what the laser sees now — a moved chair, the person in a doorway).
:meth:`Costmap.update_from_scan` clears the cells along each laser ray and marks its end
point, and returns the cells whose cost changed, which is what D* Lite repairs.  Sensed
obstacles are inflated by the lethal radius only: they are transient, the local planner
keeps its distance from them (the distance utility of §4.1.2), and a soft ring around
each would multiply the cells — and so the D* Lite repair — that one new obstacle
changes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage


def disc_points(centre: np.ndarray, radius: float, count: int = 16) -> np.ndarray:
    """``count`` points on a circle: the outline a laser sees of a person or a post."""
    angles = np.linspace(0.0, 2.0 * np.pi, count, endpoint=False)
    return np.asarray(centre, dtype=float)[:2] + radius * np.c_[np.cos(angles), np.sin(angles)]


@dataclass(frozen=True)
class CostmapOptions:
    """Parameters of the cost map."""

    resolution: float = 0.05  # [m] side of a cell
    #: [m] added to the robot's footprint radius (its URDF base, given to :class:`Costmap`)
    #: for lethal cells: keeps a clear gap for localisation error and the wheels' drift
    safety_margin: float = 0.05
    inflation_radius: float = 0.60  # [m] distance at which the soft cost falls to 0
    inflation_weight: float = 1.0  # [-] soft cost added right outside the lethal zone
    max_range: float = 4.0  # [m] laser rays longer than this clear but do not mark
    static_match: float = 0.10  # [m] hits this close to the static map are the map itself


class Costmap:
    """Occupancy layers and inflated traversal costs on a regular grid.

    Parameters
    ----------
    static
        ``(rows, cols)`` booleans, True where the home's geometry occupies the cell.
        Row ``i`` and column ``j`` cover ``y ∈ [y0 + i·res, y0 + (i+1)·res)`` and
        ``x ∈ [x0 + j·res, …)``.
    origin
        ``(x0, y0)``, world coordinates of the corner of cell ``(0, 0)`` in metres.
    options
        Resolution, safety margin and inflation parameters.
    robot_radius
        Radius [m] of the robot's footprint — the robot description's, e.g.
        :attr:`carebook.home.Robot.footprint_radius` (seed 001 §4.1.1: the cost map is in
        the robot's configuration space).
    """

    def __init__(
        self,
        static: np.ndarray,
        origin: tuple[float, float] = (0.0, 0.0),
        options: CostmapOptions | None = None,
        *,
        robot_radius: float,
    ) -> None:
        self.options = options or CostmapOptions()
        self.robot_radius = float(robot_radius)
        self.static = np.asarray(static, dtype=bool).copy()
        self.sensed = np.zeros_like(self.static)
        self.origin = (float(origin[0]), float(origin[1]))
        #: ``(rows, cols)`` distance [m] from each cell to the nearest static obstacle.
        self.static_distance = self._distance(self.static)
        self._static_cost = self._inflate(self.static_distance)
        self.cost = self._static_cost.copy()

    # -- geometry ----------------------------------------------------------------------

    @property
    def shape(self) -> tuple[int, int]:
        return self.static.shape  # type: ignore[return-value]

    @property
    def resolution(self) -> float:
        return self.options.resolution

    @property
    def occupied(self) -> np.ndarray:
        """Static obstacles and what the laser sees, as one boolean grid."""
        return self.static | self.sensed

    def world_to_cell(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Row and column indices of world points ``(..., 2)`` (not clipped)."""
        xy = np.asarray(xy, dtype=float)
        col = np.floor((xy[..., 0] - self.origin[0]) / self.resolution).astype(np.int64)
        row = np.floor((xy[..., 1] - self.origin[1]) / self.resolution).astype(np.int64)
        return row, col

    def cell_to_world(self, row: np.ndarray, col: np.ndarray) -> np.ndarray:
        """World coordinates ``(..., 2)`` of cell centres."""
        x = self.origin[0] + (np.asarray(col) + 0.5) * self.resolution
        y = self.origin[1] + (np.asarray(row) + 0.5) * self.resolution
        return np.stack([x, y], axis=-1)

    def cell_id(self, xy: np.ndarray) -> int:
        """Flat cell id of one world point; raises ``IndexError`` outside the map."""
        row, col = self.world_to_cell(np.asarray(xy, dtype=float)[:2])
        rows, cols = self.shape
        if not (0 <= row < rows and 0 <= col < cols):
            raise IndexError(f"point {tuple(np.round(xy[:2], 3))} is outside the cost map")
        return int(row) * cols + int(col)

    def cell_centre(self, cells: int | Sequence[int] | np.ndarray) -> np.ndarray:
        """World coordinates of the centre of a flat cell id ``(2,)``, or of each id of a
        path ``(n, 2)``."""
        return self.cell_to_world(*np.divmod(np.asarray(cells), self.shape[1]))

    def inside(self, row: np.ndarray, col: np.ndarray) -> np.ndarray:
        rows, cols = self.shape
        return (row >= 0) & (row < rows) & (col >= 0) & (col < cols)

    def obstacle_points(self, sensed: bool = True) -> np.ndarray:
        """Centres of occupied cells ``(n, 2)``, for KD-trees and the local planner."""
        grid = self.occupied if sensed else self.static
        return self.cell_to_world(*np.nonzero(grid))

    def is_free(self, xy: np.ndarray) -> bool:
        """True when the robot's centre may stand at ``xy`` (inside the map, not lethal)."""
        row, col = self.world_to_cell(np.asarray(xy, dtype=float)[:2])
        return bool(self.inside(row, col)) and bool(np.isfinite(self.cost[row, col]))

    # -- inflation ---------------------------------------------------------------------

    @property
    def lethal_radius(self) -> float:
        """Distance [m] to an obstacle below which a cell is lethal (robot radius + margin)."""
        return self.robot_radius + self.options.safety_margin

    def _distance(self, occupied: np.ndarray) -> np.ndarray:
        """Distance [m] from each cell to the nearest occupied one (``inf`` if none is)."""
        if not occupied.any():
            return np.full(occupied.shape, np.inf)
        return ndimage.distance_transform_edt(~occupied) * self.options.resolution

    def _inflate(self, distance: np.ndarray) -> np.ndarray:
        """Traversal costs from the distance to the nearest obstacle (see the module
        docstring)."""
        o, lethal = self.options, self.lethal_radius
        cost = np.ones(distance.shape)
        if o.inflation_weight > 0:
            reach = max(o.inflation_radius, lethal + 1e-9)
            cost += o.inflation_weight * np.clip((reach - distance) / (reach - lethal), 0, 1) ** 2
        cost[distance < lethal] = np.inf
        return cost

    def _refresh(self) -> tuple[np.ndarray, np.ndarray]:
        """Recompute the costs; return the flat ids and new costs of changed cells."""
        cost = self._static_cost.copy()
        if self.sensed.any():  # sensed obstacles: the lethal zone only
            cost[self._distance(self.sensed) < self.lethal_radius] = np.inf
        changed = np.flatnonzero(cost.ravel() != self.cost.ravel())
        self.cost = cost
        return changed, cost.ravel()[changed]

    # -- sensing -----------------------------------------------------------------------

    def mark(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Mark world points ``(n, 2)`` as sensed obstacles; return changed ``(cells, costs)``."""
        row, col = self.world_to_cell(np.asarray(points, dtype=float).reshape(-1, 2))
        keep = self.inside(row, col)
        self.sensed[row[keep], col[keep]] = True
        return self._refresh()

    def clear_sensed(self) -> tuple[np.ndarray, np.ndarray]:
        """Forget every sensed obstacle; return changed ``(cells, costs)``."""
        self.sensed[:] = False
        return self._refresh()

    def update_from_scan(
        self, sensor_xy: np.ndarray, hits: np.ndarray, hit_mask: np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Integrate one laser scan: clear sensed cells along each ray, mark the end points.

        Parameters
        ----------
        sensor_xy
            World position of the laser ``(2,)``.
        hits
            End point of every ray ``(n, 2)`` in world coordinates.
        hit_mask
            True for rays that hit something (default: all); only hits nearer than
            ``max_range`` and farther than ``static_match`` from the static map mark.

        Returns
        -------
        cells, costs
            Flat ids and new costs of the cells whose cost changed.
        """
        sensor_xy = np.asarray(sensor_xy, dtype=float)[:2]
        hits = np.asarray(hits, dtype=float).reshape(-1, 2)
        length = np.linalg.norm(hits - sensor_xy, axis=1)
        if hit_mask is None:
            hit_mask = np.ones(len(hits), dtype=bool)
        # free space: samples every half cell along each ray, stopping short of the hit
        steps = np.arange(0.0, max(float(length.max(initial=0.0)), 0.0), self.resolution / 2)
        if steps.size:
            frac = steps[None, :] / np.maximum(length[:, None], 1e-9)
            ahead = steps[None, :] < length[:, None] - self.resolution
            along = sensor_xy + frac[..., None] * (hits - sensor_xy)[:, None, :]
            row, col = self.world_to_cell(along[ahead])
            keep = self.inside(row, col)
            self.sensed[row[keep], col[keep]] = False
        hit_mask = np.asarray(hit_mask, dtype=bool) & (length < self.options.max_range)
        row, col = self.world_to_cell(hits[hit_mask])
        keep = self.inside(row, col)
        row, col = row[keep], col[keep]
        new = self.static_distance[row, col] > self.options.static_match  # not a wall again
        self.sensed[row[new], col[new]] = True
        self.sensed &= ~self.static
        return self._refresh()
