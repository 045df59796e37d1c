"""Watching the medication intake: the perception loop of seed 001 §3.2–3.3.

Once the robot is parked where it sees the supporting surface, :class:`IntakeWatcher`
runs, at :attr:`WatchOptions.rate`, the whole chain on the robot's own sensors:

RGB-D frame (with :class:`~carebook.skills.perception.camera.DepthNoise`) and laser scan
→ skeleton (:mod:`~carebook.skills.perception.skeleton`) → the person tracked
(:mod:`~carebook.skills.perception.tracking`) → the person masked out of the object
monitor (:mod:`~carebook.skills.perception.monitor`) → the skeleton's action, the
objects' labels and the hand's proximity to them → the triplets of
:mod:`~carebook.skills.perception.activity`.

Every frame is recorded with the simulation's truth beside it (which objects rest on the
surface, where the person is), so a :class:`WatchReport` can be scored
(:mod:`carebook.bench.perception`) and drawn (:mod:`carebook.ui.perception_plots`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from carebook.skills.perception.activity import IntakeRecogniser, Sighting
from carebook.skills.perception.camera import DepthNoise, RgbdFrame, capture, clear_view, look_at
from carebook.skills.perception.monitor import (
    PRESENT,
    MonitorEvent,
    MonitorOptions,
    ObjectMonitor,
)
from carebook.skills.perception.pose import Detection, models_from_map
from carebook.skills.perception.skeleton import (
    SkeletonOptions,
    classify_action,
    observe_skeleton,
    person_mask,
)
from carebook.skills.perception.tracking import PersonTracker, laser_person_candidates
from carebook.skills.perception.workspace import Workspace

if TYPE_CHECKING:
    from carebook.home import Home


@dataclass(frozen=True)
class WatchOptions:
    """Rate, sensor noise and thresholds of the perception loop."""

    rate: float = 4.0  # [Hz] frames per second
    noise: bool = True  # add the RGB-D sensor's noise
    look_height: float = 0.25  # [m] above the surface the camera aims at
    monitor: MonitorOptions = field(default_factory=MonitorOptions)
    skeleton: SkeletonOptions = field(default_factory=SkeletonOptions)


@dataclass(frozen=True)
class FrameRecord:
    """What the robot perceived in one frame, and the truth beside it."""

    time: float
    labels: dict[str, str]
    occupancy: dict[str, float | None]
    action: str | None
    hand: tuple[float, float, float] | None
    person: tuple[float, float] | None  # tracked (x, y)
    person_source: str
    new_triplets: tuple[str, ...]
    true_labels: dict[str, str]
    true_person: tuple[float, float]


@dataclass(frozen=True)
class WatchReport:
    """The outcome of watching: triplets seen and missing, and every frame."""

    surface: str
    positive: bool
    seen: list[Sighting]
    missing: list[str]
    frames: list[FrameRecord]
    events: list[MonitorEvent]
    detections: dict[str, Detection]


class IntakeWatcher:
    """The perception loop over one home and one supporting surface.

    Parameters
    ----------
    home
        The home; its robot must already be parked in view of ``surface``.
    surface
        The large object whose supporting surface is monitored.
    seed
        Seeds the sensor noise (frame ``k`` draws from ``(seed, k)``).
    """

    def __init__(self, home: Home, surface: str = "kitchen_table", seed: int = 0,
                 options: WatchOptions | None = None) -> None:
        self.home, self.surface = home, surface
        self.options = o = options or WatchOptions()
        self.noise = DepthNoise(seed) if o.noise else None
        self.workspace = Workspace.from_map(home.semantic_map, surface)
        self.models = models_from_map(home.semantic_map)
        self.monitor = ObjectMonitor(self.workspace, self.models, o.monitor)
        self.tracker = PersonTracker()
        self.recogniser = IntakeRecogniser()
        self.frames: list[FrameRecord] = []
        self.detections: dict[str, Detection] = {}
        self.body_ids = (home.bodies["person"],)
        self.hand_ids = (home.bodies["person_hand"],)
        grid = home.occupancy_grid(margin=0.0)
        iy, ix = np.nonzero(grid.grid)
        self.static_points = np.column_stack([grid.origin[0] + (ix + 0.5) * grid.resolution,
                                              grid.origin[1] + (iy + 0.5) * grid.resolution])
        self._count = 0
        self.started = False
        self.last_frame: RgbdFrame | None = None

    # -- the loop ----------------------------------------------------------------------------
    def start(self, aim: np.ndarray | None = None) -> dict[str, Detection]:
        """Point the head at the surface (or at the world point ``aim``: where an object
        is expected on a surface longer than the camera sees from close by), detect the
        objects and start the monitor."""
        robot = self.home.robot
        clear_view(robot)
        if aim is None:
            centre = self.workspace.outline.mean(axis=0)
            aim = np.r_[centre, self.workspace.z0 + self.options.look_height]
        look_at(robot, np.asarray(aim, dtype=float))
        frame = self._capture()
        exclude = self._exclude(frame, None)
        self.monitor.start(frame, exclude)
        self.started = True
        self.detections = {n: t.detection for n, t in self.monitor.tracks.items()}
        return dict(self.detections)

    def step(self) -> FrameRecord:
        """Perceive one frame now."""
        home, o = self.home, self.options
        frame = self._capture()
        skeleton = observe_skeleton(frame, self.body_ids, self.hand_ids, o.skeleton)
        scan = home.robot.laser_scan(home.clock.now)
        laser = laser_person_candidates(scan, home.robot.base_pose(), self.static_points)
        estimate = self.tracker.step(frame.time,
                                     None if skeleton is None else skeleton.position,
                                     laser, None if skeleton is None else float(
                                         skeleton.head[2]))
        state = self.monitor.update(frame, self._exclude(frame, skeleton))
        action = classify_action(skeleton, o.skeleton)
        hand = None if skeleton is None else skeleton.hand
        new = self.recogniser.observe(frame.time, action, state.labels, hand, state.poses)
        record = FrameRecord(
            frame.time, state.labels, state.occupancy, action,
            None if hand is None else tuple(float(v) for v in hand),
            None if estimate is None else (estimate.x, estimate.y),
            "none" if estimate is None else estimate.source, tuple(str(t) for t in new),
            self._true_labels(), tuple(float(v) for v in home.person.position))
        self.frames.append(record)
        return record

    def watch(self, seconds: float, stop_when_positive: bool = True) -> WatchReport:
        """Advance the home and perceive at the loop's rate for up to ``seconds``."""
        if not self.started:
            self.start()
        dt = 1.0 / self.options.rate
        end = self.home.clock.now + seconds
        while self.home.clock.now < end - 1e-9:
            self.home.advance(min(dt, end - self.home.clock.now))
            self.step()
            if stop_when_positive and self.recogniser.positive:
                break
        return self.report()

    def report(self) -> WatchReport:
        r = self.recogniser
        return WatchReport(self.surface, r.positive, list(r.sightings),
                           [str(t) for t in r.missing], list(self.frames),
                           list(self.monitor.events), dict(self.detections))

    # -- pieces ------------------------------------------------------------------------------
    def _capture(self) -> RgbdFrame:
        frame = capture(self.home, self.noise, self._count)
        self._count += 1
        self.last_frame = frame
        return frame

    def _exclude(self, frame: RgbdFrame, skeleton: object) -> np.ndarray:
        """The robot's own body and the person (with a ball around the hand)."""
        own = frame.image.segmentation == self.home.bodies["robot"]
        return own | person_mask(frame, self.body_ids, skeleton, self.options.skeleton)

    def _true_labels(self) -> dict[str, str]:
        """The truth: an object is present when it rests in the workspace, not in a hand."""
        out = {}
        for name in self.models:
            held = self.home.person.holding == name
            inside = bool(self.workspace.contains(
                self.home.object_position(name)[None] + [0, 0, 0.01])[0])
            out[name] = PRESENT if inside and not held else "not_present"
        return out
