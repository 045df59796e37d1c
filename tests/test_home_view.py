"""meshcat views: the static HTML export mirrors the bodies, animates an episode, and the
``carebook home`` command writes it."""

from __future__ import annotations

import base64
import re
import warnings
from pathlib import Path

import numpy as np
import pytest
import umsgpack

from carebook.cli import main
from carebook.home import Home
from carebook.home.bullet import pb
from carebook.ui.meshcat_view import EpisodeRecorder, HomeView
from carebook.ui.timeline import plot_sensor_timeline, sensor_intervals


def _commands(html: str) -> list[dict]:
    blobs = re.findall(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", html)
    return [umsgpack.unpackb(base64.b64decode(b)) for b in blobs]


@pytest.fixture
def home():
    with Home("default", seed=3, start="21:59:30", script="opens_door_2200") as h:
        yield h


def test_static_html_is_self_contained_and_has_every_body(home: Home) -> None:
    view = HomeView(home)
    html = view.static_html()
    assert html.startswith("<!DOCTYPE html>") and "MeshCat.Viewer" in html
    assert "http://" not in html.split("<script>")[0] and "src=" not in html.split("</head>")[0]
    objects = {c["path"].split("/")[3] for c in _commands(html) if c["type"] == "set_object"}
    assert {"robot", "person", "pill_box", "cup", "kitchen_table", "door-front"} <= objects
    assert sum(o.startswith("wall-") for o in objects) == len(home.layout.wall_segments())


def test_view_follows_the_robot(home: Home) -> None:
    view = HomeView(home)
    home.robot.set_base_pose(2.0, 1.0, 0.0)
    view.update()
    transforms = [c for c in _commands(view.static_html())
                  if c["type"] == "set_transform" and c["path"] == "/meshcat/home/robot/-1"]
    matrix = np.array(transforms[-1]["matrix"]).reshape(4, 4).T
    assert matrix[:2, 3] == pytest.approx((2.0, 1.0), abs=0.05)


def test_episode_is_recorded_as_an_animation(home: Home) -> None:
    view = HomeView(home)
    recorder = EpisodeRecorder(view, every=1.0)
    home.robot.drive(0.2, 0.0)
    home.advance(20)
    recorder.finish(play=False)
    assert len(recorder.frames) >= 20
    animations = [c for c in _commands(view.static_html()) if c["type"] == "set_animation"]
    assert len(animations) == 1
    paths = {a["path"] for a in animations[0]["animations"]}
    assert "/meshcat/home/person/-1" in paths and "/meshcat/home/robot/-1" in paths
    assert not any("/wall-" in p for p in paths)  # static bodies are not animated


def _latest(commands: list[dict], kind: str, path: str) -> dict:
    return [c for c in commands if c["type"] == kind and c["path"] == path][-1]


@pytest.mark.parametrize("preset", ["top", "overview", "robot_eye"])
def test_camera_presets(home: Home, preset: str) -> None:
    view = HomeView(home)
    view.set_camera("robot_eye")
    view.set_camera(preset)  # the latest preset wins
    commands = _commands(view.static_html())
    camera = "/Cameras/default/rotated/<object>"
    props = {c["property"]: c["value"] for c in commands
             if c["type"] == "set_property" and c["path"] == camera}
    assert set(props) == {"fov", "position"}
    # meshcat orbits about the viewer's origin: the scene is shifted to put the target there
    shift = np.array(_latest(commands, "set_transform", "/meshcat")["matrix"]).reshape(4, 4).T
    grid = np.array(_latest(commands, "set_transform", "/Grid")["matrix"]).reshape(4, 4).T
    assert grid == pytest.approx(shift)
    target = -shift[:3, 3]
    x, up, z = props["position"]  # y-up camera frame: world (x, y, z) -> (x, z, -y)
    x0, y0, x1, y1 = home.layout.bounds()
    if preset == "top":
        assert target[:2] == pytest.approx(((x0 + x1) / 2, (y0 + y1) / 2))
        assert up > 5.0 and abs(x) < 0.01 * up and abs(z) < 0.01 * up  # straight down
    elif preset == "overview":
        assert target[:2] == pytest.approx(((x0 + x1) / 2, (y0 + y1) / 2))
        assert up > 3.0 and x < 0 and z > 0  # from above the south-west
    else:
        eye = target + np.array([x, -z, up])
        pos, _ = home.robot.link_pose("rgbd_camera_link")
        assert np.linalg.norm(eye - pos) < 0.05
        assert props["fov"] == pytest.approx(home.robot.options.camera_fov)
    with pytest.raises(ValueError, match="unknown camera preset"):
        view.set_camera("ceiling")


def test_shapes_sit_where_pybullet_has_them(home: Home) -> None:
    """Visuals are placed from the link frame: the head box is where its collision is."""
    view = HomeView(home)
    robot, head = home.bodies["robot"], home.robot.links["head"]
    commands = _commands(view.static_html())
    link = np.array(_latest(commands, "set_transform", f"/meshcat/home/robot/{head}")
                    ["matrix"]).reshape(4, 4).T
    local = np.array(_latest(commands, "set_transform", f"/meshcat/home/robot/{head}/shape1")
                     ["matrix"]).reshape(4, 4).T
    box = (link @ local)[:3, 3]
    lo, hi = pb.getAABB(robot, head, physicsClientId=home.client)
    assert box == pytest.approx((np.array(lo) + np.array(hi)) / 2, abs=1e-3)


def test_cli_writes_the_html(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    out = tmp_path / "out" / "home.html"
    xml = tmp_path / "map.xml"
    assert main(["home", "--layout", "apartment", "--html", str(out), "--map-xml",
                 str(xml)]) == 0
    assert out.is_file() and "MeshCat.Viewer" in out.read_text()
    assert xml.read_text().startswith("<house")
    assert "pill_box is on the wall_shelf" in capsys.readouterr().out


def test_cli_reports_a_bad_layout(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("rooms: {hall: {rect: [0, 0]}}\n")
    assert main(["home", "--layout", str(bad), "--html", str(tmp_path / "x.html")]) == 2
    assert "rooms.hall.rect" in capsys.readouterr().err
    assert not (tmp_path / "x.html").exists()


@pytest.mark.parametrize(("option", "message"), [
    (["--script", "nonsense"], "unknown scenario 'nonsense'"),
    (["--start", "7pm"], "expected a time of day HH:MM"),
])
def test_cli_reports_a_bad_scenario_or_time(option: list[str], message: str,
                                            capsys: pytest.CaptureFixture) -> None:
    assert main(["home", *option]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_timeline_plots_sensor_periods(home: Home) -> None:
    t0 = home.clock.now
    home.advance(120)
    spans = sensor_intervals(home.hub.events, home.clock.now)
    assert spans["front_door_contact"][0][0] > t0
    ax = plot_sensor_timeline(home.hub.events, t0, home.clock.now,
                              person_log=home.person.log)
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert "front_door_contact" in labels and "motion_hall" in labels


def test_show_embeds_the_page_without_a_warning(home: Home) -> None:
    view = HomeView(home)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        shown = view.show(height=300)
    assert [str(w.message) for w in caught] == []
    html = shown._repr_html_()
    assert "<iframe srcdoc=" in html and "height:300px" in html
    assert "MeshCat.Viewer" in html and '"' not in html.split('srcdoc="')[1].split('" style')[0]
