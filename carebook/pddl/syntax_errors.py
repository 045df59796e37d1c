"""Lark's syntax errors told in words: what was found, what was expected, and where.

A lark ``UnexpectedToken`` or ``UnexpectedCharacters`` becomes a :class:`PddlError` at the
offending token that names the expected tokens as a reader knows them ("a variable such
as ?x", "':precondition'"); an unexpected end of file points at the ``(`` never closed;
a problem given where a domain is expected (or the other way round) says so (DESIGN,
"Rules of the house": ``PddlError`` with file, line and column).
"""

from __future__ import annotations

from typing import Any

from lark import Token
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from carebook.pddl.errors import PddlError

__all__ = ["syntax_error"]

_WORDS = {
    "LP": "'('", "RPAR": "')'", "NAME": "a name", "VARIABLE": "a variable such as ?x",
    "MINUS": "'-'", "COMMA": "','", "REQ_KEY": "a requirement such as :typing",
    "$END": "the end of the file", "<END-OF-FILE>": "the end of the file",
}


def _word(terminal: str) -> str:
    if terminal in _WORDS:
        return _WORDS[terminal]
    if terminal.startswith("K_"):
        return f"':{terminal[2:].lower()}'"
    return f"'{terminal.strip('_').lower()}'"


def _expected(terminals: set[str] | frozenset[str]) -> str:
    order = {name: i for i, name in enumerate(_WORDS)}
    words = list(dict.fromkeys(
        _word(t) for t in sorted(terminals, key=lambda t: (order.get(t, -1), t))))
    if len(words) <= 1:
        return "".join(words) or "nothing more"
    return ", ".join(words[:-1]) + " or " + words[-1]


def _unclosed(stack: Any) -> Token | None:
    """The innermost '(' on lark's value stack that no shifted ')' matches yet."""
    opened: list[Token] = []
    for item in stack or ():
        if isinstance(item, Token) and item.type == "LP":
            opened.append(item)
        elif isinstance(item, Token) and item.type == "RPAR" and opened:
            opened.pop()
    return opened[-1] if opened else None


def _describe(token: Token) -> str:
    if token.type == "NAME":
        return f"name '{token}'"
    if token.type == "VARIABLE":
        return f"variable '{token}'"
    return f"'{token}'"


def _hint(token: Token, start: str) -> str:
    if token.type == "_PROBLEM" and start == "domain":
        return " (this is a problem, not a domain)"
    if token.type == "_DOMAIN" and start == "problem":
        return " (this is a domain, not a problem)"
    return ""


def syntax_error(err: UnexpectedInput, text: str, file: str, start: str) -> PddlError:
    """Translate a lark error into a located :class:`PddlError` saying what was expected."""
    if isinstance(err, UnexpectedToken):
        token, expected = err.token, _expected(err.expected)
        if token.type == "$END":
            lp = _unclosed(getattr(err.state, "value_stack", None))
            if lp is not None:
                return PddlError(
                    f"unexpected end of file: the '(' opened here is never closed "
                    f"(expected {expected})", file, lp.line, lp.column,
                )
            return PddlError(
                f"unexpected end of file, expected {expected}", file, token.line or 1,
                token.column or 1,
            )
        return PddlError(
            f"unexpected {_describe(token)}, expected {expected}{_hint(token, start)}",
            file, token.line, token.column,
        )
    if isinstance(err, UnexpectedCharacters):
        char = text[err.pos_in_stream] if 0 <= err.pos_in_stream < len(text) else "?"
        if char == "=" and text[:err.pos_in_stream].rstrip().endswith("("):
            return PddlError(  # CLG's and IPC files write (not (= ?a ?b)) in preconditions
                "equality '(= ...)' is not supported: the dialect has no built-in "
                "predicates; state the pairs in a static predicate of the problem instead "
                "(e.g. (different a b) in :init)", file, err.line, err.column)
        return PddlError(
            f"unexpected character {char!r}, expected {_expected(err.allowed or set())}",
            file, err.line, err.column,
        )
    return PddlError(f"cannot read this PDDL: {err}", file, getattr(err, "line", None),
                     getattr(err, "column", None))
