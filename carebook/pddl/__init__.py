"""carebook.pddl — the contingent PDDL dialect of the seed (Contingent-FF's).

Parse and write domains and problems; every mistake raises :class:`PddlError` with
file, line and column.

Names are loaded on first use (PEP 562), so importing the model (plain dataclasses) does
not build the lark parser, and nothing here imports unified-planning until asked.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from carebook.lazy_names import lazy_names

#: public name -> the submodule that defines it
_WHERE = {
    **dict.fromkeys(("Action", "And", "Atom", "Domain", "Forall", "Formula", "Not", "OneOf",
                     "Or", "Pos", "PredicateDecl", "Problem", "TypedName", "Unknown", "When"),
                    "model"),
    "PddlError": "errors",
    **dict.fromkeys(("load_domain", "load_problem", "parse_domain", "parse_problem"), "parser"),
    **dict.fromkeys(("write_domain", "write_formula", "write_problem"), "writer"),
    "to_unified_planning": "unified",
}

__all__ = [
    "Action", "And", "Atom", "Domain", "Forall", "Formula", "Not", "OneOf", "Or",
    "PddlError", "Pos", "PredicateDecl", "Problem", "TypedName", "Unknown", "When",
    "load_domain", "load_problem", "parse_domain", "parse_problem", "write_domain", "write_formula",
    "write_problem",
]

if TYPE_CHECKING:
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


__getattr__, __dir__ = lazy_names(__name__, _WHERE, globals())
