"""The initial worlds: known facts stay known, and every method counts the same worlds.

Contingent-FF's semantics: the initial worlds are the states consistent with the facts
:init states and with every ``oneof``/``or`` clause.
"""

from __future__ import annotations

import json
import random

import pytest

from carebook.pddl import parse_domain, parse_problem
from carebook.planner import PlanGraph, PlanNode, ground, validate, worlds
from carebook.planner.grounding import GroundTask
from carebook.planner.validate import count_initial_worlds

DOMAIN = parse_domain("""(define (domain d) (:predicates (p) (q) (g))
  (:action needs_p :precondition (p) :effect (g))
  (:action needs_not_p :precondition (not (p)) :effect (g))
  (:action anything :effect (g)))""")


def problem(init: str, goal: str = "(g)"):
    return parse_problem(f"(define (problem x) (:domain d) (:init {init}) (:goal {goal}))",
                         domain=DOMAIN)


def one_step(action: str) -> PlanGraph:
    return PlanGraph("solved", "n0", {"n0": PlanNode("n0", action, next="goal")})


@pytest.mark.parametrize("method", ["worlds", "beliefs"])
def test_a_fact_known_true_stays_true_in_a_oneof(method):
    # (p) is stated, so (oneof (p) (q)) leaves one world: p and not q
    task = problem("(p) (oneof (p) (q))")
    verdict = validate(one_step("needs_p"), DOMAIN, task, method=method)
    assert verdict.valid, verdict.problems
    assert verdict.worlds == 1
    assert not validate(one_step("needs_not_p"), DOMAIN, task, method=method)


@pytest.mark.parametrize("method", ["worlds", "beliefs"])
def test_a_fact_known_false_stays_false_in_an_or(method):
    task = problem("(not (p)) (or (p) (q))")
    assert validate(one_step("needs_not_p"), DOMAIN, task, method=method).worlds == 1
    assert validate(one_step("needs_not_p"), DOMAIN, task, method=method).valid


def test_known_facts_can_contradict_a_clause():
    grounded = ground(DOMAIN, problem("(p) (q) (oneof (p) (q))"))
    assert grounded.initial_worlds == [] and count_initial_worlds(grounded) == 0


def test_both_methods_report_the_same_number_of_worlds():
    # (or (not p) q) over two unknowns: {}, {q}, {p, q}
    task = problem("(unknown (p)) (unknown (q)) (or (not (p)) (q))")
    counts = {method: validate(one_step("anything"), DOMAIN, task, method=method).worlds
              for method in ("worlds", "beliefs", "auto")}
    assert counts == {"worlds": 3, "beliefs": 3, "auto": 3}


def test_auto_counts_unknowns_only_conditional_effects_read(monkeypatch):
    # 18 unknowns read only by when-effects: 2**18 worlds, too many to run one by one
    n = 18
    domain = parse_domain(
        "(define (domain d) (:predicates (g) " + " ".join(f"(u{i})" for i in range(n))
        + ") (:action a :effect (and (g) "
        + " ".join(f"(when (u{i}) (u{i}))" for i in range(n)) + ")))")
    task = parse_problem("(define (problem x) (:domain d) (:init "
                         + " ".join(f"(unknown (u{i}))" for i in range(n))
                         + ") (:goal (g)))", domain=domain)

    def no_listing(_task):
        raise AssertionError("the 2**18 initial worlds were listed one by one")

    listed = []  # the factored belief lists each independent group's worlds only
    enumerate_group = worlds.initial_worlds_of

    def counting(*args):
        group = list(enumerate_group(*args))
        listed.extend(group)
        return iter(group)

    monkeypatch.setattr(GroundTask, "initial_worlds", property(no_listing))
    monkeypatch.setattr(worlds, "initial_worlds_of", counting)
    verdict = validate(one_step("a"), domain, task)
    assert verdict.valid and verdict.worlds == 2 ** n
    assert verdict.method == "beliefs"
    assert len(listed) <= 2 * n  # two worlds per unknown, not 2**n


def test_counting_agrees_with_enumerating_on_random_clauses():
    rng = random.Random(3)
    atoms = 6
    domain = parse_domain("(define (domain d) (:predicates (g) "
                          + " ".join(f"(u{i})" for i in range(atoms))
                          + ") (:action a :effect (and (g) (u0))))")

    def literal() -> str:
        atom, roll = f"(u{rng.randrange(atoms)})", rng.random()
        if roll < 0.3:
            return f"(not {atom})"
        return f"(and {atom} (u{rng.randrange(atoms)}))" if roll < 0.45 else atom

    for _ in range(600):
        init = [f"(unknown (u{i}))" for i in range(atoms) if rng.random() < 0.4]
        init += [f"(u{i})" for i in range(atoms) if rng.random() < 0.15]
        init += [f"(not (u{i}))" for i in range(atoms) if rng.random() < 0.1]
        init += [f"({rng.choice(['oneof', 'or'])} "
                 + " ".join(literal() for _ in range(rng.randint(1, 4))) + ")"
                 for _ in range(rng.randint(0, 3))]
        text = f"(define (problem x) (:domain d) (:init {' '.join(init)}) (:goal (g)))"
        grounded = ground(domain, parse_problem(text, domain=domain))
        assert count_initial_worlds(grounded) == len(grounded.initial_worlds), text


def test_a_missing_successor_is_saved_as_the_goal():
    graph = PlanGraph("solved", "n0", {"n0": PlanNode("n0", "needs_p")})
    data = json.loads(graph.dumps())
    assert data["nodes"]["n0"] == {"action": "needs_p", "next": "goal"}
    again = PlanGraph.from_json(data)
    assert validate(again, DOMAIN, problem("(p)")).valid
