"""Contingent-FF's layered plan format: writing, reading, round trips."""

from __future__ import annotations

import pytest

from carebook.planner import GOAL, PlanGraph, ground, plan, validate
from carebook.planner.cff import PlanFormatError, read_cff, write_cff
from carebook.planner.families import FAMILIES

# The medication plan as Contingent-FF prints it: a tree, upper-case, padded layers.
CFF_MEDICATION = """
ff: parsing domain file
ff: found plan as follows

-------------------------------------------------
  0||0 --- SEARCH_AND_APPROACH_PERSON_SUCCESS --- TRUESON: 1||0 --- FALSESON: 1||1
-------------------------------------------------
  1||0 --- NOTIFY MEDICINE_ROBOT_MSG --- SON: 2||0
  1||1 --- CALL_CAREGIVER_PERSON_NOT_FOUND PERSON_NOT_FOUND_PHONE_MSG --- SON: 2||-1
-------------------------------------------------
  2||0 --- CHECK_SENSOR_ON MEDICINESS --- TRUESON: 3||0 --- FALSESON: 3||1
-------------------------------------------------
  3||0 --- CONFIRM_SAFE MEDICINESS --- SON: 4||-1
  3||1 --- CALL_CAREGIVER MEDICINE_PHONE_MSG MEDICINESS --- SON: 4||-1
-------------------------------------------------

tree layers: 4
total nr. actions: 6
"""


def test_written_medication_plan_has_contingent_ff_layers(medication):
    domain, problem = medication
    text = write_cff(plan(domain, problem))
    lines = text.splitlines()
    assert lines[0] == "ff: found plan as follows"
    assert lines[1] == "-" * 49
    assert lines[2] == ("  0||0 --- SEARCH_AND_APPROACH_PERSON_SUCCESS --- "
                        "TRUESON: 1||0 --- FALSESON: 1||1")
    assert "  1||1 --- CALL_CAREGIVER_PERSON_NOT_FOUND PERSON_NOT_FOUND_PHONE_MSG --- " \
           "SON: 2||-1" in lines
    assert "tree layers: 4" in lines and "total nr. actions: 6" in lines


def test_reading_contingent_ff_output_gives_carebooks_plan(medication):
    domain, problem = medication
    graph = read_cff(CFF_MEDICATION, ground(domain, problem))
    assert graph.solved and graph.root == "n0"
    assert validate(graph, domain, problem)
    assert graph.same_plan(plan(domain, problem))


@pytest.mark.parametrize("protocol", ["medication", "wandering"])
def test_round_trip_of_the_protocols(protocol, request):
    domain, problem = request.getfixturevalue(protocol)
    graph = plan(domain, problem)
    again = read_cff(write_cff(graph), ground(domain, problem))
    assert again.same_plan(graph) and graph.same_plan(again)
    assert again.to_json()["nodes"] == graph.to_json()["nodes"]


@pytest.mark.parametrize(("family", "size"), [("medications", 4), ("find-person", 6),
                                              ("escalation", 5)])
def test_round_trip_keeps_the_dag(family, size):
    domain, problem = FAMILIES[family].instance(size)
    graph = plan(domain, problem)
    again = read_cff(write_cff(graph), ground(domain, problem))
    assert len(again) == len(graph)  # shared nodes merge back
    assert again.same_plan(graph) and graph.same_plan(again)
    assert again.tree_leaves() == FAMILIES[family].tree_leaves(size)


def test_a_node_met_at_two_depths_is_written_in_both_layers():
    domain, problem = FAMILIES["medications"].instance(2)
    graph = plan(domain, problem)
    text = write_cff(graph)
    check_second = [line for line in text.splitlines()
                    if " CHECK_MEDICATION MEDICATION_2 " in line]
    assert len(check_second) == 2  # after 2 steps (taken) and after 4 (reminded)
    assert {line.split("||")[0].strip() for line in check_second} == {"2", "4"}


def test_empty_plan_round_trip(medication):
    domain, problem = medication
    empty = PlanGraph("solved", GOAL, {})
    text = write_cff(empty)
    assert "(empty plan)" in text
    assert read_cff(text, ground(domain, problem)).root == GOAL


@pytest.mark.parametrize(("text", "message"), [
    ("no header here", "is missing"),
    ("ff: found plan as follows\n  0||0 --- FLY_AWAY --- SON: 1||-1", "not an action"),
    ("ff: found plan as follows\n  0||0 --- NOTIFY MEDICINE_ROBOT_MSG --- SON: 1||0",
     "is not a step"),
    ("ff: found plan as follows\n  0||0 --- NOTIFY MEDICINE_ROBOT_MSG --- SON: 3||-1",
     "must be in layer 1"),
    ("ff: found plan as follows\n  0||0 --- NOTIFY --- SONS 1||-1", "cannot read"),
])
def test_bad_plan_text_is_a_located_error(medication, text, message):
    domain, problem = medication
    with pytest.raises(PlanFormatError, match=message):
        read_cff(text, ground(domain, problem), "plan.cff")


def test_a_sensing_step_with_one_son_goes_on_to_it_on_both_branches(medication):
    """Contingent-FF prints a sensing action whose outcome its belief already knows with
    a single ``SON`` (seen on the doors benchmark)."""
    domain, problem = medication
    text = ("ff: found plan as follows\n"
            "  0||0 --- CHECK_SENSOR_ON MEDICINESS --- SON: 1||0\n"
            "  1||0 --- NOTIFY MEDICINE_ROBOT_MSG --- SON: 2||-1\n")
    graph = read_cff(text, ground(domain, problem))
    root = graph.nodes[graph.root]
    assert root.is_sensing and root.true == root.false
    assert graph.nodes[root.true].action == "notify medicine_robot_msg"


def test_unsolved_graph_cannot_be_written():
    with pytest.raises(ValueError, match="no plan"):
        write_cff(PlanGraph("unsolvable", reason="x"))
