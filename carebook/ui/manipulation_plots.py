"""Figures of the manipulation skills (seed 001 §4.2–4.3): joint-limit weighting, force
profiles of a compliant landing, slip recordings.  Each takes a result dataclass of
:mod:`carebook.skills.manipulation` and returns a matplotlib figure."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from carebook.skills.manipulation.arm_control import LandingResult
from carebook.skills.manipulation.reaches import FAMILIES, WeightingComparison
from carebook.skills.manipulation.slippage import SlipRecording
from carebook.ui.readouts import WEIGHTING_NAMES as LABELS


def plot_weighting(comparison: WeightingComparison) -> Figure:
    """Per family of reaches, each reach's minimum normalised distance to the joint
    limits under each resolution (0 = a joint at a limit, 0.5 = all mid-range)."""
    fig = Figure(figsize=(11, 3.4))  # not pyplot's: a notebook shows it once, not twice
    axes = fig.subplots(1, len(FAMILIES), sharey=True)
    names = list(comparison.figures)
    for ax, family in zip(axes, FAMILIES, strict=True):
        for i, name in enumerate(names):
            f = comparison.figures[name][family]
            x = np.full(len(f.distances), i) + np.linspace(-0.15, 0.15, len(f.distances))
            ax.scatter(x, f.distances, s=14, alpha=0.7)
            ax.plot([i - 0.25, i + 0.25], [f.mean_min_distance] * 2, color="black")
        ax.set_xticks(range(len(names)), [LABELS.get(n, n) for n in names], rotation=20,
                      fontsize=8)
        ax.set_title(f"{family} reaches")
    axes[0].set_ylabel("min normalised distance to a limit")
    fig.suptitle(f"joint-limit weighting, seeded reaches (seed {comparison.seed}); "
                 "bar = mean")
    fig.tight_layout()
    return fig


def plot_landing(result: LandingResult) -> Figure:
    """Force along the surface normal over a landing: the wrist sensor, the physics
    engine's contact force, the desired force and the bound; the hand's height."""
    fig = Figure(figsize=(7, 4.5))
    ax, bx = fig.subplots(2, 1, sharex=True)
    ax.plot(result.times, result.sensed, label="wrist F/T (filtered)")
    ax.plot(result.times, result.true_force, label="contact force (pybullet)", alpha=0.7)
    ax.axhline(result.desired_force, ls="--", color="grey", label="|F_d|")
    ax.axhline(result.force_bound, ls=":", color="red", label="|F_d| + F_max")
    ax.set_ylabel("force [N]")
    ax.legend(fontsize=8)
    bx.plot(result.times, result.height)
    bx.set_ylabel("hand height [m]")
    bx.set_xlabel("time [s]")
    fig.suptitle("compliant landing (admittance, §4.2)")
    fig.tight_layout()
    return fig


def plot_slip(recordings: Sequence[SlipRecording], flagged: Sequence[tuple] = ()) -> Figure:
    """Finger force magnitudes of recordings, the true slip shaded, detections marked
    (``flagged``: per recording ``(flags, ends)`` from ``SlipDetector.predict``)."""
    fig = Figure(figsize=(8, 1.9 * len(recordings)))
    axes = fig.subplots(len(recordings), 1, sharex=True, squeeze=False)
    for i, (ax, rec) in enumerate(zip(axes[:, 0], recordings, strict=True)):
        t = np.arange(len(rec.forces)) / rec.rate
        for k, finger in enumerate("abc"):
            ax.plot(t, rec.forces[:, k], lw=0.8, label=f"finger {finger}")
        ax.fill_between(t, 0, rec.forces.max(initial=1.0), where=rec.slipping, color="red",
                        alpha=0.15, label="slipping (truth)")
        if i < len(flagged):
            flags, ends = flagged[i]
            ax.plot(ends[flags] / rec.rate, np.zeros(int(flags.sum())), "kv", ms=5,
                    label="detected")
        ax.set_ylabel("|f| [N]")
        ax.set_title(f"recording {rec.seed}", fontsize=9)
    axes[0, 0].legend(fontsize=7, ncol=5)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    return fig
