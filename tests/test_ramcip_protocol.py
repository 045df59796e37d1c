"""pddl/ramcip: RAMCIP's scenario as a contingent protocol, bound to the POMDP's task calls."""

from __future__ import annotations

import shutil

import pytest

from carebook.executive.protocol import ProtocolError, load_protocol
from carebook.executive.ramcip_plan import RamcipPlanDecider, ramcip_protocol, verdict_rules
from carebook.home import load_layout
from carebook.planner import execute, ground, plan, validate, world_where
from carebook.pomdp.task_planner import TaskPlanner
from carebook.resources import pddl_path
from carebook.tasks.contract import Outcome, Situation


@pytest.fixture(scope="module")
def protocol():
    return ramcip_protocol()


@pytest.fixture(scope="module")
def graph(protocol):
    return plan(protocol.domain, protocol.problem)


def test_the_scenario_plans_and_the_plan_is_valid_in_every_world(protocol, graph):
    assert graph.solved
    check = validate(graph, protocol.domain, protocol.problem)
    assert check.valid, check.problems
    assert check.worlds == 16  # found x says taken x accepts x intake seen


def _calls(protocol, graph, facts):
    task = ground(protocol.domain, protocol.problem)
    run = execute(graph, task, world_where(task, facts))
    return [str(protocol.call_for(step.action)) for step in run.steps]


def test_each_branch_runs_the_pipeline_of_figure_13(protocol, graph):
    forgot = _calls(protocol, graph, {"person_is_found": True, "person_says_taken": False,
                                      "person_accepts": True, "intake_detected": True})
    assert forgot == [
        "look_for_person()", "approach_person()",
        "remind_medication(medication_reminder)", "fetch_pill_box(navigate, shelf)",
        "fetch_pill_box(detect, shelf)", "fetch_pill_box(grasp, shelf)",
        "bring_pill_box(navigate, table)", "bring_pill_box(release, table)",
        "request_medication(take_medication)", "monitor_intake()",
        "return_pill_box(grasp, table)", "return_pill_box(release, shelf)",
        "monitor(parking)"]
    took = _calls(protocol, graph, {"person_is_found": True, "person_says_taken": True})
    assert took[-2:] == ["remind_medication(medication_reminder)", "monitor(parking)"]
    missed = _calls(protocol, graph, {"person_is_found": True, "person_says_taken": False,
                                      "person_accepts": True, "intake_detected": False})
    assert "call(relative, -)" in missed and missed[-1] == "monitor(parking)"
    assert missed.index("call(relative, -)") < missed.index("return_pill_box(release, shelf)")
    lost = _calls(protocol, graph, {"person_is_found": False})
    assert lost == ["look_for_person()", "call(relative, -)", "monitor(parking)"]


def test_every_action_runs_a_task_call_of_the_pomdp_mapping(protocol):
    """The same calls as assets/pomdp/tasks.yaml: both deciders meet the same world."""
    pomdp = TaskPlanner.load()
    task = ground(protocol.domain, protocol.problem)
    calls = {protocol.call_for(a.name) for a in task.actions}
    assert calls  # every grounded action maps onto one Table-1 action
    for call in calls:
        assert pomdp.task_call(pomdp.action_for(call)) == call
    # Perc1 .. Monitor except SysRes (the plan tree has no model of internal faults)
    used = {pomdp.action_for(c) for c in calls}
    assert set(pomdp.bindings) - used == {"SysRes"}


def test_messages_contacts_and_places_are_the_pomdp_episodes(protocol):
    from carebook.executive.ramcip import load_setup

    setup = load_setup().bindings
    assert protocol.bindings.messages == setup.messages
    assert protocol.bindings.contacts == setup.contacts
    assert protocol.bindings.landmarks == setup.landmarks
    assert protocol.bindings.call_message == setup.call_message


def _decide(protocol, outcomes):
    decider = RamcipPlanDecider(protocol)
    decider.start(Situation("medication", 0.0, "the dose time"))
    asked = []
    for symbol in outcomes:
        asked.append(str(decider.next_task()))
        decider.observe(Outcome(symbol))
    return decider, asked


FORGOT = ["person_is_found", "person_is_approached", "person_says_not_taken",
          "parked_at_shelf", "pill_box_detected", "pill_box_grasped", "parked_at_table",
          "pill_box_released", "person_accepts"]


def test_the_verdict_answers_whether_the_medication_was_taken(protocol):
    seen, _ = _decide(protocol, [*FORGOT, "intake_detected", "pill_box_grasped",
                                 "pill_box_released", "nothing_triggered"])
    assert (seen.verdict.kind, seen.verdict.belief) == ("medication_taken", 1.0)
    missed, _ = _decide(protocol, [*FORGOT, "intake_not_detected", "called",
                                   "pill_box_grasped", "pill_box_released",
                                   "nothing_triggered"])
    assert (missed.verdict.kind, missed.verdict.belief) == ("medication_not_taken", 0.0)
    lost, _ = _decide(protocol, ["person_is_not_found", "called", "nothing_triggered"])
    assert (lost.verdict.kind, lost.verdict.belief) == ("medication_unknown", 0.5)


def test_a_watch_that_could_not_tell_gives_no_confident_not_taken(protocol):
    """The person was at the table before the robot watched: "not detected" is no proof."""
    decider = RamcipPlanDecider(protocol)
    decider.start(Situation("medication", 0.0, "the dose time"))
    blind = {"conclusive": False}
    for symbol in [*FORGOT, "intake_not_detected", "called", "pill_box_grasped",
                   "pill_box_released", "nothing_triggered"]:
        decider.next_task()
        decider.observe(Outcome(symbol, "the person came to the table unwatched"
                                if symbol == "intake_not_detected" else "",
                                blind if symbol == "intake_not_detected" else {}))
    assert (decider.verdict.kind, decider.verdict.belief) == ("medication_unknown", 0.5)
    assert "unwatched" in decider.verdict.reason


def test_a_failed_step_is_run_again_after_a_replan(protocol):
    decider, asked = _decide(protocol, [*FORGOT[:4], "pill_box_not_detected",
                                                "pill_box_detected"])
    assert asked[-2:] == ["fetch_pill_box(detect, shelf)"] * 2
    assert decider.replans == 1 and not decider.done
    assert str(decider.next_task()) == "fetch_pill_box(grasp, shelf)"


def test_bad_verdict_rules_and_a_true_if_no_task_returns_are_refused(tmp_path):
    folder = tmp_path / "ramcip"
    shutil.copytree(pddl_path("ramcip"), folder)
    text = (folder / "protocol.yaml").read_text("utf-8")
    (folder / "protocol.yaml").write_text(text.replace(
        "medication_not_taken: [intake_not_detected", "medication_not_taken: [no_such_fact"),
        "utf-8")
    with pytest.raises(ProtocolError, match=r"verdict\.medication_not_taken.*no_such_fact"):
        ramcip_protocol(path=folder)
    (folder / "protocol.yaml").write_text(text.replace("true_if: pill_box_detected",
                                                       "true_if: pill_box_seen"), "utf-8")
    with pytest.raises(ProtocolError, match=r"detect_pill_box\.true_if.*pill_box_seen"):
        load_protocol(folder, load_layout("default"))


def test_the_rules_name_both_verdicts(protocol):
    rules = verdict_rules(protocol)
    assert set(rules) == {"medication_taken", "medication_not_taken"}


def test_carebook_run_ramcip_decider_plan_runs_the_plan_tree_on_the_robot(capsys):
    import json

    from carebook.cli import main

    assert main(["run", "ramcip", "--decider", "plan", "--seed", "0", "--profile", "early",
                 "--script", "takes_medication_2000", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["decider"] == "plan" and doc["protocol"] == "ramcip"
    assert [s["task"] for s in doc["steps"]] == ["look_for_person",
                                                 "approach_person",
                                                 "remind_medication", "monitor"]
    assert (doc["verdict"], doc["belief"]) == ("medication_taken", 1.0)
    assert doc["truth"]["medication_taken"] and doc["correct"]
