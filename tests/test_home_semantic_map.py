"""The hierarchical semantic map (seed 001 §3.1): hierarchy, queries, XML, moved objects."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from carebook.errors import CarebookError
from carebook.home import Home, HomeError, SemanticMap, load_layout, occupancy_grid
from carebook.home.bullet import pb


@pytest.fixture(scope="module")
def smap() -> SemanticMap:
    return SemanticMap.from_layout(load_layout("default"))


def test_hierarchy_house_rooms_large_and_small_objects(smap: SemanticMap) -> None:
    assert smap.house == "default"
    assert set(smap.rooms) == {"hall", "kitchen", "living_room", "bedroom"}
    assert "high_shelf" in smap.large_objects_in("kitchen")
    shelf = smap.large_objects["high_shelf"]
    assert shelf.label == "shelf" and "supporting_surface" in shelf.affordances
    assert all(p[2] == pytest.approx(1.75) for p in shelf.supporting_surface)
    assert smap.objects_on("high_shelf") == ["pill_box"]


def test_where_is_the_pill_box(smap: SemanticMap) -> None:
    where = smap.where_is("pill_box")
    assert (where.room, where.parent, where.relation) == ("kitchen", "high_shelf", "on")
    assert where.pose[2] > 1.75
    assert str(where) == "the pill_box is on the high_shelf in the kitchen"
    with pytest.raises(KeyError, match="unknown small object"):
        smap.where_is("car_keys")


def test_parking_poses_face_the_object_and_are_free(smap: SemanticMap) -> None:
    grid = occupancy_grid(load_layout("default"), 0.05)  # every door leaf closed
    for name in ("kitchen_table", "high_shelf", "coffee_table"):
        poses = smap.parking_poses(name)
        assert poses, name
        obj = smap.large_objects[name]
        for p in poses:
            assert smap.room_at(p.x, p.y) == obj.room
            assert not grid.occupied(p.x, p.y)
            to_object = math.atan2(obj.pose[1] - p.y, obj.pose[0] - p.x)
            assert abs(math.remainder(to_object - p.theta, 2 * math.pi)) < math.pi / 2


def test_queries_by_affordance_and_label(smap: SemanticMap) -> None:
    surfaces = smap.with_affordance("supporting_surface")
    assert {"kitchen_table", "high_shelf", "coffee_table"} <= set(surfaces)
    assert "sofa" not in surfaces
    assert set(smap.with_label("table")) == {"kitchen_table", "coffee_table"}
    assert smap.supporting_object(5.0, 1.6) == "kitchen_table"
    assert smap.supporting_object(1.5, 2.0) is None


def test_xml_round_trip(smap: SemanticMap, tmp_path: Path) -> None:
    text = smap.to_xml()
    root = ET.fromstring(text)
    assert root.tag == "house"
    shelf = root.find("room[@id='kitchen']/large_object[@id='high_shelf']")
    assert shelf.find("small_object").get("id") == "pill_box"
    assert SemanticMap.from_xml(text) == smap
    path = smap.save(tmp_path / "map.xml")
    assert SemanticMap.load(path) == smap


def test_moving_the_pill_box_updates_its_parent() -> None:
    with Home("default") as home:
        assert home.place_object("pill_box", on="kitchen_table") == "kitchen_table"
        smap = home.semantic_map
        assert smap.where_is("pill_box").parent == "kitchen_table"
        assert "pill_box" in smap.objects_on("kitchen_table")
        assert "pill_box" not in smap.objects_on("high_shelf")
        again = SemanticMap.from_xml(smap.to_xml())
        assert again.where_is("pill_box").parent == "kitchen_table"
        home.place_object("cup", at=(1.5, 2.0))  # on the hall floor
        assert smap.where_is("cup").parent is None and smap.where_is("cup").room == "hall"
        assert SemanticMap.from_xml(smap.to_xml()) == smap


def test_sync_follows_objects_moved_in_the_world() -> None:
    with Home("apartment") as home:
        body = home.bodies["cup"]
        table = home.layout.furniture["kitchenette"]
        pb.resetBasePositionAndOrientation(body, [*table.center, table.height + 0.05],
                                           [0, 0, 0, 1], physicsClientId=home.client)
        home.sync_semantic_map()
        assert home.semantic_map.where_is("cup").parent == "kitchenette"


def test_physics_keeps_objects_on_their_furniture() -> None:
    with Home("default") as home:
        before = {n: home.object_position(n) for n in home.layout.objects}
        for _ in range(400):
            home.step()
        for name, pos in before.items():
            assert home.object_position(name) == pytest.approx(pos, abs=0.01), name


def test_save_to_an_unwritable_place_leaves_no_file(smap: SemanticMap, tmp_path: Path) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    for bad in (blocker / "map.xml", tmp_path):  # under a file; a folder's own name
        with pytest.raises(CarebookError, match="cannot write"):
            smap.save(bad)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]
    assert not list(tmp_path.parent.glob(f".{tmp_path.name}*"))  # no temporary beside it
    assert blocker.read_text() == "not a folder"


@pytest.mark.parametrize("content", [b"<house", b"\xff\xfe",
                                     b'<house><room id="a" rect="1 x"/></house>'])
def test_load_of_a_broken_map_names_the_file(tmp_path: Path, content: bytes) -> None:
    path = tmp_path / "map.xml"
    path.write_bytes(content)
    with pytest.raises(HomeError, match="not a semantic map") as error:
        SemanticMap.load(path)
    assert str(path) in str(error.value)
    with pytest.raises(HomeError, match="cannot read"):
        SemanticMap.load(tmp_path / "missing.xml")


def test_a_parking_pose_prints_rounded_and_named(smap: SemanticMap) -> None:
    pose = smap.parking_poses("high_shelf")[0]
    text = str(pose)
    assert text == f"({pose.x:.2f} m, {pose.y:.2f} m) facing {round(math.degrees(pose.theta))}°"
    assert "e-" not in text and "-0°" not in text and len(text) < 40
