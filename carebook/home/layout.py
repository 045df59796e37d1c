"""Home layouts: the house as data (DESIGN, "homes are data, not code").

A layout file (``assets/homes/*.yaml``) lists rooms as axis-aligned rectangles, doors
on the boundaries between rooms, furniture (the *large objects* of seed 001 §3.1: a
label, a pose, a supporting surface, affordances), small objects (pill box, cup) placed
on furniture, named spots where the person stands or sits, the robot's charging
station, the smart-home sensors of seed 000 ("Smart Home and IoT Devices": a motion
sensor per room, a multipurpose contact sensor on the front door, a motion sensor at
the medication spot) and the medication schedule.

Walls are not drawn by hand: they are the union of the room outlines, with a gap cut
for every door (:func:`wall_segments`).  Anything malformed raises
:class:`LayoutError` naming the file and the field.

This module holds the layout's classes and reads the file; :mod:`.layout_schema` turns
the YAML into a :class:`Layout` field by field, and :mod:`.layout_checks` checks that
the parsed house is one a robot could live in (sizes, doors, things in their rooms).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from carebook.home.errors import HomeError
from carebook.resources import asset_path

OUTSIDE = "outside"  #: the pseudo-room beyond an exterior door
#: [m] the longest side of a room and of the whole house.  A home, not a city: the 5 cm
#: occupancy grid of a house 100 m a side has 4 million cells; 800 km needs 19 GiB.
MAX_SIDE = 100.0
#: [m] how far from the origin any coordinate of a layout may be (floats keep mm there)
MAX_COORDINATE = 1000.0
MAX_LAYOUT_BYTES = 1_000_000  #: a layout is a few kB of text; a larger file is a mistake


class LayoutError(HomeError):
    """A home layout file is malformed; names the file and the field."""

    def __init__(self, file: str | Path, field: str, message: str) -> None:
        self.file = str(file)
        self.field = field
        super().__init__(f"{file}: field '{field}': {message}")


@dataclass(frozen=True)
class Room:
    """A rectangular room ``rect = (xmin, ymin, xmax, ymax)`` [m]."""

    name: str
    rect: tuple[float, float, float, float]

    @property
    def center(self) -> tuple[float, float]:
        x0, y0, x1, y1 = self.rect
        return ((x0 + x1) / 2, (y0 + y1) / 2)

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """True if ``(x, y)`` lies inside the room, shrunk by ``margin`` [m]."""
        x0, y0, x1, y1 = self.rect
        return x0 + margin <= x <= x1 - margin and y0 + margin <= y <= y1 - margin


@dataclass(frozen=True)
class Door:
    """A gap of ``width`` [m] centred at ``at`` on the wall between two rooms.

    ``leaf`` doors have a door panel (``kind``: ``hinged`` or ``sliding``, see
    :mod:`carebook.home.doors`) that opens and closes, and a contact sensor may watch
    them; the others are open doorways.  ``starts_open`` is the leaf's state when the
    home is built; ``closed_at_night`` doors are shut by the person going to bed.
    """

    name: str
    at: tuple[float, float]
    width: float
    between: tuple[str, str]
    leaf: bool
    axis: str  #: "x" if the wall runs along x (door normal along y), else "y"
    kind: str = "hinged"  #: how the leaf opens: "hinged" or "sliding"
    starts_open: bool = False
    closed_at_night: bool = False

    @property
    def exterior(self) -> bool:
        return OUTSIDE in self.between

    @property
    def normal(self) -> tuple[float, float]:
        return (0.0, 1.0) if self.axis == "x" else (1.0, 0.0)


@dataclass(frozen=True)
class Furniture:
    """A large object (seed 001 §3.1): a box ``size = (sx, sy, height)`` [m] at ``center``."""

    name: str
    label: str
    room: str
    center: tuple[float, float]
    size: tuple[float, float, float]
    yaw: float  # [rad]
    affordances: tuple[str, ...]
    color: tuple[float, float, float]

    @property
    def height(self) -> float:
        """Height of the top (supporting) surface above the floor [m]."""
        return self.size[2]

    def footprint(self) -> list[tuple[float, float]]:
        """Corners of the footprint in the world frame, counter-clockwise [m]."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hx, hy = self.size[0] / 2, self.size[1] / 2
        corners = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
        return [(self.center[0] + c * u - s * v, self.center[1] + s * u + c * v)
                for u, v in corners]


@dataclass(frozen=True)
class SmallObjectSpec:
    """A small object (pill box, cup) resting on a piece of furniture (``rests_on``)."""

    name: str
    label: str
    shape: str  # "box" or "cylinder"
    size: tuple[float, float, float]  # [m] (diameter, diameter, height) for a cylinder
    on: str
    offset: tuple[float, float]  # [m] from the furniture centre
    mass: float  # [kg]
    color: tuple[float, float, float]


@dataclass(frozen=True)
class SensorSpec:
    """A smart-home sensor: ``motion`` (a ``room`` or a ``spot`` with ``radius``) or
    ``contact`` (a ``door``)."""

    id: str
    kind: str
    room: str | None = None
    spot: str | None = None
    door: str | None = None
    radius: float = 0.8  # [m] for a spot sensor


@dataclass(frozen=True)
class WallSpec:
    """Height and thickness of every wall of a layout."""

    height: float = 2.5  # [m]
    thickness: float = 0.1  # [m]


@dataclass(frozen=True)
class WallSegment:
    """One straight wall piece from ``start`` to ``end`` (axis-aligned) [m]."""

    start: tuple[float, float]
    end: tuple[float, float]
    thickness: float
    height: float

    @property
    def center(self) -> tuple[float, float]:
        return ((self.start[0] + self.end[0]) / 2, (self.start[1] + self.end[1]) / 2)

    @property
    def half_extents(self) -> tuple[float, float, float]:
        dx, dy = abs(self.end[0] - self.start[0]), abs(self.end[1] - self.start[1])
        t = self.thickness / 2
        return (max(dx / 2, t), max(dy / 2, t), self.height / 2)


@dataclass(frozen=True)
class Layout:
    """A parsed, validated home layout.  See the module docstring for the schema."""

    name: str
    file: str
    description: str
    walls: WallSpec
    rooms: dict[str, Room]
    doors: dict[str, Door]
    furniture: dict[str, Furniture]
    objects: dict[str, SmallObjectSpec]
    spots: dict[str, tuple[float, float]]
    charging_station: tuple[float, float, float]  # (x [m], y [m], yaw [rad])
    robot_start: tuple[float, float, float]
    person_start: str
    sensors: tuple[SensorSpec, ...]
    medication_times: tuple[str, ...] = ()
    night: tuple[str, str] = ("21:00", "07:00")
    extras: dict[str, Any] = field(default_factory=dict)

    def room_at(self, x: float, y: float) -> str:
        """Name of the room containing ``(x, y)``, or :data:`OUTSIDE`."""
        for room in self.rooms.values():
            if room.contains(x, y):
                return room.name
        return OUTSIDE

    def bounds(self, margin: float = 0.0) -> tuple[float, float, float, float]:
        """Bounding box of all rooms ``(xmin, ymin, xmax, ymax)`` grown by ``margin``."""
        rects = [r.rect for r in self.rooms.values()]
        return (min(r[0] for r in rects) - margin, min(r[1] for r in rects) - margin,
                max(r[2] for r in rects) + margin, max(r[3] for r in rects) + margin)

    def wall_segments(self) -> list[WallSegment]:
        """The walls: room outlines merged per line, with door gaps cut out."""
        return wall_segments(self)


def wall_segments(layout: Layout) -> list[WallSegment]:
    """Derive the wall pieces from room rectangles and doors.

    Each room edge lies on a horizontal (``y = c``) or vertical (``x = c``) line; the
    edges on one line are merged into intervals, door gaps are subtracted, and every
    remaining interval becomes one wall box.  Ends that do not meet a door are
    extended by half the thickness so corners close.
    """
    lines: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for room in layout.rooms.values():
        x0, y0, x1, y1 = room.rect
        for key, lo, hi in ((("x", y0), x0, x1), (("x", y1), x0, x1),
                            (("y", x0), y0, y1), (("y", x1), y0, y1)):
            lines.setdefault((key[0], round(key[1], 6)), []).append((lo, hi))
    gaps: dict[tuple[str, float], list[tuple[float, float]]] = {}
    for door in layout.doors.values():
        along = door.at[0] if door.axis == "x" else door.at[1]
        across = door.at[1] if door.axis == "x" else door.at[0]
        gaps.setdefault((door.axis, round(across, 6)), []).append(
            (along - door.width / 2, along + door.width / 2))
    t, h = layout.walls.thickness, layout.walls.height
    segments = []
    for key in sorted(lines):
        axis, c = key
        door_ends = {round(g, 6) for gap in gaps.get(key, []) for g in gap}
        for lo, hi in _subtract(_merge(lines[key]), sorted(gaps.get(key, []))):
            a = lo if round(lo, 6) in door_ends else lo - t / 2
            b = hi if round(hi, 6) in door_ends else hi + t / 2
            start, end = ((a, c), (b, c)) if axis == "x" else ((c, a), (c, b))
            segments.append(WallSegment(start, end, t, h))
    return segments


def _merge(intervals: list[tuple[float, float]]) -> list[tuple[float, float]]:
    merged: list[tuple[float, float]] = []
    for lo, hi in sorted(intervals):
        if merged and lo <= merged[-1][1] + 1e-9:
            merged[-1] = (merged[-1][0], max(merged[-1][1], hi))
        else:
            merged.append((lo, hi))
    return merged


def _subtract(intervals: list[tuple[float, float]],
              gaps: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out = []
    for lo, hi in intervals:
        pieces = [(lo, hi)]
        for g0, g1 in gaps:
            pieces = [p for a, b in pieces
                      for p in ((a, min(b, g0)), (max(a, g1), b)) if p[1] - p[0] > 1e-6]
        out.extend(pieces)
    return out


def resolve_layout_path(layout: str | Path) -> Path:
    """A layout name (``"default"``) or a path to a ``.yaml`` file."""
    text = str(layout)
    if text.endswith((".yaml", ".yml")) or "/" in text:
        return Path(text)
    return asset_path("homes", f"{text}.yaml")


def load_layout(layout: str | Path = "default") -> Layout:
    """Read and validate a layout by name (``"default"``, ``"apartment"``) or path.

    Raises
    ------
    LayoutError
        If the file is missing, a folder, not UTF-8 text or not YAML, or a field is
        missing or malformed (not finite, not positive, larger than :data:`MAX_SIDE`, a
        door wider than its wall, a thing or the charging station outside every room).
    """
    # Imported here: both modules build on the classes of this one.
    from carebook.home.layout_checks import check_layout
    from carebook.home.layout_schema import parse_layout

    path = resolve_layout_path(layout)
    parsed = parse_layout(_read_yaml(path, named=path != Path(str(layout))), path)
    check_layout(parsed)
    return parsed


def _read_yaml(path: Path, named: bool) -> Any:
    """The parsed YAML of ``path``; every way of not being a readable layout file is a
    :class:`LayoutError` on the field ``<file>``."""
    def fail(message: str) -> LayoutError:
        return LayoutError(path, "<file>", message)
    if path.is_dir():
        raise fail("is a folder, not a layout file")
    if not path.is_file():
        if named:
            raise fail(f"no such layout file (shipped layouts: "
                       f"{', '.join(available_layouts())}; or give a path to a .yaml file)")
        raise fail("no such layout file" if not path.exists() else "not a regular file")
    try:
        if path.stat().st_size > MAX_LAYOUT_BYTES:
            raise fail(f"larger than {MAX_LAYOUT_BYTES // 1000} kB; a layout is a short text file")
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError:
        raise fail("not UTF-8 text (is it a binary file?)") from None
    except OSError as error:
        raise fail(f"cannot read: {error.strerror or error}") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise fail(f"not valid YAML: {error}") from None
    except (ValueError, RecursionError) as error:  # a 5000-digit number, [[[[...]]]]
        raise fail(f"not a usable YAML layout: {str(error)[:80]}") from None


def available_layouts() -> list[str]:
    """Names of the layouts shipped in ``assets/homes``."""
    return sorted(p.stem for p in asset_path("homes").glob("*.yaml"))
