"""Replanning at 5 Hz of simulated time is visible (seed 001 §4.1.2, issue 17 item 4):
every replan of a drive is in its outcome and counted in the ``nav_drive`` summary, the
ones that repaired something are ``nav_replan`` events, and an episode writes both to
its log."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from carebook.executive import load_protocol, run_episode
from carebook.home import PROFILES, Home, load_layout
from carebook.skills.navigation.navigate import NavigationOptions, Navigator
from carebook.skills.navigation.replan_log import ReplanRecorder
from carebook.tasks import Outbox


@pytest.fixture
def home():
    with Home("default", seed=0) as h:
        yield h


def drive(home: Home, goal: tuple[float, float, float]) -> tuple[object, list]:
    navigator = Navigator(home)
    heard: list[tuple[str, dict]] = []
    navigator.listen(lambda event, data: heard.append((event, data)))
    return navigator.navigate_to(goal), heard


def test_every_replan_is_counted_and_the_periodic_ones_come_at_5_hz(home):
    outcome, heard = drive(home, (1.5, 2.5, 0.0))  # the hall, from the living room
    assert outcome.succeeded, outcome.detail
    replans = outcome.replan_log
    assert len(replans) == outcome.replans > 10
    assert replans[0].cause == "start"
    assert {r.cause for r in replans} <= {"start", "periodic", "stopped"}
    periodic = np.array([r.time for r in replans if r.cause == "periodic"])
    gaps = np.diff(periodic)
    options = NavigationOptions()
    assert np.all(gaps >= options.replan_period - options.control_period / 2 - 1e-9)
    assert np.median(gaps) == pytest.approx(options.replan_period, abs=1e-6)  # 5 Hz
    assert all(r.cost is not None and r.cost > 0 for r in replans)
    costs = [r.cost for r in replans]
    assert costs[-1] < costs[0]  # the cost to the goal falls as the robot gets there
    summaries = [data for event, data in heard if event == "nav_drive"]
    assert len(summaries) == 1
    summary = summaries[0]
    assert summary["replans"] == outcome.replans
    assert sum(summary["by_cause"].values()) == outcome.replans
    assert summary["by_planner"] == {"dstar_lite": outcome.replans}
    assert summary["expanded"] == sum(r.expanded for r in replans)
    assert summary["period_s"] == pytest.approx(options.replan_period, abs=0.02)
    assert summary["rate_hz"] == pytest.approx(outcome.replans / outcome.duration, abs=1e-3)
    assert summary["reason"] == "succeeded"
    assert summary["t"] == pytest.approx(home.clock.now, abs=1e-3)
    logged = [data for event, data in heard if event == "nav_replan"]
    assert summary["logged"] == len(logged) == sum(r.notable for r in replans)
    assert len(logged) < len(replans)  # a replan on an unchanged map is counted, not written


def test_an_obstacle_seen_on_the_way_is_a_logged_repair_with_a_detour(home):
    home.add_obstacle("parcel", (5.0, 4.9), (0.2, 0.2))  # not in the static map
    home.robot.set_base_pose(3.8, 4.9, 0.0)
    outcome, heard = drive(home, (6.2, 4.9, 0.0))  # across the living room, past it
    assert outcome.succeeded, outcome.detail
    logged = [data for event, data in heard if event == "nav_replan"]
    changed = [e for e in logged if e["changed_edges"] > 0]
    assert changed, "the laser's sightings of the parcel repaired the plan"
    assert all(e["expanded"] >= 0 and e["answered_by"] == "dstar_lite" for e in logged)
    detours = [r for r in outcome.replan_log if r.rose]
    assert detours  # going round the parcel costs more than the straight line
    summary = next(data for event, data in heard if event == "nav_drive")
    assert summary["detours"] == len(detours) and summary["cut"] == 0
    times = [e["t"] for e in logged]
    assert times == sorted(times) and times[0] >= 0


def test_a_replan_without_a_path_is_logged_and_counted_as_cut() -> None:
    heard: list[tuple[str, dict]] = []
    recorder = ReplanRecorder([lambda event, data: heard.append((event, data))])
    recorder.record(1.0, "start", 0, 40, 5.0, "dstar_lite")
    recorder.record(1.2, "periodic", 0, 3, 4.9, "dstar_lite")  # nothing new: not written
    recorder.record(1.4, "periodic", 12, 300, None, "door_graph")  # the doorway filled
    recorder.record(1.5, "stopped", 0, 0, None, "door_graph")
    recorder.record(1.6, "periodic", 6, 80, 6.5, "door_graph")  # round the other way
    summary = recorder.finish(2.0, "succeeded", (1.0, 2.0, 0.5), 1.0)
    assert [e for e, _ in heard] == ["nav_replan"] * 4 + ["nav_drive"]
    assert [d["t"] for e, d in heard if e == "nav_replan"] == [1.0, 1.4, 1.5, 1.6]
    assert heard[1][1]["cost_m"] is None and heard[1][1]["cause"] == "periodic"
    assert summary["replans"] == 5 and summary["logged"] == 4 and summary["cut"] == 2
    assert summary["detours"] == 1  # 6.5 m after 4.9 m
    assert summary["by_cause"] == {"start": 1, "periodic": 3, "stopped": 1}
    assert summary["by_planner"] == {"dstar_lite": 2, "door_graph": 3}
    assert summary["expanded"] == 423 and summary["expanded_max"] == 300
    assert summary["rate_hz"] == 5.0 and summary["period_s"] == 0.2


def test_the_episode_log_holds_every_drives_replans() -> None:
    """The medication protocol searches for and approaches the person: its drives'
    replans are in the episode log, one summary per drive."""
    layout = load_layout("default")
    protocol = load_protocol("medication", layout)
    behaviour = dataclasses.replace(PROFILES["middle"], follow_reminder=1.0,
                                    cannot_find_pill_box=0.0)
    with Home(layout, seed=1, start="19:50", behaviour=behaviour,
              script="forgets_medication_2000") as home:
        result = run_episode(protocol, home, notifier=Outbox())
    assert result.steps[0].task == "search_and_approach_person"
    drives = result.log.of("nav_drive")
    assert drives, "the approach drove"
    assert all(d["replans"] >= 1 and sum(d["by_cause"].values()) == d["replans"]
               for d in drives)
    replans = result.log.of("nav_replan")
    assert len(replans) == sum(d["logged"] for d in drives)
    assert all(e["t"] <= result.steps[0].time + 1e-6 for e in replans + drives)
    assert result.log.of("replan") == []  # the decider's re-plans keep their own event
