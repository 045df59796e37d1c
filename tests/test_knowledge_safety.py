"""No call for help disappears silently (issue 15, item 2).

A customisation that leaves the baseline's emergency or caregiver call out of some
branch of the plan is told in the protocol's words and saved only with
``confirm_removes_emergency: yes``; what counts is read from the plans, not the text.
"""

from __future__ import annotations

import json

import pytest
import yaml

from carebook.cli import main
from carebook.knowledge.customise import baseline, baseline_plan, customise
from carebook.knowledge.safety import CONFIRM, LostCallError, lost_calls
from carebook.knowledge.store import ProtocolStore
from carebook.knowledge.vocabulary import load_vocabulary
from carebook.planner import GOAL, PlanGraph, PlanNode
from carebook.planner.wording import Wording

NEIGHBOUR_FIRST = {"neighbour_agreed": "yes", "instructions": [
    "Phone the neighbour only if the caregiver does not answer."]}


def test_an_unconfirmed_lost_emergency_call_is_refused_with_the_situations():
    with pytest.raises(LostCallError) as caught:
        customise("wandering", NEIGHBOUR_FIRST)
    error = caught.value
    assert error.question == CONFIRM
    # both branches after the caregiver call lose the police: answered and not answered
    assert {lost.contact for lost in error.lost} == {"police"}
    situations = {lost.situation[-1] for lost in error.lost}
    assert situations == {"it has reached you", "it cannot reach you"}
    message = str(error)
    assert "question 'confirm_removes_emergency'" in message
    assert "the robot no longer calls the police" in message
    assert "The robot calls emergency personnel as well." in message  # the protocol's words
    assert "do you confirm that?" in message and "nothing was saved" in message
    assert error.result.graph.solved  # the unsaved result, for a form to show


def test_a_confirmed_lost_call_is_saved_and_still_told_first():
    result = customise("wandering", {**NEIGHBOUR_FIRST, CONFIRM: "yes"})
    assert len(result.lost) == 2
    text = result.diff.text().splitlines()
    assert text[0].startswith("Warning: When the door is still open")
    assert "no longer calls the police" in text[0]
    assert result.diff.to_json()["warnings"] == list(result.diff.warnings)


def _cli(capsys, *args):
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def test_the_cli_refuses_to_save_and_stores_nothing(capsys, tmp_path):
    answers, store = tmp_path / "a.yaml", tmp_path / "store"
    answers.write_text(yaml.safe_dump(NEIGHBOUR_FIRST), encoding="utf-8")
    code, out, err = _cli(capsys, "customize", "wandering", "--answers", answers,
                          "--store", store)
    assert code == 2 and "Traceback" not in err
    assert "confirm_removes_emergency" in err and "no longer calls the police" in err
    assert ProtocolStore(store).numbers("wandering") == []
    answers.write_text(yaml.safe_dump({**NEIGHBOUR_FIRST, CONFIRM: "yes"}), encoding="utf-8")
    code, out, err = _cli(capsys, "customize", "wandering", "--answers", answers,
                          "--store", store, "--json")
    assert code == 0 and json.loads(out)["diff"]["warnings"]
    assert ProtocolStore(store).numbers("wandering") == [1]
    # the confirmed loss stays on record: history shows the warning first
    (saved,) = [v for v in ProtocolStore(store).history("wandering") if v.number == 1]
    assert saved.changes[0].startswith("Warning: When the door is still open")
    assert "no longer calls the police" in saved.changes[0]


def test_a_dry_run_shows_an_unconfirmed_loss_and_saves_nothing(capsys, tmp_path):
    answers, store = tmp_path / "a.yaml", tmp_path / "store"
    answers.write_text(yaml.safe_dump(NEIGHBOUR_FIRST), encoding="utf-8")
    code, out, err = _cli(capsys, "customize", "wandering", "--answers", answers,
                          "--store", store, "--dry-run")
    assert code == 0 and "Traceback" not in err
    assert "not saved (dry run)" in out and "A save would be refused" in out
    assert "Warning: When the door is still open" in out  # the unsaved plan is shown
    assert not store.exists()
    code, out, err = _cli(capsys, "customize", "wandering", "--answers", answers,
                          "--dry-run", "--json")
    shown = json.loads(out)
    assert code == 0 and shown["needs_confirmation"] and not shown["saved"]
    assert shown["diff"]["warnings"]


@pytest.mark.parametrize(("protocol", "answers"), [
    ("medication", {"find_bottle": "yes"}),
    # the caregiver is called only if the medication is still not taken afterwards
    ("medication", {"not_taken": "bring a glass of water"}),
    ("medication", {"person_not_found": "a neighbour", "neighbour_agreed": "yes"}),
    ("medication", {"instructions": ["Before the reminder, look for the glasses."]}),
    ("wandering", {"after_request": "play calm music"}),
    ("wandering", {"after_video": "a family member"}),
    ("wandering", {"light_before_request": "yes"}),
    # names the police, takes nothing away
    ("wandering", {"instructions": ["If the door is still open, call the police."]}),
])
def test_customisations_that_keep_every_call_need_no_confirmation(protocol, answers):
    result = customise(protocol, answers)
    assert result.lost == () and not result.diff.warnings
    assert not result.diff.text().startswith("Warning")


def test_a_lost_call_is_found_from_the_plan_even_when_no_sentence_names_it():
    # "find the glasses" ends the protocol safely after the robot reports it cannot
    # find them: on that branch the police are no longer called, though no word of the
    # sentence is about the police
    with pytest.raises(LostCallError) as caught:
        customise("wandering", {"instructions": ["If the video fails, find the glasses."]})
    (lost,) = caught.value.lost
    assert lost.contact == "police" and lost.situation[-1] == "it cannot find the glasses"


def _graph(*nodes: PlanNode) -> PlanGraph:
    return PlanGraph("solved", nodes[0].id, {n.id: n for n in nodes})


def test_lost_calls_follow_the_observations_of_each_branch():
    vocabulary = load_vocabulary("medication")
    domain, problem = baseline("medication")
    old = baseline_plan("medication")
    wording = Wording.load()
    # the same plan: nothing lost
    assert lost_calls(old, domain, old, domain, problem, vocabulary, (), {}, {},
                      wording) == ()
    # a plan that confirms safety whatever the sensor says loses the caregiver call on
    # the branch where the medication has not been taken -- and only there
    careless = _graph(
        PlanNode("n0", "search_and_approach_person_success", "person_is_approached", "n1",
                 "n2"),
        PlanNode("n1", "check_sensor_off mediciness", "is_off mediciness", "n3", "n3"),
        PlanNode("n2", "call_caregiver_person_not_found person_not_found_phone_msg",
                 next=GOAL),
        PlanNode("n3", "confirm_safe mediciness", next=GOAL))
    lost = lost_calls(old, domain, careless, domain, problem, vocabulary, (), {}, {},
                      wording)
    assert [(x.contact, x.situation) for x in lost] == [
        ("caregiver", ("it finds the person", "the medication has not been taken"))]
    assert lost[0].who == "you"
    # the same check read as (is_off ...) tells (is_on ...) through the problem's oneof:
    # calling on the not-taken branch keeps everything
    careful = _graph(
        careless.nodes["n0"], careless.nodes["n2"], careless.nodes["n3"],
        PlanNode("n1", "check_sensor_off mediciness", "is_off mediciness", "n4", "n3"),
        PlanNode("n4", "call_caregiver medicine_phone_msg mediciness", next=GOAL))
    assert lost_calls(old, domain, careful, domain, problem, vocabulary, (), {}, {},
                      wording) == ()


# -- a second implementation: run both plans in every initial world ---------------------

def _calls_in(steps, vocabulary, plan_steps):
    out = set()
    for step in steps:
        schema = step.action.split(" ")[0]
        if schema in vocabulary.help_calls:
            out.add(vocabulary.help_calls[schema])
        verb, thing = plan_steps.get(schema, ("", ""))
        contact = vocabulary.calling_steps.get(verb)
        if contact:
            out.add(thing if contact == "object" else contact)
    return out


def _lost_by_worlds(result, vocabulary):
    """Contacts lost per run of the customised plan, by executing both plans world by
    world: a baseline world matches a run when it agrees with the last value the run
    observed for each of its facts (a re-read sensor standing for its sensor)."""
    from carebook.planner import execute, ground

    base_task = ground(*baseline(result.protocol))
    task = ground(result.domain, result.problem)
    plan_steps = {result.renamed.get(n, n): s for p in result.plugins
                  for n, s in p.steps.items()}
    lost = set()
    for world in task.initial_worlds:
        run = execute(result.graph, task, world)
        assert run.reached_goal
        seen = {}
        for step in run.steps:
            if step.observed is not None:
                fact = result.graph.nodes[step.node].observe
                seen[" ".join(result.same.get(w, w) for w in fact.split(" "))] = step.observed
        called = _calls_in(run.steps, vocabulary, plan_steps)
        for base_world in base_task.initial_worlds:
            if all(bool(base_world >> base_task.atom_index[f] & 1) == v
                   for f, v in seen.items() if f in base_task.atom_index):
                before = _calls_in(execute(result.baseline, base_task, base_world).steps,
                                   vocabulary, {})
                lost |= {(c, tuple(seen.items())) for c in before - called}
    return lost


@pytest.mark.parametrize(("protocol", "answers"), [
    ("wandering", {"police_only_if_unreachable": "yes"}),
    ("wandering", NEIGHBOUR_FIRST),
    ("wandering", {"instructions": ["If the video fails, find the glasses."]}),
    ("wandering", {"instructions": ["Before the video, look for the glasses."]}),
    ("wandering", {"after_request": "turn on the light", "after_video": "a neighbour",
                   "neighbour_agreed": "yes"}),
    ("medication", {"not_taken": "bring a glass of water", "find_bottle": "yes"}),
    ("medication", {"instructions": ["If the person is not found, find the glasses."]}),
    ("medication", {"instructions": ["Before the reminder, find the pill box."]}),
])
def test_lost_calls_agree_with_running_both_plans_in_every_world(protocol, answers):
    result = customise(protocol, {**answers, CONFIRM: "yes"})
    by_worlds = _lost_by_worlds(result, load_vocabulary(protocol))
    assert {c for c, _ in by_worlds} == {lost.contact for lost in result.lost}
    # one lost call per distinct run that loses it (the runs are the plan's branches)
    assert len(by_worlds) == len({(x.contact, x.situation) for x in result.lost})


def test_a_plan_too_big_to_check_is_refused_not_guessed(monkeypatch):
    import carebook.knowledge.safety as safety
    from carebook.knowledge.errors import PlanningFailed

    monkeypatch.setattr(safety, "MAX_BRANCHES", 2)
    with pytest.raises(PlanningFailed, match="cannot check that it still calls for help"):
        customise("medication", {"find_bottle": "yes"})
