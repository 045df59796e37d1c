"""Figures for the navigation skills (seed 001 §4.1): cost map, paths, DWA utility, parking.

Plain matplotlib :class:`~matplotlib.figure.Figure` objects (no pyplot state) drawn from
the skills' own results: a :class:`~carebook.skills.navigation.costmap.Costmap`, cell
paths, a :class:`~carebook.skills.navigation.dwa.DwaResult`, a
:class:`~carebook.skills.navigation.parking.ParkingResult`, a
:class:`~carebook.skills.navigation.navigate.NavigationOutcome`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from carebook.skills.navigation.costmap import Costmap
from carebook.skills.navigation.dwa import DwaResult
from carebook.skills.navigation.expansions import Expansions
from carebook.skills.navigation.navigate import NavigationOutcome
from carebook.skills.navigation.parking import ParkingResult
from carebook.ui.readouts import drive_result


def _extent(costmap: Costmap) -> tuple[float, float, float, float]:
    rows, cols = costmap.shape
    x0, y0 = costmap.origin
    return (x0, x0 + cols * costmap.resolution, y0, y0 + rows * costmap.resolution)


def draw_rooms(ax: Axes, layout) -> None:
    """Each room's name at its centre (``layout``: a :class:`carebook.home.layout.Layout`)."""
    for name, room in layout.rooms.items():
        x0, y0, x1, y1 = room.rect
        ax.text((x0 + x1) / 2, (y0 + y1) / 2, name.replace("_", " "), ha="center",
                va="center", fontsize=8, color="0.25", alpha=0.8, zorder=1)


def draw_costmap(ax: Axes, costmap: Costmap, layout=None) -> None:
    """Obstacles black, the lethal (inflated) zone grey, the soft cost shaded; with a
    ``layout``, the rooms' names."""
    cost = costmap.cost
    shade = np.where(np.isfinite(cost), cost - 1.0, np.nan)
    ax.imshow(np.isinf(cost), origin="lower", extent=_extent(costmap), cmap="Greys",
              vmin=0, vmax=2.5)
    ax.imshow(shade, origin="lower", extent=_extent(costmap), cmap="YlOrBr", alpha=0.5,
              vmin=0, vmax=max(float(np.nanmax(shade)), 1e-9))
    ax.imshow(np.ma.masked_where(~costmap.occupied, costmap.occupied), origin="lower",
              extent=_extent(costmap), cmap="gray_r", vmin=0, vmax=1)
    if layout is not None:
        draw_rooms(ax, layout)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")


def plot_costmap(costmap: Costmap, paths: Sequence[tuple[str, np.ndarray]] = (),
                 robot: np.ndarray | None = None, title: str = "", layout=None) -> Figure:
    """The cost map with labelled paths (world ``(n, 2)`` points) and the robot; a label
    starting with ``_`` is left out of the legend (matplotlib's rule)."""
    fig = Figure(figsize=(6, 6))
    ax = fig.add_subplot()
    draw_costmap(ax, costmap, layout)
    for label, xy in paths:
        ax.plot(xy[:, 0], xy[:, 1], lw=2, label=label)
    if robot is not None:
        ax.plot(robot[0], robot[1], "o", color="tab:orange", ms=9, label="robot")
    if paths or robot is not None:
        ax.legend(loc="upper right", fontsize=8)
    ax.set_title(title or f"cost map, {costmap.resolution * 100:.0f} cm cells")
    return fig


def _cell_edges(samples: np.ndarray) -> tuple[float, float]:
    """First and last edge of the cells centred on evenly spaced ``samples``.

    An image spans its cells' edges, so the extent runs half a step beyond the first and
    last sample; a single (or repeated) sample gets a cell 0.02 wide.
    """
    first, last = float(samples[0]), float(samples[-1])
    step = (last - first) / (len(samples) - 1) if len(samples) > 1 else 0.0
    half = abs(step) / 2 if step else 0.01
    return (first - half, last + half) if last >= first else (first + half, last - half)


def plot_dwa_utility(result: DwaResult, title: str = "") -> Figure:
    """The value ``V = w1 H + w2 S + w3 D`` over the velocity grid, like the seed's Fig. 7.

    Unsafe velocities (outside ``V_safe``) are hatched; the chosen one is a star.  Each
    pixel is centred on its ``(v, ω)`` sample, where the hatching and the star are drawn.
    """
    fig = Figure(figsize=(9, 4.0))
    panels = (("value V", result.utility), ("distance D", result.distance),
              ("heading H", result.heading))
    extent = (*_cell_edges(result.w), *_cell_edges(result.v))
    for k, (name, grid) in enumerate(panels):
        ax = fig.add_subplot(1, 3, k + 1)
        image = ax.imshow(grid, origin="lower", extent=extent, aspect="auto", cmap="viridis")
        fig.colorbar(image, ax=ax, shrink=0.8)
        unsafe = np.ma.masked_where(result.safe, np.ones_like(grid))
        ax.contourf(result.w, result.v, unsafe, levels=[0.5, 1.5], colors="none",
                    hatches=["///"])
        if result.command is not None:  # not clipped at the window's edge
            ax.plot(result.command[1], result.command[0], "*", color="red", ms=12,
                    clip_on=False, zorder=5, markeredgecolor="white",
                    label=f"chosen: v {result.command[0]:.2f} m/s, "
                          f"ω {result.command[1]:.2f} rad/s")
            if k == 0:
                ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.22), fontsize=8)
        ax.set_xlabel("ω [rad/s]")
        ax.set_ylabel("v [m/s]")
        ax.set_title(name)
    fig.suptitle(title or "DWA utility over (v, ω); hatched: not in V_safe")
    fig.tight_layout()
    return fig


def plot_parking(results: Sequence[ParkingResult], costmap: Costmap | None = None,
                 title: str = "", layout=None) -> Figure:
    """Parking candidates (grey: rejected, green: feasible), each target (named by its
    task) and the chosen pose, all in the legend; with a ``layout``, the rooms' names."""
    fig = Figure(figsize=(8.5, 6))
    ax = fig.add_subplot()
    if costmap is not None:
        draw_costmap(ax, costmap, layout)
    for k, result in enumerate(results):
        c = result.candidates
        first = k == 0  # one legend entry per kind of marker
        ax.scatter(c[~result.feasible, 0], c[~result.feasible, 1], s=6, color="0.6",
                   label="rejected candidate" if first else None)
        ax.scatter(c[result.feasible, 0], c[result.feasible, 1], s=8, color="tab:green",
                   label="feasible candidate" if first else None)
        ax.plot(result.target.x, result.target.y, "X", ms=10, color=f"C{4 + k}",
                label=f"target: {result.target.task.name.lower()}")
        if result.chosen is not None:
            p = result.chosen
            ax.arrow(p.x, p.y, 0.3 * np.cos(p.theta), 0.3 * np.sin(p.theta), width=0.04,
                     color="tab:red", length_includes_head=True,
                     label="chosen pose (arrow: heading)" if first else None)
    ax.set_aspect("equal")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)  # off the map
    ax.set_title(title or "parking candidates around each target")
    fig.tight_layout()
    return fig


def drive_label(name: str, outcome: NavigationOutcome) -> str:
    """A legend entry saying what a drive was for and how it went: ``"to the person:
    arrived, 3.2 m"``; a drive that started where it had to be says so (``"already in
    place, 0.0 m"``) rather than an unexplained 0.0 m."""
    return f"{name}: {drive_result(outcome)}, {outcome.travelled:.1f} m"


def plot_expansions(costmap: Costmap, rows: Sequence[tuple[str, Sequence[Expansions]]],
                    blocked: np.ndarray | None = None, layout=None) -> Figure:
    """The cells each planner touched, one panel per planner and row (before / after).

    Parameters
    ----------
    costmap
        Drawn underneath.
    rows
        ``(what happened, [Expansions, ...])`` per row, e.g. ``("first plan", [a*, d*,
        doors])`` then ``("doorway blocked", [...])``.
    blocked
        World ``(n, 2)`` points of what blocks the way, drawn as red crosses.
    layout
        For the rooms' names.
    """
    columns = max(len(row) for _, row in rows)
    fig = Figure(figsize=(3.3 * columns, 3.3 * len(rows) + 0.4))
    for r, (what, row) in enumerate(rows):
        for c, found in enumerate(row):
            ax = fig.add_subplot(len(rows), columns, r * columns + c + 1)
            draw_costmap(ax, costmap, layout)
            xy = costmap.cell_centre(found.cells) if found.cells.size else np.zeros((0, 2))
            ax.scatter(xy[:, 0], xy[:, 1], s=1.5 if len(xy) > 200 else 10, marker="s",
                       color="tab:blue", alpha=0.45, linewidths=0, label="cells touched")
            if found.path is not None:
                path = costmap.cell_centre(found.path.cells)
                ax.plot(path[:, 0], path[:, 1], color="tab:red", lw=1.5, label="path")
            if blocked is not None and r > 0:
                ax.plot(blocked[:, 0], blocked[:, 1], "x", color="red", ms=3,
                        label="blocked")
            ax.set_title(f"{found.planner}, {what}:\n{found.cells.size} cells touched",
                         fontsize=9)
            ax.set_xlabel("")
            ax.set_ylabel("")
            ax.tick_params(labelsize=7)
            if r == 0 and c == 0:
                ax.legend(loc="lower left", fontsize=6, markerscale=4)
    fig.tight_layout()
    return fig


def plot_drive(costmap: Costmap, outcomes: Sequence[NavigationOutcome], title: str = "",
               labels: Sequence[str] | None = None, layout=None) -> Figure:
    """Trajectories of navigate outcomes over the cost map, with their end poses.

    Parameters
    ----------
    costmap
        The cost map drawn underneath.
    outcomes
        The drives, in the order they happened.
    title
        Figure title (default ``"driven trajectories"``).
    labels
        One legend entry per outcome, e.g. ``["to the person", "to the shelf"]``.  By
        default each drive is told apart by its number, how it ended and how far it
        went: ``"drive 1: succeeded, 2.0 m"``; :func:`drive_label` words one.
    layout
        The home's layout, for the rooms' names.

    Returns
    -------
    Figure
        The figure, with a legend naming every drive.

    Raises
    ------
    ValueError
        If ``labels`` does not have one entry per outcome.
    """
    if labels is None:
        labels = [f"drive {k}: {o.reason.replace('_', ' ')}, {o.travelled:.1f} m"
                  for k, o in enumerate(outcomes, start=1)]
    elif isinstance(labels, str) or len(labels) != len(outcomes):
        raise ValueError(f"plot_drive needs one label per outcome ({len(outcomes)}), "
                         f"got {labels!r}")
    fig = Figure(figsize=(6, 7))
    ax = fig.add_subplot()
    draw_costmap(ax, costmap, layout)
    for outcome, label in zip(outcomes, labels, strict=True):
        xy = outcome.trajectory
        ax.plot(xy[:, 0], xy[:, 1], lw=2, label=label)
        x, y, yaw = outcome.final_pose
        ax.arrow(x, y, 0.3 * np.cos(yaw), 0.3 * np.sin(yaw), width=0.04, color="tab:red",
                 length_includes_head=True)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=8)  # off the map
    ax.set_title(title or "driven trajectories")
    fig.tight_layout()
    return fig
