"""The live plan tree beside the 3D view: it follows the episode's log node by node, and
its slider replays plan, 3D frame and sensor timeline together."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from carebook.executive import load_protocol
from carebook.home import PROFILES, Home
from carebook.ui.episode_view import EpisodeView

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def watched():
    person = dataclasses.replace(PROFILES["middle"], follow_reminder=0.0, follow_video=1.0)
    home = Home("default", seed=1, start="21:55", behaviour=person, script="opens_door_2200")
    protocol = load_protocol("wandering", home.layout)
    view = EpisodeView(home)
    result = view.run(protocol)
    yield view, result
    home.close()


def test_the_plan_tree_follows_every_dispatched_node(watched):
    view, result = watched
    assert len(view.graphs) == 1 and view.graphs[0].solved
    nodes = [m.node for m in view.moments if m.kind == "node"]
    assert nodes == [s.node for s in result.steps]
    last_step = [m for m in view.moments if m.kind == "node"][-1]
    assert list(last_step.trail) == [s.node for s in result.steps[:-1]]
    assert "verdict <b>safe</b>" in view.moments[-1].caption
    assert bytes(view.picture.value).startswith(PNG)


def test_the_slider_replays_plan_3d_frame_and_timeline_together(watched):
    view, result = watched
    assert not view.slider.disabled and view.slider.max == len(view.moments) - 1
    video = next(i for i, m in enumerate(view.moments)
                 if m.kind == "node" and "show_video" in m.caption)
    moment = view.show(video)
    assert moment.node == next(s.node for s in result.steps if s.task == "show_video")
    frame = view.frame_at(moment.time)
    t, poses = view.recorder.frames[frame]
    assert abs(t - moment.time) <= view.every
    robot = next(i for i, (_, link, path) in enumerate(view.recorder._paths)
             if path.split("/")[-2:] == ["robot", "-1"])
    first = view.recorder.frames[0][1][robot]
    assert not np.allclose(poses[robot], first)  # the robot has moved since the trigger
    assert bytes(view.timeline.value).startswith(PNG)
    with pytest.raises(ValueError, match="does not exist"):
        view.show(len(view.moments))


def test_the_step_replay_plays_shows_the_clock_and_plain_labels(watched):
    from carebook.home import format_time

    view, _ = watched
    assert not view.play.disabled and view.play.max == view.slider.max
    moment = view.show(1)
    assert view.clock.value == format_time(moment.time)
    labels = view.labels(moment.plan)
    root = view.graphs[moment.plan].root
    assert labels[root] == "Gives the message “Please do not go out at night”"
    assert all("_" not in label for label in labels.values())
