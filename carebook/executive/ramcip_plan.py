"""RAMCIP's medication-intake scenario for the plan-tree decider (seed 000's contingent
planning on seed 001's scenario, §5 and Figure 13; issue 12, item 6).

``pddl/ramcip/`` holds the scenario as a contingent protocol whose actions run the very
task calls of the POMDP's mapping (``assets/pomdp/tasks.yaml``).  :func:`ramcip_protocol`
loads it with the place symbols bound as the POMDP episode binds them
(``assets/pomdp/episode.yaml``); :class:`RamcipPlanDecider` is a
:class:`~carebook.executive.decider.PlanTreeDecider` over it whose verdict answers the
RAMCIP question — ``medication_taken`` / ``medication_not_taken`` — from what the plan
has made known when it reaches its goal (the protocol file's ``verdict`` rules), with
belief 1.0 or 0.0 (a plan tree knows or does not; 0.5 when no rule decides).

The plan tree has no model of the robot's own faults, so its dispatcher handles a task
that reports ``internal_error`` (§5.2's diagnostics) as RAMCIP's ``SysRes`` does: it
runs ``reset_task`` and, once the robot is re-initialised, dispatches the same node
again; a reset that fails, or more than ``max_resets``, hands the error to the plan tree
(which re-plans, then aborts).

Episodes driven by either decider are then the same calls on the same seeded world, so
they pair up episode for episode (:mod:`carebook.trials`).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import replace
from typing import Any

import yaml

from carebook.executive.decider import PlanTreeDecider
from carebook.executive.protocol import CareProtocol, ProtocolError, load_protocol, protocol_file
from carebook.planner import PlannerOptions
from carebook.tasks.contract import Concluding, Outcome, Situation, TaskCall, Verdict
from carebook.tasks.log import EpisodeLog

#: The plan tree's answers to "has the person taken the medication?".
VERDICTS = ("medication_taken", "medication_not_taken")
#: The belief a plan tree reports when no verdict rule decides.
UNDECIDED = 0.5
#: What a task reports when its diagnostics found a fault, and the re-initialisation.
INTERNAL_ERROR = "internal_error"
SYSRES = TaskCall("reset_task", ())
REINITIALISED = "task_reinitialised"


def ramcip_protocol(layout: Any = None, *, path: str | os.PathLike[str] | None = None,
                    landmarks: Mapping[str, str] | None = None) -> CareProtocol:
    """Load ``pddl/ramcip`` with the POMDP episode's place bindings.

    Parameters
    ----------
    layout
        The home's layout (default: the ``default`` layout).
    path
        Another protocol folder or file of the same scenario.
    landmarks
        Place symbol -> furniture (default: ``assets/pomdp/episode.yaml``'s).

    Raises
    ------
    ProtocolError
        For a protocol file that does not bind every action, or verdict rules that name
        no predicate of the domain.
    """
    from carebook.home import load_layout

    layout = layout if layout is not None else load_layout("default")
    protocol = load_protocol(protocol_file(path or "ramcip"), layout)
    if landmarks is None:
        from carebook.executive.ramcip import load_setup

        landmarks = load_setup().bindings.landmarks
    verdict_rules(protocol)  # refuse bad rules now, not at the end of an episode
    return replace(protocol, bindings=replace(protocol.bindings, landmarks=dict(landmarks)))


def verdict_rules(protocol: CareProtocol) -> dict[str, tuple[str, ...]]:
    """The protocol file's ``verdict``: each verdict kind and the facts that give it.

    Raises
    ------
    ProtocolError
        For a missing section, a kind outside :data:`VERDICTS`, or a fact that is no
        predicate of the domain.
    """
    data = yaml.safe_load(protocol.file.read_text("utf-8")) or {}
    rules = data.get("verdict")
    if not isinstance(rules, dict) or not rules:
        raise ProtocolError(f"{protocol.file}: verdict: expected a mapping of "
                            f"{' / '.join(VERDICTS)} to the facts that decide them")
    predicates = {p.name for p in protocol.domain.predicates}
    out = {}
    for kind, facts in rules.items():
        if kind not in VERDICTS:
            raise ProtocolError(f"{protocol.file}: verdict.{kind}: not one of "
                                f"{', '.join(VERDICTS)}")
        facts = [facts] if isinstance(facts, str) else list(facts or ())
        for fact in facts:
            if str(fact).split(" ")[0] not in predicates:
                raise ProtocolError(f"{protocol.file}: verdict.{kind}: {fact!r} is no "
                                    f"predicate of the domain")
        out[str(kind)] = tuple(str(f) for f in facts)
    return out


class RamcipPlanDecider(Concluding):
    """The plan tree of ``pddl/ramcip`` with a medication verdict (module docstring).

    Parameters
    ----------
    protocol
        :func:`ramcip_protocol`'s.
    known
        The home's known facts now (none for the RAMCIP protocol: it writes no facts).
    log
        Where plans, nodes and re-plans go.
    max_replans
        Re-plans the plan tree may make (an unexpected outcome re-plans from the current
        belief, which runs the failed skill again).
    """

    def __init__(self, protocol: CareProtocol,
                 known: Callable[[], Mapping[str, bool]] | None = None,
                 log: EpisodeLog | None = None, max_replans: int = 2,
                 options: PlannerOptions | None = None, max_resets: int = 2) -> None:
        self.protocol, self.max_resets = protocol, max_resets
        self.rules = verdict_rules(protocol)
        self.log = log if log is not None else EpisodeLog()
        self.tree = PlanTreeDecider(protocol, known or dict, self.log, max_replans, options)
        self._verdict: Verdict | None = None
        self.resets = 0
        self._error: Outcome | None = None  # the internal error a reset is clearing
        self._resetting = False

    def start(self, situation: Situation) -> None:
        self._verdict, self.resets, self._error, self._resetting = None, 0, None, False
        self.tree.start(situation)
        self._settle()

    def next_task(self) -> TaskCall | None:
        if self.done:
            return None
        if self._error is not None:
            self._resetting = True
            return SYSRES
        return self.tree.next_task()

    def observe(self, outcome: Outcome) -> None:
        if self._resetting:
            error, self._error, self._resetting = self._error, None, False
            self.log.write("sysres", outcome=outcome.symbol, reason=outcome.reason)
            if outcome.symbol != REINITIALISED:
                self.tree.observe(error)  # not re-initialised: the plan tree must cope
                self._settle()
            return  # re-initialised: the same node is dispatched again
        if outcome.symbol == INTERNAL_ERROR and self.resets < self.max_resets:
            self.resets += 1
            self._error = outcome
            return
        self.tree.observe(outcome)
        self._settle()

    # figures the executive reads off a decider
    @property
    def replans(self) -> int:
        return self.tree.replans

    @property
    def planning_s(self) -> float:
        return self.tree.planning_s

    @property
    def graphs(self) -> list:
        return self.tree.graphs

    @property
    def node(self) -> str | None:
        return self.tree.node

    def known_now(self) -> dict[str, bool]:
        """Each verdict fact: ``True`` if it holds in every world still possible."""
        tree = self.tree
        facts = {f for fs in self.rules.values() for f in fs}
        out = {}
        for fact in facts:
            bit = tree.task.atom_index.get(fact) if hasattr(tree, "task") else None
            out[fact] = bit is not None and bool(tree.belief) and all(
                w >> bit & 1 for w in tree.belief)
        return out

    def _settle(self) -> None:
        inner = self.tree.verdict
        if inner is None:
            return
        if inner.kind == "aborted":
            self._verdict = inner
            return
        known = self.known_now()
        for kind, facts in self.rules.items():
            hit = next((f for f in facts if known[f]), None)
            if hit is not None:
                belief = 1.0 if kind == VERDICTS[0] else 0.0
                self._verdict = Verdict(kind, f"{inner.reason}; the plan made known "
                                        f"({hit})", belief)
                return
        self._verdict = Verdict(VERDICTS[1], f"{inner.reason}; the plan ended without "
                                "learning whether the medication was taken", UNDECIDED)


def run_ramcip_plan(*, seed: int = 0, profile: str = "middle", script: str | None = None,
                    layout: str = "default", start: str | None = None,
                    log: str | os.PathLike[str] | None = None, on_trigger: Any = None):
    """One RAMCIP evening on the robot driven by ``pddl/ramcip``'s plan tree.

    :func:`carebook.executive.ramcip.run_ramcip` with ``decider="plan"``: the home is set
    up as for the POMDP (the episode file's start, pill box and bindings; ``script`` as
    there), so the two deciders meet the same seeded evening, and the verdict is scored
    against the person's log.  Returns a :class:`~carebook.executive.ramcip.RamcipResult`.
    """
    from carebook.executive.ramcip import run_ramcip

    return run_ramcip(seed=seed, profile=profile, script=script, decider="plan",
                      layout=layout, start=start, log=log, on_trigger=on_trigger)
