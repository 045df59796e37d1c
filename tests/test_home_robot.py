"""The care robot: URDF in pybullet and pinocchio, base, joints, laser, camera."""

from __future__ import annotations

import math

import numpy as np
import pytest

import carebook
from carebook.home import ARM_CHAIN, FINGERTIPS, Home, HomeOptions, RobotOptions, robot_geometry
from carebook.home.bullet import pb

URDF = carebook.asset_path("robots", "care_robot.urdf")


@pytest.fixture
def home():
    with Home("default", seed=0, script="quiet_evening") as h:
        yield h


def test_urdf_has_the_ramcip_parts(home: Home) -> None:
    robot = home.robot
    assert set(ARM_CHAIN) <= set(robot.joints)
    assert {"left_wheel_joint", "right_wheel_joint", "head_pan_joint", "head_tilt_joint"} <= set(
        robot.joints)
    assert sum(n.startswith("finger_") for n in robot.joints) == 9  # three-fingered hand
    for link in (*FINGERTIPS, "wrist_ft_sensor", "rgbd_camera_link", "laser_link", "speaker",
                 "screen", "hand"):
        assert link in robot.links
    lo, hi = robot.limits["elevation_joint"]
    assert (lo, hi) == (0.0, 0.5)
    assert "<mesh" not in URDF.read_text()


def test_footprint_radius_is_read_from_the_urdf_base(home: Home) -> None:
    """One source of truth for the robot's size: the base's collision shape in the URDF,
    read alike with and without a pybullet client, and what base-to-base contact reaches."""
    radius = robot_geometry().footprint_radius
    assert radius == pytest.approx(0.27)  # care_robot.urdf: base_link cylinder radius
    assert home.robot.footprint_radius == radius
    lo, hi = (np.array(v) for v in pb.getAABB(home.robot.body, -1, physicsClientId=home.client))
    assert (hi[:2] - lo[:2]) / 2 == pytest.approx([radius, radius], abs=0.02)


def test_urdf_in_pinocchio_has_an_8_dof_chain_to_the_hand() -> None:
    pin = pytest.importorskip("pinocchio")
    model = pin.buildModelFromUrdf(str(URDF))
    hand = model.frames[model.getFrameId("hand")].parentJoint
    chain = [model.names[j] for j in model.supports[hand] if j > 0]
    assert tuple(chain) == ARM_CHAIN
    assert sum(model.joints[model.getJointId(n)].nv for n in chain) == 8
    data = model.createData()
    q = pin.neutral(model)
    q[model.joints[model.getJointId("elevation_joint")].idx_q] = 0.5
    pin.framesForwardKinematics(model, data, q)
    assert data.oMf[model.getFrameId("hand")].translation[2] > 1.75  # reaches the high shelf
    assert model.existFrame("rgbd_camera_optical_frame")


def test_base_pose_and_differential_drive(home: Home) -> None:
    robot = home.robot
    assert robot.base_pose() == pytest.approx(home.layout.robot_start)
    robot.set_base_pose(1.5, 2.0, 0.0)
    robot.drive(0.5, 0.0)
    for _ in range(20):
        home.step()  # 20 x 0.05 s = 1 s
    x, y, yaw = robot.base_pose()
    assert (x, y, yaw) == pytest.approx((2.0, 2.0, 0.0), abs=1e-6)
    robot.drive(0.0, 10.0)  # clipped to max_yaw_rate
    home.step()
    assert robot.base_pose()[2] == pytest.approx(robot.options.max_yaw_rate * home.options.dt)
    robot.stop()
    assert not robot.moving


def test_joints_hold_and_clip(home: Home) -> None:
    robot = home.robot
    robot.set_joint_positions({"elevation_joint": 0.9, "arm_joint_2": 0.4})
    for _ in range(50):
        home.step()
    q = robot.joint_positions(("elevation_joint", "arm_joint_2"))
    assert q["elevation_joint"] == pytest.approx(0.5, abs=5e-3)
    assert q["arm_joint_2"] == pytest.approx(0.4, abs=1e-2)
    low = robot.link_pose("hand")[0][2]
    robot.set_joint_positions({"elevation_joint": 0.0})
    assert robot.link_pose("hand")[0][2] == pytest.approx(low - 0.5, abs=1e-3)


def test_laser_sees_walls_door_and_person(home: Home) -> None:
    robot = home.robot
    robot.set_base_pose(1.5, 2.0, 0.0)
    scan = robot.laser_scan(home.clock.now)
    ahead = int(np.argmin(np.abs(scan.angles)))
    behind = int(np.argmin(np.abs(np.abs(scan.angles) - math.pi)))
    assert scan.ranges[ahead] == pytest.approx(1.45, abs=0.01)  # hall east wall
    assert scan.hits[behind] == home.bodies["door-front"]  # the closed front door
    assert np.all((scan.ranges >= robot.options.laser_min_range)
                  & (scan.ranges <= robot.options.laser_max_range))
    px, py = home.person.position
    robot.set_base_pose(px - 1.5, py, 0.0)
    scan = robot.laser_scan()
    assert scan.hits[int(np.argmin(np.abs(scan.angles)))] == home.bodies["person"]
    assert scan.points(robot.base_pose()).shape[1] == 2


def test_camera_sees_the_kitchen_table(home: Home) -> None:
    robot = home.robot
    robot.set_base_pose(3.6, 1.6, 0.0)
    robot.set_joint_positions({"head_tilt_joint": 0.5})
    image = robot.camera_image(home.clock.now, width=80, height=60)
    assert image.rgb.shape == (60, 80, 3) and image.rgb.dtype == np.uint8
    assert image.depth.shape == (60, 80)
    assert np.all((image.depth > 0.05) & (image.depth <= robot.options.camera_far + 1e-6))
    assert home.bodies["kitchen_table"] in set(np.unique(image.segmentation))


def test_communication_outputs_are_logged(home: Home) -> None:
    home.robot.say("It is time for your medication", home.clock.now)
    home.robot.show("caregiver_video.mp4", home.clock.now)
    assert [o[1] for o in home.robot.outputs] == ["speaker", "screen"]


def test_collision_check_with_walls(home: Home) -> None:
    home.robot.set_base_pose(0.2, 1.0, 0.0)  # against the west wall
    walls = {v for k, v in home.bodies.items() if k.startswith("wall-")}
    assert walls & set(home.robot.in_collision(ignore=(home.bodies["floor"],)))
    home.robot.set_base_pose(1.5, 2.0, 0.0)
    assert not home.robot.in_collision(ignore=(home.bodies["floor"],))


def test_joints_travel_at_their_velocity_limits(home: Home) -> None:
    robot = home.robot
    robot.set_joint_positions({"turntable_joint": 1.0}, teleport=False)
    assert robot.moving
    home.step()
    speed = 1.0  # [rad/s] the URDF's turntable velocity limit
    assert robot.joint_positions(("turntable_joint",))["turntable_joint"] == pytest.approx(
        speed * home.options.dt)
    home.advance(2.0)
    assert robot.joint_positions(("turntable_joint",))["turntable_joint"] == pytest.approx(1.0)
    assert not robot.moving


def _all_link_poses(robot) -> dict[str, np.ndarray]:
    return {name: np.concatenate(robot.link_pose(name)) for name in robot.links}


def test_setting_the_base_pose_it_has_moves_no_link(home: Home) -> None:
    """pybullet places a base by its centre of mass (0.18 m up in the URDF): re-setting
    the pose the robot reports must not sink it through the floor."""
    robot = home.robot
    before = _all_link_poses(robot)
    robot.set_base_pose(*robot.base_pose())
    after = _all_link_poses(robot)
    for name in before:
        assert after[name] == pytest.approx(before[name], abs=1e-6), name
    assert robot.link_pose("base_link")[0] == pytest.approx([*robot.base_pose()[:2], 0.0])
    lowest = pb.getAABB(robot.body, robot.links["left_wheel"], physicsClientId=home.client)[0][2]
    assert lowest == pytest.approx(0.0, abs=0.01)  # the wheels stand on the floor


def test_laser_and_camera_are_at_their_urdf_heights(home: Home) -> None:
    robot = home.robot
    robot.set_base_pose(1.5, 2.0, 0.7)
    robot.drive(0.3, 0.2)
    home.step()
    robot.stop()
    assert robot.link_pose("laser_link")[0][2] == pytest.approx(0.25, abs=1e-6)
    assert robot.link_pose("rgbd_camera_link")[0][2] == pytest.approx(1.75, abs=1e-6)


def test_pybullet_and_pinocchio_agree_on_the_link_frames(home: Home) -> None:
    pin = pytest.importorskip("pinocchio")
    model = pin.buildModelFromUrdf(str(URDF))
    data = model.createData()
    robot = home.robot
    x, y, yaw = 1.2, 2.3, 0.8
    robot.set_base_pose(x, y, yaw)
    q_named = {"elevation_joint": 0.3, "turntable_joint": -0.6, "arm_joint_2": 0.5,
               "head_tilt_joint": 0.4}
    robot.set_joint_positions(q_named)
    q = pin.neutral(model)
    for name, value in q_named.items():
        q[model.joints[model.getJointId(name)].idx_q] = value
    pin.framesForwardKinematics(model, data, q)
    base = pin.SE3(pin.utils.rpyToMatrix(0.0, 0.0, yaw), np.array([x, y, 0.0]))
    for link in ("base_link", "laser_link", "rgbd_camera_link", "hand", *FINGERTIPS):
        expected = (base * data.oMf[model.getFrameId(link)]).translation
        assert robot.link_pose(link)[0] == pytest.approx(expected, abs=1e-5), link


def test_dynamic_joints_stop_moving_when_they_arrive() -> None:
    options = HomeOptions(dt=1 / 240, robot=RobotOptions(dynamic_joints=True))
    with Home("default", seed=0, script="quiet_evening", options=options) as home:
        robot = home.robot
        robot.set_joint_positions({"turntable_joint": 0.5, "elevation_joint": 0.3},
                                  teleport=False)
        assert robot.moving
        home.advance(3.0)
        assert not robot.moving  # so advance may jump ahead again
        q = robot.joint_positions(("turntable_joint", "elevation_joint"))
        assert q["turntable_joint"] == pytest.approx(0.5, abs=1e-2)
        assert q["elevation_joint"] == pytest.approx(0.3, abs=1e-2)


def _drive_and_swing(home: Home, steps: int, settle_each_step: bool) -> tuple:
    """A robot driving a circle with its arm swinging, the person walking; what the
    world holds at the end (every body's pose, the joints, a laser scan) and the wrist's
    reaction wrench at every step (it shows where each physics step started from)."""
    robot, c = home.robot, home.client
    robot.set_base_pose(1.5, 2.0, 0.0)
    robot.drive(0.3, 0.4)
    robot.set_joint_positions({"turntable_joint": 0.6, "elevation_joint": 0.2})
    home.person.start("visit:sofa_seat")
    wrenches = []
    for i in range(steps):  # the joints hold still, then travel
        if i == steps // 2:
            robot.set_joint_positions({"turntable_joint": -0.6}, teleport=False)
        home.step()
        if settle_each_step:
            robot.settle()  # what an eager reset after each physics step did
        if i % 10 == 9:
            wrenches.append(robot.wrist_wrench().tolist())
    poses = [pb.getBasePositionAndOrientation(pb.getBodyUniqueId(i, physicsClientId=c),
                                              physicsClientId=c)
             for i in range(pb.getNumBodies(physicsClientId=c))]
    return poses, robot.joint_positions(), robot.laser_scan().ranges.tolist(), wrenches


def test_lazily_settled_joints_give_the_eager_trajectory_to_the_bit() -> None:
    """Kinematic joints are put back after a physics step only when something looks or
    the next step starts (:meth:`Robot.settle`): the world must be what putting them
    back at once after every step gives, bit for bit."""
    with Home("default", seed=3) as lazy, Home("default", seed=3) as eager:
        assert _drive_and_swing(lazy, 240, False) == _drive_and_swing(eager, 240, True)


def test_what_a_step_leaves_the_robot_reads_at_its_commanded_joints(home: Home) -> None:
    """A physics step moves kinematic joints a little (motors against gravity); every
    read of the robot sees them back where they were commanded."""
    robot = home.robot
    robot.set_joint_positions({"elevation_joint": 0.3, "turntable_joint": 0.7})
    for _ in range(5):
        home.step()
    assert robot.joint_positions() == robot._targets
    hand, _ = robot.link_pose("hand")
    home.step()
    again, _ = robot.link_pose("hand")
    assert np.array_equal(hand, again)
