"""The 8-connected grid graph shared by D* Lite and A* (seed 001 §4.1.1).

A cost map becomes a graph whose vertices are cells, named by *flat integer ids*
``cell = row * cols + col``.  Edges join a cell to its eight neighbours; a move costs its
length (``ORTHOGONAL`` = 1000 units per cell side, ``DIAGONAL`` = 1414) times the mean
traversal cost of the two cells, rounded to a whole unit.  Every traversal cost is ≥ 1,
so the octile distance ``1000·max(|Δr|, |Δc|) + 414·min(|Δr|, |Δc|)`` is a consistent
heuristic.  Cells of infinite cost are obstacles.  A diagonal move may not cut a corner:
it is allowed only when both cells it brushes past are free.

Costs are whole numbers (held in floats, exact up to 2⁵³) on purpose: D* Lite compares
keys lexicographically and tests ``rhs(s) = c(s, u) + g_old``; with irrational step
lengths a rounding error of one ulp can break a tie the wrong way and end the search
early.  With integer costs every sum is exact and D* Lite and A* agree to the unit.

The graph is stored as plain Python lists (``neighbours[u][k]``, ``edge_cost[u][k]``)
built once with numpy: the planners' inner loops then index lists instead of calling
functions or allocating, which is what makes a pure-Python D* Lite fast enough on a
200 × 200 grid.  The graph is undirected and its costs symmetric, so ``Pred(u) =
Succ(u)`` in the notation of Koenig & Likhachev (2002).
"""

from __future__ import annotations

import contextlib
import gc
import itertools
import math
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

import numpy as np

#: The eight moves (d_row, d_col): four orthogonal, then four diagonal.
MOVES: tuple[tuple[int, int], ...] = (
    (-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1),
)
ORTHOGONAL = 1000.0  # [cost units] one cell side
DIAGONAL = 1414.0  # [cost units] ≈ √2 · ORTHOGONAL, rounded down (keeps h consistent)
INF = math.inf
_DR = np.array([dr for dr, _ in MOVES])
_DC = np.array([dc for _, dc in MOVES])
_STEP = np.where((_DR != 0) & (_DC != 0), DIAGONAL, ORTHOGONAL)


_BLOCKED_ROW: list[float] = [INF] * len(MOVES)  #: every move blocked (shared, never changed)


def _around(cols: int) -> np.ndarray:
    """Offsets in the flat padded grid (``cols + 2`` wide) of what a move out of a cell
    reads: the cell, the eight end cells, then for each move the cell at ``(dr, 0)`` and
    the cell at ``(0, dc)`` (the two it brushes past)."""
    width = cols + 2
    return np.r_[0, _DR * width + _DC, _DR * width, _DC]


def _no_changes() -> EdgeChanges:
    return EdgeChanges(np.zeros(0, np.int64), np.zeros((0, 8)), np.zeros((0, 8)))


@contextlib.contextmanager
def _collector_paused() -> Iterator[None]:
    """Pause Python's cyclic garbage collector while the adjacency lists are made.

    ``tolist`` of an ``(n, 8)`` array makes ``n`` small lists; every few hundred of them
    start a collection that walks every young object (and, now and then, the whole heap
    of a process that has loaded pybullet and a home): most of the graph's build time.
    Those lists hold numbers only, so they can never form a cycle to collect.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


@dataclass(frozen=True)
class EdgeChanges:
    """Rows of the edge-cost table that changed: ``old[i, k]`` → ``new[i, k]`` for the
    move ``MOVES[k]`` out of ``cells[i]``."""

    cells: np.ndarray  # (m,) int flat ids
    old: np.ndarray  # (m, 8) [cost units]
    new: np.ndarray  # (m, 8) [cost units]

    def __len__(self) -> int:
        return int(self.cells.size)


@dataclass(frozen=True)
class GridPath:
    """A path on the grid: cell ids from start to goal, its cost and the search effort."""

    cells: list[int]
    cost: float  # [cost units] exact integer; ORTHOGONAL per cell side of unit cost
    expanded: int  # vertices taken off the priority queue to find it


class GridGraph:
    """An 8-connected grid of traversal costs, with flat integer cell ids.

    Parameters
    ----------
    cost
        ``(rows, cols)`` traversal cost per cell: ``>= 1`` for free cells, ``inf`` for
        obstacles (see :class:`carebook.skills.navigation.costmap.Costmap`).
    resolution
        Cell side in metres, to convert costs (:meth:`metres`).
    """

    def __init__(self, cost: np.ndarray, resolution: float = 1.0) -> None:
        cost = np.asarray(cost, dtype=float)
        if cost.ndim != 2:
            raise ValueError("cost must be a 2-D array")
        if np.any(cost < 1.0):
            raise ValueError("traversal costs must be >= 1 (or inf for obstacles)")
        self.shape: tuple[int, int] = (int(cost.shape[0]), int(cost.shape[1]))
        self.resolution = float(resolution)
        self.size = cost.size
        self._cost = np.pad(cost, 1, constant_values=INF)  # padded: no bounds checks
        self._cost_flat = self._cost.reshape(-1)  # a view: the same cells, flat
        rows, cols = np.divmod(np.arange(self.size), self.shape[1])
        self._rows_np, self._cols_np = rows, cols
        self._padded_id = (rows + 1) * (self.shape[1] + 2) + cols + 1  # id in _cost_flat
        self._around = _around(self.shape[1])
        self._mark = np.zeros(self.size + 1, dtype=bool)  # scratch of set_costs, + a pad
        #: Row and column of every cell id (lists, for the planners' inner loops).
        self.rows: list[int] = rows.tolist()
        self.cols: list[int] = cols.tolist()
        every = np.arange(self.size)
        self._neighbours = np.stack([self._shift(every, *move) for move in MOVES], axis=1)
        self._edge = self._all_edge_costs()
        with _collector_paused():
            #: ``neighbours[u][k]``: the cell reached from ``u`` by ``MOVES[k]`` (-1 outside).
            self.neighbours: list[list[int]] = self._neighbours.tolist()
            #: ``edge_cost[u][k]``: cost of that move in cost units, ``inf`` if not allowed.
            self.edge_cost: list[list[float]] = self._edge.tolist()
        dr, dc = np.meshgrid(np.arange(self.shape[0]), np.arange(self.shape[1]), indexing="ij")
        lo, hi = np.minimum(dr, dc), np.maximum(dr, dc)
        self._octile = (ORTHOGONAL * hi + (DIAGONAL - ORTHOGONAL) * lo).astype(float)
        #: ``octile[|Δrow|][|Δcol|]``: the heuristic by displacement (see :meth:`octile_from`).
        self.octile: list[list[float]] = self._octile.tolist()
        self._listeners: list[Callable[[EdgeChanges], None]] = []

    def listen(self, callback: Callable[[EdgeChanges], None]) -> None:
        """Call ``callback(changes)`` after every :meth:`set_costs` that changed an edge
        (the door graph keeps itself up to date this way, whoever changes the grid)."""
        self._listeners.append(callback)

    # -- costs -------------------------------------------------------------------------

    @property
    def cost(self) -> np.ndarray:
        """The ``(rows, cols)`` traversal cost grid (a copy)."""
        return self._cost[1:-1, 1:-1].copy()

    def cell_cost(self, cell: int) -> float:
        """Traversal cost of one cell."""
        return float(self._cost[self.rows[cell] + 1, self.cols[cell] + 1])

    def is_free(self, cell: int) -> bool:
        """True when the cell can be entered."""
        return math.isfinite(self.cell_cost(cell))

    def _edge_costs(self, cells: np.ndarray) -> np.ndarray:
        """Costs of the eight moves out of each of ``cells``, shape ``(n, 8)``.

        A move is blocked when its end cell or, for a diagonal, either cell it brushes
        past is an obstacle (for an orthogonal move those two cells are its own ends).
        One gather from the flat padded grid at fixed offsets (a few small numpy calls:
        this runs on every change the robot senses).
        """
        near = self._cost_flat[self._padded_id[cells][:, None] + self._around]
        # (n, 25): the cell, its eight end cells, then the rows and the columns brushed
        out = np.rint(_STEP * (near[:, :1] + near[:, 1:9]) / 2.0)  # [:, :1]: the cell itself
        out[np.isinf(near[:, 9:17]) | np.isinf(near[:, 17:])] = INF
        return out

    def _all_edge_costs(self) -> np.ndarray:
        """:meth:`_edge_costs` of every cell, ``(size, 8)``, from shifted views of the
        padded grid (whole-array slices, no gathers: the same arithmetic, ~5x faster)."""
        pad, (rows, cols) = self._cost, self.shape
        here = pad[1:-1, 1:-1]
        out = np.empty((rows, cols, len(MOVES)))
        for k, (dr, dc) in enumerate(MOVES):
            there = pad[1 + dr : 1 + dr + rows, 1 + dc : 1 + dc + cols]
            out[:, :, k] = np.rint(_STEP[k] * (here + there) / 2.0)
            brushed = (np.isinf(pad[1 + dr : 1 + dr + rows, 1 : 1 + cols])
                       | np.isinf(pad[1 : 1 + rows, 1 + dc : 1 + dc + cols]))
            out[:, :, k][brushed] = INF
        return out.reshape(self.size, len(MOVES))

    def set_costs(self, cells: Iterable[int], costs: Iterable[float] | float) -> EdgeChanges:
        """Change cell costs; return the old and new edge costs of every changed row.

        An edge's cost depends on its two end cells and, for a diagonal, on the two
        cells it brushes past; so a change at ``c`` touches the edges of ``c`` and of
        its eight neighbours, and only those are recomputed.  The result lets D* Lite
        visit exactly the directed edges whose cost changed.
        """
        cells = np.asarray(cells if isinstance(cells, np.ndarray) else list(cells),
                           dtype=np.int64).reshape(-1)
        if cells.size == 0:
            return _no_changes()
        new = np.asarray(costs, dtype=float)
        if new.shape != cells.shape:
            new = np.broadcast_to(new, cells.shape)
        if (new < 1.0).any():
            raise ValueError("traversal costs must be >= 1 (or inf for obstacles)")
        at = self._padded_id[cells]
        changed = self._cost_flat[at] != new
        if not changed.all():
            if not changed.any():
                return _no_changes()
            cells, at, new = cells[changed], at[changed], new[changed]
        self._cost_flat[at] = new
        mark = self._mark  # (all False between calls)
        mark[cells] = True
        mark[self._neighbours[cells]] = True  # (-1, outside the grid: the pad entry)
        mark[-1] = False
        touched = np.flatnonzero(mark)
        mark[touched] = False
        fresh = self._edge_costs(touched)
        stale = self._edge[touched]
        differs = (fresh != stale).any(axis=1)
        if not differs.all():
            touched, fresh, stale = touched[differs], fresh[differs], stale[differs]
        self._edge[touched] = fresh
        # the adjacency lists: rows of a cell inside an obstacle share one list of ∞
        # (rows are replaced, never changed in place; making 8 floats per row was most
        # of the time of a change)
        blocked = np.isinf(fresh).all(axis=1)
        edge_cost = self.edge_cost
        for u in touched[blocked].tolist():
            edge_cost[u] = _BLOCKED_ROW
        partial = ~blocked
        for u, row in zip(touched[partial].tolist(), fresh[partial].tolist(), strict=True):
            edge_cost[u] = row
        changes = EdgeChanges(touched, stale, fresh)
        for callback in self._listeners:
            callback(changes)
        return changes

    def edge_rows(self, cells: np.ndarray) -> np.ndarray:
        """``(m, 8)`` current costs of the eight moves out of ``cells`` (a copy)."""
        return self._edge[np.asarray(cells, dtype=np.int64)].copy()

    def edge_flat(self, positions: np.ndarray) -> np.ndarray:
        """Current costs of moves named by ``cell * 8 + k`` (``k`` indexes :data:`MOVES`)."""
        return self._edge.reshape(-1)[positions]

    def cost_flat(self, cells: np.ndarray) -> np.ndarray:
        """Traversal costs of ``cells`` (flat ids) as an array."""
        return self._cost_flat[self._padded_id[np.asarray(cells, dtype=np.int64)]]

    def neighbour_ids(self, cells: np.ndarray) -> np.ndarray:
        """``(m, 8)`` neighbour ids of ``cells`` (``-1`` outside the grid)."""
        return self._neighbours[cells]

    def _shift(self, cells: np.ndarray, dr: int, dc: int) -> np.ndarray:
        """Ids of the cells at ``(dr, dc)`` from ``cells``; ``-1`` outside the grid."""
        r, c = self._rows_np[cells] + dr, self._cols_np[cells] + dc
        inside = (r >= 0) & (r < self.shape[0]) & (c >= 0) & (c < self.shape[1])
        return np.where(inside, r * self.shape[1] + c, -1)

    # -- geometry ----------------------------------------------------------------------

    def cell_id(self, row: int, col: int) -> int:
        """Flat id of ``(row, col)``; raises ``IndexError`` outside the grid."""
        if not (0 <= row < self.shape[0] and 0 <= col < self.shape[1]):
            raise IndexError(f"cell ({row}, {col}) is outside the {self.shape} grid")
        return int(row) * self.shape[1] + int(col)

    def h(self, a: int, b: int) -> float:
        """Octile distance between two cells (cost units), see :meth:`octile_from`."""
        return self.octile[abs(self.rows[a] - self.rows[b])][abs(self.cols[a] - self.cols[b])]

    def octile_from(self, cell: int) -> list[float]:
        """Octile distance (cost units) from ``cell`` to every cell, as a list by id.

        ``h(a, b) = ORTHOGONAL·max(|Δr|, |Δc|) + (DIAGONAL − ORTHOGONAL)·min(|Δr|, |Δc|)``
        is the cost of the cheapest 8-connected path on an obstacle-free grid of unit
        costs, hence admissible and consistent here.
        """
        dr = np.abs(self._rows_np - self.rows[cell])
        dc = np.abs(self._cols_np - self.cols[cell])
        return self._octile[dr, dc].tolist()

    def metres(self, cost: float) -> float:
        """A cost in units as metres of unit-cost travel (``cost · resolution / 1000``)."""
        return cost * self.resolution / ORTHOGONAL

    def path_cost(self, cells: list[int]) -> float:
        """Sum of edge costs along a path of adjacent cells (``inf`` if not a path)."""
        total = 0.0
        for u, v in itertools.pairwise(cells):
            try:
                k = self.neighbours[u].index(v)
            except ValueError:
                return INF
            total += self.edge_cost[u][k]
        return total
