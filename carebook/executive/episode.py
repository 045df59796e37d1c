"""One episode: trigger, plan, dispatch, verdict (seed 000, "The SAR platform": "The
executive connects and synchronizes all sensor information, generate a planning problem
on the fly, call the AI planner with problem instance, and dispatch the plan").

:func:`run_episode` subscribes to the hub (every delivered sensor event goes to the
episode log), runs the home until the protocol's trigger fires, starts the decider with
the :class:`~carebook.tasks.Situation` read from the home, and then asks it for one task
at a time, runs the task on the home's clock (:func:`carebook.tasks.run_task`, with its
time-out) and hands the outcome back -- until the decider has a verdict.  Any
:class:`~carebook.tasks.Decider` drives it; the plan-tree decider is the default.

:func:`replay` re-runs the decider on a saved log, without the home: fed the logged
outcomes and the home's logged facts, it must ask for the same tasks in the same order
and reach the same verdict.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from carebook.executive.decider import PlanTreeDecider
from carebook.executive.state import known_facts
from carebook.executive.trigger import wait_for_trigger
from carebook.home.clock import format_time
from carebook.tasks.contract import Decider, Outcome, Situation, TaskCall, Verdict
from carebook.tasks.log import EpisodeLog
from carebook.tasks.notifier import Notifier, Outbox
from carebook.tasks.registry import TaskContext, run_task

if TYPE_CHECKING:
    from carebook.executive.protocol import CareProtocol
    from carebook.home import Home

MAX_STEPS = 100  # task calls per episode: a decider that never finishes is stopped


@dataclass(frozen=True)
class Step:
    """One dispatched task: what was asked, what came back, when [s]."""

    task: str
    args: tuple[str, ...]
    outcome: str
    reason: str
    time: float
    node: str | None = None

    def to_json(self) -> dict:
        return {"task": self.task, "args": list(self.args), "outcome": self.outcome,
                "reason": self.reason, "time": round(self.time, 3), "node": self.node}


@dataclass
class EpisodeResult:
    """How an episode went: the verdict, the path, the calls, the figures and the log."""

    protocol: str
    version: int
    verdict: Verdict
    steps: list[Step]
    calls: list[dict]
    replans: int
    simulated_s: float
    wall_s: float
    planning_s: float
    triggered: str | None
    log: EpisodeLog
    graphs: list = field(default_factory=list)
    start: float = 0.0
    #: where the wall time went [s]: "trigger" (waiting for it), "planning", each task
    wall_by: dict[str, float] = field(default_factory=dict)
    triggered_at: float | None = None  # [s] simulated time the trigger fired

    def to_json(self) -> dict[str, Any]:
        """The ``--json`` document of ``carebook run``."""
        return {"protocol": self.protocol, "version": self.version,
                "verdict": self.verdict.kind, "reason": self.verdict.reason,
                "triggered": self.triggered,
                "steps": [s.to_json() for s in self.steps], "calls": self.calls,
                "replans": self.replans, "simulated_s": round(self.simulated_s, 3),
                "wall_s": round(self.wall_s, 3), "planning_s": round(self.planning_s, 4)}

    def plain(self) -> str:
        """The verdict and the path in plain words."""
        label = "customised, not stored" if self.version < 0 else f"version {self.version}"
        lines = [f"{self.protocol} ({label}): "
                 + (f"triggered by {self.triggered}" if self.triggered else "not triggered")]
        for i, s in enumerate(self.steps, 1):
            args = f" {' '.join(s.args)}" if s.args else ""
            lines.append(f"{i:2}. {format_time(s.time)}  {s.task}{args} -> {s.outcome}: "
                         f"{s.reason}")
        lines.append(f"verdict: {self.verdict.kind} -- {self.verdict.reason}")
        lines.append(f"{len(self.calls)} call(s), {self.replans} re-plan(s), "
                     f"{self.simulated_s:.0f} s simulated in {self.wall_s:.1f} s")
        return "\n".join(lines)


def run_episode(protocol: CareProtocol, home: Home, *, notifier: Notifier | None = None,
                role: str = "read", hours: float | None = None,
                decider: Decider | None = None, log: EpisodeLog | None = None,
                max_replans: int = 2, remote: Any = None,
                on_trigger: Callable[[Home], None] | None = None) -> EpisodeResult:
    """Run ``protocol`` once on ``home`` (module docstring).

    Parameters
    ----------
    protocol
        A loaded protocol (:func:`~carebook.executive.protocol.load_protocol`).
    home
        The simulated home, at the episode's start time.
    notifier
        Where calls go (default: an in-memory :class:`~carebook.tasks.Outbox`).
    role
        The access role of the user the robot acts for (``remote_drive`` needs drive).
    hours
        How long to wait for the trigger (default: the protocol's ``episode.hours``, 4).
    decider
        The decider (default: a :class:`PlanTreeDecider` over ``protocol``).
    log
        The episode log (default: a new one on the home's clock).
    max_replans
        Re-plans allowed to the default decider.
    remote
        A caregiver's drive session for ``remote_drive``.
    on_trigger
        Called with the home when the trigger fires (e.g. to start a 3D recording).
    """
    from carebook.skills.navigation.navigate import Navigator

    wall0, start = time.perf_counter(), home.clock.now
    log = log if log is not None else EpisodeLog(lambda: home.clock.now)
    notifier = notifier if notifier is not None else Outbox()
    stop = home.hub.subscribe(lambda e: log.write(
        "sensor", t=e.received, sensor=e.sensor, value=e.value, happened=round(e.time, 3)))
    navigator = Navigator(home)
    # every drive's replanning (5 Hz, seed 001 §4.1.2) goes to the log: nav_replan, nav_drive
    unlisten = navigator.listen(lambda event, data: log.write(event, **data))
    context = TaskContext(home, navigator, protocol.bindings, log, notifier, role,
                          protocol.name, remote)
    if decider is None:
        decider = PlanTreeDecider(protocol, lambda: known_facts(protocol, home), log,
                                  max_replans)
    steps: list[Step] = []
    calls_before = len(log.of("call"))
    log.write("episode", protocol=protocol.name, version=protocol.version, seed=home.seed,
              start=format_time(start))
    try:
        until = start + 3600.0 * (hours if hours is not None
                                  else float(protocol.episode.get("hours", 4)))
        fired = wait_for_trigger(protocol, home, until)
        wall_by: dict[str, float] = {"trigger": time.perf_counter() - wall0}
        if fired is None:
            verdict = Verdict("safe", f"nothing triggered the protocol between "
                              f"{format_time(start)} and {format_time(home.clock.now)}")
            log.write("verdict", kind=verdict.kind, reason=verdict.reason)
        else:
            known = known_facts(protocol, home)
            log.write("trigger", what=fired.what, trigger=fired.trigger.describe(), known=known)
            if on_trigger is not None:
                on_trigger(home)
            decider.start(Situation(protocol.name, home.clock.now, fired.what, known))
            while not decider.done and len(steps) < MAX_STEPS:
                call = decider.next_task()
                if call is None:
                    break
                node = getattr(decider, "node", None)
                t0 = time.perf_counter()
                outcome = run_task(context, call)
                wall_by[call.name] = wall_by.get(call.name, 0.0) + time.perf_counter() - t0
                steps.append(Step(call.name, call.args, outcome.symbol, outcome.reason,
                                  home.clock.now, node))
                decider.observe(outcome)
            verdict = decider.verdict or Verdict("aborted", f"the decider stopped after "
                                                 f"{len(steps)} steps without a verdict")
            if decider.verdict is None:
                log.write("verdict", kind=verdict.kind, reason=verdict.reason)
    finally:
        stop()
        unlisten()
    calls = [{k: e[k] for k in ("t", "contact", "number", "message", "emergency", "delivered")}
             for e in log.of("call")[calls_before:]]
    planning = getattr(decider, "planning_s", 0.0)
    wall_by["planning"] = planning
    return EpisodeResult(protocol.name, protocol.version, verdict, steps, calls,
                         getattr(decider, "replans", 0), home.clock.now - start,
                         time.perf_counter() - wall0, planning,
                         fired.what if fired else None, log, getattr(decider, "graphs", []),
                         start, wall_by, fired.time if fired else None)


@dataclass(frozen=True)
class Replay:
    """A log replayed through a fresh decider: ``same`` when every task matched."""

    same: bool
    calls: list[TaskCall]
    verdict: Verdict | None
    mismatch: str = ""


def replay(protocol: CareProtocol, log: EpisodeLog) -> Replay:
    """Feed a logged episode's outcomes to a new :class:`PlanTreeDecider` (module doc)."""
    trigger = next((e for e in log if e["event"] == "trigger"), None)
    if trigger is None:
        return Replay(True, [], None)
    nodes = log.of("node")
    outcomes = log.of("outcome")
    cursor = {"i": 0}

    def known() -> dict[str, bool]:
        i = min(cursor["i"], len(nodes) - 1)
        return dict(nodes[i]["known"]) if nodes else dict(trigger["known"])

    decider = PlanTreeDecider(protocol, known, EpisodeLog())
    decider.start(Situation(protocol.name, trigger["t"], trigger["what"], trigger["known"]))
    calls: list[TaskCall] = []
    for logged in outcomes:
        call = decider.next_task()
        if call is None:
            return Replay(False, calls, decider.verdict, "the decider stopped early")
        calls.append(call)
        node = nodes[cursor["i"]]
        if (call.name, list(call.args)) != (node["task"], node["args"]):
            return Replay(False, calls, decider.verdict,
                          f"step {len(calls)}: asked {call}, the log has {node['task']}")
        decider.observe(Outcome(logged["symbol"], logged["reason"], logged["detail"]))
        cursor["i"] += 1
    return Replay(decider.done, calls, decider.verdict,
                  "" if decider.done else "the log ends before the verdict")
