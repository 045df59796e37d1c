"""The live plan walk: a step that does not exist is a clear error; the slider follows."""

from __future__ import annotations

import re

import pytest

pytest.importorskip("ipywidgets")
pytest.importorskip("matplotlib")

from carebook.knowledge.customise import baseline, baseline_plan
from carebook.planner import execute, ground, world_where
from carebook.ui.plan_walk import PlanWalk


@pytest.fixture(scope="module")
def walk():
    domain, problem = baseline("medication")
    graph, task = baseline_plan("medication"), ground(domain, problem)
    run = execute(graph, task, world_where(task, {"person_is_approached": True,
                                                  "is_on mediciness": False}))
    return PlanWalk(graph, run, domain)


@pytest.mark.parametrize("number", [0, 5, -1, 1.5])
def test_a_step_outside_the_run_names_the_valid_steps(walk, number):
    assert len(walk.execution.steps) == 4
    with pytest.raises(ValueError, match=r"this run has steps 1 to 4"):
        walk.show(number)
    with pytest.raises(ValueError, match="steps 1 to 4"):
        walk.describe(number)


def test_show_moves_the_slider_with_the_caption(walk):
    walk.show(4)
    assert walk.slider.value == 4 and walk.caption.value.startswith("<b>Step 4 of 4: ")
    assert walk.caption.value.endswith("Done.</b>")
    walk.show(1)
    assert walk.slider.value == 1 and walk.caption.value.startswith("<b>Step 1 of 4: ")
    assert (walk.slider.min, walk.slider.max) == (walk.play.min, walk.play.max) == (1, 4)


def _every_run(protocol: str):
    domain, problem = baseline(protocol)
    graph, task = baseline_plan(protocol), ground(domain, problem)
    return domain, graph, task, [execute(graph, task, w) for w in task.initial_worlds]


@pytest.mark.parametrize("protocol", ["medication", "wandering"])
def test_every_caption_of_every_run_reads_as_a_caregiver_would(protocol):
    domain, graph, task, runs = _every_run(protocol)
    assert all(run.reached_goal for run in runs)
    ways = {tuple((s.node, s.observed) for s in run.steps): run for run in runs}
    # between them the runs take both branches of every check of the plan
    branches = {(node, seen) for way in ways for node, seen in way if seen is not None}
    checks = {n for n, node in graph.nodes.items() if node.is_sensing}
    assert branches == {(n, seen) for n in checks for seen in (True, False)}
    for run in ways.values():  # one walk per way through the plan
        walk = PlanWalk(graph, run, domain)
        count = len(run.steps)
        world = set(task.describe_world(run.world))
        for number, step in enumerate(run.steps, 1):
            walk.show(number)
            text = walk.describe(number)
            assert walk.slider.value == number and walk.caption.value == f"<b>{text}</b>"
            assert text.startswith(f"Step {number} of {count}: The robot ")
            body = text.split(": ", 1)[1]
            assert "finds that" not in body and not re.search(r"\b(\w+) \1\b", body, re.I)
            sentences = [s for s in re.split(r"(?<=[.”])\s+", body) if s]
            assert all(s[0].isupper() and s.endswith((".", "”.", ")")) for s in sentences), body
            node = graph.nodes[step.node]
            if node.is_sensing:
                # what the caption says was seen is what holds in this world
                assert step.observed == (str(node.observe) in world)
                seen = walk.wording.observation(str(node.observe), step.observed, domain)
                assert f" {seen[:1].upper()}{seen[1:]}." in body
            assert body.endswith(" Done.") == (number == count)


def test_the_picture_is_svg_with_plain_labels_scaled_to_the_output(walk):
    walk.show(2)
    svg = bytes(walk.picture.value).decode("utf-8")
    assert walk.picture.format == "svg+xml" and svg.startswith("<svg")
    assert walk.picture.layout.max_width == "100%" and walk.picture.layout.height == "auto"
    assert "Gives the message" in svg and "notify medicine" not in svg  # plain words drawn
    step = walk.execution.steps[1]
    assert walk.graph.nodes[step.node].action in walk.action.value  # the full action told
