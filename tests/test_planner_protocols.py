"""Both baseline protocols plan into the published trees (seed 000, Fig. 6a and 7a)."""

from __future__ import annotations

import pytest

from carebook.planner import GOAL, plan, validate


def _branch_tasks(graph):
    """Each branch as [(schema, observed value)], for comparing against the figures."""
    return sorted(
        [(action.split(" ")[0], value) for action, value in branch]
        for branch in graph.branches()
    )


def test_medication_plan_matches_figure_6a(medication):
    domain, problem = medication
    graph = plan(domain, problem)
    assert graph.solved
    assert validate(graph, domain, problem)
    root = graph.nodes[graph.root]
    assert root.action == "search_and_approach_person_success"
    assert root.observe == "person_is_approached"
    # not found -> call the caregiver
    not_found = graph.nodes[root.false]
    assert not_found.action == "call_caregiver_person_not_found person_not_found_phone_msg"
    assert not_found.next == GOAL
    # found -> notify the reminder -> check the medication sensor
    reminder = graph.nodes[root.true]
    assert reminder.action == "notify medicine_robot_msg"
    check = graph.nodes[reminder.next]
    assert check.schema == "check_sensor_on" and check.observe == "is_on mediciness"
    # taken: safe; not taken: call the caregiver
    assert graph.nodes[check.true].action == "confirm_safe mediciness"
    assert graph.nodes[check.false].action == "call_caregiver medicine_phone_msg mediciness"
    assert _branch_tasks(graph) == sorted([
        [("search_and_approach_person_success", False),
         ("call_caregiver_person_not_found", None)],
        [("search_and_approach_person_success", True), ("notify", None),
         ("check_sensor_on", True), ("confirm_safe", None)],
        [("search_and_approach_person_success", True), ("notify", None),
         ("check_sensor_on", False), ("call_caregiver", None)],
    ])
    assert graph.tree_leaves() == 3


def test_wandering_plan_matches_figure_7a(wandering):
    domain, problem = wandering
    graph = plan(domain, problem)
    assert graph.solved
    assert validate(graph, domain, problem)
    ask = graph.nodes[graph.root]
    assert ask.action == "notify wandering_robot_msg"
    first_check = graph.nodes[ask.next]
    assert first_check.observe == "is_on door_after_request"
    assert graph.nodes[first_check.false].action == "confirm_safe door_after_request"
    video = graph.nodes[first_check.true]
    assert video.action == "show_video caregiver_video door_after_request"
    second_check = graph.nodes[video.next]
    assert second_check.observe == "is_on door_after_video"
    assert graph.nodes[second_check.false].action == "confirm_safe door_after_video"
    caregiver = graph.nodes[second_check.true]
    assert caregiver.schema == "call_caregiver"
    emergency = graph.nodes[caregiver.next]
    assert emergency.action == "call_emergency emergency caregiver wandering_phone_msg"
    assert emergency.next == GOAL
    assert graph.tree_leaves() == 3


@pytest.mark.parametrize("protocol", ["medication", "wandering"])
def test_plans_are_deterministic(protocol, request):
    domain, problem = request.getfixturevalue(protocol)
    first, second = plan(domain, problem), plan(domain, problem)
    assert first.to_json()["nodes"] == second.to_json()["nodes"]


def test_protocols_follow_the_standard_dialect(medication, wandering):
    """What Contingent-FF needs: sensing actions without effects, oneof members declared
    unknown, no negative preconditions."""
    from carebook.pddl import Atom, Not, OneOf, Unknown

    def literals(formula):
        if formula is None:
            return
        if isinstance(formula, Atom | Not):
            yield formula
        for attribute in ("parts", "body", "arg", "condition", "effect"):
            inner = getattr(formula, attribute, None)
            if isinstance(inner, tuple):
                for part in inner:
                    yield from literals(part)
            elif inner is not None and not isinstance(formula, Not):
                yield from literals(inner)

    for domain, problem in (medication, wandering):
        for action in domain.actions:
            if action.is_sensing:
                assert action.effect is None, action.name
            assert not any(isinstance(lit, Not) for lit in literals(action.precondition))
        unknown = {f.atom for f in problem.init if isinstance(f, Unknown)}
        for fact in problem.init:
            if isinstance(fact, OneOf):
                assert set(fact.parts) <= unknown
