"""A* on the same grid graph — the baseline D* Lite is measured against (seed 001 §4.1.1).

P. E. Hart, N. J. Nilsson and B. Raphael, "A Formal Basis for the Heuristic Determination
of Minimum Cost Paths", IEEE Trans. SSC 4(2), 1968.  Forward search from the robot's
cell with the octile heuristic (consistent on :class:`GridGraph`), a ``heapq`` open list
with lazy deletion (an entry whose ``g`` is out of date is skipped) and a closed list;
ties in ``f`` are broken towards larger ``g``, i.e. towards the goal.  Each call plans
from scratch — which is what D* Lite's repair avoids.
"""

from __future__ import annotations

import heapq

from carebook.skills.navigation.grid_graph import INF, GridGraph, GridPath


def astar(graph: GridGraph, start: int, goal: int, trace: list[int] | None = None
          ) -> GridPath | None:
    """Shortest path from ``start`` to ``goal`` on ``graph``, or ``None`` if unreachable.

    Parameters
    ----------
    graph
        The 8-connected grid; edge costs in whole cost units (``ORTHOGONAL`` per cell
        side of unit cost, see :mod:`~.grid_graph`).
    start, goal
        Flat cell ids.
    trace
        If given, the ids of the expanded cells are appended to it (to draw the search,
        :mod:`carebook.skills.navigation.expansions`).

    Returns
    -------
    GridPath or None
        Cells from start to goal, the path cost and the number of expanded cells.

    Notes
    -----
    The loop over the eight moves uses ``zip`` without ``strict=`` (rows are always
    eight long), as D* Lite's loops do: the keyword costs ~1 µs a call, and the baseline
    the repairs are measured against should not pay what they do not.
    """
    h = graph.octile_from(goal)
    neighbours, edge_cost = graph.neighbours, graph.edge_cost
    g = [INF] * graph.size
    parent = [-1] * graph.size
    closed = bytearray(graph.size)
    g[start] = 0.0
    open_list = [(h[start], -0.0, start)]
    heappush, heappop = heapq.heappush, heapq.heappop
    expanded = 0
    while open_list:
        _, minus_g, u = heappop(open_list)
        if closed[u]:
            continue  # a stale entry: u was settled with a smaller g
        closed[u] = 1
        expanded += 1
        if u == goal:
            break
        g_u = -minus_g
        for v, c in zip(neighbours[u], edge_cost[u]):  # noqa: B905 (see below)
            candidate = g_u + c
            if candidate < g[v] and not closed[v]:
                g[v] = candidate
                parent[v] = u
                heappush(open_list, (candidate + h[v], -candidate, v))
    if trace is not None:
        trace.extend(i for i, done in enumerate(closed) if done)
    if g[goal] == INF:
        return None
    cells = [goal]
    while cells[-1] != start:
        cells.append(parent[cells[-1]])
    cells.reverse()
    return GridPath(cells, g[goal], expanded)
