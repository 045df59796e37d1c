"""Recovery that re-runs the skill in the trials' world, and the plan tree in the trials
(issue 13, items 4 and 5): faults caught by the skills' diagnostics, strategies that run
real calls which meet the faults again, the decider choosing again on what is left."""

from __future__ import annotations

import textwrap

import pytest

from carebook.trials.batch import run_trial
from carebook.trials.faults import FaultFileError, FaultModel, load_faults
from carebook.trials.tables import success_rate


def _faults(tmp_path, body: str) -> FaultModel:
    path = tmp_path / "faults.yaml"
    path.write_text(textwrap.dedent(body), encoding="utf-8")
    return load_faults(path)


def _after(path: list[str], prefix: str) -> list[str]:
    """The entries that follow each entry starting with ``prefix``."""
    return [path[i + 1] for i, p in enumerate(path[:-1]) if p.startswith(prefix)]


def test_a_wrong_parking_is_parked_again_and_what_recovery_cannot_mend_the_decider_retries(
        tmp_path):
    faults = _faults(tmp_path, """
        faults:
          misparked:
            {skill: navigation, task: fetch_pill_box, step: navigate, category: localisation,
             effect: terminate, rate: 0.6,
             recovery: {strategy: relocalise_and_repark, seconds: 40}}
        """)
    off = run_trial("ramcip", 40, 3, faults).records
    on = run_trial("ramcip", 40, 3, faults, recovery=True).records
    assert any(r.terminal == "terminated" for r in off)
    assert all(r.terminal == "completed" for r in on)
    assert success_rate(on).rate > success_rate(off).rate
    events = [e for r in on for e in r.faults]
    # some re-parks worked, some met the fault again: measured, not a number in a file
    assert {e["recovered"] for e in events} == {True, False}
    paths = [r.path for r in on]
    re_runs = [p for path in paths for p in _after(path, "fetch_pill_box(navigate, shelf) -> "
                                                         "not_parked")]
    assert any("(recovery: relocalise_and_repark)" in p for p in re_runs)
    # a failure the strategy could not mend reached the POMDP, which parked again itself
    assert any(p == "fetch_pill_box(navigate, shelf) -> parked_at_shelf" for p in re_runs)


@pytest.mark.parametrize("decider", ["pomdp", "plan"])
def test_an_arm_time_out_is_an_internal_error_that_sysres_clears(tmp_path, decider):
    faults = _faults(tmp_path, """
        faults:
          timeout:
            {skill: manipulation, task: fetch_pill_box, step: grasp, category: planning,
             effect: terminate, rate: 0.7, reports: internal_error,
             recovery: {strategy: replan_from_another_parking_pose, seconds: 45}}
        """)
    records = run_trial("ramcip", 30, 5, faults, decider=decider, recovery=True).records
    struck = [r for r in records if r.faults]
    assert struck
    for r in struck:
        first = next(i for i, p in enumerate(r.path) if "-> internal_error" in p)
        assert r.path[first + 1].startswith("reset_task() -> task_reinitialised")
    fetched = [r for r in struck if any(p.startswith("bring_pill_box(navigate")
                                        for p in r.path)]
    assert fetched and sum(r.correct for r in struck) / len(struck) > 0.8


def test_a_slipped_box_is_picked_up_from_the_floor_and_carried_on(tmp_path):
    faults = _faults(tmp_path, """
        faults:
          slip:
            {skill: grasping, task: bring_pill_box, step: navigate, category: planning,
             effect: terminate, rate: 0.5,
             recovery: {strategy: pick_up_again_from_the_floor, seconds: 60}}
        """)
    records = run_trial("ramcip", 30, 7, faults, recovery=True).records
    mended = [r for r in records if any(e["recovered"] for e in r.faults)]
    assert mended and all(r.correct for r in mended)
    for r in mended:
        text = "\n".join(r.path)
        assert "fetch_pill_box(grasp, shelf) -> pill_box_grasped (recovery: " \
               "pick_up_again_from_the_floor)" in text
        assert "bring_pill_box(release, table) -> pill_box_released" in text


def test_a_misheard_answer_is_confirmed_and_the_confirmed_answer_counts(tmp_path):
    faults = _faults(tmp_path, """
        faults:
          misheard:
            {skill: communication, task: remind_medication, step: medication_reminder,
             category: communication, effect: flip, rate: 0.5,
             recovery: {strategy: confirmation_question, seconds: 15}}
        """)
    off = run_trial("ramcip", 60, 2, faults).records
    on = run_trial("ramcip", 60, 2, faults, recovery=True).records
    assert success_rate(on).rate > success_rate(off).rate + 0.2
    confirmed = [r for r in on if any("(recovery: confirmation_question)" in p
                                      for p in r.path)]
    assert confirmed
    # the confirmation is a real call in the world: a second question, a step counted
    for r in confirmed:
        asked = [p for p in r.path if p.startswith("remind_medication(")]
        assert len(asked) >= 2 and r.steps == len(r.path)


def test_an_uncertain_intake_is_checked_on_the_pill_box(tmp_path):
    faults = _faults(tmp_path, """
        faults:
          occluded:
            {skill: perception, task: monitor_intake, category: action_recognition,
             effect: flip, rate: 1.0, recovery: {strategy: observe_again, seconds: 60}}
        """)
    off = run_trial("ramcip", 40, 9, faults).records
    on = run_trial("ramcip", 40, 9, faults, recovery=True).records
    watched = [r for r in on if any(p.startswith("monitor_intake()") for p in r.path)]
    assert watched and all(r.correct for r in watched)
    assert any(not r.correct for r in off)


def test_the_plan_tree_and_the_pomdp_make_the_same_calls_on_a_fault_free_evening():
    plan = run_trial("ramcip", 20, 1, FaultModel.none(), decider="plan").records
    pomdp = run_trial("ramcip", 20, 1, FaultModel.none(), decider="pomdp").records
    assert {len(r.path) for r in plan} >= {4, 13}  # took it before / fetched the box
    watch = "monitor_intake() -> intake_not_detected"
    differ = 0
    for a, b in zip(plan, pomdp, strict=True):
        if a.path != b.path:  # dismissed: the POMDP still watches the table once
            i = a.path.index("request_medication(take_medication) -> person_dismisses")
            assert b.path == [*a.path[:i + 1], watch, *a.path[i + 1:]]
            differ += 1
        assert (a.verdict, a.correct) == (b.verdict, b.correct)
    assert 0 < differ < len(plan)


def test_under_harsh_faults_the_deciders_part_ways():
    """With recovery that cannot mend everything, what the decider does with the rest
    shows: the plan tree re-plans from what it believes, the POMDP weighs its belief."""
    paper = load_faults("paper")
    harsh = paper.with_rates({k.name: min(1.0, 4 * k.rate) for k in paper.kinds})
    plan = run_trial("ramcip", 60, 4, harsh, decider="plan", recovery=True).records
    pomdp = run_trial("ramcip", 60, 4, harsh, decider="pomdp", recovery=True).records
    assert [r.seed for r in plan] == [r.seed for r in pomdp]
    assert [r.path for r in plan] != [r.path for r in pomdp]
    assert success_rate(plan).rate >= 0.85 and success_rate(pomdp).rate >= 0.85


@pytest.mark.parametrize(("recovery", "message"), [
    ("{strategy: pray, seconds: 5}", "recovery.strategy: 'pray' is not one of"),
    ("{strategy: observe_again, success: 0.9}", "recovery.success: unknown field"),
])
def test_a_recovery_the_trials_cannot_run_is_refused(tmp_path, recovery, message):
    with pytest.raises(FaultFileError, match=message.replace(".", r"\.")):
        _faults(tmp_path, f"""
            faults:
              a: {{skill: s, task: monitor_intake, category: other, effect: flip, rate: 0.1,
                   recovery: {recovery}}}
            """)


def test_reports_must_be_a_failure_or_an_internal_error(tmp_path):
    with pytest.raises(FaultFileError, match=r"faults\.a\.reports"):
        _faults(tmp_path, """
            faults:
              a: {skill: s, task: monitor_intake, category: other, effect: flip, rate: 0.1,
                  reports: smoke}
            """)
