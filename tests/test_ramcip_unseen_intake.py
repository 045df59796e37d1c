"""The forgets-it evening of seed 0: the person accepts the request and takes the dose
while the robot is still driving to watch.  A watch that began after the person had
been at the table cannot say "not taken"; the POMDP takes it as blind to the medication
and its verdict says it does not know instead of being confidently wrong."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.home import Home
from carebook.pomdp.decider import UNKNOWN, POMDPDecider
from carebook.pomdp.model import RamcipModel
from carebook.pomdp.pbvi import solve_pbvi
from carebook.pomdp.tables import belief_update, belief_update_blind, build_tables, p_taken
from carebook.tasks.contract import Outcome, Situation
from carebook.tasks.monitoring import UNWATCHED_VISIT, UnwatchedVisits

SITUATION = Situation("medication", 72000.0, "medication time 20:00")
#: seed 0's story up to the watch: found, approached, "not yet", fetched, brought, accepted
STORY = {"Com1": 2, "Perc3": 2}


@pytest.fixture(scope="module")
def model():
    return RamcipModel()


@pytest.fixture(scope="module")
def tables(model):
    return build_tables(model)


@pytest.fixture(scope="module")
def alphas(tables):
    return solve_pbvi(tables)


def play(decider: POMDPDecider, conclusive: bool) -> POMDPDecider:
    """Run the policy on the story; every other action succeeds."""
    planner = decider.task_planner
    decider.start(SITUATION)
    for _ in range(40):
        call = decider.next_task()
        if call is None:
            break
        action = planner.action_for(call)
        outcome = planner.outcome(action, STORY.get(action, 1), "scripted")
        if action == "Perc3":
            outcome = Outcome(outcome.symbol, "the person did not come",
                              {"conclusive": conclusive})
        decider.observe(outcome)
    assert decider.done
    return decider


def test_a_late_watch_gives_no_confident_verdict(model, tables, alphas):
    late = play(POMDPDecider(model, alphas=alphas, tables=tables), conclusive=False)
    actions = [s.action for s in late.history]
    assert "Com2" in actions and "Perc3" in actions and actions[-1] == "Monitor"
    assert late.verdict.kind == UNKNOWN
    assert "does not know" in late.verdict.reason and "Perc3" in late.verdict.reason
    watch = next(s for s in late.history if s.action == "Perc3")
    assert not watch.conclusive
    asked = next(s for s in late.history if s.action == "Com2")
    assert watch.p_taken == pytest.approx(asked.p_taken, abs=0.02)  # the watch said nothing
    # the same story with a watch that really saw the table the whole time: "not taken"
    watched = play(POMDPDecider(model, alphas=alphas, tables=tables), conclusive=True)
    assert watched.verdict.kind == "medication_not_taken"
    assert watched.verdict.belief < 0.5 < late.verdict.belief


def test_the_blind_update_keeps_the_medication_and_still_tracks_the_stage(model, tables):
    """Eq. (10) with the likelihood averaged over the medication of each stage."""
    at = {s: i for i, s in enumerate(model.states)}
    belief = np.zeros(tables.n_states)
    belief[at[model.spaces.state("L3", "taken_now")]] = 0.7
    belief[at[model.spaces.state("L3", "not_taken")]] = 0.3
    a = tables.action_index("Perc3")
    blind, seen = belief_update_blind(tables, belief, a, 1), belief_update(tables, belief, a, 1)
    predicted = belief @ tables.T[a]
    assert p_taken(tables, blind) == pytest.approx(p_taken(tables, predicted), abs=1e-9)
    assert p_taken(tables, seen) < 0.2  # the ordinary update believes the watch
    assert blind.sum() == pytest.approx(1.0)
    m3 = [i for i, s in enumerate(model.states) if s.stage == "M3" and not s.fault]
    assert blind[m3].sum() > 0.9  # the watch still ended: the stage moved on


def test_the_person_at_the_table_while_the_robot_drives_is_tracked():
    with Home("default", seed=0, start="20:02", script="quiet_evening") as home:
        home.person.position = np.array(home.layout.spots["sofa_seat"], dtype=float)
        visits = UnwatchedVisits(home, "kitchen_table")
        home.step()
        far = visits.closest
        assert far > UNWATCHED_VISIT
        home.person.position = np.array(home.layout.spots["medication_spot"], dtype=float)
        home.step()
        closest = visits.stop()
        assert closest is not None and closest <= UNWATCHED_VISIT < far
        home.person.position = np.array(home.layout.spots["sofa_seat"], dtype=float)
        home.step()
        assert visits.closest == closest  # stopped: no longer tracked


def test_after_an_inconclusive_watch_a_later_one_cannot_tell_either():
    from carebook.tasks.log import EpisodeLog
    from carebook.tasks.ramcip import missed_before
    from carebook.tasks.registry import TaskContext

    clock = iter(range(100))
    log = EpisodeLog(lambda: float(next(clock)))
    context = TaskContext(None, None, log=log)  # only the robot's own log is read
    assert not missed_before(context)
    log.write("outcome", task="request_medication", symbol="person_accepts", detail={})
    log.write("outcome", task="monitor_intake", symbol="intake_not_detected",
              detail={"conclusive": True})
    assert not missed_before(context)  # watched in time, saw nothing: that is evidence
    log.write("outcome", task="monitor_intake", symbol="intake_not_detected",
              detail={"conclusive": False})
    assert missed_before(context)
    log.write("outcome", task="request_medication", symbol="person_accepts", detail={})
    assert not missed_before(context)  # asked again: a new intake to watch for
