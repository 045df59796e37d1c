"""The pill-box handling tasks (seed 001 §5.2) in the simulated home: park, grasp, release."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.home import Home
from carebook.skills.manipulation.arm_control import manipulation_options
from carebook.skills.manipulation.shelf_release import holds_by_shelf_grip
from carebook.skills.navigation.navigate import Navigator
from carebook.tasks import Outcome
from carebook.tasks.handling import (
    bring_pill_box_to_table,
    carry_pill_box,
    fetch_pill_box,
    return_pill_box_to_shelf,
)


def test_fetch_the_pill_box_from_the_table_and_put_it_down_at_the_clear_spot() -> None:
    with Home("default", seed=0, script="quiet_evening", options=manipulation_options()) as home:
        home.place_object("pill_box", at=(5.2, 1.8), on="kitchen_table")
        navigator = Navigator(home)
        fetched = fetch_pill_box(home, navigator)
        assert isinstance(fetched, Outcome)
        assert fetched.symbol == "pill_box_fetched", fetched.reason
        assert home.robot.held == home.bodies["pill_box"]
        assert home.object_position("pill_box")[2] > 0.75 + 0.1  # off the table
        assert not holds_by_shelf_grip(home)  # palm down: the table's release lets it go
        brought = bring_pill_box_to_table(home, navigator)
        assert brought.symbol == "pill_box_on_table", brought.reason
        rest = np.array(brought.detail["rest"])
        spot = np.array(brought.detail["spot"])
        where = home.semantic_map.where_is("pill_box")
    assert home.robot.held is None
    assert np.linalg.norm(rest[:2] - spot) < 0.05
    assert where.parent == "kitchen_table"
    cup = np.array([4.7, 1.7])  # the layout's cup: 0.3 m west of the table's centre
    assert np.linalg.norm(spot - cup) > 0.2  # the release spot keeps clear of it


def test_fetching_when_the_box_is_on_no_surface_says_so() -> None:
    with Home("default", seed=0, script="quiet_evening", options=manipulation_options()) as home:
        home.place_object("pill_box", at=(3.0, 1.0))  # on the floor
        outcome = fetch_pill_box(home, Navigator(home))
    assert outcome.symbol == "pill_box_not_fetched"
    assert "not on any surface" in outcome.reason


def _in_hand(home: Home) -> np.ndarray:
    """The pill box's position in the hand's frame [m]."""
    from scipy.spatial.transform import Rotation

    hand, quat = home.robot.link_pose("hand")
    return Rotation.from_quat(quat).inv().apply(home.object_position("pill_box") - hand)


def test_fetch_from_the_shelf_and_carry_it_to_the_table_held_all_the_way() -> None:
    from carebook.skills.manipulation.arm_control import DRIVING_DT

    with Home("default", seed=0, script="quiet_evening", options=manipulation_options()) as home:
        home.place_object("pill_box", at=(6.74, 2.6), on="high_shelf")  # near end 3 cm in
        navigator = Navigator(home)
        fetched = fetch_pill_box(home, navigator)
        assert fetched.symbol == "pill_box_fetched", fetched.reason
        assert fetched.detail["strategy"] == "shelf"  # the seed's own strategy (§4.3.2)
        box, robot = home.bodies["pill_box"], home.robot
        start = np.array(robot.base_pose()[:2])
        seen: dict = {"held": True, "near": 0.0, "steps": 0, "far": 0.0, "low": 9.0}

        def watch(h: Home) -> None:  # every step of the drive: still in the hand?
            if h.options.dt != DRIVING_DT:  # still at the fine step: the grip to keep
                seen["grip"] = _in_hand(h)
                return
            seen["steps"] += 1
            seen["held"] &= h.robot.held == box
            seen["near"] = max(seen["near"], float(np.linalg.norm(
                h.object_position("pill_box") - h.robot.link_pose("hand")[0])))
            seen["low"] = min(seen["low"], float(h.object_position("pill_box")[2]))
            seen["far"] = max(seen["far"], float(np.linalg.norm(
                np.array(h.robot.base_pose()[:2]) - start)))

        unsubscribe = home.on_step(watch)
        carried = carry_pill_box(home, navigator, "kitchen_table")
        unsubscribe()
        slip = float(np.linalg.norm(_in_hand(home) - seen["grip"]))
        table = home.layout.furniture["kitchen_table"]
        gap_to_table = np.linalg.norm(np.array(robot.base_pose()[:2]) - np.array(table.center))
        held = robot.held == box
    assert carried.symbol == "pill_box_carried", carried.reason
    assert held and seen["held"]  # never let go on the way
    assert seen["far"] > 0.3  # it really drove (shelf to table: ~1 m apart in this kitchen)
    assert seen["near"] < 0.2 and seen["low"] > 1.0  # in the hand, high, all the way
    assert slip < 0.005  # where the grasp put it in the hand, after the drive
    # the whole drive ran at the coarse step
    assert seen["steps"] * DRIVING_DT == pytest.approx(carried.detail["drive_s"], abs=0.11)
    assert gap_to_table < 1.5  # parked at the table


def test_bring_the_pill_box_from_the_shelf_sets_it_down_upright_at_the_clear_spot() -> None:
    from carebook.home.bullet import pb

    with Home("default", seed=0, script="quiet_evening", options=manipulation_options()) as home:
        home.place_object("pill_box", at=(6.74, 2.6), on="high_shelf")
        navigator = Navigator(home)
        fetched = fetch_pill_box(home, navigator)
        assert fetched.symbol == "pill_box_fetched", fetched.reason
        assert fetched.detail["strategy"] == "shelf"
        assert holds_by_shelf_grip(home)  # the residual fingers under the box
        brought = bring_pill_box_to_table(home, navigator)
        rest, quat = home.object_pose("pill_box")
        up = np.array(pb.getMatrixFromQuaternion(list(quat))).reshape(3, 3)[:, 2]
        hand = home.robot.link_pose("grasp_frame")[0]
        touching = home.robot.contacts(home.bodies["pill_box"])
        where = home.semantic_map.where_is("pill_box")
    assert brought.symbol == "pill_box_on_table", brought.reason
    spot = np.array(brought.detail["spot"])
    # set down on the table's edge first (the shelf strategy backwards), pushed clear of it
    edge_rest = np.array(brought.detail["edge_rest"])
    inside = min(0.6 - abs(edge_rest[0] - 5.0), 0.4 - abs(edge_rest[1] - 1.6))  # the table
    assert 0.06 < inside < 0.2 and edge_rest[2] == pytest.approx(0.775, abs=0.005)
    # then taken again from above and put down at the clear spot: upright, let go
    assert np.linalg.norm(rest[:2] - spot) < 0.05
    assert rest[2] == pytest.approx(0.75 + 0.025, abs=0.005)
    assert up[2] > 0.99
    assert home.robot.held is None and touching == []
    assert np.linalg.norm(hand - rest) > 0.1  # the hand away
    assert where.parent == "kitchen_table"


def test_return_the_pill_box_from_the_table_to_the_high_shelf_upright() -> None:
    from carebook.home.bullet import pb

    with Home("default", seed=0, script="quiet_evening", options=manipulation_options()) as home:
        home.place_object("pill_box", at=(5.2, 1.8), on="kitchen_table")
        returned = return_pill_box_to_shelf(home, Navigator(home))
        rest, quat = home.object_pose("pill_box")
        up = np.array(pb.getMatrixFromQuaternion(list(quat))).reshape(3, 3)[:, 2]
        where = home.semantic_map.where_is("pill_box")
        held = home.robot.held
    assert returned.symbol == "pill_box_returned", returned.reason
    assert where.parent == "high_shelf" and held is None
    assert rest[2] == pytest.approx(1.75 + 0.025, abs=0.005)  # standing on the shelf top
    assert up[2] > 0.99
    assert np.linalg.norm(rest[:2] - np.array(returned.detail["spot"])) < 0.08
