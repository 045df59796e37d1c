"""Parking-pose selection by task (seed 001 §4.1.1, "Parking Position Selection").

Given a target pose ``(X_T, Y_T, θ_T)`` and the task ``T``, candidate robot poses lie on
circles around the target whose radius the task sets:

* **person** (activity monitoring, communication; one step): outside the 1.2 m personal
  space of proxemics, in front of the person and facing them;
* **surface** (first step of grasping and of release): within the 1.5 m range of the
  object detector *of the objects to be detected* — the radius is measured to the
  farthest of them, not to the furniture's centre (half a table's length would put a
  cup out of range), or, with nothing to look for, to the surface's near edge
  (:attr:`ParkingTarget.measure`);
* **grasp** (second step, once the pill box is seen): within ~1 m of it, the manipulator
  workspace that avoids singularities;
* **release** (second step): within ~1 m of the centre of the largest clear part of the
  surface (:func:`largest_clear_spot`).

Every candidate faces the target.  The robot's footprint must fit among the obstacles:
a KD-tree (:class:`scipy.spatial.cKDTree`) over the obstacle points is searched with a
neighbourhood radius equal to the footprint radius (the robot description's, given by
the caller) plus ``ParkingOptions.clearance``, and candidates with a point inside are
dropped.  The target must also be in sight — no obstacle point on the segment from
the candidate to the target, outside the target's own radius — since the robot parks to
look at the person or the object (the seed's "active vision benefits"; without it a pose
behind a thin wall would pass).  Among the rest the one at the smallest *Euclidean*
distance from the robot
is chosen, as in the seed; :func:`select_parking` returns them all in that order, so the
navigate skill can fall back to the next one when the first is unreachable by path.

A person in a corner or facing a wall leaves no pose in front of them that fits.  The
seed's robot would give up; :func:`select_person_parking` falls back, in order, to a
wider ring (up to ``ParkingOptions.wide_ring``), a side approach (the sector widened to
``side_sector``) and any side at all, asking the person to turn towards the robot —
and :attr:`ParkingResult.strategy` says which was used.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from enum import StrEnum

import numpy as np
from scipy.spatial import cKDTree


class ParkingTask(StrEnum):
    """What the robot parks for; it sets the ring of candidate poses."""

    PERSON = "person"
    SURFACE = "surface"
    GRASP = "grasp"
    RELEASE = "release"


@dataclass(frozen=True)
class ParkingOptions:
    """Radii, sampling and footprint clearance of parking-pose selection (§4.1.1)."""

    personal_space: float = 1.2  # [m] proxemics radius; the robot stays outside it
    person_ring: tuple[float, float] = (1.3, 1.7)  # [m] candidate radii around a person
    facing_sector: float = math.radians(60.0)  # [rad] half-angle in front of a person
    detection_range: float = 1.5  # [m] object detector limit (§3.2), surface task
    surface_min: float = 0.5  # [m] innermost ring around a surface centre
    arm_reach: float = 1.0  # [m] manipulator workspace, grasp and release tasks
    arm_min: float = 0.45  # [m] innermost ring around a small object
    #: [m] free space kept around the robot's footprint radius: the KD-tree neighbourhood
    #: radius is footprint radius + clearance (room for the final approach and to turn)
    clearance: float = 0.05
    sight_step: float = 0.02  # [m] spacing of the line-of-sight samples
    #: [m] an obstacle point this close to a sample blocks the sight: at least half a 5 cm
    #: cell's diagonal, so a one-cell wall cannot slip between two samples
    sight_clearance: float = 0.04
    rings: int = 4  # [-] circles between the inner and outer radius
    #: [m] kept inside the detection range when the radius is measured to what must be seen
    view_margin: float = 0.05
    ring_step: float = 0.1  # [m] spacing of the circles when radii are measured to points
    # -- fallbacks when no pose in front of a person fits (select_person_parking)
    wide_ring: tuple[float, float] = (1.3, 2.4)  # [m] radii of the wider ring
    side_sector: float = math.radians(110.0)  # [rad] half-angle of the side approach
    angles: int = 72  # [-] candidates per circle (every 5°)


@dataclass(frozen=True)
class ParkingTarget:
    """A target pose and the side it may be approached from.

    ``sector`` is the half-angle around ``θ`` (the direction the target faces, e.g. a
    person's gaze or a shelf's front) where the robot may park; ``π`` means any side.
    """

    x: float  # [m]
    y: float  # [m]
    theta: float = 0.0  # [rad]
    task: ParkingTask = ParkingTask.PERSON
    sector: float = math.pi  # [rad]
    radius: float = 0.35  # [m] the target's own extent: its points do not block the sight
    #: what the ring's radius is measured to: ``"centre"`` (x, y); ``"farthest"`` of
    #: ``points`` (every one must be in range: the objects to be detected); ``"nearest"``
    #: of ``points`` (e.g. a surface's outline: its near edge)
    measure: str = "centre"
    points: tuple[tuple[float, float], ...] = ()  # [m]


@dataclass(frozen=True)
class ParkingPose:
    """A chosen parking pose, facing the target."""

    x: float  # [m]
    y: float  # [m]
    theta: float  # [rad]
    radius: float  # [m] distance to the target
    robot_distance: float  # [m] Euclidean distance from the robot (the selection criterion)

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y])

    @property
    def pose(self) -> np.ndarray:
        return np.array([self.x, self.y, self.theta])


@dataclass(frozen=True)
class ParkingResult:
    """All candidates, which ones are feasible, and the feasible ones by preference."""

    target: ParkingTarget
    candidates: np.ndarray  # (n, 3) x, y, θ [m, m, rad]
    feasible: np.ndarray  # (n,) bool: footprint clear (and free in the cost map)
    ranked: list[ParkingPose]  # feasible candidates, closest to the robot first
    #: how the candidates were drawn: "ring" (the task's own), or a person fallback
    #: ("wider_ring", "side", "ask_to_turn")
    strategy: str = "ring"

    @property
    def chosen(self) -> ParkingPose | None:
        return self.ranked[0] if self.ranked else None


def ring_radii(task: ParkingTask, options: ParkingOptions) -> tuple[float, float]:
    """Inner and outer radius of the candidate circles for a task."""
    o = options
    if task is ParkingTask.PERSON:
        inner = max(o.person_ring[0], o.personal_space + 1e-6)
        return inner, max(inner, o.person_ring[1])
    if task is ParkingTask.SURFACE:
        return o.surface_min, o.detection_range
    return o.arm_min, o.arm_reach


def measured_radius(target: ParkingTarget, xy: np.ndarray) -> np.ndarray:
    """Distance [m] from each of ``xy (n, 2)`` to the target, as ``target.measure`` says."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    if target.measure == "centre" or not target.points:
        return np.hypot(xy[:, 0] - target.x, xy[:, 1] - target.y)
    points = np.asarray(target.points, dtype=float).reshape(-1, 2)
    d = np.hypot(*(xy[:, None, :] - points[None, :, :]).transpose(2, 0, 1))
    if target.measure == "farthest":
        return d.max(axis=1)
    if target.measure == "nearest":
        return d.min(axis=1)
    raise ValueError(f"unknown measure {target.measure!r}: centre, farthest or nearest")


def candidate_poses(target: ParkingTarget, options: ParkingOptions,
                    radii_range: tuple[float, float] | None = None) -> np.ndarray:
    """Poses on the task's circles inside the target's sector, each facing the target.

    With ``target.measure`` other than ``"centre"`` the circles around ``(x, y)`` are
    spaced ``ring_step`` apart and only the poses whose :func:`measured_radius` falls
    in the task's range are kept.
    """
    inner, outer = radii_range or ring_radii(target.task, options)
    measured = target.measure != "centre" and bool(target.points)
    if measured:
        if target.task is ParkingTask.SURFACE:  # the detector's range, less a margin
            outer = min(outer, options.detection_range - options.view_margin)
        # circles around (x, y) whose poses may measure anywhere in [inner, outer]
        offsets = np.asarray(target.points, dtype=float) - (target.x, target.y)
        reach = float(np.max(np.hypot(offsets[:, 0], offsets[:, 1])))
        radii = np.arange(max(inner - reach, options.ring_step), outer + reach + 1e-9,
                          options.ring_step)
    else:
        radii = np.linspace(inner, outer, max(options.rings, 1))
    half = min(target.sector, math.pi)
    count = round(options.angles * half / math.pi)
    if count <= 1:
        offsets = np.zeros(1)  # a sector too narrow for two: straight ahead of the target
    else:
        offsets = np.linspace(-half, half, count, endpoint=half < math.pi)
    bearing = target.theta + offsets  # direction from the target to the robot
    rr, bb = np.meshgrid(radii, bearing, indexing="ij")
    x = target.x + rr * np.cos(bb)
    y = target.y + rr * np.sin(bb)
    theta = np.angle(np.exp(1j * (bb + math.pi)))  # face the target
    poses = np.c_[x.ravel(), y.ravel(), theta.ravel()]
    if measured:
        r = measured_radius(target, poses[:, :2])
        poses = poses[(r >= inner - 1e-9) & (r <= outer + 1e-9)]
    return poses


def select_parking(
    target: ParkingTarget,
    robot_xy: np.ndarray,
    obstacles: np.ndarray,
    options: ParkingOptions | None = None,
    is_free: Callable[[np.ndarray], bool] | None = None,
    *,
    footprint_radius: float,
    radii: tuple[float, float] | None = None,
) -> ParkingResult:
    """Choose where to park for ``target`` (§4.1.1).

    Parameters
    ----------
    target
        Target pose, task and approachable sector.
    robot_xy
        The robot's current position [m].
    obstacles
        ``(n, 2)`` obstacle points of the metric map [m] (the target itself included,
        e.g. the person's or the table's outline).
    options
        Radii, sampling and the clearance kept around the footprint.
    is_free
        Optional extra test of a candidate position, e.g. "inside the cost map and not
        lethal" (:meth:`Costmap.is_free`).
    footprint_radius
        The robot's footprint radius [m], e.g. :attr:`carebook.home.Robot.footprint_radius`.
    radii
        Inner and outer radius of the ring, instead of the task's (:func:`ring_radii`).

    Returns
    -------
    ParkingResult
        ``chosen`` is ``None`` when no candidate fits.
    """
    o = options or ParkingOptions()
    candidates = candidate_poses(target, o, radii)
    points = np.asarray(obstacles, dtype=float).reshape(-1, 2)
    feasible = np.ones(len(candidates), dtype=bool)
    if len(points):
        tree = cKDTree(points)
        keep_clear = footprint_radius + o.clearance
        nearest, _ = tree.query(candidates[:, :2], k=1, distance_upper_bound=keep_clear)
        feasible &= np.isinf(nearest)  # no obstacle point within footprint + clearance
        feasible &= _in_sight(candidates, target, tree, o)
    if is_free is not None:
        feasible &= np.array([is_free(c[:2]) for c in candidates], dtype=bool)
    radius = measured_radius(target, candidates[:, :2])
    distance = np.hypot(*(candidates[:, :2] - np.asarray(robot_xy, dtype=float)[:2]).T)
    order = [i for i in np.argsort(distance, kind="stable") if feasible[i]]
    ranked = [
        ParkingPose(*(float(c) for c in candidates[i]), float(radius[i]), float(distance[i]))
        for i in order
    ]
    return ParkingResult(target, candidates, feasible, ranked)


#: The person fallbacks of :func:`select_person_parking`, in the order they are tried.
PERSON_STRATEGIES = ("ring", "wider_ring", "side", "ask_to_turn")


def select_person_parking(
    target: ParkingTarget,
    robot_xy: np.ndarray,
    obstacles: np.ndarray,
    options: ParkingOptions | None = None,
    is_free: Callable[[np.ndarray], bool] | None = None,
    *,
    footprint_radius: float,
) -> ParkingResult:
    """Parking next to a person, with fallbacks when nothing in front of them fits.

    Tries :data:`PERSON_STRATEGIES` in order and returns the first result with a
    feasible pose (or the last, empty one): the task's ring in front of the person;
    the ``wide_ring``; the side approach (``side_sector``); any side, the robot then
    asking the person to turn towards it.  Every pose stays outside the personal space.
    Parameters as :func:`select_parking`.
    """
    o = options or ParkingOptions()
    inner = ring_radii(ParkingTask.PERSON, o)[0]
    wide = (max(inner, o.wide_ring[0]), max(inner, o.wide_ring[1]))
    sectors = {"ring": target.sector, "wider_ring": target.sector,
               "side": max(target.sector, o.side_sector), "ask_to_turn": math.pi}
    result = None
    for strategy in PERSON_STRATEGIES:
        attempt = replace(target, sector=sectors[strategy])
        result = replace(select_parking(attempt, robot_xy, obstacles, o, is_free,
                                        footprint_radius=footprint_radius,
                                        radii=None if strategy == "ring" else wide),
                         strategy=strategy)
        if result.ranked:
            break
    return result


def _in_sight(
    candidates: np.ndarray, target: ParkingTarget, tree: cKDTree, options: ParkingOptions
) -> np.ndarray:
    """True where the segment candidate → target (outside the target radius) is clear."""
    start = candidates[:, :2]
    span = np.array([target.x, target.y]) - start
    length = np.hypot(span[:, 0], span[:, 1])
    reach = np.maximum(length - target.radius, 0.0)  # stop at the target's own extent
    steps = np.arange(0.0, float(reach.max(initial=0.0)) + options.sight_step, options.sight_step)
    frac = steps[None, :] / np.maximum(length[:, None], 1e-9)
    samples = start[:, None, :] + frac[..., None] * span[:, None, :]
    nearest, _ = tree.query(samples.reshape(-1, 2), distance_upper_bound=options.sight_clearance)
    blocked = np.isfinite(nearest).reshape(frac.shape) & (steps[None, :] <= reach[:, None])
    return ~blocked.any(axis=1)


def largest_clear_spot(
    surface: np.ndarray, objects: np.ndarray, margin: float = 0.05, step: float = 0.02
) -> np.ndarray:
    """Centre of the largest clear part of a surface, for releasing an object (§4.1.1).

    The seed takes the largest convex hull on the surface plane that encloses no object.
    Here the surface is a convex polygon and the spot is the point of it farthest from
    both the objects on it and its edges (the centre of the largest empty disc), found on
    a ``step`` grid — the same answer for a clear rectangle, and robust to clutter.

    Parameters
    ----------
    surface
        ``(k, 2)`` convex outline of the surface, counter-clockwise [m].
    objects
        ``(n, 2)`` points of the objects standing on it [m].
    margin
        Keep this far from the edges [m].
    step
        Grid spacing [m].
    """
    surface = np.asarray(surface, dtype=float)
    lo, hi = surface.min(axis=0), surface.max(axis=0)
    gx, gy = np.meshgrid(np.arange(lo[0], hi[0] + step, step), np.arange(lo[1], hi[1] + step, step))
    grid = np.c_[gx.ravel(), gy.ravel()]
    a, d = surface, np.roll(surface, -1, axis=0) - surface
    cross = d[None, :, 0] * (grid[:, None, 1] - a[None, :, 1]) - d[None, :, 1] * (
        grid[:, None, 0] - a[None, :, 0]
    )
    edge_distance = (cross / np.hypot(d[:, 0], d[:, 1])).min(axis=1) - margin
    clearance = edge_distance
    objects = np.asarray(objects, dtype=float).reshape(-1, 2)
    if len(objects):
        clearance = np.minimum(clearance, cKDTree(objects).query(grid)[0])
    return grid[int(np.argmax(clearance))]


def rule_breaks(result: ParkingResult, options: ParkingOptions | None = None) -> list[str]:
    """The §4.1.1 parking rules the chosen pose breaks, in words (``[]``: none).

    Every task: the pose faces the target and lies in the target's sector.  A person:
    outside the personal space.  A surface: within the detector's range.  Grasp and
    release: within the arm's reach.
    """
    o = options or ParkingOptions()
    target, pose = result.target, result.chosen
    if pose is None:
        return [f"no feasible parking pose for the {target.task} target"]
    offset = pose.xy - np.array([target.x, target.y])
    distance = float(np.hypot(*offset))
    breaks = []
    side = abs(math.remainder(math.atan2(offset[1], offset[0]) - target.theta, 2 * math.pi))
    if side > target.sector + 1e-9:
        breaks.append(f"the pose is {math.degrees(side):.0f}° off the target's front, "
                      f"outside its ±{math.degrees(target.sector):.0f}° sector")
    facing = abs(math.remainder(pose.theta - math.atan2(-offset[1], -offset[0]), 2 * math.pi))
    if facing > 1e-6:
        breaks.append(f"the robot looks {math.degrees(facing):.1f}° away from the target")
    if target.task is ParkingTask.PERSON and distance <= o.personal_space:
        breaks.append(f"{distance:.2f} m from the person, inside the "
                      f"{o.personal_space:g} m personal space")
    if target.task is ParkingTask.SURFACE and distance > o.detection_range:
        breaks.append(f"{distance:.2f} m from the surface, beyond the detector's "
                      f"{o.detection_range:g} m")
    if target.task in (ParkingTask.GRASP, ParkingTask.RELEASE) and distance > o.arm_reach:
        breaks.append(f"{distance:.2f} m from the object, beyond the arm's {o.arm_reach:g} m")
    return breaks
