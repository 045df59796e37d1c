"""Checks across a parsed layout's fields (see :mod:`carebook.home.layout`).

:mod:`carebook.home.layout_schema` checks each field on its own; these check that the
parts fit together into a house: rooms and the house at most :data:`MAX_SIDE` a side,
doors that fit their wall and open between their two rooms, furniture inside its room,
objects on their furniture, colours from 0 to 1, and the charging station and the
robot's start inside a room.  A failure is a
:class:`~carebook.home.layout.LayoutError` naming the file and the field.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NoReturn

from carebook.home.layout import MAX_COORDINATE, MAX_SIDE, OUTSIDE, Door, Layout, LayoutError
from carebook.home.layout_schema import entry_name, field_name

_Fail = Callable[[str, str], NoReturn]


def check_layout(layout: Layout) -> None:
    """Check that the parts of a parsed layout fit together into a house.

    Parameters
    ----------
    layout : Layout
        A layout from :func:`carebook.home.layout_schema.parse_layout`.

    Raises
    ------
    LayoutError
        On the first check that fails: a room, the house, a piece of furniture or an
        object larger than :data:`MAX_SIDE`, a coordinate beyond :data:`MAX_COORDINATE`,
        a door wider than its wall or not between its rooms, a thing outside its room or
        off its furniture, a colour outside 0..1, the charging station or the robot's
        start outside every room.
    """
    def fail(field: str, message: str) -> NoReturn:
        raise LayoutError(layout.file, field, message)
    for name, room in layout.rooms.items():
        x0, y0, x1, y1 = room.rect
        if max(x1 - x0, y1 - y0) > MAX_SIDE or max(map(abs, room.rect)) > MAX_COORDINATE:
            fail(field_name("rooms", name, "rect"), f"{x1 - x0:g} m x {y1 - y0:g} m: expected "
                 f"at most {MAX_SIDE:g} m a side, within +-{MAX_COORDINATE:g} m of the origin")
    x0, y0, x1, y1 = layout.bounds()
    if max(x1 - x0, y1 - y0) > MAX_SIDE:
        fail("rooms", f"the house spans {x1 - x0:g} m x {y1 - y0:g} m; at most "
                      f"{MAX_SIDE:g} m a side")
    for door in layout.doors.values():
        _check_door(layout, door, fail)
    _check_things(layout, fail)
    for key, xy in (("charging_station.at", layout.charging_station[:2]),
                    ("robot.start", layout.robot_start[:2])):
        if layout.room_at(*xy) == OUTSIDE:
            fail(key, f"{xy} is not inside any room")
    for name, xy in layout.spots.items():
        if max(map(abs, xy)) > MAX_COORDINATE:
            fail(field_name("spots", name, "at"), f"coordinates beyond +-{MAX_COORDINATE:g} m")
    for i, sensor in enumerate(layout.sensors):
        if sensor.radius > MAX_SIDE:
            fail(field_name(entry_name("sensors", i), "radius"),
                 f"{sensor.radius:g} m is larger than {MAX_SIDE:g} m")


def _check_door(layout: Layout, door: Door, fail: _Fail) -> None:
    """A door fits in the wall its rooms share and opens from one of them to the other."""
    along = 0 if door.axis == "x" else 1  # the coordinate that runs along the wall
    rects = [layout.rooms[r].rect for r in door.between if r != OUTSIDE]
    start, end = max(r[along] for r in rects), min(r[along + 2] for r in rects)
    lo, hi = door.at[along] - door.width / 2, door.at[along] + door.width / 2
    if lo < start - 1e-6 or hi > end + 1e-6:
        fail(field_name("doors", door.name, "width"),
             f"{door.width:g} m is wider than the {end - start:g} m of wall it sits in")
    step, (nx, ny) = 1e-3, door.normal  # [m] off the wall, to either side
    for t in (lo + step, door.at[along], hi - step):
        x, y = (t, door.at[1]) if along == 0 else (door.at[0], t)
        sides = {layout.room_at(x + s * nx, y + s * ny) for s in (step, -step)}
        if sides != set(door.between):
            fail(field_name("doors", door.name, "at"), f"the door opens between "
                 f"{sorted(sides)}, not between {sorted(door.between)}")


def _check_things(layout: Layout, fail: _Fail) -> None:
    """Furniture fits a house and stands in its room; objects have positive sizes and lie
    on their furniture; every colour is red, green, blue from 0 to 1."""
    for name, item in layout.furniture.items():
        if max(item.size) > MAX_SIDE:
            fail(field_name("furniture", name, "size"),
                 f"{item.size} is larger than {MAX_SIDE:g} m")
        if not layout.rooms[item.room].contains(*item.center):
            where = layout.room_at(*item.center)
            fail(field_name("furniture", name, "center"), f"{item.center} is not inside its "
                 f"room {item.room!r}" + (f" but in {where!r}" if where != OUTSIDE else ""))
    for name, obj in layout.objects.items():
        if min(obj.size) <= 0 or max(obj.size) > MAX_SIDE:
            fail(field_name("objects", name, "size"),
                 f"expected three positive sizes up to {MAX_SIDE:g} m, got {obj.size}")
        top = layout.furniture[obj.on].size
        if math.hypot(*obj.offset) > math.hypot(top[0], top[1]) / 2:
            fail(field_name("objects", name, "offset"),
                 f"{obj.offset} is off the top of {obj.on!r}")
    colours = [*((field_name("furniture", n, "color"), f.color)
                 for n, f in layout.furniture.items()),
               *((field_name("objects", n, "color"), o.color) for n, o in layout.objects.items())]
    for key, colour in colours:
        if not all(0 <= c <= 1 for c in colour):
            fail(key, f"expected red, green, blue from 0 to 1, got {colour}")
