"""RAMCIP's medication-intake POMDP on pomdp-py (seed 001 §5.1, Figure 12, Table 1).

The discrete POMDP ``P = {S, A, Ω, R, T, b0}`` of §5.1:

* **S** — a state is ``(stage, medication, fault)``.  A *stage* is a row of Table 1 (the
  state at which that row's action is taken: ``L1`` look for the user, ``H1`` approach,
  ``M1`` remind, ...), grouped in levels of robot alert (LoRA) High / Medium / Low;
  *medication* is the hidden variable the robot must infer — ``not_taken``,
  ``taken_before`` (on time, before the robot came) or ``taken_now`` (after the robot
  asked) — so the verdict is a belief; *fault* is Table 1's ``S{H-0}``, an internal
  error only ``SysRes`` clears (a faulty state is at level High).
* **A** — Table 1's sixteen actions in their groups (Perc, Act, Com, Dial, Monitor,
  SysRes).  An action changes the stage only where it applies (its ``moves``);
  ``Monitor`` ends the scenario (the robot returns to its parking position, ``L0``).
* **Ω** — Table 1's two observations per action, ``<action>_w1`` / ``<action>_w2``.
* **R** — §5.1's rule as a potential over levels, ``R = φ(level(s')) − φ(level(s))``:
  positive from a higher to a lower LoRA, negative towards a higher one, zero (uniform)
  from medium to medium; plus a step cost, the reward for a resolved scenario and the
  penalties of an action out of its place, a terminated run, an unreported missed dose
  and a needless call.

Every number comes from ``assets/pomdp/ramcip.yaml`` (:mod:`carebook.pomdp.parameters`).
The models follow pomdp-py's own classes: value objects with ``__eq__`` / ``__hash__`` /
``__repr__``, models with ``probability`` / ``sample`` / ``get_all_*``, lists built in a
fixed order.  Each model draws from its own seeded ``random.Random``.
"""
from __future__ import annotations

import bisect
import itertools
import random
from functools import cached_property

import pomdp_py

from carebook.pomdp.parameters import RamcipParameters, load_parameters
from carebook.pomdp.sampling import RamcipPolicyModel, SeededHistogram, draw, script_action
from carebook.pomdp.spaces import (
    TAKEN,
    RamcipAction,
    RamcipObservation,
    RamcipSpaces,
    RamcipState,
)

__all__ = ["REST", "TAKEN", "RamcipAction", "RamcipBlackbox", "RamcipModel", "RamcipObservation",
           "RamcipObservationModel", "RamcipPolicyModel", "RamcipRewardModel", "RamcipSpaces",
           "RamcipState", "RamcipTransitionModel", "SeededHistogram", "script_action"]


class RamcipTransitionModel(pomdp_py.TransitionModel):
    """``T(s' | s, a)``: the applicable action moves the stage (Table 1), may fault."""

    def __init__(self, spaces: RamcipSpaces, rng: random.Random | None = None):
        self.spaces, self.rng = spaces, rng or random.Random(0)
        self._cache: dict[tuple[RamcipState, RamcipAction], list] = {}
        self._draw: dict[tuple[RamcipState, RamcipAction], tuple[tuple, list[float]]] = {}

    def distribution(self, state: RamcipState, action: RamcipAction
                     ) -> list[tuple[RamcipState, float]]:
        """The next states with non-zero probability, in a fixed order."""
        key = (state, action)
        if key not in self._cache:
            self._cache[key] = self._distribution(state, action)
        return self._cache[key]

    def _distribution(self, s: RamcipState, a: RamcipAction) -> list[tuple[RamcipState, float]]:
        sp, params = self.spaces, self.spaces.params
        if s.stage == "L0" or a.name == "Monitor":
            return [(sp.state("L0", s.medication), 1.0)]
        if a.name == "SysRes":
            if not s.fault:
                return [(s, 1.0)]
            p = params.actions["SysRes"].p["recovers"]
            return _merge([(sp.state(s.stage, s.medication), p),
                           (sp.state("L0", s.medication), 1.0 - p)])
        spec = params.actions[a.name]
        if s.fault or s.stage not in spec.moves:
            return [(s, 1.0)]
        fault, success = spec.p["fault"], spec.p["success"]
        moved = sp.state(spec.moves[s.stage], s.medication)
        out = [(sp.state(s.stage, s.medication, True), fault), (s, (1 - fault) * (1 - success))]
        if a.name == "Com2" and s.medication == "not_taken":
            follows = params.person["follows_request"]
            out += [(sp.state(moved.stage, "taken_now"), (1 - fault) * success * follows),
                    (moved, (1 - fault) * success * (1 - follows))]
        else:
            out.append((moved, (1 - fault) * success))
        return _merge(out)

    def probability(self, next_state, state, action):
        return dict(self.distribution(state, action)).get(next_state, 0.0)

    def sample(self, state, action):
        key = (state, action)
        if key not in self._draw:
            states, weights = zip(*self.distribution(state, action), strict=True)
            self._draw[key] = (states, list(itertools.accumulate(weights)))
        states, cumulative = self._draw[key]
        return draw(self.rng, states, cumulative)

    def get_all_states(self):
        return list(self.spaces.states)


class RamcipObservationModel(pomdp_py.ObservationModel):
    """``O(ω | s', a)``: pass/fail reports of Table 1, noisy as the seed's error counts."""

    def __init__(self, spaces: RamcipSpaces, rng: random.Random | None = None):
        self.spaces, self.rng = spaces, rng or random.Random(0)
        self._cache: dict[tuple[RamcipState, RamcipAction], float] = {}

    def p_w1(self, next_state: RamcipState, action: RamcipAction) -> float:
        """``P(<action>_w1 | s', a)``; ``w2`` has the rest."""
        key = (next_state, action)
        if key not in self._cache:
            self._cache[key] = self._p_w1(next_state, action)
        return self._cache[key]

    def _p_w1(self, s: RamcipState, a: RamcipAction) -> float:
        spec = self.spaces.params.actions[a.name]
        if a.name == "Monitor":
            return 1.0  # nothing triggers: the executive starts each scenario
        if a.name == "SysRes":
            return 0.0 if s.stage == "L0" else 1.0
        if s.fault:
            return 0.0
        p = spec.p
        if a.name == "Com1":
            if s.stage != "H2":
                return 0.5  # the robot is not with the person: the answer says nothing
            return p["says_taken"] if s.taken else p["says_taken_if_not"]
        if a.name == "Com2":
            if s.stage != "L3":
                return 0.5
            return {"taken_now": p["accepts_if_taking"], "not_taken": p["accepts_if_not_taking"],
                    "taken_before": p["accepts_if_taken_before"]}[s.medication]
        if a.name == "Perc3":
            if s.stage != "M3":
                return 0.5
            return p["detects_intake"] if s.medication == "taken_now" else p["detects_if_no_intake"]
        return p["report_success"] if s.stage in spec.targets else p["false_success"]

    def probability(self, observation, next_state, action):
        if observation.action != action.name:
            return 0.0
        p1 = self.p_w1(next_state, action)
        return p1 if observation.index == 1 else 1.0 - p1

    def sample(self, next_state, action):
        index = 1 if self.rng.random() < self.p_w1(next_state, action) else 2
        return RamcipObservation(action.name, index)

    def get_all_observations(self):
        return list(self.spaces.observations)


class RamcipRewardModel(pomdp_py.RewardModel):
    """``R(s, a, s')`` after §5.1 (see the module docstring)."""

    def __init__(self, spaces: RamcipSpaces):
        self.spaces = spaces
        self._cache: dict[tuple[RamcipState, RamcipAction, RamcipState], float] = {}

    def reward(self, s: RamcipState, a: RamcipAction, s2: RamcipState) -> float:
        r = self.spaces.params.rewards
        if s.stage == "L0":
            return 0.0 if a.name == "Monitor" else r["step"]
        phi = self.spaces.params.level_reward
        value = r["step"] + phi[s2.level] - phi[s.level]
        if (not s.fault and a.name not in ("Monitor", "SysRes")
                and s.stage not in self.spaces.params.actions[a.name].moves):
            value += r["out_of_place"]
        if s2.stage == "L0":
            if a.name == "Act7" and s.stage == "H7" and not s.fault:
                value += r["resolved"]
            elif a.name == "Monitor" and s.stage == "H2" and not s.fault:
                value += r["resolved"] if s.taken else r["missed_dose_unreported"]
            else:
                value += r["abandoned"]
        elif s.stage == "M3" and s2.stage == "H7" and not s.taken:
            value += r["missed_dose_unreported"]  # the pill box put away, nobody told
        elif s.stage == "M3" and s2.stage == "H6" and s.taken:
            value += r["needless_call"]
        return value

    def probability(self, reward, state, action, next_state):
        return 1.0 if reward == self.reward(state, action, next_state) else 0.0

    def sample(self, state, action, next_state):
        key = (state, action, next_state)
        if key not in self._cache:
            self._cache[key] = self.reward(state, action, next_state)
        return self._cache[key]


class RamcipModel:
    """RAMCIP's POMDP for one parameter set: spaces, models, ``b0``, agents, environments.

    Parameters
    ----------
    params
        The parameters (default: ``assets/pomdp/ramcip.yaml``, its default profile).
    """

    def __init__(self, params: RamcipParameters | None = None):
        self.params = params or load_parameters()
        self.spaces = RamcipSpaces(self.params)
        self.reward_model = RamcipRewardModel(self.spaces)

    @property
    def states(self) -> list[RamcipState]:
        return self.spaces.states

    @property
    def actions(self) -> list[RamcipAction]:
        return self.spaces.actions

    @property
    def observations(self) -> list[RamcipObservation]:
        return self.spaces.observations

    @cached_property
    def transition_model(self) -> RamcipTransitionModel:
        """A shared transition model (its sampling generator is seeded with 0)."""
        return RamcipTransitionModel(self.spaces)

    @cached_property
    def observation_model(self) -> RamcipObservationModel:
        return RamcipObservationModel(self.spaces)

    def initial_belief(self) -> dict[RamcipState, float]:
        """``b0``: the schedule triggered (``Ω{Monitor_ω2}`` → ``S{L-1}``, Fig. 12)."""
        before = self.params.person["taken_before"]
        return {s: (before if s.medication == "taken_before" else 1 - before
                    if s.medication == "not_taken" else 0.0)
                if s.stage == "L1" and not s.fault else 0.0 for s in self.states}

    def agent(self, seed: int = 0, belief: dict[RamcipState, float] | None = None, *,
              generative: bool = False) -> pomdp_py.Agent:
        """A pomdp-py agent with seeded models and a histogram belief (default ``b0``).

        ``generative=True`` gives the agent only the black box ``G(s, a)`` (what POUCT
        samples from, one draw per step); otherwise its transition, observation and
        reward models, as pomdp-py's belief updates need.
        """
        rng = random.Random(seed)
        histogram = SeededHistogram(dict(belief or self.initial_belief()),
                                    random.Random(rng.random()))
        policy = RamcipPolicyModel(self.spaces, random.Random(rng.random()))
        if generative:
            return pomdp_py.Agent(histogram, policy, blackbox_model=RamcipBlackbox(
                self.spaces, random.Random(rng.random())))
        return pomdp_py.Agent(
            histogram, policy,
            RamcipTransitionModel(self.spaces, random.Random(rng.random())),
            RamcipObservationModel(self.spaces, random.Random(rng.random())),
            self.reward_model)

    def environment(self, state: RamcipState, seed: int = 0) -> pomdp_py.Environment:
        """The true world starting in ``state``, with its own seeded transition model."""
        return pomdp_py.Environment(state, RamcipTransitionModel(self.spaces,
                                                                 random.Random(seed)),
                                    self.reward_model)

    def level_of(self, stage: str) -> str:
        return self.params.stages[stage]


def _merge(pairs: list[tuple[RamcipState, float]]) -> list[tuple[RamcipState, float]]:
    """Sum the probabilities of repeated states, drop zeros, keep first-seen order."""
    out: dict[RamcipState, float] = {}
    for state, p in pairs:
        out[state] = out.get(state, 0.0) + p
    return [(s, p) for s, p in out.items() if p > 0.0]


class RamcipBlackbox(pomdp_py.BlackboxModel):
    """``(s', o, r, n) ~ G(s, a)`` in one draw, from the same models (pomdp-py's black box).

    POUCT needs only samples; drawing the joint outcome of ``(s, a)`` from one table
    costs one call per simulated step instead of three.  The tables are lists indexed by
    the state's and the action's positions (no tuple built, no hash computed per draw),
    filled on first use.

    ``S{L-0}`` ends the scenario: it is absorbing and ``Monitor`` holds it at reward 0
    for ever, so its value is exactly 0.  A draw from it is reported as one macro step
    of :data:`REST` steps (pomdp-py's ``n_steps``, the options' mechanism) with reward 0:
    the search and its rollouts stop there instead of simulating ``Monitor`` to
    ``max_depth`` (half of every rollout at depth 30).  :meth:`outcomes` keeps the
    model's one-step outcomes.
    """

    def __init__(self, spaces: RamcipSpaces, rng: random.Random | None = None):
        self.spaces, self.rng = spaces, rng or random.Random(0)
        self._random = self.rng.random
        self._transitions = RamcipTransitionModel(spaces)
        self._observations = RamcipObservationModel(spaces)
        self._rewards = RamcipRewardModel(spaces)
        self._rows: list[list[tuple | None]] = [[None] * len(spaces.actions)
                                                for _ in spaces.states]

    def outcomes(self, state: RamcipState, action: RamcipAction
                 ) -> list[tuple[tuple[RamcipState, RamcipObservation, float, int], float]]:
        """Every ``(s', o, r, 1)`` with its probability, in a fixed order (1: one step)."""
        out = []
        for s2, p in self._transitions.distribution(state, action):
            r = self._rewards.reward(state, action, s2)
            p1 = self._observations.p_w1(s2, action)
            for index, q in ((1, p1), (2, 1.0 - p1)):
                if p * q > 0:
                    out.append(((s2, self.spaces.observation(action, index), r, 1), p * q))
        return out

    def _entry(self, state: RamcipState, action: RamcipAction) -> tuple:
        """``(outcomes, cumulative)``; ``cumulative`` is ``None`` for a sure outcome."""
        pairs = self.outcomes(state, action)
        if state.stage == "L0":  # the scenario is over (class docstring)
            pairs = [((s2, o, 0.0, REST), p) for (s2, o, _, _), p in pairs]
        if len(pairs) == 1:
            return pairs[0][0], None
        cumulative = list(itertools.accumulate(p for _, p in pairs))
        cumulative = [c / cumulative[-1] for c in cumulative[:-1]] + [1.0]
        return [o for o, _ in pairs], cumulative

    def sample(self, state, action):
        row = self._rows[state.index]
        entry = row[action.index]
        if entry is None:
            entry = row[action.index] = self._entry(state, action)
        outcomes, cumulative = entry
        if cumulative is None:
            return outcomes
        return outcomes[bisect.bisect(cumulative, self._random())]


#: pomdp-py ``n_steps`` of the macro step that ends a scenario at ``S{L-0}``: more than
#: any ``max_depth``, so the search and the rollout stop there.
REST = 1 << 20
