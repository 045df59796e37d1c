"""Backing out of a surface before planning: a short straight drive off the inflated zone.

The cost map of seed 001 §4.1.1 marks every cell closer to an obstacle than the robot's
radius plus a safety margin as lethal, and the dynamic window approach of §4.1.2 keeps
only velocities that never bring the footprint polygon (the base *and* the arm) onto an
obstacle point.  Docking for a grasp or a release (§4.3) deliberately ends inside that
zone: a few centimetres from the table, with the hand and the held pill box over its
top.  From there no velocity is safe — table points already lie inside the footprint —
and the next navigation never starts.

Real mobile bases get out the same way every time: a slow straight drive backwards,
checked against the map behind them (the laser looks ahead, the planner's map covers
all round), until the footprint is clear of every obstacle and the centre stands on a
free cell; then they plan.  :func:`back_out` is that drive.  It sweeps the footprint
along the base's heading with the DWA's own time-to-collision (straight motion,
``ω = 0``), ignoring the points already under the footprint (a convex polygon
translating away from a point it covers never meets it again), and stops at the first
clear pose plus :attr:`BackOutOptions.clearance`.  Reversing is tried first (the base
docked facing the surface), then driving forward; when neither leaves the zone within
:attr:`BackOutOptions.max_distance` the robot stays put and the planner starts from the
nearest free cell as before.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from carebook.skills.navigation import dwa
from carebook.skills.navigation.costmap import Costmap, disc_points
from carebook.skills.navigation.home_geometry import robot_footprint
from carebook.skills.navigation.options import BackOutOptions

if TYPE_CHECKING:
    from carebook.skills.navigation.navigate import Navigator

REVERSE, FORWARD = -1, 1


@dataclass(frozen=True)
class BackOut:
    """What :func:`back_out` did: ``reason`` is ``clear`` (nothing to do), ``backed_out``
    or ``no_way_out``; ``direction`` is ``-1`` (reverse), ``+1`` (forward) or 0."""

    reason: str
    direction: int = 0
    distance: float = 0.0  # [m] driven (true pose)
    planned: float = 0.0  # [m] the straight drive chosen

    @property
    def moved(self) -> bool:
        return self.distance > 0.0


def is_clear(pose: np.ndarray, polygon: np.ndarray, points: np.ndarray,
             costmap: Costmap) -> bool:
    """The robot at ``pose`` stands on a free cell and its footprint covers no point."""
    if not costmap.is_free(pose[:2]):
        return False
    return not dwa.points_in_polygon(dwa.to_robot_frame(pose, points), polygon).any()


def exit_distance(pose: np.ndarray, polygon: np.ndarray, points: np.ndarray,
                  costmap: Costmap, direction: int,
                  options: BackOutOptions | None = None) -> float | None:
    """The straight drive [m] along ``direction`` (±1 times the heading) that ends clear
    (:func:`is_clear`) plus the clearance, without the footprint sweeping onto a point
    it does not cover now (the clearance too stays short of any); ``None`` when there is
    none within ``max_distance``."""
    o = options or BackOutOptions()
    local = dwa.to_robot_frame(pose, points)
    ahead = local[~dwa.points_in_polygon(local, polygon)]
    ttc = dwa.time_to_collision(polygon, ahead, np.array([direction * o.speed]),
                                np.zeros(1))[0]
    free = min(float(ttc) * o.speed, o.max_distance)
    heading = direction * np.array([math.cos(pose[2]), math.sin(pose[2])])
    for s in np.arange(o.step, free - o.clearance + 1e-9, o.step):
        at = np.r_[pose[:2] + s * heading, pose[2]]
        if is_clear(at, polygon, points, costmap):
            return float(s + o.clearance)  # the clearance is free too: ttc allows it
    return None


def obstacle_points(navigator: Navigator, believed: np.ndarray) -> np.ndarray:
    """What the drive must keep clear of (world frame): the static map, what the laser
    sees now, and the person's disc (their pose is tracked, §3.3)."""
    home = navigator.home
    scan = home.robot.laser_scan(home.clock.now).points(tuple(believed))
    person = disc_points(np.asarray(home.person.position, dtype=float),
                         navigator.options.person_outline)
    return np.vstack([navigator.costmap.obstacle_points(sensed=False),
                      np.asarray(scan, dtype=float).reshape(-1, 2), person])


def back_out(navigator: Navigator, options: BackOutOptions | None = None) -> BackOut:
    """Drive the base straight off the inflated zone if it stands in it (module docstring).

    The drive runs on the home's clock at the navigator's control period and stops early
    if the base touches anything (the simulation's contacts stand in for the bumper).
    """
    o = options or BackOutOptions()
    home, robot = navigator.home, navigator.home.robot
    believed = navigator.believed_pose()
    polygon = robot_footprint(robot, navigator.options.arm_ring)
    points = obstacle_points(navigator, believed)
    if is_clear(believed, polygon, points, navigator.costmap):
        return BackOut("clear")
    for direction in (REVERSE, FORWARD):
        planned = exit_distance(believed, polygon, points, navigator.costmap, direction, o)
        if planned is not None:
            break
    else:
        return BackOut("no_way_out")
    start = np.array(robot.base_pose())
    period = navigator.options.control_period
    ignore = tuple(b for n, b in home.bodies.items() if n.startswith("floor"))
    if robot.held is not None:
        ignore = (*ignore, robot.held)
    driven = 0.0
    while driven < planned - 1e-6:
        speed = min(o.speed, (planned - driven) / period)
        before = np.array(robot.base_pose())
        robot.drive(direction * speed, 0.0)
        navigator._advance(period)
        robot.stop()
        if robot.in_collision(margin=0.0, ignore=ignore):  # the bumper: undo, stop there
            robot.set_base_pose(*before)
            break
        driven = float(np.hypot(*(np.array(robot.base_pose())[:2] - start[:2])))
    return BackOut("backed_out", direction, driven, planned)
