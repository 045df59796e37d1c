"""3D views open framed on the scene (issue 16, item 1): about the house's centre, the
whole house in the picture, the robot not behind a wall, and labels on rooms, the pill
box, the sensors and the charging station."""

from __future__ import annotations

import base64
import re

import numpy as np
import pytest
import umsgpack

from carebook.home import Home, load_layout
from carebook.home.visuals import landmarks
from carebook.ui.meshcat_view import VIEWER_FOV, EpisodeRecorder, HomeView
from carebook.ui.view_framing import (
    ASPECT,
    MARGIN,
    fit_distance,
    frame_close,
    frame_house,
    sight_blocked,
    view_direction,
)


def _commands(html: str) -> list[dict]:
    blobs = re.findall(r"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)", html)
    return [umsgpack.unpackb(base64.b64decode(b)) for b in blobs]


def project(point, eye, target, fov=VIEWER_FOV, aspect=ASPECT) -> tuple[float, float]:
    """A pinhole camera at ``eye`` looking at ``target`` (world z up the screen): the
    point's place in the picture, -1..1 across and up (outside that: off the picture)."""
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, [0, 0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    q = np.asarray(point) - eye
    depth = q @ forward
    tan_v = np.tan(np.radians(fov) / 2)
    return (q @ right) / depth / (tan_v * aspect), (q @ up) / depth / tan_v


def blocked_by_sampling(eye, point, layout) -> bool:
    """Brute force: does any of 4000 points on the line of sight lie inside a wall box?"""
    s = np.linspace(0.0, 0.98, 4000)[:, None]  # stop short of the point itself
    line = eye + s * (np.asarray(point) - eye)
    for wall in layout.wall_segments():
        (x0, y0), (x1, y1) = wall.start, wall.end
        half = wall.thickness / 2
        inside = ((line[:, 0] >= min(x0, x1) - half) & (line[:, 0] <= max(x0, x1) + half)
                  & (line[:, 1] >= min(y0, y1) - half) & (line[:, 1] <= max(y0, y1) + half)
                  & (line[:, 2] <= wall.height))
        if inside.any():
            return True
    return False


def house_corners(layout):
    x0, y0, x1, y1 = layout.bounds(margin=layout.walls.thickness)
    return [(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (0.0, layout.walls.height)]


@pytest.mark.parametrize(("azimuth", "elevation"), [(-135, 50), (90, 62), (0, 75), (-90, 89)])
def test_fit_distance_puts_the_house_just_inside_the_picture(azimuth, elevation):
    layout = load_layout("default")
    corners = np.array(house_corners(layout))
    target = corners.mean(axis=0)
    d = view_direction(azimuth, elevation)
    eye = target + d * fit_distance(corners, target, d, VIEWER_FOV)
    places = np.array([project(c, eye, target) for c in corners])
    assert np.abs(places).max() == pytest.approx(1 / MARGIN, abs=1e-6)  # tight, not loose


def test_sight_lines_through_walls_are_seen_as_blocked():
    layout = load_layout("default")
    low_south = np.array([3.5, -3.0, 1.0])
    for point in [(3.5, 1.0, 0.5), (5.0, 6.0, 0.6), (1.0, 5.0, 0.6)]:
        assert sight_blocked(low_south, np.array(point), layout.wall_segments())
        assert blocked_by_sampling(low_south, point, layout)
    above = np.array([3.5, 4.0, 30.0])
    assert not sight_blocked(above, np.array([5.0, 6.0, 0.6]), layout.wall_segments())
    assert not blocked_by_sampling(above, (5.0, 6.0, 0.6), layout)


@pytest.mark.parametrize("layout_name", ["default", "apartment"])
def test_the_overview_keeps_the_robot_at_its_dock_in_sight(layout_name):
    layout = load_layout(layout_name)
    x, y, _ = layout.charging_station
    camera = frame_house(layout, [(x, y, 0.6)], fov=VIEWER_FOV)
    assert camera.occluded == 0
    assert not blocked_by_sampling(camera.eye, (x, y, 0.6), layout)
    x0, y0, x1, y1 = layout.bounds(margin=layout.walls.thickness)
    assert camera.target[:2] == pytest.approx(((x0 + x1) / 2, (y0 + y1) / 2))  # orbit centre
    places = np.array([project(c, camera.eye, camera.target) for c in house_corners(layout)])
    assert np.abs(places).max() <= 1.0 and np.abs(places).max() > 0.9  # whole, and big


@pytest.fixture
def home():
    with Home("default", seed=7, start="21:58", script="opens_door_2200") as h:
        yield h


def test_a_new_view_opens_framed_on_the_house_and_the_robot(home):
    view = HomeView(home)  # no set_camera: the view a cell shows first
    assert view.preset == "overview" and view.camera.occluded == 0
    x, y, _ = home.robot.base_pose()
    assert not blocked_by_sampling(view.camera.eye, (x, y, 0.6), home.layout)
    commands = _commands(view.static_html())
    camera = [c for c in commands if c["type"] == "set_property"
              and c["path"] == "/Cameras/default/rotated/<object>"]
    assert {c["property"] for c in camera} == {"fov", "position"}


def test_labels_name_rooms_pill_box_sensors_and_charging_station(home):
    view = HomeView(home)
    commands = _commands(view.static_html())
    labels = {c["path"].split("/")[3]: c for c in commands
              if c["type"] == "set_object" and c["path"].startswith("/meshcat/labels/")}
    expected = {f"room-{r}" for r in home.layout.rooms} | {"object-pill_box",
                                                           "station-charging_station"}
    expected |= {f"sensor-{s.id}" for s in home.layout.sensors}
    assert expected <= set(labels)
    texts = {mark.text for mark in landmarks(home)}
    assert {"kitchen", "pill box", "motion sensor", "contact sensor",
            "charging station"} <= texts
    # each plate lies parallel to the picture: its normal (local y) is the view direction
    toward = view.camera.offset / np.linalg.norm(view.camera.offset)
    for path in labels:
        pose = np.array([c for c in commands if c["type"] == "set_transform"
                         and c["path"] == f"/meshcat/labels/{path}"][-1]["matrix"])
        normal = pose.reshape(4, 4).T[:3, 1]
        assert normal == pytest.approx(-toward, abs=1e-9)


def test_a_recorded_drive_is_framed_whole(home):
    view = HomeView(home)
    recorder = EpisodeRecorder(view, every=1.0)
    home.robot.set_base_pose(3.0, 1.5, 0.0)  # the robot goes to the kitchen and back
    home.robot.drive(0.3, 0.0)
    home.advance(10)
    recorder.finish(play=False)
    path = recorder.robot_path()
    assert len(path) >= 10 and path[-1][0] > path[1][0] + 2.0
    eye, target = view.camera.eye, view.camera.target
    assert view.camera.occluded == sum(blocked_by_sampling(eye, p, home.layout) for p in path)
    assert view.camera.occluded <= len(path) // 4
    assert all(np.abs(project(p, eye, target)).max() < 1.0 for p in path)


def test_a_closeup_shows_the_hand_near_and_unhidden(home):
    view = HomeView(home, camera="closeup")
    hand = home.robot.link_pose("grasp_frame")[0]
    camera = view.camera
    assert view.preset == "closeup" and camera.occluded == 0
    assert camera.target == pytest.approx(hand)
    assert np.linalg.norm(camera.offset) < 3.5  # near: the overview stands ~10 m off
    assert not blocked_by_sampling(camera.eye, hand, home.layout)
    overview = frame_house(home.layout, [hand], fov=VIEWER_FOV)
    assert np.linalg.norm(camera.offset) < 0.5 * np.linalg.norm(overview.offset)


def test_a_closeup_behind_a_wall_turns_round_to_see_it():
    layout = load_layout("default")
    corner = np.array((0.5, 0.5, 0.6))  # in the house's south-west corner
    first = view_direction(-135.0, 50.0)  # the direction tried first: through the walls
    assert sight_blocked(corner + 1.5 * first, corner, layout.wall_segments())
    camera = frame_close(layout, [corner], fov=VIEWER_FOV)
    box = tuple(corner)
    assert camera.occluded == 0
    assert not blocked_by_sampling(camera.eye, box, layout)
    places = np.array([project(np.array(box) + d, camera.eye, camera.target)
                       for d in [(0.6, 0.6, 0.0), (-0.6, -0.6, 0.0)]])
    assert np.abs(places).max() <= 1.0  # the room round the focus is in the frame
