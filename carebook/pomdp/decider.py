"""The POMDP decider: RAMCIP's decision maker behind carebook's ``Decider`` contract.

One episode (seed 001 §5, Figure 13): the schedule triggers the medication scenario
(``start``: the belief is ``b0`` at ``S{L-1}``); the policy picks an action, the task
planner turns it into a task call (``next_task``); the task's outcome is the action's
observation, and the belief is updated by Eq. (10) (``observe``).  The episode ends
when the policy sends the robot back to monitoring (``Monitor``); the verdict is the
belief that the person took the medication — "has the user received the medication?"
(§7) answered with a probability, not a flag.

The policy is the offline alpha vectors (PBVI, default) or pomdp-py's POUCT online.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from carebook.pomdp.model import RamcipModel, RamcipObservation
from carebook.pomdp.online import PouctOptions, make_pouct
from carebook.pomdp.pbvi import AlphaVectors, PbviOptions, solve_pbvi
from carebook.pomdp.tables import (
    PomdpTables,
    belief_update,
    build_tables,
    p_fault,
    p_taken,
    stage_marginal,
)
from carebook.pomdp.task_planner import INTERNAL_ERROR, TaskPlanner
from carebook.tasks.contract import Concluding, Outcome, Situation, TaskCall, Verdict

#: The verdicts of the POMDP decider (carebook.tasks.contract.Verdict.kind).
VERDICTS = ("medication_taken", "medication_not_taken")


@dataclass(frozen=True)
class DecisionStep:
    """One step of an episode, for the log and the belief plot."""

    step: int
    action: str
    call: str
    outcome: str
    observation: str
    p_taken: float  # after the update
    stage: str  # the most likely stage after the update
    p_stage: float
    p_fault: float
    reason: str = ""
    diagnostics: bool = False  # the task reported an internal error


class POMDPDecider(Concluding):
    """RAMCIP's POMDP as a :class:`~carebook.tasks.contract.Decider`.

    Parameters
    ----------
    model
        The POMDP (default: ``assets/pomdp/ramcip.yaml``).
    planner
        ``"offline"`` (the alpha vectors, solved once) or ``"online"`` (POUCT per step).
    alphas
        Offline vectors already solved for ``model`` (solved here otherwise).
    pouct
        POUCT's options for ``planner="online"``; its seed is the episode's.
    max_steps
        Actions at most before the decider stops with the verdict it has.
    """

    def __init__(self, model: RamcipModel | None = None, *,
                 planner: Literal["offline", "online"] = "offline",
                 alphas: AlphaVectors | None = None, pouct: PouctOptions | None = None,
                 task_planner: TaskPlanner | None = None, max_steps: int = 60,
                 tables: PomdpTables | None = None):
        if planner not in ("offline", "online"):
            raise ValueError(f"planner must be 'offline' or 'online', not {planner!r}")
        self.model = model or RamcipModel()
        self.tables = tables or build_tables(self.model)
        self.planner = planner
        self.alphas = alphas if alphas is not None or planner == "online" else solve_pbvi(
            self.tables, PbviOptions())
        self.pouct = pouct or PouctOptions()
        self.task_planner = task_planner or TaskPlanner.load(
            actions=[a.name for a in self.model.actions])
        self.max_steps = max_steps
        self.belief = self.tables.b0
        self.history: list[DecisionStep] = []
        self._pending: str | None = None
        self._verdict: Verdict | None = None
        self._agent = None
        self._search = None

    # -- the Decider protocol --------------------------------------------------------
    def start(self, situation: Situation) -> None:
        """Begin at ``b0``: the schedule triggered the scenario (``Ω{Monitor_ω2}``)."""
        self.belief = self.tables.b0
        self.history = []
        self._pending = None
        self._verdict = None
        self.situation = situation
        if self.planner == "online":
            self._agent = self.model.agent(self.pouct.seed, self.model.initial_belief(),
                                          generative=True)
            self._search = make_pouct(self.model, self._agent, self.pouct)

    def next_task(self) -> TaskCall | None:
        """The task of the policy's action at the current belief; ``None`` once done."""
        if self._verdict is not None:
            return None
        if self._pending is None:
            self._pending = self._choose()
        return self.task_planner.task_call(self._pending)

    def observe(self, outcome: Outcome) -> None:
        """Update the belief with the outcome of the last task (Eq. 10)."""
        if self._pending is None:
            raise RuntimeError("observe() without a task: call next_task() first")
        action, self._pending = self._pending, None
        index = self.task_planner.observation(action, outcome)
        a = self.tables.action_index(action)
        self.belief = belief_update(self.tables, self.belief, a, index - 1)
        if self._agent is not None:
            act, obs = self.model.spaces.action(action), RamcipObservation(action, index)
            self._agent.update_history(act, obs)
            self._search.update(self._agent, act, obs)
            self._agent.set_belief(type(self._agent.belief)(
                {s: float(p) for s, p in zip(self.model.states, self.belief, strict=True)
                 if p > 0}, self._agent.belief.rng))
        marginal = stage_marginal(self.tables, self.belief)
        stage = max(marginal, key=marginal.__getitem__)
        self.history.append(DecisionStep(
            len(self.history) + 1, action, str(self.task_planner.task_call(action)),
            outcome.symbol, f"{action}_w{index}", p_taken(self.tables, self.belief), stage,
            marginal[stage], p_fault(self.tables, self.belief), outcome.reason,
            outcome.symbol == INTERNAL_ERROR))
        if action == "Monitor":
            self._finish(self._ending())
        elif len(self.history) >= self.max_steps:
            self._finish(f"stopped after {self.max_steps} actions without returning to "
                         "monitoring")

    # -- helpers ---------------------------------------------------------------------
    @property
    def p_taken(self) -> float:
        """The current belief that the person has taken the medication."""
        return p_taken(self.tables, self.belief)

    def _choose(self) -> str:
        if self.planner == "offline":
            return self.tables.action_names[self.alphas.action(self.belief)]
        return self._search.plan(self._agent).name

    def _ending(self) -> str:
        actions = [s.action for s in self.history]
        if "Act7" in actions and self.history[-2:-1] and self.history[-2].observation == "Act7_w1":
            return "back to monitoring with the pill box on its shelf"
        if self.history[-2:-1] and self.history[-2].action == "Com1":
            return "back to monitoring: the person said the medication was already taken"
        if self.history[-2:-1] and self.history[-2].observation == "SysRes_w2":
            return "back to monitoring: an internal error could not be recovered"
        return "back to monitoring before the scenario was resolved"

    def _finish(self, how: str) -> None:
        p = self.p_taken
        kind = VERDICTS[0] if p >= 0.5 else VERDICTS[1]
        self._verdict = Verdict(kind, f"{how}; belief {p:.2f} that the medication was taken",
                                p)


def observed_path(history: list[DecisionStep]) -> str:
    """``A{Perc1}→Ω{Perc1_ω1} A{Act1}→...``: an episode's action / observation path."""
    return " ".join(f"{s.action}:{s.observation.rsplit('_', 1)[1]}" for s in history)


def belief_trace(history: list[DecisionStep], prior: float) -> np.ndarray:
    """The belief that the medication was taken, before the first step and after each."""
    return np.array([prior, *[s.p_taken for s in history]])
