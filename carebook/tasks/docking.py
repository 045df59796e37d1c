"""Moving the robot's body around the pill box's furniture for RAMCIP's tasks (seed 001
§4.1.1 parking, §4.3 grasping): docking up to the arm's working reach, the arm stowed
in its driving posture before the base moves, the grasp parked on a ring at the arm's
reach, and whether the box rests free on a surface.

The navigation's footprint is the base *and* the arm (§4.1.2's DWA checks the whole
polygon), so whatever the arm or the docking leaves behind decides whether the next
navigation can start at all.  Used by :mod:`carebook.tasks.ramcip`.
"""

from __future__ import annotations

import numpy as np

PILL_BOX = "pill_box"
REACH = 0.68  # [m] base to object the arm works best at (the grasp trials' 0.62–0.72 m)
DOCK_SPEED = 0.15  # [m/s]
STOWED = 0.05  # [rad] every arm joint this close to zero: the arm is stowed already
STOW_TIME = 4.0  # [s] simulated time the arm gets to settle in its driving posture
STOW_RATE = 0.8  # [rad/s] the fastest joint's speed on the way to the driving posture
GRASP_RING_SLACK = 0.1  # [m] beyond the arm's working reach, for the docking to close
RESTING_HEIGHT = 0.06  # [m] box centre above the surface top at most (it is 5 cm tall)


def dock(home, target: np.ndarray, reach: float = REACH) -> float:
    """Turn the parked base towards ``target`` (x, y) and creep straight at it until it is
    ``reach`` away, stopping short of any contact, and giving up once a step no longer
    brings the base closer (something holds it back) or after 2 m; returns the distance
    left [m].

    Parking (§4.1.1) leaves the robot within detection range of the object; the arm of
    carebook's robot works best closer, so the tasks dock in a straight line first.
    """
    robot, dt = home.robot, home.options.dt
    robot.stop()
    x, y, _ = robot.base_pose()
    robot.set_base_pose(x, y, float(np.arctan2(target[1] - y, target[0] - x)))  # on the spot
    ignore = tuple(b for n, b in home.bodies.items() if n.startswith("floor"))
    left = float("inf")
    for _ in range(int(2.0 / (DOCK_SPEED * dt))):  # 2 m at most
        x, y, yaw = robot.base_pose()
        now = float(np.hypot(target[0] - x, target[1] - y)) - reach
        if now <= 0.0 or now > left - 0.25 * DOCK_SPEED * dt:
            return max(now, 0.0)
        left = now
        step = min(DOCK_SPEED * dt, left)
        robot.set_base_pose(x + step * np.cos(yaw), y + step * np.sin(yaw), yaw)
        if robot.in_collision(margin=0.02, ignore=(*ignore, home.bodies[PILL_BOX])):
            robot.set_base_pose(x, y, yaw)
            return left
        home.step()
    return left


def stow_arm(home) -> None:
    """The arm in its driving posture before the base moves: the held box close to the
    chest (:data:`~carebook.tasks.handling.TUCK`), an empty arm upright over the base
    (all arm joints at zero, the posture the robot starts in).

    The navigation's footprint is the base *and* the arm (§4.1.2's DWA checks the
    whole polygon): an arm left reaching over the table after a release makes every
    velocity unsafe there, and the robot never leaves."""
    from carebook.skills.manipulation.arm_control import ArmController
    from carebook.skills.manipulation.kinematics import HandPose
    from carebook.tasks.handling import TUCK

    robot, dt = home.robot, home.options.dt
    robot.stop()
    ctl = ArmController(home)
    if robot.held is not None:
        ctl.move_to(HandPose(TUCK, ctl.commanded_pose().rotation))
        return
    names = [n for n in ctl.arm.joint_names if n != "elevation_joint"]
    now = robot.joint_positions(tuple(names))
    if max(abs(q) for q in now.values()) < STOWED:
        return
    # a ramp of targets at STOW_RATE: a 3 rad turn of the turntable commanded at once
    # (after perception swung the arm behind the head) whips the arm round at the
    # motors' limits, and its links swing out over the table
    start = np.array([now[n] for n in names])
    steps = max(1, int(float(np.abs(start).max()) / STOW_RATE / dt))
    for k in range(1, steps + 1):
        q = start * (1.0 - k / steps)
        robot.set_joint_positions(dict(zip(names, q.tolist(), strict=True)), teleport=False)
        home.step()
    for _ in range(int(STOW_TIME / dt)):
        if max(abs(q) for q in robot.joint_positions(tuple(names)).values()) < STOWED:
            break
        home.step()


def grasp_parking(navigator, surface: str) -> list:
    """§4.1.1's two-step grasp parking with the grasp ring drawn at this arm's working
    reach (:data:`~carebook.tasks.handling.REACH` + :data:`GRASP_RING_SLACK`) instead of
    the detector's 1 m, falling back to the 1 m ring when no pose fits that close.

    The closest pose of the 1 m ring can face the box across the table's width; the
    docking then stops at the edge, too far for the grasp ("no initial grasp state is
    reachable").  On the tighter ring only the sides near the box remain."""
    from dataclasses import replace

    saved = navigator.options
    navigator.options = replace(saved, parking=replace(saved.parking,
                                                       arm_reach=REACH + GRASP_RING_SLACK))
    try:
        outcomes = navigator.approach_for_grasp(surface, PILL_BOX)
    finally:
        navigator.options = saved
    if outcomes[-1].succeeded:
        return outcomes
    return navigator.approach_for_grasp(surface, PILL_BOX)


def resting_on(home, surface: str) -> bool:
    """The box lies free (not in the robot's hand, nor the person's) on ``surface``, flat."""
    from carebook.skills.manipulation.grasp_states import surface_of

    if home.robot.held is not None or home.person.holding == PILL_BOX:
        return False
    height = surface_of(home, surface).height
    z = home.object_position(PILL_BOX)[2]
    return (home.semantic_map.where_is(PILL_BOX).parent == surface
            and abs(z - height) < RESTING_HEIGHT)
