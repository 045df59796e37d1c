"""The contracts between the deciders, the executive and the task layer.

DESIGN, "Contracts between rooms": a decider (the contingent plan tree of seed 000 or
RAMCIP's POMDP of seed 001 §5) asks for one :class:`TaskCall` at a time; the executive
runs the named task on the home and hands the task's :class:`Outcome` back to the
decider, which branches on it; the episode ends when the decider is ``done`` and has a
:class:`Verdict`.  Both deciders drive the same tasks on the same home, so the two
approaches can be compared episode by episode.

This module only holds the value objects and the :class:`Decider` protocol; it imports
nothing heavy.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable


@dataclass(frozen=True)
class TaskCall:
    """A request to run one task of the task layer.

    Parameters
    ----------
    name
        The task's registered name, e.g. ``"search_and_approach_person"``.
    args
        The task's arguments as symbols (PDDL objects for the plan-tree decider).
    """

    name: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.name}({', '.join(self.args)})"


@dataclass(frozen=True)
class Outcome:
    """What a task observed: the symbol a decider branches on, and why.

    Parameters
    ----------
    symbol
        An observation symbol of the decider's model, e.g. ``"person_is_approached"``
        or ``"person_is_not_approached"`` (a PDDL pair ``X_success``/``X_fail`` maps to
        one task ``X`` whose outcome picks the branch).
    reason
        One sentence a person reads ("the person was not in any room visited").
    detail
        Plain data for the episode log (distances, durations, counts).
    """

    symbol: str
    reason: str = ""
    detail: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Verdict:
    """How an episode ended.

    ``kind`` is one of the decider's verdicts: for the plan tree ``safe``,
    ``caregiver_called``, ``emergency_called`` or ``aborted``; for the POMDP also
    ``medication_taken`` / ``medication_not_taken`` with ``belief`` the posterior
    probability that the person took the medication.
    """

    kind: str
    reason: str = ""
    belief: float | None = None


@dataclass(frozen=True)
class Situation:
    """What the executive knows when a protocol is triggered.

    Parameters
    ----------
    protocol
        The protocol's name (``"medication"``, ``"wandering"``, ...).
    time
        Simulated seconds since midnight of day 0, from the home's clock.
    trigger
        What fired it, in words ("medication time 20:00", "front door opened at night").
    known
        Facts the smart home already knows (hub readings), by name.
    """

    protocol: str
    time: float
    trigger: str = ""
    known: Mapping[str, bool] = field(default_factory=dict)


@runtime_checkable
class Decider(Protocol):
    """One decision maker of an episode (DESIGN: ``start``, ``next_task``, ``observe``)."""

    def start(self, situation: Situation) -> None:
        """Begin an episode in ``situation``."""

    def next_task(self) -> TaskCall | None:
        """The next task to run, or ``None`` when the decider has finished."""

    def observe(self, outcome: Outcome) -> None:
        """Take the outcome of the task last returned by :meth:`next_task`."""

    @property
    def done(self) -> bool:
        """True once the episode has a verdict."""

    @property
    def verdict(self) -> Verdict | None:
        """How the episode ended, once :attr:`done`."""


class Concluding:
    """The ``done`` / ``verdict`` half of :class:`Decider` for a decider that keeps its
    verdict in ``_verdict`` (``None`` until the episode has one)."""

    _verdict: Verdict | None = None

    @property
    def done(self) -> bool:
        return self._verdict is not None

    @property
    def verdict(self) -> Verdict | None:
        return self._verdict
