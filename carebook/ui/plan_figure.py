"""Drawing a plan graph with matplotlib (seed 000, Figures 6 and 7).

Sensing nodes are drawn as rounded amber boxes with two labelled out-edges (yes / no),
other actions as blue boxes, the goal as green terminals; ``highlight`` paints chosen
nodes green, as the seed paints the steps a caregiver's customisation added, and
``current`` outlines the node being executed, with ``trail`` (the nodes executed before
it) and the edges between them drawn in red (the live view, :mod:`carebook.ui.plan_walk`).
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Collection, Sequence
from itertools import pairwise
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from carebook.atomic import atomic_path
from carebook.errors import CarebookError
from carebook.planner.graph import GOAL, PlanGraph

SENSING_COLOUR = "#ffe8a8"
ACTION_COLOUR = "#d6e6fb"
ADDED_COLOUR = "#9be39b"
GOAL_COLOUR = "#3a9d3a"
WALK_COLOUR = "#d62728"


def layout(graph: PlanGraph) -> tuple[dict[str, tuple[float, float]], list[tuple]]:
    """Tidy tree positions for the graph's nodes, plus one goal terminal per goal edge.

    Returns
    -------
    positions
        Node id (or ``"goal#k"``) -> (x, y); y is minus the depth of first visit.
    edges
        ``(source, target, label)`` with label ``"yes"``, ``"no"`` or ``""``.
    """
    positions: dict[str, tuple[float, float]] = {}
    edges: list[tuple[str, str, str]] = []
    next_leaf = [0.0]

    def place(node_id: str, depth: int) -> float:
        if node_id in positions:
            return positions[node_id][0]
        node = graph.nodes[node_id]
        xs = []
        for value, child in node.successors():
            label = "" if value is None else ("yes" if value else "no")
            if child == GOAL:
                terminal = f"goal#{len(edges)}"
                positions[terminal] = (next_leaf[0], -(depth + 1))
                next_leaf[0] += 1
                xs.append(positions[terminal][0])
                edges.append((node_id, terminal, label))
            else:
                xs.append(place(child, depth + 1))
                edges.append((node_id, child, label))
        positions[node_id] = (sum(xs) / len(xs), -depth)
        return positions[node_id][0]

    if graph.solved and graph.root not in (None, GOAL):
        place(str(graph.root), 0)
    return positions, edges


def extent(positions: dict[str, tuple[float, float]]) -> tuple[float, float]:
    """``(width, height)`` of a :func:`layout` in grid cells (at least one each)."""
    width = max((x for x, _ in positions.values()), default=0) + 1
    height = -min((y for _, y in positions.values()), default=0) + 1
    return width, height


def draw_plan(graph: PlanGraph, *, highlight: Collection[str] = (), current: str | None = None,
              trail: Sequence[str] = (), title: str | None = None, ax=None) -> Figure:
    """Draw ``graph``; returns the matplotlib figure (nothing is shown or saved)."""
    positions, edges = layout(graph)
    walked = list(trail) + ([current] if current else [])
    walked_edges = set(pairwise(walked))
    width, height = extent(positions)
    if ax is None:
        fig, ax = plt.subplots(figsize=(max(6.0, 2.6 * width), max(3.0, 1.25 * height)))
    else:
        fig = ax.figure
    for source, target, label in edges:
        (x0, y0), (x1, y1) = positions[source], positions[target]
        on_walk = (source, target) in walked_edges
        ax.annotate("", xy=(x1, y1 + 0.22), xytext=(x0, y0 - 0.22),
                    arrowprops={"arrowstyle": "->", "color": WALK_COLOUR if on_walk
                                else "#555555", "lw": 2.2 if on_walk else 1.0})
        if label:
            ax.text((x0 + x1) / 2, (y0 + y1) / 2, label, fontsize=8, ha="center",
                    va="center", color="#333333",
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none"})
    for node_id, (x, y) in positions.items():
        if node_id.startswith("goal#"):
            ax.text(x, y, "goal", ha="center", va="center", fontsize=8, color="white",
                    bbox={"boxstyle": "circle,pad=0.3", "fc": GOAL_COLOUR, "ec": "none"})
            continue
        node = graph.nodes[node_id]
        colour = ADDED_COLOUR if node_id in highlight else (
            SENSING_COLOUR if node.is_sensing else ACTION_COLOUR)
        text = "\n".join(textwrap.wrap(node.action.replace("_", " "), 22))
        if node.is_sensing:
            text += f"\n? {node.observe}"
        outline = 3.0 if node_id == current else (1.6 if node_id in walked else 0.8)
        ax.text(x, y, text, ha="center", va="center", fontsize=7.5,
                bbox={"boxstyle": "round,pad=0.35", "fc": colour, "lw": outline,
                      "ec": WALK_COLOUR if node_id in walked else "#666666"})
    ax.set_xlim(-0.7, width - 0.3)
    ax.set_ylim(-height + 0.4, 0.6)
    ax.axis("off")
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return fig


def save_plan_figure(graph: PlanGraph, path: str | Path, **draw_options) -> Path:
    """Draw ``graph`` and save it (format from the suffix: .svg, .png, .pdf) atomically."""
    return save_figure(lambda: draw_plan(graph, **draw_options), path)


def save_figure(draw: Callable[[], Figure], path: str | Path) -> Path:
    """Save the figure ``draw()`` makes to ``path`` atomically, then close it.

    The suffix (.svg, .png or .pdf) gives the format and is checked before drawing.

    Raises
    ------
    CarebookError
        For another suffix, or a place that cannot be written.
    """
    target = Path(path)
    if target.suffix.lower() not in {".svg", ".png", ".pdf"}:
        raise CarebookError(f"{target}: a figure must end in .svg, .png or .pdf")
    fig = draw()
    try:
        with atomic_path(target) as temporary:
            fig.savefig(temporary, format=target.suffix.lstrip(".").lower())
    finally:
        plt.close(fig)
    return target
