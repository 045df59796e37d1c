"""The reference contingent planner: exhaustive, over explicit belief states.

The yardstick the fast search (:mod:`carebook.planner.search`) is tested against on tiny
instances.  A belief is the explicit set of worlds (bit masks) the robot cannot tell
apart; the semantics are Contingent-FF's (Hoffmann & Brafman 2005, the planner of seed
000's "A Knowledge-engineering-enhanced AI planner"): an action applies when its
precondition holds in every world, effects apply per world, a sensing action splits the
belief by the value its fact has after its effects, and the goal must hold in every
world.

It builds the *whole* AND-OR graph of beliefs reachable from the initial one, then
computes the least plan height of every belief by value iteration to the fixpoint
(``h = 0`` at the goal, else ``1 + max`` over the children of the best action), so "no
plan" is a proof, not a search giving up.  The plan follows, from the root, the first
action (in grounding order) of least height; heights fall strictly along it, so it has
no cycle.  Exponential in everything -- for tests on tiny tasks only.
"""

from __future__ import annotations

import math
import time

from carebook.pddl import Domain, Problem
from carebook.planner.graph import PlanGraph, PlanNode, number_plan
from carebook.planner.grounding import GroundAction, GroundTask, apply_effects, ground, holds
from carebook.planner.search import PlannerOptions

Belief = frozenset[int]
Edge = tuple[int, tuple[Belief, ...]]


def _successors(task: GroundTask, belief: Belief) -> list[Edge]:
    """Every useful (action index, children): two for sensing, one otherwise."""
    out = []
    for index, action in enumerate(task.actions):
        if not all(holds(action.precondition, w) for w in belief):
            continue
        children = _children(action, belief)
        if children is not None:
            out.append((index, children))
    return out


def _children(action: GroundAction, belief: Belief) -> tuple[Belief, ...] | None:
    """The beliefs after ``action``; a sensing action observes after its effects.

    A sensing action whose outcome is known still counts for its effect: its one outcome
    is both children.  ``None`` if the action changes nothing.
    """
    after = frozenset(apply_effects(action, w) for w in belief)
    if action.observe is not None:
        bit = 1 << action.observe
        yes = frozenset(w for w in after if w & bit)
        no = after - yes
        if yes and no:
            return yes, no
    return None if after == belief else ((after, after) if action.observe is not None
                                         else (after,))


def reference_plan_task(task: GroundTask, options: PlannerOptions | None = None,
                        started: float | None = None) -> PlanGraph:
    """Plan for an already grounded task (see :func:`reference_plan`)."""
    options = options or PlannerOptions()
    started = time.perf_counter() if started is None else started
    deadline = started + options.time_limit
    root: Belief = frozenset(task.initial_worlds)
    goal = {}
    edges: dict[Belief, list[Edge]] = {}

    def finish(status: str, reason: str = "", root_id: str | None = None,
               nodes: dict[str, PlanNode] | None = None) -> PlanGraph:
        stats = {"expanded": len(edges), "worlds": len(root), "actions": len(task.actions),
                 "fluents": len(task.atoms)}
        return PlanGraph(status, root_id, nodes or {}, time.perf_counter() - started,
                         reason, stats)

    if not root:
        return finish("unsolvable", "the initial state is contradictory: no world satisfies "
                      "its oneof/or constraints")
    frontier = [root]
    while frontier:  # the whole reachable AND-OR graph
        belief = frontier.pop()
        if belief in goal:
            continue
        goal[belief] = all(holds(task.goal, w) for w in belief)
        if goal[belief]:
            continue
        if len(edges) >= options.node_limit:
            return finish("timeout", f"gave up: node limit of {options.node_limit} "
                          "belief states reached")
        if time.perf_counter() > deadline:
            return finish("timeout", f"gave up: time limit of {options.time_limit:g} s reached")
        edges[belief] = _successors(task, belief)
        frontier.extend(c for _, children in edges[belief] for c in children if c not in goal)
    height = {b: 0 if reached else math.inf for b, reached in goal.items()}
    changed = True
    while changed:  # least fixpoint of h(b) = min_a 1 + max_children h
        changed = False
        for belief, out in edges.items():
            best = min((1 + max(height[c] for c in children) for _, children in out),
                       default=math.inf)
            if best < height[belief]:
                height[belief] = best
                changed = True
    if height[root] == math.inf:
        return finish("unsolvable", "no sequence of actions reaches the goal in every "
                      "possible world")
    if options.max_height is not None and height[root] > options.max_height:
        return finish("timeout", f"gave up: no plan of height {options.max_height} or less")

    def least_height(belief: Belief) -> Edge:
        """The first action (in grounding order) of least height."""
        return next((i, ch) for i, ch in edges[belief]
                    if 1 + max(height[c] for c in ch) == height[belief])

    root_id, nodes = number_plan(task, root, goal.__getitem__, least_height)
    return finish("solved", root_id=root_id, nodes=nodes)


def reference_plan(domain: Domain, problem: Problem,
                   options: PlannerOptions | None = None) -> PlanGraph:
    """Find a contingent plan of least height for ``problem``, exhaustively.

    Returns
    -------
    PlanGraph
        ``"solved"`` with a plan of least height, ``"unsolvable"`` (proven: no belief
        reachable from the initial one leads to the goal in every world) or
        ``"timeout"``.
    """
    started = time.perf_counter()
    return reference_plan_task(ground(domain, problem), options, started)
