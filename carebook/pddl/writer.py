"""Write contingent PDDL models as pretty, standard PDDL text.

The output is the dialect Contingent-FF reads (seed 000, Figures 2, 3, 9) in its standard
spelling: ``(:domain ...)`` without a blank after the colon, no commas in typed lists,
lower-case names, one ``(:action ...)`` block per action with ``:observe`` where the
action senses.  For every model ``m`` the parser gives back an equal model:
``parse_domain(write_domain(m)) == m`` and likewise for problems.
"""

from __future__ import annotations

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
    PredicateDecl,
    Problem,
    TypedName,
    Unknown,
    When,
)

__all__ = ["write_domain", "write_formula", "write_problem"]

_WIDTH = 88  # formulas that fit in this many columns stay on one line
_STEP = "  "
_HEAD = {And: "and", Or: "or", OneOf: "oneof"}


def _typed_groups(names: tuple[TypedName, ...] | list[TypedName]) -> list[str]:
    """``["a b - t", "c - u"]``; ``- object`` is left out only for the last group."""
    groups: list[tuple[str, list[str]]] = []
    for item in names:
        if groups and groups[-1][0] == item.type:
            groups[-1][1].append(item.name)
        else:
            groups.append((item.type, [item.name]))
    out = []
    for i, (type_, members) in enumerate(groups):
        typed = type_ != "object" or i < len(groups) - 1
        out.append(" ".join(members) + (f" - {type_}" if typed else ""))
    return out


def _typed(names: tuple[TypedName, ...] | list[TypedName]) -> str:
    return " ".join(_typed_groups(names))


def _pieces(f: Formula) -> list[str | Formula]:
    """``f`` on one line as text with its subformulas left in place."""
    if isinstance(f, Atom):
        return [str(f)]
    if isinstance(f, Not):
        return ["(not ", f.arg, ")"]
    if isinstance(f, Unknown):
        return ["(unknown ", f.atom, ")"]
    if isinstance(f, And | Or | OneOf):
        out: list[str | Formula] = ["(" + _HEAD[type(f)]]
        for part in f.parts:
            out += [" ", part]
        return [*out, ")"]
    if isinstance(f, Forall):
        return [f"(forall ({_typed(f.params)}) ", f.body, ")"]
    if isinstance(f, When):
        return ["(when ", f.condition, " ", f.effect, ")"]
    raise TypeError(f"not a PDDL formula: {f!r}")


def _flat(f: Formula, width: int | None = None) -> str | None:
    """``f`` on one line, or None if that is wider than ``width``.

    Iterative, so any depth of nesting can be written; with ``width`` it stops as soon
    as the line is too wide, so trying a formula costs a line, not the whole formula.
    """
    out: list[str] = []
    stack: list[str | Formula] = [f]
    length = 0
    while stack:
        item = stack.pop()
        if isinstance(item, str):
            out.append(item)
            length += len(item)
            if width is not None and length > width:
                return None
        else:
            stack.extend(reversed(_pieces(item)))
    return "".join(out)


def write_formula(f: Formula, indent: int = 0) -> str:
    """Write ``f``; a formula wider than the page breaks over indented lines.

    ``indent`` is the column where the formula starts (continuation lines are indented
    from it); the first line itself is not indented.  A formula that starts past the
    page width (nested some 40 levels deep) is written on one line: indenting further
    would only add blanks, and breaking stays shallow whatever the depth.
    """
    if isinstance(f, Atom | Unknown) or indent >= _WIDTH:
        return str(_flat(f))
    flat = _flat(f, _WIDTH - indent)
    if flat is not None:
        return flat
    pad = " " * (indent + len(_STEP))
    if isinstance(f, And | Or | OneOf):
        parts = [pad + write_formula(p, len(pad)) for p in f.parts]
        return "(" + _HEAD[type(f)] + "\n" + "\n".join(parts) + ")"
    if isinstance(f, Not):
        return "(not " + write_formula(f.arg, indent + 5) + ")"
    if isinstance(f, Forall):
        body = write_formula(f.body, len(pad))
        return f"(forall ({_typed(f.params)})\n{pad}{body})"
    if isinstance(f, When):
        cond = write_formula(f.condition, len(pad))
        effect = write_formula(f.effect, len(pad))
        return f"(when\n{pad}{cond}\n{pad}{effect})"
    raise TypeError(f"not a PDDL formula: {f!r}")


def _section(keyword: str, body: list[str], indent: str = _STEP) -> list[str]:
    if not body:
        return [f"{indent}({keyword})"]
    inner = indent + _STEP
    return [f"{indent}({keyword}", *(inner + line for line in body), f"{indent})"]


def _predicate(decl: PredicateDecl) -> str:
    params = _typed(decl.params)
    return f"({decl.name} {params})" if params else f"({decl.name})"


def _action(action: Action) -> list[str]:
    pad = _STEP * 2
    lines = [f"{_STEP}(:action {action.name}"]
    if action.parameters:
        lines.append(f"{pad}:parameters ({_typed(action.parameters)})")
    for keyword, part in (("precondition", action.precondition), ("effect", action.effect),
                          ("observe", action.observe)):
        if part is not None:
            start = len(pad) + len(keyword) + 2
            lines.append(f"{pad}:{keyword} {write_formula(part, start)}")
    lines.append(f"{_STEP})")
    return lines


def write_domain(domain: Domain) -> str:
    """Write a domain as PDDL text (ends with a newline)."""
    lines = [f"(define (domain {domain.name})"]
    if domain.requirements:
        lines.append(f"{_STEP}(:requirements {' '.join(domain.requirements)})")
    if domain.types:
        types = [TypedName(name, parent) for name, parent in domain.types]
        lines += _section(":types", _typed_groups(types))
    if domain.constants:
        lines += _section(":constants", _typed_groups(domain.constants))
    if domain.predicates:
        lines += _section(":predicates", [_predicate(p) for p in domain.predicates])
    for action in domain.actions:
        lines += ["", *_action(action)]
    lines.append(")")
    return "\n".join(lines) + "\n"


def write_problem(problem: Problem) -> str:
    """Write a problem as PDDL text (ends with a newline)."""
    lines = [f"(define (problem {problem.name})", f"{_STEP}(:domain {problem.domain_name})"]
    if problem.requirements:
        lines.append(f"{_STEP}(:requirements {' '.join(problem.requirements)})")
    if problem.objects:
        lines += _section(":objects", _typed_groups(problem.objects))
    start = len(_STEP) * 2
    lines += _section(":init", [write_formula(f, start) for f in problem.init])
    if problem.goal is not None:
        lines.append(f"{_STEP}(:goal {write_formula(problem.goal, len(_STEP) + 7)})")
    lines.append(")")
    return "\n".join(lines) + "\n"
