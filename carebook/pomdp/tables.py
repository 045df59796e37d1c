"""The RAMCIP POMDP as numpy arrays, read off the pomdp-py models, and the belief update.

The offline solver (:mod:`carebook.pomdp.pbvi`) and the controller work on arrays; they
are filled by asking the pomdp-py models of :mod:`carebook.pomdp.model` for every
``probability`` and ``reward`` in the models' fixed orders, so there is one model.

The belief update is §5.1's Equation (10)::

    b'(s') = O(s', a, ω) Σ_s T(s, a, s') b(s) / P(ω | a, b)

with the observation index ``k`` (0 for ``<action>_w1``, 1 for ``<action>_w2``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from carebook.errors import CarebookError
from carebook.pomdp.model import RamcipModel


class ImpossibleObservation(CarebookError, ValueError):  # noqa: N818 -- reads as a sentence
    """An observation the belief gives probability zero (the model cannot explain it)."""


@dataclass(frozen=True)
class PomdpTables:
    """``T[a, s, s']``, ``O[a, s', k]``, ``R[a, s]`` (expected over ``s'``), ``b0[s]``."""

    T: np.ndarray
    O: np.ndarray  # noqa: E741 — the seed's symbol
    R: np.ndarray
    b0: np.ndarray
    discount: float
    state_names: tuple[str, ...]
    action_names: tuple[str, ...]
    taken: np.ndarray  # 1.0 where the state's medication is taken
    fault: np.ndarray  # 1.0 where the robot has an internal error (S{H-0})
    own_action: np.ndarray  # per state, the action Table 1 takes there (SysRes if faulty)
    stages: tuple[str, ...]  # the stage of each state
    levels: tuple[str, ...]  # the LoRA level of each state

    @property
    def n_states(self) -> int:
        return self.T.shape[1]

    def action_index(self, name: str) -> int:
        return self.action_names.index(name)


def build_tables(model: RamcipModel) -> PomdpTables:
    """Fill the arrays from ``model``'s pomdp-py transition, observation and reward models."""
    states, actions = model.states, model.actions
    tm, om, rm = model.transition_model, model.observation_model, model.reward_model
    n, m = len(states), len(actions)
    index = {s: i for i, s in enumerate(states)}
    T = np.zeros((m, n, n))  # noqa: N806 -- the seed's symbols
    O = np.zeros((m, n, 2))  # noqa: E741, N806
    R = np.zeros((m, n))  # noqa: N806
    for ai, a in enumerate(actions):
        for si, s in enumerate(states):
            for s2, p in tm.distribution(s, a):
                T[ai, si, index[s2]] = p
                R[ai, si] += p * rm.reward(s, a, s2)
            O[ai, si, 0] = om.p_w1(s, a)
        O[ai, :, 1] = 1.0 - O[ai, :, 0]
    b0 = np.array([model.initial_belief()[s] for s in states])
    return PomdpTables(T, O, R, b0, model.params.discount, tuple(map(repr, states)),
                       tuple(a.name for a in actions),
                       np.array([1.0 if s.taken else 0.0 for s in states]),
                       np.array([1.0 if s.fault else 0.0 for s in states]),
                       np.array([_own_action(model, s) for s in states]),
                       tuple(s.stage for s in states), tuple(s.level for s in states))


def observation_probability(tables: PomdpTables, belief: np.ndarray, action: int) -> np.ndarray:
    """``P(ω_k | a, b)`` for ``k = 0, 1``."""
    predicted = belief @ tables.T[action]
    return predicted @ tables.O[action]


def belief_update(tables: PomdpTables, belief: np.ndarray, action: int, k: int) -> np.ndarray:
    """Equation (10): the posterior after doing ``action`` and seeing observation ``k``.

    Raises
    ------
    ImpossibleObservation
        If ``P(ω | a, b)`` is zero.
    """
    unnormalised = tables.O[action, :, k] * (belief @ tables.T[action])
    total = unnormalised.sum()
    if total <= 0.0:
        raise ImpossibleObservation(
            f"{tables.action_names[action]}_w{k + 1} cannot be seen from this belief")
    return unnormalised / total


def belief_update_blind(tables: PomdpTables, belief: np.ndarray, action: int,
                        k: int) -> np.ndarray:
    """Equation (10) for an observation that says nothing about the medication: the
    likelihood ``O(s', a, ω)`` averaged over the medication values of each (stage,
    fault), so the stage and the fault are still inferred and the medication is not.

    For a task whose outcome is known to be uninformative about the hidden variable
    (an intake watch that began after the person had been at the table, for instance).

    Raises
    ------
    ImpossibleObservation
        If ``P(ω | a, b)`` is zero.
    """
    likelihood = tables.O[action, :, k]
    flat = likelihood.copy()
    groups: dict[tuple[str, float], list[int]] = {}
    for i, key in enumerate(zip(tables.stages, tables.fault, strict=True)):
        groups.setdefault(key, []).append(i)
    for members in groups.values():
        flat[members] = likelihood[members].mean()
    unnormalised = flat * (belief @ tables.T[action])
    total = unnormalised.sum()
    if total <= 0.0:
        raise ImpossibleObservation(
            f"{tables.action_names[action]}_w{k + 1} cannot be seen from this belief")
    return unnormalised / total


def p_taken(tables: PomdpTables, belief: np.ndarray) -> float:
    """The belief that the person has taken the medication."""
    return float(belief @ tables.taken)


def stage_marginal(tables: PomdpTables, belief: np.ndarray) -> dict[str, float]:
    """The belief summed per stage (fault folded into its stage), in stage order."""
    out: dict[str, float] = {}
    for stage, p in zip(tables.stages, belief, strict=True):
        out[stage] = out.get(stage, 0.0) + float(p)
    return out


def p_fault(tables: PomdpTables, belief: np.ndarray) -> float:
    """The belief that the robot has an internal error (``S{H-0}``)."""
    return float(belief @ tables.fault)


def _own_action(model: RamcipModel, state) -> int:
    """Table 1's action for ``state``: the first that applies there, SysRes if faulty."""
    names = [a.name for a in model.actions]
    if state.fault:
        return names.index("SysRes")
    for i, name in enumerate(names):
        if state.stage in model.params.actions[name].moves:
            return i
    return names.index("Monitor")
