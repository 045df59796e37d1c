"""``carebook home`` and ``carebook demo`` with bad input: one message, exit 2, no files.

Found by a bad-input review: a binary layout, a folder as layout, an unwritable
``--map-xml`` and an unknown ``--layout`` for the demo.
"""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

import carebook
from carebook.cli import main


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def files_under(folder: Path) -> list[Path]:
    return sorted(p for p in folder.rglob("*") if p.is_file())


@pytest.mark.parametrize(("make", "message"), [
    (lambda p: p.write_bytes(bytes(range(256))), "not UTF-8 text"),
    (lambda p: p.mkdir(), "is a folder"),
    (lambda p: None, "no such layout file"),
])
def test_home_refuses_an_unreadable_layout_file(capsys, tmp_path, make, message):
    layout = tmp_path / "bin.yaml"
    make(layout)
    code, _, err = run(capsys, "home", "--layout", layout, "--map-xml", tmp_path / "m.xml")
    assert code == 2
    assert message in err and str(layout) in err and "Traceback" not in err
    assert not (tmp_path / "m.xml").exists()


def test_home_names_the_field_of_a_layout_value_out_of_the_house(capsys, tmp_path):
    data = yaml.safe_load(carebook.asset_path("homes", "default.yaml").read_text())
    data["rooms"]["living_room"]["rect"] = [3, 3.5, 7, 800000]  # once a 19 GiB grid
    layout = tmp_path / "huge.yaml"
    layout.write_text(yaml.safe_dump(data))
    code, _, err = run(capsys, "home", "--layout", layout)
    assert code == 2 and "rooms.living_room.rect" in err and str(layout) in err


def test_home_map_xml_to_an_unwritable_place_is_one_message(capsys, tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    code, _, err = run(capsys, "home", "--map-xml", blocker / "m.xml")
    assert code == 2 and "cannot write" in err and "Traceback" not in err
    assert files_under(tmp_path) == [blocker]  # no stray temporary file


def test_home_map_xml_is_written_whole(capsys, tmp_path):
    code, out, _ = run(capsys, "home", "--map-xml", tmp_path / "m.xml")
    assert code == 0 and f"wrote {tmp_path / 'm.xml'}" in out
    assert files_under(tmp_path) == [tmp_path / "m.xml"]
    assert (tmp_path / "m.xml").read_text().startswith("<house")


def test_demo_checks_the_layout_before_writing_anything(capsys, tmp_path):
    code, _, err = run(capsys, "demo", "--out", tmp_path / "d3", "--layout", "nope")
    assert code == 2 and "nope" in err and "shipped layouts" in err
    assert "Traceback" not in err
    assert not (tmp_path / "d3").exists()
