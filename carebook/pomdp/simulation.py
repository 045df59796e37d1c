"""Seeded medication-intake episodes without the home: tasks whose outcomes are drawn.

Until the executive runs the task layer on the simulated home, :class:`SimulatedTasks`
stands in for it: a pomdp-py ``Environment`` holds the true state (the stage, whether
the person took the medication, a fault), each task call is carried out as its POMDP
action and its outcome is drawn from the same parameter file the decider plans with.
:func:`run_episode` is the executive's loop (``start`` / ``next_task`` / ``observe``)
over any :class:`~carebook.tasks.contract.Decider`, and scores the verdict against the
simulation's ground truth — what seed 001 §6 did against the external camera.

:class:`ScriptDecider` is the baseline: Table 1's script (Fig. 12's nominal path) run
on the face value of every observation, a retry budget and a flag for a verdict.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

import numpy as np

from carebook.pomdp.model import (
    RamcipModel,
    RamcipObservation,
    RamcipObservationModel,
    RamcipState,
    script_action,
)
from carebook.pomdp.task_planner import TaskPlanner
from carebook.tasks.contract import Concluding, Decider, Outcome, Situation, TaskCall, Verdict

#: The medication time the episodes start at, [s] since midnight (20:00).
MEDICATION_TIME = 20 * 3600.0


class SimulatedTasks:
    """Runs task calls on a simulated world drawn from the POMDP (no home, no robot).

    Parameters
    ----------
    model
        The POMDP whose parameters draw the outcomes.
    state
        The true state at the trigger (e.g. ``S{L1}(not_taken)``).
    seed
        Seeds the transitions and the observations.
    """

    def __init__(self, model: RamcipModel, state: RamcipState, seed: int,
                 task_planner: TaskPlanner | None = None):
        rng = random.Random(seed)
        self.model = model
        self.environment = model.environment(state, seed=rng.randrange(2**32))
        self.observations = RamcipObservationModel(model.spaces,
                                                   random.Random(rng.randrange(2**32)))
        self.task_planner = task_planner or TaskPlanner.load(
            actions=[a.name for a in model.actions])
        self.rewards: list[float] = []
        self.states: list[RamcipState] = [state]

    @property
    def state(self) -> RamcipState:
        return self.environment.state

    def run(self, call: TaskCall) -> Outcome:
        """Carry out ``call``: the world moves, the task reports what it observed."""
        name = self.task_planner.action_for(call)
        action = self.model.spaces.action(name)
        self.rewards.append(self.environment.state_transition(action, execute=True))
        observation: RamcipObservation = self.observations.sample(self.state, action)
        spec = self.model.params.actions[name]
        reason = spec.w1 if observation.index == 1 else spec.w2
        self.states.append(self.state)
        return self.task_planner.outcome(name, observation.index, reason)


@dataclass
class EpisodeResult:
    """One seeded episode: the verdict beside the ground truth."""

    seed: int
    verdict: Verdict
    taken: bool  # ground truth: the person took the medication
    calls: list[str] = field(default_factory=list)
    outcomes: list[str] = field(default_factory=list)
    discounted_return: float = 0.0
    resolved: bool = False  # back at monitoring, pill box put away (or taken before: H2 stop)
    true_stages: list[str] = field(default_factory=list)

    @property
    def correct(self) -> bool:
        """The verdict's kind matches the ground truth."""
        return (self.verdict.kind == "medication_taken") == self.taken

    @property
    def steps(self) -> int:
        return len(self.calls)


def initial_state(model: RamcipModel, seed: int, medication: str | None = None
                  ) -> RamcipState:
    """The true state at the trigger: drawn from ``b0`` with ``seed``, or ``medication``."""
    if medication is not None:
        if medication not in ("not_taken", "taken_before"):
            raise ValueError("medication at the trigger is 'not_taken' or 'taken_before'")
        return model.spaces.state("L1", medication)
    b0 = model.initial_belief()
    states = [s for s in model.states if b0[s] > 0]
    return random.Random(seed).choices(states, [b0[s] for s in states])[0]


def run_episode(decider: Decider, model: RamcipModel, seed: int, *,
                medication: str | None = None, max_calls: int = 200) -> EpisodeResult:
    """Run one episode of ``decider`` on simulated tasks, seeded; score its verdict."""
    truth = initial_state(model, seed, medication)
    tasks = SimulatedTasks(model, truth, seed + 1)
    decider.start(Situation("medication", MEDICATION_TIME, "medication time 20:00"))
    calls, outcomes = [], []
    while not decider.done and len(calls) < max_calls:
        call = decider.next_task()
        if call is None:
            break
        outcome = tasks.run(call)
        decider.observe(outcome)
        calls.append(str(call))
        outcomes.append(outcome.symbol)
    verdict = decider.verdict or Verdict("medication_not_taken", "no verdict", None)
    discount = model.params.discount
    ret = float(sum(r * discount**t for t, r in enumerate(tasks.rewards)))
    stages = [s.stage for s in tasks.states]
    resolved = False
    if "L0" in stages and stages.index("L0") > 0:  # the state the scenario ended from
        last = tasks.states[stages.index("L0") - 1]
        resolved = not last.fault and (last.stage == "H7" or (last.stage == "H2"
                                                              and last.taken))
    return EpisodeResult(seed, verdict, tasks.state.taken, calls, outcomes, ret, resolved,
                         stages)


class ScriptDecider(Concluding):
    """The fixed-script baseline: Table 1 in order, observations taken at face value.

    It tracks its stage by believing each report (``w1`` moves on, ``w2`` retries),
    runs ``SysRes`` after ``retries`` failures in a row and gives up after ``retries``
    failed resets; its verdict is a flag — taken if the person said so at the reminder
    or the intake was seen — with belief 1.0 or 0.0.
    """

    def __init__(self, model: RamcipModel | None = None, task_planner: TaskPlanner | None = None,
                 retries: int = 3, max_steps: int = 60):
        self.model = model or RamcipModel()
        self.task_planner = task_planner or TaskPlanner.load(
            actions=[a.name for a in self.model.actions])
        self.retries, self.max_steps = retries, max_steps
        self.start(Situation("medication", MEDICATION_TIME))

    def start(self, situation: Situation) -> None:
        self.stage, self.history, self.failures, self.resets = "L1", [], 0, 0
        self._pending: str | None = None
        self._verdict: Verdict | None = None

    def next_task(self) -> TaskCall | None:
        if self._verdict is not None:
            return None
        if self.stage == "L0" or self.resets > self.retries or len(self.history) >= self.max_steps:
            self._pending = "Monitor"
        elif self.failures >= self.retries:
            self._pending = "SysRes"
        else:
            state = self.model.spaces.state(self.stage, "not_taken")
            self._pending = script_action(self.model.spaces, state, self.history)
        return self.task_planner.task_call(self._pending)

    def observe(self, outcome: Outcome) -> None:
        name, self._pending = self._pending, None
        index = self.task_planner.observation(name, outcome)
        act = self.model.spaces.action(name)
        self.history.append((act, RamcipObservation(name, index)))
        spec = self.model.params.actions[name]
        if name == "Monitor":
            said = {a.name: o.index for a, o in self.history}
            taken = said.get("Perc3") == 1 or (said.get("Com1") == 1 and "Perc3" not in said)
            self._verdict = Verdict("medication_taken" if taken else "medication_not_taken",
                                    "the script's last answer", 1.0 if taken else 0.0)
        elif name == "SysRes":
            self.failures = 0
            if index == 2:
                self.stage = "L0"
            self.resets += 1
        elif self.stage in spec.moves and (index == 1 or spec.p["success"] == 1.0):
            self.stage, self.failures = spec.moves[self.stage], 0
        else:
            self.failures += 1


def accuracy(results: list[EpisodeResult]) -> float:
    """Share of episodes whose verdict matched the ground truth."""
    return float(np.mean([r.correct for r in results])) if results else float("nan")
