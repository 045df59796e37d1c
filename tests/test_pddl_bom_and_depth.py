"""Files saved with a byte-order mark, and formulas nested deeper than Python recurses."""

from __future__ import annotations

import pytest

from carebook.pddl import (
    PddlError,
    load_domain,
    parse_domain,
    parse_problem,
    write_domain,
    write_problem,
)

DOMAIN = "(define (domain d) (:predicates (p)) (:action a :effect (p)))"
BAD = "(define (domain d) (:predicates (p)) (:action a :effect (q)))"  # q at 1:58


def test_a_leading_byte_order_mark_is_ignored(tmp_path):
    path = tmp_path / "notepad.pddl"
    path.write_bytes(b"\xef\xbb\xbf" + DOMAIN.encode())
    expected = parse_domain(DOMAIN)
    assert load_domain(path) == expected
    assert parse_domain("\ufeff" + DOMAIN) == expected
    assert parse_domain(("\ufeff" + DOMAIN).encode()) == expected


@pytest.mark.parametrize("text", ["\ufeff" + BAD, ("\ufeff" + BAD).encode()])
def test_columns_on_the_first_line_do_not_count_the_mark(text):
    with pytest.raises(PddlError) as caught:
        parse_domain(text)
    assert (caught.value.line, caught.value.column) == (1, 58)
    assert "undeclared predicate 'q'" in caught.value.message


def nested(depth: int, op: str = "and") -> str:
    return ("(define (domain d) (:predicates (p))\n  (:action a :precondition "
            + f"({op} " * depth + "(p)" + ")" * depth + "))")


@pytest.mark.parametrize("op", ["and", "not"])
def test_too_deep_to_check_says_where(op):
    with pytest.raises(PddlError) as caught:
        parse_domain(nested(5000, op))
    error = caught.value
    assert (error.line, error.column) == (2, 28)  # where the deep precondition starts
    assert "nested too deeply to check (5001 levels)" in error.message


@pytest.mark.parametrize("depth", [1000, 20000])
def test_deep_formulas_are_written_and_read_back(depth):
    domain = parse_domain(nested(depth), check=False)
    text = write_domain(domain)
    assert write_domain(parse_domain(text, check=False)) == text
    assert text.count("(and") == depth


def test_deep_problem_formulas_are_written():
    deep = "(or " * 3000 + "(p)" + ")" * 3000
    problem = parse_problem(f"(define (problem x) (:domain d) (:init {deep}) (:goal {deep}))",
                            check=False)
    text = write_problem(problem)
    assert write_problem(parse_problem(text, check=False)) == text

