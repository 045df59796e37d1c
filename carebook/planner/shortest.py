"""Quality mode: contingent plans whose longest branch is as short as the time allows.

``carebook plan ... --optimise steps``.  For a care robot every step is time with the
person (issue 19), so the measure is the plan's *height*: the most actions any run of it
takes, the figure :func:`carebook.planner.reference.reference_plan` minimises exhaustively.

Anytime iterative tightening over the factored beliefs of
:mod:`~carebook.planner.belief`:

1. The fast search (:mod:`~carebook.planner.search`) gives a first plan of height ``H``.
2. A depth-bounded AND-OR search (the bounded DFS of AO*'s family: at an OR node try each
   useful action, at an AND node every outcome must succeed within one step less; Nilsson
   1980, and the height recursion ``h(b) = 1 + min_a max_o h(b_o)`` of the reference
   planner) looks for a plan of height ``H - 1`` or less.  Found: it becomes the best
   plan and the bound tightens again.  None: ``H`` is proven least.
3. Branches are cut by an admissible bound, ``h_max`` over possibility literals
   (:meth:`~carebook.planner.heuristic.RelaxedPlanHeuristic.lower_bound`), and by a
   table of beliefs already shown to need more than a given bound (a belief that fails
   within ``k`` steps fails within fewer, so the table stays valid as the bound tightens;
   a bound that falls along every path also means cycles cannot help and need no check).
4. The time limit ends the tightening at any point: the best plan so far is returned,
   with the best proven lower bound beside it.

The result's ``stats`` hold ``steps`` (the plan's height), ``lower_bound`` and
``optimal`` (proven least).
"""

from __future__ import annotations

import time

from carebook.pddl import Domain, Problem
from carebook.planner.belief import Belief, BeliefSpace, BeliefSpaceTimeoutError
from carebook.planner.graph import PlanGraph, number_plan
from carebook.planner.grounding import GroundingTimeoutError, GroundTask, ground
from carebook.planner.heuristic import RelaxedPlanHeuristic
from carebook.planner.search import PlannerOptions, plan_task

#: the measures ``--optimise`` accepts
MEASURES = ("steps",)
#: plans taller than this are not tightened (the bounded search recurses once per step)
MAX_TIGHTENED_HEIGHT = 400


class _OutOfTimeError(Exception):
    pass


class _BoundedSearch:
    """Depth-bounded AND-OR search for a plan of at most ``bound`` steps."""

    def __init__(self, space: BeliefSpace, deadline: float) -> None:
        self.space = space
        self.h = RelaxedPlanHeuristic(space)
        self.deadline = deadline
        self.fails: dict[Belief, int] = {}  # belief -> largest bound shown to fail
        self.best: dict[Belief, tuple[int, tuple[int, tuple[Belief, ...]]]] = {}
        self.goal: dict[Belief, bool] = {}
        self.bounds: dict[Belief, float] = {}
        self.children: dict[Belief, list[tuple[int, tuple[Belief, ...]]]] = {}
        self.visits = 0

    def is_goal(self, belief: Belief) -> bool:
        known = self.goal.get(belief)
        if known is None:
            known = self.goal[belief] = self.space.is_goal(belief)
        return known

    def lower(self, belief: Belief) -> float:
        if self.is_goal(belief):
            return 0
        known = self.bounds.get(belief)
        if known is None:
            known = self.bounds[belief] = max(1.0, self.h.lower_bound(belief))
        return known

    def successors(self, belief: Belief) -> list[tuple[int, tuple[Belief, ...]]]:
        """Useful actions, the most promising first (by the guide ``h_add``)."""
        out = self.children.get(belief)
        if out is None:
            out = self.children[belief] = sorted(
                self.space.successors(belief),
                key=lambda edge: (max(self.lower(c) for c in edge[1]),
                                  max(self.h(c) for c in edge[1])))
        return out

    def within(self, belief: Belief, bound: int) -> int | None:
        """The height of a plan from ``belief`` of at most ``bound`` steps, or ``None``."""
        if self.is_goal(belief):
            return 0
        known = self.best.get(belief)
        if known is not None and known[0] <= bound:
            return known[0]
        if self.fails.get(belief, -1) >= bound or self.lower(belief) > bound:
            return None
        self.visits += 1
        if self.visits % 64 == 0 and time.perf_counter() > self.deadline:
            raise _OutOfTimeError
        for index, children in self.successors(belief):
            if max(self.lower(c) for c in children) > bound - 1:
                continue
            worst = 0
            for child in sorted(set(children), key=self.lower, reverse=True):
                height = self.within(child, bound - 1)
                if height is None:
                    break
                worst = max(worst, height)
            else:
                self.best[belief] = (1 + worst, (index, children))
                return 1 + worst
        self.fails[belief] = max(bound, self.fails.get(belief, -1))
        return None

    def chosen(self, belief: Belief) -> tuple[int, tuple[Belief, ...]]:
        return self.best[belief][1]


def shortest_plan_task(task: GroundTask, options: PlannerOptions | None = None,
                       started: float | None = None) -> PlanGraph:
    """Plan for a grounded task, then tighten its height within the time limit.

    Returns
    -------
    PlanGraph
        The fast planner's answer when it is not solved; else the best plan found, with
        ``stats["steps"]``, ``stats["lower_bound"]`` and ``stats["optimal"]``.
    """
    options = options or PlannerOptions()
    started = time.perf_counter() if started is None else started
    first = plan_task(task, options, started)
    if not first.solved:
        return first
    steps = first.height()
    stats = {**first.stats, "steps": steps, "first_steps": steps, "optimal": steps == 0,
             "lower_bound": 0 if steps == 0 else 1}
    if steps == 0:
        return _with(first, stats, started, "")
    deadline = started + options.time_limit
    try:
        space = BeliefSpace(task, deadline)
        search = _BoundedSearch(space, deadline)
        root = space.initial
        stats["lower_bound"] = max(1, int(min(search.lower(root), steps)))
    except BeliefSpaceTimeoutError:
        return _with(first, stats, started, "time limit reached before tightening")
    if steps > MAX_TIGHTENED_HEIGHT:
        return _with(first, stats, started,
                     f"not tightened: plans of more than {MAX_TIGHTENED_HEIGHT} steps are "
                     "kept as found")
    best = None
    note = ""
    try:
        while stats["lower_bound"] < steps:
            height = search.within(root, steps - 1)
            if height is None:
                stats["lower_bound"] = steps
                break
            steps = height
            best = number_plan(task, root, search.is_goal, search.chosen)
    except (_OutOfTimeError, BeliefSpaceTimeoutError):
        note = f"time limit of {options.time_limit:g} s reached while tightening"
    stats.update(steps=steps, optimal=stats["lower_bound"] >= steps,
                 tightened=search.visits)
    if best is None:
        return _with(first, stats, started, note)
    root_id, nodes = best
    return _with(PlanGraph("solved", root_id, nodes), stats, started, note)


def _with(graph: PlanGraph, stats: dict, started: float, note: str) -> PlanGraph:
    """The graph with the quality figures; ``note`` says why tightening stopped early."""
    return PlanGraph(graph.status, graph.root, graph.nodes, time.perf_counter() - started,
                     stats=stats | {"note": note})


def shortest_plan(domain: Domain, problem: Problem, options: PlannerOptions | None = None,
                  *, started: float | None = None) -> PlanGraph:
    """:func:`carebook.planner.plan` in quality mode: least height within the time limit."""
    started = time.perf_counter() if started is None else started
    options = options or PlannerOptions()
    try:
        task = ground(domain, problem, deadline=started + options.time_limit)
    except GroundingTimeoutError:
        return PlanGraph("timeout", seconds=time.perf_counter() - started,
                         reason=f"gave up: time limit of {options.time_limit:g} s reached "
                                "while grounding")
    return shortest_plan_task(task, options, started)


def quality_sentence(graph: PlanGraph) -> str:
    """One sentence on the plan's height: proven least, or the best found and the bound."""
    stats = graph.stats
    steps, first = stats["steps"], stats["first_steps"]
    found = (f"{steps} steps on the longest branch"
             + (f" (the fast plan had {first})" if first != steps else ""))
    if stats["optimal"]:
        return f"Quality: {found}; proven the fewest possible."
    why = f" ({stats['note']})" if stats.get("note") else ""
    return (f"Quality: {found}; the best found{why} -- any plan needs at least "
            f"{stats['lower_bound']}.")

