"""2D figures of the simulated home: floor plan with a laser scan, the robot's camera.

Plain matplotlib :class:`~matplotlib.figure.Figure` objects (no pyplot state), taking
the home's own results: an :class:`~carebook.home.grid.OccupancyGrid`, a
:class:`~carebook.home.robot.LaserScan`, a :class:`~carebook.home.robot.CameraImage`.
"""

from __future__ import annotations

from matplotlib.figure import Figure

from carebook.home.grid import OccupancyGrid
from carebook.home.robot import CameraImage, LaserScan


def plot_floor_plan(grid: OccupancyGrid, robot_pose: tuple[float, float, float] | None = None,
                    scan: LaserScan | None = None,
                    person: tuple[float, float] | None = None) -> Figure:
    """The occupancy grid seen from above, with the robot, its scan and the person."""
    fig = Figure(figsize=(6, 6))
    ax = fig.add_subplot()
    ny, nx = grid.grid.shape
    x0, y0 = grid.origin
    extent = (x0, x0 + nx * grid.resolution, y0, y0 + ny * grid.resolution)
    ax.imshow(grid.grid, origin="lower", extent=extent, cmap="Greys", vmin=0, vmax=1.5)
    if scan is not None and robot_pose is not None:
        pts = scan.points(robot_pose)
        ax.scatter(pts[:, 0], pts[:, 1], s=2, color="tab:red", label="laser returns")
    if robot_pose is not None:
        ax.plot(*robot_pose[:2], "o", color="tab:orange", ms=10, label="robot")
    if person is not None:
        ax.plot(*person, "o", color="tab:green", ms=10, label="person")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="upper right", fontsize=8)
    return fig


def plot_camera_image(image: CameraImage) -> Figure:
    """The RGB and depth images of one RGB-D frame side by side."""
    fig = Figure(figsize=(9, 3.2))
    left, right = fig.subplots(1, 2)
    left.imshow(image.rgb)
    left.set_title("RGB")
    shown = right.imshow(image.depth, cmap="viridis")
    right.set_title("depth [m]")
    fig.colorbar(shown, ax=right)
    for ax in (left, right):
        ax.axis("off")
    return fig
