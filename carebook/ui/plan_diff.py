"""Drawing a customisation: the baseline plan and the customised plan with the added
steps painted green, as seed 000 does in Figures 6 and 7 ("The green actions in the
customized plan were added by the planner to fulfill the expectations of the
caregivers")."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from carebook.knowledge.customise import Customisation
from carebook.ui.plan_figure import (
    PlanPicture,
    draw_plan,
    extent,
    layout,
    plan_picture,
    save_figure,
)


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


@dataclass(frozen=True)
class PlanPictures:
    """Plan pictures shown one under the other, each at the output's full width."""

    pictures: tuple[PlanPicture, ...]

    def __repr__(self) -> str:
        return "\n\n".join(repr(p) for p in self.pictures)

    def _repr_html_(self) -> str:
        return "".join(f"<div style='margin-bottom:1em'>{p._repr_html_()}</div>"
                       for p in self.pictures)


def customisation_picture(result: Customisation, *, baseline: bool = True) -> PlanPictures:
    """The customised plan with its new steps green, in short plain labels, and above it
    (``baseline``) the old plan -- SVG pictures that scale to the output width, one under
    the other so neither shrinks to a half; hovering a box shows its PDDL action."""
    pictures = []
    if baseline:
        pictures.append(plan_picture(result.baseline, result.domain, wording=result.wording,
                                     title=f"(a) {result.protocol}: baseline"))
    pictures.append(plan_picture(result.graph, result.domain, wording=result.wording,
                                 highlight=result.diff.added,
                                 title=f"(b) {result.protocol}: customised (new steps green)"))
    return PlanPictures(tuple(pictures))


def save_customisation_figure(result: Customisation, path: str | Path, *,
                              baseline: bool = True) -> Path:
    """Draw and save atomically (.svg, .png or .pdf)."""
    return save_figure(lambda: draw_customisation(result, baseline=baseline), path)
