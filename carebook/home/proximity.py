"""Close-range sensing of the care robot: the proximity ring and the bumper gap.

The 360° laser (seed 001 §4.1.2's "laser range scanners") starts its rays at
``RobotOptions.laser_min_range`` (0.3 m) from the base frame, beyond the base's outline
(0.27 m): anything within ~3 cm of the base is invisible to it, which is exactly where a
person stands when the robot creeps up to them.  Care robots carry a ring of short-range
sonar or infrared sensors and bumpers for this; here

* :func:`proximity_scan` is the ring — short pybullet ray casts that *start on the
  outline* (a millimetre outside it) and reach ``proximity_range`` beyond, at one or
  more heights (a person's legs, a low parcel); it returns a
  :class:`~carebook.home.robot.LaserScan` so the local planner reads it like the laser;
* :func:`closest_gaps` is the bumper — the gap [m] between the robot's base and each
  other body by pybullet's ``getClosestPoints`` (zero or negative: touching).  The robot
  and the person are both kinematic (static to pybullet), so ``getContactPoints`` never
  pairs them; the closest-points query works for any two bodies.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from carebook.home.bullet import pb
from carebook.home.robot import LaserScan

if TYPE_CHECKING:
    from carebook.home.robot import Robot

OUTLINE_GAP = 1e-3  # [m] the ring's rays start this far outside the collision outline


def proximity_scan(robot: Robot, time: float = 0.0) -> LaserScan:
    """One reading of the proximity ring: ``options.proximity_rays`` bearings, each cast
    at every height of ``options.proximity_heights``; the nearest return per bearing.

    Ranges are from the base frame's origin, like the laser's, so
    :meth:`~carebook.home.robot.LaserScan.points` turns them into world points.
    """
    o = robot.options
    x, y, yaw = robot.base_pose()
    start = robot.footprint_radius + OUTLINE_GAP
    angles = np.linspace(-math.pi, math.pi, o.proximity_rays, endpoint=False)
    d = np.column_stack([np.cos(angles + yaw), np.sin(angles + yaw)])
    centre = np.array([x, y])
    heights = np.repeat(np.asarray(o.proximity_heights, dtype=float), len(angles))
    starts = np.c_[np.tile(centre + start * d, (len(o.proximity_heights), 1)), heights]
    ends = np.c_[np.tile(centre + (start + o.proximity_range) * d,
                         (len(o.proximity_heights), 1)), heights]
    results = pb.rayTestBatch(starts.tolist(), ends.tolist(), physicsClientId=robot.client)
    n = len(angles)
    hits = np.array([r[0] for r in results], dtype=int).reshape(-1, n)
    fraction = np.array([r[2] for r in results]).reshape(-1, n)
    fraction[hits < 0] = 1.0
    nearest = np.argmin(fraction, axis=0)
    cols = np.arange(n)
    ranges = start + fraction[nearest, cols] * o.proximity_range
    return LaserScan(time, angles, ranges, hits[nearest, cols])


def closest_gaps(robot: Robot, bodies: tuple[int, ...], margin: float
                 ) -> dict[int, tuple[float, np.ndarray, np.ndarray]]:
    """The bumper: for each of ``bodies`` within ``margin`` [m] of the robot, its
    ``(gap [m], point on the robot, unit normal from the robot towards the body)`` at the
    closest approach (a gap ``<= 0`` is a contact, negative a penetration)."""
    robot.settle()  # the arm's joints where they were commanded, before pybullet is asked
    out = {}
    for other in bodies:
        points = pb.getClosestPoints(robot.body, other, margin, physicsClientId=robot.client)
        if points:
            best = min(points, key=lambda p: p[8])
            out[other] = (float(best[8]), np.array(best[5]), -np.array(best[7]))  # pybullet: B → A
    return out
