"""The dynamic window approach, RAMCIP's local planner (seed 001 §4.1.2, Algorithm 1).

D. Fox, W. Burgard and S. Thrun, "The Dynamic Window Approach to Collision Avoidance",
IEEE RAM 4(1), 1997 — as the seed uses it:

1. *SpanVelocityGrid*: the velocities ``(v, ω)`` reachable within one control period
   from the current ones under the acceleration limits, clipped to the velocity limits,
   sampled on a grid (``V_admissible``).
2. *TimeToCollision*: the robot is a convex polygon (its base and the current arm pose,
   projected on the floor, Fig. 6).  Driving ``(v, ω)`` moves it on a circle about the
   instantaneous centre of rotation ``c = (0, v/ω)``; in the robot's frame every obstacle
   point then turns about ``c`` at ``−ω``.  The first time a point's circle meets a
   polygon edge is its time to collision; the minimum over points is ``t_i``.  (Straight
   motion, ``ω = 0``, is the limit in which points slide back along ``x``.)
3. *LeadsToCollision* / *IsDangerous*: a velocity is kept in ``V_safe`` only if the robot
   can still brake to a stop on its arc before ``t_i`` (one control period of reaction,
   then the maximum deceleration).  The seed's pseudo-code reads ``if not (coll and
   danger)``; we read it as "neither", which is what keeps ``V_safe`` safe.
4. *Optimize*: ``V = w1·H + w2·S + w3·D`` over ``V_safe`` — heading to the local goal
   after a short look-ahead, speed ``v / v_max`` and distance ``min(t_i, T) / T``, each in
   ``[0, 1]``.  When ``V_safe`` is empty the robot stops and asks for a new global plan
   (*StopAndReplan*).

Everything is vectorised with numpy over velocity samples × obstacle points × polygon
edges; there is no Python loop over velocities.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import ConvexHull

TWO_PI = 2.0 * np.pi


@dataclass(frozen=True)
class DwaOptions:
    """Dynamic constraints, sampling and weights of the local planner (Algorithm 1)."""

    max_speed: float = 0.5  # [m/s] forward limit
    min_speed: float = 0.0  # [m/s] (no reversing: the laser looks ahead)
    max_yaw_rate: float = 1.0  # [rad/s]
    max_accel: float = 0.6  # [m/s²]
    max_yaw_accel: float = 2.0  # [rad/s²]
    period: float = 0.1  # [s] control period (one DW_update)
    v_samples: int = 7  # [-] grid of the dynamic window in v
    w_samples: int = 15  # [-] grid of the dynamic window in ω
    horizon: float = 3.0  # [s] times to collision are capped here (utility D)
    heading_lookahead: float = 0.8  # [s] where the heading utility H is evaluated
    safety_time: float = 0.1  # [s] margin on the braking test
    weight_heading: float = 1.0  # [-] w1
    weight_speed: float = 0.35  # [-] w2
    weight_distance: float = 0.6  # [-] w3
    local_window: float = 3.0  # [m] side of the square local map around the robot


@dataclass(frozen=True)
class DwaResult:
    """One DW_update: the sampled window, the utilities and the chosen velocity.

    Arrays are indexed ``[i_v, i_ω]``; ``value`` is ``nan`` outside ``V_safe``.
    ``command`` is ``None`` when ``V_safe`` is empty (stop and replan).
    """

    v: np.ndarray  # (nv,) [m/s]
    w: np.ndarray  # (nw,) [rad/s]
    time_to_collision: np.ndarray  # (nv, nw) [s], inf when clear
    heading: np.ndarray  # (nv, nw) [-] H
    speed: np.ndarray  # (nv, nw) [-] S
    distance: np.ndarray  # (nv, nw) [-] D
    safe: np.ndarray  # (nv, nw) bool, V_safe
    utility: np.ndarray  # (nv, nw) [-] V = w1 H + w2 S + w3 D, for every sample
    value: np.ndarray  # (nv, nw) [-] V on V_safe, nan elsewhere
    command: tuple[float, float] | None  # (v, ω) or None: StopAndReplan

    @property
    def stop_and_replan(self) -> bool:
        return self.command is None


def robot_polygon(base: np.ndarray, arm: np.ndarray | None = None) -> np.ndarray:
    """Convex polygon (counter-clockwise, robot frame) around the base and the arm.

    Parameters
    ----------
    base
        ``(n, 2)`` outline of the mobile base projected on the floor [m].
    arm
        ``(m, 2)`` floor projection of the arm in its current pose (link end points,
        gripper) [m], or ``None``.
    """
    points = np.asarray(base, dtype=float).reshape(-1, 2)
    if arm is not None and len(arm):
        points = np.vstack([points, np.asarray(arm, dtype=float).reshape(-1, 2)])
    return points[ConvexHull(points).vertices]


def rectangle(length: float, width: float, x_offset: float = 0.0) -> np.ndarray:
    """A ``length × width`` rectangle centred at ``(x_offset, 0)``, counter-clockwise."""
    hx, hy = length / 2.0, width / 2.0
    corners = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    corners[:, 0] += x_offset
    return corners


def points_in_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """True for each point ``(P, 2)`` inside (or on) the convex CCW ``polygon``."""
    a, d = polygon, np.roll(polygon, -1, axis=0) - polygon
    rel = points[:, None, :] - a[None, :, :]
    cross = d[None, :, 0] * rel[..., 1] - d[None, :, 1] * rel[..., 0]
    return np.all(cross >= 0.0, axis=1)


def time_to_collision(
    polygon: np.ndarray, points: np.ndarray, v: np.ndarray, w: np.ndarray
) -> np.ndarray:
    """First time the polygon hits a point when driving each ``(v[i], w[i])``.

    Parameters
    ----------
    polygon
        ``(E, 2)`` convex, counter-clockwise, robot frame [m].
    points
        ``(P, 2)`` obstacle points in the robot frame [m].
    v, w
        ``(S,)`` linear [m/s] and angular [rad/s] velocities.

    Returns
    -------
    numpy.ndarray
        ``(S,)`` times [s]; ``inf`` when the motion never meets a point, ``0`` when a
        point is already inside the polygon.
    """
    v, w = np.asarray(v, dtype=float), np.asarray(w, dtype=float)
    ttc = np.full(v.shape, np.inf)
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    if points.shape[0] == 0:
        return ttc
    if points_in_polygon(points, polygon).any():
        return np.zeros(v.shape)
    # an arc of radius > 10 km is a straight line to a tenth of a millimetre here; a turn
    # slower than 1e-9 rad/s is none (and dividing by a subnormal ω would overflow)
    turning = (np.abs(w) * 1e4 > np.abs(v)) & (np.abs(w) > 1e-9)
    if turning.any():
        ttc[turning] = _arc_time_to_collision(polygon, points, v[turning], w[turning])
    straight = ~turning & (np.abs(v) > 1e-9)
    if straight.any():
        ttc[straight] = _line_time_to_collision(polygon, points, v[straight])
    return ttc


def _arc_time_to_collision(
    polygon: np.ndarray, points: np.ndarray, v: np.ndarray, w: np.ndarray
) -> np.ndarray:
    """Arcs about ``c = (0, R)``, ``R = v/ω``: circle of each point ∩ each polygon edge."""
    radius = v / w  # (S,)
    a = polygon
    d = np.roll(polygon, -1, axis=0) - a  # edges a + s·d, s ∈ [0, 1]
    dd = np.einsum("ij,ij->i", d, d)  # (E,) |d|²
    ax, ay = a[:, 0], a[None, :, 1] - radius[:, None]  # vertices relative to c: (E,), (S, E)
    b = ax * d[:, 0] + ay * d[:, 1]  # (S, E) (a − c)·d
    c0 = ax**2 + ay**2  # (S, E) |a − c|²
    qx = np.broadcast_to(points[None, :, 0], (radius.size, points.shape[0]))
    qy = points[None, :, 1] - radius[:, None]  # (S, P) points relative to c
    rho2 = qx**2 + qy**2
    # a point's circle can only meet the polygon if its radius lies between the
    # polygon's nearest and farthest distance from c
    s_near = np.clip(-b / dd, 0.0, 1.0)
    near2 = (c0 + 2.0 * s_near * b + s_near**2 * dd).min(axis=1)
    near2[points_in_polygon(np.c_[np.zeros_like(radius), radius], polygon)] = 0.0
    si, pi = np.nonzero((rho2 <= c0.max(axis=1)[:, None]) & (rho2 >= near2[:, None]))
    ttc = np.full(radius.shape, np.inf)
    if si.size == 0:
        return ttc
    bk, ck = b[si], c0[si]  # (K, E)
    disc = bk**2 - dd * (ck - rho2[si, pi][:, None])
    hit = disc >= 0.0
    root = np.sqrt(np.where(hit, disc, 0.0))
    qxk, qyk = qx[si, pi][:, None], qy[si, pi][:, None]
    turn = -np.sign(w[si])[:, None]  # points turn at −ω in the robot frame
    rate = np.abs(w[si])[:, None]
    best = np.full(si.shape, np.inf)
    for sign in (-1.0, 1.0):
        s = (-bk + sign * root) / dd
        valid = hit & (s >= 0.0) & (s <= 1.0)
        x, y = ax + s * d[:, 0], ay[si] + s * d[:, 1]  # intersection relative to c
        beta = np.arctan2(qxk * y - qyk * x, qxk * x + qyk * y)  # angle q → x, CCW
        t = np.mod(turn * beta, TWO_PI) / rate
        best = np.minimum(best, np.where(valid, t, np.inf).min(axis=1))
    full = np.full(rho2.shape, np.inf)
    full[si, pi] = best
    return full.min(axis=1)


def _line_time_to_collision(polygon: np.ndarray, points: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Straight motion: points slide along ``−x`` at ``v``; where do they cross an edge?"""
    a = polygon
    d = np.roll(polygon, -1, axis=0) - a
    px, py = points[:, 0][:, None], points[:, 1][:, None]  # (P, 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (py - a[:, 1]) / d[:, 1]  # (P, E) where the edge is at the point's y
        gap = px - (a[:, 0] + s * d[:, 0])  # how far the point must slide back
    valid = np.isfinite(s) & (s >= 0.0) & (s <= 1.0)
    gap = np.where(valid, gap, np.nan)  # (P, E)
    travel = gap[None, :, :] / v[:, None, None]  # (S, P, E) time at speed v
    travel = np.where(np.isnan(travel) | (travel < 0.0), np.inf, travel)
    return travel.min(axis=(1, 2))


def dynamic_window(
    v0: float, w0: float, options: DwaOptions
) -> tuple[np.ndarray, np.ndarray]:
    """SpanVelocityGrid: ``(v, ω)`` reachable within one period, on a grid."""
    o = options
    v_lo = max(o.min_speed, v0 - o.max_accel * o.period)
    v_hi = min(o.max_speed, v0 + o.max_accel * o.period)
    w_lo = max(-o.max_yaw_rate, w0 - o.max_yaw_accel * o.period)
    w_hi = min(o.max_yaw_rate, w0 + o.max_yaw_accel * o.period)
    v = np.linspace(v_lo, max(v_lo, v_hi), o.v_samples)
    w = np.linspace(w_lo, max(w_lo, w_hi), o.w_samples)
    if w_lo < 0.0 < w_hi:  # always offer driving straight
        w[np.argmin(np.abs(w))] = 0.0
    return v, w


def to_robot_frame(pose: np.ndarray, points: np.ndarray) -> np.ndarray:
    """World points ``(P, 2)`` in the frame of the robot at ``pose = (x, y, θ)``."""
    x, y, theta = (float(p) for p in pose[:3])
    c, s = np.cos(theta), np.sin(theta)
    rel = np.asarray(points, dtype=float).reshape(-1, 2) - (x, y)
    return np.c_[c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]]


def evaluate(
    pose: np.ndarray,
    velocity: tuple[float, float],
    goal: np.ndarray,
    obstacles: np.ndarray,
    polygon: np.ndarray,
    options: DwaOptions | None = None,
    window: tuple[np.ndarray, np.ndarray] | None = None,
) -> DwaResult:
    """One ``DW_update`` of Algorithm 1.

    Parameters
    ----------
    pose
        ``(x, y, θ)`` of the robot in the map [m, rad].
    velocity
        Current ``(v, ω)`` [m/s, rad/s] (odometry).
    goal
        Local goal ``(x, y)`` in the map, taken from the global path [m].
    obstacles
        ``(P, 2)`` obstacle points in the map (laser, local map) [m]; only those in
        the square local window around the robot are used.
    polygon
        The robot's convex floor polygon in its own frame (:func:`robot_polygon`).
    options
        Limits, sampling and weights.
    window
        Velocity grids ``(v, ω)`` to evaluate instead of the dynamic window (e.g. the
        whole velocity space, to draw the utility like the seed's Fig. 7).
    """
    o = options or DwaOptions()
    v, w = window if window is not None else dynamic_window(*velocity, o)
    vv, ww = np.meshgrid(v, w, indexing="ij")
    local = to_robot_frame(np.asarray(pose, dtype=float), obstacles)
    local = local[np.all(np.abs(local) <= o.local_window / 2.0, axis=1)]
    ttc = time_to_collision(polygon, local, vv.ravel(), ww.ravel()).reshape(vv.shape)
    # LeadsToCollision / IsDangerous: react for one period, then brake on the arc
    braking = np.maximum(np.abs(vv) / o.max_accel, np.abs(ww) / o.max_yaw_accel)
    moving = (np.abs(vv) > 1e-9) | (np.abs(ww) > 1e-9)
    safe = moving & (ttc > o.period + braking / 2.0 + o.safety_time)
    heading = _heading_utility(vv, ww, to_robot_frame(np.asarray(pose), goal)[0], o)
    speed = np.clip(vv / o.max_speed, 0.0, 1.0)
    distance = np.minimum(ttc, o.horizon) / o.horizon
    utility = o.weight_heading * heading + o.weight_speed * speed + o.weight_distance * distance
    value = np.where(safe, utility, np.nan)
    command = None
    if safe.any():
        i, j = np.unravel_index(np.nanargmax(value), value.shape)
        command = (float(vv[i, j]), float(ww[i, j]))
    return DwaResult(v, w, ttc, heading, speed, distance, safe, utility, value, command)


def _heading_utility(
    v: np.ndarray, w: np.ndarray, goal: np.ndarray, options: DwaOptions
) -> np.ndarray:
    """H = 1 − |bearing error| / π at the pose reached after the look-ahead time."""
    t = options.heading_lookahead
    theta = w * t
    with np.errstate(divide="ignore", invalid="ignore"):
        x = np.where(np.abs(w) > 1e-9, v / w * np.sin(theta), v * t)
        y = np.where(np.abs(w) > 1e-9, v / w * (1.0 - np.cos(theta)), 0.0)
    bearing = np.arctan2(goal[1] - y, goal[0] - x) - theta
    error = np.abs(np.angle(np.exp(1j * bearing)))
    return 1.0 - error / np.pi


def integrate(pose: np.ndarray, command: tuple[float, float], dt: float) -> np.ndarray:
    """Pose after driving ``(v, ω)`` for ``dt`` seconds (exact arc)."""
    x, y, theta = (float(p) for p in pose[:3])
    v, w = command
    if abs(w) < 1e-9:
        return np.array([x + v * dt * np.cos(theta), y + v * dt * np.sin(theta), theta])
    r = v / w
    return np.array([
        x + r * (np.sin(theta + w * dt) - np.sin(theta)),
        y - r * (np.cos(theta + w * dt) - np.cos(theta)),
        float(np.angle(np.exp(1j * (theta + w * dt)))),
    ])
