"""The door-aware global planner: D* Lite inside rooms, the door graph across doorways.

RAMCIP plans globally with D* Lite (seed 001 §4.1.1).  D* Lite repairs a small change
near the robot in a few expansions, but a blocked doorway changes which rooms connect:
every cell whose way ran through it is raised and lowered again, and the repair is
barely faster than A* from scratch (issue 6).  :class:`DoorAwarePlanner` keeps both
planners on one :class:`~.grid_graph.GridGraph` and answers each query with the one that
is cheap for the change at hand:

* while every doorway is as built, **D* Lite** (Koenig & Likhachev 2002) plans and
  repairs, exactly as before;
* while a gate cell differs (a door closed, a person standing in a doorway) the
  :class:`~.door_graph.DoorGraph` answers: look-ups in the gate trees and one search on
  a few dozen gate nodes.  D* Lite is not fed the doorway's changes meanwhile — they are
  held, composed, and handed over when the doorway is as built again, by which time they
  mostly cancel (the person has left: the raise wave never happens).

Both answers are exact shortest paths on the same grid, so the cost always equals A*'s;
which planner answered is :attr:`DoorAwarePlanner.answered_by`.  In the spirit of the
hierarchical, incremental planners the door graph cites (HPA*, hierarchical D* Lite), but
exact: the hierarchy only decides *how* to find the optimum, never *what* it is.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from carebook.skills.navigation.door_graph import DoorGraph
from carebook.skills.navigation.dstar_lite import DStarLite
from carebook.skills.navigation.grid_graph import EdgeChanges, GridGraph, GridPath


class DoorAwarePlanner:
    """Shortest paths from a moving robot to a fixed goal on a grid with doorways.

    Same interface as :class:`~.dstar_lite.DStarLite` (``plan``, ``move_to``,
    ``update_costs``, ``expanded``).

    Parameters
    ----------
    graph
        The grid; the planner changes it through :meth:`update_costs`.
    doors
        The door graph of ``graph`` (built once per home, shared by planners).
    start, goal
        Flat cell ids of the robot and of the goal.
    """

    def __init__(self, graph: GridGraph, doors: DoorGraph, start: int, goal: int) -> None:
        if doors.graph is not graph:
            raise ValueError("the door graph must be built on the planner's grid")
        self.graph = graph
        self.doors = doors
        self.dstar = DStarLite(graph, start, goal)
        doors.set_goal(goal)
        self.s_goal = goal
        self.expanded = 0  # cells expanded (D* Lite) or settled (door graph) by plan()
        self.answered_by = ""  # "dstar_lite" or "door_graph": who answered the last plan()
        self._held = np.zeros(graph.size, dtype=bool)  # rows D* Lite has not been given
        self._held_old = np.zeros((graph.size, 8))  # their costs when D* Lite last saw them
        self._holding = False  # any row held

    @property
    def s_start(self) -> int:
        return self.dstar.s_start

    def move_to(self, cell: int) -> None:
        """The robot is now at ``cell``."""
        self.dstar.move_to(cell)

    def update_costs(self, cells: Iterable[int], costs: Iterable[float] | float) -> int:
        """New cell costs were sensed; return how many directed edges changed."""
        changes = self.graph.set_costs(cells, costs)  # (the door graph listens)
        if self.doors.doors_changed() or self._holding:
            self._hold(changes)  # composed with what D* Lite has not seen yet
            changed = int(np.count_nonzero(changes.new != changes.old))
        else:
            changed = self.dstar.apply_changes(changes)
        if not self.doors.doors_changed():
            self._release()
        return changed

    def plan(self) -> GridPath | None:
        """The shortest path from the robot's cell to the goal, or ``None``."""
        if self.doors.doors_changed():
            path = self.doors.plan(self.s_start, self.s_goal)
            self.answered_by = "door_graph"
            self.expanded = self.doors.settled
        else:
            self._release()
            path = self.dstar.plan()
            self.answered_by = "dstar_lite"
            self.expanded = self.dstar.expanded
        return path

    def _hold(self, changes: EdgeChanges) -> None:
        """Keep the edge changes from D* Lite (their first old costs) while doors differ."""
        self._holding = True
        first = ~self._held[changes.cells]
        self._held_old[changes.cells[first]] = changes.old[first]
        self._held[changes.cells] = True

    def _release(self) -> None:
        """Hand D* Lite the net change of every held row since it last saw it."""
        if not self._holding:
            return
        self._holding = False
        rows = np.flatnonzero(self._held)
        self._held[rows] = False
        old, new = self._held_old[rows], self.graph.edge_rows(rows)
        moved = np.any(old != new, axis=1)
        if moved.any():
            self.dstar.apply_changes(EdgeChanges(rows[moved], old[moved], new[moved]))
