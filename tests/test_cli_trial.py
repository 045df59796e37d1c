"""``carebook trial``: the batch in words and JSON, the report, bad input exits 2."""

from __future__ import annotations

import json

from carebook.cli import main


def test_trial_json_has_tables_2_and_3_and_every_record(capsys):
    assert main(["trial", "ramcip", "--episodes", "6", "--seed", "2", "--faults", "paper",
                 "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["table2"]["runs"] == 6
    assert data["table2"]["correct"] == sum(r["correct"] for r in data["trial"]["records"])
    assert data["seed_table2"] == {"runs": 84, "correct": 68}
    assert [r["category"] for r in data["table3"]][:5] == [
        "localisation", "action_recognition", "planning", "communication", "other"]
    assert [r["seed"] for r in data["trial"]["records"]] == [2 * 1_000_003 + i
                                                               for i in range(6)]


def test_trial_compare_writes_a_self_contained_report(tmp_path, capsys):
    report = tmp_path / "trial.html"
    assert main(["trial", "ramcip", "--episodes", "5", "--faults", "paper", "--compare",
                 "--report", str(report)]) == 0
    out = capsys.readouterr().out
    assert "Table 2:" in out and "paired comparison (deciders)" in out
    assert "paired comparison (recovery)" in out
    page = report.read_text(encoding="utf-8")
    assert page.count("<svg") == 2 and "Table 3" in page and "src=" not in page
    assert "plan, recovery off" in page and "pomdp, recovery on" in page


def test_a_bad_fault_file_exits_2_naming_the_field(tmp_path, capsys):
    bad = tmp_path / "f.yaml"
    bad.write_text("faults: {x: {skill: s, task: t, category: weather, effect: flip, "
                   "rate: 0.1}}\n", encoding="utf-8")
    assert main(["trial", "ramcip", "--episodes", "2", "--faults", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "faults.x.category" in err and "Traceback" not in err


def test_the_pomdp_decider_on_a_care_protocol_exits_2(capsys):
    assert main(["trial", "medication", "--episodes", "1", "--decider", "pomdp"]) == 2
    assert "ramcip" in capsys.readouterr().err


def test_an_unknown_protocol_exits_2_before_running_episodes(tmp_path, capsys):
    assert main(["trial", str(tmp_path / "nothing"), "--episodes", "3"]) == 2
    assert "Traceback" not in capsys.readouterr().err


def test_bench_trials_reports_each_engine_and_that_it_matches_serial(capsys):
    assert main(["bench", "trials", "--episodes", "4", "--json"]) == 0
    engines = json.loads(capsys.readouterr().out)["engines"]
    assert set(engines) == {"serial", "2 processes", "dask LocalCluster (2 workers)"}
    assert all(e["same_as_serial"] and e["episodes_per_s"] > 0 for e in engines.values())


def test_a_customised_version_is_compared_with_the_baseline_on_the_same_seeds(tmp_path,
                                                                             capsys):
    """``--version N --compare``: the stored version and version 0 over the same seeded
    evenings on the home; the customised step shows where the reminder fails."""
    from datetime import UTC, datetime

    from carebook.knowledge.customise import customise
    from carebook.knowledge.store import ProtocolStore

    store = ProtocolStore(tmp_path / "store", clock=lambda: datetime(2026, 1, 1, tzinfo=UTC))
    store.save(customise("medication", {"not_taken": "show my video", "video_recorded": "yes"}))
    assert main(["trial", "medication", "--version", "1", "--store", str(tmp_path / "store"),
                 "--compare", "--episodes", "2", "--seed", "0", "--profile", "late",
                 "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    [versions] = data["comparisons"]
    assert versions["name"] == "versions"
    assert (versions["a"], versions["b"]) == ("plan, recovery off",
                                              "plan, version 1, recovery off")
    metrics = {r["metric"]: r for r in versions["rows"]}
    assert set(metrics) == {"correct", "steps", "simulated_s", "calls_made"}
    customised = data["trial"]["records"]
    assert [r["seed"] for r in customised] == list(range(2))
    # the customised protocol plays the caregiver's video where the reminder failed
    failed = [r for r in customised if any("check_sensor" in p and "is_off" in p
                                           for p in r["path"])]
    assert failed and all(any(p.startswith("show_video(") for p in r["path"]) for r in failed)
    # seed 0, late stage: the video brings the person to the medication where the baseline
    # called the caregiver -- more steps, fewer calls, on the same evenings
    assert metrics["steps"]["b"] > metrics["steps"]["a"]
    assert metrics["calls_made"]["b"] < metrics["calls_made"]["a"]
