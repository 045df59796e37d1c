"""carebook.pddl — the contingent PDDL dialect of the seed (Contingent-FF's).

Parse and write domains and problems; every mistake raises :class:`PddlError` with
file, line and column.
"""

from carebook.pddl.errors import PddlError
from carebook.pddl.model import (
    Action,
    And,
    Atom,
    Domain,
    Forall,
    Formula,
    Not,
    OneOf,
    Or,
    Pos,
    PredicateDecl,
    Problem,
    TypedName,
    Unknown,
    When,
)
from carebook.pddl.parser import load_domain, load_problem, parse_domain, parse_problem
from carebook.pddl.writer import write_domain, write_formula, write_problem

__all__ = [
    "Action", "And", "Atom", "Domain", "Forall", "Formula", "Not", "OneOf", "Or",
    "PddlError", "Pos", "PredicateDecl", "Problem", "TypedName", "Unknown", "When",
    "load_domain", "load_problem", "parse_domain", "parse_problem", "write_domain", "write_formula",
    "write_problem",
]


def __getattr__(name: str):  # lazy: importing carebook.pddl never imports unified_planning
    if name in ("to_unified_planning", "to_contingent_plan"):
        from carebook.pddl import unified

        return getattr(unified, name)
    raise AttributeError(f"module 'carebook.pddl' has no attribute {name!r}")
