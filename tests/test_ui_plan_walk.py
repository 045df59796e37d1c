"""The live plan walk: a step that does not exist is a clear error; the slider follows."""

from __future__ import annotations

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


@pytest.mark.parametrize("index", [4, -1, 1.5])
def test_a_step_outside_the_run_names_the_valid_steps(walk, index):
    assert len(walk.execution.steps) == 4
    with pytest.raises(ValueError, match=r"this run has steps 0 to 3 \(0-based\)"):
        walk.show(index)
    with pytest.raises(ValueError, match="steps 0 to 3"):
        walk.describe(index)


def test_show_moves_the_slider_with_the_caption(walk):
    walk.show(3)
    assert walk.slider.value == 3 and walk.caption.value.startswith("<b>4. ")
    assert walk.caption.value.endswith("Done.</b>")
    walk.show(0)
    assert walk.slider.value == 0 and walk.caption.value.startswith("<b>1. ")
