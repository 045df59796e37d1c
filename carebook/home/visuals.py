"""What a 3D view needs from the home: every body's visual shapes and link frames.

The viewer (:mod:`carebook.ui.meshcat_view`) never talks to pybullet: it asks this
module for plain data (DESIGN, "Rules of the house": pybullet stays in ``carebook.home``).
Shapes are given relative to their link's URDF frame, and :func:`link_frame` gives that
frame in the world -- not the inertial (centre-of-mass) frame pybullet reports for bases
and links; the two differ wherever a URDF ``<inertial>`` has an origin.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from carebook.home.bullet import pb

if TYPE_CHECKING:
    from carebook.home.world import Home

#: pybullet's geometry codes -> the shape names a viewer draws
GEOMETRY = {pb.GEOM_BOX: "box", pb.GEOM_SPHERE: "sphere", pb.GEOM_CYLINDER: "cylinder",
            pb.GEOM_CAPSULE: "capsule", pb.GEOM_MESH: "mesh", pb.GEOM_PLANE: "plane"}

Frame = tuple[tuple[float, float, float], tuple[float, float, float, float]]


@dataclass(frozen=True)
class VisualShape:
    """One visual shape of one link of a body.

    ``size`` is the box's full extents [m], ``(radius,)`` of a sphere, or
    ``(length, radius)`` [m] of a cylinder or capsule (whose axis is the local z).
    """

    link: int  # -1 for the base
    geometry: str  # "box" | "sphere" | "cylinder" | "capsule" | "mesh" | "plane"
    size: tuple[float, ...]
    position: tuple[float, float, float]  # in the link frame [m]
    orientation: tuple[float, float, float, float]  # quaternion (x, y, z, w)
    rgba: tuple[float, float, float, float]


def visual_shapes(home: Home, body: str) -> list[VisualShape]:
    """The visual shapes of the body ``body`` (a name in ``home.bodies``), in link order."""
    shapes = pb.getVisualShapeData(home.bodies[body], physicsClientId=home.client)
    return [VisualShape(link=s[1], geometry=GEOMETRY.get(s[2], "mesh"), size=_size(s[2], s[3]),
                        position=tuple(s[5]), orientation=tuple(s[6]), rgba=tuple(s[7]))
            for s in shapes]


def _size(geometry: int, dims: tuple) -> tuple[float, ...]:
    """pybullet's ``dimensions`` field as :attr:`VisualShape.size` has it."""
    if geometry == pb.GEOM_SPHERE:
        return (float(dims[0]),)
    if geometry in (pb.GEOM_CYLINDER, pb.GEOM_CAPSULE):
        return float(dims[0]), float(dims[1])
    return tuple(float(v) for v in dims)


def link_frame(home: Home, body: str, link: int) -> Frame:
    """World pose ``(position, quaternion xyzw)`` of a link's URDF frame (-1: the base)."""
    c, body_id = home.client, home.bodies[body]
    if body_id == home.robot.body:
        home.robot.settle()  # its kinematic joints where they are meant to be
    if link >= 0:
        state = pb.getLinkState(body_id, link, computeForwardKinematics=True,
                                physicsClientId=c)
        return tuple(state[4]), tuple(state[5])
    com_pos, com_orn = pb.getBasePositionAndOrientation(body_id, physicsClientId=c)
    inertial_pos, inertial_orn = pb.getDynamicsInfo(body_id, -1, physicsClientId=c)[3:5]
    pos, orn = pb.multiplyTransforms(com_pos, com_orn,
                                     *pb.invertTransform(inertial_pos, inertial_orn))
    return tuple(pos), tuple(orn)


@dataclass(frozen=True)
class Landmark:
    """A thing a 3D view labels: a room, a small object, a sensor, the charging station."""

    kind: str  # "room" | "object" | "sensor" | "station"
    name: str  # the layout's id, e.g. "kitchen", "pill_box", "motion_hall"
    text: str  # what the label reads, e.g. "kitchen", "pill box", "motion sensor"
    position: tuple[float, float, float]  # where the label's centre goes [m]


def landmarks(home: Home) -> list[Landmark]:
    """What a 3D view of ``home`` labels, with where each label goes.

    Rooms are named above their centre, over the walls; small objects (the pill box,
    the cup) just above where they are now; a room's motion sensor sits in the room's
    north-west corner under the ceiling, a spot sensor over its spot, a door contact
    over its door; the charging station over its dock.
    """
    layout = home.layout
    height = layout.walls.height
    found = [Landmark("room", room.name, room.name.replace("_", " "),
                      (*room.center, height + 0.3)) for room in layout.rooms.values()]
    for name, spec in layout.objects.items():
        x, y, z = (float(v) for v in home.object_position(name))
        found.append(Landmark("object", name, spec.label, (x, y, z + 0.25)))
    for spec in layout.sensors:
        if spec.room is not None:
            x0, _, _, y1 = layout.rooms[spec.room].rect
            where = (x0 + 0.8, y1 - 0.3, height - 0.3)
        elif spec.spot is not None:
            where = (*layout.spots[spec.spot], 1.6)
        else:
            where = (*layout.doors[spec.door].at, 2.2)
        found.append(Landmark("sensor", spec.id, f"{spec.kind} sensor", where))
    x, y, _ = layout.charging_station
    found.append(Landmark("station", "charging_station", "charging station", (x, y, 0.9)))
    return found
