"""The executive end to end on the simulated home: triggers (with faulty sensors), the
problem written from the hub, both branches of every sensing node reached by scripting
the person, re-planning, verdicts, calls and replay from the log."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from carebook.executive import PlanTreeDecider, load_protocol, replay, run_episode
from carebook.executive.state import known_facts, problem_from_state
from carebook.executive.trigger import wait_for_trigger
from carebook.home import PROFILES, Delay, Dropout, Home, Intention, load_layout, parse_time
from carebook.pddl import Atom
from carebook.tasks import EpisodeLog, Outbox, Situation, registry

DATA = Path(__file__).parent / "data" / "protocols"
LAYOUT = load_layout("default")


def person(reminder: float, video: float = 0.0):
    return dataclasses.replace(PROFILES["middle"], follow_reminder=reminder, follow_video=video,
                               cannot_find_pill_box=0.0)


def episode(name: str, start: str, script, behaviour, seed: int = 1, **kw):
    protocol = load_protocol(name, LAYOUT)
    outbox = Outbox()
    with Home(LAYOUT, seed=seed, start=start, behaviour=behaviour, script=script) as home:
        result = run_episode(protocol, home, notifier=outbox, **kw)
    return result, outbox


def path(result) -> list[tuple[str, str]]:
    return [(s.task, s.outcome) for s in result.steps]


# -- triggers -----------------------------------------------------------------------------
def front_door_opened(home: Home) -> float:
    """When the person opened the front door (not the bedroom door on the way)."""
    return next(e.time for e in home.person.events("opened_door") if e.detail == home.front_door)


def test_the_front_door_opening_at_night_triggers_wandering():
    protocol = load_protocol("wandering", LAYOUT)
    with Home(LAYOUT, seed=1, start="21:50", script="opens_door_2200") as home:
        fired = wait_for_trigger(protocol, home, parse_time("23:00"))
        opened = front_door_opened(home)
        assert fired is not None and "front_door_contact open" in fired.what
        assert opened <= fired.time <= opened + 1.5


def test_a_dropped_door_sensor_never_triggers_and_a_delayed_one_triggers_late():
    protocol = load_protocol("wandering", LAYOUT)
    with Home(LAYOUT, seed=1, start="21:50", script="opens_door_2200") as home:
        home.hub.inject(Dropout("front_door_contact"))
        assert wait_for_trigger(protocol, home, parse_time("22:30")) is None
        assert home.person.events("opened_door")  # it did open: the hub never heard
    with Home(LAYOUT, seed=1, start="21:50", script="opens_door_2200") as home:
        home.hub.inject(Delay("front_door_contact", seconds=45.0))
        fired = wait_for_trigger(protocol, home, parse_time("22:30"))
        opened = front_door_opened(home)
        assert fired is not None and opened + 45.0 <= fired.time <= opened + 46.5


def test_the_door_opening_by_day_does_not_trigger_wandering():
    protocol = load_protocol("wandering", LAYOUT)
    script = [Intention(parse_time("15:00"), "go_to_door")]
    with Home(LAYOUT, seed=1, start="14:55", script=script) as home:
        assert wait_for_trigger(protocol, home, parse_time("15:30")) is None
        assert home.person.events("opened_door")


def test_the_medication_time_triggers_the_reminder():
    protocol = load_protocol("medication", LAYOUT)
    with Home(LAYOUT, seed=1, start="19:30", script="forgets_medication_2000") as home:
        fired = wait_for_trigger(protocol, home, parse_time("23:00"))
        assert fired.time == pytest.approx(parse_time("20:00"))


# -- the problem from the home's state -------------------------------------------------------
def test_known_facts_come_from_the_hub_and_the_robot_pose():
    protocol = load_protocol("wandering", LAYOUT)
    with Home(LAYOUT, seed=1, start="22:00", script=[]) as home:
        facts = known_facts(protocol, home)
        assert facts["robot_at home"] and not facts["robot_at kitchen"]
        assert facts["door_opened_at_night"] is False
        home.set_door("front", True)
        home.robot.set_base_pose(4.0, 1.0, 0.0)
        home.advance(0.1)
        facts = known_facts(protocol, home)
        assert facts["door_opened_at_night"] and facts["robot_at kitchen"]
        problem = problem_from_state(protocol, facts)
        atoms = {a for a in problem.init if isinstance(a, Atom)}
        assert Atom("robot_at", ("kitchen",)) in atoms and Atom("robot_at", ("home",)) not in atoms
        assert Atom("door_opened_at_night") in atoms
        unknown = [f for f in problem.init if type(f).__name__ == "Unknown"]
        assert len(unknown) == len([f for f in protocol.problem.init
                                    if type(f).__name__ == "Unknown"])  # sensed stays unknown


def test_without_the_door_fact_the_wandering_problem_has_no_plan():
    protocol = load_protocol("wandering", LAYOUT)
    decider = PlanTreeDecider(protocol, lambda: {"door_opened_at_night": False})
    decider.start(Situation("wandering", 0.0, known={"door_opened_at_night": False}))
    assert decider.done and decider.verdict.kind == "aborted"
    assert "no plan" in decider.verdict.reason


# -- both branches of every sensing node -----------------------------------------------------
def test_medication_taken_after_the_reminder_is_safe():
    result, outbox = episode("medication", "19:50", "forgets_medication_2000", person(1.0))
    assert path(result) == [("search_and_approach_person", "person_is_approached"),
                            ("notify", "done"), ("check_sensor", "is_on"),
                            ("confirm_safe", "done")]
    assert result.verdict.kind == "safe" and not outbox.calls


def test_medication_not_taken_calls_the_caregiver():
    result, outbox = episode("medication", "19:50", "forgets_medication_2000", person(0.0))
    assert path(result)[-2:] == [("check_sensor", "is_off"), ("call", "called")]
    assert result.verdict.kind == "caregiver_called"
    assert [(c.contact, c.message) for c in outbox.calls] == \
        [("caregiver", "The medication has not been taken.")]


def test_a_person_who_cannot_be_found_makes_the_robot_call():
    script = [Intention(parse_time("19:55"), "go_to_door")]  # out of the house at 20:00
    result, outbox = episode("medication", "19:50", script, person(1.0))
    assert path(result) == [("search_and_approach_person", "person_is_not_approached"),
                            ("call", "called")]
    assert outbox.calls[0].message == "I cannot find the person."
    assert result.verdict.kind == "caregiver_called"


def test_wandering_request_followed_is_safe():
    result, outbox = episode("wandering", "21:50", "opens_door_2200", person(1.0))
    assert path(result) == [("notify", "done"), ("check_sensor", "is_off"),
                            ("confirm_safe", "done")]
    assert result.verdict.kind == "safe" and not outbox.calls


def test_wandering_video_followed_is_safe():
    result, _ = episode("wandering", "21:50", "opens_door_2200", person(0.0, 1.0))
    assert path(result) == [("notify", "done"), ("check_sensor", "is_on"),
                            ("show_video", "done"), ("check_sensor", "is_off"),
                            ("confirm_safe", "done")]
    assert result.verdict.kind == "safe"


def test_wandering_nothing_works_calls_caregiver_and_emergency():
    result, outbox = episode("wandering", "21:50", "opens_door_2200", person(0.0, 0.0))
    assert [s.args[0] for s in result.steps if s.task == "call"] == ["caregiver", "emergency"]
    assert result.verdict.kind == "emergency_called"
    assert [c.emergency for c in outbox.calls] == [False, True]
    assert result.calls[1]["number"] == "+1-555-0911"


def test_a_quiet_night_never_triggers_and_is_safe():
    result, _ = episode("wandering", "21:00", "quiet_evening", person(1.0), hours=2)
    assert result.triggered is None and result.steps == []
    assert result.verdict.kind == "safe" and "nothing triggered" in result.verdict.reason


# -- re-planning -------------------------------------------------------------------------------
def test_a_hung_task_times_out_and_the_executive_replans_then_aborts(monkeypatch):
    spec = registry.task_spec("search_and_approach_person")
    monkeypatch.setitem(registry.TASKS, spec.name, dataclasses.replace(spec, timeout=3.0))
    result, outbox = episode("medication", "19:50", "forgets_medication_2000", person(1.0),
                             max_replans=2)
    assert path(result) == [("search_and_approach_person", "timed_out")] * 3
    assert result.replans == 2 and len(result.graphs) == 3
    assert result.verdict.kind == "aborted" and "timed_out" in result.verdict.reason
    assert len(result.log.of("replan")) == 2 and not outbox.calls


def test_a_failed_call_is_retried_through_a_replan():
    class Flaky(Outbox):
        def call(self, call):
            self.tries = getattr(self, "tries", 0) + 1
            if self.tries == 1:
                from carebook.tasks import CallResult
                return CallResult(False, 1, "line busy")
            return super().call(call)

    protocol = load_protocol("medication", LAYOUT)
    outbox = Flaky()
    with Home(LAYOUT, seed=1, start="19:50", behaviour=person(0.0),
              script="forgets_medication_2000") as home:
        result = run_episode(protocol, home, notifier=outbox)
    assert [s.outcome for s in result.steps if s.task == "call"] == ["call_failed", "called"]
    assert result.replans == 1 and result.verdict.kind == "caregiver_called"
    # the re-plan starts from what is known: no second search, no second reminder
    assert [s.task for s in result.steps].count("search_and_approach_person") == 1


def test_a_fact_the_next_step_needs_changing_forces_a_replan():
    protocol = load_protocol("wandering", LAYOUT)
    facts = {"door_opened_at_night": True}
    decider = PlanTreeDecider(protocol, lambda: dict(facts))
    decider.start(Situation("wandering", 0.0, known=dict(facts)))
    assert decider.graph.solved
    facts["door_opened_at_night"] = False  # the person closed the door before the request
    assert decider.next_task() is None
    assert decider.replans == 1 and decider.verdict.kind == "aborted"
    assert "door_opened_at_night is now false" in decider.log.of("replan")[0]["reason"]


# -- a third protocol, the log and replay ---------------------------------------------------------
@pytest.mark.parametrize(("reminder", "last", "verdict"), [(1.0, ("confirm_safe", "done"), "safe"),
                                                     (0.0, ("call", "called"), "caregiver_called")])
def test_a_third_protocol_runs_from_files_alone(reminder, last, verdict):
    layout = load_layout(DATA / "night_kitchen" / "home.yaml")
    protocol = load_protocol(DATA / "night_kitchen", layout)
    outbox = Outbox()
    script = [Intention(parse_time("22:20"), "visit:kitchen_counter_front")]
    with Home(layout, seed=3, start="22:00", behaviour=person(reminder), script=script) as home:
        result = run_episode(protocol, home, notifier=outbox)
    assert "motion_kitchen active" in result.triggered
    assert path(result)[-1] == last and result.verdict.kind == verdict
    assert [c.number for c in outbox.calls] == (["+1-555-0199"] if reminder == 0.0 else [])


def test_the_episode_log_replays_to_the_same_path(tmp_path):
    result, _ = episode("wandering", "21:50", "opens_door_2200", person(0.0, 1.0))
    saved = result.log.save(tmp_path / "episode.jsonl")
    log = EpisodeLog.load(saved)
    kinds = {e["event"] for e in log}
    assert {"sensor", "trigger", "plan", "node", "task", "outcome", "verdict"} <= kinds
    again = replay(load_protocol("wandering", LAYOUT), log)
    assert again.same and again.verdict == result.verdict
    assert [(c.name, c.args) for c in again.calls] == [(s.task, s.args) for s in result.steps]


def test_a_tampered_log_does_not_replay(tmp_path):
    result, _ = episode("wandering", "21:50", "opens_door_2200", person(0.0, 1.0))
    log = result.log
    first = next(e for e in log.events if e["event"] == "outcome" and e["task"] == "check_sensor")
    first["symbol"] = "is_off"  # as if the door had closed after the request
    again = replay(load_protocol("wandering", LAYOUT), log)
    assert not again.same


def test_the_same_seed_gives_the_same_episode():
    a, _ = episode("medication", "19:50", None, PROFILES["middle"], seed=5)
    b, _ = episode("medication", "19:50", None, PROFILES["middle"], seed=5)
    assert a.to_json()["steps"] == b.to_json()["steps"] and a.verdict == b.verdict
