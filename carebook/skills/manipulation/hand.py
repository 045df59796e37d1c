"""The three-fingered hand: finger postures, grip force and fingertip contacts (seed 001
§2.2, §4.3, Fig. 8).

Each finger of ``care_robot.urdf`` has three joints about the hand's y axis; fingers a
and b sit on the hand's +x side, finger c opposes them on the −x side, so the hand
closes along its x axis (a and b towards −x by lowering their angles, c towards +x by
raising its).  The seed's initial-grasp-state finger configurations (Fig. 8, taught by
physical guidance on RAMCIP) are here fixed postures: :data:`TABLE_OPEN` — all three
fingers open, the distal joints curled in so the fingertips, not the links, meet a flat
box near its base — and :data:`SHELF_OPEN` — the residual fingers a and b open wide,
the dominant finger c bent back, away from them (0.8 rad), its distal joints curled
(0.6 rad each) so its tip, and only its tip, comes down onto the box (with 0.4 rad the
middle link hung as low as the tip, landed on the box's near top edge and, dragging
there, tipped the box over that edge instead of sliding it): the hand sits low, beside the
shelf's front face, with the residual fingers' roots below the shelf top, where they can
swing under the box once it overhangs (this hand's residual roots sit 6 cm below the
dominant finger's; with c straight they would be at a 5 cm box's own height).

A grip force is set by capping the proximal joints' motor torque (``Robot.
limit_joint_forces``): a fingertip ``FINGER_LENGTH`` from its proximal joint then
presses with at most ``torque / FINGER_LENGTH``.
"""

from __future__ import annotations

import numpy as np

from carebook.home import Robot

FINGERS = ("a", "b", "c")
FINGER_LENGTH = 0.11  # [m] proximal joint to fingertip centre (URDF: 0.045 + 0.035 + 0.03)
TIP_RADIUS = 0.011  # [m] fingertip sphere
#: +1 where a finger closes by raising its joint angles (finger c), −1 where by lowering.
CLOSING = {"a": -1.0, "b": -1.0, "c": 1.0}


def joints(finger: str) -> tuple[str, str, str]:
    return tuple(f"finger_{finger}_joint_{i}" for i in (1, 2, 3))  # type: ignore[return-value]


def posture(proximal: dict[str, float], curl: float = 0.2) -> dict[str, float]:
    """Joint targets with each finger's proximal joint opened by ``proximal[finger]``
    [rad, ≥ 0 opens] and its two distal joints curled in by ``curl`` [rad]."""
    out = {}
    for f in FINGERS:
        j1, j2, j3 = joints(f)
        s = CLOSING[f]
        out[j1] = -s * proximal.get(f, 0.0)
        out[j2] = out[j3] = s * curl
    return out


#: [rad] each distal joint of the dominant finger in :data:`SHELF_OPEN`
SHELF_TIP_CURL = 0.6
TABLE_OPEN = posture({"a": 0.55, "b": 0.55, "c": 0.55})
SHELF_OPEN = {**posture({"a": 1.5, "b": 1.5}, curl=0.0),
              **{j: v for j, v in posture({"c": 0.8}, curl=SHELF_TIP_CURL).items() if "_c_" in j}}
#: finger roots in the grasp frame [m] (URDF: hand x ±0.03, y ±0.035, z 0.04; grasp
#: frame at hand z 0.1) and the link lengths from the proximal joint to the tip centre
ROOTS = {"a": np.array([0.03, 0.035, -0.06]), "b": np.array([0.03, -0.035, -0.06]),
         "c": np.array([-0.03, 0.0, -0.06])}
LINKS = (0.045, 0.035, 0.03)


def fingertip_offset(finger: str, joint_positions: dict[str, float]) -> np.ndarray:
    """Forward kinematics of one finger: its tip centre in the grasp frame [m] at
    ``joint_positions`` (its three joints turn about the hand's y axis; a positive angle
    turns z towards +x)."""
    p = ROOTS[finger].copy()
    angle = 0.0
    for name, length in zip(joints(finger), LINKS, strict=True):
        angle += joint_positions.get(name, 0.0)
        p += length * np.array([np.sin(angle), 0.0, np.cos(angle)])
    return p


def finger_forces(robot: Robot) -> dict[str, float]:
    """The fingertip sensors' force magnitudes [N] by finger (``a``, ``b``, ``c``)."""
    return {tip.split("_")[1]: f for tip, f in robot.fingertip_forces().items()}


def close_fingers(robot: Robot, fingers: tuple[str, ...], grip_force: float,
                  travel: float = 1.0) -> None:
    """Drive the proximal joints of ``fingers`` ``travel`` [rad] towards closed, with
    the torque capped so that each side of the hand presses with at most ``grip_force``
    [N]: where two fingers (a and b) face one (c), each of the two gets half."""
    q = robot.joint_positions()
    targets, limits = {}, {}
    side = {f: sum(CLOSING[g] == CLOSING[f] for g in fingers) for f in fingers}
    for f in fingers:
        j1 = joints(f)[0]
        lo, hi = robot.limits[j1]
        targets[j1] = float(np.clip(q[j1] + CLOSING[f] * travel, lo, hi))
        limits[j1] = grip_force / side[f] * FINGER_LENGTH
    robot.limit_joint_forces(limits)
    robot.set_joint_positions(targets, teleport=False)


def release_fingers(robot: Robot, open_posture: dict[str, float]) -> None:
    """Restore the default finger torques and open to ``open_posture``."""
    robot.limit_joint_forces(dict.fromkeys(open_posture, None))
    robot.set_joint_positions(open_posture, teleport=False)
