"""Benchmark families: the plan graph stays small where the tree is exponential."""

from __future__ import annotations

import pytest

from carebook.planner import ground, plan, validate
from carebook.planner.belief import BeliefSpace
from carebook.planner.families import FAMILIES


@pytest.mark.parametrize("family", sorted(FAMILIES))
@pytest.mark.parametrize("size", [1, 2, 5])
def test_family_plans_validate_with_the_expected_leaves(family, size):
    domain, problem = FAMILIES[family].instance(size)
    graph = plan(domain, problem)
    assert graph.solved
    assert validate(graph, domain, problem, method="worlds")
    assert graph.tree_leaves() == FAMILIES[family].tree_leaves(size)


def test_medications_graph_is_linear_while_the_tree_is_exponential():
    sizes = [2, 4, 8, 16]
    nodes = []
    for size in sizes:
        domain, problem = FAMILIES["medications"].instance(size)
        graph = plan(domain, problem)
        assert graph.solved and graph.tree_leaves() == 3 ** size
        assert validate(graph, domain, problem, method="beliefs")
        nodes.append(len(graph))
    # check, confirm; remind, recheck, confirm after the reminder, call: six per medication
    assert nodes == [6 * size for size in sizes]


def test_medication_steps_are_handled_one_at_a_time():
    domain, problem = FAMILIES["medications"].instance(3)
    graph = plan(domain, problem)
    for branch in graph.branches():
        order = [action.split(" ")[1] for action, _ in branch]
        # a medication is finished before the next is checked
        assert order == sorted(order)


def test_find_person_looks_before_moving_on():
    domain, problem = FAMILIES["find-person"].instance(6)
    graph = plan(domain, problem)
    branches = graph.branches()
    assert len(branches) == 6
    longest = max(branches, key=len)
    # the last room needs no look: by then the person can only be there
    assert [a.split(" ")[0] for a, _ in longest] == (
        ["look"] + ["move", "look"] * 4 + ["move", "remind"])


def test_independent_unknowns_are_separate_groups():
    domain, problem = FAMILIES["medications"].instance(10)
    space = BeliefSpace(ground(domain, problem))
    assert len(space.group_masks) == 20  # two readings per medication, each its own oneof
    assert space.worlds(space.initial) == 4 ** 10
    assert all(len(worlds) == 2 for worlds in space.initial[1])


def test_escalation_calls_the_caregiver_only_after_the_last_prompt():
    domain, problem = FAMILIES["escalation"].instance(4)
    graph = plan(domain, problem)
    calls = [b for b in graph.branches() if b[-1][0].startswith("call_caregiver")]
    assert len(calls) == 1 and calls[0][-1][0] == "call_caregiver prompt_4"
    assert [value for action, value in calls[0] if action.startswith("check_door")] == [
        False] * 4


def test_sizes_must_be_positive():
    with pytest.raises(ValueError, match="at least 1"):
        FAMILIES["find-person"].instance(0)
