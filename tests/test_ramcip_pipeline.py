"""RAMCIP's medication-intake pipeline end to end on the robot (seed 001 §5–6): the POMDP
decider drives the registered tasks through the executive in the simulated home; the
verdict and its belief are checked against the person's ground truth."""

from __future__ import annotations

import itertools
import json

import pytest

from carebook.cli import main
from carebook.executive.ramcip import (
    RamcipEpisodeError,
    load_setup,
    load_task_planner,
    run_ramcip,
)
from carebook.resources import asset_path
from carebook.tasks import EpisodeLog

#: Table 1 / Fig. 12's nominal order of the scenario; an episode may repeat an action
#: (a retry), interleave SysRes, skip ahead (the person already took it: Com1 -> Monitor)
#: but never go back.
NOMINAL = ["Perc1", "Act1", "Com1", "Act2", "Perc2", "Act3", "Act4", "Act5", "Com2", "Perc3",
           "Dial1", "Act6", "Act7", "Monitor"]


def in_table_order(actions: list[str]) -> bool:
    steps = [a for a in actions if a != "SysRes"]
    ranks = [NOMINAL.index(a) for a in steps]
    return (steps[0] == "Perc1" and steps[-1] == "Monitor"
            and all(b >= a for a, b in itertools.pairwise(ranks)))


@pytest.fixture(scope="module")
def took_it(tmp_path_factory):
    """The person takes the 20:00 dose on their own; the robot comes, asks, leaves."""
    log = tmp_path_factory.mktemp("ramcip") / "took.jsonl"
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["run", "ramcip", "--seed", "0", "--profile", "early", "--script",
                     "takes_medication_2000", "--json", "--log", str(log)])
    assert code == 0
    return json.loads(out.getvalue()), EpisodeLog.load(log)


@pytest.mark.slow
def test_an_episode_where_the_person_took_the_medication(took_it):
    doc, log = took_it
    assert doc["truth"]["medication_taken"] is True
    assert doc["verdict"] == "medication_taken" and doc["belief"] > 0.5
    assert doc["correct"] is True
    assert in_table_order(doc["actions"])
    assert doc["actions"][:3] == ["Perc1", "Act1", "Com1"]
    # the log: one belief at b0 and one after each observation, the truth at the end
    beliefs = log.of("belief")
    assert len(beliefs) == len(doc["steps"]) + 1
    assert [b["p_taken"] for b in beliefs] == doc["beliefs"]
    assert [b["observation"] for b in beliefs[1:]] == doc["observations"]
    assert log.of("truth")[0]["medication_taken"] is True
    assert [o["task"] for o in log.of("outcome")] == [s["task"] for s in doc["steps"]]


@pytest.fixture(scope="module")
def forgot_it():
    """The person forgot the 20:00 dose, ignores the reminder and dismisses the request:
    the robot fetches, brings, asks, watches, calls the relative, puts the box back."""
    import contextlib
    import io

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["run", "ramcip", "--seed", "11", "--profile", "middle", "--script",
                     "forgets_medication_2000", "--json"])
    assert code == 0
    return json.loads(out.getvalue())


@pytest.mark.slow
def test_the_forgets_it_evening_finishes_with_the_call_and_the_box_put_back(forgot_it):
    doc = forgot_it
    assert doc["truth"]["medication_taken"] is False
    assert doc["verdict"] == "medication_not_taken" and doc["belief"] < 0.5
    assert doc["correct"] is True and doc["wrong"] is False
    assert in_table_order(doc["actions"])
    for action in ("Act3", "Act5", "Com2", "Perc3", "Dial1", "Act6", "Act7"):
        assert action in doc["actions"], action
    observed = dict(zip(doc["actions"], doc["observations"], strict=True))
    assert observed["Dial1"] == "Dial1_w1" and observed["Act7"] == "Act7_w1"
    assert len(doc["calls"]) == 1 and doc["calls"][0]["number"] == "+1-555-0102"
    assert doc["pill_box"] == {"on": "kitchen_counter", "stored_on": "kitchen_counter",
                               "returned": True}
    assert doc["actions"][-1] == "Monitor"


@pytest.mark.slow
def test_an_intake_the_robot_came_too_late_to_watch_is_not_called_missed():
    """Seed 0: the person accepts and takes the dose while the robot drives to watch;
    the watch sees nothing, but the person was at the table unwatched: not known."""
    result = run_ramcip(seed=0, profile="middle", script="forgets_medication_2000")
    assert result.taken is True and result.wrong is False
    assert result.verdict.kind == "medication_unknown" and "does not know" in result.verdict.reason
    watch = next(s for s in result.episode.steps if s.task == "monitor_intake")
    assert watch.outcome == "intake_not_detected" and "may have gone unseen" in watch.reason
    assert result.pill_box_returned and result.actions[-1] == "Monitor"


def test_episodes_are_deterministic_per_seed(took_it):
    doc, _ = took_it
    again = run_ramcip(seed=0, profile="early", script="takes_medication_2000")
    assert [(s.task, s.outcome, round(s.time, 3)) for s in again.episode.steps] == [
        (s["task"], s["outcome"], s["time"]) for s in doc["steps"]]
    assert [round(b, 6) for b in again.beliefs] == doc["beliefs"]


def test_a_mapping_to_an_unregistered_task_is_refused(tmp_path):
    text = asset_path("pomdp", "tasks.yaml").read_text("utf-8")
    bad = tmp_path / "tasks.yaml"
    bad.write_text(text.replace("Perc1: {task: look_for_person", "Perc1: {task: look_around"),
                   encoding="utf-8")
    with pytest.raises(RamcipEpisodeError, match=r"tasks\.yaml: Perc1: no registered task "
                       "'look_around'"):
        load_task_planner(bad)
    bad.write_text(text.replace('args: [relative, "-"]', "args: [relative]"), encoding="utf-8")
    with pytest.raises(RamcipEpisodeError, match="Dial1: task call takes 2 argument"):
        load_task_planner(bad)
    assert load_task_planner().task_call("Act2").name == "fetch_pill_box"


def test_the_episode_file_binds_what_the_task_calls_name():
    setup = load_setup()
    planner = load_task_planner()
    for binding in planner.bindings.values():
        if binding.task in ("remind_medication", "request_medication"):
            assert setup.bindings.messages[binding.args[0]].topic == "medication"
        if binding.task == "call":
            assert setup.bindings.contacts[binding.args[0]].number
    assert setup.pill_box_for("no such script") == setup.pill_box["default"]


def test_bad_input_at_the_command_line_exits_2(capsys):
    assert main(["run", "ramcip", "--script", "no_such_evening"]) == 2
    err = capsys.readouterr().err
    assert "no_such_evening" in err and "Traceback" not in err
    assert main(["run", "ramcip", "--html", "x.html"]) == 2
    assert "--html" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        main(["run", "ramcip", "--decider", "coin"])
    assert stop.value.code == 2


def test_a_task_stopped_by_the_watchdog_is_observed_as_a_fault():
    from carebook.executive.ramcip import BeliefLog, _pomdp_decider
    from carebook.tasks import Outcome, Situation

    log = EpisodeLog()
    decider = _pomdp_decider("middle", None, log)
    assert isinstance(decider, BeliefLog)
    decider.start(Situation("ramcip", 20 * 3600.0))
    assert decider.next_task().name == "look_for_person"
    decider.observe(Outcome("timed_out", "look_for_person did not finish within 600 s"))
    step = decider.decider.history[-1]
    assert step.observation == "Perc1_w2" and step.diagnostics
    assert [b["step"] for b in log.of("belief")] == [0, 1]
    assert log.of("belief")[1]["p_fault"] > 0.0
