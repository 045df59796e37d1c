"""Walking routes for the simulated person: a visibility graph over the room graph.

Rooms are convex (rectangles), so within one room the person may walk straight unless
furniture is in the way.  Nodes are the two sides of every door (``door_clearance`` in
front of and behind the gap), the corners of every piece of furniture grown by the
person's radius, and the start and goal; edges join nodes of the same room whose
straight segment misses all (grown) furniture, plus the crossing of each door.  A
shortest path (Dijkstra, :mod:`networkx`) gives the waypoints.  The robot's navigation
(D* Lite over the occupancy grid, seed 001 §4.1) is a separate skill; this is only how
the *person* moves.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import networkx as nx
import numpy as np

from carebook.home.layout import OUTSIDE, Layout


@dataclass(frozen=True)
class RouteOptions:
    """Clearances and sampling of the person's walking routes."""

    person_radius: float = 0.25  # [m] clearance kept from furniture
    door_clearance: float = 0.45  # [m] waypoint distance either side of a door
    sample_step: float = 0.05  # [m] spacing of collision samples along a segment


class NoRouteError(RuntimeError):
    """No walkable route between two points (e.g. the goal is inside furniture)."""


class RouteGraph:
    """Shortest walking routes between any two points of a layout."""

    def __init__(self, layout: Layout, options: RouteOptions | None = None) -> None:
        self.layout = layout
        self.options = options or RouteOptions()
        r = self.options.person_radius
        self._blocks = [self._grown(f.footprint(), r) for f in layout.furniture.values()]
        self._check = [self._grown(f.footprint(), r * 0.8) for f in layout.furniture.values()]
        corners = (np.array(self._check, dtype=float) if self._check  # (polygons, corners, 2)
                   else np.zeros((0, 4, 2)))
        ahead = np.roll(corners, -1, axis=1)  # edge i runs from corner i to corner i + 1
        #: ``(x0, y0, x1, y1)``, each ``(polygons, edges)``: the grown furniture's edges.
        self._edges = (corners[..., 0], corners[..., 1], ahead[..., 0], ahead[..., 1])
        self.graph = nx.Graph()
        #: The door crossed by each door-crossing edge, both ways (a plain dict: the
        #: person asks it every step, and networkx's edge views are slow to look up).
        self.door_edges: dict[tuple[tuple[float, float], tuple[float, float]], str] = {}
        self._nodes: dict[str, list[tuple[float, float]]] = {}
        for door in layout.doors.values():
            nx_, ny_ = door.normal
            c = self.options.door_clearance
            a = (door.at[0] - c * nx_, door.at[1] - c * ny_)
            b = (door.at[0] + c * nx_, door.at[1] + c * ny_)
            self.graph.add_edge(a, b, weight=2 * c, door=door.name)
            self.door_edges[a, b] = self.door_edges[b, a] = door.name
            for p in (a, b):
                self._nodes.setdefault(layout.room_at(*p), []).append(p)
        for block in self._blocks:
            for p in block:
                room = layout.room_at(*p)
                if room != OUTSIDE and layout.rooms[room].contains(*p, margin=r):
                    self._nodes.setdefault(room, []).append(p)
        for nodes in self._nodes.values():
            for i, p in enumerate(nodes):
                self.graph.add_node(p)
                for q in nodes[i + 1:]:
                    if self.clear(p, q):
                        self.graph.add_edge(p, q, weight=math.dist(p, q))

    @staticmethod
    def _grown(corners: list[tuple[float, float]], r: float) -> list[tuple[float, float]]:
        cx = sum(p[0] for p in corners) / len(corners)
        cy = sum(p[1] for p in corners) / len(corners)
        out = []
        for x, y in corners:
            dx, dy = x - cx, y - cy
            out.append((x + math.copysign(r, dx) if abs(dx) > 1e-9 else x,
                        y + math.copysign(r, dy) if abs(dy) > 1e-9 else y))
        return out

    def blocked(self, x: float, y: float) -> bool:
        """True if ``(x, y)`` is inside a piece of furniture grown by the person's radius."""
        return any(_inside(poly, x, y) for poly in self._check)

    def clear(self, p: tuple[float, float], q: tuple[float, float]) -> bool:
        """True if the straight segment p→q misses all furniture."""
        n = max(2, int(math.dist(p, q) / self.options.sample_step) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None, None]
        x, y = p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])
        x0, y0, x1, y1 = self._edges  # every sample against every edge at once
        inside = np.all((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0) >= 0, axis=2)
        return not inside.any()

    def route(self, start: tuple[float, float], goal: tuple[float, float]) -> list[tuple]:
        """Waypoints from ``start`` to ``goal`` (both included).

        Raises
        ------
        NoRouteError
            If the goal cannot be reached.
        """
        start, goal = tuple(map(float, start)), tuple(map(float, goal))
        room_s, room_g = self.layout.room_at(*start), self.layout.room_at(*goal)
        if room_s == room_g and self.clear(start, goal):
            return [start, goal]
        g = self.graph.copy()
        for point, room in ((start, room_s), (goal, room_g)):
            g.add_node(point)
            for node in self._nodes.get(room, []):
                if self.clear(point, node) or math.dist(point, node) < 1e-9:
                    g.add_edge(point, node, weight=math.dist(point, node))
        if room_s == room_g and self.clear(start, goal):
            g.add_edge(start, goal, weight=math.dist(start, goal))
        try:
            path = nx.shortest_path(g, start, goal, weight="weight")
        except (nx.NetworkXNoPath, nx.NodeNotFound):
            raise NoRouteError(f"no walking route from {start} ({room_s}) to {goal} ({room_g})") \
                from None
        return [tuple(p) for p in path]


def _inside(poly: list[tuple[float, float]], x: float, y: float) -> bool:
    """Point in a convex counter-clockwise polygon."""
    n = len(poly)
    for i in range(n):
        (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % n]
        if (x1 - x0) * (y - y0) - (y1 - y0) * (x - x0) < 0:
            return False
    return True
