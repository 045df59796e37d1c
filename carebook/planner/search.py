"""Contingent planning by heuristic AND-OR search over factored belief states.

Contingent semantics as in Contingent-FF (Hoffmann & Brafman 2005), the planner behind seed
000's "A Knowledge-engineering-enhanced AI planner": an action applies when its
precondition holds in *every* world of the belief; effects apply per world; an action
with ``:observe (p)`` splits the belief into the worlds where ``p`` is true and those where
it is false, and the plan branches; the goal must hold in every world.  A sensing action
with an effect observes the world its effect leaves (Contingent-FF's and CLG's reading,
and unified-planning's: the observation is made in the resulting state), so
``:effect (not (p)) :observe (p)`` always observes ``p`` false; planner, validator and
both plan formats agree on it.  A sensing action whose outcome is already known is still
used for its effect; its plan node then has the same successor on both branches.

The seed's Discussion notes that Contingent-FF stops coping as protocols grow, and points
to planners built on fully observable non-deterministic (FOND) techniques (PO-PRP, Muise,
McIlraith & Belle 2014).  This search follows that route inside the AO* family (Nilsson
1980; Hansen & Zilberstein 2001 for LAO*'s graphs with cycles):

1. The explicit AND-OR graph has one OR node per belief (:mod:`~carebook.planner.belief`,
   so equal beliefs are one node) and one AND connector per useful action.
2. An *open* belief -- the root, or an outcome of a sensing step not handled yet -- is
   expanded by a *weak plan*: A* over beliefs on the all-outcomes determinisation (the
   search picks each sensing outcome), guided by ``h_add`` on knowledge literals
   (:mod:`~carebook.planner.heuristic`) and trying the relaxed plan's helpful actions
   first, ending at the goal or at any belief already
   **solved** (AO*'s SOLVED label: a node all of whose plan leads to the goal).  Reusing
   solved beliefs is what merges branches into a DAG.
3. The weak plan's steps become the marked connectors of the partial solution graph; the
   other outcome of each sensing step becomes a new open tip.  Tips are expanded deepest
   first, so a later branch usually meets a solved belief and stops.
4. Dead ends: a belief whose possibility relaxation cannot reach the goal, or from which
   no weak plan exists, is dead; every connector into it is withdrawn and its parents are
   opened again (PRP's forbidden state-action pairs).  The root dead means unsolvable.
5. Limits on expanded beliefs and on time end the search with status ``timeout``; so
   does the optional height limit when it cut a weak plan short (the search has no depth
   limit of its own: a plan of any length is found, and "unsolvable" is only said when
   no limit was reached).

Plans are not guaranteed optimal, but every branch is a shortest-found weak plan, so no
step is useless; the plan graph is a DAG whose size follows the distinct beliefs, not the
tree.  The exhaustive first planner lives on in :mod:`carebook.planner.reference`.
"""

from __future__ import annotations

import heapq
import itertools
import time
from dataclasses import dataclass

from carebook.pddl import Domain, Problem
from carebook.planner.belief import Belief, BeliefSpace, BeliefSpaceTimeoutError
from carebook.planner.graph import PlanGraph, PlanNode, number_plan
from carebook.planner.grounding import GroundingTimeoutError, GroundTask, ground
from carebook.planner.heuristic import INFINITY, RelaxedPlanHeuristic

#: a marked connector: the action index and its children (one, or two for sensing)
Connector = tuple[int, tuple[Belief, ...]]
#: one step of a weak plan: belief, action, children, the child the plan follows
Step = tuple[Belief, int, tuple[Belief, ...], Belief]
#: weight of the heuristic in the weak-plan search (``g + WEIGHT * h``)
WEIGHT = 3.0
#: weight of a split's estimated extra work in a weak plan's cost (see weak_plan)
SPLIT_WEIGHT = 1 / WEIGHT


@dataclass(frozen=True)
class PlannerOptions:
    """Limits of one planning call."""

    time_limit: float = 60.0  # [s] compute budget, grounding included
    node_limit: int = 500_000  # belief states expanded before giving up
    max_height: int | None = None  # longest weak plan considered [actions]; None: any


class _LimitReachedError(Exception):
    """Raised inside the search when a limit is reached."""


class _AndOrSearch:
    def __init__(self, space: BeliefSpace, options: PlannerOptions, deadline: float) -> None:
        self.space = space
        self.h = RelaxedPlanHeuristic(space)
        self.options = options
        self.deadline = deadline
        self.expanded = 0
        self.weak_plans = 0
        self.solved: dict[Belief, Connector] = {}
        self.parents: dict[Belief, dict[Belief, None]] = {}
        self.complete: set[Belief] = set()  # SOLVED: every branch below reaches the goal
        self.dead: set[Belief] = set()
        self.height_cut = False  # a weak plan was cut at max_height: "dead" is unproven
        self._goal: dict[Belief, bool] = {}
        self._successors: dict[Belief, list[Connector]] = {}

    # -- the explicit graph -----------------------------------------------------------
    def is_goal(self, belief: Belief) -> bool:
        known = self._goal.get(belief)
        if known is None:
            known = self._goal[belief] = self.space.is_goal(belief)
        return known

    def terminal(self, belief: Belief) -> bool:
        return belief in self.complete or self.is_goal(belief)

    def successors(self, belief: Belief) -> list[Connector]:
        out = self._successors.get(belief)
        if out is None:
            out = self._successors[belief] = self.space.successors(belief)
        return out

    def tick(self) -> None:
        self.expanded += 1
        if self.expanded > self.options.node_limit:
            raise _LimitReachedError(
                f"node limit of {self.options.node_limit} belief states reached")
        # every expansion: one clock read (~0.1 us) is nothing next to an expansion, which
        # takes ~0.1 ms on small tasks and tens of ms on escalation 3000
        if time.perf_counter() > self.deadline:
            raise _LimitReachedError(f"{_time_limit(self.options)} reached")

    # -- weak plans --------------------------------------------------------------------
    def weak_plan(self, start: Belief) -> list[Step] | None:
        """A weak plan from ``start``: through FF's helpful actions first, else any.

        The first search follows only actions that give a literal the relaxed plan
        reaches in one step (Hoffmann & Nebel 2001, section 5.1:
        :meth:`~carebook.planner.heuristic.RelaxedPlanHeuristic.helpful`); FF prunes the
        same way and falls back to a complete search when that fails, as here -- so
        pruning never turns a solvable belief into a dead one.  On grid 5 it cuts the
        beliefs expanded from 5,615 to 154 (the plateau of walking back for a key is
        crossed along the relaxed plan's moves, not in every direction).
        """
        steps = self._weak_plan(start, helpful_only=True)
        if steps is None and start not in self.dead:
            steps = self._weak_plan(start, helpful_only=False)
        return steps

    def _weak_plan(self, start: Belief, helpful_only: bool) -> list[Step] | None:
        """A* from ``start`` to the goal or a solved belief, choosing sensing outcomes.

        The cost ``g`` of a path counts one per action plus, for every outcome it does
        not follow, how much more that outcome is estimated to need than the one
        followed (zero if it is already solved), weighed by :data:`SPLIT_WEIGHT`: the
        work a split adds to the partial solution graph, assuming the branches meet
        again.  So sensing is put off until it is needed -- but at ``1/W``, so that it
        never puts a split the goal needs behind every
        sibling of a plateau: with the full weight, find-person over a complete graph
        of N rooms expanded all N moves before looking into the first room (858 beliefs
        for 40 rooms; 118 with it, the same plan).  Beliefs are taken in order of
        ``g + W h`` (weighted A*, Pohl 1970; ``W`` = :data:`WEIGHT`), which runs down a
        plateau of equally good orders -- M medications can be handled in M! orders --
        instead of across it; ties go to the deeper belief (smaller ``h``), then to
        fewer sensing steps.
        """
        h0 = self.h(start)
        if h0 == INFINITY:
            self.dead.add(start)
            return None
        self.weak_plans += 1
        cost = {start: 0.0}
        depth = {start: 0}
        sensed = {start: 0}
        came: dict[Belief, tuple[Belief, int, tuple[Belief, ...]]] = {}
        order = itertools.count()
        queue = [(WEIGHT * h0, h0, 0, next(order), start)]
        closed: set[Belief] = set()
        pending: set[Belief] = set()  # pushed with their parent's value, not evaluated
        while queue:
            _, guess, _, _, belief = heapq.heappop(queue)
            if belief in closed:
                continue
            if belief is not start and self.terminal(belief):
                return self._path(start, belief, came)
            if belief in pending:  # lazy evaluation: now it is taken, evaluate it
                pending.discard(belief)
                value = self.h(belief)
                if value == INFINITY:
                    self.dead.add(belief)
                    continue
                if value > guess:  # back in the queue at its own value
                    heapq.heappush(queue, (cost[belief] + WEIGHT * value, value,
                                           sensed[belief], next(order), belief))
                    continue
            closed.add(belief)
            self.tick()
            below = depth[belief] + 1
            if self.options.max_height is not None and below > self.options.max_height:
                self.height_cut = True
                continue
            # no relaxed plan to follow (only possibility's estimate): children wait with
            # this belief's value and are evaluated when taken
            lazy = not helpful_only and belief in self.h.blind
            guess = self.h(belief)
            for index, children in self.successors(belief):
                if helpful_only and not self.h.helpful(belief, index):
                    continue
                splits = sensed[belief] + (children[0] is not children[-1])
                values = []
                for child in children:
                    if time.perf_counter() > self.deadline:  # one belief may have
                        raise _LimitReachedError(f"{_time_limit(self.options)} reached")
                    if self.terminal(child):
                        value = 0.0
                    elif child in self.dead:  # thousands of children
                        value = INFINITY
                    elif lazy and child not in self.h.cache:
                        value = guess
                        pending.add(child)
                    else:
                        value = self.h(child)
                    if value == INFINITY:
                        self.dead.add(child)
                        break
                    values.append(value)
                else:
                    for child, value in zip(children, values, strict=True):
                        extra = SPLIT_WEIGHT * sum(max(0.0, other - value) for other in values)
                        paid = cost[belief] + 1 + extra
                        if paid < cost.get(child, INFINITY):
                            cost[child] = paid
                            depth[child] = below
                            sensed[child] = splits
                            came[child] = (belief, index, children)
                            heapq.heappush(queue, (paid + WEIGHT * value, value, splits,
                                                   next(order), child))
        return None

    @staticmethod
    def _path(start: Belief, end: Belief, came: dict) -> list[Step]:
        steps: list[Step] = []
        belief = end
        while belief != start:
            parent, index, children = came[belief]
            steps.append((parent, index, children, belief))
            belief = parent
        steps.reverse()
        return steps

    # -- the partial solution graph --------------------------------------------------------
    def mark(self, steps: list[Step], tips: list[Belief]) -> None:
        """Make a weak plan's steps the marked connectors; open the other outcomes."""
        for belief, index, children, _ in steps:
            old = self.solved.get(belief)
            if old is not None:
                for child in old[1]:
                    self.parents.get(child, {}).pop(belief, None)
            self.solved[belief] = (index, children)
            for child in children:
                self.parents.setdefault(child, {})[belief] = None
        for _, _, children, chosen in steps:
            for child in children:
                if child != chosen and child not in self.solved and not self.terminal(child):
                    tips.append(child)
        for belief, _, _, _ in reversed(steps):
            self.settle(belief)

    def settle(self, belief: Belief) -> None:
        """Label ``belief`` SOLVED if all its children are, and propagate upwards."""
        work = [belief]
        while work:
            node = work.pop()
            if node in self.complete or node not in self.solved:
                continue
            if all(self.terminal(child) for child in self.solved[node][1]):
                self.complete.add(node)
                work.extend(self.parents.get(node, ()))

    def withdraw(self, belief: Belief, tips: list[Belief]) -> None:
        """``belief`` is dead: withdraw every connector into it and reopen its parents."""
        self.dead.add(belief)
        for parent in self.parents.pop(belief, {}):
            connector = self.solved.pop(parent, None)
            if connector is None:
                continue
            for child in connector[1]:
                self.parents.get(child, {}).pop(parent, None)
            tips.append(parent)

    def open_tips(self, root: Belief) -> list[Belief]:
        """Unsolved beliefs reachable from the root through marked connectors."""
        seen, stack, tips = {root}, [root], []
        while stack:
            belief = stack.pop()
            if self.is_goal(belief):
                continue
            connector = self.solved.get(belief)
            if connector is None:
                tips.append(belief)
                continue
            for child in connector[1]:
                if child not in seen:
                    seen.add(child)
                    stack.append(child)
        return tips[::-1]

    def search(self, root: Belief) -> bool:
        """Grow the solution graph until the root is SOLVED (True) or dead (False)."""
        tips = [root]
        while tips:
            while tips:
                belief = tips.pop()
                if belief in self.dead:
                    self.withdraw(belief, tips)
                    continue
                if belief in self.solved or self.terminal(belief):
                    continue
                steps = self.weak_plan(belief)
                if steps is None:
                    self.withdraw(belief, tips)
                else:
                    self.mark(steps, tips)
            if root in self.dead:
                return False
            tips = self.open_tips(root)
        return True


def plan_task(task: GroundTask, options: PlannerOptions | None = None,
              started: float | None = None) -> PlanGraph:
    """Plan for an already grounded task (see :func:`plan`)."""
    options = options or PlannerOptions()
    started = time.perf_counter() if started is None else started
    deadline = started + options.time_limit
    try:
        space = BeliefSpace(task, deadline)
    except BeliefSpaceTimeoutError:
        return PlanGraph("timeout", seconds=time.perf_counter() - started,
                         reason=f"gave up: {_time_limit(options)} reached while building "
                                "the belief space",
                         stats={"actions": len(task.actions), "fluents": len(task.atoms)})
    search = _AndOrSearch(space, options, deadline)
    root = space.initial

    def finish(status: str, reason: str = "", root_id: str | None = None,
               nodes: dict[str, PlanNode] | None = None) -> PlanGraph:
        stats = {"expanded": search.expanded, "worlds": space.worlds(root),
                 "groups": len(space.group_masks), "actions": len(task.actions),
                 "fluents": len(task.atoms), "tracked": space.relevant.bit_count(),
                 "weak_plans": search.weak_plans, "dead_ends": len(search.dead),
                 "heuristic_calls": search.h.computed,
                 "heuristic_us_per_call": round(1e6 * search.h.seconds
                                                / max(1, search.h.computed), 1)}
        return PlanGraph(status, root_id, nodes or {}, time.perf_counter() - started,
                         reason, stats)

    if space.contradictory:
        return finish("unsolvable", "the initial state is contradictory: no world satisfies "
                      "its oneof/or constraints")
    if time.perf_counter() > deadline:  # building the belief space took it all
        return finish("timeout", f"gave up: {_time_limit(options)} reached before the search")
    try:
        if not search.search(root):
            if search.height_cut:
                return finish("timeout", f"gave up: height limit of {options.max_height} "
                              "steps reached (no plan within it; a longer one may exist)")
            return finish("unsolvable", "no sequence of actions reaches the goal in every "
                          "possible world")
    except _LimitReachedError as limit:
        return finish("timeout", f"gave up: {limit}")
    except BeliefSpaceTimeoutError:  # a relevance fixpoint ran past the deadline
        return finish("timeout", f"gave up: {_time_limit(options)} reached")
    root_id, nodes = number_plan(task, root, search.is_goal, search.solved.__getitem__)
    return finish("solved", root_id=root_id, nodes=nodes)


def plan(domain: Domain, problem: Problem, options: PlannerOptions | None = None, *,
         started: float | None = None) -> PlanGraph:
    """Find a contingent plan for ``problem`` in ``domain``.

    Parameters
    ----------
    domain, problem
        Parsed PDDL (:func:`carebook.pddl.load_domain`, :func:`~carebook.pddl.load_problem`).
    options
        Time, node and height limits; a limit reached gives status ``"timeout"``.
    started
        The :func:`time.perf_counter` value the time limit counts from (default: now);
        ``carebook plan`` passes its own start, so the limit covers reading the files.

    Returns
    -------
    PlanGraph
        ``status`` is ``"solved"``, ``"unsolvable"`` or ``"timeout"``; when solved, a
        plan graph in which equal belief states share one node.
    """
    started = time.perf_counter() if started is None else started
    options = options or PlannerOptions()
    try:
        task = ground(domain, problem, deadline=started + options.time_limit)
    except GroundingTimeoutError:
        return PlanGraph("timeout", seconds=time.perf_counter() - started,
                         reason=f"gave up: {_time_limit(options)} reached while grounding")
    return plan_task(task, options, started)


def _time_limit(options: PlannerOptions) -> str:
    return f"time limit of {options.time_limit:g} s"
