"""The arm in the simulated home: Cartesian motion and compliant landing (seed 001 §4.2).

:class:`ArmController` closes the loop the seed describes on the robot of
:mod:`carebook.home`: each physics step it reads the wrist force/torque sensor
(``Robot.wrist_wrench``), runs the :class:`~.admittance.Admittance` law, resolves the
reference twist into joint velocities with the weighted pseudo-inverse of
:mod:`.redundancy` and sends the integrated joint positions to the arm's position
motors.  The home must run the arm as motors under gravity with a fine physics step
(:func:`manipulation_options`).

The wrist sensor measures the hand's weight too; :meth:`ArmController.tare` zeroes it in
the current orientation (the seed's Optoforce and wrist sensors are biased the same way
before a grasp) and :meth:`ArmController.external_force` returns the force the world
exerts on the hand, in base axes, low-pass filtered.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace

import numpy as np
import pinocchio as pin

from carebook.home import ARM_CHAIN, Home, HomeOptions, RobotOptions
from carebook.home.bullet import pb
from carebook.skills.manipulation.admittance import Admittance, AdmittanceOptions
from carebook.skills.manipulation.kinematics import (
    ArmKinematics,
    HandPose,
    arm_kinematics,
    base_rotation,
    pose_error,
)
from carebook.skills.manipulation.redundancy import IkState, RedundancyOptions, ik_step

PHYSICS_DT = 1 / 240  # [s] the physics step manipulation needs


class ManipulationError(RuntimeError):
    """The arm was asked for something the simulated home cannot do (a set-up mistake)."""


def manipulation_options(dt: float = PHYSICS_DT) -> HomeOptions:
    """Home options for manipulation: a fine physics step and the arm as motors."""
    return HomeOptions(dt=dt, robot=RobotOptions(dynamic_joints=True))


DRIVING_DT = 0.05  # [s] the physics step while driving with the arm still


@contextmanager
def driving_step(home: Home, dt: float = DRIVING_DT) -> Iterator[Home]:
    """Run ``home`` at the coarser physics step ``dt`` inside the ``with`` block, the arm
    and hand held kinematically in the posture they have on entry, then go back to the
    manipulation step and to the arm's motors.

    Driving between surfaces needs no fine contact dynamics: the arm keeps its posture
    and a held object stays on the hand's grasp constraint (``Robot.attach``), so the
    drive runs at the home's ordinary 50 ms step instead of :data:`PHYSICS_DT` — 12
    times fewer physics steps.  The arm cannot stay on its motors there: at 50 ms the
    position motors let it sag to the floor under a held box, so it is held as the
    kinematic robot holds its joints; and the grasp constraint alone lets a held box
    swing off the hand at that step, so the box is also kept where the grasp put it in
    the hand (massless, its pose set from the hand's after every step; the constraint
    stays, and the box's mass comes back at the end).
    Fine contact work (landing, grasping, releasing) must not happen inside the block.
    """
    robot, c = home.robot, home.client
    fine, motors = home.options, robot.options
    posture = robot.joint_positions()
    home.options = replace(fine, dt=dt)
    robot.options = replace(motors, dynamic_joints=False)
    robot.set_joint_positions(posture)  # held right here
    pb.setTimeStep(dt, physicsClientId=c)
    body = robot.held
    unsubscribe = None
    mass = 0.0
    if body is not None:  # the grasp constraint alone lets the box swing at 50 ms
        hand = [list(v) for v in robot.link_pose("hand")]
        grip = pb.multiplyTransforms(*pb.invertTransform(*hand),
                                     *pb.getBasePositionAndOrientation(body, physicsClientId=c))
        mass = pb.getDynamicsInfo(body, -1, physicsClientId=c)[0]
        pb.changeDynamics(body, -1, mass=0.0, physicsClientId=c)  # moved by the hand only

        def keep(_home: Home) -> None:
            pose = pb.multiplyTransforms(*[list(v) for v in robot.link_pose("hand")], *grip)
            pb.resetBasePositionAndOrientation(body, *pose, physicsClientId=c)

        unsubscribe = home.on_step(keep)
    try:
        yield home
    finally:
        if unsubscribe is not None:
            unsubscribe()
            pb.changeDynamics(body, -1, mass=mass, physicsClientId=c)
        home.options = fine
        robot.options = motors
        robot.set_joint_positions(robot.joint_positions(), teleport=False)
        pb.setTimeStep(fine.dt, physicsClientId=c)


@dataclass(frozen=True)
class ArmOptions:
    """Gains of the arm's Cartesian loop."""

    position_gain: float = 8.0  # [1/s] pulls the commanded hand onto the reference
    orientation_gain: float = 4.0  # [1/s]
    sag_gain: float = 3.0  # [1/s] integral action on the measured hand position at rest
    force_filter: float = 0.5  # first-order low-pass weight of each new force sample
    redundancy: RedundancyOptions = field(default_factory=RedundancyOptions)


@dataclass(frozen=True)
class LandingResult:
    """A compliant landing (seed 001 §4.2–4.3.1): did the hand come to rest in contact,
    and the force profiles it produced.

    ``sensed`` is the wrist sensor's force along the surface normal, ``true_force`` the
    total normal contact force between the robot and the surface from the physics engine
    (the independent reference), both [N] per step at ``times`` [s].
    """

    landed: bool
    duration: float  # [s]
    desired_force: float  # a = |F_d| [N]
    force_bound: float  # |F_d| + F_max [N]
    peak_force: float  # max of true_force [N]
    settled_force: float  # mean true force over the last 0.2 s [N]
    times: np.ndarray
    sensed: np.ndarray
    true_force: np.ndarray
    height: np.ndarray  # hand frame height over the floor [m]


class ArmController:
    """Runs the arm of ``home.robot`` (its joints as dynamic motors).

    Parameters
    ----------
    home
        A home built with :func:`manipulation_options` (or any with dynamic joints).
    """

    def __init__(self, home: Home, options: ArmOptions | None = None,
                 arm: ArmKinematics | None = None) -> None:
        if not home.options.robot.dynamic_joints:
            raise ManipulationError("the arm needs HomeOptions(robot=RobotOptions("
                                    "dynamic_joints=True)); see manipulation_options()")
        self.home = home
        self.robot = home.robot
        self.options = options or ArmOptions()
        self.arm = arm or arm_kinematics()
        self.state = IkState(self.measured_q())
        self._tare = np.zeros(6)
        self._force = np.zeros(3)
        self.admittance: Admittance | None = None  # the last landing's law, to go on with

    # -- state ------------------------------------------------------------------------
    def measured_q(self) -> np.ndarray:
        return self.arm.vector(self.robot.joint_positions(ARM_CHAIN))

    def hand_pose(self) -> HandPose:
        """The measured hand frame in base axes."""
        return self.arm.frame_pose(self.measured_q())

    def commanded_pose(self) -> HandPose:
        return self.arm.frame_pose(self.state.q)

    def to_world(self, v: np.ndarray) -> np.ndarray:
        return base_rotation(self.robot.base_pose()) @ v

    # -- force sensing ----------------------------------------------------------------
    def tare(self, steps: int = 24) -> None:
        """Zero the wrist sensor on the hand's own weight, holding still for ``steps``."""
        samples = []
        for _ in range(steps):  # let the arm settle first
            self._hold_step()
        for _ in range(steps):
            self._hold_step()
            samples.append(self.robot.wrist_wrench())
        self._tare = np.mean(samples, axis=0)
        self._force = np.zeros(3)

    def raw_external_force(self) -> np.ndarray:
        """The force [N] the world exerts on the hand, base axes, unfiltered.

        pybullet reports the force the arm exerts on the sensor's child link in that
        link's frame; a push on the hand lowers it, hence the sign.
        """
        _, quat = self.robot.link_pose("wrist_ft_sensor")
        rot = np.array(pb.getMatrixFromQuaternion(quat.tolist())).reshape(3, 3)
        world = -rot @ (self.robot.wrist_wrench() - self._tare)[:3]
        return base_rotation(self.robot.base_pose()).T @ world

    def external_force(self) -> np.ndarray:
        """The low-pass filtered :meth:`raw_external_force` (updated each control step)."""
        return self._force

    # -- motion -----------------------------------------------------------------------
    def step(self, xdot: np.ndarray) -> None:
        """One control step: resolve the hand twist ``xdot`` (6,), command the joints,
        step the home, update the filtered force."""
        dt = self.home.options.dt
        ik_step(self.arm, self.state, xdot, dt, self.options.redundancy)
        self.robot.set_joint_positions(self.arm.named(self.state.q), teleport=False)
        self.home.step()
        a = self.options.force_filter
        self._force = (1 - a) * self._force + a * self.raw_external_force()

    def _hold_step(self) -> None:
        self.step(np.zeros(6))

    def servo(self, x_ref: np.ndarray, xdot_ref: np.ndarray, rotation: np.ndarray) -> None:
        """A step that keeps the commanded hand on ``x_ref`` moving at ``xdot_ref`` with
        orientation ``rotation`` (base axes)."""
        o = self.options
        e = pose_error(self.commanded_pose(), HandPose(x_ref, rotation))
        twist = np.concatenate([xdot_ref + o.position_gain * e[:3], o.orientation_gain * e[3:]])
        self.step(twist)

    def move_joints(self, q: np.ndarray, timeout: float = 6.0, tolerance: float = 0.01) -> bool:
        """Move the arm in joint space to ``q`` (each joint at its speed limit); True when
        every joint is within ``tolerance`` of it."""
        q = self.arm.clip(np.asarray(q, float))
        self.robot.set_joint_positions(self.arm.named(q), teleport=False)
        t_end = self.home.clock.now + timeout
        while self.home.clock.now < t_end:
            self.home.step()
            if np.abs(self.measured_q() - q).max() < tolerance:
                break
        self.state = IkState(self.measured_q())
        return bool(np.abs(self.state.q - q).max() < tolerance)

    def move_to(self, target: HandPose, speed: float = 0.15, timeout: float = 8.0,
                tolerance: float = 4e-3) -> bool:
        """Move the hand in a straight line to ``target`` (base frame); True on arrival
        (the measured hand within ``tolerance`` [m] of it and at rest)."""
        dt = self.home.options.dt
        start = self.commanded_pose().position
        span = np.asarray(target.position) - start
        length = float(np.linalg.norm(span))
        n = max(int(np.ceil(length / (speed * dt))), 1)
        for k in range(1, n + 1):
            self.servo(start + span * k / n, span / (n * dt), target.rotation)
        t_end = self.home.clock.now + timeout
        offset = np.zeros(6)  # integral action: the motors sag under gravity
        goal = np.asarray(target.position, float)
        while self.home.clock.now < t_end:
            self.servo(goal + offset[:3], np.zeros(3), pin.exp3(offset[3:]) @ target.rotation)
            measured = pose_error(self.hand_pose(), target)
            offset += self.options.sag_gain * dt * measured
            if np.linalg.norm(measured[:3]) < tolerance and np.linalg.norm(measured[3:]) < 0.05:
                return True
        return False

    def comply(self, adm: Admittance, rotation: np.ndarray, timeout: float,
               surface: int | None = None,
               until: Callable[[ComplianceTrace], bool] | None = None) -> ComplianceTrace:
        """Run the admittance law ``adm`` (reference = the commanded hand) for up to
        ``timeout`` [s] or until ``until(trace)`` is true, holding ``rotation``.

        Each step records the sensed force along ``adm.normal`` (or its norm), the true
        normal contact force on the robot from ``surface`` (every body if None) and the
        hand's height.
        """
        dt = self.home.options.dt
        trace = ComplianceTrace(self.home.clock.now)
        while self.home.clock.now - trace.t0 < timeout:
            f = self.external_force()
            xdot = adm.step(f, dt)
            self.servo(adm.x, xdot, rotation)
            trace.times.append(self.home.clock.now - trace.t0)
            trace.sensed.append(float(f @ adm.normal) if adm.normal is not None
                                else float(np.linalg.norm(f)))
            trace.true_force.append(float(sum(c.normal_force
                                              for c in self.robot.contacts(surface))))
            trace.height.append(float(self.hand_pose().position[2]))
            trace.speed.append(float(np.linalg.norm(xdot)))
            if until is not None and until(trace):
                trace.stopped = True
                break
        return trace

    def land(self, normal: np.ndarray, depth: float, force: float = 3.0,
             surface: int | None = None, admittance: AdmittanceOptions | None = None,
             timeout: float = 6.0, rest_speed: float = 0.003) -> LandingResult:
        """Land the hand compliantly on a surface below it (seed 001 §4.2, §4.3.1).

        The admittance set-point ``x_d`` lies ``depth`` [m] beyond the hand along
        ``−normal``; along ``normal`` the spring is off, so ``F_d = force · normal``
        alone drives the hand down and contact stops it where the contact force equals
        ``force``.  The hand has landed (the PGS, "when the velocity of the hand is
        zero") once the measured hand has moved slower than ``rest_speed`` [m/s] over 0.2 s
        with the sensed force along ``normal`` above half of ``force`` all the while.

        Parameters
        ----------
        normal
            Unit surface normal ``ŝ_n`` in base axes.
        surface
            The surface's body id, for the true contact force (default: every contact).
        """
        normal = np.asarray(normal, float) / np.linalg.norm(normal)
        start = self.commanded_pose()
        adm = Admittance(start.position, start.position - depth * normal, force * normal,
                         admittance or AdmittanceOptions(), normal=normal)
        dt = self.home.options.dt
        rest_steps = round(0.2 / dt)

        def at_rest(trace: ComplianceTrace) -> bool:
            if len(trace.height) < rest_steps:
                return False
            heights, sensed = trace.height[-rest_steps:], trace.sensed[-rest_steps:]
            still = (max(heights) - min(heights)) / 0.2 < rest_speed  # the measured hand
            return still and min(sensed) > 0.5 * force

        trace = self.comply(adm, start.rotation, timeout, surface, at_rest)
        self.admittance = adm
        true_force = np.array(trace.true_force)
        last = true_force[-rest_steps:]
        return LandingResult(trace.stopped, trace.times[-1] if trace.times else 0.0, force,
                             adm.force_bound(), float(true_force.max(initial=0.0)),
                             float(last.mean()) if len(last) else 0.0, np.array(trace.times),
                             np.array(trace.sensed), true_force, np.array(trace.height))


@dataclass
class ComplianceTrace:
    """What :meth:`ArmController.comply` recorded, per control step."""

    t0: float
    times: list[float] = field(default_factory=list)
    sensed: list[float] = field(default_factory=list)
    true_force: list[float] = field(default_factory=list)
    height: list[float] = field(default_factory=list)
    speed: list[float] = field(default_factory=list)
    stopped: bool = False
