"""The care robot in the simulated home, after RAMCIP (seed 001 §2.2).

``assets/robots/care_robot.urdf`` (primitives only, so it loads in pybullet and in
pinocchio alike) has a differential mobile base, an elevation mechanism (prismatic),
a turntable and a 6-DoF arm — an 8-DoF redundant chain from base to hand — a wrist
force/torque sensor, a three-fingered hand with fingertip force-sensor frames, a
pan/tilt head with an RGB-D camera, a 360° laser frame, a speaker and a screen.

In the simulation the base is driven kinematically (unicycle model integrated each
step; navigation skills command ``(v, ω)`` or set the pose).  Joints are kinematic by
default too: each step they move towards their targets at their velocity limits and
physics does not move them, which is stable at the home's coarse step.  With
``RobotOptions.dynamic_joints`` they are position motors under gravity instead, for
manipulation skills that step physics finely (``HomeOptions.dt`` ≈ 1/240 s).
The laser is a batch of pybullet ray casts; the camera renders with pybullet's
TinyRenderer, which works in DIRECT mode without a display.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from carebook.home.bullet import pb
from carebook.home.robot_geometry import RobotGeometry, robot_geometry
from carebook.resources import asset_path

#: The 8-DoF chain from base to hand (seed 001 §2.2): elevation + turntable + 6-DoF arm.
ARM_CHAIN = ("elevation_joint", "turntable_joint", *(f"arm_joint_{i}" for i in range(1, 7)))
FINGERTIPS = ("finger_a_tip", "finger_b_tip", "finger_c_tip")
JOINT_TOLERANCE = 1e-3  # [rad or m] a dynamic joint this close to its target has arrived


@dataclass(frozen=True)
class RobotOptions:
    """The robot's model file, base speed limits and sensor parameters (seed 001 §2.2)."""

    urdf: str = "care_robot.urdf"  # file under assets/robots
    max_speed: float = 0.6  # [m/s] base linear speed limit
    max_yaw_rate: float = 1.2  # [rad/s] base angular speed limit
    laser_rays: int = 360  # rays over 360°
    laser_min_range: float = 0.3  # [m] rays start outside the base footprint
    laser_max_range: float = 8.0  # [m]
    #: the proximity ring (a care robot's bumper-level sonar/IR ring): rays that start on
    #: the base's outline, so it sees what lies inside the laser's minimum range
    proximity_rays: int = 36  # rays over 360°
    proximity_range: float = 0.5  # [m] reach beyond the outline
    proximity_heights: tuple[float, ...] = (0.1, 0.25)  # [m] above the floor
    camera_width: int = 320  # [px]
    camera_height: int = 240  # [px]
    camera_fov: float = 58.0  # [deg] vertical field of view (RGB-D sensor)
    camera_near: float = 0.1  # [m]
    camera_far: float = 8.0  # [m]
    dynamic_joints: bool = False  # joints as motors under gravity (needs a fine physics step)
    fingertip_stiffness: float = 1000.0  # [N/m] compliant fingertip pads (force-sensor domes)
    fingertip_damping: float = 50.0  # [N s/m]
    finger_friction: float = 1.0  # lateral friction of the rubber-coated fingers and pads


@dataclass(frozen=True)
class LaserScan:
    """One 360° scan: ``ranges[i]`` [m] along ``angles[i]`` [rad, robot frame].

    ``hits[i]`` is the pybullet body id hit, ``-1`` for no return (range = max range).
    """

    time: float
    angles: np.ndarray
    ranges: np.ndarray
    hits: np.ndarray

    def points(self, pose: tuple[float, float, float]) -> np.ndarray:
        """Returns as world ``(x, y)`` points, given the base pose at scan time."""
        x, y, yaw = pose
        ok = self.hits >= 0
        a = self.angles[ok] + yaw
        return np.column_stack([x + self.ranges[ok] * np.cos(a), y + self.ranges[ok] * np.sin(a)])


@dataclass(frozen=True)
class CameraImage:
    """An RGB-D frame: ``rgb`` (H, W, 3) uint8, ``depth`` (H, W) [m], ``segmentation``
    (H, W) body ids (``-1`` background)."""

    time: float
    rgb: np.ndarray
    depth: np.ndarray
    segmentation: np.ndarray


@dataclass(frozen=True)
class Contact:
    """One contact point on the robot: its ``link``, the ``other`` body (and its link
    index, ``-1`` for a base), the world ``position`` on the robot, the unit ``normal``
    pointing from the other body into the robot, the ``normal_force`` [N] and the two
    lateral friction force components along ``lateral`` (2, 3) [N]."""

    link: str
    other: int
    other_link: int
    position: np.ndarray
    normal: np.ndarray
    normal_force: float
    friction: np.ndarray  # (2,) [N] along lateral[0], lateral[1]
    lateral: np.ndarray  # (2, 3) unit directions


@dataclass
class Robot:
    """The care robot body in one home's pybullet client (built by :class:`Home`)."""

    client: int
    start: tuple[float, float, float]
    options: RobotOptions = field(default_factory=RobotOptions)

    def __post_init__(self) -> None:
        c = self.client
        path = asset_path("robots", self.options.urdf)
        x, y, yaw = self.start
        self.body = pb.loadURDF(str(path), [x, y, 0.0], pb.getQuaternionFromEuler([0, 0, yaw]),
                                useFixedBase=True, physicsClientId=c,
                                flags=pb.URDF_USE_INERTIA_FROM_FILE)
        # pybullet places and reports a base by its inertial (centre-of-mass) frame; the
        # URDF's base_link frame is this transform away from it (0.18 m below).
        inertial = pb.getDynamicsInfo(self.body, -1, physicsClientId=c)[3:5]
        self._inertial = (tuple(inertial[0]), tuple(inertial[1]))
        self._inertial_inv = pb.invertTransform(*self._inertial)
        self.joints: dict[str, int] = {}
        self.links: dict[str, int] = {"base_link": -1}
        self.limits: dict[str, tuple[float, float]] = {}
        self._efforts: dict[str, float] = {}
        self._speeds: dict[str, float] = {}
        for j in range(pb.getNumJoints(self.body, physicsClientId=c)):
            info = pb.getJointInfo(self.body, j, physicsClientId=c)
            self.links[info[12].decode()] = j
            if info[2] != pb.JOINT_FIXED:
                name = info[1].decode()
                self.joints[name] = j
                self.limits[name] = (info[8], info[9])
                self._efforts[name] = info[10]
                self._speeds[name] = info[11] if info[11] > 0 else 1.0
        self._force_limits: dict[str, float] = {}  # motor force limits set by skills
        self._targets = dict.fromkeys(self.joints, 0.0)
        self._q = dict.fromkeys(self.joints, 0.0)
        self._joint_ids = [self.joints[n] for n in self._q]  # ``_q``'s order (batched resets)
        self._rest = [[0.0]] * len(self._joint_ids)  # zero velocity of each joint
        self._settled = True  # kinematic joints are where ``_q`` says (see after_physics)
        self._pose = np.array(self.start, dtype=float)
        self.command = (0.0, 0.0)  # (v [m/s], omega [rad/s])
        for tip in FINGERTIPS:  # soft pads: a stiff arm can touch a table without a spike
            pb.changeDynamics(self.body, self.links[tip], physicsClientId=c,
                              contactStiffness=self.options.fingertip_stiffness,
                              contactDamping=self.options.fingertip_damping)
        for name, index in self.links.items():  # rubber-coated fingers
            if name.startswith("finger_"):
                pb.changeDynamics(self.body, index, physicsClientId=c,
                                  lateralFriction=self.options.finger_friction)
        wrist = self.links["wrist_ft_sensor"]
        pb.enableJointForceTorqueSensor(self.body, wrist, True, physicsClientId=c)
        self._constraint: int | None = None
        self.held: int | None = None  # the body attached to the hand, if any
        self._hold()
        self.outputs: list[tuple[float, str, str]] = []  # (time, channel, content)

    # -- base ---------------------------------------------------------------------------
    @property
    def geometry(self) -> RobotGeometry:
        """The robot's size as its URDF gives it (:func:`~carebook.home.robot_geometry`)."""
        return robot_geometry(self.options.urdf)

    @property
    def footprint_radius(self) -> float:
        """Radius [m] of the base's collision footprint (the URDF's ``base_link``)."""
        return self.geometry.footprint_radius

    def base_pose(self) -> tuple[float, float, float]:
        """``(x [m], y [m], yaw [rad])`` of the base in the map frame."""
        return (float(self._pose[0]), float(self._pose[1]), float(self._pose[2]))

    def set_base_pose(self, x: float, y: float, yaw: float) -> None:
        """Teleport the base frame to ``(x, y)`` on the floor, heading ``yaw``.

        The base frame (the URDF's ``base_link``, between the wheels on the floor) is
        placed, not pybullet's centre of mass, so the links stay at their URDF heights.
        Navigation skills check collisions themselves.
        """
        self._pose[:] = (x, y, math.atan2(math.sin(yaw), math.cos(yaw)))
        com = pb.multiplyTransforms([x, y, 0.0], pb.getQuaternionFromEuler([0, 0, yaw]),
                                    *self._inertial)
        pb.resetBasePositionAndOrientation(self.body, *com, physicsClientId=self.client)

    def drive(self, v: float, omega: float) -> None:
        """Command base velocities, clipped to the options' limits (kept until changed)."""
        o = self.options
        self.command = (float(np.clip(v, -o.max_speed, o.max_speed)),
                        float(np.clip(omega, -o.max_yaw_rate, o.max_yaw_rate)))

    def stop(self) -> None:
        self.command = (0.0, 0.0)

    @property
    def moving(self) -> bool:
        """True while the base is commanded to move or a joint is still travelling."""
        return self.command != (0.0, 0.0) or self._q != self._targets

    def update(self, dt: float) -> None:
        """Move joints towards their targets and integrate the unicycle model over ``dt``.

        The base is placed before the joints are reset: each call moves every link's
        collision shape, and the second finds them nearer where they go (~10 µs less a
        step); the state both leave is the same.
        """
        reset = not self._settled  # the physics step must start from ``_q``
        if not self.options.dynamic_joints and self._q != self._targets:
            for name, goal in self._targets.items():
                q = self._q[name]
                if q != goal:
                    step = self._speeds[name] * dt
                    self._q[name] = goal if abs(goal - q) <= step else q + math.copysign(step,
                                                                                       goal - q)
            reset = True
        v, w = self.command
        if v != 0.0 or w != 0.0:
            x, y, yaw = self._pose.tolist()  # (floats: numpy scalars are slow, same values)
            if abs(w) < 1e-9:
                x, y = x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw)
            else:
                x += v / w * (math.sin(yaw + w * dt) - math.sin(yaw))
                y -= v / w * (math.cos(yaw + w * dt) - math.cos(yaw))
            self.set_base_pose(x, y, yaw + w * dt)
        if reset:
            self._apply_kinematic()

    def in_collision(self, margin: float = 0.0, ignore: tuple[int, ...] = ()) -> list[int]:
        """Body ids within ``margin`` [m] of the robot, except those in ``ignore``."""
        self.settle()
        c, hits = self.client, []
        for i in range(pb.getNumBodies(physicsClientId=c)):
            other = pb.getBodyUniqueId(i, physicsClientId=c)
            if other == self.body or other in ignore:
                continue
            if pb.getClosestPoints(self.body, other, margin, physicsClientId=c):
                hits.append(other)
        return sorted(hits)

    # -- joints ---------------------------------------------------------------------------
    def joint_positions(self, names: tuple[str, ...] | None = None) -> dict[str, float]:
        self.settle()
        names = tuple(self.joints) if names is None else names
        states = pb.getJointStates(self.body, [self.joints[n] for n in names],
                                   physicsClientId=self.client)
        return {n: s[0] for n, s in zip(names, states, strict=True)}

    def set_joint_positions(self, positions: dict[str, float], teleport: bool = True) -> None:
        """Set joint targets (clipped to limits).

        ``teleport`` puts the joints there at once; otherwise they travel at their
        velocity limits over the next steps (:attr:`moving` until they arrive).
        """
        for name, q in positions.items():
            lo, hi = self.limits[name]
            q = float(np.clip(q, lo, hi)) if lo < hi else float(q)
            self._targets[name] = q
            if teleport:
                self._q[name] = q
                pb.resetJointState(self.body, self.joints[name], q, physicsClientId=self.client)
        self._hold()

    def limit_joint_forces(self, limits: dict[str, float | None]) -> None:
        """Cap the motor force [N or N·m] of dynamic joints (``None`` restores the default,
        five times the URDF effort) — how a skill sets a grip force with the fingers."""
        for name, limit in limits.items():
            if name not in self.joints:
                raise KeyError(f"no joint {name!r}")
            if limit is None:
                self._force_limits.pop(name, None)
            else:
                self._force_limits[name] = float(limit)
        self._hold()

    def after_physics(self) -> None:
        """Undo what a physics step did to kinematic joints, or see which dynamic joints
        have arrived (called by :class:`Home` after each physics step).

        A dynamic joint has arrived when it is within :data:`JOINT_TOLERANCE` of its
        target, or has stopped short of it (held by gravity or an obstacle).
        """
        if not self.options.dynamic_joints:
            self._settled = False  # put back lazily: by settle(), or the next update()
            return
        pending = [n for n, goal in self._targets.items() if self._q[n] != goal]
        if not pending:
            return
        states = pb.getJointStates(self.body, [self.joints[n] for n in pending],
                                   physicsClientId=self.client)
        for name, (q, speed, *_) in zip(pending, states, strict=True):
            arrived = abs(q - self._targets[name]) <= JOINT_TOLERANCE
            stalled = abs(speed) < 1e-3 and abs(q - self._q[name]) < 1e-6
            self._q[name] = self._targets[name] if arrived or stalled else q

    def settle(self) -> None:
        """Put the kinematic joints back where a physics step moved them from.

        A physics step moves kinematic joints a little (their motors against gravity);
        they are put back at ``_q``, at rest, before anything can see them — lazily: every
        method of the robot that reads pybullet calls this first, and :meth:`update`
        does before the next physics step.  A step that also moves a joint then costs one
        batched reset instead of two (putting links back is most of a reset's cost), and
        what any reader sees is what it saw with an eager reset, to the bit.  Code that
        queries pybullet about the robot's links directly calls this first.
        """
        if not self._settled:
            self._apply_kinematic()

    def _apply_kinematic(self) -> None:
        """Put every joint at ``_q`` at rest, in one batched call (a per-joint
        ``resetJointState`` loop cost ~10x more and dominated a home step)."""
        pb.resetJointStatesMultiDof(self.body, self._joint_ids, [[q] for q in self._q.values()],
                                    self._rest, physicsClientId=self.client)
        self._settled = True

    def _hold(self) -> None:
        ids = [self.joints[n] for n in self._targets]
        pb.setJointMotorControlArray(
            self.body, ids, pb.POSITION_CONTROL, targetPositions=list(self._targets.values()),
            forces=[self._force_limits.get(n, max(self._efforts[n], 1.0) * 5)
                    for n in self._targets],
            physicsClientId=self.client)

    def link_pose(self, link: str) -> tuple[np.ndarray, np.ndarray]:
        """World position and quaternion ``(x, y, z, w)`` of a link frame.

        Frames are the URDF's (as pinocchio has them), not pybullet's inertial frames.
        """
        self.settle()
        index = self.links[link]
        if index == -1:
            com = pb.getBasePositionAndOrientation(self.body, physicsClientId=self.client)
            pos, quat = pb.multiplyTransforms(*com, *self._inertial_inv)
        else:
            state = pb.getLinkState(self.body, index, computeForwardKinematics=True,
                                    physicsClientId=self.client)
            pos, quat = state[4], state[5]
        return np.array(pos), np.array(quat)

    # -- sensing ------------------------------------------------------------------------
    def laser_scan(self, time: float = 0.0) -> LaserScan:
        """A 360° scan from the laser frame by batch ray casts."""
        o = self.options
        origin, _ = self.link_pose("laser_link")
        yaw = self._pose[2]
        angles = np.linspace(-math.pi, math.pi, o.laser_rays, endpoint=False)
        d = np.column_stack([np.cos(angles + yaw), np.sin(angles + yaw), np.zeros_like(angles)])
        starts = origin + o.laser_min_range * d
        ends = origin + o.laser_max_range * d
        results = pb.rayTestBatch(starts.tolist(), ends.tolist(), physicsClientId=self.client)
        hits = np.array([r[0] for r in results], dtype=int)
        fraction = np.array([r[2] for r in results])
        ranges = o.laser_min_range + fraction * (o.laser_max_range - o.laser_min_range)
        ranges[hits < 0] = o.laser_max_range
        return LaserScan(time, angles, ranges, hits)

    def proximity_scan(self, time: float = 0.0) -> LaserScan:
        """The proximity ring (:func:`carebook.home.proximity.proximity_scan`)."""
        from carebook.home.proximity import proximity_scan

        return proximity_scan(self, time)

    def camera_image(self, time: float = 0.0, width: int | None = None,
                     height: int | None = None) -> CameraImage:
        """Render the head's RGB-D camera (TinyRenderer, works in DIRECT mode)."""
        o = self.options
        w, h = width or o.camera_width, height or o.camera_height
        pos, quat = self.link_pose("rgbd_camera_link")
        rot = np.array(pb.getMatrixFromQuaternion(quat.tolist())).reshape(3, 3)
        forward, up = rot[:, 0], rot[:, 2]
        view = pb.computeViewMatrix(pos.tolist(), (pos + forward).tolist(), up.tolist())
        proj = pb.computeProjectionMatrixFOV(o.camera_fov, w / h, o.camera_near, o.camera_far)
        _, _, rgba, depth_buffer, seg = pb.getCameraImage(
            w, h, view, proj, renderer=pb.ER_TINY_RENDERER, physicsClientId=self.client)
        rgba = np.asarray(rgba, dtype=np.uint8).reshape(h, w, 4)
        zb = np.asarray(depth_buffer, dtype=float).reshape(h, w)
        near, far = o.camera_near, o.camera_far
        depth = far * near / (far - (far - near) * zb)
        seg = np.asarray(seg, dtype=int).reshape(h, w)
        seg = np.where(seg < 0, -1, seg & 0xFFFFFF)  # body id (low 24 bits)
        return CameraImage(time, rgba[:, :, :3].copy(), depth, seg)

    def fingertip_forces(self) -> dict[str, float]:
        """Total normal contact force on each fingertip [N] (the fingertip sensors)."""
        self.settle()
        out = {}
        for tip in FINGERTIPS:
            contacts = pb.getContactPoints(bodyA=self.body, linkIndexA=self.links[tip],
                                           physicsClientId=self.client)
            out[tip] = float(sum(c[9] for c in contacts))
        return out

    def contacts(self, other: int | None = None, links: tuple[str, ...] | None = None
                 ) -> list[Contact]:
        """The robot's contact points from the last physics step, with ``other`` (a body
        id; default any body) and on ``links`` (link names; default any link)."""
        self.settle()
        names = {i: n for n, i in self.links.items()}
        kwargs = {} if other is None else {"bodyB": other}
        out = []
        for c in pb.getContactPoints(bodyA=self.body, physicsClientId=self.client, **kwargs):
            link = names[c[3]]
            if links is not None and link not in links:
                continue
            out.append(Contact(link, c[2], c[4], np.array(c[5]), np.array(c[7]), float(c[9]),
                               np.array([c[10], c[12]]), np.array([c[11], c[13]])))
        return out

    def attach(self, body: int, link: str = "hand") -> None:
        """Hold ``body`` rigidly where it is now, relative to ``link`` (a fixed
        constraint: how a skill keeps a grasped object once its grasp passed a
        force-closure test, where simulated finger friction alone is unreliable)."""
        self.settle()
        c = self.client
        index = self.links[link]
        state = pb.getLinkState(self.body, index, computeForwardKinematics=True,
                                physicsClientId=c)
        com, com_quat = state[0], state[1]  # the link's inertial frame
        pos, quat = pb.getBasePositionAndOrientation(body, physicsClientId=c)
        inv = pb.invertTransform(com, com_quat)
        rel_pos, rel_quat = pb.multiplyTransforms(*inv, pos, quat)
        self.detach()
        self.held = body
        self._constraint = pb.createConstraint(
            self.body, index, body, -1, pb.JOINT_FIXED, [0, 0, 0], rel_pos, [0, 0, 0],
            rel_quat, [0, 0, 0, 1], physicsClientId=c)
        pb.changeConstraint(self._constraint, maxForce=200.0, physicsClientId=c)

    def detach(self) -> None:
        """Let go of what :meth:`attach` holds (nothing happens when nothing is held)."""
        if getattr(self, "_constraint", None) is not None:
            pb.removeConstraint(self._constraint, physicsClientId=self.client)
        self._constraint = None
        self.held = None

    def wrist_wrench(self) -> np.ndarray:
        """Reaction wrench ``(fx, fy, fz, mx, my, mz)`` at the wrist F/T sensor [N, N·m]."""
        self.settle()
        state = pb.getJointState(self.body, self.links["wrist_ft_sensor"],
                                 physicsClientId=self.client)
        return np.array(state[2])

    # -- communication outputs ------------------------------------------------------------
    def say(self, text: str, time: float) -> None:
        """Speak through the speaker (logged; the person hears it via :meth:`Person.remind`)."""
        self.outputs.append((time, "speaker", text))

    def show(self, media: str, time: float) -> None:
        """Show a message or video on the screen (logged)."""
        self.outputs.append((time, "screen", media))
