"""Parsing and validating a layout file's fields (see :mod:`carebook.home.layout`).

Every check names the file and the dotted field (``doors.front.at``) in a
:class:`~carebook.home.layout.LayoutError`, so a caregiver or student editing a layout
knows exactly what to fix.  :func:`field_name` and :func:`entry_name` spell those
names for this module and for :mod:`carebook.home.layout_checks`, which checks that
the parsed fields fit together.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from carebook.home.clock import parse_time
from carebook.home.doors import LEAF_KINDS
from carebook.home.errors import HomeError
from carebook.home.layout import (
    OUTSIDE,
    Door,
    Furniture,
    Layout,
    LayoutError,
    Room,
    SensorSpec,
    SmallObjectSpec,
    WallSpec,
)

_ON_LINE = 1e-6  # [m] tolerance for a door lying on a room edge


def field_name(where: str, *keys: Any) -> str:
    """The dotted name of a field, as every :class:`LayoutError` spells it.

    Parameters
    ----------
    where : str
        The enclosing field, ``""`` at the top of the file.
    *keys : Any
        Mapping keys below ``where``, outermost first.

    Returns
    -------
    str
        ``field_name("doors", "front", "at") == "doors.front.at"``; just the keys at the
        top of the file.
    """
    return ".".join([where, *map(str, keys)]) if where else ".".join(map(str, keys))


def entry_name(where: str, index: int) -> str:
    """The name of entry ``index`` of the list field ``where``: ``sensors[2]``."""
    return f"{where}[{index}]"


def _field_error(path: str | Path, where: str, message: str) -> LayoutError:
    """A :class:`LayoutError` on the field ``where`` (``"<root>"`` for the whole file)."""
    return LayoutError(path, where or "<root>", message)


def _check_finite(data: Any, path: Path) -> None:
    """Every number in ``data`` must be finite: YAML reads ``.nan`` and ``.inf`` as
    numbers.  The first one (in file order) that is not, or is too large for a float, is
    a :class:`LayoutError`."""
    stack, seen = [("", data)], set()
    while stack:
        where, value = stack.pop()
        if isinstance(value, dict | list):
            if id(value) in seen:  # YAML aliases share one object: visit it once
                continue
            seen.add(id(value))
            items = value.items() if isinstance(value, dict) else enumerate(value)
            for key, item in reversed(list(items)):
                if isinstance(value, dict):
                    name = field_name(where, key)
                else:  # a list of numbers is one field; a list of mappings has entries
                    name = entry_name(where, key) if isinstance(item, dict | list) else where
                stack.append((name, item))
        elif isinstance(value, int | float) and not -1e300 < value < 1e300:  # nan, inf
            raise _field_error(path, where,  # (an int too large for a float too)
                              f"expected a finite number, got {str(value)[:24]}")


class _Fields:
    """Typed access to a mapping, raising LayoutError with the dotted field name."""

    def __init__(self, path: Path, data: Any, where: str) -> None:
        self.path, self.where = path, where
        if not isinstance(data, dict):
            self.fail("", f"expected a mapping, got {type(data).__name__}")
        self.data = data

    def name(self, key: str) -> str:
        return field_name(self.where, key)

    def fail(self, key: str, message: str) -> None:
        raise _field_error(self.path, self.name(key) if key else self.where, message)

    def has(self, key: str) -> bool:
        return key in self.data

    def sub(self, key: str, default: Any = None) -> _Fields:
        if key not in self.data and default is not None:
            return _Fields(self.path, default, self.name(key))
        return _Fields(self.path, self.get(key), self.name(key))

    def get(self, key: str, default: Any = ...) -> Any:
        if key not in self.data:
            if default is ...:
                self.fail(key, "missing")
            return default
        return self.data[key]

    def text(self, key: str, default: Any = ...) -> str:
        value = self.get(key, default)
        if not isinstance(value, str) or not value:
            self.fail(key, f"expected a non-empty string, got {value!r}")
        return value

    def number(self, key: str, default: Any = ..., positive: bool = False) -> float:
        value = self.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(
                value):
            self.fail(key, f"expected a number, got {value!r}")
        if positive and value <= 0:
            self.fail(key, f"expected a positive number, got {value!r}")
        return float(value)

    def numbers(self, key: str, n: int, default: Any = ...) -> tuple[float, ...]:
        value = self.get(key, default)
        if (not isinstance(value, list | tuple) or len(value) != n or not all(
                isinstance(v, int | float) and not isinstance(v, bool) for v in value)):
            self.fail(key, f"expected a list of {n} numbers, got {value!r}")
        return tuple(float(v) for v in value)

    def names(self, key: str, default: Any = ...) -> tuple[str, ...]:
        value = self.get(key, default)
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            self.fail(key, f"expected a list of names, got {value!r}")
        return tuple(value)


def parse_layout(data: Any, path: Path) -> Layout:
    """Build a :class:`Layout` from parsed YAML, checking every field.

    Parameters
    ----------
    data : Any
        The parsed YAML of the layout file.
    path : Path
        The file, named in every error.

    Returns
    -------
    Layout
        The layout; :func:`carebook.home.layout_checks.check_layout` then checks that its
        parts fit together.

    Raises
    ------
    LayoutError
        If a number is not finite or a field is missing, of the wrong type or refers to
        an unknown room, door, spot or piece of furniture.
    """
    _check_finite(data, path)
    root = _Fields(path, data, "")
    walls = root.sub("walls", default={})
    wall_spec = WallSpec(height=walls.number("height", 2.5, positive=True),
                         thickness=walls.number("thickness", 0.1, positive=True))
    rooms = _rooms(root.sub("rooms"))
    doors = _doors(root.sub("doors", default={}), rooms)
    furniture = _furniture(root.sub("furniture", default={}), rooms)
    objects = _objects(root.sub("objects", default={}), furniture)
    spots = {}
    spot_fields = root.sub("spots", default={})
    for name in spot_fields.data:
        spots[name] = spot_fields.sub(name).numbers("at", 2)
    station_fields = root.sub("charging_station")
    station = (*station_fields.numbers("at", 2), station_fields.number("yaw", 0.0))
    robot_start = _robot_start(root.sub("robot", default={}), spots, station)
    person_start = root.sub("person", default={}).text("start", next(iter(spots), ""))
    if person_start not in spots:
        root.sub("person").fail("start", f"unknown spot {person_start!r}")
    sensors = _sensors(root, rooms, doors, spots)
    schedule = root.sub("schedule", default={})
    medication = schedule.names("medication", [])
    night = schedule.names("night", ["21:00", "07:00"])
    for key, times in (("medication", medication), ("night", night)):
        for t in times:
            try:
                parse_time(t)
            except HomeError:
                schedule.fail(key, f"expected HH:MM times, got {t!r}")
    if len(night) != 2:
        schedule.fail("night", "expected [start, end]")
    if parse_time(night[0]) == parse_time(night[1]):
        schedule.fail("night", f"starts and ends at {night[0]}: expected two different times")
    layout = Layout(
        name=root.text("name", path.stem), file=str(path),
        description=root.get("description", ""), walls=wall_spec, rooms=rooms, doors=doors,
        furniture=furniture, objects=objects, spots=spots, charging_station=station,
        robot_start=robot_start, person_start=person_start, sensors=sensors,
        medication_times=medication, night=(night[0], night[1]))
    for name, xy in spots.items():
        if layout.room_at(*xy) == OUTSIDE and name != OUTSIDE and not name.startswith(OUTSIDE):
            spot_fields.sub(name).fail("at", f"{xy} is not inside any room")
    return layout


def _rooms(fields: _Fields) -> dict[str, Room]:
    if not fields.data:
        fields.fail("", "a layout needs at least one room")
    rooms = {}
    for name in fields.data:
        if name == OUTSIDE:
            fields.fail(name, f"'{OUTSIDE}' is reserved for the space beyond exterior doors")
        x0, y0, x1, y1 = fields.sub(name).numbers("rect", 4)
        if x1 <= x0 or y1 <= y0:
            fields.sub(name).fail("rect", "expected [xmin, ymin, xmax, ymax] with min < max")
        rooms[name] = Room(name, (x0, y0, x1, y1))
    return rooms


def _on_edge(room: Room, x: float, y: float) -> str | None:
    """'x' if (x, y) lies on a horizontal edge of room, 'y' if on a vertical one."""
    x0, y0, x1, y1 = room.rect
    if (abs(y - y0) < _ON_LINE or abs(y - y1) < _ON_LINE) and x0 < x < x1:
        return "x"
    if (abs(x - x0) < _ON_LINE or abs(x - x1) < _ON_LINE) and y0 < y < y1:
        return "y"
    return None


def _doors(fields: _Fields, rooms: dict[str, Room]) -> dict[str, Door]:
    doors = {}
    for name in fields.data:
        door = fields.sub(name)
        at = door.numbers("at", 2)
        width = door.number("width", 0.9, positive=True)
        between = door.names("between")
        if len(between) != 2 or between[0] == between[1]:
            door.fail("between", "expected two different rooms")
        axes = set()
        for room in between:
            if room != OUTSIDE and room not in rooms:
                door.fail("between", f"unknown room {room!r}")
            if room != OUTSIDE:
                axis = _on_edge(rooms[room], *at)
                if axis is None:
                    door.fail("at", f"{at} is not on a wall of room {room!r}")
                axes.add(axis)
        if len(axes) != 1:
            door.fail("at", "the door does not lie on the wall shared by its two rooms")
        leaf = door.get("leaf", OUTSIDE in between)
        if leaf is True:
            leaf = "hinged"
        if leaf is not False and leaf not in LEAF_KINDS:
            door.fail("leaf", f"expected one of {', '.join(LEAF_KINDS)}, true or false, "
                              f"got {leaf!r}")
        flags = {}
        for key, default in (("open", OUTSIDE not in between), ("closed_at_night", False)):
            flags[key] = door.get(key, default)
            if not isinstance(flags[key], bool):
                door.fail(key, f"expected true or false, got {flags[key]!r}")
            if flags[key] is not default and leaf is False:
                door.fail(key, "only a door with a leaf opens and closes")
        doors[name] = Door(name, at, width, (between[0], between[1]), leaf is not False,
                           axes.pop(), kind=leaf or "hinged",
                           starts_open=flags["open"] and leaf is not False,
                           closed_at_night=flags["closed_at_night"])
    return doors


def _furniture(fields: _Fields, rooms: dict[str, Room]) -> dict[str, Furniture]:
    items = {}
    for name in fields.data:
        item = fields.sub(name)
        room = item.text("room")
        if room not in rooms:
            item.fail("room", f"unknown room {room!r}")
        size = item.numbers("size", 3)
        if min(size) <= 0:
            item.fail("size", "expected three positive sizes")
        items[name] = Furniture(
            name=name, label=item.text("label", name), room=room,
            center=item.numbers("center", 2), size=size, yaw=item.number("yaw", 0.0),
            affordances=item.names("affordances", []),
            color=item.numbers("color", 3, [0.6, 0.6, 0.6]))
    return items


def _objects(fields: _Fields, furniture: dict[str, Furniture]) -> dict[str, SmallObjectSpec]:
    objects = {}
    for name in fields.data:
        item = fields.sub(name)
        shape = item.text("shape", "box")
        if shape not in ("box", "cylinder"):
            item.fail("shape", f"expected 'box' or 'cylinder', got {shape!r}")
        on = item.text("rests_on")
        if on not in furniture:
            item.fail("rests_on", f"unknown furniture {on!r}")
        objects[name] = SmallObjectSpec(
            name=name, label=item.text("label", name), shape=shape,
            size=item.numbers("size", 3), on=on, offset=item.numbers("offset", 2, [0.0, 0.0]),
            mass=item.number("mass", 0.1, positive=True),
            color=item.numbers("color", 3, [0.8, 0.2, 0.2]))
    return objects


def _robot_start(fields: _Fields, spots: dict, station: tuple) -> tuple[float, float, float]:
    start = fields.get("start", "charging_station")
    if start == "charging_station":
        return station
    if isinstance(start, str):
        if start not in spots:
            fields.fail("start", f"unknown spot {start!r}")
        return (*spots[start], 0.0)
    return fields.numbers("start", 3)


def _sensors(root: _Fields, rooms: dict, doors: dict, spots: dict) -> tuple[SensorSpec, ...]:
    raw = root.get("sensors", [])
    if not isinstance(raw, list):
        root.fail("sensors", "expected a list")
    sensors, seen = [], set()
    for i, entry in enumerate(raw):
        item = _Fields(root.path, entry, entry_name(root.name("sensors"), i))
        sid, kind = item.text("id"), item.text("kind")
        if sid in seen:
            item.fail("id", f"duplicate sensor id {sid!r}")
        seen.add(sid)
        if kind == "motion":
            room, spot = item.get("room", None), item.get("spot", None)
            if (room is None) == (spot is None):
                item.fail("room", "a motion sensor watches either a room or a spot")
            if room is not None and room not in rooms:
                item.fail("room", f"unknown room {room!r}")
            if spot is not None and spot not in spots:
                item.fail("spot", f"unknown spot {spot!r}")
            sensors.append(SensorSpec(sid, kind, room=room, spot=spot,
                                      radius=item.number("radius", 0.8, positive=True)))
        elif kind == "contact":
            door = item.text("door")
            if door not in doors or not doors[door].leaf:
                item.fail("door", f"expected a door with a leaf, got {door!r}")
            sensors.append(SensorSpec(sid, kind, door=door))
        else:
            item.fail("kind", f"expected 'motion' or 'contact', got {kind!r}")
    return tuple(sensors)
