"""Drawing a customisation: the baseline plan and the customised plan with the added
steps painted green, as seed 000 does in Figures 6 and 7 ("The green actions in the
customized plan were added by the planner to fulfill the expectations of the
caregivers")."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from carebook.knowledge.customise import Customisation
from carebook.ui.plan_figure import draw_plan, extent, layout, save_figure


def _size(result: Customisation, baseline: bool) -> tuple[float, float]:
    graphs = [result.baseline, result.graph] if baseline else [result.graph]
    widths, heights = [], []
    for graph in graphs:
        width, height = extent(layout(graph)[0])
        widths.append(width)
        heights.append(height)
    return max(6.0, 2.3 * sum(widths)), max(3.0, 1.2 * max(heights))


def draw_customisation(result: Customisation, *, baseline: bool = True) -> Figure:
    """The customised plan, its new steps green; beside it (``baseline``) the old plan.

    Returns the matplotlib figure; nothing is shown or saved.
    """
    columns = 2 if baseline else 1
    widths = [max(1, result.baseline.tree_leaves()), max(1, result.graph.tree_leaves())]
    fig, axes = plt.subplots(1, columns, figsize=_size(result, baseline), squeeze=False,
                             gridspec_kw={"width_ratios": widths[-columns:]})
    if baseline:
        draw_plan(result.baseline, ax=axes[0][0], title=f"(a) {result.protocol}: baseline")
    draw_plan(result.graph, highlight=result.diff.added, ax=axes[0][columns - 1],
              title=f"(b) {result.protocol}: customised (new steps green)")
    return fig


def save_customisation_figure(result: Customisation, path: str | Path, *,
                              baseline: bool = True) -> Path:
    """Draw and save atomically (.svg, .png or .pdf)."""
    return save_figure(lambda: draw_customisation(result, baseline=baseline), path)
