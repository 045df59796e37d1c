"""Drawing a plan graph with matplotlib (seed 000, Figures 6 and 7).

Sensing nodes are drawn as rounded amber boxes with two labelled out-edges (yes / no),
other actions as blue boxes, the goal as green terminals; ``highlight`` paints chosen
nodes green, as the seed paints the steps a caregiver's customisation added, and
``current`` outlines the node being executed, with ``trail`` (the nodes executed before
it) and the edges between them drawn in red (the live view, :mod:`carebook.ui.plan_walk`).
"""

from __future__ import annotations

import html
import io
import textwrap
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass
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
MAX_INCHES = 10.0  # a drawing at most this wide: 1000 px at matplotlib's default 100 dpi
MAX_WIDTH = 900  # [px] an SVG plan picture on screen, at most (JupyterLab's output ~1000)
MAX_HEIGHT = 700  # [px] the live plan walk's picture at most this tall: late steps in sight


def layout(graph: PlanGraph) -> tuple[dict[str, tuple[float, float]], list[tuple]]:
    """Tidy tree positions for the graph's nodes, plus one goal terminal per goal edge.

    A step shared by several branches is placed once its last parent is reached (one row
    below the deepest of them), as the leftmost child of that parent, so the edges coming
    in from the branches drawn before it do not cross the ones in between.

    Returns
    -------
    positions
        Node id (or ``"goal#k"``) -> (x, y); y is minus the node's depth.
    edges
        ``(source, target, label)`` with label ``"yes"``, ``"no"`` or ``""``.
    """
    positions: dict[str, tuple[float, float]] = {}
    edges: list[tuple[str, str, str]] = []
    next_leaf = [0.0]
    waiting = {node.id: 0 for node in graph.walk()}  # edges in, not yet walked
    for node in graph.walk():
        for _, child in node.successors():
            if child != GOAL:
                waiting[child] += 1
    deepest: dict[str, int] = {}  # the deepest parent reached so far

    def place(node_id: str, depth: int) -> float | None:
        deepest[node_id] = max(deepest.get(node_id, -1), depth - 1)
        waiting[node_id] -= 1
        if waiting[node_id] > 0:
            return None  # placed when its last parent is reached
        depth = max(depth, deepest[node_id] + 1)
        node = graph.nodes[node_id]
        successors = sorted(enumerate(node.successors()), key=lambda s: not (
            s[1][1] != GOAL and s[1][1] in deepest and waiting.get(s[1][1], 0) == 1))
        placed: list[tuple[int, float | None, str, str]] = []
        for order, (value, child) in successors:
            label = "" if value is None else ("yes" if value else "no")
            if child == GOAL:
                terminal = f"goal#{sum(k.startswith('goal#') for k in positions)}"
                positions[terminal] = (next_leaf[0], -(depth + 1))
                next_leaf[0] += 1
                placed.append((order, positions[terminal][0], terminal, label))
            else:
                placed.append((order, place(child, depth + 1), child, label))
        for _, _, target, label in sorted(placed):
            edges.append((node_id, target, label))
        xs = [x for _, x, _, _ in placed if x is not None]
        if not xs:  # every child waits for another parent
            xs = [next_leaf[0]]
            next_leaf[0] += 1
        positions[node_id] = (sum(xs) / len(xs), -depth)
        return positions[node_id][0]

    if graph.solved and graph.root not in (None, GOAL):
        waiting[str(graph.root)] += 1
        place(str(graph.root), 0)
    return positions, edges


def crossings(positions: dict[str, tuple[float, float]], edges: list[tuple]) -> int:
    """How many pairs of drawn edges (straight segments) cross, of a :func:`layout`."""
    def turn(a, b, c) -> float:
        return (c[1] - a[1]) * (b[0] - a[0]) - (b[1] - a[1]) * (c[0] - a[0])

    segments = [(positions[s], positions[t]) for s, t, _ in edges]
    count = 0
    for i, (a, b) in enumerate(segments):
        for c, d in segments[i + 1:]:
            if len({a, b, c, d}) == 4 and turn(a, b, c) * turn(a, b, d) < 0 \
                    and turn(c, d, a) * turn(c, d, b) < 0:
                count += 1
    return count


def extent(positions: dict[str, tuple[float, float]]) -> tuple[float, float]:
    """``(width, height)`` of a :func:`layout` in grid cells (at least one each)."""
    width = max((x for x, _ in positions.values()), default=0) + 1
    height = -min((y for _, y in positions.values()), default=0) + 1
    return width, height


def draw_plan(graph: PlanGraph, *, highlight: Collection[str] = (), current: str | None = None,
              trail: Sequence[str] = (), title: str | None = None, ax=None,
              labels: dict[str, str] | None = None) -> Figure:
    """Draw ``graph``; returns the matplotlib figure (nothing is shown or saved).

    ``labels`` (node id -> text, e.g. :meth:`~carebook.planner.wording.Wording.labels`)
    replaces the grounded actions in the boxes; each box's text carries the gid
    ``plan-node-<id>``, which :func:`plan_picture` uses for the full action's tooltip.
    """
    positions, edges = layout(graph)
    walked = list(trail) + ([current] if current else [])
    walked_edges = set(pairwise(walked))
    width, height = extent(positions)
    if ax is None:
        fig, ax = plt.subplots(figsize=(min(MAX_INCHES, max(6.0, 2.6 * width)),
                                        max(3.0, 1.25 * height)))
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
        if labels is not None and node_id in labels:
            text = "\n".join(line for part in labels[node_id].split("\n")
                             for line in textwrap.wrap(part, 24))
        else:
            text = "\n".join(textwrap.wrap(node.action.replace("_", " "), 22))
            if node.is_sensing:
                text += f"\n? {node.observe}"
        outline = 3.0 if node_id == current else (1.6 if node_id in walked else 0.8)
        ax.text(x, y, text, ha="center", va="center", fontsize=7.5, gid=f"plan-node-{node_id}",
                bbox={"boxstyle": "round,pad=0.35", "fc": colour, "lw": outline,
                      "ec": WALK_COLOUR if node_id in walked else "#666666"})
    ax.set_xlim(-0.7, width - 0.3)
    ax.set_ylim(-height + 0.4, 0.6)
    ax.axis("off")
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return fig


@dataclass(frozen=True)
class PlanPicture:
    """A plan drawing as SVG that scales to the notebook's output width.

    ``svg`` keeps the drawing's size but never grows wider than the output area (at most
    :data:`MAX_WIDTH` px), and each node holds a ``<title>``: hovering a box shows its
    full grounded action.  ``steps`` lists the same, ``(label, action)``
    per node, shown under the picture in a fold-out caption.
    """

    svg: str
    steps: tuple[tuple[str, str], ...]

    @property
    def caption(self) -> str:
        """The steps in text: ``"label: action"``, one per line."""
        return "\n".join(f"{label}: {action}" for label, action in self.steps)

    def __repr__(self) -> str:
        """Where no HTML is shown (a console): the steps, not the SVG's source."""
        return f"a plan picture of {len(self.steps)} steps:\n{self.caption}"

    def _repr_html_(self) -> str:
        items = "".join(f"<li>{html.escape(label)} — <code>{html.escape(action)}</code></li>"
                        for label, action in self.steps)
        return (f"<figure style='margin:0'>{self.svg}<figcaption style='font-size:85%'>"
                f"<details><summary>the steps as PDDL actions (or hover a box)</summary>"
                f"<ol>{items}</ol></details></figcaption></figure>")


def plan_svg(fig: Figure, tooltips: dict[str, str], fit: bool = True) -> str:
    """``fig`` as SVG with a tooltip on each node box; closes the figure.

    ``fit``: inline in a page, the drawing keeps its own size (so every plan's text is
    the same size) unless that is wider than the output area, where it shrinks to the
    area's width (at most :data:`MAX_WIDTH` px); otherwise the figure's own size (for an
    ``<img>``, which its CSS scales down).
    """
    out = io.StringIO()
    try:
        fig.savefig(out, format="svg")
    finally:
        plt.close(fig)
    text = out.getvalue()
    text = text[text.index("<svg"):]
    if fit:
        text = text.replace("<svg ", f'<svg style="max-width:min(100%,{MAX_WIDTH}px);'
                            'height:auto" ', 1)
    for node_id, tip in tooltips.items():
        text = text.replace(f'<g id="plan-node-{node_id}">',
                            f'<g id="plan-node-{node_id}"><title>{html.escape(tip)}</title>', 1)
    return text


def plan_picture(graph: PlanGraph, domain=None, *, wording=None, **draw_options) -> PlanPicture:
    """Draw ``graph`` with short plain labels (given its ``domain``) as a :class:`PlanPicture`.

    Keyword options are those of :func:`draw_plan` (``highlight``, ``current``, ``trail``,
    ``title``).  Without a domain the boxes hold the grounded actions.
    """
    from carebook.planner.wording import Wording

    labels = (wording or Wording.load()).labels(graph, domain) if domain is not None else None
    tips = {node.id: node.action + (f"  ? ({node.observe})" if node.is_sensing else "")
            for node in graph.walk()}
    fig = draw_plan(graph, labels=labels, **draw_options)
    steps = tuple((labels[node.id].replace("\n", " ") if labels else node.id, tips[node.id])
                  for node in graph.walk())
    return PlanPicture(plan_svg(fig, tips), steps)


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
