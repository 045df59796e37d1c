"""Small helpers on PDDL formulas shared by the template, merge and diagnosis modules
(seed 000, "A Knowledge-engineering-enhanced AI planner": wiring plug-ins "by
preconditions and effects")."""

from __future__ import annotations

from collections.abc import Sequence

from carebook.pddl import Action, And, Atom, Formula, TypedName


def atoms(formula: Formula | None) -> list[Atom]:
    """The atoms of a conjunction (an atom alone counts; anything else gives none)."""
    if isinstance(formula, Atom):
        return [formula]
    if isinstance(formula, And):
        return [a for part in formula.parts for a in atoms(part)]
    return []


def conjoin(first: Formula | None, more: Sequence[Formula]) -> Formula | None:
    """``first`` and ``more`` as one conjunction, without repeating a part."""
    parts = [*first.parts] if isinstance(first, And) else [first] if first else []
    for part in more:
        if part not in parts:
            parts.append(part)
    if not parts:
        return None
    return parts[0] if len(parts) == 1 else And(tuple(parts))


def extend(action: Action, params: Sequence[TypedName] = (),
           conditions: Sequence[Formula] = (), effects: Sequence[Formula] = ()) -> Action:
    """``action`` with more parameters, preconditions and effects (same name, position)."""
    return Action(action.name, (*action.parameters, *params),
                  conjoin(action.precondition, conditions),
                  conjoin(action.effect, effects), action.observe, action.pos)
