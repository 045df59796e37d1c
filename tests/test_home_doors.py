"""Doors with leaves (issue 18, item 3): every interior door of both layouts closes in the
home, the laser and the occupancy grid see it, the person works the doors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from carebook.home import Home, HomeError, load_layout
from carebook.home.doors import leaf_box
from carebook.home.layout import LayoutError
from carebook.home.layout_schema import parse_layout


def _ray_hits(home: Home, start: tuple[float, float], end: tuple[float, float]) -> int:
    """Body id a horizontal ray at 1 m height hits first (-1: nothing)."""
    from carebook.home.bullet import pb
    hit = pb.rayTest([*start, 1.0], [*end, 1.0], physicsClientId=home.client)[0]
    return hit[0]


@pytest.mark.parametrize("layout", ["default", "apartment"])
def test_every_interior_door_has_a_leaf_that_closes_and_the_grid_follows(layout):
    with Home(layout, seed=0) as home:
        interior = [n for n, d in home.layout.doors.items() if not d.exterior]
        assert interior and all(home.layout.doors[n].leaf for n in interior)
        for name in interior:
            door = home.layout.doors[name]
            nx, ny = door.normal
            a = (door.at[0] - 0.6 * nx, door.at[1] - 0.6 * ny)
            b = (door.at[0] + 0.6 * nx, door.at[1] + 0.6 * ny)
            leaf = home.bodies[f"door-{name}"]
            assert home.door_state(name) == "open"
            assert _ray_hits(home, a, b) != leaf  # the way through the gap is clear
            assert not home.occupancy_grid().occupied(*door.at)
            home.close_door(name)
            assert home.door_state(name) == "closed" and not home.door_open(name)
            assert _ray_hits(home, a, b) == leaf  # the leaf fills the gap
            assert home.occupancy_grid().occupied(*door.at)
            home.open_door(name)
            assert _ray_hits(home, a, b) != leaf and not home.occupancy_grid().occupied(*door.at)


def test_open_leaves_stand_where_the_grid_draws_them():
    with Home("default", seed=0) as home:
        grid = home.occupancy_grid()
        assert np.array_equal(grid.grid, home.occupancy_grid(doors_closed=["front"]).grid)
        for name in ("hall_bedroom", "kitchen_living"):
            box = leaf_box(home.layout, home.layout.doors[name], True)
            assert grid.occupied(*box.center)
            from carebook.home.bullet import pb
            aabb_lo, aabb_hi = pb.getAABB(home.bodies[f"door-{name}"],
                                          physicsClientId=home.client)
            centre = (np.array(aabb_lo[:2]) + np.array(aabb_hi[:2])) / 2
            assert centre == pytest.approx(box.center, abs=1e-6)
            extent = (np.array(aabb_hi[:2]) - np.array(aabb_lo[:2])) / 2
            assert extent == pytest.approx(box.half, abs=0.02)  # pybullet pads AABBs a little
        hinged = leaf_box(home.layout, home.layout.doors["hall_bedroom"], True)
        assert home.layout.room_at(*hinged.center) == "bedroom"  # swings into the bedroom
        sliding = leaf_box(home.layout, home.layout.doors["kitchen_living"], True)
        assert abs(sliding.center[1] - 3.5) < 0.1  # runs along its wall


def test_a_door_is_not_closed_on_the_robot_and_nothing_changes():
    with Home("default", seed=0) as home:
        home.robot.set_base_pose(5.0, 3.5, math.pi / 2)  # in the kitchen_living doorway
        with pytest.raises(HomeError, match="robot stands in it"):
            home.close_door("kitchen_living")
        assert home.door_state("kitchen_living") == "open"
        with pytest.raises(HomeError, match="unknown door"):
            home.door_state("no_such_door")


def test_the_person_closes_the_bedroom_door_at_night_and_opens_it_to_walk_through():
    with Home("default", seed=3, start="21:25", script="opens_door_2200") as home:
        home.advance_to("21:45")
        person = home.person
        assert person.activity == "in_bed" and person.room == "bedroom"
        assert [e.detail for e in person.events("closed_door")] == ["hall_bedroom"]
        assert home.door_state("hall_bedroom") == "closed"
        home.advance_to("22:01")  # heads for the front door through the hall
        opened = [e.detail for e in person.events("opened_door")]
        assert opened[:1] == ["hall_bedroom"] and "front" in opened
        assert home.door_state("hall_bedroom") == "open"


def test_the_person_walks_through_an_open_door_and_opens_a_closed_one():
    with Home("default", seed=0, start="19:00",
              script=[]) as home:
        home.person.start("visit:bed_side")  # sofa -> bedroom through living_bedroom
        home.advance(60)
        assert home.person.room == "bedroom" and not home.person.events("opened_door")
    with Home("default", seed=0, start="19:00", script=[]) as home:
        home.close_door("living_bedroom")
        home.close_door("hall_bedroom")
        home.person.start("visit:bed_side")
        home.advance(60)
        assert home.person.room == "bedroom"
        assert [e.detail for e in home.person.events("opened_door")] == ["living_bedroom"]


def test_a_scripted_scenario_closes_a_door_and_unknown_doors_are_refused():
    with Home("default", seed=0, start="19:00", script="shuts_kitchen_door_1905") as home:
        home.advance_to("19:07")
        assert home.door_state("kitchen_living") == "closed"
        assert [e.detail for e in home.person.events("closed_door")] == ["kitchen_living"]
        with pytest.raises(HomeError, match=r"close_door:<door>"):
            home.person.start("close_door:no_such_door")


def test_layout_leaf_fields_are_checked():
    data = {"rooms": {"a": {"rect": [0, 0, 3, 3]}, "b": {"rect": [3, 0, 6, 3]}},
            "doors": {"ab": {"at": [3, 1.5], "between": ["a", "b"], "leaf": "revolving"}},
            "spots": {"s": {"at": [1, 1]}}, "charging_station": {"at": [1, 2]}}
    from pathlib import Path
    with pytest.raises(LayoutError, match=r"doors\.ab\.leaf"):
        parse_layout(data, Path("x.yaml"))
    data["doors"]["ab"] = {"at": [3, 1.5], "between": ["a", "b"], "closed_at_night": True}
    with pytest.raises(LayoutError, match="only a door with a leaf"):
        parse_layout(data, Path("x.yaml"))
    data["doors"]["ab"] = {"at": [3, 1.5], "between": ["a", "b"], "leaf": "sliding"}
    door = parse_layout(data, Path("x.yaml")).doors["ab"]
    assert door.leaf and door.kind == "sliding" and door.starts_open
    assert load_layout("default").doors["front"].starts_open is False
