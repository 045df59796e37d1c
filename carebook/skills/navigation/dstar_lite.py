"""D* Lite, the global path planner of RAMCIP (seed 001 §4.1.1).

S. Koenig and M. Likhachev, "D* Lite", AAAI 2002 — the *optimized* version (their
Figure 4).  D* Lite searches backwards, from the goal to the robot, so that when the
robot moves and cells change only the part of the search that they invalidate is
repaired; the path from the robot's new cell is then read off the ``g`` values.

Names follow the paper's pseudocode: ``g`` and ``rhs`` (one-step look-ahead values),
``km`` (the key modifier that keeps old priorities valid after the robot moves),
``calculate_key``, ``update_vertex``, ``compute_shortest_path``; ``U`` is the priority
queue.  The queue is a binary heap (``heapq``) with *lazy deletion*: ``queued[s]`` holds
the one heap entry of ``s`` that is current, and stale entries are skipped when they
surface — so U.Remove is O(1), U.Update one O(log n) push and U.Top amortised O(log n).
The heuristic is the octile distance (consistent on the 8-connected :class:`GridGraph`),
looked up in a table by the displacement from ``s_start``.  ``Pred(s) = Succ(s)``
because the graph is undirected.

Three savings of work keep the result the paper's, to the path: in a raise wave a cell
that loses its support is recomputed once, when it reaches the top of U (*lazy rhs*,
:meth:`DStarLite.compute_shortest_path`); the path read-out reuses the steps of the
last path that no change reached (:meth:`DStarLite.extract_path`); and U's stale
entries are dropped when it has doubled.
"""

from __future__ import annotations

import heapq
import itertools
from collections.abc import Iterable
from operator import add

import numpy as np

from carebook.skills.navigation.grid_graph import INF, EdgeChanges, GridGraph, GridPath

Key = tuple[float, float]


class DStarLite:
    """Incremental shortest paths from a moving ``s_start`` to a fixed ``s_goal``.

    Parameters
    ----------
    graph
        The grid; D* Lite changes it through :meth:`update_costs`.
    start, goal
        Flat cell ids of the robot and of the goal.

    Examples
    --------
    >>> planner = DStarLite(graph, start, goal)
    >>> path = planner.plan()                 # first search
    >>> planner.move_to(path.cells[5])        # the robot moved ...
    >>> planner.update_costs(cells, INF)      # ... and saw new obstacles
    >>> path = planner.plan()                 # repaired, not replanned
    """

    def __init__(self, graph: GridGraph, start: int, goal: int) -> None:
        self.graph = graph
        self.s_start = start
        self.s_goal = goal
        self.s_last = start
        self.expanded = 0  # vertices expanded since the last plan()
        self.trace: list[int] | None = None  # a list: every expanded vertex is appended
        self.rekeyed = 0  # vertices whose key was found out of date at U's top, ditto
        self.initialize()

    # -- the paper's procedures --------------------------------------------------------

    def initialize(self) -> None:
        """``Initialize()``: empty queue, ``km = 0``, ``g = rhs = ∞``, ``rhs(goal) = 0``."""
        n = self.graph.size
        self.U: list[tuple[float, float, int]] = []
        self.queued: list[tuple[float, float, int] | None] = [None] * n
        self.km = 0.0
        self.g: list[float] = [INF] * n
        self.rhs: list[float] = [INF] * n
        #: 1 where ``rhs`` is only a lower bound, to be recomputed (lazy rhs, see
        #: :meth:`compute_shortest_path`); such a vertex is always queued.
        self.dirty = bytearray(n)
        self._compact_at = 1024  # len(U) at which stale entries are dropped (_compact)
        self._dirty_np = np.frombuffer(self.dirty, dtype=np.uint8)  # the same bytes
        # what extract_path may reuse: the last path's steps, and since it was read the
        # vertices whose g changed and the cells whose edges changed
        self._steps: dict[int, int] = {}
        self._g_changed: list[int] = []
        self._rows_changed: set[int] = set()
        self.rhs[self.s_goal] = 0.0
        self._insert(self.s_goal, self.calculate_key(self.s_goal))

    def calculate_key(self, s: int) -> Key:
        """``[min(g, rhs) + h(s_start, s) + km ; min(g, rhs)]``.

        ``h`` is the octile distance, looked up by the displacement from ``s_start``.
        """
        g, rhs = self.g[s], self.rhs[s]
        m = g if g < rhs else rhs
        graph, start = self.graph, self.s_start
        h = graph.octile[abs(graph.rows[s] - graph.rows[start])][
            abs(graph.cols[s] - graph.cols[start])]
        return (m + h + self.km, m)

    def update_vertex(self, u: int) -> None:
        """Queue ``u`` with a fresh key if locally inconsistent, else take it out of U."""
        if self.g[u] != self.rhs[u]:
            self._insert(u, self.calculate_key(u))
        else:
            self.queued[u] = None  # lazy U.Remove

    def compute_shortest_path(self) -> None:
        """``ComputeShortestPath()``: expand until ``s_start`` is locally consistent.

        The loop is the paper's optimized one (their Figure 4), with the queue operations
        written out and ``calculate_key`` / ``update_vertex`` inlined (the same formula as
        :meth:`calculate_key`; a call per key was a third of a repair).  Two more savings
        of work that cannot change the result:

        * a predecessor whose ``rhs`` does not change is left alone, and a vertex whose key
          *rises* while it is queued keeps its entry: a queued key only has to be a lower
          bound, because a key found out of date at the top of U is refreshed there
          (``k_old < k_new``, the paper's U.Update);
        * **lazy rhs** in the raise wave: when ``g(u)`` rises to ∞, a predecessor ``s``
          whose ``rhs`` came through ``u`` is not recomputed at once (``min`` over its
          eight successors), only marked ``dirty`` — its stored ``rhs`` is then a lower
          bound of the true one, and its key a lower bound too — and recomputed once
          when it reaches the top of U.  In a raise wave most cells lose their support
          several times (on the apartment's blobs ~4 recomputations per cell, three of
          them wasted).  A lowered neighbour that beats the bound sets ``rhs`` exactly
          (``min(old, new) = new``); ``s_start``'s ``rhs`` is always kept exact, since
          the stopping test reads it.

        The loops over a vertex's eight moves use ``zip`` without ``strict=`` (the rows of
        :class:`GridGraph` are always eight long): the keyword costs about as much as the
        loop's body.
        """
        U, queued, g, rhs = self.U, self.queued, self.g, self.rhs  # noqa: N806 (paper's U)
        dirty = self.dirty
        graph = self.graph
        neighbours, edge_cost = graph.neighbours, graph.edge_cost
        rows, cols, octile = graph.rows, graph.cols, graph.octile
        km, start, goal = self.km, self.s_start, self.s_goal
        r0, c0 = rows[start], cols[start]  # h(s_start, s) = octile[|Δrow|][|Δcol|]
        g_of = g.__getitem__
        heappush, heappop, heapreplace = heapq.heappush, heapq.heappop, heapq.heapreplace
        if dirty[start]:  # the robot moved onto a cell left dirty by the last search
            self._make_exact(start)
        expanded = rekeyed = 0
        trace = self.trace
        g_changed = self._g_changed.append
        while U:
            top = U[0]
            u = top[2]
            if queued[u] is not top:  # a stale entry: lazily deleted
                heappop(U)
                continue
            k_old = top[0]
            g_start, rhs_start = g[start], rhs[start]
            m = g_start if g_start < rhs_start else rhs_start
            if not (k_old < m + km or (k_old == m + km and top[1] < m)) and (
                rhs_start <= g_start
            ):
                break  # U.TopKey() >= CalculateKey(s_start) and s_start consistent
            if dirty[u]:  # its rhs is a lower bound: make it exact first
                dirty[u] = 0
                rhs[u] = min(map(add, edge_cost[u], map(g_of, neighbours[u])))
                if g[u] == rhs[u]:  # consistent after all: U.Remove(u)
                    queued[u] = None
                    heappop(U)
                    continue
            g_u, rhs_u = g[u], rhs[u]
            m = g_u if g_u < rhs_u else rhs_u
            k1 = m + octile[abs(rows[u] - r0)][abs(cols[u] - c0)] + km  # CalculateKey(u)
            if k_old < k1 or (k_old == k1 and top[1] < m):  # k_old < k_new: U.Update
                entry = (k1, m, u)
                queued[u] = entry
                heapreplace(U, entry)
                rekeyed += 1
                continue
            expanded += 1
            g_changed(u)
            if trace is not None:
                trace.append(u)
            if g_u > rhs_u:  # locally overconsistent: settle g(u) = rhs(u)
                g[u] = rhs_u
                queued[u] = None
                heappop(U)
                for s, c in zip(neighbours[u], edge_cost[u]):  # noqa: B905 (see docstring)
                    candidate = c + rhs_u  # c(s, u) + g(u); never improves rhs(goal) = 0
                    if candidate < rhs[s]:  # (exact even if s was dirty: see above)
                        rhs[s] = candidate
                        dirty[s] = 0
                        g_s = g[s]
                        if g_s != candidate:  # UpdateVertex(s), inlined
                            m = g_s if g_s < candidate else candidate
                            entry = (m + octile[abs(rows[s] - r0)][abs(cols[s] - c0)] + km,
                                     m, s)
                            queued[s] = entry
                            heappush(U, entry)
                        else:
                            queued[s] = None
            else:  # locally underconsistent: g(u) = ∞ and repair its predecessors
                g_old = g_u
                g[u] = INF
                for s, c in zip(neighbours[u], edge_cost[u]):  # noqa: B905 (see docstring)
                    if rhs[s] != c + g_old or c == INF or s == goal or dirty[s]:
                        continue  # rhs(s) did not come through u (or is redone anyway)
                    if s == start:
                        self._make_exact(s)
                        continue
                    dirty[s] = 1  # rhs(s) is now a lower bound, its queued key too
                    if queued[s] is None:
                        m = g[s] if g[s] < rhs[s] else rhs[s]
                        entry = (m + octile[abs(rows[s] - r0)][abs(cols[s] - c0)] + km, m, s)
                        queued[s] = entry
                        heappush(U, entry)
                # s = u: rhs(u) does not depend on g(u) (no self-loops); u is still U's
                # top, so its entry is replaced in place (or dropped: g = rhs = ∞)
                if rhs_u == INF:
                    queued[u] = None
                    heappop(U)
                else:
                    entry = (rhs_u + octile[abs(rows[u] - r0)][abs(cols[u] - c0)] + km,
                             rhs_u, u)
                    queued[u] = entry
                    heapreplace(U, entry)
        self.expanded += expanded
        self.rekeyed += rekeyed

    def _make_exact(self, s: int) -> None:
        """``rhs(s) = min_{s' ∈ Succ(s)} (c(s, s') + g(s'))`` now, then UpdateVertex(s)
        (a queued key that is still a lower bound is kept)."""
        g, rhs = self.g, self.rhs
        self.dirty[s] = 0
        if s == self.s_goal:
            return
        graph = self.graph
        value = min(map(add, graph.edge_cost[s], map(g.__getitem__, graph.neighbours[s])))
        rhs[s] = value
        if g[s] == value:
            self.queued[s] = None
            return
        k1, k2 = self.calculate_key(s)
        q = self.queued[s]
        if q is None or not (q[0] < k1 or (q[0] == k1 and q[1] <= k2)):
            self._insert(s, (k1, k2))

    def _insert(self, s: int, key: Key) -> None:
        entry = (key[0], key[1], s)
        self.queued[s] = entry
        heapq.heappush(self.U, entry)

    # -- the robot's side of Main() ----------------------------------------------------

    def move_to(self, cell: int) -> None:
        """The robot is now at ``cell`` (``s_start`` changes; ``km`` on the next repair)."""
        self.s_start = cell

    def update_costs(self, cells: Iterable[int], costs: Iterable[float] | float) -> int:
        """New cell costs were sensed: update the edges and their ``rhs``; return how many
        directed edges changed.  Call :meth:`plan` afterwards for the repaired path.

        This is the paper's loop "for all directed edges (u, v) with changed edge costs",
        done for all edges at once with numpy (it is the one step whose work grows with
        the size of the change): for each ``u``, if its ``rhs`` came through an edge that
        got dearer, ``rhs(u) = min_{s'} (c(u, s') + g(s'))``; otherwise ``rhs(u) =
        min(rhs(u), c_new(u, v) + g(v))`` over the edges that got cheaper.  Then
        ``UpdateVertex(u)`` for every ``u`` whose ``rhs`` changed.
        """
        return self.apply_changes(self.graph.set_costs(cells, costs))

    def apply_changes(self, changes: EdgeChanges) -> int:
        """The second half of :meth:`update_costs`: fold edge changes already made to the
        grid (:meth:`GridGraph.set_costs`' result) into ``rhs`` and ``U``."""
        if not len(changes):
            return 0
        self._rebase()
        g, rhs, queued = self.g, self.rhs, self.queued
        # a cell cut off from all its neighbours (inside a new obstacle) is consistent at
        # g = rhs = ∞ at once: nothing reaches it, so its g matters to no one
        # (their g is reset only after the others' g(v) are read: an rhs that came
        # through them must still be recognised as lost)
        isolated = np.isinf(changes.new).all(axis=1) & (changes.cells != self.s_goal)
        keep = ~isolated
        u, old, new = changes.cells[keep], changes.old[keep], changes.new[keep]
        v = self.graph.neighbour_ids(u).ravel().tolist()
        g_v = np.fromiter(map(g.__getitem__, v), float, count=len(v)).reshape(-1, 8)
        rhs_u = np.fromiter(map(rhs.__getitem__, u.tolist()), float, count=u.size)
        self._rows_changed.update(changes.cells.tolist())
        cut_off = changes.cells[isolated].tolist()
        self._g_changed.extend(cut_off)
        for s in cut_off:
            g[s] = rhs[s] = INF
            queued[s] = None
        through_new = new + g_v  # c_new(u, v) + g(v)
        recompute = self._dirty_np[u] != 0  # a lower bound (lazy rhs): recomputed, queued
        recompute |= ((new > old) & (old + g_v == rhs_u[:, None])).any(axis=1)  # lost best
        best_cheaper = np.where(new < old, through_new, INF).min(axis=1)
        rhs_new = np.where(recompute, through_new.min(axis=1), np.minimum(rhs_u, best_cheaper))
        rhs_new[u == self.s_goal] = 0.0
        self._dirty_np[changes.cells] = 0
        moved = np.flatnonzero((rhs_new != rhs_u) | recompute)
        rows, cols, octile = self.graph.rows, self.graph.cols, self.graph.octile
        r0, c0, km = rows[self.s_start], cols[self.s_start], self.km
        for s, value in zip(u[moved].tolist(), rhs_new[moved].tolist(), strict=True):
            rhs[s] = value
            g_s = g[s]
            if g_s != value:  # UpdateVertex(s), inlined: a fresh key
                m = g_s if g_s < value else value
                entry = (m + octile[abs(rows[s] - r0)][abs(cols[s] - c0)] + km, m, s)
                queued[s] = entry
                heapq.heappush(self.U, entry)
            else:
                queued[s] = None
        return int(np.count_nonzero(changes.new != changes.old))

    def _compact(self) -> None:
        """Drop U's stale entries (lazy deletion leaves them; a raise wave leaves many)
        and re-heapify.  Done when U has doubled since the last time (amortised O(1) a
        push); it changes no result — current entries are ordered by ``(k1, k2, s)``,
        a total order — but every later heap operation is shallower."""
        queued = self.queued
        self.U = [e for e in self.U if queued[e[2]] is e]
        heapq.heapify(self.U)
        self._compact_at = max(2 * len(self.U), 1024)

    def _rebase(self) -> None:
        """``km = km + h(s_last, s_start); s_last = s_start``."""
        if self.s_start != self.s_last:
            self.km += self.graph.h(self.s_last, self.s_start)
            self.s_last = self.s_start

    def plan(self) -> GridPath | None:
        """Bring the search up to date and return the path from ``s_start``, or ``None``
        when the goal cannot be reached (``rhs(s_start) = ∞``).

        The optimized loop may stop with ``rhs(s_start) < g(s_start)``, so the cost is
        read from ``rhs(s_start)``, the one-step look-ahead through settled neighbours.
        """
        self.expanded = self.rekeyed = 0
        self._rebase()
        self.compute_shortest_path()
        if len(self.U) > self._compact_at:
            self._compact()
        if self.rhs[self.s_start] == INF:
            return None
        return GridPath(self.extract_path(), self.rhs[self.s_start], self.expanded)

    def extract_path(self) -> list[int]:
        """Follow ``argmin_{s'} (c(s, s') + g(s'))`` from ``s_start`` to ``s_goal``.

        The step out of a cell depends only on its edge costs and its neighbours' ``g``;
        where neither changed since the last read-out (no neighbour expanded, its row of
        edges not updated) the step is that path's, taken without the ``argmin``.  Ties
        therefore break as a full read-out would break them: the path is the same.
        """
        g, neighbours, edge_cost = self.g, self.graph.neighbours, self.graph.edge_cost
        moved, rows, before = set(self._g_changed), self._rows_changed, self._steps
        self._g_changed.clear()
        s, goal, limit = self.s_start, self.s_goal, self.graph.size
        path = [s]
        while s != goal:
            best = before.get(s, -1)
            if best < 0 or s in rows or not moved.isdisjoint(neighbours[s]):
                best, best_value = -1, INF
                for v, c in zip(neighbours[s], edge_cost[s]):  # noqa: B905 (8 and 8)
                    value = c + g[v]
                    if value < best_value:  # (the first of equals)
                        best, best_value = v, value
                if best < 0:
                    raise RuntimeError("D* Lite: g values do not lead to the goal")
            if len(path) > limit:
                raise RuntimeError("D* Lite: g values do not lead to the goal")
            s = best
            path.append(s)
        self._steps = dict(itertools.pairwise(path))
        rows.clear()
        return path
