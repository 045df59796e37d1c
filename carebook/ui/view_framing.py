"""Framing a 3D view of the home: the camera orbits about the house's centre, the house
fills the frame, and what the cell is about (the robot, its drive) is not behind a wall.

The camera looks at the centre of the house's bounding box from a direction given by
an azimuth and an elevation.  Its distance is the least that keeps every corner of the
box inside the view cone (perspective projection, vertical field of view ``fov`` and the
pane's width/height ``aspect``).  Among a fixed list of directions -- from the
south-west first, as a floor plan is usually drawn -- it takes the first whose lines of
sight to the focus points cross no wall, or else the one that crosses fewest.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from carebook.home.layout import Layout, WallSegment

#: azimuths [deg] of the camera seen from the house's centre, in order of preference
AZIMUTHS = (-135.0, -90.0, -180.0, -45.0, 135.0, 0.0, 90.0, 45.0)
ELEVATIONS = (50.0, 62.0, 75.0)  # [deg] above the floor, lowest (most 3D) first
MARGIN = 1.06  # the house's projected extent leaves this much room in the frame
ASPECT = 4 / 3  # panes are wider than high; a wider one only leaves more room aside


@dataclass(frozen=True)
class CameraPose:
    """Where a view's camera is: it looks at (and orbits about) ``target``."""

    target: np.ndarray  # [m] world frame
    eye: np.ndarray  # [m] world frame
    fov: float  # [deg] vertical field of view
    occluded: int = 0  # lines of sight to the focus points that cross a wall

    @property
    def offset(self) -> np.ndarray:
        return self.eye - self.target


def view_direction(azimuth: float, elevation: float) -> np.ndarray:
    """Unit vector from the target towards the camera."""
    az, el = np.radians(azimuth), np.radians(elevation)
    return np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])


def fit_distance(points: np.ndarray, target: np.ndarray, direction: np.ndarray,
                 fov: float, aspect: float = ASPECT, margin: float = MARGIN) -> float:
    """The least camera distance from ``target`` along ``direction`` at which every point
    projects inside the frame (vertical fov ``fov`` [deg], width/height ``aspect``).

    A point ``q`` (relative to the target) at ``along = q·d`` towards the camera and
    ``(x, y)`` across the screen is in view when ``margin·|x| <= (D - along)·tan(h)`` and
    ``margin·|y| <= (D - along)·tan(v)``; D is the largest such bound.
    """
    d = direction / np.linalg.norm(direction)
    right = np.cross([0.0, 0.0, 1.0], d)
    right = right / np.linalg.norm(right) if np.linalg.norm(right) > 1e-9 else np.array(
        [1.0, 0.0, 0.0])
    up = np.cross(d, right)
    tan_v = np.tan(np.radians(fov) / 2)
    tan_h = tan_v * aspect
    q = np.asarray(points, dtype=float) - target
    along = q @ d
    need = np.maximum(margin * np.abs(q @ right) / tan_h, margin * np.abs(q @ up) / tan_v)
    return float(np.max(along + need))


def sight_blocked(eye: np.ndarray, point: np.ndarray, walls: Sequence[WallSegment]) -> bool:
    """Whether the line of sight from ``eye`` to ``point`` passes through a wall.

    Only the part of the line lower than the walls can meet one: from where it comes
    down to the wall height to the point, in the floor plan, tested against each wall's
    centre line.
    """
    height = max(w.height for w in walls)
    if point[2] >= height:
        return False
    s = (eye[2] - height) / (eye[2] - point[2]) if eye[2] > height else 0.0
    a = eye[:2] + s * (point[:2] - eye[:2])
    b = point[:2]
    return any(_crosses(a, b, np.array(w.start), np.array(w.end)) for w in walls)


def _crosses(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> bool:
    """Whether the segments ab and cd cross (touching at an end counts)."""
    def side(p, q, r):
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    d1, d2 = side(c, d, a), side(c, d, b)
    d3, d4 = side(a, b, c), side(a, b, d)
    return d1 * d2 <= 0 and d3 * d4 <= 0 and not (d1 == d2 == 0)


def frame_house(layout: Layout, focus: Sequence[Sequence[float]] = (), *, fov: float,
                aspect: float = ASPECT) -> CameraPose:
    """The overview camera: about the house's centre, the whole house in the frame, the
    ``focus`` points (world ``(x, y, z)`` [m]) in sight where any direction allows it."""
    corners, target = _house_box(layout)
    return _clearest(layout, corners, target, focus, fov, aspect)


def frame_close(layout: Layout, focus: Sequence[Sequence[float]], *, fov: float,
                aspect: float = ASPECT, room: float = 0.6) -> CameraPose:
    """A close-up camera: about the centre of the ``focus`` points (the hand and the pill
    box, say), near enough that they and ``room`` [m] round them fill the frame, from
    the first direction in which no wall hides them."""
    points = np.array(focus, dtype=float).reshape(-1, 3)
    low, high = points.min(axis=0) - room, points.max(axis=0) + room
    corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                        for z in (max(low[2], 0.0), high[2])])
    return _clearest(layout, corners, points.mean(axis=0), points, fov, aspect)


def _clearest(layout: Layout, corners: np.ndarray, target: np.ndarray,
              focus: Sequence[Sequence[float]], fov: float, aspect: float) -> CameraPose:
    """Looking at ``target`` with ``corners`` just in frame: the first direction of
    :data:`ELEVATIONS` x :data:`AZIMUTHS` whose sight lines to ``focus`` cross no wall,
    else the one crossing fewest."""
    walls = layout.wall_segments()
    points = [np.asarray(p, dtype=float) for p in focus]
    best = None
    for elevation in ELEVATIONS:
        for azimuth in AZIMUTHS:
            d = view_direction(azimuth, elevation)
            eye = target + d * fit_distance(corners, target, d, fov, aspect)
            blocked = sum(sight_blocked(eye, p, walls) for p in points)
            if best is None or blocked < best.occluded:
                best = CameraPose(target, eye, fov, blocked)
            if blocked == 0:
                return best
    return best


def frame_from_above(layout: Layout, *, fov: float, aspect: float = ASPECT) -> CameraPose:
    """Straight down on the house's centre, world +y up the screen, the house in frame."""
    corners, target = _house_box(layout)
    target = np.array([target[0], target[1], 0.0])
    d = np.array([0.0, -1e-3, 1.0]) / np.linalg.norm([0.0, -1e-3, 1.0])
    return CameraPose(target, target + d * fit_distance(corners, target, d, fov, aspect), fov)


def _house_box(layout: Layout) -> tuple[np.ndarray, np.ndarray]:
    """The 8 corners of the house's bounding box (walls included) and its centre."""
    x0, y0, x1, y1 = layout.bounds(margin=layout.walls.thickness)
    h = layout.walls.height
    corners = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (0.0, h)])
    return corners, np.array([(x0 + x1) / 2, (y0 + y1) / 2, h / 2])
