"""People around the robot, tracked over the last laser scans for the local planner.

The DWA of seed 001 §4.1.2 "accounts for dynamic environmental constraints such as
moving obstacles"; a snapshot of laser points treats a walking person as standing still,
so the robot steers into where they will be.  :class:`PeopleTracks` keeps one
constant-velocity Kalman filter per person-sized cluster of unexplained laser returns
(the filter and the clusters of :mod:`carebook.skills.perception.tracking`, §3.3), with
greedy nearest-neighbour association inside the filter's χ² gate; tracks not updated for
``lost_after`` seconds are dropped.  :meth:`PeopleTracks.movers` hands the local planner
each track as ``(x, y, vx, vy, radius)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from carebook.home.robot import LaserScan
from carebook.skills.perception.tracking import (
    GATE,
    LaserOptions,
    PersonTracker,
    TrackerOptions,
    laser_person_candidates,
)


@dataclass(frozen=True)
class PeopleTrackOptions:
    """Clusters, filters and the size handed to the local planner."""

    laser: LaserOptions = field(default_factory=LaserOptions)
    tracker: TrackerOptions = field(default_factory=TrackerOptions)
    radius: float = 0.22  # [m] a tracked person's disc (body radius + tracking error)
    max_tracks: int = 12  # [-] nearest candidates kept per scan


class PeopleTracks:
    """Several people tracked from the laser (see the module docstring)."""

    def __init__(self, static_points: np.ndarray, options: PeopleTrackOptions | None = None
                 ) -> None:
        self.options = options or PeopleTrackOptions()
        self.static_points = np.asarray(static_points, dtype=float).reshape(-1, 2)
        self.tracks: list[PersonTracker] = []

    def reset(self) -> None:
        self.tracks = []

    def step(self, time: float, scan: LaserScan, pose: tuple[float, float, float]
             ) -> np.ndarray:
        """Predict every track to ``time``, fuse this scan's person-sized clusters, and
        return :meth:`movers`."""
        o = self.options
        candidates = laser_person_candidates(scan, pose, self.static_points, o.laser)
        candidates.sort(key=lambda c: float(np.hypot(*(c - np.asarray(pose[:2])))))
        candidates = candidates[: o.max_tracks]
        for track in self.tracks:
            track.predict(time)
        self.tracks = [t for t in self.tracks if t.tracking]
        sigma = o.tracker.laser_sigma
        free = list(range(len(candidates)))
        pairs = sorted((t.gate(candidates[c], sigma), i, c) for i, t in enumerate(self.tracks)
                       for c in free)
        used_tracks: set[int] = set()
        for d2, i, c in pairs:
            if d2 < GATE and i not in used_tracks and c in free:
                self.tracks[i].update(candidates[c], sigma)
                used_tracks.add(i)
                free.remove(c)
        for c in free:  # a new person
            track = PersonTracker(o.tracker)
            track.predict(time)
            track.update(candidates[c], sigma)
            self.tracks.append(track)
        return self.movers()

    def movers(self) -> np.ndarray:
        """``(K, 5)``: ``x, y, vx, vy, radius`` of every live track [m, m/s, m]."""
        rows = [np.r_[t.x, self.options.radius] for t in self.tracks if t.tracking]
        return np.array(rows).reshape(-1, 5)
