"""The notebooks' long checks as named helpers (issue 16, item 6): each says in words
what its result does not show, and holds on the results the notebooks compute."""

from __future__ import annotations

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from carebook.skills.manipulation.reaches import FamilyFigures, WeightingComparison
from carebook.skills.navigation import dwa
from carebook.ui.lesson_checks import (
    fig7_breaks,
    label_agreement,
    table1_order_breaks,
    tracking_error,
    v_safe_breaks,
    weighting_breaks,
)

SPACE = (np.linspace(0.0, 0.5, 11), np.linspace(-1.0, 1.0, 21))
WALL = np.c_[np.full(15, 1.0), np.linspace(-0.4, 0.4, 15)]


@pytest.fixture(scope="module")
def polygon() -> np.ndarray:
    """The robot's floor polygon, as notebook 05 reads it from the home."""
    from carebook.home import Home
    from carebook.skills.navigation.home_geometry import robot_footprint

    with Home("default", seed=3, start="19:00") as home:
        return robot_footprint(home.robot)


def _evaluate(wall: np.ndarray, polygon: np.ndarray) -> dwa.DwaResult:
    return dwa.evaluate(np.zeros(3), (0.3, 0.0), np.array([3.0, 0.0]), wall, polygon,
                        window=SPACE)


@pytest.fixture(scope="module")
def fig7(polygon) -> tuple[dwa.DwaResult, dwa.DwaResult]:
    return _evaluate(WALL, polygon), _evaluate(WALL - (0.55, 0.0), polygon)


def test_a_wall_ahead_shows_fig7_and_the_braking_test(fig7) -> None:
    far, near = fig7
    assert fig7_breaks(far) == []
    assert v_safe_breaks(far, near) == []


def test_fig7_breaks_say_what_is_missing(fig7, polygon) -> None:
    far, _ = fig7
    straight_on = dataclasses.replace(far, command=(0.5, 0.0))
    assert fig7_breaks(straight_on) == [
        "the chosen velocity does not turn away from the wall (ω 0.00 rad/s)"]
    open_floor = _evaluate(np.empty((0, 2)), polygon)  # no wall: going straight is best
    broken = fig7_breaks(open_floor)
    assert any("best value" in b for b in broken) and any("does not turn" in b for b in broken)
    assert fig7_breaks(dataclasses.replace(far, command=None))[-1] == (
        "no velocity was chosen: V_safe is empty")


def test_v_safe_breaks_catch_a_wrong_window_or_an_unsafe_choice(fig7) -> None:
    far, near = fig7
    assert v_safe_breaks(near, far) == [
        f"{np.count_nonzero(~near.safe[1:])} moving velocities are outside V_safe with the "
        "wall far ahead", "every velocity is still in V_safe with the wall near"]
    unsafe = np.argwhere(~near.safe)[0]
    command = (float(near.v[unsafe[0]]), float(near.w[unsafe[1]]))
    chosen_badly = dataclasses.replace(near, command=command)
    assert v_safe_breaks(far, chosen_badly) == [
        f"the velocity chosen near the wall {command} is not in V_safe"]


def _comparison(plain_reached: float, plain_mean: float) -> WeightingComparison:
    figures = {"plain": {"table": FamilyFigures(plain_reached, plain_mean, 0.0, ()),
                         "shelf": FamilyFigures(0.0, 0.0, 0.0, ())},
               "weighted": {"table": FamilyFigures(1.0, 0.12, 0.1, ()),
                            "shelf": FamilyFigures(1.0, 0.04, 0.0, ())}}
    return WeightingComparison(0, 3, figures)


def test_weighting_breaks_compare_reach_and_limit_distance() -> None:
    assert weighting_breaks(_comparison(0.5, 0.01)) == []
    assert weighting_breaks(_comparison(1.0, 0.2)) == [
        "W₀·w(q, q̇), §4.2 kept no further from the joint limits than plain J⁺ (W = I) "
        "(mean 0.080 ≤ 0.100)"]
    worse = _comparison(1.0, 0.0)
    worse.figures["weighted"]["table"] = FamilyFigures(0.5, 0.12, 0.1, ())
    assert weighting_breaks(worse) == [
        "W₀·w(q, q̇), §4.2 reached fewer table targets than plain J⁺ (W = I) (50% < 100%)"]


def test_monitor_agreement_and_tracking_error_are_measured_over_the_frames() -> None:
    frames = [SimpleNamespace(labels={"cup": "on", "pill_box": "on"},
                              true_labels={"cup": "on", "pill_box": "removed"},
                              person=(1.0, 1.0), true_person=(1.3, 1.4)),
              SimpleNamespace(labels={"cup": "on"}, true_labels={"cup": "on"},
                              person=None, true_person=(0.0, 0.0)),
              SimpleNamespace(labels={}, true_labels={}, person=(2.0, 2.0),
                              true_person=(2.0, 2.1))]
    report = SimpleNamespace(frames=frames)
    assert label_agreement(report) == pytest.approx(2 / 3)
    assert tracking_error(report) == pytest.approx((0.5 + 0.1) / 2)
    empty = SimpleNamespace(frames=[])
    assert np.isnan(label_agreement(empty)) and np.isnan(tracking_error(empty))


def test_table1_order_breaks_allow_repeats_and_resets_only() -> None:
    from carebook.pomdp.parameters import load_parameters

    order = list(load_parameters().actions)
    assert order[:3] == ["Perc1", "Act1", "Com1"] and "Monitor" in order
    fine = ["Perc1", "Perc1", "Act1", "SysRes", "Act1", "Com1", "Monitor"]
    assert table1_order_breaks(fine, order) == []
    assert table1_order_breaks(["Perc1", "Com1", "Act1", "Monitor"], order) == [
        "Act1 comes after Com1, but Table 1 has it before"]
    assert table1_order_breaks(["Act1", "Jump", "Com1"], order) == [
        "the episode starts with Act1, not Perc1", "the episode ends with Com1, not Monitor",
        "Jump is not an action of Table 1"]
    assert table1_order_breaks([], order) == ["the episode took no action"]
