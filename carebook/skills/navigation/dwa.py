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

Around people three things are added (issue 18; Fox et al. 1997 §III-B keep only
velocities that can stop short of an obstacle — here short of a *clearance* around it):

5. *Clearance*: a velocity is admissible only if the robot polygon, on its arc up to
   its stopping time, stays ``clearance`` away from every point — the robot never plans
   to come closer than the clearance.  When something is already inside it (a person
   stepped close, a corner the sparse rays missed), a velocity may come no closer than
   ``clearance_floor`` (above the stop margin), so the robot can slide past a corner;
   below the floor it may not close the gap at all (a turn on the spot by at most
   ``clearance_slack``), so it turns, drives along or out but never creeps in.  The
   gaps are measured on the braking arcs (:func:`~.braking_gap.braking_gaps`).
6. *Predicted motion*: people tracked over the last scans (``movers``: position,
   constant velocity, radius) enter the time to collision by sampling the robot's arc
   and their straight walk (:func:`~.clearance.moving_time_to_collision`); against a
   walking person the robot must be able to stop a full braking time early.
7. *Hard stop*: when anything is within ``stop_margin`` of the polygon now, the robot
   stops; it may then only turn or drive away — a velocity from standstill that opens
   the gap over ``escape_time`` and collides with nothing — or it stays stopped
   (``command`` is ``None``, ``hard_stop`` is True).

Everything is vectorised with numpy over velocity samples × obstacle points × polygon
edges; there is no Python loop over velocities.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.spatial import ConvexHull

from carebook.skills.navigation.braking_gap import braking_gaps
from carebook.skills.navigation.clearance import (
    arc_poses,
    moving_gaps,
    moving_time_to_collision,
    polygon_distance,
)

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
    #: [-] w4 (issue 18): closeness of the look-ahead pose to the global path, when one is
    #: given — without it the heading to the local goal cuts corners onto doorframes
    weight_path: float = 0.5
    path_reach: float = 0.5  # [m] farther from the path than this earns nothing
    local_window: float = 3.0  # [m] side of the square local map around the robot
    clearance: float = 0.05  # [m] admissible velocities brake before coming this close
    #: [m] with something already inside the clearance a velocity may close the gap down
    #: to this (sliding past a corner); below it, only a turn on the spot may close it, by
    #: ``clearance_slack`` (the outline is a polygon whose corners swing out)
    clearance_floor: float = 0.035
    clearance_slack: float = 0.01
    stop_margin: float = 0.03  # [m] anything closer than this: hard stop
    escape_time: float = 0.3  # [s] a turn-away must open the gap over this time
    #: [m/s] an escape (hard stop, or the navigator backing off when stuck) may reverse
    #: this fast: the laser and the proximity ring see all round
    reverse_speed: float = 0.1
    prediction_horizon: float = 2.0  # [s] how far people's walks are predicted
    prediction_step: float = 0.1  # [s] sampling of the predicted motions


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
    hard_stop: bool = False  # something was within stop_margin: stopped or turning away
    gap: float = float("inf")  # [m] nearest obstacle point or person to the polygon now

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
    movers: np.ndarray | None = None,
    escape: bool = False,
    path: np.ndarray | None = None,
) -> DwaResult:
    """One ``DW_update`` of Algorithm 1, with clearance, predicted motion and hard stop.

    Parameters
    ----------
    pose
        ``(x, y, θ)`` of the robot in the map [m, rad].
    velocity
        Current ``(v, ω)`` [m/s, rad/s] (odometry).
    goal
        Local goal ``(x, y)`` in the map, taken from the global path [m].
    obstacles
        ``(P, 2)`` obstacle points in the map (laser, proximity ring, local map) [m];
        only those in the square local window around the robot are used.
    polygon
        The robot's convex floor polygon in its own frame (:func:`robot_polygon`).
    options
        Limits, sampling, weights and margins.
    window
        Velocity grids ``(v, ω)`` to evaluate instead of the dynamic window (e.g. the
        whole velocity space, to draw the utility like the seed's Fig. 7).
    movers
        ``(K, 5)`` people in the map: ``x, y, vx, vy, radius`` [m, m/s, m], predicted
        at constant velocity; ``None`` or empty: none.
    escape
        Back off as after a hard stop (turn or drive — forward or backward — so as to
        open the gap to the nearest thing) whatever the gap: the navigator's way out of
        a dead end and of a standoff with a person.
    path
        ``(N, 2)`` points of the global path near the robot, in the map [m]: adds
        ``w4·P``, ``P = 1 − min(d, path_reach) / path_reach`` with ``d`` the distance
        of the look-ahead pose from the path (the trajectory scoring of ROS's DWA
        local planner; the seed's Algorithm 1 has only H, S and D).
    """
    o = options or DwaOptions()
    pose = np.asarray(pose, dtype=float)
    v, w = window if window is not None else dynamic_window(*velocity, o)
    vv, ww = np.meshgrid(v, w, indexing="ij")
    local = to_robot_frame(pose, obstacles)
    local = local[np.all(np.abs(local) <= o.local_window / 2.0, axis=1)]
    people = _movers_in_robot_frame(pose, movers)
    goal_local = to_robot_frame(pose, goal)[0]
    path_local = None if path is None or len(path) == 0 else to_robot_frame(pose, path)
    gap = _gap(polygon, local, people)
    ttc, keeps = _times_to_collision(polygon, local, people, vv.ravel(), ww.ravel(), o)
    ttc, keeps = ttc.reshape(vv.shape), keeps.reshape(vv.shape)
    # LeadsToCollision / IsDangerous: react for one period, then brake on the arc
    braking = np.maximum(np.abs(vv) / o.max_accel, np.abs(ww) / o.max_yaw_accel)
    moving = (np.abs(vv) > 1e-9) | (np.abs(ww) > 1e-9)
    safe = moving & (ttc > o.period + braking / 2.0 + o.safety_time) & keeps
    heading = _heading_utility(vv, ww, goal_local, o)
    speed = np.clip(vv / o.max_speed, 0.0, 1.0)
    distance = np.minimum(ttc, o.horizon) / o.horizon
    utility = o.weight_heading * heading + o.weight_speed * speed + o.weight_distance * distance
    if path_local is not None:
        utility = utility + o.weight_path * _path_utility(vv, ww, o.heading_lookahead,
                                                          path_local, o)
    hard_stop = gap < o.stop_margin
    if hard_stop or escape:
        return _escape(polygon, local, people, goal_local, gap, o, hard_stop, path_local)
    value = np.where(safe, utility, np.nan)
    command = None
    if safe.any():
        i, j = np.unravel_index(np.nanargmax(value), value.shape)
        command = (float(vv[i, j]), float(ww[i, j]))
    return DwaResult(v, w, ttc, heading, speed, distance, safe, utility, value, command,
                     False, gap)


def _movers_in_robot_frame(pose: np.ndarray, movers: np.ndarray | None) -> np.ndarray:
    """``(K, 5)`` people in the map → the robot's frame (positions and velocities)."""
    if movers is None or len(movers) == 0:
        return np.zeros((0, 5))
    movers = np.asarray(movers, dtype=float).reshape(-1, 5)
    c, s = np.cos(pose[2]), np.sin(pose[2])
    vel = np.c_[c * movers[:, 2] + s * movers[:, 3], -s * movers[:, 2] + c * movers[:, 3]]
    return np.c_[to_robot_frame(pose, movers[:, :2]), vel, movers[:, 4]]


def _gap(polygon: np.ndarray, local: np.ndarray, people: np.ndarray) -> float:
    """Distance [m] from the polygon to the nearest point or person's disc now."""
    gaps = [np.inf]
    if len(local):
        gaps.append(float(polygon_distance(local, polygon).min()))
    if len(people):
        gaps.append(float((polygon_distance(people[:, :2], polygon) - people[:, 4]).min()))
    return min(gaps)


def _times_to_collision(polygon: np.ndarray, local: np.ndarray, people: np.ndarray,
                        v: np.ndarray, w: np.ndarray, o: DwaOptions
                        ) -> tuple[np.ndarray, np.ndarray]:
    """``t_i`` against points and people, and whether each velocity keeps the clearance
    while it brakes (True: admissible as far as the clearance goes).

    Against the points the braking arc may not come closer than ``clearance`` — or, when
    something is already inside it, closer than it is now less ``clearance_slack``
    (:func:`~.braking_gap.braking_gaps`).  Against a walking person, who does not stop
    when the robot does, the clearance must hold a full braking time early."""
    ttc = time_to_collision(polygon, local, v, w)
    braking = np.maximum(np.abs(v) / o.max_accel, np.abs(w) / o.max_yaw_accel)
    stopping = o.period + braking / 2.0 + o.safety_time
    keeps = np.ones(v.shape, dtype=bool)
    if o.clearance > 0.0 and len(local):
        now = float(polygon_distance(local, polygon).min())
        if now >= o.clearance:
            need = np.full(v.shape, o.clearance)
        elif now >= o.clearance_floor:  # inside the clearance: slide past, not below the floor
            need = np.full(v.shape, o.clearance_floor)
        else:  # below the floor: no closer, but for a turn on the spot's swinging corners
            need = now - np.where(np.abs(v) > 1e-9, 1e-4, o.clearance_slack)
        keeps = braking_gaps(polygon, local, v, w, stopping, float(need.max())) >= need
    if len(people):
        times = np.arange(0.0, o.prediction_horizon + o.prediction_step / 2, o.prediction_step)
        gaps = moving_gaps(polygon, people, v, w, times)  # (S, T)
        ttc = np.minimum(ttc, _first(gaps < 0.0, times))
        margin = _first(gaps < o.clearance, times)
        keeps &= margin - (o.period + braking + o.safety_time) > 0.0
    return ttc, keeps


def _first(hit: np.ndarray, times: np.ndarray) -> np.ndarray:
    """``(S,)`` first of ``times`` at which ``hit (S, T)`` holds; ``inf``: never."""
    return np.where(hit.any(axis=1), times[np.argmax(hit, axis=1)], np.inf)


def _escape(polygon: np.ndarray, local: np.ndarray, people: np.ndarray, goal: np.ndarray,
            gap: float, o: DwaOptions, hard_stop: bool = True,
            path: np.ndarray | None = None) -> DwaResult:
    """The hard stop: from standstill, only a velocity (backing up at most
    ``reverse_speed``) that opens the gap over ``escape_time`` and hits nothing
    meanwhile; none: stay stopped (``command=None``)."""
    v, w = dynamic_window(0.0, 0.0, replace(o, min_speed=-o.reverse_speed))
    vv, ww = np.meshgrid(v, w, indexing="ij")
    flat_v, flat_w = vv.ravel(), ww.ravel()
    t = o.escape_time
    end = arc_poses(flat_v, flat_w, np.array([t]))[:, 0]  # (S, 3) pose after t
    c, s = np.cos(end[:, 2])[:, None], np.sin(end[:, 2])[:, None]
    gaps = np.full(flat_v.shape, np.inf)
    near = local[polygon_distance(local, polygon) < o.stop_margin + 0.5] if len(local) else local
    if len(near):
        rel = near[None] - end[:, None, :2]
        moved = np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]],
                         axis=-1)
        gaps = np.minimum(gaps, polygon_distance(moved, polygon).min(axis=1))
    if len(people):
        rel = people[None, :, :2] + t * people[None, :, 2:4] - end[:, None, :2]
        moved = np.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]],
                         axis=-1)
        gaps = np.minimum(gaps, (polygon_distance(moved, polygon) - people[None, :, 4]).min(1))
    ttc = time_to_collision(polygon, local, flat_v, flat_w)
    if len(people):
        ttc = np.minimum(ttc, moving_time_to_collision(polygon, people, flat_v, flat_w, t,
                                                       o.prediction_step / 2))
    moving = (np.abs(flat_v) > 1e-9) | (np.abs(flat_w) > 1e-9)
    safe = (moving & (gaps > gap + 1e-3) & (ttc > t)).reshape(vv.shape)
    heading = _heading_utility(vv, ww, goal, o)
    speed = np.clip(vv / o.max_speed, 0.0, 1.0)
    distance = np.minimum(gaps.reshape(vv.shape) - gap, 0.1) / 0.1  # how much it opens
    utility = o.weight_heading * heading + o.weight_speed * speed + o.weight_distance * distance
    if path is not None:  # back towards the path
        utility = utility + o.weight_path * _path_utility(vv, ww, t, path, o)
    value = np.where(safe, utility, np.nan)
    command = None
    if safe.any():
        i, j = np.unravel_index(np.nanargmax(value), value.shape)
        command = (float(vv[i, j]), float(ww[i, j]))
    return DwaResult(v, w, ttc.reshape(vv.shape), heading, speed, distance, safe, utility,
                     value, command, hard_stop, gap)


def _path_utility(v: np.ndarray, w: np.ndarray, t: float, path: np.ndarray,
                  options: DwaOptions) -> np.ndarray:
    """P = 1 − min(d, path_reach) / path_reach, ``d`` from the pose after ``t`` seconds
    to the nearest of the ``path`` points (robot frame)."""
    end = arc_poses(v.ravel(), w.ravel(), np.array([t]))[:, 0, :2]  # (S, 2)
    d = np.sqrt(((end[:, None, :] - path[None, :, :]) ** 2).sum(axis=-1)).min(axis=1)
    return (1.0 - np.minimum(d, options.path_reach) / options.path_reach).reshape(v.shape)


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
