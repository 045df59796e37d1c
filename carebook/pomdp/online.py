"""Online planning with pomdp-py's POUCT (Silver & Veness 2010) on the RAMCIP POMDP.

POUCT grows a search tree from the agent's current belief by Monte-Carlo simulations
through the pomdp-py models of :mod:`carebook.pomdp.model` (UCB1 over actions, a
rollout at the leaves).  It is the online counterpart of the offline alpha vectors of
:mod:`carebook.pomdp.pbvi`; :func:`online_offline_agreement` says how often the two
choose the same action on the same beliefs.  Seeded: every generator the search draws
from (belief sampling, transitions, observations, rollouts) is a seeded
``random.Random`` of the agent.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pomdp_py

from carebook.pomdp.model import RamcipModel
from carebook.pomdp.pbvi import AlphaVectors
from carebook.pomdp.tables import PomdpTables, stage_marginal


@dataclass(frozen=True)
class PouctOptions:
    """POUCT's knobs (pomdp-py's names)."""

    num_sims: int = 1000  # [simulations] per decision
    #: [steps] of the search tree and rollouts (Table 1's chain is ~15, retries on top);
    #: a simulation that reaches S{L-0} stops there (RamcipBlackbox's macro step)
    max_depth: int = 30
    exploration_const: float = 30.0  # UCB1's c, between the action gaps (~5) and the rewards (±50)
    seed: int = 0


def make_pouct(model: RamcipModel, agent: pomdp_py.Agent,
               options: PouctOptions | None = None) -> pomdp_py.POUCT:
    """A POUCT planner for ``agent`` (its rollout policy is the agent's policy model)."""
    options = options or PouctOptions()
    return pomdp_py.POUCT(max_depth=options.max_depth, discount_factor=model.params.discount,
                          num_sims=options.num_sims,
                          exploration_const=options.exploration_const,
                          rollout_policy=agent.policy_model)


def pouct_action(model: RamcipModel, belief: np.ndarray, options: PouctOptions | None = None
                 ) -> str:
    """POUCT's action at ``belief`` (an array over ``model.states``), from a fresh tree."""
    options = options or PouctOptions()
    agent = model.agent(options.seed, {s: float(p) for s, p in zip(model.states, belief,
                                                                  strict=True) if p > 0},
                        generative=True)
    return make_pouct(model, agent, options).plan(agent).name


@dataclass(frozen=True)
class Agreement:
    """On ``beliefs`` sampled beliefs, how often POUCT chose the offline action."""

    beliefs: int
    agree: int
    by_stage: dict[str, tuple[int, int]]  # most likely stage -> (agree, beliefs)

    @property
    def rate(self) -> float:
        return self.agree / self.beliefs if self.beliefs else 1.0


def online_offline_agreement(model: RamcipModel, tables: PomdpTables, alphas: AlphaVectors,
                             *, samples: int = 30, options: PouctOptions | None = None,
                             seed: int = 0) -> Agreement:
    """Compare POUCT and the alpha vectors on beliefs drawn from the offline belief set."""
    options = options or PouctOptions()
    rng = np.random.default_rng(seed)
    picks = rng.choice(len(alphas.beliefs), size=min(samples, len(alphas.beliefs)),
                       replace=False)
    agree = 0
    by_stage: dict[str, tuple[int, int]] = {}
    for i, pick in enumerate(sorted(picks.tolist())):
        belief = alphas.beliefs[pick]
        online = pouct_action(model, belief, PouctOptions(options.num_sims, options.max_depth,
                                                          options.exploration_const,
                                                          options.seed + i))
        same = online == tables.action_names[alphas.action(belief)]
        agree += same
        marginal = stage_marginal(tables, belief)
        stage = max(marginal, key=marginal.__getitem__)
        a, n = by_stage.get(stage, (0, 0))
        by_stage[stage] = (a + same, n + 1)
    return Agreement(len(picks), agree, by_stage)
