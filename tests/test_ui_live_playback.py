"""The live meshcat view replays a recording from the kernel (issue 16, item 2): its time
slider and Play button set every moving body's transform to where it was recorded, the
clock shows the sample's simulated time, and the speed choice sets the pace."""

from __future__ import annotations

import base64
import re

import numpy as np
import pytest
import umsgpack

from carebook.home import Home, format_time
from carebook.ui.live_playback import LivePlayback, between, play_pace
from carebook.ui.meshcat_view import EpisodeRecorder, HomeView, StaticWindow
from carebook.ui.playback import FRAME_RATE


def _matrix(flat) -> np.ndarray:
    return np.asarray(flat, dtype=float).reshape(4, 4).T  # meshcat sends column-major


def held(window: StaticWindow, path: str) -> np.ndarray:
    """The transform the scene (meshcat's window) holds for ``path`` now."""
    return _matrix(umsgpack.unpackb(window.nodes[f"/meshcat/home/{path}"]["transform"])["matrix"])


@pytest.fixture(scope="module")
def recorded():
    with Home("default", seed=7, start="21:58", script="opens_door_2200") as home:
        view = HomeView(home)
        recorder = EpisodeRecorder(view, every=1.0, speed=2.0)
        home.advance(40)
        recorder.finish()
        yield view, recorder


def _moving(recorder, k: int) -> int | None:
    """A link whose recorded pose at sample ``k`` differs from the one before it."""
    return next((i for i, (a, b) in enumerate(zip(recorder.frames[k - 1][1],
                                                  recorder.frames[k][1], strict=True))
                 if not np.allclose(a[:3, 3], b[:3, 3], atol=1e-3)), None)


def test_moving_the_slider_sets_every_body_to_its_recorded_pose(recorded) -> None:
    view, recorder = recorded
    assert view.recording is recorder  # finish() hands the recording to its view
    player = LivePlayback(recorder)
    assert player.slider.max == player.play.max == recorder.timeline.frames()[-1]
    k = next(k for k in range(len(recorder.frames) // 3, len(recorder.frames))
             if _moving(recorder, k) is not None)
    moving = _moving(recorder, k)
    before = held(view.window, recorder.paths[moving][2])
    assert np.allclose(before, recorder.frames[0][1][moving])  # it opens on the start
    player.slider.value = player.keyframes[k]
    for (_, _, path), pose in zip(recorder.paths, recorder.frames[k][1], strict=True):
        assert np.allclose(held(view.window, path), pose)
    assert not np.allclose(held(view.window, recorder.paths[moving][2]), before)
    assert player.clock.value == format_time(recorder.frames[k][0])
    assert player.clock.value != format_time(recorder.frames[0][0])


def test_between_two_samples_the_bodies_are_on_the_way(recorded) -> None:
    view, recorder = recorded
    player = LivePlayback(recorder)
    k = next(k for k in range(1, len(recorder.frames))
             if player.keyframes[k] - player.keyframes[k - 1] >= 2
             and _moving(recorder, k) is not None)
    moving = _moving(recorder, k)
    a, b = recorder.frames[k - 1][1][moving], recorder.frames[k][1][moving]
    first, last = player.keyframes[k - 1], player.keyframes[k]
    mid = (first + last) // 2
    player.play.value = mid  # Play drives the slider, the slider the scene
    assert player.slider.value == mid and player.shown == mid
    shown = held(view.window, recorder.paths[moving][2])
    fraction = (mid - first) / (last - first)
    assert 0 < fraction < 1
    assert np.allclose(shown[:3, 3], a[:3, 3] + fraction * (b[:3, 3] - a[:3, 3]))
    assert np.allclose(shown[:3, :3] @ shown[:3, :3].T, np.eye(3))  # still a rotation


def test_the_speed_choice_sets_the_pace_of_play(recorded) -> None:
    _, recorder = recorded
    player = LivePlayback(recorder)
    assert player.speed.value == 2.0  # the recorder's speed
    for speed in (0.5, 1.0, 5.0, 10.0):
        player.speed.value = speed
        animation_s = player.play.step / FRAME_RATE
        wall_s = player.play.interval / 1000
        assert animation_s / wall_s == pytest.approx(speed, rel=0.05)
        assert player.play.interval >= 40  # the kernel is not flooded
    with pytest.raises(ValueError, match="positive"):
        play_pace(0.0)


def test_bad_ticks_and_unfinished_recordings_are_refused(recorded) -> None:
    view, recorder = recorded
    player = LivePlayback(recorder)
    with pytest.raises(ValueError, match="outside the recording"):
        player.seek(player.keyframes[-1] + 1)
    fresh = EpisodeRecorder(view, every=1.0)
    fresh._stop()
    with pytest.raises(ValueError, match="not finished"):
        LivePlayback(fresh)


def test_between_interpolates_position_and_turns_the_short_way() -> None:
    import meshcat.transformations as tf

    a = tf.rotation_matrix(0.0, [0, 0, 1])
    b = tf.rotation_matrix(np.pi / 2, [0, 0, 1])
    b[:3, 3] = (2.0, 0.0, 0.0)
    half = between(a, b, 0.5)
    assert np.allclose(half[:3, 3], (1.0, 0.0, 0.0))
    assert np.allclose(half[:3, :3], tf.rotation_matrix(np.pi / 4, [0, 0, 1])[:3, :3])
    assert between(a, b, 0.0) is a and between(a, b, 1.0) is b


BLOB = re.compile(r'"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)"')


def test_a_live_view_served_by_meshcat_carries_the_slider() -> None:
    with Home("default", seed=7, start="21:58", script="opens_door_2200") as home:
        view = HomeView(home, live=True)
        try:
            recorder = EpisodeRecorder(view, every=1.0)
            home.advance(15)
            recorder.finish()
            player = view.jupyter_cell()
            assert isinstance(player, LivePlayback)
            k = len(recorder.frames) - 1
            player.slider.value = player.keyframes[k]
            # the server's own scene now holds the recorded pose of the person
            person = next(i for i, (body, _, _) in enumerate(recorder.paths)
                          if body == "person")
            path = f"/meshcat/home/{recorder.paths[person][2]}"
            scene = [umsgpack.unpackb(base64.b64decode(b))
                     for b in BLOB.findall(view.vis.static_html())]
            held = [_matrix(c["matrix"]) for c in scene
                    if c.get("type") == "set_transform" and c.get("path") == path]
            assert held and np.allclose(held[-1], recorder.frames[k][1][person])
        finally:
            view.close()


def test_a_live_episode_view_gets_the_replay_control_after_the_episode() -> None:
    import dataclasses

    from carebook.executive import load_protocol
    from carebook.home import PROFILES
    from carebook.ui.episode_view import EpisodeView

    person = dataclasses.replace(PROFILES["middle"], follow_reminder=0.0, follow_video=1.0)
    with Home("default", seed=1, start="21:55", behaviour=person,
              script="opens_door_2200") as home:
        view = EpisodeView(home, live=True, every=2.0)
        try:
            assert view.playback is None  # nothing recorded yet
            view.run(load_protocol("wandering", home.layout))
            player = view.playback
            assert player is not None and player.widget in view.widget.children
            assert player.recorder is view.recorder and player.height == 420
            robot = next(i for i, (body, link, _) in enumerate(view.recorder.paths)
                         if body == "robot" and link == -1)
            frames = view.recorder.frames
            k = next(k for k in range(len(frames) // 2, 0, -1)
                     if not np.allclose(frames[k][1][robot], frames[-1][1][robot])
                     and not np.allclose(frames[k][1][robot], frames[0][1][robot]))
            player.slider.value = player.keyframes[k]  # back to where the robot was then
            path = f"/meshcat/home/{view.recorder.paths[robot][2]}"
            scene = [umsgpack.unpackb(base64.b64decode(b))
                     for b in BLOB.findall(view.view.vis.static_html())]
            held = [_matrix(c["matrix"]) for c in scene
                    if c.get("type") == "set_transform" and c.get("path") == path]
            assert np.allclose(held[-1], frames[k][1][robot])
        finally:
            view.view.close()
