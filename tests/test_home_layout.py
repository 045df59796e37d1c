"""Layouts: both shipped homes build; a malformed layout names the file and the field."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

import carebook
from carebook.home import Home, LayoutError, available_layouts, load_layout
from carebook.home.layout import OUTSIDE


def test_both_layouts_ship_and_differ() -> None:
    assert {"default", "apartment"} <= set(available_layouts())
    default, apartment = load_layout("default"), load_layout("apartment")
    assert set(default.rooms) == {"hall", "kitchen", "living_room", "bedroom"}
    assert set(default.rooms) != set(apartment.rooms)
    for layout in (default, apartment):
        assert layout.furniture[layout.objects["pill_box"].on].height >= 1.7  # high shelf
        assert layout.room_at(*layout.spots["medication_spot"]) != OUTSIDE


@pytest.mark.parametrize("name", ["default", "apartment"])
def test_layout_builds_a_world_with_every_thing_in_it(name: str) -> None:
    with Home(name, seed=0) as home:
        layout = home.layout
        for thing in [*layout.furniture, *layout.objects, "robot", "person", "charging_station"]:
            assert thing in home.bodies
        assert sum(n.startswith("wall-") for n in home.bodies) == len(layout.wall_segments())
        assert f"door-{home.front_door}" in home.bodies


def test_walls_leave_a_gap_at_every_door() -> None:
    with Home("default") as home:
        layout = home.layout
        grid = home.occupancy_grid(0.05, doors_closed=False)
        for door in layout.doors.values():
            assert not grid.occupied(*door.at), door.name
        assert home.occupancy_grid(0.05).occupied(*layout.doors["front"].at)  # leaf shut
        home.set_door("front", True)
        assert not home.occupancy_grid(0.05).occupied(*layout.doors["front"].at)


def test_added_obstacle_is_sensed_but_not_in_the_map() -> None:
    with Home("default") as home:
        home.robot.set_base_pose(1.5, 2.0, 0.0)
        body = home.add_obstacle("parcel", (2.2, 2.0), (0.1, 0.3))
        assert home.bodies["parcel"] == body
        scan = home.robot.laser_scan()
        assert scan.hits[int(np.argmin(np.abs(scan.angles)))] == body
        assert not home.occupancy_grid(0.05).occupied(2.2, 2.0)
        with pytest.raises(ValueError, match="already a body"):
            home.add_obstacle("parcel", (2.2, 2.5), (0.1, 0.1))
        with pytest.raises(KeyError, match="not an added obstacle"):
            home.remove_obstacle("sofa")
        home.remove_obstacle("parcel")
        assert "parcel" not in home.bodies
        scan = home.robot.laser_scan()
        assert scan.hits[int(np.argmin(np.abs(scan.angles)))] != body


def test_occupancy_grid_marks_walls_and_furniture() -> None:
    with Home("default") as home:
        grid, origin, resolution = home.occupancy_grid(resolution=0.1)
        assert grid.dtype == bool and resolution == 0.1
        occ = home.occupancy_grid(resolution=0.1)
        assert occ.occupied(0.0, 1.0)  # west wall
        assert occ.occupied(*home.layout.furniture["kitchen_table"].center)
        assert not occ.occupied(*home.layout.spots["sofa_seat"])
        iy, ix = occ.world_to_cell(1.0, 1.0)
        assert occ.cell_to_world(iy, ix) == pytest.approx((1.05, 1.05))
        assert origin[0] < 0 and origin[1] < 0


def _write(tmp_path: Path, mutate) -> Path:
    data = yaml.safe_load(carebook.asset_path("homes", "default.yaml").read_text())
    mutate(data)
    path = tmp_path / "broken.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.mark.parametrize(("mutate", "field"), [
    (lambda d: d["rooms"]["hall"].pop("rect"), "rooms.hall.rect"),
    (lambda d: d["rooms"]["hall"].update(rect=[3, 0, 0, 4]), "rooms.hall.rect"),
    (lambda d: d["doors"]["front"].update(at=[1.0, 1.0]), "doors.front.at"),
    (lambda d: d["doors"]["front"].update(between=["hall", "attic"]), "doors.front.between"),
    (lambda d: d["furniture"]["sofa"].update(room="garage"), "furniture.sofa.room"),
    (lambda d: d["furniture"]["sofa"].update(size=[1, 1]), "furniture.sofa.size"),
    (lambda d: d["objects"]["cup"].update(rests_on="fridge"), "objects.cup.rests_on"),
    (lambda d: d["sensors"][5].update(door="cellar"), "sensors[5].door"),
    (lambda d: d["sensors"][0].update(kind="smoke"), "sensors[0].kind"),
    (lambda d: d["schedule"].update(medication=["8 pm"]), "schedule.medication"),
    (lambda d: d["schedule"].update(night=["07:00", "07:00"]), "schedule.night"),
    (lambda d: d["person"].update(start="garden"), "person.start"),
    # values: finite, positive, house-sized, in place (found by a bad-input review)
    (lambda d: d["furniture"]["sofa"].update(size=[float("nan"), 0.8, 0.45]),
     "furniture.sofa.size"),
    (lambda d: d["charging_station"].update(at=[float("inf"), 4.0]), "charging_station.at"),
    (lambda d: d["doors"]["front"].update(at=[float("nan"), 2.0]), "doors.front.at"),
    (lambda d: d["sensors"][4].update(radius=float("inf")), "sensors[4].radius"),
    (lambda d: d["sensors"][4].update(radius=150), "sensors[4].radius"),
    (lambda d: d["walls"].update(height=10**400), "walls.height"),
    (lambda d: d["doors"]["front"].update(width=100), "doors.front.width"),
    (lambda d: d["doors"]["hall_kitchen"].update(width=3.6), "doors.hall_kitchen.width"),
    (lambda d: d["doors"]["front"].update(at=[3.0, 2.0]), "doors.front.at"),  # inner wall
    (lambda d: d["furniture"]["sofa"].update(center=[50, 1.6]), "furniture.sofa.center"),
    (lambda d: d["furniture"]["sofa"].update(center=[1.0, 1.0]), "furniture.sofa.center"),
    (lambda d: d["furniture"]["sofa"].update(size=[1.8, 0.8, 500]), "furniture.sofa.size"),
    (lambda d: d["furniture"]["sofa"].update(color=[255, 0, 0]), "furniture.sofa.color"),
    (lambda d: d["rooms"]["living_room"].update(rect=[3, 3.5, 7, 800000]),
     "rooms.living_room.rect"),
    (lambda d: d["rooms"].update(annex={"rect": [150, 0, 153, 3]}), "rooms"),
    (lambda d: d["objects"]["cup"].update(size=[0.08, 0.0, 0.1]), "objects.cup.size"),
    (lambda d: d["objects"]["cup"].update(offset=[5.0, 0.0]), "objects.cup.offset"),
    (lambda d: d["charging_station"].update(at=[-5.0, 2.0]), "charging_station.at"),
    (lambda d: d["robot"].update(start=[50.0, 2.0, 0.0]), "robot.start"),
    (lambda d: d["spots"]["outside"].update(at=[-1e6, 2.0]), "spots.outside.at"),
])
def test_malformed_layout_names_file_and_field(tmp_path: Path, mutate, field: str) -> None:
    path = _write(tmp_path, mutate)
    with pytest.raises(LayoutError) as error:
        load_layout(path)
    assert error.value.field == field
    assert str(path) in str(error.value) and field in str(error.value)
    assert isinstance(error.value, carebook.errors.CarebookError)


def test_missing_and_non_yaml_files(tmp_path: Path) -> None:
    with pytest.raises(LayoutError, match="no such layout"):
        load_layout(tmp_path / "nowhere.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("rooms: [unclosed\n")
    with pytest.raises(LayoutError, match="not valid YAML"):
        load_layout(bad)


@pytest.mark.parametrize(("content", "message"), [
    (bytes(range(256)), "not UTF-8 text"),
    (b"[" * 100_000, "not a usable YAML layout"),
    (b"name: " + b"9" * 5000, "not a usable YAML layout"),
    (b"rooms: !!python/object:os.system x\n", "not valid YAML"),
])
def test_unreadable_layout_files_name_the_file(tmp_path: Path, content: bytes,
                                               message: str) -> None:
    path = tmp_path / "bin.yaml"
    path.write_bytes(content)
    with pytest.raises(LayoutError, match=message) as error:
        load_layout(path)
    assert str(path) in str(error.value) and error.value.field == "<file>"


def test_a_folder_or_an_unknown_name_is_a_layout_error(tmp_path: Path) -> None:
    folder = tmp_path / "homes.yaml"
    folder.mkdir()
    for path in (folder, tmp_path):
        with pytest.raises(LayoutError, match="is a folder"):
            load_layout(path)
    with pytest.raises(LayoutError, match="shipped layouts: apartment, corridor, default"):
        load_layout("nope")


def test_yaml_aliases_are_checked_once_not_once_per_use(tmp_path: Path) -> None:
    text = carebook.asset_path("homes", "default.yaml").read_text()
    bomb = "".join(f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 10)}]\n" for i in range(1, 9))
    path = tmp_path / "aliases.yaml"  # 10**8 numbers if every alias were walked anew
    path.write_text(text + "l0: &l0 [.nan]\n" + bomb)
    with pytest.raises(LayoutError, match="finite") as error:
        load_layout(path)
    assert error.value.field.startswith("l")


def test_each_home_owns_its_client_and_closes_it() -> None:
    a, b = Home("default"), Home("apartment")
    assert a.client != b.client
    a.close()
    assert b.robot.base_pose() == pytest.approx(b.layout.robot_start)
    b.close()
