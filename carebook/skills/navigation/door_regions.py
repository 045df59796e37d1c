"""One room of the door graph: exact shortest-path trees from its gates (seed 001 §4.1.1).

A *region* is an 8-connected component of the free cells that are not gates, together
with the gate cells that border it (:mod:`~.door_graph` explains why this cut is exact).
For every gate of the region it keeps the shortest-path tree over the region's cells —
distances and predecessors, computed in C by :func:`scipy.sparse.csgraph.dijkstra` — on
the edge costs of a *base* snapshot (the home as built).  From these trees come the exact
gate-to-gate costs of the room (the door graph's edges, HPA*'s "intra-edges", Botea,
Müller & Schaeffer 2004) and, by a look-up, the cost from any cell of the room to each
of its gates.

When cells change, a tree is not recomputed unless the change can alter what it is asked
for — the rule of incremental single-source shortest paths (Ramalingam & Reps 1996),
applied against the base snapshot:

* an edge that got *dearer* matters only if it is a tree edge (``pred[v] = u``); then the
  cells below it (its subtree) may be stale, nothing else is.  A gate-to-gate cost stays
  exact when its tree path holds no such edge; one whose path crosses the change keeps
  its old cost as a *lower bound* until a route needs it (:meth:`Region.make_exact`) —
  lazy edge evaluation, as in lazy PRM (Bohlin & Kavraki 2000).  A closed door makes
  its own gates impassable (``∞``, exact, without search);
* an edge that got *cheaper* matters if it relaxes the tree
  (``dist[u] + c_new(u, v) < dist[v]``); then the tree is recomputed at once (its old
  costs bound nothing).

Recomputed trees are *overrides*, valid until the region changes again; when every
change is undone (the person leaves the doorway) the base trees are exact again and no
search is needed at all.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from carebook.skills.navigation.grid_graph import INF, GridGraph

NO_PRED = -9999  #: scipy's predecessor of a source or of an unreachable cell


@dataclass
class Tree:
    """A shortest-path tree over a region's cells (local indices)."""

    dist: np.ndarray  # (n,) [cost units]
    pred: np.ndarray  # (n,) local index of the predecessor, NO_PRED for none
    exact: bool  # False: a base tree with stale subtrees (check paths against ``hits``)


class Region:
    """The cells of one room and the trees from its gates (see the module docstring).

    Parameters
    ----------
    graph
        The grid; its current edge costs are the region's base snapshot.
    cells
        Global ids of the region's nodes: interior cells, then bordering gate cells.
    sources
        Global ids of its gates (a subset of ``cells``).
    """

    def __init__(self, graph: GridGraph, cells: np.ndarray, sources: np.ndarray) -> None:
        self.graph = graph
        self.cells = np.asarray(cells, dtype=np.int64)
        self.local_of = np.full(graph.size, -1, dtype=np.int64)
        self.local_of[self.cells] = np.arange(self.cells.size)
        self.gates = np.asarray(sources, dtype=np.int64)
        self.src = self.local_of[self.gates]  # (S,) local index of each gate
        n = self.cells.size
        nbr = graph.neighbour_ids(self.cells)  # (n, 8)
        inside = (nbr >= 0) & (self.local_of[np.where(nbr >= 0, nbr, 0)] >= 0)
        rows, ks = np.nonzero(inside)
        self.entry_row = rows  # local u of each CSR entry (rows sorted: CSR order)
        self.entry_pos = self.cells[rows] * 8 + ks  # flat index into the (size, 8) edges
        cols = self.local_of[nbr[rows, ks]]
        self.base = graph.edge_rows(self.cells)[rows, ks]
        indptr = np.r_[0, np.cumsum(np.bincount(rows, minlength=n))]
        self.base_matrix = csr_matrix((self.base.copy(), cols, indptr), shape=(n, n))
        self.matrix = csr_matrix((self.base.copy(), cols, indptr), shape=(n, n))
        self.differs = np.zeros(0, dtype=np.int64)  # CSR entries that differ from base
        self.version = 0  # bumped whenever the region's costs change
        self.settled = 0  # cells settled by searches so far (the work figure)
        self.trace: list[int] | None = None  # a list: the cells searches settle go in
        self.n_gates = self.gates.size
        self.extra: int | None = None
        self.overrides: dict[int, Tree] = {}
        self._gate_trees = self._search(self.src, base=True)
        self._sources_changed()

    def set_extra(self, cell: int | None) -> None:
        """Make ``cell`` (the goal) a source after the gates, or drop the extra source."""
        if cell == self.extra:
            return
        self.extra = cell
        self.gates = self.gates[: self.n_gates]
        if cell is not None:
            self.gates = np.r_[self.gates, cell]
        self.src = self.local_of[self.gates]
        self._sources_changed()

    def _sources_changed(self) -> None:
        dist, pred = self._gate_trees
        if self.extra is not None:
            more = self._search(self.src[self.n_gates:], base=True)
            dist, pred = np.vstack([dist, more[0]]), np.vstack([pred, more[1]])
        self.base_dist, self.base_pred = dist, pred
        self._index_paths(self._gate_paths())
        self.hits = np.zeros((self.gates.size, self.cells.size + 1), dtype=bool)  # + pad
        self.relax = np.zeros(self.gates.size, dtype=bool)
        self.version += 1
        self._analyse()

    # -- searches ----------------------------------------------------------------------

    def _search(self, sources: np.ndarray, base: bool = False
                ) -> tuple[np.ndarray, np.ndarray]:
        """Dijkstra from local ``sources`` over the current (or the base) costs, in C."""
        if sources.size == 0:
            n = self.cells.size
            return np.zeros((0, n)), np.zeros((0, n), dtype=np.int64)
        dist, pred = dijkstra(self.base_matrix if base else self.matrix, directed=True,
                              indices=sources, return_predecessors=True)
        self.settled += int(np.isfinite(dist).sum())
        if self.trace is not None:  # the grid cells these searches settled
            self.trace.extend(int(c) for c in self.cells[np.isfinite(dist).any(axis=0)])
        return dist, pred.astype(np.int64)

    def tree_from(self, cell: int) -> Tree:
        """A tree from any cell of the region on the current costs (one C search)."""
        dist, pred = self._search(np.array([self.local_of[cell]]))
        return Tree(dist[0], pred[0], True)

    def _index_paths(self, paths: np.ndarray) -> None:
        """Which gate-to-gate paths pass through each cell: ``on_path[a, cell]`` has bit
        ``b`` set when the base path from gate ``a`` to gate ``b`` enters ``cell`` (with
        more than 64 sources, the padded ``paths`` array is kept and gathered instead)."""
        s, n = self.gates.size, self.cells.size
        self.paths = paths
        self.on_path = None
        if 0 < s <= 64:
            steps, a, b = np.nonzero(paths < n)
            on_path = np.zeros((s, n), dtype=np.uint64)
            bits = np.left_shift(np.uint64(1), b.astype(np.uint64))
            np.bitwise_or.at(on_path, (a, paths[steps, a, b]), bits)
            self.on_path = on_path

    def _crossed(self, a: np.ndarray, v: np.ndarray) -> np.ndarray:
        """``(S, S)`` True where the base path from gate ``a`` to gate ``b`` enters a cell
        below a dearer edge of ``a``'s tree (``hits`` given as index pairs ``a, v``)."""
        s = self.gates.size
        if self.on_path is None:
            return self.hits[np.arange(s)[None, :, None], self.paths].any(axis=0)
        words = np.zeros(s, dtype=np.uint64)
        if a.size:  # ``a`` is sorted (np.nonzero's row order): OR each run of one gate
            starts = np.flatnonzero(np.r_[True, a[1:] != a[:-1]])
            words[a[starts]] = np.bitwise_or.reduceat(self.on_path[a, v], starts)
        bits = np.left_shift(np.uint64(1), np.arange(s, dtype=np.uint64))
        return (words[:, None] & bits[None, :]) != 0

    def _gate_paths(self) -> np.ndarray:
        """``(L, S, S)`` local cells on the base tree path from gate ``a`` to gate ``b``
        (walked from ``b`` up to ``a``, padded with ``n``, the hit mask's pad column)."""
        n, s = self.cells.size, self.gates.size
        if s == 0:
            return np.zeros((0, 0, 0), dtype=np.int64)
        cur = np.broadcast_to(self.src[None, :], (s, s)).copy()  # walkers at gate b
        rows = np.broadcast_to(np.arange(s)[:, None], (s, s))
        steps = []
        alive = self.base_pred[rows, cur] >= 0
        while alive.any():
            steps.append(np.where(alive, cur, n))
            cur = np.where(alive, self.base_pred[rows, cur], cur)
            alive = self.base_pred[rows, cur] >= 0
        return np.array(steps, dtype=np.int64).reshape(-1, s, s)

    # -- changes -----------------------------------------------------------------------

    def refresh(self, touched: np.ndarray) -> bool:
        """Fold the costs of the ``touched`` cells' edges in; return True if any changed.

        Recomputes what the module docstring says must be: the trees whose gate-to-gate
        costs may have moved.  The rest keep their base trees, flagged not exact where a
        dearer tree edge lies below them (:meth:`tree` callers check their paths).
        """
        local = self.local_of[touched]
        rows = local[local >= 0]
        indptr = self.matrix.indptr
        first, count = indptr[rows], indptr[rows + 1] - indptr[rows]
        ends = np.cumsum(count)
        mark = np.zeros(self.entry_row.size, dtype=bool)
        total = int(ends[-1]) if ends.size else 0
        mark[np.repeat(first - ends + count, count) + np.arange(total)] = True
        mark[self.differs] = True
        pos = np.flatnonzero(mark)
        now = self.graph.edge_flat(self.entry_pos[pos])
        if np.array_equal(now, self.matrix.data[pos]):
            return False
        self.matrix.data[pos] = now
        self.differs = pos[now != self.base[pos]]
        self.version += 1
        self._analyse()
        return True

    def _analyse(self) -> None:
        """Hits and relaxations of every base tree against the current costs, then the
        gate-to-gate table (recomputing the trees that must be)."""
        self.overrides.clear()
        old, new = self.base[self.differs], self.matrix.data[self.differs]
        u, v = self.entry_row[self.differs], self.matrix.indices[self.differs]
        dearer, cheaper = new > old, new < old
        self.hits = np.zeros((self.gates.size, self.cells.size + 1), dtype=bool)  # + pad
        on_tree = self.base_pred[:, v[dearer]] == u[dearer]  # (S, m)
        a, j = np.nonzero(on_tree)
        self._hit_pairs = (a, v[dearer][j])
        self.hits[self._hit_pairs] = True
        self.stale = np.zeros(self.gates.size, dtype=bool)
        self.stale[a] = True
        du, dv = self.base_dist[:, u[cheaper]], self.base_dist[:, v[cheaper]]
        self.relax = np.any(du + new[cheaper] < dv, axis=1)
        self.table = self._table()

    def _blocked(self) -> np.ndarray:
        """``(S,)`` True for gates that cannot be entered now (a closed door)."""
        return ~np.isfinite(self.graph.cost_flat(self.gates))

    def _table(self) -> np.ndarray:
        """``(S, S)`` gate-to-gate costs inside the region (``∞``: no way), each exact or
        a lower bound (``self.exact``): an entry whose base path crosses a dearer edge
        keeps its old cost, a lower bound, until :meth:`make_exact` redoes its tree
        (lazy evaluation: only the entries a shortest path uses are ever checked).  A
        tree an edge got cheaper on is redone at once: its old costs bound nothing."""
        blocked = self._blocked()
        table = self.base_dist[:, self.src].copy()
        exact = np.ones(table.shape, dtype=bool)
        if self.differs.size:
            exact = ~(self._crossed(*self._hit_pairs) & ~blocked[None, :])
            redo = np.flatnonzero(self.relax & ~blocked)
            dist, pred = self._search(self.src[redo])
            for i, a in enumerate(redo.tolist()):
                self.overrides[a] = Tree(dist[i], pred[i], True)
                table[a], exact[a] = dist[i][self.src], True
        self.exact = exact
        table[blocked, :] = INF
        table[:, blocked] = INF
        exact[blocked, :] = exact[:, blocked] = True
        np.fill_diagonal(table, 0.0)
        return self._symmetric(table)

    def _symmetric(self, table: np.ndarray) -> np.ndarray:
        """One cost per pair: the exact one if either direction is exact, else the
        larger of the two lower bounds."""
        exact, swapped = self.exact, self.exact.T
        both = np.maximum(table, table.T)
        return np.where(exact, table, np.where(swapped, table.T, both))

    def entry_exact(self, a: int, b: int) -> bool:
        """True when the cost between gates ``a`` and ``b`` is exact (either way)."""
        return bool(self.exact[a, b] or self.exact[b, a])

    def make_exact(self, a: int) -> None:
        """Redo gate ``a``'s tree on the current costs: its entries become exact."""
        row = self.exact_tree(a).dist[self.src].copy()
        blocked = self._blocked()
        row[blocked] = INF
        row[a] = 0.0
        raw = self.table.copy()
        raw[a], self.exact[a] = row, True
        self.table = self._symmetric(raw)
        self.version += 1

    def leg(self, a: int, b: int, cell_a: int) -> list[int]:
        """Global cells from gate ``a`` (at ``cell_a``) to gate ``b`` along an exact tree."""
        if self.exact[b, a]:
            return self.walk(self.tree(b), cell_a)
        return self.walk(self.tree(a), int(self.gates[b]))[::-1]

    def tree(self, a: int) -> Tree:
        """The tree of gate ``a``: an override if one was computed, else the base tree
        (exact if no dearer edge lies on it)."""
        if a in self.overrides:
            return self.overrides[a]
        return Tree(self.base_dist[a], self.base_pred[a], not self.stale[a])

    def exact_tree(self, a: int) -> Tree:
        """The tree of gate ``a`` recomputed on the current costs if it was stale."""
        tree = self.tree(a)
        if not tree.exact:
            dist, pred = self._search(self.src[[a]])
            tree = self.overrides[a] = Tree(dist[0], pred[0], True)
        return tree

    def walk(self, tree: Tree, cell: int, a: int | None = None) -> list[int] | None:
        """Global cells from ``cell`` up ``tree`` to its root; ``None`` if the walk meets
        a cell below a dearer edge of gate ``a``'s base tree (a stale part)."""
        pred, hits = tree.pred, (self.hits[a] if a is not None else None)
        x = int(self.local_of[cell])
        out = [x]
        while pred[x] >= 0:
            if hits is not None and hits[x]:
                return None
            x = int(pred[x])
            out.append(x)
        return self.cells[out].tolist()
