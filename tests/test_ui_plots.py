"""Plots a reader reads: time axes say distinct, true times; drives are told apart in the
legend; the DWA utility's pixels sit on the velocities they stand for."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.home import parse_time
from carebook.skills.navigation import dwa
from carebook.skills.navigation.costmap import Costmap
from carebook.skills.navigation.navigate import NavigationOutcome
from carebook.ui import navigation_plots as plots
from carebook.ui.timeline import plot_sensor_timeline

POLYGON = dwa.robot_polygon(dwa.rectangle(0.6, 0.5), np.array([[0.55, 0.1], [0.6, 0.0]]))


def _tick_labels(start: float, end: float) -> tuple[list[float], list[str]]:
    ax = plot_sensor_timeline([], start, end, sensors=["motion_hall"])
    return list(ax.get_xticks()), [t.get_text() for t in ax.get_xticklabels()]


@pytest.mark.parametrize(("start", "span"), [
    ("21:58", 4 * 60),  # the four minutes of 00_the_home
    ("21:58:30", 4 * 60),
    ("21:58:30", 4 * 3600),
    ("23:10", 4 * 3600),  # past midnight
])
def test_timeline_ticks_read_distinct_true_times(start: str, span: float) -> None:
    t0 = parse_time(start)
    ticks, labels = _tick_labels(t0, t0 + span)
    assert len(ticks) >= 3
    assert len(set(labels)) == len(labels), labels
    for tick, label in zip(ticks, labels, strict=True):
        assert t0 <= tick <= t0 + span
        clock = label.split(" ")[-1]  # "+1d 00:00" on the next day
        day = 86_400.0 if label.startswith("+1d") else 0.0
        assert day + parse_time(clock) == pytest.approx(tick), (tick, label)


def test_timeline_shows_seconds_for_a_short_span() -> None:
    t0 = parse_time("22:00:03")
    _, labels = _tick_labels(t0, t0 + 30)
    assert len(set(labels)) == len(labels) >= 3
    assert all(len(label) == 8 for label in labels), labels  # HH:MM:SS


def _outcome(reason: str, xy: list[tuple[float, float]]) -> NavigationOutcome:
    trajectory = np.array([(x, y, 0.0) for x, y in xy])
    travelled = float(np.linalg.norm(np.diff(trajectory[:, :2], axis=0), axis=1).sum())
    return NavigationOutcome(reason, trajectory[-1], trajectory[-1], trajectory[-1], 10.0,
                             travelled, 0, 0, trajectory, trajectory[:, :2])


@pytest.fixture
def drive() -> tuple[Costmap, list[NavigationOutcome]]:
    costmap = Costmap(np.zeros((40, 40), dtype=bool), robot_radius=0.2)
    return costmap, [_outcome("succeeded", [(0.2, 0.2), (2.2, 0.2)]),
                     _outcome("succeeded", [(0.2, 0.2), (0.2, 1.2)]),
                     _outcome("blocked", [(0.2, 0.2), (1.0, 1.0)])]


def _legend(fig) -> list[str]:
    return [t.get_text() for t in fig.axes[0].get_legend().get_texts()]


def test_drive_legend_tells_the_drives_apart(drive) -> None:
    costmap, outcomes = drive
    legend = _legend(plots.plot_drive(costmap, outcomes))
    assert len(set(legend)) == 3
    assert legend[0] == "drive 1: succeeded, 2.0 m"
    assert legend[1] == "drive 2: succeeded, 1.0 m"
    assert legend[2].startswith("drive 3: blocked")


def test_drive_takes_the_readers_labels(drive) -> None:
    costmap, outcomes = drive
    names = ["to the person", "to the shelf", "back"]
    fig = plots.plot_drive(costmap, outcomes, "three drives", labels=names)
    assert _legend(fig) == names
    assert fig.axes[0].get_title() == "three drives"
    with pytest.raises(ValueError, match="one label per outcome"):
        plots.plot_drive(costmap, outcomes, labels=names[:2])


def test_dwa_pixels_are_centred_on_their_samples() -> None:
    v, w = np.linspace(0.0, 0.5, 6), np.linspace(-1.0, 1.0, 9)
    result = dwa.evaluate(np.zeros(3), (0.2, 0.0), np.array([2.0, 0.0]),
                          np.array([[1.0, 0.3]]), POLYGON, window=(v, w))
    fig = plots.plot_dwa_utility(result)
    for ax in fig.axes[::2]:  # the three panels (their colour bars in between)
        (image,) = ax.get_images()
        left, right, bottom, top = image.get_extent()
        rows, cols = image.get_array().shape
        centres_w = left + (np.arange(cols) + 0.5) * (right - left) / cols
        centres_v = bottom + (np.arange(rows) + 0.5) * (top - bottom) / rows
        assert centres_w == pytest.approx(w)
        assert centres_v == pytest.approx(v)


def test_a_drive_label_explains_a_drive_that_did_not_move(drive) -> None:
    _, outcomes = drive
    assert plots.drive_label("to the person", outcomes[0]) == "to the person: arrived, 2.0 m"
    still = _outcome("succeeded", [(0.2, 0.2), (0.2, 0.2)])
    assert plots.drive_label("close to the pill box", still) == (
        "close to the pill box: already in place, 0.0 m")
    assert plots.drive_label("to the shelf", outcomes[2]) == "to the shelf: blocked, 1.1 m"


def test_the_chosen_velocity_is_a_labelled_star_that_is_never_clipped() -> None:
    wall = np.c_[np.full(15, 1.0), np.linspace(-0.4, 0.4, 15)]
    space = (np.linspace(0.0, 0.5, 6), np.linspace(-1.0, 1.0, 9))
    result = dwa.evaluate(np.zeros(3), (0.3, 0.0), np.array([3.0, 0.0]), wall, POLYGON,
                          window=space)
    fig = plots.plot_dwa_utility(result)
    stars = [line for ax in fig.axes for line in ax.get_lines() if line.get_marker() == "*"]
    assert len(stars) == 3 and not any(star.get_clip_on() for star in stars)
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert legend == [f"chosen: v {result.command[0]:.2f} m/s, ω {result.command[1]:.2f} rad/s"]


def test_parking_markers_are_named_in_the_legend() -> None:
    from carebook.skills.navigation.parking import ParkingTarget, ParkingTask, select_parking

    person = ParkingTarget(1.0, 1.0, 0.0, ParkingTask.PERSON, np.radians(60))
    result = select_parking(person, np.array([3.0, 1.5]), np.zeros((0, 2)),
                            footprint_radius=0.3)
    fig = plots.plot_parking([result])
    assert _legend(fig) == ["rejected candidate", "feasible candidate", "target: person",
                            "chosen pose (arrow: heading)"]


def test_manipulation_figures_are_shown_once_not_twice() -> None:
    """A figure left open in pyplot is drawn again by the inline backend at the end of the
    cell: the notebook showed each manipulation figure twice."""
    import matplotlib.pyplot as plt

    from carebook.skills.manipulation.reaches import (
        FAMILIES,
        FamilyFigures,
        WeightingComparison,
    )
    from carebook.ui.manipulation_plots import plot_weighting

    plt.close("all")
    figures = {name: {f: FamilyFigures(1.0, 0.1, 0.05, (0.1, 0.05)) for f in FAMILIES}
               for name in ("plain", "weighted")}
    fig = plot_weighting(WeightingComparison(0, 2, figures))
    assert plt.get_fignums() == [] and len(fig.axes) == len(FAMILIES)
    assert [t.get_text() for t in fig.axes[0].get_xticklabels()] == [
        "plain J⁺ (W = I)", "W₀·w(q, q̇), §4.2"]
