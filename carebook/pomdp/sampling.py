"""Sampling helpers for pomdp-py's planners: the rollout policy and a seeded belief.

The rollout policy follows Table 1's script (Fig. 12's nominal path); the histogram
belief draws from its own seeded generator, so POUCT's searches repeat per seed.
"""

from __future__ import annotations

import bisect
import itertools
import random

import pomdp_py

from carebook.pomdp.spaces import RamcipSpaces, RamcipState


class RamcipPolicyModel(pomdp_py.RolloutPolicy):
    """All fifteen actions; rollouts follow Table 1's script from the sampled state.

    A uniform rollout almost never walks Table 1's fifteen-step chain to its reward, so
    a rollout takes the script's action (:func:`script_action`: the state's own action,
    ``Monitor`` at ``S{H-2}`` after "already taken", ``Act6`` instead of the call after
    an intake was seen) with probability ``preferred`` — the domain-knowledge rollout
    of pomdp-py's examples — else a uniform one other than ``Monitor`` (which would end
    the scenario in the middle of the rollout).
    """

    def __init__(self, spaces: RamcipSpaces, rng: random.Random | None = None,
                 preferred: float = 0.95):
        self.spaces, self.rng, self.preferred = spaces, rng or random.Random(0), preferred
        self._random = self.rng.random
        self._actions = tuple(spaces.actions)
        self._explore = [a for a in spaces.actions if a.name != "Monitor"]
        #: per state (its index), the script's action where no history is needed
        self._script = [None if _needs_history(s) else spaces.action(script_action(spaces, s, ()))
                        for s in spaces.states]

    def get_all_actions(self, state=None, history=None):
        return self._actions  # pomdp-py only iterates over them (once per new tree node)

    def sample(self, state):
        return self.rng.choice(self.spaces.actions)

    def rollout(self, state, history=None):
        if self._random() < self.preferred:
            action = self._script[state.index]
            if action is None:
                action = self.spaces.action(script_action(self.spaces, state, history or ()))
            return action
        return self._explore[int(self._random() * len(self._explore))]


def script_action(spaces: RamcipSpaces, state: RamcipState, history) -> str:
    """Table 1's action for ``state`` given the observations so far (Fig. 12's path).

    ``SysRes`` when faulty; at ``S{H-2}`` ``Monitor`` if the last reminder's answer was
    "already taken"; at ``S{M-3}`` the call unless the intake was seen; else the first
    action that applies at the stage (``Monitor`` at ``S{L-0}``).
    """
    if state.fault:
        return "SysRes"
    if state.stage == "H2" and _last_answer(history, "Com1") == 1:
        return "Monitor"
    if state.stage == "M3":
        return "Act6" if _last_answer(history, "Perc3") == 1 else "Dial1"
    return spaces.own_action[state.stage]


def _needs_history(state: RamcipState) -> bool:
    """Whether :func:`script_action` looks at the observations for ``state``."""
    return not state.fault and state.stage in ("H2", "M3")


def _last_answer(history, action: str) -> int | None:
    for a, o in reversed(history):
        if a.name == action:
            return o.index
    return None


class SeededHistogram(pomdp_py.Histogram):
    """A histogram belief whose ``random()`` draws from its own seeded generator."""

    def __init__(self, histogram: dict, rng: random.Random):
        super().__init__(histogram)
        self.rng = rng
        self._states = list(histogram)
        self._cumulative = list(itertools.accumulate(histogram[s] for s in self._states))

    def random(self):
        return draw(self.rng, self._states, self._cumulative)


def draw(rng: random.Random, items: list, cumulative: list[float]):
    """One item drawn with the weights whose running sums are ``cumulative``.

    ``random.choices`` with ``cum_weights`` without its per-call checks: one uniform
    number and a bisection (POUCT draws tens of thousands per decision).
    """
    if len(items) == 1:
        return items[0]
    return items[min(bisect.bisect(cumulative, rng.random() * cumulative[-1]), len(items) - 1)]
