"""carebook.planner — grounding, contingent planning and plan validation.

``plan(domain, problem)`` returns a :class:`PlanGraph`; ``validate(graph, domain,
problem)`` simulates it in every initial world.
"""

from carebook.planner.graph import GOAL, PlanGraph, PlanNode
from carebook.planner.grounding import GroundAction, GroundTask, ground
from carebook.planner.search import PlannerOptions, plan, plan_task
from carebook.planner.validate import Validation, validate

__all__ = [
    "GOAL", "GroundAction", "GroundTask", "PlanGraph", "PlanNode", "PlannerOptions",
    "Validation", "ground", "plan", "plan_task", "validate",
]
