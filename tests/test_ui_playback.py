"""Replays a person can follow (issue 16, item 2): the recorded animation runs at the
simulated clock's pace times a chosen speed, waits for its play button, and the static
page carries play / pause, a time slider and the clock."""

from __future__ import annotations

import pytest
import umsgpack

from carebook.home import Home, format_time
from carebook.ui.meshcat_view import EpisodeRecorder, HomeView
from carebook.ui.playback import FRAME_RATE, playback_timeline


def test_a_still_spell_is_shortened_and_motion_keeps_the_clocks_pace() -> None:
    # samples every 0.5 s while moving, then the clock jumps 300 s over a still spell
    clock = [100.0, 100.5, 101.0, 401.0, 401.5]
    timeline = playback_timeline(clock, every=0.5, speed=2.0)
    assert timeline.times == (0.0, 0.5, 1.0, 1.5, 2.0)
    assert timeline.duration == 2.0 and timeline.speed == 2.0
    assert timeline.frames() == [0, 10, 20, 30, 40]  # at FRAME_RATE 20 per second
    assert timeline.clock_at(1.2) == 101.0 and timeline.clock_at(1.5) == 401.0


def test_keyframes_never_collide_and_bad_timelines_are_refused() -> None:
    timeline = playback_timeline([0.0, 0.01, 0.02], every=0.5)
    frames = timeline.frames()
    assert frames == sorted(set(frames))
    with pytest.raises(ValueError, match="backwards"):
        playback_timeline([5.0, 4.0], every=0.5)
    with pytest.raises(ValueError, match="positive"):
        playback_timeline([0.0], every=0.5, speed=0.0)


@pytest.fixture(scope="module")
def recorded():
    with Home("default", seed=7, start="21:58", script="opens_door_2200") as home:
        view = HomeView(home)
        recorder = EpisodeRecorder(view, every=1.0, speed=2.0)
        home.advance(90)
        recorder.finish()
        yield view, recorder


def test_the_animation_waits_for_play_and_lasts_as_long_as_the_walk(recorded) -> None:
    view, recorder = recorded
    command = umsgpack.unpackb(view.window.animation)
    assert command["options"]["play"] is False  # no racing through once at load
    clip = command["animations"][0]["clip"]
    assert clip["fps"] == FRAME_RATE
    last_key = max(key["time"] for track in clip["tracks"] for key in track["keys"])
    walked = recorder.frames[-1][0] - recorder.frames[0][0]
    # one animation second per simulated second while moving (the speed factor is the
    # page's, not baked into the keyframes): not 5x faster than the home's clock
    assert last_key / FRAME_RATE == pytest.approx(recorder.timeline.duration)
    clock, times = recorder.timeline.clock, recorder.timeline.times
    paced = [(b - a, d - c) for a, b, c, d in zip(clock, clock[1:], times, times[1:], strict=False)
             if b - a <= recorder.every + 1e-9]
    assert len(paced) >= 3 and all(abs(real - shown) < 1e-9 for real, shown in paced)
    assert recorder.timeline.duration < walked  # the still spells are shortened


def test_the_static_page_has_play_pause_a_time_slider_the_clock_and_speeds(recorded) -> None:
    view, recorder = recorded
    page = view.static_html()
    for control in ('id="carebook-play"', 'id="carebook-time" type="range"',
                    'id="carebook-clock"', 'id="carebook-speed"'):
        assert control in page
    assert '<option value="2" selected>' in page  # the recorder's speed is chosen
    assert "viewer.animator" in page and page.index("carebook-playback") > page.index(
        "scene loaded")  # the control drives the animation loaded before it
    start = format_time(recorder.frames[0][0])
    assert start == "21:58:00" and str(recorder.frames[-1][0]) in page  # the clock's data


def test_a_page_without_a_recording_has_no_playback_bar() -> None:
    with Home("default", seed=7) as home:
        assert "carebook-playback" not in HomeView(home).static_html()
