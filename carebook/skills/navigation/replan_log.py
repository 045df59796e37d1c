"""What the global replanning of one drive did, for the episode log (seed 001 §4.1.2).

RAMCIP replans its global path at 5 Hz of simulated time while it drives (§4.1.2): the
laser scan is folded into the cost map and the plan is repaired from the robot's cell.
:class:`ReplanRecorder` keeps one :class:`Replan` per replan of a drive and tells the
navigator's listeners (the episode log, :func:`carebook.executive.episode.run_episode`):

* ``nav_replan`` — one event for each replan that had something to repair: the scan
  changed the map, the robot had stopped (``V_safe`` empty), the path was cut, or the
  cost to the goal rose (a detour).  A replan on an unchanged map is counted but not
  written: at 5 Hz a long drive would otherwise fill the log with identical lines;
* ``nav_drive`` — one summary per drive, counting *every* replan: how many, the mean
  period between periodic ones (``period_s``, 0.2 s: 5 Hz), their rate over the whole
  drive (``rate_hz``, lower: the final approach and the turn in place replan nothing),
  by cause and by the planner that answered, the cells expanded.

Costs are in metres of unit-cost travel (:meth:`GridGraph.metres`), ``None`` when no path
was found.
"""

from __future__ import annotations

import itertools
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass

#: ``listener(event, data)``: ``event`` is ``"nav_replan"`` or ``"nav_drive"``; ``data``
#: holds plain JSON values, ``t`` (simulated seconds) among them.
Listener = Callable[[str, dict], None]
COST_RISE = 1e-6  # [m] a cost to the goal this much above the last one is a detour


@dataclass(frozen=True)
class Replan:
    """One replan of a drive.

    ``cause`` is ``start`` (the first plan), ``periodic`` (every ``replan_period``) or
    ``stopped`` (the DWA found no admissible velocity: StopAndReplan).
    """

    time: float  # [s] simulated
    cause: str
    changed_edges: int  # directed grid edges the scan changed before this replan
    expanded: int  # cells expanded (D* Lite) or settled (door graph)
    cost: float | None  # [m] the path's cost to the goal, None: no path
    answered_by: str  # "dstar_lite" or "door_graph"
    rose: bool = False  # the cost to the goal went up since the last replan

    @property
    def notable(self) -> bool:
        """Something was repaired: a map change, a stop, a cut path or a detour."""
        return (self.cause != "periodic" or self.changed_edges > 0 or self.cost is None
                or self.rose)

    def to_event(self) -> dict:
        return {"t": round(self.time, 3), "cause": self.cause,
                "changed_edges": self.changed_edges, "expanded": self.expanded,
                "cost_m": None if self.cost is None else round(self.cost, 3),
                "answered_by": self.answered_by}


class ReplanRecorder:
    """Collects the replans of one drive and reports them (see the module docstring)."""

    def __init__(self, listeners: Sequence[Listener]) -> None:
        self.listeners = list(listeners)
        self.replans: list[Replan] = []

    def record(self, time: float, cause: str, changed_edges: int, expanded: int,
               cost: float | None, answered_by: str) -> Replan:
        """Keep one replan; write it to the listeners if it is notable."""
        last = next((r.cost for r in reversed(self.replans) if r.cost is not None), None)
        rose = cost is not None and last is not None and cost > last + COST_RISE
        replan = Replan(time, cause, int(changed_edges), int(expanded), cost, answered_by,
                        rose)
        self.replans.append(replan)
        if replan.notable:
            self._tell("nav_replan", replan.to_event())
        return replan

    def finish(self, time: float, reason: str, goal: Sequence[float], duration: float
               ) -> dict:
        """The drive ended: write and return the summary of all its replans."""
        periodic = [r.time for r in self.replans if r.cause == "periodic"]
        gaps = [b - a for a, b in itertools.pairwise(periodic)]
        summary = {
            "t": round(time, 3), "reason": reason,
            "goal": [round(float(v), 3) for v in goal], "duration_s": round(duration, 3),
            "replans": len(self.replans),
            "rate_hz": round(len(self.replans) / duration, 3) if duration > 0 else 0.0,
            "period_s": round(sum(gaps) / len(gaps), 3) if gaps else None,
            "logged": sum(r.notable for r in self.replans),
            "by_cause": dict(Counter(r.cause for r in self.replans)),
            "by_planner": dict(Counter(r.answered_by for r in self.replans)),
            "expanded": sum(r.expanded for r in self.replans),
            "expanded_max": max((r.expanded for r in self.replans), default=0),
            "detours": sum(r.rose for r in self.replans),
            "cut": sum(r.cost is None for r in self.replans),
        }
        self._tell("nav_drive", summary)
        return summary

    def _tell(self, event: str, data: dict) -> None:
        for listener in list(self.listeners):
            listener(event, dict(data))
