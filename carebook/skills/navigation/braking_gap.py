"""How close the robot comes to obstacle points while it brakes, for every velocity.

The clearance test of the local planner (:mod:`~.dwa`, issue 18) asks, for each velocity
sample of the dynamic window, how near the robot's floor polygon comes to the obstacle
points on its arc up to its stopping time — the "admissible velocities" of Fox, Burgard
and Thrun (IEEE RAM 4(1) 1997, §III-B) kept a clearance away, as seed 001 §4.1.2 prunes
``V_admissible``.  Intersecting a grown polygon with every point's circle for every
sample (a second exact time to collision) doubles the cost of a control period; but a
braking arc is short (at most ~0.6 s), so most pairs of sample and point cannot matter:

* in the robot's frame a point at ``p`` moves, while the robot drives ``(v, ω)`` for
  ``t``, by at most ``(|v| + |ω|·|p|)·t``, so its distance to the polygon changes by at
  most that much — a pair whose gap now, less that bound, is still above the threshold
  is settled without looking;
* the remaining pairs (in practice a few per cent) are measured exactly
  (:func:`~.clearance.polygon_distance` of the point in the robot's frame) at
  :data:`POSES` poses evenly spaced along the arc up to its stopping time.

Numpy over the kept pairs only; no loop over velocities or points.
"""

from __future__ import annotations

import numpy as np

from carebook.skills.navigation.clearance import polygon_distance

POSES = 5  # [-] poses per arc, evenly spaced in (0, stopping time]


def arc_pose_grid(v: np.ndarray, w: np.ndarray, times: np.ndarray) -> np.ndarray:
    """``(..., 3)`` poses after driving ``(v, ω)`` for ``times`` [s] (exact arcs;
    straight lines where ``ω ≈ 0``); ``v``, ``w`` and ``times`` broadcast together."""
    v, w, times = np.broadcast_arrays(np.asarray(v, float), np.asarray(w, float),
                                      np.asarray(times, float))
    theta = w * times
    turning = np.abs(w) > 1e-9
    safe_w = np.where(turning, w, 1.0)
    x = np.where(turning, v / safe_w * np.sin(theta), v * times)
    y = np.where(turning, v / safe_w * (1.0 - np.cos(theta)), 0.0)
    return np.stack([x, y, theta], axis=-1)


def braking_gaps(polygon: np.ndarray, points: np.ndarray, v: np.ndarray, w: np.ndarray,
                 stopping: np.ndarray, threshold: float) -> np.ndarray:
    """Smallest gap [m] between the polygon and the points over each sample's arc up to
    its stopping time — exact wherever it is below ``threshold``.

    Parameters
    ----------
    polygon
        ``(E, 2)`` the robot's convex CCW floor polygon, robot frame [m].
    points
        ``(P, 2)`` obstacle points in the robot's frame [m].
    v, w, stopping
        ``(S,)`` velocity samples [m/s, rad/s] and the time [s] each needs to stop.
    threshold
        The gap [m] the caller compares with: pairs that cannot come below it are
        not measured.

    Returns
    -------
    numpy.ndarray
        ``(S,)`` the smallest gap at :data:`POSES` poses of each arc over the points that
        could come within ``threshold``; ``inf`` when none could.
    """
    v, w = np.asarray(v, dtype=float), np.asarray(w, dtype=float)
    stopping = np.broadcast_to(np.asarray(stopping, dtype=float), v.shape)
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    gaps = np.full(v.shape, np.inf)
    if len(points) == 0 or v.size == 0:
        return gaps
    now = polygon_distance(points, polygon)  # (P,)
    radius = np.hypot(points[:, 0], points[:, 1])
    travel = (np.abs(v)[:, None] + np.abs(w)[:, None] * radius) * stopping[:, None]  # (S, P)
    si, pi = np.nonzero(now - travel < threshold)
    if si.size == 0:
        return gaps
    times = stopping[si][:, None] * np.arange(1, POSES + 1) / POSES  # (R, K)
    poses = arc_pose_grid(v[si][:, None], w[si][:, None], times)  # (R, K, 3)
    rel = points[pi][:, None, :] - poses[..., :2]
    c, s = np.cos(poses[..., 2]), np.sin(poses[..., 2])
    local = np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]],
                     axis=-1)  # the point in the robot's frame at each pose
    pair = polygon_distance(local, polygon).min(axis=1)  # (R,)
    np.minimum.at(gaps, si, pair)
    return gaps
