"""The "your turn" checks: they run the student's answer, accept a right one, reject a
wrong one saying what is wrong, ask for an answer when there is none, and under the test
suite use (and so check) the reference answer."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from carebook.knowledge.customise import baseline, baseline_plan
from carebook.planner import ground
from carebook.skills.navigation import dwa
from carebook.ui import exercises

POLYGON = dwa.robot_polygon(dwa.rectangle(0.6, 0.5), np.zeros((0, 2)))


@pytest.fixture
def live(monkeypatch):
    """As in a student's live kernel: no reference answers."""
    monkeypatch.setattr(exercises.carebook, "running_as_test", lambda: False)


@pytest.fixture(scope="module")
def medication():
    domain, problem = baseline("medication")
    return baseline_plan("medication"), ground(domain, problem)


def test_an_unanswered_exercise_asks_for_the_answer(live, medication) -> None:
    feedback = exercises.check_world_for_call(*medication, None)
    assert not feedback.ok and feedback.message == exercises.UNANSWERED


def test_under_test_the_reference_answer_is_used_and_passes(monkeypatch, medication) -> None:
    monkeypatch.setattr(exercises.carebook, "running_as_test", lambda: True)
    assert exercises.check_world_for_call(*medication, None).ok
    assert exercises.check_dwa_weights(POLYGON, None).ok
    assert exercises.check_light_sentence(None).ok


def test_a_world_that_never_calls_says_what_the_robot_did(live, medication) -> None:
    feedback = exercises.check_world_for_call(*medication, {"person_is_approached": False})
    assert not feedback.ok
    assert "never call you about the medication" in feedback.message
    assert "search_and_approach_person_success → call_caregiver_person_not_found" in (
        feedback.message)
    wrong_name = exercises.check_world_for_call(*medication, {"is_on medicine": True})
    assert not wrong_name.ok and "not a world of this problem" in wrong_name.message
    right = exercises.check_world_for_call(*medication, {"person_is_approached": True,
                                                         "is_on mediciness": False})
    assert right.ok and str(right).startswith("✓")


def test_a_sentence_with_a_typo_is_told_with_the_question_and_the_word(live) -> None:
    feedback = exercises.check_light_sentence("Before the reminder, turn on the ligth.")
    assert not feedback.ok
    assert feedback.message.startswith('the question "Anything else?')
    assert '"ligth"' in feedback.message
    other = exercises.check_light_sentence("Before the reminder, play calm music.")
    assert not other.ok and "does not turn on the light" in other.message
    assert exercises.check_light_sentence("Before the reminder, switch on the light.").ok


def test_dwa_weights_that_still_turn_or_rush_are_told_why(live) -> None:
    turns = exercises.check_dwa_weights(POLYGON, {"weight_heading": 1.0})
    assert not turns.ok and "still turns" in turns.message and "w1" in turns.message
    rushes = exercises.check_dwa_weights(POLYGON, {"weight_distance": 0.0})
    assert not rushes.ok and "0.5 m/s" in rushes.message
    typo = exercises.check_dwa_weights(POLYGON, {"weight_headin": 5.0})
    assert not typo.ok and "weight_heading" in typo.message
    assert exercises.check_dwa_weights(POLYGON, {"weight_heading": 5.0}).ok


def test_a_broken_reference_is_an_error_not_a_pass(monkeypatch, medication) -> None:
    monkeypatch.setattr(exercises.carebook, "running_as_test", lambda: True)
    monkeypatch.setitem(exercises.REFERENCE, "01.world_for_call",
                        {"person_is_approached": False})
    with pytest.raises(AssertionError, match=r"reference answer of 01\.world_for_call"):
        exercises.check_world_for_call(*medication, None)


def test_answers_read_from_the_notebooks_objects(live) -> None:
    tables = SimpleNamespace(action_names=["Perc1", "Act1"], b0=np.ones(2))
    alphas = SimpleNamespace(action=lambda b: 0)
    assert exercises.check_first_action(tables, alphas, "Perc1").ok
    wrong = exercises.check_first_action(tables, alphas, "Act1")
    assert not wrong.ok and "says Perc1, not Act1" in wrong.message
    trial = SimpleNamespace(records=[SimpleNamespace(correct=False, category=c) for c in
                                     ("localisation", "grasp", "grasp")])
    assert exercises.check_top_category(trial, "grasp").ok
    told = exercises.check_top_category(trial, "localisation")
    assert not told.ok and told.message == "localisation ended 1 episodes, grasp 2"
    report = SimpleNamespace(missing=["drinks water"], seen=[SimpleNamespace(
        triplet="takes a pill")])
    assert exercises.check_missing_triplet(report, "drinks water").ok
    assert "was seen" in exercises.check_missing_triplet(report, "takes a pill").message


def test_the_second_door_check_runs_the_students_door_on_the_rooms(live) -> None:
    from carebook.home import load_layout

    layout = load_layout("default")
    check = exercises.check_second_door
    # with the kitchen door shut the living room reaches the kitchen through the
    # bedroom and the hall: closing a door of that way cuts it
    assert check(layout, "kitchen_living", "living_room", "kitchen", "hall_kitchen").ok
    assert check(layout, "kitchen_living", "living_room", "kitchen", "living_bedroom").ok
    for wrong, says in (("front", "leads outside"), ("kitchen_living", "already shut"),
                        ("garage", "there is no door")):
        feedback = check(layout, "kitchen_living", "living_room", "kitchen", wrong)
        assert not feedback.ok and says in feedback.message
    # a door that leaves a way open is refused even where the rooms form a cycle
    assert not check(layout, "hall_bedroom", "living_room", "kitchen", "hall_kitchen").ok
