"""Initial grasp states for the table and the high shelf, ranked by feasibility (seed 001
§4.3, Eqs. 8–11, Figs. 8–9).

A grasp state ``GS = [x_G, q]`` is the palm frame {G} (here the URDF's ``grasp_frame``,
z out of the palm towards the fingertips, x the closing axis) and the finger joints.
The strategies need the object's pose and bounding box and, of the supporting surface,
its normal ``ŝ_n`` and ``ŝ_l``, the in-plane unit vector perpendicular to the surface
edge closest to the object, pointing out over that edge (Fig. 9).

* **Table** (§4.3.1): the palm sits ``λ`` above the object's base along ``ŝ_n``
  (``p_OG = λ ŝ_n``) facing the surface, its second axis along ``û`` — each normal of a
  bounding-box face not parallel to the surface — so four IGSs (Eq. 8 with carebook's
  palm axes: ``z_G = −ŝ_n``, ``y_G = û``, ``x_G = y_G × z_G``).
* **High shelf** (§4.3.2): the dominant fingertip's target is above the object,
  ``p_N = p_O + ε ŝ_n``, produced only when the finger reaches further than the object
  is from the edge (Eq. 9); its orientation is ``R_N = [ŝ_l × ŝ_n, ŝ_l, ŝ_n]`` (Eq. 10)
  turned about its x axis by several ``θ ∈ [−π/2, π/2]`` for a set of IGSs.  With
  carebook's hand that becomes a palm beyond the edge, fingers pointing back over the
  shelf along ``−ŝ_l`` and tilted down, dominant finger c on top, residual fingers a, b
  below (``x_G`` tilted from ``−ŝ_n``).

:func:`rank_grasp_states` keeps the IGSs the arm reaches (inverse kinematics from the
current joints, §4.2) whose hand and arm clear the scene, best first.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from carebook.home import Home
from carebook.home.bullet import pb
from carebook.skills.manipulation.hand import (
    FINGER_LENGTH,
    SHELF_OPEN,
    TABLE_OPEN,
    TIP_RADIUS,
    fingertip_offset,
)
from carebook.skills.manipulation.kinematics import (
    ArmKinematics,
    HandPose,
    base_rotation,
    world_to_base,
)
from carebook.skills.manipulation.redundancy import reach

#: grasp_frame to the tips of the table posture's fingers along z_G [m]: where the palm is
#: when the fingertips touch the surface (URDF: fingers from hand z 0.04; grasp frame 0.1)
TABLE_TIP_DEPTH = 0.0475


@dataclass(frozen=True)
class ObjectBox:
    """An object's bounding box: centre (3,), rotation (3, 3) and size (3,) [m], world."""

    center: np.ndarray
    rotation: np.ndarray
    size: np.ndarray

    def base_point(self, normal: np.ndarray) -> np.ndarray:
        """The centre of the face resting on a surface with normal ``normal``."""
        half = np.abs(self.rotation.T @ normal) @ (np.asarray(self.size) / 2)
        return self.center - half * normal


@dataclass(frozen=True)
class Surface:
    """A supporting surface: its large object's name and body, height [m], normal and
    outline (k, 2) [m, world] (from the semantic map)."""

    name: str
    body: int
    height: float
    outline: np.ndarray
    normal: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))

    def nearest_edge(self, xy: np.ndarray, toward: np.ndarray | None = None
                     ) -> tuple[np.ndarray, float]:
        """``(ŝ_l, d)``: the outward unit vector perpendicular to the edge closest to
        ``xy``, and the distance to it [m] (Fig. 9); with ``toward`` (the robot's xy) only
        edges facing that point count."""
        a = self.outline
        b = np.roll(a, -1, axis=0)
        best = (np.zeros(3), np.inf)
        for p, q in zip(a, b, strict=True):
            e = (q - p) / np.linalg.norm(q - p)
            out = np.array([e[1], -e[0]])  # outward for a counter-clockwise outline
            d = float((np.asarray(xy) - p) @ -out)
            if toward is not None and (np.asarray(toward) - p) @ out <= 0:
                continue
            if d < best[1]:
                best = (np.array([out[0], out[1], 0.0]), d)
        return best


@dataclass(frozen=True)
class GraspState:
    """An initial grasp state: ``strategy`` (``table``/``shelf``), the palm pose (world),
    the finger posture and a ``label`` saying which face or angle produced it."""

    strategy: str
    palm: HandPose
    fingers: dict[str, float]
    label: str
    aperture: float  # [m] the object width the fingers close on
    cost: float = 0.0  # a preference penalty (the shelf's turned hands cost |θ| / 10)
    inset: float = 0.0  # [m] shelf: the dominant fingertip's landing in from the box's end


def observed_box(home: Home, name: str, rng: np.random.Generator | None = None,
                 position_noise: float = 0.0, yaw_noise: float = 0.0) -> ObjectBox:
    """The object's box as a pose estimate sees it: the simulation's pose plus seeded
    Gaussian noise (``position_noise`` [m] in the plane, ``yaw_noise`` [rad])."""
    pos, quat = pb.getBasePositionAndOrientation(home.bodies[name], physicsClientId=home.client)
    rot = np.array(pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
    center = np.array(pos)
    if rng is not None and (position_noise or yaw_noise):
        center[:2] += rng.normal(0.0, position_noise, 2)
        a = rng.normal(0.0, yaw_noise)
        c, s = np.cos(a), np.sin(a)
        rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]]) @ rot
    return ObjectBox(center, rot, np.array(home.layout.objects[name].size, dtype=float))


def surface_of(home: Home, name: str) -> Surface:
    """The supporting surface of large object ``name`` from the semantic map."""
    large = home.semantic_map.large_objects[name]
    corners = np.array(large.supporting_surface, dtype=float)
    outline = corners[:, :2]
    centre = outline.mean(axis=0)
    order = np.argsort(np.arctan2(outline[:, 1] - centre[1], outline[:, 0] - centre[0]))
    return Surface(name, home.bodies[name], float(corners[:, 2].max()), outline[order])


def _frame(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> np.ndarray:
    return np.column_stack([x, y, z])


def table_grasp_states(box: ObjectBox, surface: Surface, lam: float = 0.03
                       ) -> list[GraspState]:
    """The four IGSs of the table strategy (§4.3.1, Eq. 8): palm ``TABLE_TIP_DEPTH + lam``
    above the object's base, facing the surface, ``y_G`` along each side face normal."""
    n = surface.normal
    origin = box.base_point(n) + (TABLE_TIP_DEPTH + lam) * n
    out = []
    for axis in range(3):
        u0 = box.rotation[:, axis]
        if abs(u0 @ n) > 0.5:
            continue  # that face is parallel to the surface
        for sign, tag in ((1.0, "+"), (-1.0, "-")):
            u = sign * u0
            z = -n
            x = np.cross(u, z)
            closing = int(np.argmax(np.abs(box.rotation.T @ x)))
            out.append(GraspState("table", HandPose(origin, _frame(x, u, z)), dict(TABLE_OPEN),
                                  f"u={tag}{'xyz'[axis]}_O", float(box.size[closing])))
    return out


def shelf_grasp_states(box: ObjectBox, surface: Surface, toward: np.ndarray,
                       epsilon: float = 0.0,
                       thetas: tuple[float, ...] = (-0.3, -0.15, 0.0, 0.15, 0.3),
                       tilts: tuple[float, ...] = (0.1, 0.15, 0.2),
                       insets: tuple[float, ...] = (0.04, 0.025),
                       squares: tuple[float, ...] = (1.0, 0.5, 0.0)) -> list[GraspState]:
    """IGSs of the high-shelf strategy (§4.3.2, Eqs. 9–10), one per inset, tilt, square
    and ``θ``.

    The dominant fingertip (finger c) targets the box's top ``ε`` above it (Eq. 9), each
    of ``insets`` [m] in from the box's end nearest the edge facing ``toward`` (the
    robot; a smaller inset keeps the hand further out, for a box further in);
    the palm's axis ``z_G`` points back over the shelf along ``−ŝ_l``, tilted down by
    ``tilt`` [rad] and turned, when the box is turned on the shelf, by each of
    ``squares`` of the box's turn (1: square to the box's end face; 0: square to the
    edge, Eq. 10's ``R_N`` from ``ŝ_l``; a hand square to a turned box pokes a residual
    finger into the shelf's face, one square to the edge lands beside the box's
    centre line less squarely), and ``θ`` turns the hand about its palm axis (Eq. 10's
    set of angles).  The
    palm is placed by the fingers' forward kinematics in :data:`~.hand.SHELF_OPEN`
    (:func:`~.hand.fingertip_offset`), so the residual fingers' roots end up below the
    shelf top, beyond its edge.  None when the box's near end is further from the edge
    than the dominant finger reaches (Eq. 9's ``|p_GN| > d``).
    """
    n = surface.normal
    s_l, d = surface.nearest_edge(box.center[:2], toward)
    half_along = box.size @ np.abs(box.rotation.T @ s_l) / 2
    near = d - half_along  # the box's near end to the edge
    if not np.isfinite(d) or near + min(insets) > FINGER_LENGTH:
        return []
    top = box.base_point(n) + (box.size @ np.abs(box.rotation.T @ n)) * n
    # the hand faces the box's end nearest the edge square on (the box may be turned on
    # the shelf): u is that end face's normal, the side axis of the box closest to ŝ_l
    sides = [sign * box.rotation[:, k] for k in range(3) if abs(box.rotation[:, k] @ n) < 0.5
             for sign in (1.0, -1.0)]
    k_best = int(np.argmax([a @ s_l for a in sides]))
    u = sides[k_best] - (sides[k_best] @ n) * n
    u /= np.linalg.norm(u)
    half_u = float(box.size @ np.abs(box.rotation.T @ u)) / 2
    offset = fingertip_offset("c", SHELF_OPEN)  # tip centre in the grasp frame
    out = []
    for inset in insets:
        if near + inset > FINGER_LENGTH:
            continue
        tip_c = top + (half_u - inset) * u + (epsilon + TIP_RADIUS) * n
        for square, tilt in ((sq, t) for sq in _distinct(squares, u, s_l) for t in tilts):
            facing = square * u + (1.0 - square) * (s_l - (s_l @ n) * n)
            facing /= np.linalg.norm(facing)
            z0 = -np.cos(tilt) * facing - np.sin(tilt) * n
            x0 = -n - (-n @ z0) * z0  # down, perpendicular to the palm axis: c to a and b
            x0 /= np.linalg.norm(x0)
            y0 = np.cross(z0, x0)
            for theta in thetas:
                c, s = np.cos(theta), np.sin(theta)
                x = c * x0 + s * y0
                rotation = _frame(x, np.cross(z0, x), z0)
                cost = (abs(theta) + abs(tilt - tilts[0]) + 2 * abs(inset - insets[0])
                        + (1.0 - square)) / 10
                out.append(GraspState("shelf", HandPose(tip_c - rotation @ offset, rotation),
                                      dict(SHELF_OPEN), f"inset={inset:.3f} tilt={tilt:.2f} "
                                      f"square={square:.1f} theta={theta:+.2f}",
                                      float(box.size[2]), cost, inset))
    return out


def _distinct(squares: tuple[float, ...], u: np.ndarray, s_l: np.ndarray) -> list[float]:
    """``squares`` that turn the hand differently: one only when the box is square to the
    edge (every fraction of no turn is the same hand)."""
    return list(squares) if float(u @ s_l) < 1.0 - 1e-9 else list(squares[:1])


@dataclass(frozen=True)
class RankedGraspState:
    """An IGS with what the checks found: reachable by IK, clear of the scene, score."""

    state: GraspState
    reachable: bool
    collision_free: bool
    q: np.ndarray
    limit_distance: float
    score: float

    @property
    def feasible(self) -> bool:
        return self.reachable and self.collision_free


def arm_collisions(home: Home, q: dict[str, float], ignore: tuple[int, ...] = (),
                   margin: float = 0.005) -> list[str]:
    """Names of the bodies the arm and hand would touch at joint positions ``q`` (tried
    on the robot, then put back)."""
    robot, c = home.robot, home.client
    before = robot.joint_positions()
    for name, v in q.items():
        pb.resetJointState(robot.body, robot.joints[name], v, 0.0, physicsClientId=c)
    arm_links = [i for n, i in robot.links.items()
                 if n.startswith(("arm_", "finger_", "hand", "wrist"))]
    names = {b: n for n, b in home.bodies.items()}
    hits = set()
    for body in names:
        if body == robot.body or body in ignore:
            continue
        for link in arm_links:
            if pb.getClosestPoints(robot.body, body, margin, linkIndexA=link, physicsClientId=c):
                hits.add(names[body])
                break
    for name, v in before.items():
        pb.resetJointState(robot.body, robot.joints[name], v, 0.0, physicsClientId=c)
    return sorted(hits)


def rank_grasp_states(home: Home, states: list[GraspState], arm: ArmKinematics,
                      q0: np.ndarray, ignore: tuple[int, ...] = ()) -> list[RankedGraspState]:
    """Rank IGSs: reachable (IK from ``q0``) and collision-free first, then by a score:
    the IK solution's distance to the joint limits, less half the aperture (narrow
    grasps first), less the state's preference cost."""
    base = home.robot.base_pose()
    rot = base_rotation(base)
    out = []
    for gs in states:
        target = HandPose(world_to_base(base, gs.palm.position), rot.T @ gs.palm.rotation)
        result = reach(arm, q0, target)
        free = not arm_collisions(home, {**arm.named(result.q), **gs.fingers}, ignore) \
            if result.reached else False
        distance = float(arm.normalised_limit_distance(result.q).min())
        score = distance - 0.5 * gs.aperture - gs.cost
        out.append(RankedGraspState(gs, result.reached, free, result.q, distance, score))
    return sorted(out, key=lambda r: (not r.feasible, -r.score))
