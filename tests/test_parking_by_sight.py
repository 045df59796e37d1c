"""Parking by what must be seen or reached (issue 18, item 4): the surface ring measured
to the object to be detected or to the surface's near edge, and the person fallbacks
(wider ring, side approach, ask to turn) with the strategy they used."""

from __future__ import annotations

import math

import numpy as np
import pytest

from carebook.home import Home
from carebook.skills.navigation.navigate import Navigator
from carebook.skills.navigation.parking import (
    PERSON_STRATEGIES,
    ParkingOptions,
    ParkingTarget,
    ParkingTask,
    measured_radius,
    select_parking,
    select_person_parking,
)
from carebook.skills.navigation.parking_survey import survey_person_parking
from carebook.skills.navigation.targets import surface_target

RANGE = ParkingOptions().detection_range


def _polygon_distance(corners: np.ndarray, xy: np.ndarray) -> float:
    """Distance from a point outside a convex polygon to it (brute force on its edges)."""
    best = math.inf
    for a, b in zip(corners, np.roll(corners, -1, axis=0), strict=True):
        t = np.clip(np.dot(xy - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
        best = min(best, float(np.hypot(*(a + t * (b - a) - xy))))
    return best


def test_measured_radius_to_the_farthest_and_the_nearest_point():
    points = ((0.0, 0.0), (1.0, 0.0))
    xy = np.array([[3.0, 0.0], [0.5, 2.0]])
    far = ParkingTarget(0.5, 0.0, measure="farthest", points=points)
    near = ParkingTarget(0.5, 0.0, measure="nearest", points=points)
    assert measured_radius(far, xy) == pytest.approx([3.0, math.hypot(0.5, 2.0)])
    assert measured_radius(near, xy) == pytest.approx([2.0, math.hypot(0.5, 2.0)])
    with pytest.raises(ValueError, match="unknown measure"):
        measured_radius(ParkingTarget(0, 0, measure="middle", points=points), xy)


@pytest.mark.parametrize(("layout", "surface", "obj"), [
    ("default", "kitchen_table", "cup"), ("default", "high_shelf", "pill_box"),
    ("apartment", "dining_table", "cup"), ("apartment", "wall_shelf", "pill_box")])
def test_every_surface_pose_keeps_its_object_within_detection_range(layout, surface, obj):
    with Home(layout, seed=1) as home:
        navigator = Navigator(home)
        result = navigator.parking_for(surface_target(home, surface))
        assert result.ranked, f"no pose at the {surface}"
        where = home.object_position(obj)[:2]
        for pose in result.ranked:
            assert np.hypot(*(pose.xy - where)) <= RANGE - ParkingOptions().view_margin + 1e-6
            facing = math.atan2(where[1] - pose.y, where[0] - pose.x)
            assert abs(math.remainder(pose.theta - facing, math.tau)) < 1e-6
        # today's ring around the centre picks a pose beyond range for the kitchen table
        f = home.layout.furniture[surface]
        old = select_parking(ParkingTarget(*f.center, f.yaw, ParkingTask.SURFACE, math.pi,
                                           radius=0.5 * math.hypot(*f.size[:2])),
                             home.robot.base_pose()[:2], navigator._static_points,
                             footprint_radius=home.robot.footprint_radius,
                             is_free=navigator._parkable)
        if (layout, surface) == ("default", "kitchen_table"):
            assert np.hypot(*(old.chosen.xy - where)) > RANGE


def test_an_empty_surface_is_measured_to_its_near_edge():
    with Home("default", seed=1) as home:
        assert home.semantic_map.objects_on("kitchen_counter") == []
        result = Navigator(home).parking_for(surface_target(home, "kitchen_counter"))
        corners = np.array(home.layout.furniture["kitchen_counter"].footprint())
        assert result.ranked
        for pose in result.ranked:
            edge = _polygon_distance(corners, pose.xy)
            assert edge <= RANGE - ParkingOptions().view_margin + 0.03  # 5 cm edge samples
            assert pose.radius == pytest.approx(edge, abs=0.03)


def test_look_for_names_what_must_be_seen():
    with Home("default", seed=1) as home:
        home.place_object("pill_box", at=(5.45, 1.35), on="kitchen_table")
        target = surface_target(home, "kitchen_table", look_for=["cup", "pill_box"])
        result = Navigator(home).parking_for(target)
        for pose in result.ranked[:20]:
            for obj in ("cup", "pill_box"):
                assert np.hypot(*(pose.xy - home.object_position(obj)[:2])) <= RANGE


def _corner_walls() -> np.ndarray:
    """Obstacle points of a room corner at the origin: walls along x = 0 and y = 0."""
    s = np.arange(-0.5, 4.0, 0.05)
    return np.vstack([np.c_[s, np.zeros_like(s)], np.c_[np.zeros_like(s), s]])


def test_a_person_facing_into_a_corner_is_approached_by_a_fallback():
    target = ParkingTarget(0.4, 0.4, -3 * math.pi / 4, ParkingTask.PERSON, math.radians(60),
                           radius=0.3)
    walls = _corner_walls()
    inside = lambda xy: xy[0] > 0 and xy[1] > 0  # noqa: E731
    plain = select_parking(target, np.array([3.0, 3.0]), walls, is_free=inside,
                           footprint_radius=0.28)
    assert plain.chosen is None  # the seed's ring in front of them: nothing fits
    result = select_person_parking(target, np.array([3.0, 3.0]), walls, is_free=inside,
                                   footprint_radius=0.28)
    assert result.strategy == "ask_to_turn" and result.chosen is not None
    assert result.chosen.radius > ParkingOptions().personal_space
    # facing the wall, away from the corner: the side approach is enough, tried first
    along = select_person_parking(ParkingTarget(0.4, 1.5, math.pi,
                                                ParkingTask.PERSON, math.radians(60),
                                                radius=0.3),
                                  np.array([3.0, 3.0]), walls, is_free=inside,
                                  footprint_radius=0.28)
    assert along.strategy == "side" and along.chosen is not None
    # in the open the plain ring is used
    free = select_person_parking(ParkingTarget(2.0, 2.0, 0.0, ParkingTask.PERSON,
                                               math.radians(60), radius=0.3),
                                 np.array([3.0, 3.0]), walls, is_free=inside,
                                 footprint_radius=0.28)
    assert free.strategy == "ring"


def test_the_robot_asks_the_person_in_the_corner_to_turn_and_they_do():
    with Home("default", seed=1, script=[]) as home:
        home.person.position = np.array([0.45, 0.45])  # the hall's south-west corner
        home.person.yaw = -3 * math.pi / 4  # facing into it
        home.person.update(0.0)
        outcome = Navigator(home).go_to_person()
        assert outcome.succeeded, outcome.detail
        assert outcome.parking.strategy == "ask_to_turn"
        assert any("turn towards me" in text for _, text in _said(home))
        x, y, _ = outcome.final_pose
        facing = math.atan2(y - 0.45, x - 0.45)
        assert abs(math.remainder(home.person.yaw - facing, math.tau)) < 1e-6
        assert home.person.events("turned_towards")


def _said(home: Home) -> list[tuple[float, str]]:
    return [(time, text) for time, channel, text in home.robot.outputs if channel == "speaker"]


def test_the_survey_counts_every_pose_once_and_the_fallbacks_leave_none_failing():
    with Home("default", seed=0) as home:
        survey = survey_person_parking(Navigator(home), count=40, seed=3)
    assert sum(survey.used.values()) == 40
    assert set(survey.used) == {*PERSON_STRATEGIES, "none"}
    assert survey.used["none"] == 0
    assert 0.0 < survey.without_fallback_failing < 0.5  # corners and walls need fallbacks
