"""The RAMCIP POMDP on pomdp-py: distributions sum to one, §5.1's reward signs, Eq. (10)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from carebook.pomdp.model import RamcipModel, RamcipObservation
from carebook.pomdp.parameters import PomdpParameterError, load_parameters
from carebook.pomdp.tables import ImpossibleObservation, belief_update, build_tables, p_taken

LEVEL_RANK = {"low": 0, "medium": 1, "high": 2}


@pytest.fixture(scope="module")
def model():
    return RamcipModel()


def test_spaces_follow_table_1(model):
    assert [a.name for a in model.actions] == [
        "Perc1", "Act1", "Com1", "Act2", "Perc2", "Act3", "Act4", "Act5", "Com2", "Perc3",
        "Dial1", "Act6", "Act7", "Monitor", "SysRes"]
    assert {a.group for a in model.actions} == {"Perc", "Act", "Com", "Dial", "Monitor",
                                                "SysRes"}
    # two observations per action, in action order
    assert [o.name for o in model.observations[:4]] == ["Perc1_w1", "Perc1_w2", "Act1_w1",
                                                       "Act1_w2"]
    levels = {s.stage: s.level for s in model.states if not s.fault}
    assert levels["H3"] == "high" and levels["M2"] == "medium" and levels["L2"] == "low"
    assert all(s.level == "high" for s in model.states if s.fault)  # S{H-0}
    # the same lists every time, and no duplicates
    again = RamcipModel()
    assert again.states == model.states and len(set(model.states)) == len(model.states)


def test_every_transition_distribution_sums_to_one(model):
    tm = model.transition_model
    for s in model.states:
        for a in model.actions:
            total = sum(tm.probability(s2, s, a) for s2 in tm.get_all_states())
            assert math.isclose(total, 1.0, abs_tol=1e-12), (s, a)


def test_every_observation_distribution_sums_to_one(model):
    om = model.observation_model
    for s2 in model.states:
        for a in model.actions:
            probs = [om.probability(o, s2, a) for o in om.get_all_observations()]
            assert math.isclose(sum(probs), 1.0, abs_tol=1e-12), (s2, a)
            # only the action's own two observations can be seen
            assert all(p == 0.0 for o, p in zip(om.get_all_observations(), probs, strict=True)
                       if o.action != a.name)


def test_samples_follow_the_distributions(model):
    agent = model.agent(seed=3)
    s = model.spaces.state("H3", "not_taken")
    grasp = model.spaces.action("Act3")
    draws = [agent.transition_model.sample(s, grasp) for _ in range(4000)]
    moved = sum(d.stage == "H4" for d in draws) / len(draws)
    expected = model.transition_model.probability(model.spaces.state("H4", "not_taken"), s,
                                                  grasp)
    assert abs(moved - expected) < 0.02
    assert {d.stage for d in draws} <= {"H3", "H4"}


def test_rewards_follow_the_level_rules(model):
    """§5.1: + from a higher to a lower LoRA, − towards a higher one, uniform M → M."""
    rm, tm = model.reward_model, model.transition_model
    step = model.params.rewards["step"]
    medium_to_medium = set()
    checked = 0
    for s in model.states:
        if s.stage == "L0":
            continue
        for a in model.actions:
            for s2, _ in tm.distribution(s, a):
                if s2.stage == "L0" or (s.stage == "M3" and s2.stage in ("H6", "H7")):
                    continue  # the scenario's end and the call decision: tested below
                out_of_place = (not s.fault and a.name not in ("Monitor", "SysRes") and
                                s.stage not in model.params.actions[a.name].moves)
                level_part = rm.reward(s, a, s2) - step - (
                    model.params.rewards["out_of_place"] if out_of_place else 0.0)
                down, up = LEVEL_RANK[s.level], LEVEL_RANK[s2.level]
                if up < down:
                    assert level_part > 0, (s, a, s2)
                elif up > down:
                    assert level_part < 0, (s, a, s2)
                elif s.level == s2.level == "medium":
                    medium_to_medium.add(level_part)
                checked += 1
    assert checked > 100
    assert len(medium_to_medium) == 1  # uniform


def test_rewards_of_the_scenarios_end(model):
    rm, sp = model.reward_model, model.spaces
    back = sp.state("L0", "taken_now")
    resolved = rm.reward(sp.state("H7", "taken_now"), sp.action("Act7"), back)
    abandoned = rm.reward(sp.state("H4", "taken_now"), sp.action("Monitor"), back)
    assert resolved > 0 > abandoned
    # stopping after "already taken" pays only if it was taken
    stop = sp.action("Monitor")
    assert rm.reward(sp.state("H2", "taken_before"), stop, sp.state("L0", "taken_before")) > 0
    assert rm.reward(sp.state("H2", "not_taken"), stop, sp.state("L0", "not_taken")) < abandoned
    # calling a relative: needed when not taken, a nuisance when taken
    call, put_away = sp.action("Dial1"), sp.action("Act6")
    assert (rm.reward(sp.state("M3", "not_taken"), call, sp.state("H6", "not_taken"))
            > rm.reward(sp.state("M3", "not_taken"), put_away, sp.state("H7", "not_taken")))
    assert (rm.reward(sp.state("M3", "taken_now"), call, sp.state("H6", "taken_now"))
            < rm.reward(sp.state("M3", "taken_now"), put_away, sp.state("H7", "taken_now")))
    # back at monitoring nothing more happens
    assert rm.reward(back, stop, back) == 0.0
    # an action where Table 1 does not take it costs more than the step
    grasp = sp.action("Act3")
    assert (rm.reward(sp.state("L1", "not_taken"), grasp, sp.state("L1", "not_taken"))
            < model.params.rewards["step"])


def test_belief_update_matches_a_hand_computed_bayes_update(model):
    """Eq. (10) for Com1 (the reminder) from b0, by hand."""
    tables = build_tables(model)
    before = model.params.person["taken_before"]  # 0.60, the middle profile
    says = model.params.actions["Com1"].p
    # at M1 for sure; Com1 moves to H2 and the answer "already taken" is heard
    b = np.zeros(tables.n_states)
    sp = model.spaces
    index = {s: i for i, s in enumerate(model.states)}
    b[index[sp.state("M1", "taken_before")]] = before
    b[index[sp.state("M1", "not_taken")]] = 1 - before
    post = belief_update(tables, b, tables.action_index("Com1"), 0)
    hand = (before * says["says_taken"]) / (before * says["says_taken"]
                                            + (1 - before) * says["says_taken_if_not"])
    assert p_taken(tables, post) == pytest.approx(hand, abs=1e-12)
    assert post[index[sp.state("H2", "taken_before")]] == pytest.approx(hand, abs=1e-12)
    # the same update through pomdp-py's own histogram update
    import pomdp_py

    hist = pomdp_py.Histogram({s: float(p) for s, p in zip(model.states, b, strict=True)})
    updated = pomdp_py.update_histogram_belief(hist, sp.action("Com1"),
                                               RamcipObservation("Com1", 1),
                                               model.observation_model,
                                               model.transition_model)
    assert updated[sp.state("H2", "taken_before")] == pytest.approx(hand, abs=1e-12)


def test_belief_update_of_a_failed_navigation_by_hand(model):
    """Act2 reported a failure: the robot may have parked after all (missed report)."""
    tables = build_tables(model)
    sp = model.spaces
    index = {s: i for i, s in enumerate(model.states)}
    b = np.zeros(tables.n_states)
    b[index[sp.state("H2", "not_taken")]] = 1.0
    spec = model.params.actions["Act2"].p
    post = belief_update(tables, b, tables.action_index("Act2"), 1)
    f, ok = spec["fault"], spec["success"]
    parked = (1 - f) * ok * (1 - spec["report_success"])
    stayed = (1 - f) * (1 - ok) * (1 - spec["false_success"])
    faulty = f * 1.0
    total = parked + stayed + faulty
    assert post[index[sp.state("L2", "not_taken")]] == pytest.approx(parked / total)
    assert post[index[sp.state("H2", "not_taken")]] == pytest.approx(stayed / total)
    assert post[index[sp.state("H2", "not_taken", True)]] == pytest.approx(faulty / total)


def test_an_impossible_observation_is_a_clear_error(model):
    tables = build_tables(model)
    with pytest.raises(ImpossibleObservation, match="Monitor_w2"):
        belief_update(tables, tables.b0, tables.action_index("Monitor"), 1)


def test_tables_match_the_pomdp_py_models(model):
    tables = build_tables(model)
    tm, om = model.transition_model, model.observation_model
    rng = np.random.default_rng(0)
    for _ in range(200):
        si, s2i = rng.integers(len(model.states), size=2).tolist()
        ai = int(rng.integers(len(model.actions)))
        s, s2, a = model.states[si], model.states[s2i], model.actions[ai]
        assert tables.T[ai, si, s2i] == tm.probability(s2, s, a)
        assert tables.O[ai, s2i, 1] == pytest.approx(
            om.probability(RamcipObservation(a.name, 2), s2, a))


def test_parameter_file_errors_name_the_key(tmp_path):
    text = load_parameters().path
    bad = tmp_path / "bad.yaml"
    source = Path(text).read_text(encoding="utf-8")
    bad.write_text(source.replace("value: 0.90, source: \"to calibrate from carebook bench "
                                  "perception (person detection)\"", "value: 1.4, source: x"),
                   encoding="utf-8")
    with pytest.raises(PomdpParameterError, match=r"actions\.Perc1\.success.*\[0, 1\]"):
        load_parameters(bad)
    bad.write_text(source.replace("moves: {H4: H5}", "moves: {H4: H9}"), encoding="utf-8")
    with pytest.raises(PomdpParameterError, match="unknown stage 'H9'"):
        load_parameters(bad)
    bad.write_text(source.replace('source: "ours: the relative answers the call"', ""),
                   encoding="utf-8")
    with pytest.raises(PomdpParameterError, match=r"Dial1\.success.*source"):
        load_parameters(bad)
    with pytest.raises(PomdpParameterError, match="choose from"):
        load_parameters(profile="teen")


def test_every_number_has_a_source():
    params = load_parameters()
    for spec in params.actions.values():
        for key in spec.p:
            assert params.sources[f"actions.{spec.name}.{key}"].strip()
    assert any("84" in s for s in params.sources.values())  # the seed's error counts
    assert any("to calibrate" in s for s in params.sources.values())


def test_profiles_change_the_prior():
    early = RamcipModel(load_parameters(profile="early"))
    late = RamcipModel(load_parameters(profile="late"))
    t_early, t_late = build_tables(early), build_tables(late)
    assert p_taken(t_early, t_early.b0) == pytest.approx(0.85)
    assert p_taken(t_late, t_late.b0) == pytest.approx(0.25)


def test_table_1_rows():
    from carebook.pomdp.parameters import table_1

    rows = table_1(load_parameters())
    assert len(rows) == 15
    assert rows[0] == {"state": "S{L-1}", "level": "low", "action": "A{Perc1}", "group": "Perc",
                       "does": "Robot looks for the user",
                       "w1": "Robot successfully detected the user",
                       "w2": "Robot failed to detect the user"}
    assert [r["state"] for r in rows[-2:]] == ["S{L-0}", "S{H-0}"]
    assert {r["state"] for r in rows if r["level"] == "medium"} == {"S{M-1}", "S{M-2}", "S{M-3}"}


def test_black_box_and_belief_draw_by_their_probabilities(model):
    import random

    from carebook.pomdp.model import RamcipBlackbox
    from carebook.pomdp.sampling import SeededHistogram

    sp = model.spaces
    box = RamcipBlackbox(sp, random.Random(5))
    s, a = sp.state("M2", "not_taken"), sp.action("Com2")
    outcomes = dict(box.outcomes(s, a))
    assert sum(outcomes.values()) == pytest.approx(1.0)
    draws = [box.sample(s, a) for _ in range(6000)]
    for outcome, p in outcomes.items():
        assert abs(draws.count(outcome) / len(draws) - p) < 0.02
    assert all(n == 1 for *_, n in draws)  # one step each
    belief = SeededHistogram(model.initial_belief(), random.Random(1))
    picks = [belief.random().medication for _ in range(4000)]
    assert abs(picks.count("taken_before") / 4000 - 0.6) < 0.03
    assert set(picks) == {"taken_before", "not_taken"}


def test_the_black_box_ends_the_scenario_at_l0(model):
    """``S{L-0}`` is absorbing and worth 0 under Monitor: POUCT's black box reports one
    macro step past any search depth, reward 0, whatever the action; one step short of
    it, the draw is an ordinary step with the model's reward."""
    import random

    from carebook.pomdp.model import REST, RamcipBlackbox

    sp = model.spaces
    box = RamcipBlackbox(sp, random.Random(3))
    for medication in ("not_taken", "taken_before"):
        end = sp.state("L0", medication)
        for action in sp.actions:
            s2, o, r, n = box.sample(end, action)
            assert (s2, r, n) == (end, 0.0, REST) and o.action == action.name
    s, a = sp.state("H7", "not_taken"), sp.action("Act7")
    draws = [box.sample(s, a) for _ in range(300)]
    assert all(n == 1 for *_, n in draws)
    done = [d for d in draws if d[0].stage == "L0"]
    assert done and all(r == model.reward_model.reward(s, a, d[0]) for d, (*_, r, _) in
                        zip(done, done, strict=True))
    # the shared observation objects are the ones the spaces list
    assert sp.observation(a, 2) is model.observations[2 * a.index + 1]
    assert sp.observation(a, 2).name == "Act7_w2"
