"""What the navigation skills read from the home: cost map, robot footprint, doorways.

* :func:`home_costmap` — the weighted global cost map of seed 001 §4.1.1 from the home's
  top-down occupancy grid (:meth:`carebook.home.Home.occupancy_grid`);
* :func:`robot_footprint` — the robot's convex floor polygon, its base and the current
  arm pose projected on the floor, which the dynamic window approach checks for
  collisions (§4.1.2, Fig. 6);
* :func:`door_crossings` / :func:`doors_crossed` — the doorways a path goes through
  (where a person standing in the way cuts it);
* :func:`door_lines` — a line of cells across each doorway, the door graph's gates.

Only the home's public methods are called, so this module imports no pybullet.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import TYPE_CHECKING

import numpy as np

from carebook.skills.navigation import dwa
from carebook.skills.navigation.costmap import Costmap, CostmapOptions
from carebook.skills.navigation.options import NavigationOptions

if TYPE_CHECKING:
    from carebook.home import Home, Robot
    from carebook.home.layout import Door, Layout

#: Links whose floor projection, grown by ``arm_ring``, makes up the arm's part of the footprint.
ARM_LINKS = ("turntable", "arm_link_2", "arm_link_3", "arm_link_4", "arm_link_6", "hand",
             "finger_a_tip", "finger_b_tip", "finger_c_tip")


def home_costmap(home: Home, options: CostmapOptions | None = None) -> Costmap:
    """The cost map of a :class:`carebook.home.Home` from its top-down occupancy grid,
    inflated by its robot's footprint radius (read from the URDF) plus the safety margin.

    The map is the home as built: every interior door open (its leaf drawn where it
    stands open), whatever its state now — a closed one is what the laser sees in the
    gap, and the sensed layer clears again when it opens (a leaf drawn closed in the
    static map could never be seen open).  Exterior doors are drawn as they are: the
    robot has no business outside.
    """
    options = options or CostmapOptions()
    shut_outside = [name for name, door in home.layout.doors.items()
                    if door.leaf and door.exterior and not home.door_open(name)]
    grid = home.occupancy_grid(resolution=options.resolution, doors_closed=shut_outside)
    return Costmap(grid.grid, grid.origin, options, robot_radius=home.robot.footprint_radius)


def door_lines(costmap: Costmap, doors: Iterable[Door], pad: float = 0.1) -> list[np.ndarray]:
    """One line of cells across each doorway: the gates of the door graph (:mod:`~.door_graph`).

    The line runs along the door's wall through ``door.at`` and spans the opening plus
    ``pad`` [m] on either side, so that it meets wall at both ends; cells off the map are
    left out.  Every 8-connected path from one side of the wall to the other stands on
    one of the line's cells.
    """
    res, lines = costmap.resolution, []
    for door in doors:
        (x, y), half = door.at, door.width / 2 + pad
        along = np.arange(-half, half + res / 2, res / 2)
        points = (np.c_[x + along, np.full(along.size, y)] if door.axis == "x"
                  else np.c_[np.full(along.size, x), y + along])
        row, col = costmap.world_to_cell(points)
        keep = costmap.inside(row, col)
        lines.append(np.unique(row[keep] * costmap.shape[1] + col[keep]))
    return lines


def door_gap_cells(costmap: Costmap, layout: Layout) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The cells of each interior leaf door's closed gap, with their index along the door.

    Returns ``{door: (flat cell ids, along-the-door index of each)}``: the cells within
    one cell of the wall line, over the gap's width less a cell at either jamb (the
    laser's hits on a closed leaf land there, see :meth:`Navigator.shut_doors`).
    """
    res, out = costmap.resolution, {}
    for name, door in layout.doors.items():
        if not door.leaf or door.exterior:
            continue
        along = np.arange(-door.width / 2 + res, door.width / 2 - res + 1e-9, res / 2)
        across = np.array([-res, 0.0, res])
        aa, cc = np.meshgrid(along, across, indexing="ij")
        x, y = door.at
        points = (np.c_[x + aa.ravel(), y + cc.ravel()] if door.axis == "x"
                  else np.c_[x + cc.ravel(), y + aa.ravel()])
        row, col = costmap.world_to_cell(points)
        keep = costmap.inside(row, col)
        index = np.repeat(np.arange(along.size), across.size)[keep]
        out[name] = (row[keep] * costmap.shape[1] + col[keep], index)
    return out


def doors_seen_shut(costmap: Costmap, gaps: dict[str, tuple[np.ndarray, np.ndarray]],
                    layout: Layout, person_xy: np.ndarray, share: float,
                    person_outline: float) -> list[str]:
    """Doors whose leaf the laser sees closed in the gap.

    A door counts as shut when sensed cells cover at least ``share`` of its gap's width
    (``gaps`` from :func:`door_gap_cells`) and the person — whose pose is tracked (seed
    001 §3.3) — is not within half the door's width plus ``person_outline`` [m] of it:
    a person in a doorway is not a shut door.
    """
    sensed, shut = costmap.sensed.ravel(), []
    for name, (cells, along) in gaps.items():
        door = layout.doors[name]
        if math.dist(tuple(person_xy[:2]), door.at) < door.width / 2 + person_outline:
            continue
        if np.unique(along[sensed[cells]]).size >= share * np.unique(along).size:
            shut.append(name)
    return shut


def door_crossings(doors: Iterable[Door], path: np.ndarray) -> list[tuple[int, Door]]:
    """The doors a world path ``(n, 2)`` passes through, in order, each with the index of
    the path point nearest to it."""
    crossed = []
    for door in doors:
        gap = np.hypot(*(np.asarray(path) - np.asarray(door.at)).T)
        if gap.min() < door.width / 2:
            crossed.append((int(np.argmin(gap)), door))
    return sorted(crossed, key=lambda crossing: crossing[0])


def doors_crossed(layout: Layout, path: np.ndarray) -> list[str]:
    """Names of the layout's doors a world path ``(n, 2)`` passes through, in order."""
    return [door.name for _, door in door_crossings(layout.doors.values(), path)]


def robot_footprint(robot: Robot, arm_ring: float | None = None) -> np.ndarray:
    """The robot's convex floor polygon in its own frame: base and current arm pose.

    The base is a 12-gon around ``robot.footprint_radius`` (the URDF's); each arm link
    is grown by ``arm_ring`` [m] (default ``NavigationOptions().arm_ring``).
    """
    if arm_ring is None:
        arm_ring = NavigationOptions().arm_ring
    k = np.arange(12)
    corner = robot.footprint_radius / math.cos(math.pi / 12)  # the 12-gon encloses the disc
    base = corner * np.c_[np.cos(k * math.pi / 6), np.sin(k * math.pi / 6)]
    x, y, yaw = robot.base_pose()
    links = np.array([robot.link_pose(name)[0][:2] for name in ARM_LINKS])
    local = dwa.to_robot_frame(np.array([x, y, yaw]), links)
    ring = arm_ring * np.c_[np.cos(k[::3] * math.pi / 6), np.sin(k[::3] * math.pi / 6)]
    arm = (local[:, None, :] + ring[None, :, :]).reshape(-1, 2)
    return dwa.robot_polygon(base, arm)
