"""RAMCIP's tasks on the robot (seed 001 §5.2): the pieces that let the forgets-it evening
finish -- the arm stowed before the base drives, the pill box found on a long counter,
the grasp parked within the arm's reach, a release that slid still counts, the watch
tries the next monitoring pose, the approach follows the person."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.executive.ramcip import load_setup
from carebook.home import Home
from carebook.skills.manipulation.arm_control import ArmController, manipulation_options
from carebook.skills.manipulation.reaches import READY
from carebook.skills.navigation.home_geometry import robot_footprint
from carebook.skills.navigation.navigate import Navigator
from carebook.tasks import TaskCall
from carebook.tasks.docking import GRASP_RING_SLACK, PILL_BOX, REACH, grasp_parking, stow_arm
from carebook.tasks.monitoring import monitoring_pose, monitoring_poses
from carebook.tasks.registry import TaskContext, run_task


@pytest.fixture
def home():
    with Home("default", seed=0, start="20:02", script="quiet_evening",
              options=manipulation_options()) as h:
        yield h


def context(home) -> TaskContext:
    return TaskContext(home, Navigator(home), load_setup().bindings)


def reach_of_footprint(home) -> float:
    return float(np.hypot(*robot_footprint(home.robot).T).max())


def test_the_arm_is_stowed_over_the_base_before_driving(home):
    robot = home.robot
    base = reach_of_footprint(home)
    robot.set_joint_positions(ArmController(home).arm.named(READY))  # reaching forward
    assert reach_of_footprint(home) > base + 0.3
    stow_arm(home)
    assert reach_of_footprint(home) < base + 0.05  # the DWA's polygon is the base again
    before = home.clock.now
    stow_arm(home)  # already stowed: no time spent
    assert home.clock.now == before


def test_the_detection_aims_at_the_box_on_a_long_counter(home):
    from carebook.skills.perception.watch import IntakeWatcher

    home.place_object(PILL_BOX, at=(3.8, 0.5), on="kitchen_counter")
    # docked beside the box at the counter's west end (where the grasp parking leaves it)
    home.robot.set_base_pose(4.29, 0.91, -2.44)
    expected = np.array(home.semantic_map.where_is(PILL_BOX).pose)
    assert PILL_BOX not in IntakeWatcher(home, "kitchen_counter").start()  # the centre
    assert PILL_BOX in IntakeWatcher(home, "kitchen_counter").start(aim=expected)


def test_the_grasp_parks_within_the_arms_reach_of_the_box(home):
    home.place_object(PILL_BOX, at=(4.89, 1.56), on="kitchen_table")
    home.robot.set_base_pose(4.11, 1.35, 0.26)  # where the release left it, west of the box
    outcomes = grasp_parking(Navigator(home), "kitchen_table")
    assert outcomes[-1].succeeded
    gap = np.hypot(*(home.object_position(PILL_BOX)[:2] - outcomes[-1].final_pose[:2]))
    assert gap <= REACH + GRASP_RING_SLACK + 0.05  # the 1 m ring parked it 0.8 m away


def test_putting_back_a_box_that_already_rests_on_its_shelf_succeeds(home):
    home.place_object(PILL_BOX, at=(4.1, 0.25), on="kitchen_counter")
    ctx = context(home)
    out = run_task(ctx, TaskCall("return_pill_box", ("release", "shelf")))
    assert out.symbol == "pill_box_released" and "already" in out.reason
    home.place_object(PILL_BOX, at=(5.0, 1.6), on="kitchen_table")  # on the wrong surface
    out = run_task(ctx, TaskCall("return_pill_box", ("release", "shelf")))
    assert out.symbol == "pill_box_not_released"


def test_the_monitoring_poses_are_ranked_best_view_first(home):
    poses = monitoring_poses(home, "kitchen_table")
    assert poses[0] == monitoring_pose(home, "kitchen_table")
    assert sorted(poses) == sorted((p.x, p.y, p.theta) for p in
                                   home.semantic_map.parking_poses("kitchen_table"))


def test_act1_approaches_the_person_it_found(home):
    ctx = context(home)
    home.robot.set_base_pose(1.5, 1.9, 0.0)  # in the hall, the person in another room
    out = run_task(ctx, TaskCall("approach_person", ()))
    assert out.symbol == "person_is_approached"
    assert out.detail["distance"] <= 2.0
    assert home.layout.room_at(*home.robot.base_pose()[:2]) == home.person.room


def test_stowing_after_the_watch_leaves_the_box_on_the_table(home):
    """Perception swings the arm behind the head (turntable ~2.9 rad); stowing turns it
    back on a ramp -- commanded at once, the arm whipped round and swept the box off."""
    from carebook.skills.perception.camera import clear_view, look_at

    home.place_object(PILL_BOX, at=(4.89, 1.56), on="kitchen_table")
    home.robot.set_base_pose(4.0, 1.6, 0.0)  # the watch pose west of the table
    clear_view(home.robot)
    look_at(home.robot, np.array([5.0, 1.6, 1.0]))
    before = home.object_position(PILL_BOX)
    stow_arm(home)
    assert np.allclose(home.object_position(PILL_BOX), before, atol=0.01)
    assert reach_of_footprint(home) < home.robot.footprint_radius + 0.1

