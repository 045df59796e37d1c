"""Putting down a box held by the high-shelf grasp: the strategy of seed 001 §4.3.2 run
backwards, then a push that clears the edge.

After the shelf strategy (:mod:`.shelf_grasp`) the dominant finger c lies on the box's
top and the residual fingers a, b are curled *under* it, so the box cannot be landed
flat on a table and let go the way the table grasp's box is
(:func:`~.grasping.release_on_surface`): the residual fingers would be trapped between
box and table.  The release reverses the grasp at a surface edge the robot stands
square in front of:

1. **Over the edge** — the hand carries the box over the edge, its near end
   overhanging just enough that the residual fingers (measured from the hand's own
   links, not assumed) are :data:`RESIDUAL_CLEARANCE` beyond the edge, as they were
   beyond the shelf's edge at the snap; the box's centre of mass stays over the
   surface.
2. **Landing** — the box lands compliantly on the surface under the admittance law
   along ``ŝ_n`` (§4.3.1's landing with the box in the hand), the force bounded.
3. **Un-snap** — the hold is released; the dominant finger keeps pressing on the box
   (``F_d``) while the residual fingers open and swing down, clear of the surface.
4. **Withdraw** — the dominant finger lifts off; the hand leaves out over the edge.
5. **Push** — the overhanging box is pushed in along ``−ŝ_l`` by the residual
   fingertips, straightened, low on its end face (below its centre of mass, so it
   slides, not tips), until its near end is :data:`PUSH_INSIDE` in from the edge.

The box now stands upright on the surface near its edge, the hand away; a re-grasp
from above (the table strategy, §4.3.1) takes it to a spot anywhere on the surface
(:func:`carebook.tasks.handling.bring_pill_box_to_table`).
"""

from __future__ import annotations

import numpy as np

from carebook.home import Home
from carebook.home.bullet import pb
from carebook.skills.manipulation.arm_control import ArmController
from carebook.skills.manipulation.grasp_states import Surface
from carebook.skills.manipulation.grasping import GraspOptions, ReleaseResult
from carebook.skills.manipulation.hand import (
    FINGERS,
    SHELF_OPEN,
    TIP_RADIUS,
    fingertip_offset,
    joints,
    posture,
)
from carebook.skills.manipulation.kinematics import HandPose, base_rotation, base_to_world
from carebook.skills.manipulation.reaches import READY
from carebook.skills.manipulation.redundancy import reach
from carebook.skills.manipulation.shelf_grasp import TUCKED

RESIDUAL = ("a", "b")
RESIDUAL_CLEARANCE = 0.005  # [m] the residual fingers beyond the edge at the landing
COM_MARGIN = 0.01  # [m] the box's centre at least this far in from the edge
HOLD_PRESS = 0.3  # [N] the dominant finger on the box while the residual fingers open
#: (lightly: its tip is over the overhang, and a firm press there would tip the box)
PUSH = posture({}, curl=0.0)  # every finger straight along the palm axis
PUSH_HEIGHT = 0.018  # [m] the residual fingertips' centres above the surface
PUSH_START = 0.025  # [m] the fingertips start this far out from the box's near end
PUSH_INSIDE = 0.05  # [m] the box's near end ends this far in from the edge
UPRIGHT = np.cos(np.radians(10.0))  # the box's up axis within 10° of the normal
#: the residual fingers' links whose positions bound them (each a 1 cm cylinder or tip)
RESIDUAL_LINKS = tuple(f"finger_{f}_{part}" for f in RESIDUAL
                       for part in ("link_2", "link_3", "tip"))


def holds_by_shelf_grip(home: Home) -> bool:
    """True when the hand holds an object the shelf way: the palm axis ``z_G`` runs along
    the surface rather than down onto it (the table grip's palm faces down)."""
    if home.robot.held is None:
        return False
    _, quat = home.robot.link_pose("grasp_frame")
    z = np.array(pb.getMatrixFromQuaternion(list(quat))).reshape(3, 3)[:, 2]
    return bool(z[2] > -0.7)


def _corners(home: Home, name: str) -> tuple[np.ndarray, np.ndarray]:
    """The object's eight box corners (8, 3) [m, world] and its rotation (3, 3)."""
    pos, quat = home.object_pose(name)
    rot = np.array(pb.getMatrixFromQuaternion(list(quat))).reshape(3, 3)
    half = np.asarray(home.layout.objects[name].size, float) / 2
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    return pos + (signs * half) @ rot.T, rot


def release_shelf_grip(ctl: ArmController, name: str, surface: Surface,
                       options: GraspOptions | None = None) -> ReleaseResult:
    """Put the object ``name``, held by the shelf grasp, down on ``surface`` at the edge
    the robot faces, and push it clear of the edge (steps 1–5 of the module).

    The robot must stand square in front of that edge with the edge within the arm's
    reach (the hand's grasp frame ~0.55–0.8 m ahead at table height).  ``spot`` of the
    result is the centre the box was meant to reach, ``rest`` where it came to rest.
    """
    o = options or GraspOptions()
    home, robot = ctl.home, ctl.robot
    body = home.bodies[name]
    base = robot.base_pose()
    rot = base_rotation(base).T  # world -> base
    n_w = np.asarray(surface.normal, float)
    normal = rot @ n_w
    hand_xy = robot.link_pose("grasp_frame")[0][:2]
    s_w, d = surface.nearest_edge(hand_xy, np.array(base[:2]))
    if not np.isfinite(d):
        return ReleaseResult(False, f"no edge of the {surface.name} faces the robot",
                             np.full(2, np.nan), home.object_position(name))
    edge = float(hand_xy @ s_w[:2] + d)  # the edge's coordinate along ŝ_l
    corners, _ = _corners(home, name)
    centre = home.object_position(name)
    residual = np.array([robot.link_pose(link)[0] for link in RESIDUAL_LINKS])
    inner = float((residual @ s_w).min()) - TIP_RADIUS  # the residual fingers' inner side
    shift = edge + RESIDUAL_CLEARANCE - inner  # along ŝ_l
    if float(centre @ s_w) + shift > edge - COM_MARGIN:
        return ReleaseResult(False, "the residual fingers sit too far under the box: it "
                             "would overhang the edge past its centre", np.full(2, np.nan),
                             centre)
    drop = surface.height + 0.03 - float(corners[:, 2].min())
    move = rot @ (shift * s_w) + drop * normal
    held = ctl.commanded_pose()
    target = centre[:2] + shift * s_w[:2]
    above = HandPose(held.position + move + 0.06 * normal, held.rotation)
    # in joint space, the IK solved from the carrying posture or else from the shelf
    # grasp's tucked one (from the hand pulled in over the base it can stall)
    over = next((r for r in (reach(ctl.arm, q, above) for q in
                             (ctl.state.q, reach(ctl.arm, READY, TUCKED).q)) if r.reached),
                None)
    if not (over is not None and ctl.move_joints(over.q)
            and ctl.move_to(HandPose(held.position + move, held.rotation))):
        return ReleaseResult(False, f"the arm did not reach over the {surface.name}'s edge",
                             target, home.object_position(name))
    # 2. landing, the box in the hand
    ctl.tare()
    landing = ctl.land(normal, depth=0.08, force=o.landing_force, surface=surface.body)
    # 3. un-snap: the dominant finger presses while the residual fingers open
    robot.detach()
    adm = ctl.admittance
    adm.f_d = HOLD_PRESS * normal
    robot.limit_joint_forces(dict.fromkeys((j for f in RESIDUAL for j in joints(f)), None))
    robot.set_joint_positions({j: SHELF_OPEN[j] for f in RESIDUAL for j in joints(f)},
                              teleport=False)
    dt = home.options.dt
    for _ in range(int(0.6 / dt)):
        ctl.servo(adm.x, adm.step(ctl.external_force(), dt), held.rotation)
    # 4. the dominant finger lifts off; the hand leaves out over the edge
    s_b = rot @ s_w
    up = ctl.commanded_pose()
    ctl.move_to(HandPose(up.position + 0.04 * normal, held.rotation), speed=0.05)
    ctl.move_to(HandPose(up.position + 0.10 * normal + 0.10 * s_b, held.rotation), speed=0.1)
    on_edge = _resting(home, name, surface)
    if not on_edge:
        return ReleaseResult(False, f"the box did not stay upright on the {surface.name} "
                             "when the fingers let go", target, home.object_position(name),
                             landing)
    corners, _ = _corners(home, name)
    target = home.object_position(name)[:2] \
        + ((edge - PUSH_INSIDE) - float((corners @ s_w).max())) * s_w[:2]
    pushed = push_in(ctl, name, surface, s_w, edge)
    rest = home.object_position(name)
    home.sync_semantic_map()
    corners, _ = _corners(home, name)
    inside = edge - float((corners @ s_w).max())
    ok = pushed and _resting(home, name, surface) and inside > 0.5 * PUSH_INSIDE \
        and not robot.contacts(body)
    reason = (f"the box stands on the {surface.name}, {inside * 100:.0f} cm in from its edge"
              if ok else f"the push left the box {inside * 100:.0f} cm in from the edge"
              if pushed else "the hand could not push the box in from the edge")
    return ReleaseResult(bool(ok), reason, target, rest, landing)


def push_in(ctl: ArmController, name: str, surface: Surface, s_w: np.ndarray,
            edge: float) -> bool:
    """Push the box in from the edge (coordinate ``edge`` along ``ŝ_l``, ``s_w``) with
    the residual fingertips, the fingers straight, low on its near end face, until that
    end is :data:`PUSH_INSIDE` in from the edge; then take the hand back out and up."""
    home, robot = ctl.home, ctl.robot
    base = robot.base_pose()
    rot = base_rotation(base).T
    normal = rot @ np.asarray(surface.normal, float)
    s_b = rot @ s_w
    robot.set_joint_positions(PUSH, teleport=False)
    for _ in range(int(0.4 / home.options.dt)):
        ctl.step(np.zeros(6))
    hand = ctl.commanded_pose()
    tip = np.mean([base_to_world(base, hand.position + hand.rotation @ fingertip_offset(f, PUSH))
                   for f in RESIDUAL], axis=0)  # world
    corners, _ = _corners(home, name)
    near = float((corners @ s_w).max())
    across = np.array([-s_w[1], s_w[0], 0.0])
    goal = tip + ((home.object_position(name) - tip) @ across) * across \
        + ((near + PUSH_START) - tip @ s_w) * s_w
    goal[2] = surface.height + PUSH_HEIGHT
    offset = rot @ (goal - tip)
    start = HandPose(hand.position + offset, hand.rotation)
    if not (ctl.move_to(HandPose(start.position + 0.08 * normal, hand.rotation))
            and ctl.move_to(start)):
        return False
    length = (near + PUSH_START) - (edge - PUSH_INSIDE) + TIP_RADIUS
    pushed = ctl.move_to(HandPose(start.position - length * s_b, hand.rotation), speed=0.04)
    back = ctl.commanded_pose()
    ctl.move_to(HandPose(back.position + 0.06 * s_b, hand.rotation), speed=0.08)
    ctl.move_to(HandPose(back.position + 0.10 * s_b + 0.12 * normal, hand.rotation))
    robot.set_joint_positions({j: SHELF_OPEN[j] for f in FINGERS for j in joints(f)},
                              teleport=False)
    return pushed


def _resting(home: Home, name: str, surface: Surface) -> bool:
    """The object stands upright on ``surface``, touching it, still."""
    body = home.bodies[name]
    _, rot = _corners(home, name)
    size = np.asarray(home.layout.objects[name].size, float)
    pos = home.object_position(name)
    upright = float(np.abs(rot.T @ surface.normal).max()) > UPRIGHT \
        and abs(rot[:, 2] @ surface.normal) > UPRIGHT
    level = abs(pos[2] - (surface.height + size[2] / 2)) < 0.01
    touching = bool(pb.getContactPoints(body, surface.body, physicsClientId=home.client))
    return bool(upright and level and touching)
