"""The door graph: exact shortest paths over a home's doorways (seed 001 §4.1.1).

In a home the changes that reroute the robot are a door closing and a person standing in
a doorway.  D* Lite repairs them slowly — every cell whose way ran through the doorway is
raised, then lowered again — so the global planner also keeps a graph of the doorways, a
*portal graph* in the sense of hierarchical path-finding: HPA* (A. Botea, M. Müller and
J. Schaeffer, "Near optimal hierarchical path-finding", J. Game Development 1(1), 2004)
abstracts a grid into entrances between clusters with intra-cluster edges, and its
incremental variants (e.g. Y. Lu et al., "Hierarchical D* Lite", 2012, and the dynamic
HPA* of Harabor and Botea) update only the abstract edges a change touches.  Here the
clusters are the rooms, so the abstraction is *exact*, not near-optimal:

* **gates** — the cells of one line across each doorway (from ``home.layout`` doors, see
  :func:`~.home_geometry.door_lines`).  An 8-connected move changes a row (or column) by
  at most one, so no path crosses the line without standing on one of its cells;
* **regions** — the 8-connected components of the free cells that are not gates, each
  with the gates that border it (:class:`~.door_regions.Region`).  Split any path at the
  gates it visits: every piece in between runs inside one region, so
* **edges** — the exact cost between two gates of a region, on the region's own cells,
  from Dijkstra trees kept per gate and updated only where a change reaches them — give
  a graph on which the shortest gate-to-gate cost is the grid's, to the unit.

A query from the robot's cell ``s`` to the goal ``t`` is then look-ups, not a search:
the cost from ``s`` to each gate of its room is read off that gate's tree, the cost from
each gate to ``t`` is one Dijkstra on the small gate graph (a few dozen nodes, cached
until an edge changes), and ``min_g d(s, g) + D(g)`` (or the direct way inside a shared
room) is the cost A* would find.  A closed door makes its own gates impassable (their
edges become ``∞`` without search); costs whose paths brushed past it are lower bounds
until the best route needs one, and only then is that gate's tree redone (see
:meth:`DoorGraph.plan`).

Cells that were lethal when the graph was built belong to no region; if one becomes
free (nothing in a home does that: sensed obstacles only add), the graph is rebuilt.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy import ndimage

from carebook.skills.navigation.door_regions import Region, Tree
from carebook.skills.navigation.grid_graph import INF, EdgeChanges, GridGraph, GridPath

_DIRECT = -2  #: hop along a grid edge between two adjacent gates


class DoorGraph:
    """Rooms, gates and exact gate-to-gate costs of one grid (see the module docstring).

    Parameters
    ----------
    graph
        The grid the robot plans on; the door graph listens to its changes
        (:meth:`GridGraph.listen`), whoever makes them.
    door_lines
        One sequence of cell ids per doorway: a line across it.
    """

    def __init__(self, graph: GridGraph, door_lines: Sequence[Sequence[int]]) -> None:
        self.graph = graph
        lines = [np.asarray(line, dtype=np.int64).reshape(-1) for line in door_lines]
        self.door_lines = lines
        self._line_cells = np.unique(np.concatenate(lines)) if lines else np.zeros(0, np.int64)
        self._touched = np.zeros(graph.size, dtype=bool)
        self.settled = 0  # cells settled by searches in the last plan()
        self.build()
        graph.listen(self.note)

    # -- structure ---------------------------------------------------------------------

    def build(self) -> None:
        """Label the regions and compute every gate's tree on the current costs."""
        graph = self.graph
        #: Gate cells: the free cells of the door lines (the lethal ones cut anyway).
        self.gates = self._line_cells[np.isfinite(graph.cost_flat(self._line_cells))]
        n_gates = self.gates.size
        self.gate_index = np.full(graph.size, -1, dtype=np.int64)
        self.gate_index[self.gates] = np.arange(n_gates)
        self.base_gate_cost = graph.cost_flat(self.gates)
        self._gates_differ = False
        free = np.isfinite(graph.cost_flat(np.arange(graph.size)))
        interior = free & (self.gate_index < 0)
        labels, count = ndimage.label(interior.reshape(graph.shape), np.ones((3, 3)))
        self.label = labels.ravel().astype(np.int64) - 1  # -1: a gate or lethal
        self.known = interior | (self.gate_index >= 0)
        nbr = graph.neighbour_ids(self.gates) if n_gates else np.zeros((0, 8), np.int64)
        around = np.where(nbr >= 0, self.label[np.where(nbr >= 0, nbr, 0)], -1)
        members = np.argsort(self.label, kind="stable")
        bounds = np.searchsorted(self.label[members], np.arange(count + 1))
        self.regions: list[Region] = []
        for r in range(count):
            gates = self.gates[(around == r).any(axis=1)]
            cells = np.r_[members[bounds[r]:bounds[r + 1]], gates]
            self.regions.append(Region(graph, cells, gates))
        self.gate_regions = [[r for r in range(count) if (around[i] == r).any()]
                             for i in range(n_gates)]
        pairs = [(i, int(self.gate_index[v]), int(self.gates[i]), k)
                 for i in range(n_gates) for k, v in enumerate(nbr[i]) if v >= 0
                 and self.gate_index[v] > i]
        self._direct = pairs  # adjacent gates: (i, j, cell of i, move k)
        self._touched[:] = False
        self._cache: tuple | None = None
        self._goal = -1

    def note(self, changes: EdgeChanges) -> None:
        """Record a change of the grid (called by :meth:`GridGraph.set_costs`)."""
        if len(changes):
            self._touched[changes.cells] = True
        self._gates_differ = self._compare_gates()

    def doors_changed(self) -> bool:
        """True while any gate's cost differs from when the graph was built (a door
        closed, a person standing in a doorway); kept up to date by :meth:`note`."""
        return self._gates_differ

    def _compare_gates(self) -> bool:
        return bool(np.any(self.graph.cost_flat(self.gates) != self.base_gate_cost))

    def _refresh(self) -> bool:
        """Fold the recorded changes into the regions; True if any edge moved."""
        touched = np.flatnonzero(self._touched)
        if touched.size == 0:
            return False
        self._touched[:] = False
        costs = self.graph.cost_flat(touched)
        if np.any(np.isfinite(costs) & ~self.known[touched]):
            self.build()  # a cell lethal at build time became free: new connections
            return True
        hit = np.unique(self.label[touched])
        near = self.gate_index[touched]
        regions = set(hit[hit >= 0].tolist())
        for i in near[near >= 0].tolist():
            regions.update(self.gate_regions[i])
        # (a changed edge (u, v) of a region has u among the touched rows, and u is
        # the region's interior or one of its gates)
        changed = False
        for r in sorted(regions):  # every one: no short cut
            changed |= self.regions[r].refresh(touched)
        return changed

    # -- the gate graph ----------------------------------------------------------------

    def set_goal(self, goal: int) -> int:
        """Make ``goal`` a source of its region (unless it is a gate): one search, done
        when a planner is made so that a repair finds it ready; its node index."""
        gi = int(self.gate_index[goal])
        if goal != self._goal:
            self._goal = goal
            r_goal = int(self.label[goal]) if gi < 0 else -1
            size = self.gates.size + 1
            self._flat = []  # where each region's table goes in the gate graph's matrix
            for r, region in enumerate(self.regions):
                region.set_extra(goal if r == r_goal else None)
                ids = self._nodes(region)
                self._flat.append((ids[:, None] * size + ids[None, :]).ravel())
        return gi if gi >= 0 else self.gates.size

    def _nodes(self, region: Region) -> np.ndarray:
        """Gate-graph node of each source of ``region`` (the goal is the last node)."""
        ids = self.gate_index[region.gates]
        return np.where(ids >= 0, ids, self.gates.size)

    def _gate_graph(self, node: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Cost from every gate-graph node to the goal ``node``, the next hops and the
        region of each hop (cached until a region or a gate-to-gate move changes)."""
        edge_cost = self.graph.edge_cost
        direct = tuple(edge_cost[u][k] for _, _, u, k in self._direct)
        key = (self._goal, direct, *(r.version for r in self.regions))
        if self._cache is not None and self._cache[0] == key:
            return self._cache[1]
        size = self.gates.size + 1
        weight = np.full(size * size, INF)
        via = np.full(size * size, -1, dtype=np.int64)
        for r, (region, flat) in enumerate(zip(self.regions, self._flat, strict=True)):
            table = region.table.ravel()
            better = table < weight[flat]
            weight[flat[better]] = table[better]
            via[flat[better]] = r
        weight, via = weight.reshape(size, size), via.reshape(size, size)
        for (i, j, _, _), c in zip(self._direct, direct, strict=True):
            if c < weight[i, j]:
                weight[i, j] = weight[j, i] = c
                via[i, j] = via[j, i] = _DIRECT
        dist, pred = _dense_dijkstra(weight, node)
        result = (dist, pred, via)
        self._cache = (key, result)
        return result

    # -- queries -----------------------------------------------------------------------

    def plan(self, start: int, goal: int) -> GridPath | None:
        """The shortest path from ``start`` to ``goal`` on the current grid, or ``None``.

        Gate-to-gate costs a change may have raised are lower bounds until checked
        (:meth:`Region.make_exact`): the gate graph is searched on them, and if the best
        route uses one that is not exact, that gate's tree is redone and the search
        repeated.  A route whose every cost is exact and that is no dearer than the
        lower bound of any other is the shortest.  ``expanded`` counts the cells the
        searches of this call settled plus the gate-graph nodes.
        """
        before = sum(r.settled for r in self.regions)
        if start == goal:
            return GridPath([start], 0.0, 0)
        self._refresh()
        node = self.set_goal(goal)
        self._start_tree: tuple[int, Tree] | None = None
        while True:
            to_goal, hop, via = self._gate_graph(node)
            found = self._first_leg(start, to_goal)
            if found is None:
                self.settled = sum(r.settled for r in self.regions) - before
                return None
            cost, cells, first = found
            unchecked = self._unchecked_hop(first, node, hop, via)
            if unchecked is None:
                break
            region, a = unchecked
            region.make_exact(a)
        self.settled = sum(r.settled for r in self.regions) - before
        cells = cells[:-1] + self._gate_legs(first, node, hop, via)
        return GridPath(cells, cost, self.settled + int(hop.size))

    def _cell(self, node: int) -> int:
        return int(self.gates[node]) if node < self.gates.size else int(self._goal)

    def _source(self, region: Region, node: int) -> int:
        """Index of gate-graph ``node`` among ``region``'s sources."""
        return int(np.flatnonzero(region.gates == self._cell(node))[0])

    def _unchecked_hop(self, first: int, node: int, hop: np.ndarray, via: np.ndarray
                       ) -> tuple[Region, int] | None:
        """The first hop of the route from ``first`` whose cost is only a lower bound:
        its region and the source whose tree to redo; ``None`` if all are exact."""
        i = first
        while i != node:
            j = int(hop[i])
            if via[i, j] >= 0:
                region = self.regions[int(via[i, j])]
                a, b = self._source(region, i), self._source(region, j)
                if not region.entry_exact(a, b):
                    return region, a
            i = j
        return None

    def _first_leg(self, start: int, to_goal: np.ndarray
                   ) -> tuple[float, list[int], int] | None:
        """Cost from ``start`` to the goal, the cells to the first gate-graph node and
        that node.  The cost from ``start`` to each gate of its room is read off the
        gate trees; if the best one crosses a change (a stale tree), one search from
        ``start`` over its room gives them all exactly."""
        gi = int(self.gate_index[start])
        if gi >= 0:
            return (float(to_goal[gi]), [start], gi) if to_goal[gi] < INF else None
        r = int(self.label[start])
        if r < 0 or not self.graph.is_free(start):
            return None
        region = self.regions[r]
        s = int(region.local_of[start])
        nodes = self._nodes(region)
        bounds = np.array([region.tree(a).dist[s] for a in range(region.gates.size)])
        total = bounds + to_goal[nodes]
        if total.size == 0 or not np.isfinite(total.min()):
            return None
        a = int(np.argmin(total))
        tree = region.tree(a)
        cells = region.walk(tree, start, None if tree.exact else a)
        if cells is not None:  # exact, and no other gate's lower bound is below it
            return float(total[a]), cells, int(nodes[a])
        if self._start_tree is None or self._start_tree[0] != start:
            self._start_tree = (start, region.tree_from(start))  # (kept for this plan)
        from_start = self._start_tree[1]
        total = from_start.dist[region.src] + to_goal[nodes]
        a = int(np.argmin(total))
        if not np.isfinite(total[a]):
            return None
        return float(total[a]), region.walk(from_start, int(region.gates[a]))[::-1], int(nodes[a])

    def _gate_legs(self, first: int, node: int, hop: np.ndarray, via: np.ndarray
                   ) -> list[int]:
        """Cells from gate-graph node ``first`` to the goal ``node`` along next hops."""
        cells = [self._cell(first)]
        i = first
        while i != node:
            j = int(hop[i])
            if via[i, j] == _DIRECT:
                cells.append(self._cell(j))
            else:
                region = self.regions[int(via[i, j])]
                a, b = self._source(region, i), self._source(region, j)
                cells.extend(region.leg(a, b, cells[-1])[1:])
            i = j
        return cells


def _dense_dijkstra(weight: np.ndarray, source: int) -> tuple[np.ndarray, np.ndarray]:
    """Dijkstra on a small dense graph (``weight[i, j]``, ``∞``: no edge) from ``source``:
    distances and predecessors (``-1`` for none).  O(n²) — the gate graph has a few
    dozen nodes, where this beats building a sparse matrix."""
    n = weight.shape[0]
    rows = weight.tolist()
    dist, pred, done = [INF] * n, [-1] * n, [False] * n
    dist[source] = 0.0
    for _ in range(n):
        u, best = -1, INF
        for i in range(n):
            if not done[i] and dist[i] < best:
                u, best = i, dist[i]
        if u < 0:
            break
        done[u] = True
        for v, c in enumerate(rows[u]):
            if best + c < dist[v]:
                dist[v], pred[v] = best + c, u
    return np.array(dist), np.array(pred, dtype=np.int64)
