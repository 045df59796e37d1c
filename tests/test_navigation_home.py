"""The navigate skill in the pybullet home (seed 001 §4.1): parking, replanning, outcomes."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial import Delaunay

from carebook.home import Home
from carebook.skills.navigation import dwa
from carebook.skills.navigation.home_geometry import robot_footprint
from carebook.skills.navigation.navigate import LocalisationError, NavigationOptions, Navigator
from carebook.skills.navigation.parking import ParkingOptions


def clearance(navigator: Navigator, trajectory: np.ndarray) -> float:
    """Smallest distance from the trajectory to the static map's occupied cells."""
    points = navigator.costmap.obstacle_points(sensed=False)
    return float(min(np.min(np.hypot(*(points - p[:2]).T)) for p in trajectory))


@pytest.fixture
def home():
    with Home("default", seed=1) as h:
        yield h


def test_drives_to_the_kitchen_table_and_parks_with_the_cup_within_detection_range(home):
    navigator = Navigator(home)
    outcome = navigator.go_to_furniture("kitchen_table")
    assert outcome.succeeded, outcome.detail
    cup = home.object_position("cup")[:2]  # the object to be detected, not the table centre
    x, y, yaw = outcome.final_pose
    assert np.hypot(x - cup[0], y - cup[1]) <= ParkingOptions().detection_range
    facing = math.atan2(cup[1] - y, cup[0] - x)
    assert abs(math.atan2(math.sin(yaw - facing), math.cos(yaw - facing))) < math.radians(3)
    assert clearance(navigator, outcome.trajectory) > 0.27  # the base never touched a wall


@pytest.mark.parametrize("hour", ["07:00", "19:00", "23:59"])
def test_replans_at_5_hz_of_simulated_time_whatever_the_hour(hour):
    with Home("default", seed=1, start=hour) as home:
        outcome = Navigator(home).go_to_furniture("kitchen_table")
    assert outcome.succeeded, outcome.detail
    # one pose per 0.1 s control period while driving; a global replan every 0.2 s
    assert outcome.replans >= (len(outcome.trajectory) - 2) / 2


def test_parking_candidates_are_indoors(home):
    outcome = Navigator(home).go_to_furniture("high_shelf")  # 20 cm from the east wall
    assert outcome.succeeded, outcome.detail
    ranked = outcome.parking.ranked
    assert ranked and all(home.layout.room_at(*p.xy) != "outside" for p in ranked)
    box = home.object_position("pill_box")[:2]  # the pill box's surface: the box in range
    assert np.hypot(*(outcome.final_pose[:2] - box)) <= ParkingOptions().detection_range


def test_parks_in_front_of_the_person_outside_personal_space(home):
    outcome = Navigator(home).go_to_person()
    assert outcome.succeeded, outcome.detail
    person = np.array(home.person.position[:2])
    offset = outcome.final_pose[:2] - person
    assert np.hypot(*offset) > 1.2
    in_front = math.atan2(offset[1], offset[0]) - home.person.yaw
    assert abs(math.atan2(math.sin(in_front), math.cos(in_front))) <= math.radians(61)


def test_goal_inside_furniture_is_unreachable(home):
    outcome = Navigator(home).navigate_to((5.0, 1.6, 0.0))  # the kitchen table's centre
    assert outcome.reason == "goal_unreachable"


def test_replans_around_a_blocked_door_it_only_sees_on_the_way(home):
    navigator = Navigator(home)
    goal = (1.5, 2.5, 0.0)  # the hall, from the charging station in the living room
    home.add_obstacle("bedroom_block", (3.0, 6.0), (0.3, 0.6))  # living room - bedroom door
    home.add_obstacle("kitchen_block", (5.0, 3.5), (0.6, 0.3))  # and kitchen - living room
    outcome = navigator.navigate_to(goal)
    assert outcome.reason == "blocked"  # ... so the hall cannot be reached at all
    assert outcome.replans > 1
    # the kitchen door opens again; a new navigation forgets the old sightings
    home.remove_obstacle("kitchen_block")
    home.robot.set_base_pose(*home.layout.charging_station)
    outcome = navigator.navigate_to(goal)
    assert outcome.succeeded, outcome.detail
    assert outcome.trajectory[:, 1].min() < 3.5  # it went through the kitchen door
    assert np.hypot(*(outcome.final_pose[:2] - goal[:2])) < 0.05


def test_drives_round_through_the_bedroom_when_the_kitchen_door_is_blocked(home):
    """The rooms of the default home form a ring: with the kitchen door blocked (seen
    only on the way) the door graph answers the replans, and the robot reaches the hall
    through the bedroom."""
    navigator = Navigator(home)
    goal = (1.5, 2.5, 0.0)  # the hall, from the charging station in the living room
    home.add_obstacle("kitchen_block", (5.0, 3.5), (0.6, 0.3))  # kitchen - living room door
    outcome = navigator.navigate_to(goal)
    assert outcome.succeeded, outcome.detail
    assert outcome.door_graph_plans > 0
    assert outcome.trajectory[:, 1].max() > 5.5  # through the living room - bedroom door
    assert np.hypot(*(outcome.final_pose[:2] - goal[:2])) < 0.05


def test_boxed_in_robot_reports_blocked(home):
    x, y, _ = home.robot.base_pose()
    for i, (dx, dy, half) in enumerate(((0.6, 0, (0.05, 0.7)), (-0.6, 0, (0.05, 0.7)),
                                        (0, 0.6, (0.7, 0.05)), (0, -0.6, (0.7, 0.05)))):
        home.add_obstacle(f"wall_{i}", (x + dx, y + dy), half)
    options = NavigationOptions(blocked_patience=2.0)
    outcome = Navigator(home, options).go_to_furniture("kitchen_table")
    assert outcome.reason == "blocked"
    assert outcome.travelled < 0.3


def test_a_goal_something_now_stands_on_ends_blocked_without_touching_it(home):
    navigator = Navigator(home, NavigationOptions(blocked_patience=2.0))
    home.add_obstacle("parcel", (4.5, 5.0), (0.2, 0.2))  # not in the navigator's static map
    outcome = navigator.navigate_to((4.5, 5.0, 0.0))
    assert (outcome.reason, outcome.detail) == ("blocked", "goal occupied")
    gap = np.min(np.abs(outcome.trajectory[:, :2] - (4.5, 5.0)).max(axis=1))
    assert gap > 0.2 + home.robot.footprint_radius


def test_injected_localisation_error_shows_as_a_parking_error(home):
    error = LocalisationError(lateral=0.05, rotational=math.radians(2), seed=7)
    options = NavigationOptions(localisation_error=error, parking_accuracy=0.02)
    navigator = Navigator(home, options)
    outcome = navigator.navigate_to((4.5, 5.0, 0.0))
    lateral, rotational = error.draw(0)
    true_off = np.hypot(*(outcome.final_pose[:2] - outcome.goal[:2]))
    assert abs(true_off - abs(lateral)) < 0.03  # it parked where it believed the goal was
    wrong = true_off > 0.02 or abs(rotational) > options.parking_yaw_accuracy
    assert (outcome.reason == "localisation_error") == wrong
    assert outcome.reason in {"succeeded", "localisation_error"}


def test_footprint_follows_the_arm(home):
    robot = home.robot
    folded = robot_footprint(robot)
    corner = robot.footprint_radius / math.cos(math.pi / 12)  # the base's 12-gon
    assert np.max(np.hypot(*folded.T)) == pytest.approx(corner)
    robot.set_joint_positions({"arm_joint_2": 1.3})  # the arm reaches out ahead of the base
    hand = dwa.to_robot_frame(np.array(robot.base_pose()),
                              np.array([robot.link_pose("hand")[0][:2]]))[0]
    assert hand[0] > 0.8
    ring = NavigationOptions().arm_ring
    reaching = robot_footprint(robot)
    ahead = hand + np.array([ring * 0.99, 0.0])  # the edge of the hand's safety ring
    inside = Delaunay(reaching).find_simplex(np.array([hand, ahead]))
    assert (inside >= 0).all()  # the polygon covers the hand and its safety ring
    assert Delaunay(folded).find_simplex([hand])[0] < 0
    robot.set_joint_positions({"arm_joint_2": 0.0})
    assert np.allclose(robot_footprint(robot), folded)


def test_apartment_two_step_grasp_parking_reaches_the_pill_box():
    with Home("apartment", seed=2) as home:
        navigator = Navigator(home)
        shelf = next(n for n in home.layout.furniture if "shelf" in n)
        steps = navigator.approach_for_grasp(shelf, "pill_box")
        assert [s.reason for s in steps] == ["succeeded", "succeeded"]
        box = home.object_position("pill_box")[:2]
        assert np.hypot(*(steps[1].final_pose[:2] - box)) <= ParkingOptions().arm_reach + 0.02
