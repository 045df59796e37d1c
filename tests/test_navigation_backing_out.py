"""Backing out of a surface before planning (seed 001 §4.1; carebook.skills.navigation.
backing_out): a base docked 2 cm from the table with the held box over its top gets no
safe velocity from the DWA; a short straight reverse off the inflated zone frees it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from carebook.home import Home
from carebook.skills.manipulation.arm_control import ArmController, manipulation_options
from carebook.skills.manipulation.kinematics import HandPose
from carebook.skills.manipulation.reaches import READY
from carebook.skills.navigation.backing_out import (
    FORWARD,
    REVERSE,
    back_out,
    exit_distance,
    is_clear,
)
from carebook.skills.navigation.costmap import Costmap, CostmapOptions
from carebook.skills.navigation.home_geometry import robot_footprint
from carebook.skills.navigation.navigate import NavigationOptions, Navigator
from carebook.skills.navigation.options import BackOutOptions
from carebook.tasks.handling import TUCK

TABLE_NORTH_EDGE = 2.0  # [m] the default home's kitchen table spans y 1.2-2.0


@pytest.fixture
def docked():
    """The base 2 cm north of the kitchen table, facing it, the hand in the carrying
    posture over the table top (where the grasp from the table's north side leaves it)."""
    with Home("default", seed=0, start="20:02", script="quiet_evening",
              options=manipulation_options()) as home:
        home.robot.set_base_pose(5.0, TABLE_NORTH_EDGE + home.robot.footprint_radius + 0.02,
                                 -np.pi / 2)
        home.robot.set_joint_positions(ArmController(home).arm.named(READY))
        for _ in range(20):
            home.step()
        ctl = ArmController(home)
        assert ctl.move_to(HandPose(TUCK, ctl.commanded_pose().rotation))
        yield home


def test_a_base_docked_2cm_from_the_table_backs_out_and_reaches_another_place(docked):
    home = docked
    polygon = robot_footprint(home.robot)
    assert polygon[:, 0].max() > home.robot.footprint_radius + 0.1  # the arm reaches ahead
    navigator = Navigator(home, NavigationOptions(timeout=60.0))
    goal = np.array([4.0, 3.0, 0.0])  # the open floor between kitchen and living room
    outcome = navigator.navigate_to(goal)
    assert outcome.succeeded, outcome.detail
    assert 0.05 < outcome.backed_out <= BackOutOptions().max_distance
    start, first = outcome.trajectory[0], outcome.trajectory[1]
    assert first[1] > start[1] + 0.5 * outcome.backed_out  # straight back, away from it
    assert abs(first[0] - start[0]) < 0.01 and abs(first[2] - start[2]) < 0.01
    assert np.hypot(*(outcome.final_pose[:2] - goal[:2])) < 0.1


def test_without_backing_out_the_docked_base_never_leaves(docked):
    """The premise: every DWA velocity is unsafe there (table points under the arm)."""
    options = NavigationOptions(timeout=5.0, back_out=BackOutOptions(max_distance=0.0))
    outcome = Navigator(docked, options).go_to_charging_station()
    assert outcome.reason == "blocked" and outcome.travelled < 0.01


def test_a_base_in_the_open_does_not_move_before_planning():
    with Home("default", seed=0, start="20:02", script="quiet_evening") as home:
        home.robot.set_base_pose(2.0, 2.0, 0.0)
        navigator = Navigator(home)
        before = home.clock.now
        assert back_out(navigator).reason == "clear"
        assert home.clock.now == before and home.robot.base_pose()[:2] == (2.0, 2.0)


# -- the straight sweep on a synthetic map (no simulation) -----------------------------


def wall_map(rows: int = 60, cols: int = 60) -> Costmap:
    """A 3 m x 3 m room at 5 cm with a wall along x = 1.5 m (x >= 1.5 occupied)."""
    static = np.zeros((rows, cols), dtype=bool)
    static[:, 30:] = True
    return Costmap(static, np.zeros(2), CostmapOptions(), robot_radius=0.27)


def square(half: float) -> np.ndarray:
    return np.array([[-half, -half], [half, -half], [half, half], [-half, half]])


def test_the_reverse_stops_just_past_the_first_clear_pose():
    costmap = wall_map()
    polygon = np.vstack([square(0.27), [[0.45, 0.0]]])  # base and the hand ahead
    polygon = polygon[[0, 1, 4, 2, 3]]
    points = costmap.obstacle_points(sensed=False)
    pose = np.array([1.5 - 0.29, 1.5, 0.0])  # 2 cm from the wall, facing it
    assert not is_clear(pose, polygon, points, costmap)
    options = BackOutOptions()
    s = exit_distance(pose, polygon, points, costmap, REVERSE, options)
    assert s is not None
    clear = np.r_[pose[:2] - (s - options.clearance) * np.array([1.0, 0.0]), 0.0]
    assert is_clear(clear, polygon, points, costmap)
    barely = np.r_[pose[:2] - (s - options.clearance - options.step) * np.array([1.0, 0.0]),
                   0.0]
    assert not is_clear(barely, polygon, points, costmap)  # the first clear pose
    assert exit_distance(pose, polygon, points, costmap, FORWARD, options) is None  # the wall


def test_something_right_behind_leaves_no_way_out():
    costmap = wall_map()
    polygon = square(0.27)
    pose = np.array([1.5 - 0.29, 1.5, 0.0])
    behind = np.array([[pose[0] - 0.30, 1.5 + d] for d in (-0.1, 0.0, 0.1)])  # a person
    points = np.vstack([costmap.obstacle_points(sensed=False), behind])
    options = replace(BackOutOptions(), max_distance=0.6)
    assert exit_distance(pose, polygon, points, costmap, REVERSE, options) is None
    assert exit_distance(pose, polygon, points, costmap, FORWARD, options) is None
