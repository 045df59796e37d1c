"""What the robot parks for, read from the home (seed 001 §4.1.1): surfaces and the
objects on them.

:func:`surface_target` turns "park at the kitchen table" into a
:class:`~.parking.ParkingTarget` whose ring is measured to what must be seen — the
small objects the semantic map puts on the surface (or the ones named), every one within
the detector's 1.5 m — and, on an empty surface, to its near edge.  The line of sight is
not blocked by the surface itself (:func:`surface_reach`: the camera looks down on it).
Only the home's layout and semantic map are read, so this module imports no pybullet.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from carebook.skills.navigation.parking import ParkingTarget, ParkingTask

if TYPE_CHECKING:
    from carebook.home import Home


def surface_reach(home: Home, surface: str, x: float, y: float, margin: float) -> float:
    """Distance [m] from ``(x, y)`` to the far edge of ``surface`` plus ``margin``: the
    surface below an object does not hide it from the camera above."""
    corners = np.array(home.layout.furniture[surface].footprint())
    return float(np.max(np.hypot(corners[:, 0] - x, corners[:, 1] - y))) + margin


def outline_points(corners: Sequence[tuple[float, float]], step: float = 0.05) -> np.ndarray:
    """Points every ``step`` [m] along a closed polygon (a surface's edge) ``(n, 2)``."""
    corners = np.asarray(corners, dtype=float)
    out = []
    for a, b in zip(corners, np.roll(corners, -1, axis=0), strict=True):
        n = max(1, int(np.ceil(np.hypot(*(b - a)) / step)))
        out.append(a + np.linspace(0.0, 1.0, n, endpoint=False)[:, None] * (b - a))
    return np.vstack(out)


def surface_target(home: Home, surface: str, task: ParkingTask = ParkingTask.SURFACE,
                   look_for: str | Sequence[str] | None = None,
                   margin: float = 0.05) -> ParkingTarget:
    """The parking target in front of ``surface`` with what must be seen in range.

    Parameters
    ----------
    home
        The home (its layout and semantic map).
    surface
        A piece of furniture of the layout.
    task
        The parking task (the surface step of grasping or release).
    look_for
        The small objects to be detected; default: those the semantic map puts on the
        surface.  With none, the ring is measured to the surface's near edge.
    margin
        Added to the reach across the surface for the line of sight [m].

    Returns
    -------
    ParkingTarget
        Aimed at the objects' centroid (the robot faces it), ``measure="farthest"`` over
        the objects, or aimed at the surface centre with ``measure="nearest"`` over its
        outline.
    """
    f = home.layout.furniture[surface]
    if look_for is None:
        names = home.semantic_map.objects_on(surface)
    else:
        names = [look_for] if isinstance(look_for, str) else list(look_for)
    if names:
        points = np.array([home.semantic_map.where_is(n).pose[:2] for n in names])
        x, y = points.mean(axis=0)
        reach = max(surface_reach(home, surface, *p, margin) for p in points)
        return ParkingTarget(float(x), float(y), f.yaw, task, math.pi, radius=reach,
                             measure="farthest", points=tuple(map(tuple, points.tolist())))
    half = 0.5 * math.hypot(f.size[0], f.size[1])
    edge = outline_points(f.footprint())
    return ParkingTarget(f.center[0], f.center[1], f.yaw, task, math.pi, radius=half,
                         measure="nearest", points=tuple(map(tuple, edge.tolist())))
