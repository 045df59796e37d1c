"""The live plan tree beside the 3D view, and one slider that replays the episode.

:class:`EpisodeView` runs an episode in the kernel (:func:`carebook.executive.run_episode`)
and listens to its log: when the executive plans, the plan graph appears; when it
dispatches a node, the node is outlined and the way taken so far turns red
(:func:`~carebook.ui.plan_figure.draw_plan`), with the task, its outcome and the time
underneath -- seed 000's dispatcher walking the plan.  Beside it is the meshcat view of
the home (:mod:`~carebook.ui.meshcat_view`): with ``live=True`` the meshcat server
follows the robot and the person while the episode runs (JupyterLab); otherwise the
static export carries the recorded episode as an animation (notebooks under test,
reports), with its own play / pause, time slider, simulated clock and speed under the
view (:mod:`~carebook.ui.playback`); a live view gets the same control from the kernel
after the episode (:class:`~carebook.ui.live_playback.LivePlayback`).  After the
episode a play button and one slider replay the log step by step, the simulated clock
of the step beside them: the plan at that step, the robot and the person where they
were then, and the sensor timeline up to that moment move together.  Plan boxes carry
short plain labels (the protocol's wording); the caption names the full task.
"""

from __future__ import annotations

import io
from dataclasses import dataclass

import ipywidgets as widgets
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import display

from carebook.home.clock import format_time
from carebook.planner import PlanGraph
from carebook.planner.wording import Wording
from carebook.tasks.log import EpisodeLog
from carebook.ui.live_playback import LivePlayback
from carebook.ui.meshcat_view import EpisodeRecorder, HomeView
from carebook.ui.plan_figure import draw_plan
from carebook.ui.timeline import plot_sensor_timeline


@dataclass(frozen=True)
class Moment:
    """The plan view after one logged event: which plan, which node, the way so far."""

    kind: str  # the log event: plan, node, outcome or verdict
    time: float
    plan: int  # index into EpisodeView.graphs
    node: str | None
    trail: tuple[str, ...]
    caption: str


class EpisodeView:
    """Run an episode with its plan tree and 3D view updating (module docstring).

    Parameters
    ----------
    home
        The simulated home the episode runs in.
    live
        Use the live meshcat server (JupyterLab) instead of the static export.
    every
        Seconds of simulated time between two recorded 3D frames.
    speed
        The 3D replay's speed factor (1.0: as fast as the simulated clock).
    interval
        Milliseconds per logged step when the step replay plays.
    """

    def __init__(self, home, *, live: bool = False, every: float = 0.5, speed: float = 1.0,
                 interval: int = 1500) -> None:
        self.home, self.live, self.every, self.speed = home, live, every, speed
        self.domain = None  # the protocol's domain, for the plan's plain labels
        self._labels: dict[int, dict[str, str]] = {}
        self.view = HomeView(home, live=live)
        self.view.set_camera("overview")
        self.log = EpisodeLog(lambda: home.clock.now)
        self.graphs: list[PlanGraph] = []
        self.moments: list[Moment] = []
        self.recorder: EpisodeRecorder | None = None
        self.result = None
        self._node: str | None = None
        self._trail: list[str] = []
        self.caption = widgets.HTML("<i>waiting for the trigger ...</i>")
        self.picture = widgets.Image(format="png")
        self.scene = widgets.Output()
        self.timeline = widgets.Image(format="png")
        self.slider = widgets.IntSlider(value=0, min=0, max=0, description="step",
                                        disabled=True, continuous_update=False)
        self.play = widgets.Play(value=0, min=0, max=0, interval=interval, disabled=True,
                                 description="replay")
        widgets.jslink((self.play, "value"), (self.slider, "value"))
        self.clock = widgets.Label("--:--:--")
        self.slider.observe(lambda change: self.show(change["new"]), names="value")
        plan = widgets.VBox([self.caption, self.picture], layout=widgets.Layout(width="50%"))
        self.widget = widgets.VBox([widgets.HBox([plan, self.scene]),
                                    widgets.HBox([self.play, self.slider, self.clock]),
                                    self.timeline])
        self.playback: LivePlayback | None = None  # a live view's replay of the 3D frames
        if live:  # the server's view follows the episode from the start
            with self.scene:
                display(self.view.vis.jupyter_cell(height=420))
        self.log.listen(self._event)

    # -- running ------------------------------------------------------------------------
    def run(self, protocol, **options):
        """Run one episode of ``protocol`` (keyword options of ``run_episode``)."""
        from carebook.executive import run_episode

        def start(home) -> None:
            self.recorder = EpisodeRecorder(self.view, every=self.every, speed=self.speed)

        self.domain = getattr(protocol, "domain", None)
        self.result = run_episode(protocol, self.home, log=self.log, on_trigger=start,
                                  **options)
        if self.recorder is not None:
            self.recorder.finish(play=False)
            if self.live and self.recorder.frames:
                self.playback = LivePlayback(self.recorder, height=420)
                self.widget.children = (*self.widget.children, self.playback.widget)
        if self.moments:
            self.slider.max = self.play.max = len(self.moments) - 1
            self.slider.disabled = self.play.disabled = False
            self.slider.value = len(self.moments) - 1  # shows the last step
            if self.slider.max == 0:
                self.show(0)
        else:
            self._show_scene()
        return self.result

    def _event(self, event: dict) -> None:
        kind = event["event"]
        if kind == "plan" and event["status"] == "solved":
            self.graphs.append(PlanGraph.from_json(event["graph"]))
            self._node, self._trail = None, []
            words = "planned" if event["why"] == "start" else f"re-planned ({event['why']})"
            self._moment(kind, event["t"], f"{format_time(event['t'])} {words}")
        elif kind == "node":
            if self._node is not None:
                self._trail.append(self._node)
            self._node = event["node"]
            args = " ".join(event["args"])
            self._moment(kind, event["t"], f"{format_time(event['t'])} {event['task']} {args}")
        elif kind == "outcome" and self.moments:
            last = self.moments[-1]
            self._moment(kind, event["t"], f"{last.caption} &rarr; <b>{event['symbol']}</b>: "
                         f"{event['reason']}")
        elif kind == "verdict":
            self._moment(kind, event["t"], f"{format_time(event['t'])} verdict "
                         f"<b>{event['kind']}</b>: {event['reason']}")
        else:
            return
        if self.live and kind in ("node", "outcome"):
            self.view.update()
        self._draw(self.moments[-1], figure=kind != "outcome")  # an outcome: words only

    def _moment(self, kind: str, time: float, caption: str) -> None:
        self.moments.append(Moment(kind, time, len(self.graphs) - 1, self._node,
                                   tuple(self._trail), caption))

    # -- showing -------------------------------------------------------------------------
    def labels(self, plan: int) -> dict[str, str] | None:
        """Short plain labels of plan ``plan``'s nodes (None until the domain is known)."""
        if self.domain is None:
            return None
        if plan not in self._labels:
            self._labels[plan] = Wording.load().labels(self.graphs[plan], self.domain)
        return self._labels[plan]

    def _draw(self, moment: Moment, figure: bool = True) -> None:
        self.caption.value = moment.caption
        self.clock.value = format_time(moment.time)
        if moment.plan < 0 or not figure:
            return
        fig = draw_plan(self.graphs[moment.plan], current=moment.node, trail=moment.trail,
                        labels=self.labels(moment.plan))
        self.picture.value = _png(fig)

    def _show_scene(self) -> None:
        self.scene.clear_output()
        with self.scene:
            display(self.view.jupyter_cell(height=420))

    def frame_at(self, time: float) -> int | None:
        """Index of the recorded 3D frame nearest ``time`` (``None``: nothing recorded)."""
        if self.recorder is None or not self.recorder.frames:
            return None
        times = np.array([t for t, _ in self.recorder.frames])
        return int(np.argmin(np.abs(times - time)))

    def show(self, index: int) -> Moment:
        """Replay step ``index`` of the log: plan, 3D frame and sensor timeline."""
        if not 0 <= index < len(self.moments):
            raise ValueError(f"step {index} does not exist: 0 to {len(self.moments) - 1}")
        moment = self.moments[index]
        self._draw(moment)
        frame = self.frame_at(moment.time)
        if frame is not None:
            _, poses = self.recorder.frames[frame]
            for (_, _, path), pose in zip(self.recorder._paths, poses, strict=True):
                self.view.root[path].set_transform(pose)
            if not self.live and self.result is not None:
                self._show_scene()
        start = self.result.start if self.result is not None else moment.time - 60
        ax = plot_sensor_timeline(self.home.hub.events_since(start), start,
                                  max(moment.time, start + 1.0))
        ax.axvline(moment.time, color="tab:green", lw=1.5)
        self.timeline.value = _png(ax.figure)
        return moment

    def _ipython_display_(self) -> None:
        display(self.widget)


def _png(fig) -> bytes:
    out = io.BytesIO()
    fig.savefig(out, format="png", dpi=80)
    plt.close(fig)
    return out.getvalue()
