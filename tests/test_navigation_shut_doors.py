"""A closed door on the robot's way (issue 18, item 3): the laser sees the leaf, the
cost map and the door-aware planner follow, and the navigation drives around the door
or reports it shut."""

from __future__ import annotations

import math

import numpy as np

from carebook.home import Home
from carebook.skills.navigation.home_geometry import doors_crossed
from carebook.skills.navigation.navigate import Navigator


def test_a_closed_door_is_seen_by_the_laser_and_driven_around():
    with Home("default", seed=1, script=[]) as home:
        navigator = Navigator(home)
        assert not navigator.costmap.static[navigator.costmap.world_to_cell(
            np.array([5.0, 3.5]))]  # the robot's map is the home as built: the door open
        home.close_door("kitchen_living")
        home.robot.set_base_pose(5.5, 4.6, -math.pi / 2)  # living room, facing the door
        outcome = navigator.navigate_to((4.5, 2.6, 0.0))  # the kitchen, behind it
        assert outcome.succeeded, outcome.detail
        assert outcome.doors_shut == ("kitchen_living",)
        assert outcome.door_graph_plans > 0  # the door graph answered while it was shut
        # the way it drove: through the bedroom and the hall, never the shut door
        driven = outcome.trajectory[:, :2]
        assert "kitchen_living" not in doors_crossed(home.layout, driven)
        assert {"living_bedroom", "hall_bedroom", "hall_kitchen"} <= set(
            doors_crossed(home.layout, driven))
        assert home.layout.room_at(*outcome.final_pose[:2]) == "kitchen"


def test_a_door_shut_on_the_only_way_is_reported_as_shut():
    with Home("default", seed=1, script=[]) as home:
        navigator = Navigator(home)
        home.close_door("hall_kitchen")
        home.close_door("hall_bedroom")  # the hall's other ways out: the front door is shut
        home.robot.set_base_pose(2.0, 1.5, 0.0)
        outcome = navigator.navigate_to((4.0, 2.3, 0.0))
        assert outcome.reason == "door_shut"
        assert "hall_kitchen" in outcome.detail and "hall_kitchen" in outcome.doors_shut
        assert outcome.duration < 2.0  # no waiting for a door to open by itself
        home.open_door("hall_kitchen")  # opened: the same navigator gets through
        again = navigator.navigate_to((4.0, 2.3, 0.0))
        assert again.succeeded, again.detail
        assert again.doors_shut == ("hall_bedroom",)  # still shut, seen, not on the way


def test_a_person_in_the_doorway_is_not_a_shut_door():
    with Home("default", seed=1, script=[]) as home:
        navigator = Navigator(home)
        home.person.position = np.array([3.0, 1.5])  # standing in the hall_kitchen gap
        home.person.update(0.0)
        home.robot.set_base_pose(2.0, 1.5, 0.0)
        home.close_door("hall_bedroom")
        scan = home.robot.laser_scan(home.clock.now)
        believed = navigator.believed_pose()
        angles = scan.angles + believed[2]
        ends = believed[:2] + scan.ranges[:, None] * np.c_[np.cos(angles), np.sin(angles)]
        navigator.costmap.update_from_scan(believed[:2], ends, scan.hits >= 0)
        assert "hall_kitchen" not in navigator.shut_doors()
        assert "hall_bedroom" in navigator.shut_doors()
