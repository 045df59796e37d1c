"""The notebooks' checks that take more than a line, told in words (issue 16, item 6).

A notebook's ``## Checks`` cell should read as what it checks --
``assert fig7_breaks(fig7) == []`` -- not as the array arithmetic behind it.  Each
``*_breaks`` function returns the sentences of what its result does *not* show (empty
when all holds), like :func:`carebook.skills.navigation.parking.rule_breaks` does for
§4.1.1's parking rules, so a failing check says what went wrong; the other functions
name a measurement the checks compare with a bound.
"""

from __future__ import annotations

from itertools import pairwise
from typing import Any

import numpy as np

from carebook.ui.readouts import WEIGHTING_NAMES

TURN_AWAY = 0.1  # [rad/s] the least yaw rate that counts as turning away from the wall


def _straight(result) -> int:
    return int(np.argmin(np.abs(result.w)))


def fig7_breaks(result) -> list[str]:
    """What of seed 001's Fig. 7 a DWA evaluation with a wall straight ahead does not show.

    Fig. 7: at the highest speed the distance utility D is lowest for driving straight
    at the wall, so going straight is not the best value, and the velocity chosen turns
    away (``|ω| > TURN_AWAY``).

    Parameters
    ----------
    result
        A :class:`~carebook.skills.navigation.dwa.DwaResult` (arrays ``[i_v, i_ω]``).
    """
    straight, breaks = _straight(result), []
    top_distance, top_value = result.distance[-1], result.utility[-1]
    if top_distance[straight] > top_distance.min():
        breaks.append(f"at {result.v[-1]:.2f} m/s the distance utility D is not lowest "
                      f"straight at the wall ({top_distance[straight]:.2f} > "
                      f"{top_distance.min():.2f})")
    if top_value[straight] >= top_value.max():
        breaks.append(f"at {result.v[-1]:.2f} m/s driving straight at the wall has the "
                      f"best value V")
    if result.command is None:
        breaks.append("no velocity was chosen: V_safe is empty")
    elif abs(result.command[1]) <= TURN_AWAY:
        breaks.append(f"the chosen velocity does not turn away from the wall "
                      f"(ω {result.command[1]:.2f} rad/s)")
    return breaks


def _chosen_is_safe(result) -> bool:
    if result.command is None:
        return False
    v, w = result.command
    rows, cols = np.isclose(result.v, v), np.isclose(result.w, w)
    return bool(rows.any() and cols.any() and result.safe[np.ix_(rows, cols)].all())


def v_safe_breaks(far, near) -> list[str]:
    """What of the braking test (V_safe, seed 001 §4.1.2) two DWA evaluations do not show.

    With the wall ``far`` (1 m) every moving velocity can brake in time; with it
    ``near`` the fast ones cannot and leave V_safe; the velocity chosen near the wall is
    in V_safe.
    """
    breaks = []
    if not far.safe[1:].all():
        breaks.append(f"{np.count_nonzero(~far.safe[1:])} moving velocities are outside "
                      "V_safe with the wall far ahead")
    if near.safe[1:].all():
        breaks.append("every velocity is still in V_safe with the wall near")
    if not _chosen_is_safe(near):
        breaks.append(f"the velocity chosen near the wall {near.command} is not in V_safe")
    return breaks


def weighting_breaks(comparison, better: str = "weighted", than: str = "plain") -> list[str]:
    """Where joint-limit weighting (seed 001 §4.2) does not beat the plain pseudo-inverse.

    ``better`` should reach at least as many targets in every family of reaches and keep
    further from the joint limits on average over the families.
    """
    a, b = comparison.figures[better], comparison.figures[than]
    name_a, name_b = WEIGHTING_NAMES.get(better, better), WEIGHTING_NAMES.get(than, than)
    breaks = [f"{name_a} reached fewer {family} targets than {name_b} "
              f"({a[family].reached:.0%} < {b[family].reached:.0%})"
              for family in a if a[family].reached < b[family].reached]
    mean_a = float(np.mean([f.mean_min_distance for f in a.values()]))
    mean_b = float(np.mean([f.mean_min_distance for f in b.values()]))
    if mean_a <= mean_b:
        breaks.append(f"{name_a} kept no further from the joint limits than {name_b} "
                      f"(mean {mean_a:.3f} ≤ {mean_b:.3f})")
    return breaks


def label_agreement(report: Any) -> float:
    """Share of (frame, object) pairs where the object monitor's label is the truth's
    (seed 001 Fig. 4; ``report``: a watch report with ``frames``)."""
    pairs = [f.labels[name] == f.true_labels[name] for f in report.frames for name in f.labels]
    return float(np.mean(pairs)) if pairs else float("nan")


def tracking_error(report: Any) -> float:
    """Median distance [m] between the tracked person and the true one, over the frames
    in which the person was tracked (``nan`` if never)."""
    gaps = [float(np.hypot(*np.subtract(f.person[:2], f.true_person[:2])))
            for f in report.frames if f.person is not None]
    return float(np.median(gaps)) if gaps else float("nan")


def table1_order_breaks(actions: list[str], order: list[str], first: str = "Perc1",
                        last: str = "Monitor", anywhere: tuple[str, ...] = ("SysRes",)
                        ) -> list[str]:
    """Where an episode's actions leave Table 1's order (seed 001 §5).

    The episode starts with ``first`` and ends with ``last``; in between each action
    comes no earlier in ``order`` (Table 1's rows, e.g. ``list(load_parameters().
    actions)``) than the one before it -- repeats allowed, ``anywhere`` actions (the
    SysRes reset) allowed at any point.
    """
    breaks = []
    if not actions:
        return ["the episode took no action"]
    if actions[0] != first:
        breaks.append(f"the episode starts with {actions[0]}, not {first}")
    if actions[-1] != last:
        breaks.append(f"the episode ends with {actions[-1]}, not {last}")
    ranked = [a for a in actions if a not in anywhere]
    breaks += [f"{a} is not an action of Table 1" for a in dict.fromkeys(ranked)
               if a not in order]
    ranked = [a for a in ranked if a in order]
    breaks += [f"{b} comes after {a}, but Table 1 has it before"
               for a, b in pairwise(ranked)
               if order.index(b) < order.index(a)]
    return breaks
