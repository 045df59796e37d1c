"""Running a plan in one world, and the live plan tree that walks through it."""

from __future__ import annotations

import pytest

from carebook.planner import execute, ground, plan, world_where


@pytest.fixture(scope="module")
def medication_plan(medication):
    domain, problem = medication
    return domain, plan(domain, problem), ground(domain, problem)


def test_execute_follows_the_observed_branch(medication_plan):
    _, graph, task = medication_plan
    world = world_where(task, {"person_is_approached": True, "is_on mediciness": False})
    run = execute(graph, task, world)
    assert run.reached_goal
    assert [s.action.split(" ")[0] for s in run.steps] == [
        "search_and_approach_person_success", "notify", "check_sensor_on", "call_caregiver"]
    assert [s.observed for s in run.steps] == [True, None, False, None]
    lost = execute(graph, task, world_where(task, {"person_is_approached": False}))
    assert [s.action for s in lost.steps][-1].startswith("call_caregiver_person_not_found")


def test_execute_reports_where_a_broken_plan_fails(medication_plan):
    from carebook.planner import PlanGraph

    _, graph, task = medication_plan
    data = graph.to_json()
    root = data["nodes"][data["root"]]
    root["true"] = data["nodes"][root["true"]]["next"]  # skip the reminder
    found = world_where(task, {"person_is_approached": True})
    run = execute(PlanGraph.from_json(data), task, found)
    assert not run.reached_goal and "not applicable" in run.problem
    assert len(run.steps) == 1


def test_world_where_rejects_unknown_facts_and_impossible_worlds(medication_plan):
    _, _, task = medication_plan
    with pytest.raises(ValueError, match="not a fact"):
        world_where(task, {"is_on kettle": True})
    with pytest.raises(ValueError, match="no initial world"):
        world_where(task, {"person_is_approached": True, "person_is_not_approached": True})


def test_plan_walk_steps_through_the_execution(medication_plan):
    from carebook.ui.plan_walk import PlanWalk

    domain, graph, task = medication_plan
    run = execute(graph, task, world_where(task, {"person_is_approached": True,
                                                  "is_on mediciness": False}))
    walk = PlanWalk(graph, run, domain)
    assert walk.slider.max == len(run.steps) == 4
    assert "looks for the person" in walk.caption.value
    first = bytes(walk.picture.value)
    assert first.startswith(b"<svg") and walk.picture.format == "svg+xml"
    walk.slider.value = 3
    assert walk.caption.value.startswith("<b>Step 3 of 4: The robot checks the medication "
                                         "sensor.")
    assert "The medication has not been taken." in walk.caption.value
    walk.slider.value = 4
    assert walk.caption.value.endswith("Done.</b>")
    assert bytes(walk.picture.value) != first  # the drawing follows the step
