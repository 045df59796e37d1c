"""Door leaves: where a door's panel stands when it is closed and when it is open.

Every door of a layout with a leaf (``leaf: hinged`` or ``leaf: sliding`` in the layout
file; ``leaf: true`` is a hinged one) has a panel the person opens and closes, and a
scripted scenario or a notebook can too (:meth:`carebook.home.Home.open_door`).  Closed,
the panel fills the gap in the wall.  Open,

* a **hinged** leaf stands at right angles to the wall, turned about the hinge at one
  end of the gap, into the room it opens into (the room of ``between`` that is not
  outside, else the second one);
* a **sliding** leaf lies along the wall beside the gap, on the face of that room — the
  usual door of accessible housing, which leaves the floor in front of it clear.

Both panels are axis-aligned boxes, so one rectangle ``(centre, half extents)`` per
state describes the pybullet body (:mod:`carebook.home.world`) and the cells of the
occupancy grid (:mod:`carebook.home.grid`) alike: what the laser sees and what the map
shows are the same panel.  Pure geometry; this module imports no pybullet.
"""

from __future__ import annotations

from dataclasses import dataclass

from carebook.home.layout import OUTSIDE, Door, Layout

LEAF_HEIGHT = 2.0  # [m]
LEAF_THICKNESS = 0.04  # [m]
LEAF_KINDS = ("hinged", "sliding")
#: [m] gap kept between a sliding leaf and the wall face it runs along
SLIDING_GAP = 0.01


@dataclass(frozen=True)
class LeafBox:
    """A door panel as an axis-aligned box: footprint centre and half extents [m]."""

    center: tuple[float, float]
    half: tuple[float, float]
    height: float = LEAF_HEIGHT

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """True if ``(x, y)`` lies on the panel's footprint grown by ``margin`` [m]."""
        return (abs(x - self.center[0]) <= self.half[0] + margin
                and abs(y - self.center[1]) <= self.half[1] + margin)


def swing_room(layout: Layout, door: Door) -> str:
    """The room a door's leaf opens into: the one that is not outside, else the second."""
    return door.between[0] if door.between[1] == OUTSIDE else door.between[1]


def _into_room(layout: Layout, door: Door) -> float:
    """+1 if the swing room lies on the side of the door's normal, else -1."""
    room = layout.rooms.get(swing_room(layout, door))
    if room is None:
        return 1.0
    (cx, cy), (nx, ny) = room.center, door.normal
    return 1.0 if (cx - door.at[0]) * nx + (cy - door.at[1]) * ny > 0 else -1.0


def leaf_box(layout: Layout, door: Door, is_open: bool) -> LeafBox:
    """The panel of ``door`` closed in its gap or open (see the module docstring).

    Parameters
    ----------
    layout
        The layout the door belongs to (its rooms say which way the leaf opens, its
        walls how far a sliding leaf stands off the wall line).
    door
        A door with a leaf.
    is_open
        Which state.

    Returns
    -------
    LeafBox
        The panel's footprint; ``half`` is along x then y.
    """
    w, t = door.width, LEAF_THICKNESS
    sign = _into_room(layout, door)
    a, b = (0, 1) if door.axis == "x" else (1, 0)  # along the wall, across it
    center, half = list(door.at), [0.0, 0.0]
    if not is_open:
        half[a], half[b] = w / 2, t / 2
    elif door.kind == "sliding":  # beside the gap, on the wall face of the swing room
        half[a], half[b] = w / 2, t / 2
        center[a] -= w
        center[b] += sign * (layout.walls.thickness / 2 + SLIDING_GAP + t / 2)
    else:  # hinged at the low end of the gap, turned a quarter into the room
        half[a], half[b] = t / 2, w / 2
        center[a] += -w / 2 + t / 2
        center[b] += sign * w / 2
    return LeafBox((center[0], center[1]), (half[0], half[1]))


def leaf_doors(layout: Layout) -> list[str]:
    """Names of the layout's doors that have a leaf, in file order."""
    return [name for name, door in layout.doors.items() if door.leaf]


def initially_open(layout: Layout) -> dict[str, bool]:
    """Each leaf door's state when the home is built (``open:`` in the layout file)."""
    return {name: layout.doors[name].starts_open for name in leaf_doors(layout)}
