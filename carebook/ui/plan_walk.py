"""A live plan tree: step through one execution of a plan, node by node.

The widget shows the plan graph with the node being executed outlined and the way taken
so far in red, and under it the step in the caregiver's words (the wording of
:mod:`carebook.planner.wording`).  A play button and a slider move through the steps.
Seed 000's robot dispatches a plan this way, branching on what it observes
("A Knowledge-engineering-enhanced AI planner"); DESIGN: "a live widget that highlights
the node being executed".
"""

from __future__ import annotations

import io

import ipywidgets as widgets
import matplotlib.pyplot as plt
from IPython.display import display

from carebook.pddl import Domain
from carebook.planner import Execution, PlanGraph
from carebook.planner.wording import Wording
from carebook.ui.plan_figure import draw_plan


class PlanWalk:
    """Step through ``execution`` of ``graph``; display the instance in a notebook.

    Parameters
    ----------
    graph
        The plan.
    execution
        One run of it (:func:`carebook.planner.execute`).
    domain
        The plan's domain, for the plain-language captions.
    title
        Figure title.
    interval
        Milliseconds per step when playing.
    """

    def __init__(self, graph: PlanGraph, execution: Execution, domain: Domain, *,
                 title: str | None = None, interval: int = 1500,
                 wording: Wording | None = None) -> None:
        if not execution.steps:
            raise ValueError("the execution has no steps to walk through")
        self.graph, self.execution, self.domain = graph, execution, domain
        self.title = title
        self.wording = wording or Wording.load()
        last = len(execution.steps) - 1
        self.slider = widgets.IntSlider(value=0, min=0, max=last, description="step")
        self.play = widgets.Play(value=0, min=0, max=last, interval=interval)
        widgets.jslink((self.play, "value"), (self.slider, "value"))
        self.caption = widgets.HTML()
        self.picture = widgets.Image(format="png")
        self.slider.observe(lambda change: self.show(change["new"]), names="value")
        self.widget = widgets.VBox([widgets.HBox([self.play, self.slider]), self.caption,
                                    self.picture])
        self.show(0)

    def _checked(self, index: object) -> int:
        last = len(self.execution.steps) - 1
        if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index <= last:
            raise ValueError(f"step {index!r} does not exist: this run has steps 0 to "
                             f"{last} (0-based)")
        return index

    def describe(self, index: int) -> str:
        """The step in plain language: what the robot does and, if it checks, what it sees.

        Raises
        ------
        ValueError
            If ``index`` is not a step of the run (0 to the number of steps - 1).
        """
        index = self._checked(index)
        step = self.execution.steps[index]
        node = self.graph.nodes[step.node]
        text = self.wording.action(node, self.domain)
        if step.observed is not None:
            seen = self.wording.observation(str(node.observe), step.observed, self.domain)
            text += f" It finds that {seen}."
        if index == len(self.execution.steps) - 1:
            text += " Done." if self.execution.reached_goal else f" ({self.execution.problem})"
        return f"{index + 1}. {text}"

    def show(self, index: int) -> None:
        """Draw the plan at step ``index`` (0-based), update the caption, move the slider.

        Raises
        ------
        ValueError
            If ``index`` is not a step of the run (0 to the number of steps - 1).
        """
        index = self._checked(index)
        if self.slider.value != index:
            self.slider.value = index  # the slider's observer draws the step
            return
        steps = self.execution.steps
        self.caption.value = f"<b>{self.describe(index)}</b>"
        fig = draw_plan(self.graph, current=steps[index].node,
                        trail=[s.node for s in steps[:index]], title=self.title)
        png = io.BytesIO()
        fig.savefig(png, format="png", dpi=90)
        plt.close(fig)
        self.picture.value = png.getvalue()

    def _ipython_display_(self) -> None:
        display(self.widget)
