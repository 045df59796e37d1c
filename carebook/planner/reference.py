"""The reference contingent planner: exhaustive AND-OR search over explicit beliefs.

carebook's first planner, kept as the yardstick the fast search
(:mod:`carebook.planner.search`) is tested against on tiny instances: it is exhaustive
(iterative deepening on plan height), so "no plan" from it is a proof.

A belief state is the set of worlds (bit masks) the robot cannot yet tell apart.  Standard
contingent semantics (Hoffmann & Brafman 2005, the planner behind seed 000's
"A Knowledge-engineering-enhanced AI planner"): an action applies when its precondition
holds in *every* world of the belief; its effects, conditional ones included, apply per
world; an action with ``:observe (p)`` splits the belief into the worlds where ``p`` is
true and those where it is false, and the plan branches on the observation; the goal
must hold in every world.

The search is iterative deepening on the height of the plan (the longest branch), with
memoised solutions and failures per belief, so the plan found is one of least height and
equal belief states share a node of the :class:`~carebook.planner.graph.PlanGraph`.
Correctness first: beliefs are enumerated explicitly, which is exponential in the number
of independent unknowns.
"""

from __future__ import annotations

import time

from carebook.pddl import Domain, Problem
from carebook.planner.graph import GOAL, PlanGraph, PlanNode
from carebook.planner.grounding import GroundAction, GroundTask, apply_effects, ground, holds
from carebook.planner.search import PlannerOptions, _LimitReachedError

Belief = frozenset[int]


class _AndOrSearch:
    def __init__(self, task: GroundTask, options: PlannerOptions, deadline: float) -> None:
        self.task = task
        self.options = options
        self.deadline = deadline
        self.expanded = 0
        self.solved: dict[Belief, tuple[int, GroundAction | None, tuple[Belief, ...]]] = {}
        self.failed: dict[Belief, int] = {}
        self.cutoff = False

    def goal_holds(self, belief: Belief) -> bool:
        return all(holds(self.task.goal, w) for w in belief)

    def applicable(self, action: GroundAction, belief: Belief) -> bool:
        return all(holds(action.precondition, w) for w in belief)

    def successors(self, action: GroundAction, belief: Belief) -> tuple[Belief, ...] | None:
        """The belief(s) after ``action``: two for sensing, one otherwise, None if useless."""
        if action.observe is not None:
            bit = 1 << action.observe
            yes = frozenset(w for w in belief if w & bit)
            no = belief - yes
            if not yes or not no:
                return None  # nothing to learn
            return tuple(frozenset(apply_effects(action, w) for w in part) for part in (yes, no))
        after = frozenset(apply_effects(action, w) for w in belief)
        return None if after == belief else (after,)

    def solve(self, belief: Belief, budget: int, path: set[Belief]) -> int | None:
        """Height of a plan for ``belief`` within ``budget`` steps, or None."""
        known = self.solved.get(belief)
        if known is not None and known[0] <= budget:
            return known[0]
        if self.goal_holds(belief):
            self.solved[belief] = (0, None, ())
            return 0
        if budget == 0:
            self.cutoff = True
            return None
        if self.failed.get(belief, -1) >= budget or belief in path:
            return None
        self.expanded += 1
        if self.expanded > self.options.node_limit:
            limit = self.options.node_limit
            raise _LimitReachedError(f"node limit of {limit} belief states reached")
        if self.expanded % 512 == 0 and time.perf_counter() > self.deadline:
            raise _LimitReachedError(f"time limit of {self.options.time_limit:g} s reached")
        path.add(belief)
        try:
            for action in self.task.actions:
                if not self.applicable(action, belief):
                    continue
                children = self.successors(action, belief)
                if children is None:
                    continue
                heights = []
                for child in children:
                    height = self.solve(child, budget - 1, path)
                    if height is None:
                        break
                    heights.append(height)
                else:
                    best = 1 + max(heights)
                    self.solved[belief] = (best, action, children)
                    return best
        finally:
            path.discard(belief)
        self.failed[belief] = max(budget, self.failed.get(belief, -1))
        return None

    def graph(self, root: Belief) -> tuple[str, dict[str, PlanNode]]:
        """Number the solved beliefs breadth-first from the root into plan nodes."""
        ids: dict[Belief, str] = {}
        order: list[Belief] = []

        def ident(belief: Belief) -> str:
            if self.solved[belief][1] is None:
                return GOAL
            if belief not in ids:
                ids[belief] = f"n{len(ids)}"
                order.append(belief)
            return ids[belief]

        root_id = ident(root)
        nodes: dict[str, PlanNode] = {}
        position = 0
        while position < len(order):
            belief = order[position]
            position += 1
            _, action, children = self.solved[belief]
            assert action is not None
            node_id = ids[belief]
            if action.observe is not None:
                yes, no = (ident(c) for c in children)
                nodes[node_id] = PlanNode(node_id, action.name,
                                          self.task.atom_name(action.observe), yes, no)
            else:
                nodes[node_id] = PlanNode(node_id, action.name, next=ident(children[0]))
        return root_id, nodes


def reference_plan_task(task: GroundTask, options: PlannerOptions | None = None,
              started: float | None = None) -> PlanGraph:
    """Plan for an already grounded task (see :func:`reference_plan`)."""
    options = options or PlannerOptions()
    started = time.perf_counter() if started is None else started
    search = _AndOrSearch(task, options, started + options.time_limit)
    root: Belief = frozenset(task.initial_worlds)

    def finish(status: str, reason: str = "", root_id: str | None = None,
               nodes: dict[str, PlanNode] | None = None) -> PlanGraph:
        stats = {"expanded": search.expanded, "worlds": len(root),
                 "actions": len(task.actions), "fluents": len(task.atoms)}
        return PlanGraph(status, root_id, nodes or {}, time.perf_counter() - started,
                         reason, stats)

    if not root:
        return finish("unsolvable", "the initial state is contradictory: no world satisfies "
                      "its oneof/or constraints")
    try:
        for budget in range(options.max_height + 1):
            search.cutoff = False
            if search.solve(root, budget, set()) is not None:
                root_id, nodes = search.graph(root)
                return finish("solved", root_id=root_id, nodes=nodes)
            if not search.cutoff:
                return finish("unsolvable", "no sequence of actions reaches the goal in every "
                              "possible world")
    except _LimitReachedError as limit:
        return finish("timeout", f"gave up: {limit}")
    return finish("timeout", f"gave up: no plan of height {options.max_height} or less")


def reference_plan(domain: Domain, problem: Problem,
                   options: PlannerOptions | None = None) -> PlanGraph:
    """Find a contingent plan of least height for ``problem``, exhaustively.

    Parameters
    ----------
    domain, problem
        Parsed PDDL (:func:`carebook.pddl.load_domain`, :func:`~carebook.pddl.load_problem`).
    options
        Time, node and height limits; a limit reached gives status ``"timeout"``.

    Returns
    -------
    PlanGraph
        ``status`` is ``"solved"``, ``"unsolvable"`` or ``"timeout"``; when solved, a
        plan of least height whose equal belief states share nodes.
    """
    started = time.perf_counter()
    return reference_plan_task(ground(domain, problem), options, started)
