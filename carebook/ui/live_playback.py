"""Replaying a recording in the *live* meshcat view from the kernel (issue 16, item 2).

A static page (:meth:`~carebook.ui.meshcat_view.HomeView.show`) carries its own play /
pause, time slider, clock and speed choice in the browser
(:func:`~carebook.ui.playback.playback_bar`).  A live view is served by meshcat's server
and is driven from the kernel instead: :class:`LivePlayback` is an ipywidgets control --
a Play button, a time slider, the simulated clock and a speed choice -- whose slider
sets, through the view's :class:`meshcat.Visualizer`, the transform of every moving body
to where it was recorded at that moment.

Time runs as on the static page: the slider counts animation ticks of
``1 / FRAME_RATE`` s of :class:`~carebook.ui.playback.PlaybackTimeline` time (simulated
seconds, still spells shortened), each recorded sample sits on its keyframe, and a tick
between two samples shows the bodies in between (positions interpolated linearly,
orientations by quaternion slerp, as three.js interpolates the static page's keyframes).
Play advances the slider at ``speed`` times the simulated clock.
"""

from __future__ import annotations

import bisect
import warnings
from typing import TYPE_CHECKING

import ipywidgets as widgets
import numpy as np
from IPython.display import display

with warnings.catch_warnings():  # meshcat imports pyzmq's deprecated eventloop module
    warnings.filterwarnings("ignore", message=r"zmq\.eventloop\.ioloop is deprecated",
                            category=DeprecationWarning)
    import meshcat.transformations as tf

from carebook.home.clock import format_time
from carebook.ui.playback import FRAME_RATE, SPEEDS

if TYPE_CHECKING:
    from carebook.ui.meshcat_view import EpisodeRecorder

TICK_MS = 50  # [ms of wall time] the shortest interval between two Play steps


def between(a: np.ndarray, b: np.ndarray, fraction: float) -> np.ndarray:
    """The homogeneous transform ``fraction`` of the way from ``a`` to ``b``.

    Translation linear, rotation by spherical linear interpolation of the unit
    quaternions (the shorter way round); ``fraction`` 0 gives ``a``, 1 gives ``b``.
    """
    if fraction <= 0.0:
        return a
    if fraction >= 1.0:
        return b
    q = tf.quaternion_slerp(tf.quaternion_from_matrix(a, isprecise=True),
                            tf.quaternion_from_matrix(b, isprecise=True), fraction)
    out = tf.quaternion_matrix(q)
    out[:3, 3] = (1.0 - fraction) * a[:3, 3] + fraction * b[:3, 3]
    return out


def play_pace(speed: float) -> tuple[int, int]:
    """``(step, interval)`` of the Play widget for ``speed`` times the simulated clock.

    Each Play step moves the slider ``step`` ticks (``step / FRAME_RATE`` animation
    seconds) and comes every ``interval = 1000 * step / (FRAME_RATE * speed)`` ms of wall
    time; ``step`` grows with the speed so that the kernel gets about one step per
    :data:`TICK_MS` at most.

    Raises
    ------
    ValueError
        If ``speed`` is not positive.
    """
    if speed <= 0:
        raise ValueError(f"the speed ({speed}) must be positive")
    step = max(1, round(speed * FRAME_RATE * TICK_MS / 1000))
    return step, max(1, round(1000 * step / (FRAME_RATE * speed)))


class LivePlayback:
    """Play / pause, time slider, clock and speed for a finished recording.

    Parameters
    ----------
    recorder
        A finished :class:`~carebook.ui.meshcat_view.EpisodeRecorder` (its view may be
        live or static: the slider sets the transforms through the view's visualizer).
    speed
        The speed factor to start at; by default the recorder's.
    height
        Height of the viewer when the control is displayed with it [px].

    Attributes
    ----------
    play, slider, clock, speed
        The widgets: Play (linked to the slider), the time slider in ticks, the clock
        label (``HH:MM:SS`` of the sample shown) and the speed choice.
    widget
        The four in one row.
    """

    def __init__(self, recorder: EpisodeRecorder, speed: float | None = None,
                 height: int = 450) -> None:
        if recorder.timeline is None or not recorder.frames:
            raise ValueError("the recording is not finished: call recorder.finish() first")
        self.recorder, self.view, self.height = recorder, recorder.view, height
        self.timeline = recorder.timeline
        self.keyframes = self.timeline.frames()
        start = float(speed if speed is not None else self.timeline.speed)
        step, interval = play_pace(start)
        last = self.keyframes[-1]
        self.play = widgets.Play(value=0, min=0, max=last, step=step, interval=interval,
                                 description="play", show_repeat=False)
        self.slider = widgets.IntSlider(value=0, min=0, max=last, readout=False,
                                        description="time", continuous_update=True,
                                        layout=widgets.Layout(flex="1"))
        self.clock = widgets.Label(format_time(self.timeline.clock[0]))
        self.speed = widgets.Dropdown(
            options=[(f"{s:g}×", s) for s in sorted({*SPEEDS, start})], value=start,
            description="speed", layout=widgets.Layout(width="11em"))
        widgets.link((self.play, "value"), (self.slider, "value"))
        self.slider.observe(lambda change: self.seek(change["new"]), names="value")
        self.speed.observe(lambda change: self.set_speed(change["new"]), names="value")
        self.widget = widgets.HBox([self.play, self.slider, self.clock, self.speed])
        self.shown: int | None = None  # the tick the bodies were last set to
        self.seek(0)

    def poses_at(self, tick: int) -> list[np.ndarray]:
        """Every moving body's transform at animation ``tick`` (between two samples:
        interpolated, see :func:`between`)."""
        k = bisect.bisect_right(self.keyframes, tick) - 1
        frames = self.recorder.frames
        if k < 0:
            return list(frames[0][1])
        if k >= len(frames) - 1:
            return list(frames[-1][1])
        a, b = self.keyframes[k], self.keyframes[k + 1]
        fraction = (tick - a) / (b - a)
        return [between(p, q, fraction)
                for p, q in zip(frames[k][1], frames[k + 1][1], strict=True)]

    def clock_at(self, tick: int) -> str:
        """The simulated clock of the sample shown at ``tick``, as ``HH:MM:SS``."""
        return format_time(self.timeline.clock_at(tick / FRAME_RATE))

    def seek(self, tick: int) -> None:
        """Put every moving body where it was at animation ``tick`` and show the clock.

        Raises
        ------
        ValueError
            If ``tick`` is outside the recording (0 to the last keyframe).
        """
        if not 0 <= tick <= self.keyframes[-1]:
            raise ValueError(f"tick {tick} is outside the recording: 0 to "
                             f"{self.keyframes[-1]}")
        root = self.view.root
        for (_, _, path), pose in zip(self.recorder.paths, self.poses_at(tick), strict=True):
            root[path].set_transform(pose)
        self.clock.value = self.clock_at(tick)
        self.shown = tick

    def set_speed(self, speed: float) -> None:
        """Play at ``speed`` times the simulated clock from now on."""
        self.play.step, self.play.interval = play_pace(speed)

    def _ipython_display_(self) -> None:
        """The live viewer (a static view: its page) with the control under it."""
        view = self.view
        display(view.vis.jupyter_cell(height=self.height) if view.window is None
                else view.show(self.height))
        display(self.widget)
