"""Grasping the pill box from a table, and releasing it (seed 001 §4.3.1, Fig. 10).

The table strategy passes three grasp states.  **IGS**: chosen among the candidates of
:func:`~.grasp_states.table_grasp_states` ranked by reachability and collisions.
**PGS**: the hand lands compliantly on the table along ``ŝ_n`` under the admittance
law until it is at rest on its fingertips (:meth:`~.arm_control.ArmController.land`).
**FGS**: the fingers close with a capped torque while the arm stays compliant, so the
fingertips keep sliding on the table (the arm rises as they push on it) until they meet
the box; then the hand lifts it.

Simulated finger friction on a small light box is not reliable in pybullet (the finger
links ride on the box's top edges and let it slip at the first jolt), so carebook does
what the issue allows and says so: once the **measured** contacts between the hand and
the box pass a force-closure test (:mod:`.force_closure`, friction ``μ`` of the pads),
the box is held to the hand by a fixed constraint (``Robot.attach``).  No constraint is
made when the test fails — the grasp then fails honestly — and success is measured on
the box's real height after the lift.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from carebook.home import Home
from carebook.home.bullet import pb
from carebook.skills.manipulation.admittance import AdmittanceOptions
from carebook.skills.manipulation.arm_control import ArmController, LandingResult
from carebook.skills.manipulation.force_closure import ClosureResult, force_closure
from carebook.skills.manipulation.grasp_states import (
    ObjectBox,
    RankedGraspState,
    Surface,
    rank_grasp_states,
    table_grasp_states,
)
from carebook.skills.manipulation.hand import (
    TABLE_OPEN,
    close_fingers,
    joints,
    release_fingers,
)
from carebook.skills.manipulation.kinematics import HandPose, base_rotation, world_to_base
from carebook.skills.manipulation.redundancy import reach

HAND_LINKS = ("hand", *(f"finger_{f}_{part}" for f in "abc"
                        for part in ("link_1", "link_2", "link_3", "tip")))


@dataclass(frozen=True)
class GraspOptions:
    """Numbers of the grasp strategies (seed 001 §4.3)."""

    clearance: float = 0.03  # λ [m] of the IGS above the landing height
    landing_force: float = 3.0  # a = |F_d| [N]
    closing_force: float = 1.5  # |F_d| [N] while the fingers close on the surface
    closing_damping: float = 40.0  # D_d [N s/m] while closing: the arm yields upwards
    grip_force: float = 6.0  # [N] per side of the hand
    closing_time: float = 3.0  # [s] at most
    friction: float = 0.5  # μ of the fingertip pads for the force-closure test
    torsion: float = 0.005  # γ [m]: the pads are soft fingers (force_closure)
    lift: float = 0.15  # [m]
    hold_time: float = 1.0  # [s] held still after the lift before judging
    attach: bool = True  # hold the box by a constraint once force closure holds


@dataclass(frozen=True)
class GraspResult:
    """One grasp attempt: success, why, and what each stage measured."""

    success: bool
    strategy: str
    reason: str
    candidates: list[RankedGraspState] = field(default_factory=list)
    chosen: RankedGraspState | None = None
    landing: LandingResult | None = None
    closure: ClosureResult | None = None
    lifted: float = 0.0  # [m] how far the box rose above its start
    duration: float = 0.0  # [s] simulated
    attempts: int = 0  # runs of the shelf strategy (§4.3.2) it took (0: none)


def hand_contacts(home: Home, body: int) -> tuple[np.ndarray, np.ndarray, float]:
    """Points, inward normals (into the object) and total force of the hand's contacts
    with ``body`` (the measured contacts the force-closure test reads)."""
    cs = home.robot.contacts(body, HAND_LINKS)
    if not cs:
        return np.zeros((0, 3)), np.zeros((0, 3)), 0.0
    return (np.array([c.position for c in cs]), np.array([-c.normal for c in cs]),
            float(sum(c.normal_force for c in cs)))


def closure_of(home: Home, body: int, box: ObjectBox, friction: float,
               torsion: float = 0.0) -> ClosureResult:
    points, normals, _ = hand_contacts(home, body)
    center = np.array(pb.getBasePositionAndOrientation(body, physicsClientId=home.client)[0])
    size = float(np.linalg.norm(box.size) / 2)
    return force_closure(points, normals, center, friction, size, torsion=torsion)


def _wait_fingers(ctl: ArmController, posture: dict[str, float], seconds: float) -> None:
    ctl.robot.set_joint_positions(posture, teleport=False)
    for _ in range(int(seconds / ctl.home.options.dt)):
        ctl.step(np.zeros(6))


def grasp_from_table(ctl: ArmController, name: str, box: ObjectBox, surface: Surface,
                     options: GraspOptions | None = None) -> GraspResult:
    """Grasp object ``name`` (its estimated ``box``) from ``surface`` (§4.3.1)."""
    o = options or GraspOptions()
    home, robot = ctl.home, ctl.robot
    body = home.bodies[name]
    t0 = home.clock.now
    start_z = float(home.object_position(name)[2])
    candidates = rank_grasp_states(home, table_grasp_states(box, surface, o.clearance),
                                   ctl.arm, ctl.state.q, ignore=(body,))
    if not candidates or not candidates[0].feasible:
        return GraspResult(False, "table", "no initial grasp state is reachable and clear",
                           candidates, duration=home.clock.now - t0)
    chosen = candidates[0]
    base = robot.base_pose()
    rot = base_rotation(base).T
    palm = chosen.state.palm
    igs = HandPose(world_to_base(base, palm.position), rot @ palm.rotation)
    normal = rot @ surface.normal
    _wait_fingers(ctl, TABLE_OPEN, 0.3)
    above = HandPose(igs.position + 0.08 * normal, igs.rotation)
    if not (ctl.move_to(above) and ctl.move_to(igs)):
        return GraspResult(False, "table", "the arm did not reach the initial grasp state",
                           candidates, chosen, duration=home.clock.now - t0)
    ctl.tare()
    landing = ctl.land(normal, depth=o.clearance + 0.05, force=o.landing_force,
                       surface=surface.body)
    if not landing.landed:
        return GraspResult(False, "table", "the hand did not land on the surface", candidates,
                           chosen, landing, duration=home.clock.now - t0)
    # FGS: close while complying; the arm rises as the fingertips push on the table
    adm = ctl.admittance
    adm.options = AdmittanceOptions(damping=o.closing_damping)
    adm.f_d = o.closing_force * normal
    close_fingers(robot, ("a", "b", "c"), o.grip_force)
    proximal = [joints(f)[0] for f in "abc"]
    history: list[np.ndarray] = []

    def stalled(_trace: object) -> bool:
        q = robot.joint_positions(tuple(proximal))
        history.append(np.array(list(q.values())))
        k = int(0.15 / home.options.dt)
        return len(history) > k and np.abs(history[-1] - history[-1 - k]).max() < 2e-3

    ctl.comply(adm, igs.rotation, o.closing_time, surface.body, stalled)
    closure = closure_of(home, body, box, o.friction, o.torsion)
    if not closure.closed:
        release_fingers(robot, TABLE_OPEN)
        return GraspResult(False, "table", "the fingers' contacts are not in force closure",
                           candidates, chosen, landing, closure, duration=home.clock.now - t0)
    if o.attach:
        robot.attach(body)
    lifted = ctl.commanded_pose()
    ctl.move_to(HandPose(lifted.position + o.lift * normal, lifted.rotation), speed=0.1)
    for _ in range(int(o.hold_time / home.options.dt)):
        ctl.step(np.zeros(6))
    rise = float(home.object_position(name)[2]) - start_z
    ok = rise > 0.5 * o.lift
    reason = "the box is held above the surface" if ok else "the box stayed on the surface"
    return GraspResult(ok, "table", reason, candidates, chosen, landing, closure, rise,
                       home.clock.now - t0)


@dataclass(frozen=True)
class ReleaseResult:
    """Putting a held object down: success, why, where it came to rest, the landing."""

    success: bool
    reason: str
    spot: np.ndarray  # (2,) [m] the target on the surface, world
    rest: np.ndarray  # (3,) [m] where the object ended
    landing: LandingResult | None = None


def release_on_surface(ctl: ArmController, name: str, surface: Surface, spot: np.ndarray,
                       options: GraspOptions | None = None) -> ReleaseResult:
    """Put the held object ``name`` down at ``spot`` (x, y) on ``surface`` (§4.1.1's
    largest clear spot, :func:`carebook.skills.navigation.parking.largest_clear_spot`):
    carry it above the spot (or, if the arm cannot reach it, the nearest point towards
    the robot it can, in 3 cm steps), land it compliantly, open the hand, withdraw."""
    o = options or GraspOptions()
    home, robot = ctl.home, ctl.robot
    body = home.bodies[name]
    spot = np.asarray(spot, float)
    base = robot.base_pose()
    rot = base_rotation(base).T
    normal = rot @ surface.normal
    held = ctl.commanded_pose()
    box_z = float(home.object_position(name)[2])
    hand_z = held.position[2]
    size = np.asarray(home.layout.objects[name].size, float)
    # keep the box's offset below the hand; aim its base 3 cm above the surface
    drop = hand_z - (box_z - size.min() / 2)
    above = None
    toward = np.array(base[:2]) - spot
    toward /= np.linalg.norm(toward)
    for _ in range(12):  # the clear spot, or the nearest point towards the robot in reach
        target_xy = world_to_base(base, np.array([*spot, 0.0]))[:2]
        pose = HandPose(np.array([*target_xy, surface.height + drop + 0.03 + 0.08]),
                        held.rotation)
        if reach(ctl.arm, ctl.state.q, pose).reached:
            above = pose
            break
        spot = spot + 0.03 * toward
    if above is None:
        return ReleaseResult(False, "no spot on the surface is within the arm's reach", spot,
                             home.object_position(name))
    if not (ctl.move_to(above) and ctl.move_to(HandPose(above.position - 0.08 * normal,
                                                        held.rotation))):
        return ReleaseResult(False, "the arm did not reach above the spot", spot,
                             home.object_position(name))
    ctl.tare()
    landing = ctl.land(normal, depth=0.08, force=o.landing_force, surface=surface.body)
    robot.detach()
    release_fingers(robot, TABLE_OPEN)
    for _ in range(int(0.4 / home.options.dt)):
        ctl.step(np.zeros(6))
    up = ctl.commanded_pose()
    ctl.move_to(HandPose(up.position + 0.12 * normal, up.rotation), speed=0.1)
    rest = home.object_position(name)
    on_it = not robot.contacts(body) and abs(rest[2] - (surface.height + size.min() / 2)) < 0.02
    near = np.linalg.norm(rest[:2] - spot) < 0.05
    ok = bool(landing.landed and on_it and near)
    reason = ("the object rests on the surface at the spot" if ok else
              "the object did not come to rest at the spot")
    home.sync_semantic_map()
    return ReleaseResult(ok, reason, spot, rest, landing)
