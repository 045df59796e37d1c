"""The task planner (§5.2), the POMDP decider end to end on seeds, the script baseline."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.pomdp.decider import POMDPDecider, belief_trace, observed_path
from carebook.pomdp.model import RamcipModel
from carebook.pomdp.online import PouctOptions
from carebook.pomdp.pbvi import solve_pbvi
from carebook.pomdp.simulation import ScriptDecider, accuracy, run_episode
from carebook.pomdp.tables import belief_update, build_tables
from carebook.pomdp.task_planner import INTERNAL_ERROR, TaskBindingError, TaskPlanner
from carebook.tasks.contract import Decider, Outcome, Situation, TaskCall

SITUATION = Situation("medication", 72000.0, "medication time 20:00")


@pytest.fixture(scope="module")
def model():
    return RamcipModel()


@pytest.fixture(scope="module")
def tables(model):
    return build_tables(model)


@pytest.fixture(scope="module")
def alphas(tables):
    return solve_pbvi(tables)


@pytest.fixture
def decider(model, tables, alphas):
    return POMDPDecider(model, alphas=alphas, tables=tables)


def test_task_planner_maps_every_action_both_ways(model):
    planner = TaskPlanner.load(actions=[a.name for a in model.actions])
    assert planner.task_call("Act2") == TaskCall("fetch_pill_box", ("navigate", "shelf"))
    assert planner.task_call("Dial1") == TaskCall("call", ("relative", "-"))
    assert planner.task_call("Perc3").name == "monitor_intake"
    for action in model.actions:
        call = planner.task_call(action.name)
        assert planner.action_for(call) == action.name
        w1, w2 = planner.outcome(action.name, 1), planner.outcome(action.name, 2)
        assert planner.observation(action.name, w1) == 1
        assert planner.observation(action.name, w2) == 2
        assert planner.observation(action.name, Outcome(INTERNAL_ERROR)) == 2
    with pytest.raises(TaskBindingError, match="'parked_at_shelf', 'not_parked_at_shelf'"):
        planner.observation("Act2", Outcome("person_is_approached"))
    with pytest.raises(TaskBindingError, match="no POMDP action"):
        planner.action_for(TaskCall("show_video", ("x",)))


def test_task_planner_refuses_a_mapping_missing_an_action(tmp_path, model):
    path = tmp_path / "tasks.yaml"
    path.write_text("Perc1: {task: t, args: [], w1: a, w2: b}\n", encoding="utf-8")
    with pytest.raises(TaskBindingError, match="no task for the actions"):
        TaskPlanner.load(path, [a.name for a in model.actions])
    path.write_text("Perc1: {task: t, w1: a, w2: a}\n", encoding="utf-8")
    with pytest.raises(TaskBindingError, match="must differ"):
        TaskPlanner.load(path)


def test_decider_follows_the_contract(decider):
    assert isinstance(decider, Decider)
    decider.start(SITUATION)
    with pytest.raises(RuntimeError, match="next_task"):
        decider.observe(Outcome("person_is_found"))
    assert decider.next_task() == TaskCall("look_for_person")
    assert decider.next_task() == TaskCall("look_for_person")  # same
    assert not decider.done and decider.verdict is None


def test_a_reported_story_gives_the_hand_computed_belief(decider, tables):
    """Feed outcomes by hand; the belief is Eq. (10) applied step by step."""
    decider.start(SITUATION)
    b = tables.b0
    story = ["person_is_found", "person_is_approached", "person_says_not_taken",
             "parked_at_shelf", "pill_box_detected", "pill_box_grasped", "parked_at_table",
             "pill_box_released", "person_accepts", "intake_detected"]
    for symbol in story:
        call = decider.next_task()
        action = decider.task_planner.action_for(call)
        decider.observe(Outcome(symbol))
        k = decider.task_planner.observation(action, Outcome(symbol)) - 1
        b = belief_update(tables, b, tables.action_index(action), k)
        assert decider.belief == pytest.approx(b)
    assert decider.p_taken > 0.95
    while not decider.done:
        call = decider.next_task()
        action = decider.task_planner.action_for(call)
        decider.observe(decider.task_planner.outcome(action, 1))
    assert decider.verdict.kind == "medication_taken"
    assert decider.verdict.belief == pytest.approx(decider.p_taken)
    assert "pill box on its shelf" in decider.verdict.reason
    assert decider.next_task() is None
    assert belief_trace(decider.history, 0.6)[0] == 0.6
    assert observed_path(decider.history).startswith("Perc1:w1 Act1:w1 Com1:w2 Act2:w1")


def test_repeated_failures_lead_to_a_reset(decider):
    """Diagnostics: an approach that keeps failing makes a fault likely: SysRes."""
    decider.start(SITUATION)
    decider.next_task()
    decider.observe(Outcome("person_is_found"))
    actions = []
    for _ in range(6):
        call = decider.next_task()
        actions.append(decider.task_planner.action_for(call))
        if actions[-1] == "SysRes":
            break
        decider.observe(Outcome(INTERNAL_ERROR, "navigation node crashed"))
    assert actions[0] == "Act1" and actions[-1] == "SysRes"
    assert decider.history[-1].diagnostics and decider.history[-1].p_fault > 0.3
    decider.observe(Outcome("task_not_reinitialised"))
    assert decider.next_task().name == "monitor"  # back to monitoring
    decider.observe(Outcome("nothing_triggered"))
    assert decider.done and "internal error" in decider.verdict.reason


@pytest.mark.parametrize("medication", ["taken_before", "not_taken"])
def test_verdict_matches_the_ground_truth_on_fixed_seeds(model, decider, medication):
    results = [run_episode(decider, model, seed, medication=medication) for seed in range(12)]
    if medication == "taken_before":
        assert all(r.taken for r in results)
    assert sum(r.correct for r in results) >= 11
    for r in results:
        assert r.verdict.kind in ("medication_taken", "medication_not_taken")
        assert 0.0 <= r.verdict.belief <= 1.0
        assert r.calls[-1] == "monitor(parking)"
    confident = [r for r in results if r.correct]
    assert np.mean([abs(r.verdict.belief - r.taken) for r in confident]) < 0.1


def test_episodes_are_deterministic_per_seed(model, decider):
    a = run_episode(decider, model, 5)
    b = run_episode(decider, model, 5)
    assert a.calls == b.calls and a.outcomes == b.outcomes
    assert a.verdict == b.verdict
    c = [run_episode(decider, model, s).outcomes for s in range(6)]
    assert len({tuple(o) for o in c}) > 1  # seeds differ


def test_pomdp_verdicts_are_accurate_over_seeds(model, decider):
    results = [run_episode(decider, model, seed) for seed in range(100)]
    assert accuracy(results) >= 0.9
    assert np.mean([r.resolved for r in results]) >= 0.9


def test_script_baseline_runs_the_nominal_path(model):
    script = ScriptDecider(model)
    assert isinstance(script, Decider)
    results = [run_episode(script, model, seed, medication="not_taken") for seed in range(10)]
    smooth = [r for r in results if len(r.calls) == 15]
    assert smooth, "no seed without a failure"
    assert [c.split("(")[0] for c in smooth[0].calls][:4] == [
        "look_for_person", "approach_person", "remind_medication", "fetch_pill_box"]
    assert all(r.verdict.belief in (0.0, 1.0) for r in results)  # a flag, not a belief


def test_online_decider_completes_an_episode(model, tables):
    online = POMDPDecider(model, planner="online", tables=tables,
                          pouct=PouctOptions(num_sims=150, seed=2))
    result = run_episode(online, model, 3, medication="taken_before")
    assert online.done and result.verdict.belief is not None
    again = run_episode(online, model, 3, medication="taken_before")
    assert again.calls == result.calls
