"""Bare physics steps of a home's world: the floor a home step's cost is measured against.

``carebook bench home`` compares a :meth:`Home.step <carebook.home.world.Home.step>`
(person, robot, physics, sensors) with what pybullet alone costs on the same bodies;
this module runs the latter, so that the benchmark itself stays free of pybullet.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from carebook.home.bullet import pb

if TYPE_CHECKING:
    from carebook.home.world import Home


def bare_physics_steps(home: Home, steps: int) -> None:
    """Stop the robot, settle its joints where they are (the motors then only hold them)
    and run ``steps`` bare ``pybullet.stepSimulation`` calls on the home's world —
    nothing else: no person, no sensors, no clock (which does not move)."""
    robot = home.robot
    robot.stop()
    robot.set_joint_positions(robot.joint_positions())
    for _ in range(steps):
        pb.stepSimulation(physicsClientId=home.client)
