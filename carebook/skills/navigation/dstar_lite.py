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
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable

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

        The loop is the paper's, with the queue operations written out and the hot
        ``update_vertex`` calls inlined.  A predecessor whose ``rhs`` does not change is
        left alone: its ``UpdateVertex`` would only refresh a key that is still a lower
        bound, and a key found out of date at the top of U is refreshed anyway
        (``k_old < k_new``).  For the same reason a vertex whose key *rises* while it is
        queued (a predecessor of a raised vertex) keeps its entry instead of getting a
        second one: a raise wave would otherwise leave several stale entries per vertex.
        """
        U, queued, g, rhs = self.U, self.queued, self.g, self.rhs  # noqa: N806 (paper's U)
        neighbours, edge_cost = self.graph.neighbours, self.graph.edge_cost
        km, start, goal = self.km, self.s_start, self.s_goal
        key = self.calculate_key  # every key of the search is calculate_key's
        heappush, heappop, heapreplace = heapq.heappush, heapq.heappop, heapq.heapreplace
        expanded = rekeyed = 0
        trace = self.trace
        while U:
            top = U[0]
            u = top[2]
            if queued[u] is not top:  # a stale entry: lazily deleted
                heappop(U)
                continue
            g_start, rhs_start = g[start], rhs[start]
            m = g_start if g_start < rhs_start else rhs_start
            if not (top[0] < m + km or (top[0] == m + km and top[1] < m)) and (
                rhs_start <= g_start
            ):
                break  # U.TopKey() >= CalculateKey(s_start) and s_start consistent
            g_u, rhs_u = g[u], rhs[u]
            k_new = key(u)
            if (top[0], top[1]) < k_new:  # k_old < k_new: U.Update(u, k_new)
                entry = (k_new[0], k_new[1], u)
                queued[u] = entry
                heapreplace(U, entry)
                rekeyed += 1
                continue
            expanded += 1
            if trace is not None:
                trace.append(u)
            if g_u > rhs_u:  # locally overconsistent: settle g(u) = rhs(u)
                g[u] = rhs_u
                queued[u] = None
                heappop(U)
                for s, c in zip(neighbours[u], edge_cost[u], strict=True):
                    candidate = c + rhs_u  # c(s, u) + g(u); never improves rhs(goal) = 0
                    if candidate < rhs[s]:
                        rhs[s] = candidate
                        g_s = g[s]
                        if g_s != candidate:  # UpdateVertex(s), inlined
                            k1, k2 = key(s)
                            entry = (k1, k2, s)
                            queued[s] = entry
                            heappush(U, entry)
                        else:
                            queued[s] = None
            else:  # locally underconsistent: g(u) = ∞ and repair its predecessors
                g_old = g_u
                g[u] = INF
                for s, c in zip(neighbours[u], edge_cost[u], strict=True):
                    if c == INF:
                        continue
                    if rhs[s] != c + g_old or s == goal:
                        continue  # rhs(s) did not come through u: UpdateVertex(s) is a no-op
                    # rhs(s) = min_{s' ∈ Succ(s)} (c(s, s') + g(s')), inlined
                    rhs_s = INF
                    for s2, c2 in zip(neighbours[s], edge_cost[s], strict=True):
                        value = c2 + g[s2]
                        if value < rhs_s:
                            rhs_s = value
                    rhs[s] = rhs_s
                    g_s = g[s]
                    if g_s != rhs_s:  # UpdateVertex(s), inlined
                        k1, k2 = key(s)
                        q = queued[s]
                        if q is not None and (q[0] < k1 or (q[0] == k1 and q[1] <= k2)):
                            continue  # its queued key is still a lower bound: kept (see above)
                        entry = (k1, k2, s)
                        queued[s] = entry
                        heappush(U, entry)
                    else:
                        queued[s] = None
                # s = u: rhs(u) does not depend on g(u) (no self-loops); u is still U's
                # top, so its entry is replaced in place (or dropped: g = rhs = ∞)
                rhs_u = rhs[u]
                if rhs_u == INF:
                    queued[u] = None
                    heappop(U)
                else:
                    k1, k2 = key(u)
                    entry = (k1, k2, u)
                    queued[u] = entry
                    heapreplace(U, entry)
        self.expanded += expanded
        self.rekeyed += rekeyed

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
        for s in changes.cells[isolated].tolist():
            g[s] = rhs[s] = INF
            queued[s] = None
        through_new = new + g_v  # c_new(u, v) + g(v)
        lost_best = np.any((new > old) & (old + g_v == rhs_u[:, None]), axis=1)
        best_cheaper = np.where(new < old, through_new, INF).min(axis=1)
        rhs_new = np.where(lost_best, through_new.min(axis=1), np.minimum(rhs_u, best_cheaper))
        rhs_new[u == self.s_goal] = 0.0
        moved = np.flatnonzero(rhs_new != rhs_u)
        for s, value in zip(u[moved].tolist(), rhs_new[moved].tolist(), strict=True):
            rhs[s] = value
            if g[s] != value:  # UpdateVertex(s), inlined
                queued[s] = None  # drop the old entry before pushing the fresh key
                self._insert(s, self.calculate_key(s))
            else:
                queued[s] = None
        dearer, cheaper = changes.new > changes.old, changes.new < changes.old
        return int(np.count_nonzero(dearer | cheaper))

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
        if self.rhs[self.s_start] == INF:
            return None
        return GridPath(self.extract_path(), self.rhs[self.s_start], self.expanded)

    def extract_path(self) -> list[int]:
        """Follow ``argmin_{s'} (c(s, s') + g(s'))`` from ``s_start`` to ``s_goal``."""
        g, neighbours, edge_cost = self.g, self.graph.neighbours, self.graph.edge_cost
        s, path = self.s_start, [self.s_start]
        while s != self.s_goal:
            best, best_value = -1, INF
            for v, c in zip(neighbours[s], edge_cost[s], strict=True):
                value = c + g[v]
                if value < best_value:
                    best, best_value = v, value
            if best < 0 or len(path) > self.graph.size:
                raise RuntimeError("D* Lite: g values do not lead to the goal")
            s = best
            path.append(s)
        return path
