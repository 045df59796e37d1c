"""carebook.trials: seeded batches, faults as data, scoring like seed 001 §6, scale-out."""

from __future__ import annotations

import math
import textwrap

import pytest
from scipy import stats

from carebook.trials.batch import run_trial
from carebook.trials.episodes import EpisodeSpec, run_spec
from carebook.trials.faults import FaultFileError, FaultModel, load_faults
from carebook.trials.summary import compare, describe, summarise
from carebook.trials.tables import SEED_TABLE3, error_categories, paired, success_rate, wilson


@pytest.fixture(scope="module")
def paper() -> FaultModel:
    return load_faults("paper")


def _fault_file(tmp_path, body: str):
    path = tmp_path / "faults.yaml"
    path.write_text(textwrap.dedent(body), encoding="utf-8")
    return path


def test_a_trial_is_the_same_for_the_same_seed_and_differs_for_another(paper):
    one = run_trial("ramcip", 12, 5, paper)
    two = run_trial("ramcip", 12, 5, paper)
    other = run_trial("ramcip", 12, 6, paper)
    assert [r.to_json() for r in one.records] == [r.to_json() for r in two.records]
    assert [r.path for r in one.records] != [r.path for r in other.records]


def test_serial_workers_and_dask_give_the_same_records(paper):
    from distributed import Client, LocalCluster

    serial = run_trial("ramcip", 8, 3, paper, recovery=True)
    pooled = run_trial("ramcip", 8, 3, paper, recovery=True, workers=2)
    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        dask = run_trial("ramcip", 8, 3, paper, recovery=True, dask=client)
    expected = [r.to_json() for r in serial.records]
    assert [r.to_json() for r in pooled.records] == expected
    assert [r.to_json() for r in dask.records] == expected
    assert dask.engine.startswith("dask")


def test_without_faults_every_episode_ends_in_monitoring_with_the_true_verdict():
    for decider in ("pomdp", "plan", "script"):
        trial = run_trial("ramcip", 30, 1, FaultModel.none(), decider=decider)
        assert all(r.terminal == "completed" for r in trial.records)
        assert all(r.correct for r in trial.records)
        assert all(r.path[-1].startswith("monitor(parking)") for r in trial.records)
        # both ground truths occur: the score is not one constant answer
        assert {r.truth for r in trial.records} == {True, False}


def test_a_misheard_answer_gives_a_wrong_verdict_attributed_to_communication(tmp_path):
    faults = load_faults(_fault_file(tmp_path, """
        faults:
          misheard:
            {skill: communication, task: remind_medication, step: medication_reminder,
             category: communication, effect: flip, rate: 1.0}
        """))
    trial = run_trial("ramcip", 10, 0, faults)
    assert not any(r.correct for r in trial.records)
    assert {r.category for r in trial.records} == {"communication"}
    # the robot believed the flipped answer: its verdict contradicts the truth
    completed = [r for r in trial.records if r.terminal == "completed"]
    assert completed and all((r.verdict == "medication_taken") != r.truth for r in completed)


def test_a_crashed_episode_is_recorded_with_its_traceback_and_the_batch_goes_on(tmp_path):
    faults = load_faults(_fault_file(tmp_path, """
        faults:
          watcher_bug:
            {skill: perception, task: monitor_intake, category: other, effect: crash,
             rate: 1.0}
        """))
    trial = run_trial("ramcip", 20, 2, faults)
    assert len(trial.records) == 20
    crashed = [r for r in trial.records if r.terminal == "crashed"]
    others = [r for r in trial.records if r.terminal != "crashed"]
    assert crashed and others  # episodes that never watch an intake still complete
    assert all("SkillCrashError" in r.traceback and "monitor_intake" in r.traceback
               for r in crashed)
    assert all(r.correct for r in others)
    assert success_rate(trial.records).crashed == len(crashed)


@pytest.mark.parametrize(("body", "field"), [
    ("faults: {a: {skill: s, task: t, category: hardware, effect: flip, rate: 0.1}}",
     "faults.a.category"),
    ("faults: {a: {skill: s, task: t, category: other, effect: flip, rate: 1.5}}",
     "faults.a.rate"),
    ("faults: {a: {skill: s, task: t, category: other, effect: explode, rate: 0.1}}",
     "faults.a.effect"),
    ("faults: {a: {skill: s, category: other, effect: flip, rate: 0.1}}", "faults.a.task"),
    ("faults: {a: {skill: s, task: t, category: other, effect: flip, rate: 0.1, rat: 1}}",
     "faults.a.rat"),
    ("sensors: {dropout: {rate: -0.1}}", "sensors.dropout.rate"),
    ("sensors: {melted: {rate: 0.1}}", "sensors.melted"),
    ("faults: [1, 2]", "faults"),
    ("faults: {a: {skill: s, task: t, category: other, effect: flip, rate: 0.1,\n"
     "              recovery: {seconds: 5}}}", "faults.a.recovery.strategy"),
])
def test_a_wrong_fault_file_is_refused_naming_the_file_and_the_field(tmp_path, body, field):
    path = _fault_file(tmp_path, body)
    with pytest.raises(FaultFileError) as error:
        load_faults(path)
    assert str(path) in str(error.value)
    assert f"{field}:" in str(error.value)


def test_bad_yaml_and_a_missing_file_are_refused(tmp_path):
    with pytest.raises(FaultFileError, match="not valid YAML"):
        load_faults(_fault_file(tmp_path, "faults: {a: [\n"))
    with pytest.raises(FaultFileError, match=r"nothere\.yaml"):
        load_faults(tmp_path / "nothere.yaml")


def test_paper_reproduces_table_2_within_a_binomial_interval(paper):
    """84 seeded runs without recovery land where 84 runs at 68/84 would (95 %)."""
    for seed in (0, 1):
        correct = sum(r.correct for r in run_trial("ramcip", 84, seed, paper).records)
        low, high = stats.binom.interval(0.95, 84, 68 / 84)
        assert low <= correct <= high


def test_paper_reproduces_table_3s_breakdown_within_sampling_error(paper):
    """Over 600 runs each category's share of runs is within a binomial interval of the
    seed's (count / 84), and so is the overall rate."""
    records = run_trial("ramcip", 600, 11, paper, workers=2).records
    low, high = stats.binom.interval(0.99, 600, 68 / 84)
    assert low <= sum(r.correct for r in records) <= high
    for row in error_categories(records):
        if row.category in SEED_TABLE3:
            low, high = stats.binom.interval(0.99, 600, SEED_TABLE3[row.category] / 84)
            assert low <= row.count <= high, row


def test_recovery_lifts_correctness_to_the_goal_on_the_same_episodes(paper):
    off = run_trial("ramcip", 300, 4, paper, workers=2).records
    on = run_trial("ramcip", 300, 4, paper, recovery=True, workers=2).records
    assert success_rate(on).rate >= 0.95
    rows = {r.metric: r for r in paired(off, on)}
    assert rows["correct"].low > 0  # the paired difference is significant
    recovered = [e for r in on for e in r.faults if e["recovered"]]
    assert recovered and all(e["strategy"] for e in recovered)


def test_deciders_meet_the_same_faults_on_the_same_seeds(paper):
    summary = compare(run_trial("ramcip", 40, 8, paper), paper)
    names = [c.name for c in summary.comparisons]
    assert names == ["deciders", "script", "recovery"]
    assert (summary.comparisons[1].a, summary.comparisons[1].b) == ("script, recovery off",
                                                                    "pomdp, recovery off")
    deciders = summary.comparisons[0]
    assert (deciders.a, deciders.b) == ("plan, recovery off", "pomdp, recovery off")
    plan = summary.arms["plan, recovery off"].records
    pomdp = summary.trial.records
    assert [r.seed for r in plan] == [r.seed for r in pomdp]
    # the first fault of an episode is the same whichever decider meets it
    firsts = [(a.faults[:1], b.faults[:1]) for a, b in zip(plan, pomdp, strict=True)]
    same = [a == b for a, b in firsts if a and b]
    assert same and sum(same) / len(same) > 0.8
    row = next(r for r in deciders.rows if r.metric == "correct")
    assert math.isclose(row.difference, deciders.rate_b.rate - deciders.rate_a.rate)


def test_wilson_interval_matches_the_formula():
    k, n, z = 68, 84, stats.norm.ppf(0.975)
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    low, high = wilson(k, n)
    assert math.isclose(low, centre - half, rel_tol=1e-9)
    assert math.isclose(high, centre + half, rel_tol=1e-9)


def test_paired_refuses_arms_of_different_episodes(paper):
    a = run_trial("ramcip", 3, 0, paper).records
    b = run_trial("ramcip", 3, 1, paper).records
    with pytest.raises(ValueError, match="same episodes"):
        paired(a, b)


def test_a_care_protocol_episode_gets_the_hub_faults_when_the_trigger_fires(tmp_path):
    faults = load_faults(_fault_file(tmp_path, "sensors: {stuck: {rate: 1.0}}"))
    trial = run_trial("medication", 1, 0, faults, decider="plan")
    record = trial.records[0]
    assert record.terminal in ("completed", "aborted"), record.traceback
    assert record.faults and all(f["kind"] == "stuck" for f in record.faults)
    assert record.steps > 0 and record.simulated_s > 0
    text = describe(summarise(trial))
    assert f"verdicts: {record.verdict} 1" in text and "Table 3" not in text
    assert "episodes with hub faults injected: 1" in text


def test_a_pomdp_decider_is_refused_for_a_care_protocol_and_recorded_as_a_crash():
    record = run_spec(EpisodeSpec("medication", 0, FaultModel.none(), "pomdp"))
    assert record.terminal == "crashed" and "plan-tree decider" in record.traceback
