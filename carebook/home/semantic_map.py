"""The hierarchical semantic map (seed 001 §3.1).

"The root of the hierarchy in the semantic model is the house which comprises a series
of rooms.  For each room, there is a descriptive list of the contained large scale
objects" — each with a label, its pose in the global map, a supporting surface given as
points ``p = {p_1 .. p_n}``, affordances, a list of robot parking poses ``r = (x_r,
y_r, θ_r)``, and the small objects (pill box, cup) affiliated with it and the type of
the relation.  "In situations where the robot fetches the pill box from high shelf to
the table, the corresponding large object parent ID of the small object pill box is
updated respectively in the XML model."

:class:`SemanticMap` is built from a layout (the "installation phase"), answers the
queries the tasks need (:meth:`~SemanticMap.where_is`, :meth:`~SemanticMap.parking_poses`
...), follows moved objects (:meth:`~SemanticMap.move_small_object`) and round-trips
through XML (:meth:`~SemanticMap.to_xml`, :meth:`~SemanticMap.from_xml`).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from carebook.atomic import write_text
from carebook.home.errors import HomeError
from carebook.home.grid import occupancy_grid
from carebook.home.layout import Layout
from carebook.home.robot_geometry import robot_geometry

PARKING_STANDOFF = 0.4  # [m] from the object's edge to the robot's centre
#: [m] free space kept around the robot's footprint (its URDF base radius) at a parking pose
PARKING_CLEARANCE = 0.03


@dataclass(frozen=True)
class ParkingPose:
    """Where the robot stands to observe or interact with a large object."""

    x: float  # [m]
    y: float  # [m]
    theta: float  # [rad] heading, facing the object

    def __str__(self) -> str:
        return f"({self.x:.2f} m, {self.y:.2f} m) facing {round(math.degrees(self.theta))}°"


@dataclass
class SmallObject:
    """A small object of interest: its model, pose and parent large object."""

    id: str
    label: str
    shape: str
    size: tuple[float, float, float]  # [m]
    color: tuple[float, float, float]
    pose: tuple[float, float, float]  # [m] centre in the map frame
    room: str
    parent: str | None  # large-object id, None when on the floor
    relation: str = "on"


@dataclass
class LargeObject:
    """A large object: label, pose (centre of mass and heading), surface, affordances."""

    id: str
    label: str
    room: str
    pose: tuple[float, float, float, float]  # (x, y, z, theta) [m, rad]
    size: tuple[float, float, float]  # [m]
    affordances: tuple[str, ...]
    supporting_surface: tuple[tuple[float, float, float], ...]  # [m] corner points of the top
    parking: tuple[ParkingPose, ...]

    def contains_xy(self, x: float, y: float, margin: float = 0.02) -> bool:
        c, s = math.cos(-self.pose[3]), math.sin(-self.pose[3])
        dx, dy = x - self.pose[0], y - self.pose[1]
        u, v = c * dx - s * dy, s * dx + c * dy
        return abs(u) <= self.size[0] / 2 + margin and abs(v) <= self.size[1] / 2 + margin


@dataclass(frozen=True)
class Location:
    """Answer to "where is the pill box?"."""

    object: str
    room: str
    parent: str | None
    relation: str
    pose: tuple[float, float, float]

    def __str__(self) -> str:
        where = f"{self.relation} the {self.parent}" if self.parent else "on the floor"
        return f"the {self.object} is {where} in the {self.room}"


@dataclass
class SemanticMap:
    """House → rooms → large objects → small objects, with queries and XML I/O."""

    house: str
    rooms: dict[str, tuple[float, float, float, float]] = field(default_factory=dict)
    large_objects: dict[str, LargeObject] = field(default_factory=dict)
    small_objects: dict[str, SmallObject] = field(default_factory=dict)

    @classmethod
    def from_layout(cls, layout: Layout, footprint_radius: float | None = None) -> SemanticMap:
        """The installation phase: large objects, parking poses and small objects.

        ``footprint_radius`` [m] is the robot's (default: :func:`robot_geometry`'s); a
        parking pose leaves it plus :data:`PARKING_CLEARANCE` free.
        """
        grid = occupancy_grid(layout, 0.05)
        if footprint_radius is None:
            footprint_radius = robot_geometry().footprint_radius
        clear = footprint_radius + PARKING_CLEARANCE
        smap = cls(layout.name, {n: r.rect for n, r in layout.rooms.items()})
        for f in layout.furniture.values():
            top = tuple((x, y, f.height) for x, y in f.footprint())
            smap.large_objects[f.name] = LargeObject(
                f.name, f.label, f.room, (*f.center, f.height / 2, f.yaw), f.size,
                f.affordances, top, tuple(_parking_poses(f, layout, grid, clear)))
        for o in layout.objects.values():
            f = layout.furniture[o.on]
            pose = (f.center[0] + o.offset[0], f.center[1] + o.offset[1],
                    f.height + o.size[2] / 2)
            smap.small_objects[o.name] = SmallObject(o.name, o.label, o.shape, o.size, o.color,
                                                     pose, f.room, o.on)
        return smap

    # -- queries ---------------------------------------------------------------------------
    def where_is(self, name: str) -> Location:
        """Room, parent large object, relation and pose of a small object."""
        obj = self._small(name)
        return Location(obj.id, obj.room, obj.parent, obj.relation, obj.pose)

    def parking_poses(self, large_object: str) -> list[ParkingPose]:
        """The robot's parking poses for a large object (e.g. ``"kitchen_table"``)."""
        return list(self._large(large_object).parking)

    def objects_on(self, large_object: str) -> list[str]:
        """Small objects whose parent is ``large_object``."""
        self._large(large_object)
        return [o.id for o in self.small_objects.values() if o.parent == large_object]

    def large_objects_in(self, room: str) -> list[str]:
        if room not in self.rooms:
            raise KeyError(f"unknown room {room!r}; rooms: {sorted(self.rooms)}")
        return [o.id for o in self.large_objects.values() if o.room == room]

    def with_affordance(self, affordance: str) -> list[str]:
        return [o.id for o in self.large_objects.values() if affordance in o.affordances]

    def with_label(self, label: str) -> list[str]:
        return [o.id for o in self.large_objects.values() if o.label == label]

    def room_at(self, x: float, y: float) -> str:
        for name, (x0, y0, x1, y1) in self.rooms.items():
            if x0 <= x <= x1 and y0 <= y <= y1:
                return name
        return "outside"

    def supporting_object(self, x: float, y: float, z: float | None = None) -> str | None:
        """The large object with a supporting surface under ``(x, y)`` (near height ``z``)."""
        best = None
        for o in self.large_objects.values():
            if "supporting_surface" not in o.affordances or not o.contains_xy(x, y):
                continue
            height = o.size[2]
            if z is not None and not (height - 0.05 <= z <= height + 0.3):
                continue
            if best is None or height > self.large_objects[best].size[2]:
                best = o.id
        return best

    # -- updates -----------------------------------------------------------------------------
    def move_small_object(self, name: str, pose: tuple[float, float, float],
                          parent: str | None, relation: str = "on") -> None:
        """Record a small object's new pose and parent (seed 001 §3.1)."""
        obj = self._small(name)
        if parent is not None:
            self._large(parent)
        obj.pose = tuple(float(v) for v in pose)
        obj.parent = parent
        obj.relation = relation if parent else "on_floor"
        obj.room = self.large_objects[parent].room if parent else self.room_at(*obj.pose[:2])

    def _small(self, name: str) -> SmallObject:
        try:
            return self.small_objects[name]
        except KeyError:
            raise KeyError(f"unknown small object {name!r}; known: "
                           f"{sorted(self.small_objects)}") from None

    def _large(self, name: str) -> LargeObject:
        try:
            return self.large_objects[name]
        except KeyError:
            raise KeyError(f"unknown large object {name!r}; known: "
                           f"{sorted(self.large_objects)}") from None

    # -- XML ---------------------------------------------------------------------------------
    def to_xml(self) -> str:
        """The map as XML: ``<house><room><large_object><small_object/>…``."""
        house = ET.Element("house", name=self.house)
        for room, rect in self.rooms.items():
            r = ET.SubElement(house, "room", id=room, rect=_nums(rect))
            for o in self.large_objects.values():
                if o.room != room:
                    continue
                e = ET.SubElement(r, "large_object", id=o.id, label=o.label, pose=_nums(o.pose),
                                  size=_nums(o.size))
                for a in o.affordances:
                    ET.SubElement(e, "affordance", name=a)
                surface = ET.SubElement(e, "supporting_surface")
                for p in o.supporting_surface:
                    ET.SubElement(surface, "point", xyz=_nums(p))
                for p in o.parking:
                    ET.SubElement(e, "parking_pose", x=repr(p.x), y=repr(p.y), theta=repr(p.theta))
                for s in self.small_objects.values():
                    if s.parent == o.id:
                        _small_xml(e, s)
            for s in self.small_objects.values():
                if s.parent is None and s.room == room:
                    _small_xml(r, s)
        for s in self.small_objects.values():
            if s.parent is None and s.room not in self.rooms:
                _small_xml(house, s)
        ET.indent(house)
        return ET.tostring(house, encoding="unicode") + "\n"

    @classmethod
    def from_xml(cls, text: str) -> SemanticMap:
        house = ET.fromstring(text)
        smap = cls(house.get("name", ""))
        for r in house.findall("room"):
            room = r.get("id")
            smap.rooms[room] = _tuple(r.get("rect"))
            for e in r.findall("large_object"):
                smap.large_objects[e.get("id")] = LargeObject(
                    e.get("id"), e.get("label"), room, _tuple(e.get("pose")),
                    _tuple(e.get("size")), tuple(a.get("name") for a in e.findall("affordance")),
                    tuple(_tuple(p.get("xyz")) for p in e.find("supporting_surface")),
                    tuple(ParkingPose(float(p.get("x")), float(p.get("y")),
                                      float(p.get("theta"))) for p in e.findall("parking_pose")))
                for s in e.findall("small_object"):
                    smap._read_small(s, room, e.get("id"))
            for s in r.findall("small_object"):
                smap._read_small(s, room, None)
        for s in house.findall("small_object"):
            smap._read_small(s, s.get("room", "outside"), None)
        return smap

    def _read_small(self, e: ET.Element, room: str, parent: str | None) -> None:
        self.small_objects[e.get("id")] = SmallObject(
            e.get("id"), e.get("label"), e.get("shape"), _tuple(e.get("size")),
            _tuple(e.get("color")), _tuple(e.get("pose")), room, parent, e.get("relation"))

    def save(self, path: str | Path) -> Path:
        """Write the XML to ``path`` atomically (no half-written or temporary file).

        Raises
        ------
        CarebookError
            If ``path`` cannot be written (a folder, a missing permission).
        """
        return write_text(path, self.to_xml())

    @classmethod
    def load(cls, path: str | Path) -> SemanticMap:
        """Read a map written by :meth:`save`.

        Raises
        ------
        HomeError
            If ``path`` cannot be read or is not a semantic map's XML.
        """
        try:
            return cls.from_xml(Path(path).read_text(encoding="utf-8"))
        except OSError as error:
            raise HomeError(f"{path}: cannot read: {error.strerror or error}") from None
        except (UnicodeDecodeError, ET.ParseError, TypeError, ValueError) as error:
            raise HomeError(f"{path}: not a semantic map's XML ({error})") from None


def _small_xml(parent: ET.Element, s: SmallObject) -> None:
    ET.SubElement(parent, "small_object", id=s.id, label=s.label, relation=s.relation,
                  shape=s.shape, size=_nums(s.size), color=_nums(s.color), pose=_nums(s.pose),
                  room=s.room)


def _nums(values: tuple) -> str:
    return " ".join(repr(float(v)) for v in values)


def _tuple(text: str | None) -> tuple[float, ...]:
    return tuple(float(v) for v in (text or "").split())


def _parking_poses(f: object, layout: Layout, grid: object, clear: float) -> list[ParkingPose]:
    """Poses in front of each side of the footprint, facing it, with ``clear`` [m] of free
    space around."""
    c, s = math.cos(f.yaw), math.sin(f.yaw)
    hx, hy = f.size[0] / 2, f.size[1] / 2
    candidates = []
    for nu, nv, half_side, half_depth in ((1, 0, hy, hx), (-1, 0, hy, hx), (0, 1, hx, hy),
                                          (0, -1, hx, hy)):
        offsets = (-half_side / 2, half_side / 2) if half_side > 0.5 else (0.0,)
        for t in offsets:
            u = nu * (half_depth + PARKING_STANDOFF) + (-nv) * t
            v = nv * (half_depth + PARKING_STANDOFF) + nu * t
            x, y = f.center[0] + c * u - s * v, f.center[1] + s * u + c * v
            heading = math.atan2(-(s * nu + c * nv), -(c * nu - s * nv))
            candidates.append(ParkingPose(round(x, 4), round(y, 4), round(heading, 4)))
    out = []
    for p in candidates:
        if layout.room_at(p.x, p.y) != f.room:
            continue
        ring = [(p.x + clear * math.cos(a), p.y + clear * math.sin(a))
                for a in [k * math.pi / 8 for k in range(16)]]
        if not any(grid.occupied(x, y) for x, y in [(p.x, p.y), *ring]):
            out.append(p)
    return out
