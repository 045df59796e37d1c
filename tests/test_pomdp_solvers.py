"""PBVI's bounds and Bellman residual, the policy graph (Fig. 12), POUCT against PBVI."""

from __future__ import annotations

import json
import random

import numpy as np
import pytest

from carebook.errors import CarebookError
from carebook.pomdp.controller import LORA_COLOURS, controller_agreement, extract_controller
from carebook.pomdp.model import RamcipModel
from carebook.pomdp.online import PouctOptions, online_offline_agreement, pouct_action
from carebook.pomdp.pbvi import PbviOptions, blind_lower_bound, fast_informed_bound, solve_pbvi
from carebook.pomdp.tables import belief_update, build_tables, observation_probability


@pytest.fixture(scope="module")
def model():
    return RamcipModel()


@pytest.fixture(scope="module")
def tables(model):
    return build_tables(model)


@pytest.fixture(scope="module")
def alphas(tables):
    return solve_pbvi(tables, PbviOptions(seed=0))


def _point(model, tables, stage, medication="not_taken"):
    b = np.zeros(tables.n_states)
    b[model.states.index(model.spaces.state(stage, medication))] = 1.0
    return b


def test_bounds_bracket_the_value(tables, alphas):
    blind, _ = blind_lower_bound(tables)
    assert np.max(blind @ tables.b0) < alphas.lower_bound <= alphas.upper_bound
    fib = fast_informed_bound(tables)
    # the upper bound holds at every belief PBVI backed up
    assert np.all(np.max(alphas.beliefs @ fib, axis=1)
                  >= np.max(alphas.beliefs @ alphas.vectors.T, axis=1) - 1e-9)
    assert 0 <= alphas.gap < 0.25 * abs(alphas.upper_bound)


def test_the_lower_bound_is_what_the_policy_earns(tables, alphas):
    """Monte Carlo: the discounted return of the alpha policy from b0 matches V(b0)."""
    rng = np.random.default_rng(7)
    returns = []
    for _ in range(600):
        b, s, g, total = tables.b0, rng.choice(tables.n_states, p=tables.b0), 1.0, 0.0
        for _ in range(80):
            a = alphas.action(b)
            total += g * tables.R[a, s]
            g *= tables.discount
            s = rng.choice(tables.n_states, p=tables.T[a, s])
            k = 0 if rng.random() < tables.O[a, s, 0] else 1
            b = belief_update(tables, b, a, k)
        returns.append(total)
    error = np.std(returns) / np.sqrt(len(returns))
    assert abs(np.mean(returns) - alphas.lower_bound) < 4 * error + 0.5


def test_bellman_residual_is_small_on_the_belief_set(tables, alphas):
    """One exact backup by hand at each belief of B changes V(b) little."""
    residuals = []
    for b in alphas.beliefs[:: max(1, len(alphas.beliefs) // 40)]:
        q = []
        for a in range(len(tables.action_names)):
            probs = observation_probability(tables, b, a)
            future = sum(probs[k] * alphas.value(belief_update(tables, b, a, k))
                         for k in (0, 1) if probs[k] > 1e-12)
            q.append(b @ tables.R[a] + tables.discount * future)
        residuals.append(max(q) - alphas.value(b))
    assert max(np.abs(residuals)) < 0.5
    assert np.median(np.abs(residuals)) < 0.05


def test_pbvi_is_deterministic_per_seed(tables, alphas):
    again = solve_pbvi(tables, PbviOptions(seed=0))
    assert np.array_equal(again.vectors, alphas.vectors)
    assert np.array_equal(again.actions, alphas.actions)


def test_offline_policy_takes_table_1s_actions_where_the_stage_is_sure(model, tables, alphas):
    expected = {"L1": "Perc1", "H1": "Act1", "M1": "Com1", "L2": "Perc2", "H3": "Act3",
                "H4": "Act4", "H5": "Act5", "M2": "Com2", "H6": "Act6", "H7": "Act7",
                "L0": "Monitor"}
    for stage, action in expected.items():
        chosen = tables.action_names[alphas.action(_point(model, tables, stage))]
        assert chosen == action, stage
    # at the call decision, certain it was not taken: call; certain it was: do not
    assert tables.action_names[alphas.action(_point(model, tables, "M3"))] == "Dial1"
    taken = _point(model, tables, "M3", "taken_now")
    assert tables.action_names[alphas.action(taken)] == "Act6"
    # at the shelf decision, certain it was taken before: stop and monitor
    before = _point(model, tables, "H2", "taken_before")
    assert tables.action_names[alphas.action(before)] == "Monitor"
    fault = np.zeros(tables.n_states)
    fault[model.states.index(model.spaces.state("H4", "not_taken", True))] = 1.0
    assert tables.action_names[alphas.action(fault)] == "SysRes"


def test_controller_follows_figure_12(tables, alphas):
    controller = extract_controller(tables, alphas)
    start = controller.nodes[controller.start]
    assert (start.state, start.action, start.level) == ("S{L-1}", "Perc1", "low")
    # along the success / "not yet" edges the nominal path of Fig. 12
    path, node = [], controller.start
    answers = {"Com1": "w2", "Com2": "w2", "Perc3": "w1"}
    while node is not None and len(path) < 30:
        n = controller.nodes[node]
        path.append(n.action)
        if n.terminal:
            break
        node = controller.next(node, f"{n.action}_{answers.get(n.action, 'w1')}")
    # (the policy may look twice: consecutive repeats collapse)
    collapsed = [a for i, a in enumerate(path) if i == 0 or path[i - 1] != a]
    assert collapsed == ["Perc1", "Act1", "Com1", "Act2", "Perc2", "Act3", "Act4", "Act5",
                    "Com2", "Perc3", "Act6", "Act7", "Monitor"]
    # each node's action is its vector's, and each edge goes to the vector that
    # dominates at the updated belief
    for node_id, n in controller.nodes.items():
        b = controller.beliefs[node_id]
        assert tables.action_names[alphas.action(b)] == n.action
    for (src, obs), dst in controller.edges.items():
        a = tables.action_index(controller.nodes[src].action)
        k = int(obs[-1]) - 1
        after = belief_update(tables, controller.beliefs[src], a, k)
        assert alphas.best(after) == controller.nodes[dst].vector
    assert any(n.state == "S{H-0}" and n.action == "SysRes" for n in controller.nodes.values())
    dot = controller.to_dot()
    assert "doublecircle" in dot and LORA_COLOURS["high"] in dot and "Act2_ω1" in dot
    assert controller.to_json()["start"] == controller.start


def test_controller_reproduces_the_offline_policy(tables, alphas):
    controller = extract_controller(tables, alphas)
    agreement = controller_agreement(tables, alphas, controller, episodes=150, seed=3)
    assert agreement.steps > 150 * 5
    assert agreement.rate > 0.85


def test_pouct_is_seeded_and_takes_the_clear_actions(model, tables):
    options = PouctOptions(num_sims=300, seed=4)
    held = _point(model, tables, "H7")
    assert pouct_action(model, held, options) == "Act7"
    assert pouct_action(model, tables.b0, options) == pouct_action(model, tables.b0, options)


def test_pouct_simulations_stop_where_the_scenario_ends(model, tables):
    """One step from the end (``S{H-7}``, holding the box at the shelf), a simulation
    draws a step or two, not ``max_depth`` of them: the black box ends it at ``S{L-0}``."""
    from carebook.pomdp.online import make_pouct

    options = PouctOptions(num_sims=200, seed=2)
    held = _point(model, tables, "H7")
    agent = model.agent(options.seed, {s: float(p) for s, p in zip(model.states, held,
                                                                  strict=True) if p > 0},
                        generative=True)
    box, calls = agent.generative_model, []
    draw = box.sample
    box.sample = lambda s, a: calls.append(s.stage) or draw(s, a)
    assert make_pouct(model, agent, options).plan(agent).name == "Act7"
    assert len(calls) < 6 * options.num_sims < options.max_depth * options.num_sims
    assert agent.tree[model.spaces.action("Act7")].value > 0  # the scenario resolved


def test_online_and_offline_agree_often(model, tables, alphas):
    agreement = online_offline_agreement(model, tables, alphas, samples=8,
                                         options=PouctOptions(num_sims=400), seed=1)
    assert agreement.beliefs == 8
    assert sum(n for _, n in agreement.by_stage.values()) == 8
    assert agreement.rate >= 0.25  # POUCT's noise at 400 simulations (see the benchmark)


def test_vectors_and_graph_are_saved_and_read_back(tmp_path, model, tables, alphas):
    path = alphas.save(tmp_path / "ramcip.npz")
    again = type(alphas).load(path)
    assert np.array_equal(again.vectors, alphas.vectors)
    assert again.action_names == alphas.action_names and again.gap == alphas.gap
    # pomdp-py's own alpha-vector planner gives the same action
    agent = model.agent(0)
    assert alphas.policy(model).plan(agent).name == tables.action_names[alphas.action(
        tables.b0)]
    controller = extract_controller(tables, alphas)
    dot = controller.save(tmp_path / "policy.dot").read_text(encoding="utf-8")
    assert dot.startswith("digraph policy") and dot.count(" -> ") == len(controller.edges)
    data = json.loads(controller.save(tmp_path / "policy.json").read_text(encoding="utf-8"))
    assert len(data["nodes"]) == len(controller) and data["start"] == controller.start
    with pytest.raises(CarebookError, match=r"\.dot or \.json"):
        controller.save(tmp_path / "policy.png")
    assert not (tmp_path / "policy.png").exists()


def test_pouct_draws_from_no_global_generator(model, tables):
    options = PouctOptions(num_sims=200, seed=9)
    random.seed(1)
    first = pouct_action(model, tables.b0, options)
    random.seed(2)
    assert pouct_action(model, tables.b0, options) == first
