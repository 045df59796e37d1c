"""The exhaustive reference planner agrees with the fast search on the protocols."""

from __future__ import annotations

import pytest

from carebook.planner import plan, validate
from carebook.planner.reference import reference_plan


@pytest.mark.parametrize("protocol", ["medication", "wandering"])
def test_reference_plans_the_protocols_like_the_search(protocol, request):
    domain, problem = request.getfixturevalue(protocol)
    exhaustive = reference_plan(domain, problem)
    assert exhaustive.solved and validate(exhaustive, domain, problem)
    assert exhaustive.same_plan(plan(domain, problem))


def test_reference_proves_unsolvable_despite_cycles():
    from carebook.pddl import parse_domain, parse_problem

    domain = parse_domain("""(define (domain loop) (:predicates (p) (q) (done))
      (:action sense :observe (p))
      (:action on :effect (q)) (:action off :effect (not (q)))
      (:action finish :precondition (and (p) (q)) :effect (done)))""")
    problem = parse_problem("(define (problem l) (:domain loop) (:init (unknown (p))) "
                            "(:goal (done)))", domain=domain)
    assert reference_plan(domain, problem).status == "unsolvable"
    assert plan(domain, problem).status == "unsolvable"
