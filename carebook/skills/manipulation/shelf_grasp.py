"""Grasping the pill box from a high shelf (seed 001 §4.3.2, Fig. 11).

The robot cannot reach over a high box, so it drags it to the edge first:

1. **IGS** — one of :func:`~.grasp_states.shelf_grasp_states`, ranked by IK (solved from
   :data:`TUCKED`) and collisions: the hand beside the shelf's front face, square to
   the box's near end, the dominant finger (c) reaching over onto the box, the residual
   fingers (a, b) open below the shelf top.
2. **PGS** — the dominant finger lands on the box under the admittance law (the
   table's landing applied to one finger).
3. The residual fingers close by the force law ``q̇_r = K (f_ref − |f_N|)`` until they
   press on the shelf's front face.
4. The arm moves along ``ŝ_l`` (out over the edge) while the dominant finger keeps
   pressing, so friction drags the box, until the dominant fingertip (the hand's own
   kinematics) is where the box's near end overhangs by ``OVERHANG − SLIDE_PAST``;
   then, pressing lightly so the box does not tip, the hand goes on until the residual
   fingers are clear of the face ("when the surface constraint vanishes for the
   residual finger") and the box overhangs by :data:`OVERHANG`.  Only the fingertip
   may press: the press point must lie further in from the box's leading bottom edge
   than ``μ h`` (shelf friction times the box's height), or the drag tips the box over
   that edge instead of sliding it (:data:`~.hand.SHELF_TIP_CURL`).
5. The snap: the residual fingers close fast and curl under the overhanging box; force
   closure on the measured contacts, then (``GraspOptions.attach``) the hold
   constraint, and the hand withdraws with the box (**FGS**).
6. When the FGS fails, the hand opens, withdraws, looks at the box again — now nearer
   the edge — and runs the strategy once more from the best IGS for where the box now
   lies (:data:`SHELF_ATTEMPTS` runs in all; ``attempts`` of the result); when that
   fails too it takes the box from above with the table strategy (``strategy`` of the
   result: ``"shelf, then from above"``); a box too far in for the dominant finger
   (Eq. 9) is taken from above at once (``"from above"``).  carebook's robot reaches
   over a 1.75 m shelf (RAMCIP's could not, which is why the seed drags).

**The hand, for this strategy.**  ``care_robot.urdf``'s residual fingers' roots sit 6 cm
below the dominant finger's (the hand closes along its x axis), and its fingers used to
flex only 0.2 rad past straight towards the palm.  With the dominant finger straight on
a 5 cm box the residual fingers were then at the box's own height: the dragged box ran
into them and they could never get under it.  The IGSs bend the dominant finger back
(:data:`~.hand.SHELF_OPEN`) so the hand sits low with the residual roots below the shelf
top, and the URDF's distal finger joints now flex 1 rad towards the palm (a real hand's
fingers curl; the snap needs the residual fingertips to curl up under the box).  The
proximal joints, which set the table grasp's closing, are unchanged.  The bench counts
which strategy held each box.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from carebook.skills.manipulation.admittance import Admittance, AdmittanceOptions
from carebook.skills.manipulation.arm_control import ArmController
from carebook.skills.manipulation.grasp_states import (
    ObjectBox,
    Surface,
    observed_box,
    rank_grasp_states,
    shelf_grasp_states,
)
from carebook.skills.manipulation.grasping import (
    GraspOptions,
    GraspResult,
    closure_of,
    grasp_from_table,
)
from carebook.skills.manipulation.hand import (
    CLOSING,
    SHELF_OPEN,
    TABLE_OPEN,
    finger_forces,
    joints,
    release_fingers,
)
from carebook.skills.manipulation.kinematics import HandPose, base_rotation, world_to_base
from carebook.skills.manipulation.reaches import READY
from carebook.skills.manipulation.redundancy import reach

RESIDUAL = ("a", "b")
PRESS_FORCE = 5.0  # [N] the dominant finger on the box
RESIDUAL_FORCE = 1.5  # f_ref [N] of the residual fingers' force law
RESIDUAL_GAIN = 0.6  # K [rad/(s N)]
SLIDE_SPEED = 0.03  # [m/s]
SHELF_ATTEMPTS = 2  # runs of the strategy, each from a new IGS, before the from-above grasp
SNAP_CURL = 0.4  # [rad] each residual distal joint curls by this in the snap
SLIDE_SLACK = 0.04  # [m] the drag's longest run past its plan (the box slips a little)
SLIDE_PAST = 0.015  # [m] the hand goes on this far, pressing lightly, after the drag
#: [m] the box's near end overhangs the edge by this at the snap (the drag stops
#: ``OVERHANG − SLIDE_PAST`` short): the residual fingertips curl ~1.5 cm under the
#: box, and a dominant fingertip pressing beyond the edge tips a box that overhangs
#: much more (its centre is 6 cm in from its end)
OVERHANG = 0.035
LIGHT_PRESS = 0.5  # [N] the dominant finger's press meanwhile
OVER_SHELF = np.array([0.35, 0.0, 1.95])  # [m] base frame: where the hand turns down
#: the hand tucked in front of the chest, pointing forward at shelf height (base frame):
#: where the shelf strategy starts (its IGSs are solved from here)
TUCKED = HandPose(np.array([0.35, 0.0, 1.85]),
                  np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]))


def tuck_for_shelf(ctl: ArmController) -> bool:
    """Bring the arm to :data:`TUCKED` with the hand in :data:`~.hand.SHELF_OPEN`."""
    ctl.robot.set_joint_positions(SHELF_OPEN, teleport=False)
    return ctl.move_joints(reach(ctl.arm, READY, TUCKED).q)


def _residual_step(ctl: ArmController, f_ref: float, gain: float) -> None:
    """One step of ``q̇_r = K (f_ref − |f_N|)`` on the residual fingers' proximal joints."""
    robot, dt = ctl.robot, ctl.home.options.dt
    forces = finger_forces(robot)
    q = robot.joint_positions()
    targets = {}
    for f in RESIDUAL:
        j1 = joints(f)[0]
        lo, hi = robot.limits[j1]
        rate = gain * (f_ref - forces[f])
        targets[j1] = float(np.clip(q[j1] + CLOSING[f] * rate * dt * 4, lo, hi))
    robot.set_joint_positions(targets, teleport=False)


def grasp_from_shelf(ctl: ArmController, name: str, box: ObjectBox, surface: Surface,
                     options: GraspOptions | None = None,
                     look: Callable[[], ObjectBox] | None = None,
                     attempts: int = SHELF_ATTEMPTS) -> GraspResult:
    """Grasp object ``name`` (estimated ``box``) from the high shelf ``surface``.

    Up to ``attempts`` runs of the strategy, each from the best IGS for a new look at the
    box (``look()``; default the simulation's pose): a failed drag or snap leaves the box
    nearer the edge, so the next IGS is planned where it now lies (the seed ranks
    several IGSs, §4.3).  Then, or at once when Eq. 9 rules the strategy out, from above.
    """
    o = options or GraspOptions()
    home, robot = ctl.home, ctl.robot
    body = home.bodies[name]
    look = look or (lambda: observed_box(home, name))
    t0 = home.clock.now
    start_z = float(home.object_position(name)[2])
    toward = np.array(robot.base_pose()[:2])
    why = ""
    result = None
    tried = 0
    for attempt in range(1, attempts + 1):
        if attempt > 1:
            box = look()
            if box.center[2] < surface.height:
                return GraspResult(False, "shelf", f"{why}; then the box fell off the "
                                   f"{surface.name}", result.candidates, result.chosen,
                                   result.landing, result.closure,
                                   duration=home.clock.now - t0, attempts=attempt - 1)
        states = shelf_grasp_states(box, surface, toward)
        if not states:  # Eq. 9: the seed's strategy does not apply; this robot reaches over
            return _take_from_above(ctl, name, surface, o, t0, "from above" if attempt == 1
                                    else "shelf, then from above",
                                    "the box is further from the edge than the dominant "
                                    "finger reaches; from above: ", look, attempt - 1)
        candidates = rank_grasp_states(home, states, ctl.arm, ctl.state.q, ignore=(body,))
        if not candidates[0].feasible:  # none of its IGSs: the robot reaches over
            if attempt == 1:
                return _take_from_above(ctl, name, surface, o, t0, "from above",
                                        "no initial grasp state of the shelf strategy is "
                                        "reachable and clear; from above: ", look, 0)
            why += "; no initial grasp state is reachable and clear for another try"
            break
        tried = attempt
        result = _shelf_attempt(ctl, name, box, surface, o, candidates, toward)
        if result.success:
            rise = float(home.object_position(name)[2]) - start_z
            ok = rise > 0.01 and robot.contacts(surface.body) == [] \
                and _off_surface(home, name, surface)
            reason = "the box is held off the shelf" if ok else "the box is not in the hand"
            return replace(result, success=ok, reason=reason, lifted=rise,
                           duration=home.clock.now - t0, attempts=attempt)
        why = result.reason
        _withdraw(ctl, surface, toward)
    return _take_from_above(ctl, name, surface, o, t0, "shelf, then from above",
                            f"{why}; from above: ", look, tried)


def _shelf_attempt(ctl: ArmController, name: str, box: ObjectBox, surface: Surface,
                   o: GraspOptions, candidates: list, toward: np.ndarray) -> GraspResult:
    """One run of the strategy from the best of ``candidates``: IGS, PGS, the residual
    fingers' force law, the drag, the snap, force closure, the withdrawal with the box
    (``success`` here means only that the FGS held; the caller judges the lift)."""
    home, robot = ctl.home, ctl.robot
    body = home.bodies[name]
    chosen = candidates[0]
    base = robot.base_pose()
    rot = base_rotation(base).T
    palm = chosen.state.palm
    igs = HandPose(world_to_base(base, palm.position), rot @ palm.rotation)
    normal = rot @ surface.normal
    s_l, distance = surface.nearest_edge(box.center[:2], toward)
    s_l = rot @ s_l
    robot.limit_joint_forces({joints(f)[0]: 0.6 for f in RESIDUAL})
    robot.set_joint_positions(SHELF_OPEN, teleport=False)
    back = HandPose(igs.position + 0.12 * s_l + 0.04 * normal, igs.rotation)
    if not (ctl.move_to(back) and ctl.move_to(HandPose(igs.position + 0.03 * normal,
                                                         igs.rotation))):
        return GraspResult(False, "shelf", "the arm did not reach the initial grasp state",
                           candidates, chosen)
    ctl.tare()
    landing = ctl.land(normal, depth=0.08, force=PRESS_FORCE, surface=body)
    if not landing.landed:
        return GraspResult(False, "shelf", "the dominant finger did not land on the box",
                           candidates, chosen, landing)
    adm: Admittance = ctl.admittance
    # residual fingers close until they press on the shelf's face (or stop at a limit)
    for _ in range(int(1.0 / home.options.dt)):
        _residual_step(ctl, RESIDUAL_FORCE, RESIDUAL_GAIN)
        ctl.servo(adm.x, adm.step(ctl.external_force(), home.options.dt), igs.rotation)
        if min(finger_forces(robot)[f] for f in RESIDUAL) > 0.5 * RESIDUAL_FORCE:
            break
    # slide the box out along s_l, pressing on it, until the dominant fingertip (read by
    # the hand's own kinematics) reaches the edge; the residual fingers keep closing
    adm.options = AdmittanceOptions(max_spring_force=6.0)
    half_along = box.size @ np.abs(box.rotation.T @ (base_rotation(base) @ s_l)) / 2
    planned = max(distance - half_along, 0.0) + chosen.state.inset
    dt = home.options.dt

    def slide(until_edge: bool, length: float) -> None:
        stop = chosen.state.inset - (OVERHANG - SLIDE_PAST)  # the tip this far in [m]
        for _ in range(int(length / SLIDE_SPEED / dt)):
            tip = robot.link_pose("finger_c_tip")[0][:2]
            if until_edge and surface.nearest_edge(tip, toward)[1] <= stop:
                return
            adm.x_d = adm.x_d + SLIDE_SPEED * dt * s_l
            if finger_forces(robot)["a"] + finger_forces(robot)["b"] > 0.1:
                _residual_step(ctl, RESIDUAL_FORCE, RESIDUAL_GAIN)  # keep touching the face
            ctl.servo(adm.x, adm.step(ctl.external_force(), dt), igs.rotation)

    slide(True, planned + SLIDE_SLACK)
    # then, pressing lightly (the box stays: a firm press past the edge would tip it),
    # the hand goes on until the residual fingers are clear of the shelf's face
    adm.f_d = adm.f_d * (LIGHT_PRESS / PRESS_FORCE)
    slide(False, SLIDE_PAST)
    # the snap: the residual fingers close fast and curl their distal joints up under
    # the box (the URDF's distal joints flex 1 rad towards the palm)
    robot.set_joint_positions({j: CLOSING[f] * SNAP_CURL for f in RESIDUAL
                               for j in joints(f)[1:]}, teleport=False)
    for _ in range(int(0.5 / home.options.dt)):
        _residual_step(ctl, o.grip_force, 4 * RESIDUAL_GAIN)
        ctl.servo(adm.x, adm.step(ctl.external_force(), home.options.dt), igs.rotation)
    closure = closure_of(home, body, box, o.friction, o.torsion)
    if not closure.closed:
        return GraspResult(False, "shelf", "the fingers could not close under the box",
                           candidates, chosen, landing, closure)
    if o.attach:
        robot.attach(body)
    held = ctl.commanded_pose()
    ctl.move_to(HandPose(held.position + 0.03 * normal, held.rotation), speed=0.05)
    ctl.move_to(HandPose(held.position + 0.03 * normal + 0.2 * s_l, held.rotation), speed=0.1)
    for _ in range(int(o.hold_time / home.options.dt)):
        ctl.step(np.zeros(6))
    return GraspResult(True, "shelf", "the final grasp state holds", candidates, chosen,
                       landing, closure)


def _withdraw(ctl: ArmController, surface: Surface, toward: np.ndarray) -> None:
    """After a failed attempt: open the hand and take it out over the edge and up."""
    base = ctl.robot.base_pose()
    rot = base_rotation(base).T
    hand_xy = ctl.robot.link_pose("grasp_frame")[0][:2]
    s_l = rot @ surface.nearest_edge(hand_xy, toward)[0]
    release_fingers(ctl.robot, SHELF_OPEN)
    for _ in range(int(0.3 / ctl.home.options.dt)):  # the fingers open first
        ctl.step(np.zeros(6))
    held = ctl.commanded_pose()
    ctl.move_to(HandPose(held.position + 0.15 * s_l + 0.12 * rot @ surface.normal,
                         held.rotation), speed=0.1)


def _off_surface(home: object, name: str, surface: Surface) -> bool:
    from carebook.home.bullet import pb

    body = home.bodies[name]  # type: ignore[attr-defined]
    return not pb.getContactPoints(body, surface.body,
                                   physicsClientId=home.client)  # type: ignore[attr-defined]


def _take_from_above(ctl: ArmController, name: str, surface: Surface, options: GraspOptions,
                     t0: float, strategy: str, why: str, look: Callable[[], ObjectBox],
                     tried: int) -> GraspResult:
    """The table strategy (§4.3.1) on the shelf: the hand turned down over the shelf's
    height, close to the chest, then the box looked at again and grasped from above."""
    home = ctl.home
    release_fingers(ctl.robot, TABLE_OPEN)
    over = reach(ctl.arm, READY, HandPose(OVER_SHELF, np.diag([-1.0, 1.0, -1.0]))).q
    ctl.move_joints(over)
    result = grasp_from_table(ctl, name, look(), surface, options)
    return replace(result, strategy=strategy, reason=why + result.reason,
                   duration=home.clock.now - t0, attempts=tried)
