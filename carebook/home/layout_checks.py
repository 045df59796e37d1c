"""Checks across a parsed layout's fields (see :mod:`carebook.home.layout`).

:mod:`carebook.home.layout_schema` checks each field on its own; these check that the
parts fit together into a house: rooms and the house at most :data:`MAX_SIDE` a side,
rooms that do not overlap, each sharing a wall with another and each with a door,
doors that fit their wall and open between their two rooms, door leaves that open
inside their room clear of furniture and other doors, furniture that fits inside
its room, objects on their furniture, colours from 0 to 1, the charging station and the
robot's start inside a room and none of them (nor the person's start) inside a piece of
furniture, and a door path from the charging station to the room where the person
starts.  A failure is a :class:`~carebook.home.layout.LayoutError` naming the file and
the field.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NoReturn

from carebook.home.doors import leaf_box, swing_room
from carebook.home.layout import (
    MAX_COORDINATE,
    MAX_SIDE,
    OUTSIDE,
    Door,
    Furniture,
    Layout,
    LayoutError,
)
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
        start outside every room; rooms that overlap (one inside another), a room that
        touches no other or has no door, furniture larger than its room, the person's
        start, the robot's start or the charging station inside furniture, a person
        starting in a room no door path leads to from the charging station.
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
    _check_rooms_fit(layout, fail)
    for door in layout.doors.values():
        _check_door(layout, door, fail)
        _check_leaf(layout, door, fail)
    _check_things(layout, fail)
    starts = (("charging_station.at", layout.charging_station[:2]),
              ("robot.start", layout.robot_start[:2]))
    for key, xy in starts:
        if layout.room_at(*xy) == OUTSIDE:
            fail(key, f"{xy} is not inside any room")
    person = layout.spots[layout.person_start]
    for key, xy in (*starts, ("person.start", person)):
        for name, item in layout.furniture.items():
            if _in_footprint(item, xy):
                fail(key, f"{tuple(xy)} is inside the furniture {name!r} (a {item.label}); "
                          "move it to a free spot on the floor")
    _check_person_reachable(layout, person, fail)
    for name, xy in layout.spots.items():
        if max(map(abs, xy)) > MAX_COORDINATE:
            fail(field_name("spots", name, "at"), f"coordinates beyond +-{MAX_COORDINATE:g} m")
    for i, sensor in enumerate(layout.sensors):
        if sensor.radius > MAX_SIDE:
            fail(field_name(entry_name("sensors", i), "radius"),
                 f"{sensor.radius:g} m is larger than {MAX_SIDE:g} m")


def _check_rooms_fit(layout: Layout, fail: _Fail) -> None:
    """No two rooms share floor (one inside another); with several rooms, each shares a
    wall with another (none far from the rest); every room has a door."""
    rooms = list(layout.rooms.values())
    for i, room in enumerate(rooms):
        for other in rooms[i + 1:]:
            if min(_shared(room.rect, other.rect, k) for k in (0, 1)) > _EPS:
                # named: the room inside the other, else the one listed later
                inner, outer = (room, other) if _within(room.rect, other.rect) else (
                    other, room)
                how = "lies inside" if _within(inner.rect, outer.rect) else "overlaps"
                fail(field_name("rooms", inner.name, "rect"),
                     f"{list(inner.rect)} {how} room {outer.name!r} {list(outer.rect)}; "
                     "rooms may share walls but not floor")
    for room in rooms:
        others = [o for o in rooms if o is not room]
        if others and not any(_touch(room.rect, o.rect) for o in others):
            near = min(others, key=lambda o: _gap(room.rect, o.rect))
            fail(field_name("rooms", room.name, "rect"),
                 f"shares no wall with any other room; the nearest, {near.name!r}, is "
                 f"{_gap(room.rect, near.rect):.3g} m away")
        if not any(room.name in door.between for door in layout.doors.values()):
            person = (f"; the person starts in it ({layout.person_start!r}), so the robot "
                      "could never reach them" if layout.room_at(
                          *layout.spots[layout.person_start]) == room.name else "")
            fail(field_name("rooms", room.name), "has no door; add one to 'doors' "
                 f"(between: [{room.name}, <a neighbouring room or outside>]){person}")


def _check_person_reachable(layout: Layout, person: tuple[float, float],
                            fail: _Fail) -> None:
    """A path of inner doors leads from the charging station's room to the person's."""
    start, goal = layout.room_at(*layout.charging_station[:2]), layout.room_at(*person)
    if goal == OUTSIDE:
        return  # a person who starts outside comes in through a door
    reached, frontier = {start}, [start]
    while frontier:
        here = frontier.pop()
        for door in layout.doors.values():
            if here in door.between and OUTSIDE not in door.between:
                there = door.between[1] if door.between[0] == here else door.between[0]
                if there not in reached:
                    reached.add(there)
                    frontier.append(there)
    if goal not in reached:
        fail("person.start", f"the person starts in {goal!r} ({layout.person_start!r}), but "
             f"no door path leads there from {start!r}, where the robot charges: the robot "
             "could never reach them; add a door")


_EPS = 1e-6  # [m]


def _shared(a: tuple[float, ...], b: tuple[float, ...], axis: int) -> float:
    """Length of the overlap of rectangles ``a`` and ``b`` along ``axis`` (0: x, 1: y);
    negative when they are apart."""
    return min(a[axis + 2], b[axis + 2]) - max(a[axis], b[axis])


def _within(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    return all(b[k] - _EPS <= a[k] and a[k + 2] <= b[k + 2] + _EPS for k in (0, 1))


def _touch(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    """Whether ``a`` and ``b`` share a stretch of wall (not just a corner)."""
    x, y = _shared(a, b, 0), _shared(a, b, 1)
    return (abs(x) <= _EPS and y > _EPS) or (abs(y) <= _EPS and x > _EPS)


def _gap(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    """The distance between rectangles ``a`` and ``b`` [m] (0 if they touch)."""
    return math.hypot(max(0.0, -_shared(a, b, 0)), max(0.0, -_shared(a, b, 1)))


def _in_footprint(item: Furniture, xy: tuple[float, float]) -> bool:
    """Whether ``xy`` lies strictly inside the furniture's (rotated) footprint."""
    c, s = math.cos(item.yaw), math.sin(item.yaw)
    dx, dy = xy[0] - item.center[0], xy[1] - item.center[1]
    u, v = c * dx + s * dy, -s * dx + c * dy
    return abs(u) < item.size[0] / 2 - _EPS and abs(v) < item.size[1] / 2 - _EPS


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


def _check_leaf(layout: Layout, door: Door, fail: _Fail) -> None:
    """An open leaf stays inside the room it opens into, clear of the furniture, and a
    sliding one runs along wall, not across another door's gap."""
    if not door.leaf:
        return
    room = swing_room(layout, door)
    if room not in layout.rooms:  # a leaf between two outsides cannot be parsed
        return
    box = leaf_box(layout, door, True)
    (cx, cy), (hx, hy) = box.center, box.half
    x0, y0, x1, y1 = layout.rooms[room].rect
    slack = layout.walls.thickness  # a sliding leaf stands just off the wall line
    where = field_name("doors", door.name, "leaf")
    if cx - hx < x0 - slack or cx + hx > x1 + slack or cy - hy < y0 - slack or (
            cy + hy > y1 + slack):
        fail(where, f"the {door.kind} leaf, open, leaves the room {room!r} (it needs "
                    f"{door.width:g} m of wall beside the door); try the other kind")
    for name, item in layout.furniture.items():
        xs, ys = zip(*item.footprint(), strict=True)
        if (min(xs) < cx + hx and cx - hx < max(xs) and min(ys) < cy + hy
                and cy - hy < max(ys)):
            fail(where, f"the {door.kind} leaf, open, runs into the furniture {name!r}")
    along = 0 if door.axis == "x" else 1
    for other in layout.doors.values():
        if other.name == door.name or other.axis != door.axis or abs(
                other.at[1 - along] - door.at[1 - along]) > 1e-6:
            continue
        if abs(other.at[along] - box.center[along]) < (other.width + door.width) / 2:
            fail(where, f"the {door.kind} leaf, open, stands across the door {other.name!r}")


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
        room = layout.rooms[item.room]
        if not all(room.contains(x, y, -_EPS) for x, y in item.footprint()):
            x0, y0, x1, y1 = room.rect
            fail(field_name("furniture", name, "size"),
                 f"{item.size[0]:g} m x {item.size[1]:g} m at {item.center} does not fit in "
                 f"its room {item.room!r} ({x1 - x0:g} m x {y1 - y0:g} m)")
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
