"""Seeded grasp trials in the simulated home (seed 001 §4.3, measured as in §6).

One trial builds the default home with the arm as motors (:func:`~.arm_control.
manipulation_options`), puts the pill box somewhere on a surface, parks the robot in
front of it and runs a grasp strategy on a noisy pose estimate (``after(home)`` is called
before the home closes, e.g. to draw it).  Everything random — the
box's place and heading, the parking pose's offset, the estimate's error — comes from
the trial's seed, so a trial is replayed exactly by its seed.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from carebook.home import Home
from carebook.skills.manipulation.arm_control import ArmController, manipulation_options
from carebook.skills.manipulation.grasp_states import ObjectBox, observed_box, surface_of
from carebook.skills.manipulation.grasping import GraspOptions, GraspResult, grasp_from_table
from carebook.skills.manipulation.hand import SHELF_OPEN, TABLE_OPEN
from carebook.skills.manipulation.kinematics import arm_kinematics
from carebook.skills.manipulation.reaches import READY
from carebook.skills.manipulation.redundancy import reach
from carebook.skills.manipulation.shelf_grasp import TUCKED, grasp_from_shelf

TABLE = "kitchen_table"
SHELF = "high_shelf"
POSITION_NOISE = 0.005  # [m] pose estimate error (1 σ, in the plane)
YAW_NOISE = 0.05  # [rad]


@dataclass(frozen=True)
class TrialResult:
    """One seeded trial: its seed, surface, where the box was, and the grasp's result."""

    seed: int
    surface: str
    box_xy: tuple[float, float]
    box_yaw: float
    result: GraspResult


def _place(home: Home, name: str, xy: tuple[float, float], yaw: float, on: str) -> None:
    from carebook.home.bullet import pb

    home.place_object(name, at=xy, on=on)
    body = home.bodies[name]
    pos, _ = pb.getBasePositionAndOrientation(body, physicsClientId=home.client)
    pb.resetBasePositionAndOrientation(body, pos, pb.getQuaternionFromEuler([0, 0, yaw]),
                                       physicsClientId=home.client)


def table_trial(seed: int, options: GraspOptions | None = None,
                after: Callable[[Home], object] | None = None) -> TrialResult:
    """Grasp the pill box from the kitchen table: the box 8–25 cm in from the table's
    long edge facing the room, anywhere along its middle metre, at any heading; the
    robot parked 0.62–0.72 m from it, ±8 cm aside, heading ±0.1 rad off."""
    rng = np.random.default_rng(seed)
    with Home("default", seed=seed, script="quiet_evening",
              options=manipulation_options()) as home:
        f = home.layout.furniture[TABLE]
        edge_y = f.center[1] + f.size[1] / 2
        xy = (float(f.center[0] + rng.uniform(-0.45, 0.45)),
              float(edge_y - rng.uniform(0.08, 0.25)))
        yaw = float(rng.uniform(-np.pi, np.pi))
        _place(home, "pill_box", xy, yaw, TABLE)
        reach = rng.uniform(0.62, 0.72)
        aside = rng.uniform(-0.08, 0.08)
        heading = -np.pi / 2 + rng.uniform(-0.1, 0.1)
        home.robot.set_base_pose(xy[0] + aside, xy[1] + reach, heading)
        arm = arm_kinematics()
        home.robot.set_joint_positions({**arm.named(READY), **TABLE_OPEN})
        for _ in range(24):  # let the box settle
            home.step()
        ctl = ArmController(home)
        box = observed_box(home, "pill_box", rng, POSITION_NOISE, YAW_NOISE)
        result = grasp_from_table(ctl, "pill_box", box, surface_of(home, TABLE), options)
        if after is not None:
            after(home)
    return TrialResult(seed, TABLE, xy, yaw, result)


def shelf_trial(seed: int, options: GraspOptions | None = None,
                after: Callable[[Home], object] | None = None) -> TrialResult:
    """Grasp the pill box from the high shelf: the box's near end 2–6 cm in from the
    shelf's front edge, ±20 cm along it, heading ±0.3 rad; the robot parked 0.52–0.58 m
    from the edge facing it, ±3 cm aside, heading ±0.05 rad off, hand tucked."""
    rng = np.random.default_rng(seed)
    with Home("default", seed=seed, script="quiet_evening",
              options=manipulation_options()) as home:
        f = home.layout.furniture[SHELF]
        edge_x = f.center[0] - f.size[0] / 2
        size = np.array(home.layout.objects["pill_box"].size)
        yaw = float(rng.uniform(-0.3, 0.3))
        half = (abs(np.cos(yaw)) * size[0] + abs(np.sin(yaw)) * size[1]) / 2
        xy = (float(edge_x + rng.uniform(0.02, 0.06) + half),
              float(f.center[1] + rng.uniform(-0.2, 0.2)))
        _place(home, "pill_box", xy, yaw, SHELF)
        home.robot.set_base_pose(edge_x - rng.uniform(0.52, 0.58),
                                 xy[1] + rng.uniform(-0.03, 0.03), rng.uniform(-0.05, 0.05))
        arm = arm_kinematics()
        q0 = reach(arm, READY, TUCKED).q
        home.robot.set_joint_positions({**arm.named(q0), **SHELF_OPEN})
        for _ in range(24):
            home.step()
        ctl = ArmController(home)
        def look() -> ObjectBox:  # every look at the box has the estimate's error
            return observed_box(home, "pill_box", rng, POSITION_NOISE, YAW_NOISE)

        result = grasp_from_shelf(ctl, "pill_box", look(), surface_of(home, SHELF), options,
                                  look)
        if after is not None:
            after(home)
    return TrialResult(seed, SHELF, xy, yaw, result)
