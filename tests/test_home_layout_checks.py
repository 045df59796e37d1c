"""Layouts a person would get wrong are refused, naming the file and the field."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

import carebook
from carebook.home import LayoutError, load_layout


def broken(tmp_path: Path, mutate) -> Path:
    data = yaml.safe_load(carebook.asset_path("homes", "default.yaml").read_text())
    mutate(data)
    path = tmp_path / "home.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def no_bedroom_doors(data) -> None:
    del data["doors"]["hall_bedroom"], data["doors"]["living_bedroom"]
    data["person"]["start"] = "bed_side"


def only_a_door_to_the_garden(data) -> None:
    no_bedroom_doors(data)
    data["doors"]["garden"] = {"at": [0.0, 6.0], "width": 0.9, "between": ["bedroom", "outside"]}


def far_annex(data) -> None:
    data["rooms"]["annex"] = {"rect": [57.0, 0.0, 60.0, 3.0]}
    data["doors"]["annex_door"] = {"at": [58.5, 0.0], "width": 0.9,
                                   "between": ["annex", "outside"]}


def closet_in_the_living_room(data) -> None:
    data["rooms"]["closet"] = {"rect": [4.0, 4.5, 5.0, 5.5]}


@pytest.mark.parametrize(("mutate", "field", "words"), [
    (closet_in_the_living_room, "rooms.closet.rect",
     "[4.0, 4.5, 5.0, 5.5] lies inside room 'living_room'"),
    (lambda d: d["rooms"].update(pantry={"rect": [6.0, 3.0, 8.0, 5.0]}), "rooms.pantry.rect",
     "[6.0, 3.0, 8.0, 5.0] overlaps room 'kitchen'"),
    (no_bedroom_doors, "rooms.bedroom", "has no door; add one to 'doors' (between: "
                                        "[bedroom, <a neighbouring room or outside>]); the "
                                        "person starts in it ('bed_side')"),
    (only_a_door_to_the_garden, "person.start", "the person starts in 'bedroom' ('bed_side'), "
                                                "but no door path leads there from 'living_room'"),
    (far_annex, "rooms.annex.rect", "shares no wall with any other room; the nearest, "
                                    "'kitchen', is 50 m away"),
    (lambda d: d["spots"]["sofa_seat"].update(at=[5.0, 7.5]), "person.start",
     "(5.0, 7.5) is inside the furniture 'sofa' (a sofa)"),
    (lambda d: d["charging_station"].update(at=[5.0, 1.6]), "charging_station.at",
     "is inside the furniture 'kitchen_table' (a table)"),
    (lambda d: d["robot"].update(start=[1.0, 6.9, 0.0]), "robot.start",
     "is inside the furniture 'bed'"),
    (lambda d: d["furniture"]["bed"].update(center=[1.0, 5.2]), "doors.hall_bedroom.leaf",
     "the hinged leaf, open, runs into the furniture 'bed'"),
    (lambda d: d["doors"]["kitchen_living"].update(at=[3.6, 3.5]),
     "doors.kitchen_living.leaf", "the sliding leaf, open, leaves the room 'living_room'"),
    (lambda d: d["doors"]["kitchen_living"].update(leaf="revolving"),
     "doors.kitchen_living.leaf", "expected one of hinged, sliding, true or false"),
    (lambda d: d["furniture"]["sofa"].update(size=[90, 0.8, 0.45]), "furniture.sofa.size",
     "90 m x 0.8 m at (5.0, 7.5) does not fit in its room 'living_room' (4 m x 4.5 m)"),
])
def test_a_layout_a_person_would_get_wrong_is_refused(tmp_path, mutate, field, words):
    path = broken(tmp_path, mutate)
    with pytest.raises(LayoutError) as caught:
        load_layout(path)
    assert caught.value.field == field
    assert str(caught.value).startswith(f"{path}: field '{field}': ")
    assert words in str(caught.value)


@pytest.mark.parametrize("name", ["default", "apartment"])
def test_the_shipped_homes_pass(name):
    layout = load_layout(name)
    assert layout.rooms


def test_a_door_to_the_garden_is_fine_if_an_inner_door_remains(tmp_path):
    def garden(data) -> None:
        del data["doors"]["hall_bedroom"]
        data["doors"]["garden"] = {"at": [0.0, 6.0], "width": 0.9,
                                   "between": ["bedroom", "outside"]}
        data["person"]["start"] = "bed_side"
    assert "bedroom" in load_layout(broken(tmp_path, garden)).rooms
