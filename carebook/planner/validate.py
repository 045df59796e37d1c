"""Plan validation: simulate a plan graph in every initial world.

A contingent plan is valid when, started in any world the initial belief allows, every
action it reaches is applicable in that world, every sensing node observes the fact its
action senses, and execution ends at ``goal`` with the goal true (Hoffmann & Brafman
2005).  The validator shares only grounding with the planner, not its search, so tests use
it as an independent check on every plan they produce.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from carebook.pddl import Domain, Problem
from carebook.planner.graph import GOAL, PlanGraph
from carebook.planner.grounding import GroundTask, apply_effects, ground, holds


@dataclass
class Validation:
    """The verdict of :func:`validate`: ``valid`` and, if not, what went wrong where."""

    valid: bool
    worlds: int
    problems: list[str] = field(default_factory=list)

    def __bool__(self) -> bool:
        return self.valid


def validate(graph: PlanGraph, domain: Domain, problem: Problem,
             task: GroundTask | None = None, max_problems: int = 10) -> Validation:
    """Check ``graph`` against ``domain``/``problem`` in every initial world.

    Parameters
    ----------
    graph
        A solved plan graph.
    domain, problem
        The task it claims to solve.
    task
        The grounded task, if already at hand.
    max_problems
        Stop collecting after this many problems.
    """
    if not graph.solved or graph.root is None:
        return Validation(False, 0, [f"plan status is {graph.status}, not solved"])
    task = task or ground(domain, problem)
    by_name = {action.name: action for action in task.actions}
    problems: list[str] = []
    for number, world in enumerate(task.initial_worlds):
        trouble = _run(graph, task, by_name, world)
        if trouble:
            facts = ", ".join(task.describe_world(world)) or "nothing true"
            problems.append(f"initial world {number} ({facts}): {trouble}")
            if len(problems) >= max_problems:
                break
    return Validation(not problems, len(task.initial_worlds), problems)


def _run(graph: PlanGraph, task: GroundTask, by_name: dict, world: int) -> str | None:
    node_id = graph.root
    for _ in range(len(graph.nodes) + 1):
        if node_id == GOAL:
            return None if holds(task.goal, world) else "reaches 'goal' but the goal is false"
        node = graph.nodes.get(str(node_id))
        if node is None:
            return f"successor {node_id!r} is not a node of the plan"
        action = by_name.get(node.action)
        if action is None:
            return f"{node.id}: '{node.action}' is not an action of the task"
        if not holds(action.precondition, world):
            return f"{node.id}: '{node.action}' is not applicable"
        if node.is_sensing:
            if action.observe is None or task.atom_name(action.observe) != node.observe:
                return f"{node.id}: '{node.action}' does not observe ({node.observe})"
            observed = bool(world >> action.observe & 1)
            world = apply_effects(action, world)
            node_id = node.true if observed else node.false
        else:
            if action.is_sensing:
                return f"{node.id}: sensing action '{node.action}' has a single successor"
            world = apply_effects(action, world)
            node_id = node.next
    return "the plan loops without reaching the goal"
