"""``carebook trial ramcip --world home``: trial episodes on the pybullet home, the real task
layer (issue 13, item 5).  Slow: one episode here."""

from __future__ import annotations

import pytest

from carebook.cli import main
from carebook.trials.batch import run_trial
from carebook.trials.faults import CATEGORIES, FaultModel


def test_a_plan_tree_evening_on_the_home_is_scored_like_the_seed():
    trial = run_trial("ramcip", 1, 0, FaultModel.none(), decider="plan", world="home")
    [record] = trial.records
    assert record.terminal in ("completed", "aborted", "step_limit"), record.traceback
    assert record.path[0].startswith("look_for_person() -> ")
    assert record.steps == len(record.path) and record.simulated_s > 0
    assert isinstance(record.truth, bool)
    assert record.correct == (record.terminal == "completed"
                              and (record.verdict == "medication_taken") == record.truth)
    if not record.correct:
        assert record.category in CATEGORIES
    assert trial.options["world"] == "home"


@pytest.mark.parametrize("argv", [
    ["trial", "ramcip", "--world", "home", "--decider", "script"],
    ["trial", "ramcip", "--world", "home", "--recovery"],
    ["trial", "medication", "--world", "home"],
])
def test_what_the_home_cannot_run_exits_2_before_any_episode(argv, capsys):
    assert main([*argv, "--episodes", "1"]) == 2
    err = capsys.readouterr().err
    assert "--world home" in err and "Traceback" not in err
