"""Export to unified-planning (AIPlan4EU): a ``ContingentProblem`` and ``ContingentPlan``.

unified-planning reads the same contingent dialect as Contingent-FF once ``:contingent``
is among the requirements, so the problem goes through its own PDDL reader: carebook
writes the domain and problem (:mod:`carebook.pddl.writer`), adds the requirement and
``:parameters ()`` for actions without parameters (which that reader insists on), and
lets unified-planning build its model.  A :class:`~carebook.planner.PlanGraph` then maps
onto unified-planning's plan classes node for node; shared nodes stay shared objects.

Imported lazily (``carebook.pddl.to_unified_planning``) so that ``import carebook.pddl``
never imports unified-planning.
"""

from __future__ import annotations

import dataclasses
import warnings
from typing import TYPE_CHECKING

from carebook.pddl.model import Domain, Problem
from carebook.pddl.writer import write_domain, write_problem

if TYPE_CHECKING:
    from unified_planning.model.contingent_problem import ContingentProblem
    from unified_planning.plans import ContingentPlan

    from carebook.planner.graph import PlanGraph

CONTINGENT = ":contingent"


def unified_planning_texts(domain: Domain, problem: Problem) -> tuple[str, str]:
    """The domain and problem as PDDL text unified-planning's reader accepts."""
    if CONTINGENT not in domain.requirements:
        domain = dataclasses.replace(domain, requirements=(*domain.requirements, CONTINGENT))
    lines = write_domain(domain).split("\n")
    out = []
    for number, line in enumerate(lines):
        out.append(line)
        if line.strip().startswith("(:action ") and not (
                number + 1 < len(lines) and lines[number + 1].strip().startswith(":parameters")):
            out.append(" " * (len(line) - len(line.lstrip()) + 2) + ":parameters ()")
    return "\n".join(out), write_problem(problem)


def to_unified_planning(domain: Domain, problem: Problem) -> ContingentProblem:
    """``problem`` in ``domain`` as a unified-planning ``ContingentProblem``.

    Parameters
    ----------
    domain, problem
        Parsed contingent PDDL (seed 000's dialect).

    Returns
    -------
    unified_planning.model.ContingentProblem
        Fluents, objects, actions (``SensingAction`` for ``:observe``), the initial
        ``unknown``/``oneof``/``or`` constraints and the goal.
    """
    from unified_planning.io import PDDLReader

    domain_text, problem_text = unified_planning_texts(domain, problem)
    with warnings.catch_warnings():  # its reader still calls pyparsing's old names
        warnings.simplefilter("ignore", DeprecationWarning)
        return PDDLReader().parse_problem_string(domain_text, problem_text)


def to_contingent_plan(graph: PlanGraph, up_problem: ContingentProblem) -> ContingentPlan:
    """A solved plan graph as unified-planning's ``ContingentPlan`` over ``up_problem``.

    Each node becomes a ``ContingentPlanNode`` whose ``ActionInstance`` names the
    problem's action and objects; a sensing node has two children keyed by
    ``{observed fluent: TRUE}`` and ``{observed fluent: FALSE}``; the goal ends a branch.
    """
    from unified_planning.plans import ActionInstance, ContingentPlan, ContingentPlanNode

    from carebook.planner.graph import GOAL

    if not graph.solved:
        raise ValueError(f"no plan to convert: status is {graph.status}")
    manager = up_problem.environment.expression_manager
    made: dict[str, ContingentPlanNode] = {}

    def node_for(node_id: str) -> ContingentPlanNode | None:
        if node_id == GOAL:
            return None
        if node_id in made:
            return made[node_id]
        node = graph.nodes[node_id]
        action = up_problem.action(node.schema)
        instance = ActionInstance(action, tuple(up_problem.object(a) for a in node.args))
        made[node_id] = up_node = ContingentPlanNode(instance)
        if node.is_sensing:
            predicate, *args = str(node.observe).split(" ")
            fluent = up_problem.fluent(predicate)(*(up_problem.object(a) for a in args))
            for value, child in ((manager.TRUE(), node.true), (manager.FALSE(), node.false)):
                below = node_for(str(child))
                if below is not None:
                    up_node.add_child({fluent: value}, below)
        else:
            below = node_for(str(node.next))
            if below is not None:
                up_node.add_child({}, below)
        return up_node

    return ContingentPlan(node_for(str(graph.root)), up_problem.environment)
