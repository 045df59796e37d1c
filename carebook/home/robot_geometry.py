"""The robot's geometry as its description gives it: one source of truth for its size.

RAMCIP's mobile platform is a round differential-drive base (seed 001 §2.2); its planar
footprint is what the cost map inflates obstacles by and what parking-pose selection
keeps clear (§4.1.1).  That radius is read here, once per URDF, from the collision
geometry of ``base_link`` in ``assets/robots/<urdf>`` — so editing the robot file
resizes the robot everywhere.  Margins added on top of it belong to whoever needs them
(``CostmapOptions.safety_margin``, ``ParkingOptions.clearance``,
:data:`carebook.home.semantic_map.PARKING_CLEARANCE`).

The URDF is parsed with :mod:`xml.etree.ElementTree`, so :func:`robot_geometry` needs no
pybullet client: ``carebook.home.robot_geometry().footprint_radius``.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cache

from carebook.home.errors import HomeError
from carebook.resources import asset_path

BASE_LINK = "base_link"


@dataclass(frozen=True)
class RobotGeometry:
    """Planar size of the robot read from its URDF (seed 001 §2.2).

    Attributes
    ----------
    footprint_radius
        Radius [m] of the smallest circle about the base frame's origin that encloses
        the collision geometry of ``base_link`` seen from above.
    urdf
        The file under ``assets/robots`` it was read from.
    """

    footprint_radius: float  # [m]
    urdf: str = "care_robot.urdf"


@cache
def robot_geometry(urdf: str = "care_robot.urdf") -> RobotGeometry:
    """The :class:`RobotGeometry` of ``assets/robots/<urdf>`` (read once, then cached).

    Raises
    ------
    HomeError
        When ``base_link`` has no cylinder or box collision geometry.
    """
    path = asset_path("robots", urdf)
    root = ET.parse(path).getroot()
    radius = 0.0
    for link in root.iter("link"):
        if link.get("name") != BASE_LINK:
            continue
        for collision in link.iter("collision"):
            radius = max(radius, _planar_radius(collision))
    if radius <= 0.0:
        raise HomeError(f"{path}: link {BASE_LINK!r} has no cylinder or box collision geometry")
    return RobotGeometry(radius, urdf)


def _planar_radius(collision: ET.Element) -> float:
    """Enclosing radius [m] about the link origin of one ``<collision>`` seen from above
    (upright cylinders and boxes; a box's yaw is ignored, its corners bound it anyway)."""
    origin = collision.find("origin")
    ox, oy = (float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None
                                 else "0 0 0").split()[:2])
    offset = math.hypot(ox, oy)
    cylinder, box = collision.find("geometry/cylinder"), collision.find("geometry/box")
    if cylinder is not None:
        return offset + float(cylinder.get("radius"))
    if box is not None:
        sx, sy = (float(v) for v in box.get("size").split()[:2])
        return offset + math.hypot(sx, sy) / 2
    return 0.0
