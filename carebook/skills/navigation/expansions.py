"""Which cells a planner touched: the searches behind the expansion counts, as data.

The benchmark compares planners by how many cells they expand; a picture of *which*
cells says why (issue 17, item 5).  A* from scratch floods everything cheaper than the
goal; D* Lite's repair after a doorway closes re-expands every cell whose way ran
through it (the raise wave of Koenig & Likhachev's D* Lite, AAAI 2002, Fig. 5); the
door graph settles a few room searches and the gate nodes (HPA*: Botea, Müller and
Schaeffer, "Near Optimal Hierarchical Path-Finding", 2004).

:func:`traced` runs one plan with the planner's trace hooks switched on and returns a
:class:`Expansions`: the path and the distinct cells touched, in cell ids.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from carebook.skills.navigation.astar import astar
from carebook.skills.navigation.door_planner import DoorAwarePlanner
from carebook.skills.navigation.dstar_lite import DStarLite
from carebook.skills.navigation.grid_graph import GridGraph, GridPath


@dataclass(frozen=True)
class Expansions:
    """One planner's search for one plan.

    Attributes
    ----------
    planner
        Who searched: ``"A*"``, ``"D* Lite"``, or the door-aware planner and who in it
        answered: ``"door-aware (D* Lite)"`` / ``"door-aware (door graph)"``.
    path
        The plan found (``None``: no path).
    cells
        Distinct cell ids the search expanded (A*, D* Lite) or settled (the door
        graph's room searches), plus, for the door graph, the gate cells it searched.
    count
        The planner's own work figure for the plan: expansions (a D* Lite vertex may be
        expanded twice, once raised and once lowered) or cells settled.
    """

    planner: str
    path: GridPath | None
    cells: np.ndarray
    count: int


def astar_expansions(graph: GridGraph, start: int, goal: int) -> Expansions:
    """A* from scratch from ``start`` to ``goal``, with the cells it expanded."""
    trace: list[int] = []
    path = astar(graph, start, goal, trace=trace)
    return Expansions("A*", path, np.unique(np.array(trace, dtype=np.int64)),
                      path.expanded if path else len(trace))


@contextmanager
def _tracing(planner: DStarLite | DoorAwarePlanner) -> Iterator[list[int]]:
    trace: list[int] = []
    dstar = planner.dstar if isinstance(planner, DoorAwarePlanner) else planner
    regions = planner.doors.regions if isinstance(planner, DoorAwarePlanner) else []
    dstar.trace = trace
    for region in regions:
        region.trace = trace
    try:
        yield trace
    finally:
        dstar.trace = None
        for region in regions:
            region.trace = None


def traced(planner: DStarLite | DoorAwarePlanner) -> Expansions:
    """``planner.plan()`` with the cells it touched.

    For a :class:`DoorAwarePlanner` whose door graph answered, the cells are those its
    room searches settled plus the gates it searched over; otherwise D* Lite's
    expanded vertices.
    """
    with _tracing(planner) as trace:
        path = planner.plan()
    name = "D* Lite"
    if isinstance(planner, DoorAwarePlanner):
        name = "door-aware (D* Lite)"
        if planner.answered_by == "door_graph":
            name = "door-aware (door graph)"
            trace = [*trace, *(int(c) for c in planner.doors.gates)]
    return Expansions(name, path, np.unique(np.array(trace, dtype=np.int64)),
                      int(planner.expanded))
