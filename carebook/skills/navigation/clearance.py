"""Clearance of the robot's floor polygon from obstacles that stand still and that move.

The dynamic window approach as Fox, Burgard and Thrun state it (IEEE RAM 4(1) 1997,
§III-B "admissible velocities") keeps a velocity only if the robot can stop *before*
reaching an obstacle; seed 001 §4.1.2 prunes ``V_admissible`` by the time to collision
``t_i`` of the robot polygon.  Around people that is not enough: a robot that may stop a
millimetre short of a person still touches them when they shift their weight.  This
module supplies the three things the local planner (:mod:`~.dwa`) adds for that:

* :func:`grow_polygon` — the polygon grown by a clearance (a mitred offset, which
  encloses its Minkowski sum with a disc), so that "the grown polygon meets a point" reads
  "the robot comes closer than the clearance to it" (for drawing the band and for tests;
  the planner measures the gaps on the braking arcs, :mod:`~.braking_gap`);
* :func:`polygon_distance` — the distance from points to the convex polygon (``0``
  inside), for the hard stop ("something is inside the safety margin now");
* :func:`moving_gaps` / :func:`moving_time_to_collision` — the gap to and time to
  collision with *moving* discs (people tracked over the last scans, constant
  velocity), by sampling the robot's arc and each disc's straight line at a fixed time
  step: there is no closed form for a translating disc against a rotating polygon, and
  at 0.05 s steps the robot moves at most 2.5 cm.
"""

from __future__ import annotations

import numpy as np


def grow_polygon(polygon: np.ndarray, clearance: float) -> np.ndarray:
    """The convex CCW polygon ``polygon`` grown outwards by ``clearance`` [m].

    Every edge moves out by ``clearance`` along its normal and neighbouring edges meet
    in a mitre: vertex ``p`` with the outward normals ``n1, n2`` of its two edges goes to
    ``p + clearance (n1 + n2) / (1 + n1·n2)``.  The result has as many edges as the
    polygon (the time to collision costs the same) and encloses its Minkowski sum with
    the disc of radius ``clearance``; at a vertex it reaches ``clearance / cos(α/2)``
    out, ``α`` the turn of the outline there (a right-angled corner: 1.41 × clearance).
    """
    polygon = np.asarray(polygon, dtype=float)
    if clearance <= 0.0:
        return polygon
    d = np.roll(polygon, -1, axis=0) - polygon  # edge i runs from vertex i to i + 1
    n = np.c_[d[:, 1], -d[:, 0]] / np.hypot(d[:, 0], d[:, 1])[:, None]  # outward (CCW)
    n_in, n_out = np.roll(n, 1, axis=0), n  # the edges before and after each vertex
    cos = np.einsum("ij,ij->i", n_in, n_out)
    return polygon + clearance * (n_in + n_out) / (1.0 + cos)[:, None]


def polygon_distance(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Distance [m] from each point ``(..., 2)`` to the convex CCW ``polygon`` (``0``
    inside or on it); any leading shape of ``points`` is kept."""
    points = np.asarray(points, dtype=float)
    a = np.asarray(polygon, dtype=float)
    d = np.roll(a, -1, axis=0) - a  # (E, 2)
    rel = points[..., None, :] - a  # (..., E, 2)
    s = np.clip(np.einsum("...ej,ej->...e", rel, d) / np.einsum("ej,ej->e", d, d), 0.0, 1.0)
    gap = rel - s[..., None] * d
    dist = np.sqrt(np.einsum("...ej,...ej->...e", gap, gap)).min(axis=-1)
    cross = d[:, 0] * rel[..., 1] - d[:, 1] * rel[..., 0]
    return np.where(np.all(cross >= 0.0, axis=-1), 0.0, dist)


def arc_poses(v: np.ndarray, w: np.ndarray, times: np.ndarray) -> np.ndarray:
    """``(S, T, 3)`` poses ``(x, y, θ)`` in the start frame after driving each ``(v, ω)``
    for each of ``times`` [s] (exact arcs; straight lines where ``ω ≈ 0``)."""
    v, w = np.asarray(v, dtype=float)[:, None], np.asarray(w, dtype=float)[:, None]
    theta = w * times[None, :]
    turning = np.abs(w) > 1e-9
    safe_w = np.where(turning, w, 1.0)
    x = np.where(turning, v / safe_w * np.sin(theta), v * times[None, :])
    y = np.where(turning, v / safe_w * (1.0 - np.cos(theta)), 0.0)
    return np.stack([x, y, theta], axis=-1)


def moving_gaps(polygon: np.ndarray, movers: np.ndarray, v: np.ndarray, w: np.ndarray,
                times: np.ndarray) -> np.ndarray:
    """``(S, T)`` smallest gap [m] between the polygon driving each ``(v[s], w[s])`` and
    the moving discs at each of ``times`` [s] (negative: overlapping; ``inf``: no disc).

    ``movers`` is ``(K, 5)``: ``x, y, vx, vy, radius`` in the robot frame at time 0 [m,
    m/s, m] (a person tracked over the last scans, moving on at constant velocity).
    """
    v = np.asarray(v, dtype=float)
    movers = np.asarray(movers, dtype=float).reshape(-1, 5)
    if movers.shape[0] == 0:
        return np.full((v.size, len(times)), np.inf)
    poses = arc_poses(v, w, times)  # (S, T, 3)
    centres = movers[None, :, :2] + times[:, None, None] * movers[None, :, 2:4]  # (T, K, 2)
    rel = centres[None] - poses[:, :, None, :2]  # (S, T, K, 2)
    c, s = np.cos(poses[..., 2])[..., None], np.sin(poses[..., 2])[..., None]
    local = np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]],
                     axis=-1)  # mover centres in the robot's frame at each time
    return (polygon_distance(local, polygon) - movers[None, None, :, 4]).min(axis=2)


def moving_time_to_collision(polygon: np.ndarray, movers: np.ndarray, v: np.ndarray,
                             w: np.ndarray, horizon: float, step: float = 0.05,
                             clearance: float = 0.0) -> np.ndarray:
    """First time [s] each ``(v[i], w[i])`` brings the polygon within ``clearance`` of a
    moving disc (``inf``: not within ``horizon``; ``0``: already within).

    Parameters
    ----------
    polygon
        ``(E, 2)`` the robot's convex CCW floor polygon, robot frame [m].
    movers
        ``(K, 5)`` discs in the robot frame at time 0 (:func:`moving_gaps`).
    v, w
        ``(S,)`` velocity samples [m/s, rad/s].
    horizon, step
        How far ahead [s] and how finely [s] the motions are sampled.
    clearance
        Extra gap [m] that counts as a collision.
    """
    times = np.arange(0.0, horizon + step / 2, step)  # (T,)
    hit = moving_gaps(polygon, movers, v, w, times) < clearance
    first = np.argmax(hit, axis=1)
    return np.where(hit.any(axis=1), times[first], np.inf)
