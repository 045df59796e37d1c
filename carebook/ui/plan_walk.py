"""A live plan tree: step through one execution of a plan, node by node.

The widget shows the plan graph with the node being executed outlined and the way taken
so far in red, and under it the step in the caregiver's words (the wording of
:mod:`carebook.planner.wording`).  A play button and a slider move through the steps;
steps are numbered from 1 everywhere -- slider, caption ("Step 2 of 4: ...") and
:meth:`PlanWalk.show` -- as a caregiver counts them.
Seed 000's robot dispatches a plan this way, branching on what it observes
("A Knowledge-engineering-enhanced AI planner"); DESIGN: "a live widget that highlights
the node being executed".
"""

from __future__ import annotations

import html

import ipywidgets as widgets
from IPython.display import display

from carebook.pddl import Domain
from carebook.planner import Execution, PlanGraph
from carebook.planner.wording import Wording
from carebook.ui.plan_figure import MAX_HEIGHT, draw_plan, plan_svg

#: the picture scales down to the output area's width and to a height that keeps the
#: late steps of a tall plan on screen
PICTURE_LAYOUT = {"max_width": "100%", "max_height": f"{MAX_HEIGHT - 100}px",
                  "width": "auto", "height": "auto"}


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
        count = len(execution.steps)
        self.slider = widgets.IntSlider(value=1, min=1, max=count, description="step")
        self.play = widgets.Play(value=1, min=1, max=count, interval=interval)
        widgets.jslink((self.play, "value"), (self.slider, "value"))
        self.caption = widgets.HTML()
        self.action = widgets.HTML()  # the step's full grounded action, under the caption
        self.picture = widgets.Image(format="svg+xml", layout=widgets.Layout(**PICTURE_LAYOUT))
        self.labels = self.wording.labels(graph, domain)
        self.slider.observe(lambda change: self.show(change["new"]), names="value")
        self.widget = widgets.VBox([widgets.HBox([self.play, self.slider]), self.caption,
                                    self.action, self.picture])
        self.show(1)

    def _checked(self, number: object) -> int:
        count = len(self.execution.steps)
        if isinstance(number, bool) or not isinstance(number, int) or not 1 <= number <= count:
            raise ValueError(f"step {number!r} does not exist: this run has steps 1 to "
                             f"{count}")
        return number

    def describe(self, number: int) -> str:
        """Step ``number`` (1 = the first) in plain language: what the robot does and, if
        it checks something, what it sees -- ``"Step 1 of 4: The robot looks for the
        person and goes to them. It finds the person."``.

        Raises
        ------
        ValueError
            If ``number`` is not a step of the run (1 to the number of steps).
        """
        number = self._checked(number)
        steps = self.execution.steps
        step = steps[number - 1]
        node = self.graph.nodes[step.node]
        text = self.wording.action(node, self.domain)
        if step.observed is not None:
            seen = self.wording.observation(str(node.observe), step.observed, self.domain)
            text += f" {seen[:1].upper()}{seen[1:]}."
        if number == len(steps):
            text += " Done." if self.execution.reached_goal else f" ({self.execution.problem})"
        return f"Step {number} of {len(steps)}: {text}"

    def show(self, number: int) -> None:
        """Draw the plan at step ``number`` (1 = the first), update the caption, move the
        slider.

        Raises
        ------
        ValueError
            If ``number`` is not a step of the run (1 to the number of steps).
        """
        number = self._checked(number)
        if self.slider.value != number:
            self.slider.value = number  # the slider's observer draws the step
            return
        steps = self.execution.steps
        node = self.graph.nodes[steps[number - 1].node]
        self.caption.value = f"<b>{html.escape(self.describe(number), quote=False)}</b>"
        self.action.value = f"<small>PDDL: <code>{html.escape(node.action)}</code></small>"
        fig = draw_plan(self.graph, current=node.id, labels=self.labels,
                        trail=[s.node for s in steps[:number - 1]], title=self.title)
        self.picture.value = plan_svg(fig, {}, fit=False).encode("utf-8")

    def _ipython_display_(self) -> None:
        display(self.widget)
