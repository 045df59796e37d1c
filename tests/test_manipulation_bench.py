"""``carebook bench manipulation`` runs and reports its figures (speed is not asserted)."""

from __future__ import annotations

import json

import pytest

from carebook.bench import manipulation as bench
from carebook.cli import main


def test_bench_manipulation_reports_every_figure(capsys: pytest.CaptureFixture,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    trials = []

    def fake_grasps(seed: int, n: int) -> dict:
        trials.append((seed, n))
        return {s: {"trials": n, "success": 1.0, "reached": dict.fromkeys(
            ("IGS", "PGS", "FGS", "held"), n), "failures": {}, "succeeded_by": {s: n},
            "by_own_strategy": 1.0, "own_strategy_retried": int(s == "shelf"),
            "peak_landing_force_n": 4.0, "sim_seconds": 9.0} for s in ("table", "shelf")}

    monkeypatch.setattr(bench, "_grasps", fake_grasps)  # the trials are tested on their own
    assert main(["bench", "manipulation", "--json", "--seed", "2", "--trials", "3"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert trials == [(2, 3)]
    assert 0 < figures["jacobian_ms"] < figures["ik_step_ms"]
    for family in ("table", "shelf", "across"):
        assert set(figures["limit_distance"][family]) == {"plain", "metric", "weighted"}
    land = figures["landing"]
    assert land["landed"] and land["peak_n"] <= land["bound_n"] == pytest.approx(7.0)
    assert list(figures["grasp_states"]) == ["IGS", "PGS", "FGS", "held"]
    assert figures["slip"]["events"] > 0 and 0 <= figures["slip"]["false_alarm_rate"] < 1
    assert main(["bench", "manipulation", "--seed", "2", "--trials", "3"]) == 0
    text = capsys.readouterr().out
    assert "IK step" in text and "grasp from the table" in text and "weighted" in text
    assert "slip detection" in text
    assert "by the seed's own shelf strategy 100.0%" in text and "from a second IGS" in text


def test_only_the_shelf_strategy_counts_as_the_seeds_own_from_the_shelf() -> None:
    from carebook.skills.manipulation.grasping import GraspResult

    results = [GraspResult(True, "shelf", "held", attempts=1),
               GraspResult(True, "shelf", "held", attempts=2),  # a second IGS: still its own
               GraspResult(True, "shelf, then from above", "held", attempts=2),
               GraspResult(True, "from above", "held"),
               GraspResult(False, "shelf", "the box fell", attempts=2)]
    figures = bench.summarise("shelf", results)
    assert figures["success"] == pytest.approx(0.8)
    assert figures["by_own_strategy"] == pytest.approx(0.4)
    assert figures["own_strategy_retried"] == 1
    assert figures["succeeded_by"] == {"shelf": 2, "shelf, then from above": 1, "from above": 1}
    assert figures["failures"] == {"the box fell": 1}


def test_grasp_stages_count_how_far_a_trial_got() -> None:
    from types import SimpleNamespace

    from carebook.skills.manipulation.grasping import GraspResult

    chosen = SimpleNamespace(feasible=True)
    assert bench._stages(GraspResult(False, "table", "no IGS")) == 0
    assert bench._stages(GraspResult(False, "table", "", chosen=chosen)) == 1
    landed = SimpleNamespace(landed=True)
    assert bench._stages(GraspResult(False, "table", "", chosen=chosen, landing=landed)) == 2
    closed = SimpleNamespace(closed=True)
    assert bench._stages(GraspResult(False, "table", "", chosen=chosen, landing=landed,
                                     closure=closed)) == 3
    assert bench._stages(GraspResult(True, "table", "", chosen=chosen, landing=landed,
                                     closure=closed)) == 4
