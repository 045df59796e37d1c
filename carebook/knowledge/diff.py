"""What a customisation changed in the plan, for a caregiver to check.

Seed 000, "Results" (Figures 6 and 7): "The green actions in the customized plan were
added by the planner to fulfill the expectations of the caregivers".  A step of the new
plan is *added* when no step of the old plan does the same thing, and a step of the old
plan is *gone* when no step of the new plan does (both ways a sensor read again counts as
the same sensor, so the baseline's steps after a re-read are not new).  Each change is
told in plain language ("New: if the person cannot find the bottle, the robot looks for
the medication bottle."), using the caregiver's own words for the moment a new step
joins the protocol.  Drawing the highlighted plan is
:mod:`carebook.ui.plan_diff`'s job; this module only computes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from carebook.pddl import Domain
from carebook.planner.graph import PlanGraph, PlanNode
from carebook.planner.wording import Wording


@dataclass(frozen=True)
class PlanDiff:
    """The difference between two plans.

    Attributes
    ----------
    added
        Ids of the new plan's nodes that are new steps (to paint green).
    gone
        Grounded actions of the old plan the new plan no longer does.
    lines
        The changes in plain language, new steps in plan order, then those gone.
    warnings
        Calls for help the new plan no longer makes on some branch
        (:mod:`carebook.knowledge.safety`), told before everything else.
    """

    added: tuple[str, ...] = ()
    gone: tuple[str, ...] = ()
    lines: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()

    def __bool__(self) -> bool:
        return bool(self.added or self.gone)

    def to_json(self) -> dict:
        return {"added": list(self.added), "gone": list(self.gone), "lines": list(self.lines),
                "warnings": list(self.warnings)}

    def warning_lines(self) -> tuple[str, ...]:
        """The lost calls for help, one ``Warning:`` line each, as they are told first."""
        return tuple(f"Warning: {_upper(w)}." for w in self.warnings)

    def text(self) -> str:
        return "\n".join([*self.warning_lines(), *(self.lines or ["No change to the plan."])])


def _upper(sentence: str) -> str:
    return sentence[:1].upper() + sentence[1:]


def _lower(sentence: str) -> str:
    return sentence[:1].lower() + sentence[1:]


def _parents(graph: PlanGraph) -> dict[str, tuple[PlanNode, bool | None]]:
    """The first parent (breadth-first) of each node, with the edge's observed value."""
    parents: dict[str, tuple[PlanNode, bool | None]] = {}
    for node in graph.walk():
        for value, child in node.successors():
            parents.setdefault(child, (node, value))
    return parents


def plan_diff(old: PlanGraph, new: PlanGraph, domain: Domain, wording: Wording,
              reasons: Mapping[str, str] | None = None,
              same: Mapping[str, str] | None = None,
              old_domain: Domain | None = None) -> PlanDiff:
    """Compare the ``old`` and ``new`` plans.

    Parameters
    ----------
    old, new
        Solved plan graphs (the baseline's and the customised one).
    domain
        The domain of ``new`` (for wording).
    wording
        Words for both plans' actions and observations.
    reasons
        Action schema -> the caregiver's words for when it happens ("the person cannot
        find the bottle"), used for the step where a customisation joins the plan.
    same
        Object -> object it stands for (a sensor read again -> the sensor), so that
        doing the same thing on a re-read sensor is counted neither as a new step nor as
        a step gone.
    old_domain
        The domain of ``old``, for wording the steps gone (default ``domain``).
    """
    reasons = reasons or {}
    same = same or {}

    def canonical(action: str) -> str:
        return " ".join(same.get(word, word) for word in action.split(" "))

    # one comparison both ways: a step on a re-read sensor is the step on the sensor
    old_canonical = {canonical(node.action) for node in old.walk()}
    new_nodes = list(new.walk())
    added = [node.id for node in new_nodes if canonical(node.action) not in old_canonical]
    new_canonical = {canonical(node.action) for node in new_nodes}
    gone = [node.action for node in old.walk() if canonical(node.action) not in new_canonical]
    parents = _parents(new)
    lines = []
    for node_id in added:
        node = new.nodes[node_id]
        sentence = _lower(wording.action(node, domain))
        parent = parents.get(node_id)
        fresh = parent is None or parent[0].id not in added
        if node.schema in reasons and fresh:
            lines.append(f"New: if {reasons[node.schema]}, {sentence}")
        elif parent is not None and parent[0].is_sensing:
            when = wording.observation(str(parent[0].observe), bool(parent[1]), domain)
            lines.append(f"New: if {when}, {sentence}")
        elif parent is not None:
            lines.append(f"New: then {sentence}")
        else:
            lines.append(f"New: first, {sentence}")
    for action in dict.fromkeys(gone):
        node = PlanNode("gone", action)
        lines.append(f"No longer: {_lower(wording.action(node, old_domain or domain))}")
    return PlanDiff(tuple(added), tuple(dict.fromkeys(gone)), tuple(lines))
