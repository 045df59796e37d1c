"""Every mistake in a PDDL file is a PddlError with file, line, column and a clear message."""

from __future__ import annotations

import re
import string
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from carebook.pddl import (
    Action,
    And,
    Atom,
    Domain,
    PddlError,
    PredicateDecl,
    TypedName,
    load_domain,
    load_problem,
    parse_domain,
    parse_problem,
)
from carebook.pddl.checks import check_domain

DATA = Path(__file__).parent / "data" / "pddl"
FIG2 = (DATA / "fig2_medication_fragment.pddl").read_text()
FIG3 = (DATA / "fig3_problem.pddl").read_text()
_FIG2_DOMAIN = parse_domain(FIG2)

DOMAIN = """\
(define (domain home)
  (:types room - place place sensor)
  (:constants kitchen - room)
  (:predicates (at ?p - place) (on ?s - sensor) (notified ?m))
{}
)"""


def _error(text: str, *, problem: bool = False, domain: Domain | None = None) -> PddlError:
    def run() -> object:
        if problem:
            return parse_problem(text, "x.pddl", domain)
        return parse_domain(text, "x.pddl")

    with pytest.raises(PddlError) as caught:
        run()
    return caught.value


def _outcome(parse: Callable[..., object], *args: object) -> PddlError | None:
    """Run a parse; return the PddlError it raised (any other exception escapes)."""
    try:
        parse(*args)
    except PddlError as err:
        return err
    return None


def _where(err: PddlError) -> tuple[int | None, int | None]:
    return err.line, err.column


def _marked(text: str) -> tuple[str, tuple[int, int]]:
    """Remove the one ``^`` from ``text``; return the text and the line and column it marked."""
    before, _, after = text.partition("^")
    assert "^" not in after
    return before + after, (before.count("\n") + 1, len(before) - before.rfind("\n"))


def test_marked_helper_counts_from_one() -> None:
    assert _marked("^a") == ("a", (1, 1))
    assert _marked("ab\n  ^c") == ("ab\n  c", (2, 3))


# -- the seed's Figure 9 as printed ----------------------------------------------------


def test_fig9_template_as_printed_names_the_undeclared_variable() -> None:
    path = DATA / "fig9_template_as_printed.pddl"
    with pytest.raises(PddlError) as caught:
        load_domain(path)
    err = caught.value
    assert err.message == (
        "undeclared variable '?as_ob' in action 'enable_as_action' (declared: ?ob, ?asob)")
    assert err.file == str(path)
    assert _where(err) == (37, 37)
    line = path.read_text().splitlines()[err.line - 1]
    assert line[err.column - 1:].startswith("?as_ob)")
    assert str(err) == f"{path}:37:37: {err.message}"


def test_fig9_template_with_the_variable_fixed_stops_at_the_next_one() -> None:
    text = (DATA / "fig9_template_as_printed.pddl").read_text().replace("?as_ob", "?asob")
    err = _error(text)
    assert "'?af_ob'" in err.message
    assert "action 'enable_af_action'" in err.message
    assert _where(err) == (44, 37)
    fixed = parse_domain(text.replace("?af_ob", "?afob"))
    assert fixed.types[0] == ("object", "object")


# -- syntax ----------------------------------------------------------------------------


@pytest.mark.parametrize(("marked", "message"), [
    ("(define (domain d)\n  (:action a :parameters (?x - ^)))",
     "unexpected ')', expected '(' or a name"),
    ("(define (domain d)\n (:predicates (p ?x ^y)))",
     "unexpected name 'y', expected ')', a variable such as ?x, '-' or ','"),
    ("(define (domain d) (:action a ^:pre (p)))",
     "unexpected ':pre', expected ':effect', ':observe', ':parameters', ':precondition' "
     "or ')'"),
    ("(define (domain d)\n  (:action a\n    :precondition (^= ?x ?y)))",
     "equality '(= ...)' is not supported: the dialect has no built-in predicates; state "
     "the pairs in a static predicate of the problem instead (e.g. (different a b) in "
     ":init)"),
    ("(define (domain d)\n  (:action a\n    :precondition (not ( ^= ?x ?y))))",
     "equality '(= ...)' is not supported: the dialect has no built-in predicates; state "
     "the pairs in a static predicate of the problem instead (e.g. (different a b) in "
     ":init)"),
    ("(define (domain d)\n  (:action a\n    :precondition (p ^= ?y)))",
     "unexpected character '=', expected ')', a name or a variable such as ?x"),
    ("(define (domain d)) ^x", "unexpected name 'x', expected the end of the file"),
    ("(define (^problem p))",
     "unexpected 'problem', expected 'domain' (this is a problem, not a domain)"),
    ("(define (domain d)\n  (:types - ^t))", "'- t' must follow the names it gives a type to"),
    ("(define (domain d) (:types a - (^either b c)))",
     "'either' types are not supported: declare a common parent type instead"),
    ("(define (domain d)\n (:predicates (p))\n (:action a :effect (p) ^:effect (p)))",
     "action 'a' has two :effect parts"),
    ("(define (domain d) (:predicates (p))\n  (^:predicates (q)))",
     "domain 'd' has two :predicates parts"),
    ("(define (domain d) (:predicates (p))\n (:action a :observe ^(and (p))))",
     ":observe of action 'a' must be a single positive atom such as (is_on ?s), got (and (p))"),
])
def test_syntax_errors_say_what_was_expected(marked: str, message: str) -> None:
    text, where = _marked(marked)
    err = _error(text)
    assert err.message == message
    assert _where(err) == where
    assert err.file == "x.pddl"


@pytest.mark.parametrize(("text", "where"), [
    ("(define (domain d)\n  (:action a\n    :precondition (and (p ?x) (q)", (3, 19)),
    ("(define (domain d)\n  (:action a :precondition (p ?x)", (2, 3)),
    ("(define (domain d)\n  (:predicates (p ?x", (2, 16)),
    ("(define", (1, 1)),
])
def test_unexpected_end_of_file_points_at_the_unclosed_paren(
    text: str, where: tuple[int, int]
) -> None:
    err = _error(text)
    assert err.message.startswith("unexpected end of file: the '(' opened here is never closed")
    assert _where(err) == where
    line = text.splitlines()[err.line - 1]
    assert line[err.column - 1] == "("


@pytest.mark.parametrize("text", ["", "   ", "; only a comment\n"])
def test_empty_input(text: str) -> None:
    err = _error(text)
    assert err.message == "unexpected end of file, expected '('"


def test_problem_without_domain_and_domain_given_to_parse_problem() -> None:
    err = _error("(define (problem p)\n (:objects a))", problem=True)
    assert err.message == "problem 'p' does not say its domain: expected (:domain NAME)"
    assert _where(err) == (1, 1)
    err = _error("(define (domain d))", problem=True)
    assert err.message.endswith("(this is a domain, not a problem)")
    assert _where(err) == (1, 10)


def test_missing_or_unreadable_files_are_pddl_errors(tmp_path: Path) -> None:
    with pytest.raises(PddlError, match="cannot read the file") as caught:
        load_domain(tmp_path / "missing.pddl")
    assert caught.value.file == str(tmp_path / "missing.pddl")
    binary = tmp_path / "binary.pddl"
    binary.write_bytes(b"(define \xff\xfe")
    with pytest.raises(PddlError, match="not UTF-8"):
        load_problem(binary)


def test_nesting_too_deep_for_the_checks_is_a_pddl_error() -> None:
    depth = 5000
    text = DOMAIN.format("(:action a :precondition " + "(and " * depth + "(at kitchen)"
                         + ")" * depth + ")")
    with pytest.raises(PddlError, match="nested too deeply"):
        parse_domain(text)


# -- garbage in, PddlError out ---------------------------------------------------------

_PDDL_CHARS = string.ascii_letters + string.digits + "()?-:;, \n\t_=#\"'"


@settings(max_examples=300, suppress_health_check=[HealthCheck.too_slow], deadline=None)
@given(st.data())
def test_mutated_seed_files_give_only_pddl_errors(data: st.DataObject) -> None:
    is_problem = data.draw(st.booleans())
    text = FIG3 if is_problem else FIG2
    for _ in range(data.draw(st.integers(1, 4))):
        at = data.draw(st.integers(0, len(text)))
        op = data.draw(st.sampled_from(["delete", "insert", "replace", "truncate"]))
        char = data.draw(st.sampled_from(_PDDL_CHARS))
        if op == "delete":
            text = text[:at] + text[at + 1:]
        elif op == "insert":
            text = text[:at] + char + text[at:]
        elif op == "replace":
            text = text[:at] + char + text[at + 1:]
        else:
            text = text[:at]
    if is_problem:
        err = _outcome(parse_problem, text, "m.pddl", _FIG2_DOMAIN)
    else:
        err = _outcome(parse_domain, text, "m.pddl")
    if err is not None:
        assert err.file == "m.pddl"
        assert err.message
        assert err.line is None or 1 <= err.line <= text.count("\n") + 1


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet=_PDDL_CHARS, max_size=200) | st.text(max_size=60))
def test_random_text_gives_only_pddl_errors(text: str) -> None:
    for parse in (parse_domain, parse_problem):
        err = _outcome(parse, text)
        assert err is None or err.message


@settings(max_examples=100, deadline=None)
@given(st.binary(max_size=80))
def test_random_bytes_give_only_pddl_errors(raw: bytes) -> None:
    err = _outcome(parse_domain, raw)
    assert err is None or err.message


# -- semantic checks -------------------------------------------------------------------


def _action_error(action: str) -> PddlError:
    return _error(DOMAIN.format(action))


@pytest.mark.parametrize(("action", "message"), [
    ("(:action a :effect (^off kitchen))", "undeclared predicate 'off' in action 'a'"),
    ("(:action a :parameters (?m) :effect (^notified ?m ?m))",
     "predicate 'notified' takes 1 argument, got 2 (in action 'a')"),
    ("(:action a :precondition (^on))",
     "predicate 'on' takes 1 argument, got 0 (in action 'a')"),
    ("(:action a :parameters (?x - ^hall))",
     "undeclared type 'hall' (of variable '?x' in action 'a')"),
    ("(:action a :effect (forall (?s - ^gadget) (on ?s)))",
     "undeclared type 'gadget' (of variable '?s' in a forall of action 'a')"),
    ("(:action a :parameters (?p - place) :effect (at ^?q))",
     "undeclared variable '?q' in action 'a' (declared: ?p)"),
    ("(:action a :effect (and (forall (?s - sensor) (on ?s)) (on ^?s)))",
     "undeclared variable '?s' in action 'a' (declared: none)"),
    ("(:action a :effect (at ^bathroom))", "undeclared constant 'bathroom' in action 'a'"),
    ("(:action a :parameters (?s - sensor) :effect (at ^?s))",
     "argument 1 of 'at' must be of type 'place', but '?s' is of type 'sensor' "
     "(in action 'a')"),
    ("(:action a :parameters (?p - place) :effect (on ^?p))",
     "argument 1 of 'on' must be of type 'sensor', but '?p' is of type 'place' "
     "(in action 'a')"),
    ("(:action a :observe (on ^kitchen))",
     "argument 1 of 'on' must be of type 'sensor', but 'kitchen' is of type 'room' "
     "(in action 'a')"),
    ("(:action a :parameters (?x ?y ^?x))", "duplicate variable '?x' in action 'a'"),
    ("(:action a) (:action b) (:action ^a)", "duplicate action 'a'"),
    ("(:action a :precondition ^(oneof (at kitchen)))",
     "'oneof' is not allowed in a condition (in action 'a')"),
    ("(:action a :precondition ^(when (at kitchen) (at kitchen)))",
     "'when' is not allowed in a condition (in action 'a')"),
    ("(:action a :effect ^(unknown (at kitchen)))",
     "'unknown' is not allowed in an effect (in action 'a')"),
    ("(:action a :effect ^(or (at kitchen)))",
     "'or' is not allowed in an effect (in action 'a')"),
    ("(:action a :effect (not ^(and (at kitchen))))",
     "'and' is not allowed in a negated effect (only a single atom may be negated) "
     "(in action 'a')"),
    ("(:action a :effect (when (at kitchen) ^(when (at kitchen) (at kitchen))))",
     "'when' is not allowed in the effect of a 'when' (in action 'a')"),
])
def test_action_errors(action: str, message: str) -> None:
    text, where = _marked(DOMAIN.format("  " + action))
    err = _error(text)
    assert err.message == message
    assert _where(err) == where
    assert where[0] == 5


def test_subtypes_are_accepted_where_a_parent_type_is_expected() -> None:
    domain = parse_domain(DOMAIN.format(
        "(:action a :parameters (?r - room) :effect (and (at ?r) (at kitchen)))"))
    assert domain.action("a").effect == And((Atom("at", ("?r",)), Atom("at", ("kitchen",))))
    assert domain.action("a").parameters == (TypedName("?r", "room"),)


@pytest.mark.parametrize(("head", "message"), [
    ("(:types a b ^a)", "duplicate type 'a'"),
    ("(:types a - ^b)", "undeclared type 'b' (parent of type 'a')"),
    ("(:types ^a - b b - a)", "type 'a' is its own ancestor (a cycle in :types)"),
    ("(:types object - ^thing thing)", "type 'object' is the root and cannot have parent 'thing'"),
    ("(:constants c - ^lamp)", "undeclared type 'lamp' (of constant 'c')"),
    ("(:constants c ^c)", "duplicate constant 'c'"),
    ("(:predicates (p ?x - ^lamp))", "undeclared type 'lamp' (of variable '?x' in predicate 'p')"),
    ("(:predicates (p) (q) (^p ?x))", "duplicate predicate 'p'"),
    ("(:predicates (p ?x ^?x))", "duplicate variable '?x' in predicate 'p'"),
])
def test_declaration_errors(head: str, message: str) -> None:
    text, where = _marked(f"(define (domain d)\n  {head})")
    err = _error(text)
    assert err.message == message
    assert _where(err) == where


# -- problems against a domain ---------------------------------------------------------

_PROBLEM = """\
(define (problem p)
  (:domain shr_contingent)
  (:objects home - landmark m - message s - sensor)
  (:init {})
  (:goal {}))"""


@pytest.mark.parametrize(("init", "goal", "message"), [
    ("(robot_at ^kitchen)", "(is_safe)",
     "undeclared object 'kitchen' in the :init of problem 'p'"),
    ("(robot_at home)", "(^is_happy)",
     "undeclared predicate 'is_happy' in the :goal of problem 'p'"),
    ("(^robot_at home home)", "(is_safe)",
     "predicate 'robot_at' takes 1 argument, got 2 (in the :init of problem 'p')"),
    ("(robot_at ^m)", "(is_safe)",
     "argument 1 of 'robot_at' must be of type 'landmark', but 'm' is of type 'message' "
     "(in the :init of problem 'p')"),
    ("(robot_at ^?x)", "(is_safe)",
     "undeclared variable '?x' in the :init of problem 'p' (declared: none)"),
    ("^(forall (?x) (is_safe))", "(is_safe)",
     "'forall' is not allowed in the :init (in the :init of problem 'p')"),
    ("(oneof ^(unknown (is_on s)))", "(is_safe)",
     "'unknown' is not allowed in a 'oneof' or 'or' of the :init "
     "(in the :init of problem 'p')"),
    ("(is_safe)", "^(unknown (is_safe))",
     "'unknown' is not allowed in a condition (in the :goal of problem 'p')"),
    ("(is_safe)", "(forall (?l - landmark) (notified ^?l))",
     "argument 1 of 'notified' must be of type 'message', but '?l' is of type 'landmark' "
     "(in the :goal of problem 'p')"),
])
def test_problem_errors_against_the_domain(init: str, goal: str, message: str) -> None:
    text, where = _marked(_PROBLEM.format(init, goal))
    err = _error(text, problem=True, domain=parse_domain(FIG2))
    assert err.message == message
    assert _where(err) == where


def test_problem_object_errors() -> None:
    domain = parse_domain(FIG2)
    text, where = _marked("(define (problem p) (:domain shr_contingent)\n"
                          " (:objects a b - sensor ^a))")
    err = _error(text, problem=True)
    assert (err.message, _where(err)) == ("duplicate object 'a'", where)
    text, where = _marked("(define (problem p) (:domain shr_contingent)\n"
                          " (:objects a - ^lamp))")
    err = _error(text, problem=True, domain=domain)
    assert (err.message, _where(err)) == ("undeclared type 'lamp' (of object 'a')", where)


def test_problem_domain_name_must_match() -> None:
    text, where = _marked(FIG3.replace("(: domain shr_contingent)", "(: domain ^other_domain)"))
    err = _error(text, problem=True, domain=parse_domain(FIG2))
    assert err.message == ("problem 'task_conditional_medical' is for domain 'other_domain', "
                           "but the domain given is 'shr_contingent'")
    assert _where(err) == where == (5, 12)


def test_problem_without_a_domain_checks_only_itself() -> None:
    problem = parse_problem(_PROBLEM.format("(anything kitchen)", "(whatever)"))
    assert problem.init == (Atom("anything", ("kitchen",)),)


def test_problem_objects_may_repeat_a_constant_of_the_same_type_only() -> None:
    domain = parse_domain(DOMAIN.format("").replace("(define (domain home)",
                                                    "(define (domain shr_contingent)"))
    ok = "(define (problem p) (:domain shr_contingent) (:objects kitchen - room) (:init))"
    assert parse_problem(ok, domain=domain).objects == (TypedName("kitchen", "room"),)
    err = _error(ok.replace("kitchen - room", "kitchen - sensor"), problem=True, domain=domain)
    assert err.message == ("object 'kitchen' is a constant of domain 'shr_contingent' of "
                           "type 'room', not 'sensor'")


def test_checks_of_hand_built_models_fall_back_to_node_positions() -> None:
    domain = Domain("d", predicates=(PredicateDecl("p"),),
                    actions=(Action("a", effect=Atom("q")),))
    with pytest.raises(PddlError, match=re.escape("undeclared predicate 'q' in action 'a'")):
        check_domain(domain)
