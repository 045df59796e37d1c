"""The RAMCIP medication-intake scenario as a seeded world that carries out task calls.

Seed 001 §6 evaluated the pipeline in real homes; a trial needs the same scenario with
its ground truth and its faults under control.  :class:`RamcipWorld` holds the physical
state (where the robot and the pill box are, what the person did) and carries out the
task calls of ``assets/pomdp/tasks.yaml`` — the calls the POMDP decider and Table 1's
script make — with the skills working as designed, except where the fault model strikes
(:mod:`carebook.trials.faults`).  Each call advances the scenario's simulated clock by
the task's duration.

This world stands in for the home until the POMDP decider drives the real task layer on
the pybullet home (the care protocols' trials already do, :mod:`carebook.trials.episodes`).

The person is drawn from ``random.Random(seed)``; a fault kind's ``n``-th chance to
strike has its own stream seeded by ``(seed, kind, n)``, so an episode is the same on
any machine, process or Dask worker, and two deciders meet the same faults.

Without recovery (the seed's pipeline) a ``terminate`` fault ends the scenario.  With
``recovery`` the skill's diagnostics catch it instead: the call reports its failure (or
``internal_error``, the file's ``reports``) with the fault named in the outcome's
detail, and the world is left as the fault left it — parked at the wrong orientation,
the pill box on the floor, the arm's controller faulted until ``reset_task`` (SysRes),
the person away on another task for a while; a ``flip`` is reported with the skill's
low confidence (``uncertain``).  :mod:`carebook.trials.recovery` then diagnoses and
re-runs the skill in this world (each re-run meets the faults again); what it cannot
mend goes to the decider as the failure observation.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field

from carebook.pomdp.task_planner import INTERNAL_ERROR, TaskPlanner
from carebook.tasks.contract import Outcome, TaskCall
from carebook.trials.faults import FaultKind, FaultModel

#: Nominal duration of each task [simulated s] (ours: a robot moving at ~0.3 m/s in a
#: flat, a short spoken exchange, two minutes to watch the intake).
DURATIONS = {
    ("look_for_person", ""): 40.0,
    ("search_and_approach_person", ""): 20.0,
    ("approach_person", ""): 20.0,  # Act1 on the robot: the person Perc1 found
    ("remind_medication", "medication_reminder"): 15.0,
    ("fetch_pill_box", "navigate"): 30.0,
    ("fetch_pill_box", "detect"): 5.0,
    ("fetch_pill_box", "grasp"): 25.0,
    ("bring_pill_box", "navigate"): 30.0,
    ("bring_pill_box", "release"): 15.0,
    ("request_medication", "take_medication"): 15.0,
    ("monitor_intake", ""): 120.0,
    ("call", "relative"): 60.0,
    ("return_pill_box", "grasp"): 25.0,
    ("return_pill_box", "release"): 45.0,
    ("monitor", "parking"): 30.0,
    ("reset_task", ""): 10.0,
}


class ScenarioTerminatedError(Exception):
    """A fault the pipeline could not recover ended the scenario (seed §6)."""

    def __init__(self, fault: FaultKind, call: TaskCall):
        super().__init__(f"{fault.name} during {call}: the scenario was terminated")
        self.fault, self.call = fault, call


class SkillCrashError(RuntimeError):
    """A skill's software raised (the fault file's ``crash`` effect)."""


@dataclass
class FaultEvent:
    """A fault that struck one call, and whether carebook's recovery caught it."""

    kind: str
    category: str
    call: str
    time: float
    recovered: bool | None  # None: recovery off
    strategy: str = ""

    def to_json(self) -> dict:
        return dict(self.__dict__)


@dataclass
class RamcipTruth:
    """The ground truth of one evening: what the external camera of §6 would show."""

    taken_before: bool  # took the dose before the robot came
    follows_request: bool  # takes it when the robot asks (if not taken before)
    taken: bool = False  # has taken it (the verdict is scored against this)


@dataclass
class RamcipWorld:
    """The scenario's physical state and clock; carries out task calls.

    Parameters
    ----------
    faults
        The fault model.
    recovery
        Whether carebook's recovery strategies run when a fault strikes.
    seed
        Seeds the person and every fault draw.
    taken_before, follows_request
        The person's profile (``assets/pomdp/ramcip.yaml``, ``profiles``).
    """

    faults: FaultModel
    recovery: bool
    seed: int
    taken_before: float = 0.60
    follows_request: float = 0.75
    start: float = 20 * 3600.0
    planner: TaskPlanner | None = None
    events: list[FaultEvent] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.rng = random.Random(self.seed)
        before = self.rng.random() < self.taken_before
        follows = self.rng.random() < self.follows_request
        self.truth = RamcipTruth(before, follows, taken=before)
        self.time = self.start
        self.robot_at, self.person_found, self.box, self.asked = "dock", False, "shelf", False
        self.box_detected = False
        self.arm_fault = False  # the arm's controller reported an internal error
        self.person_back_at = self.start  # the person is away on another task until then
        self.intake_happened = False  # the person took the dose while the robot watched
        self.planner = self.planner or TaskPlanner.load()
        self._opportunities: dict[str, int] = {}

    def _draw(self, kind: str) -> random.Random:
        """The stream of a kind's ``n``-th opportunity in this episode: the same faults
        strike the same opportunities whichever decider runs, so arms pair up."""
        n = self._opportunities[kind] = self._opportunities.get(kind, 0) + 1
        return random.Random(f"{self.seed}:{kind}:{n}")

    def run(self, call: TaskCall) -> Outcome:
        """Carry out ``call``: the world moves, the clock advances, the outcome returns.

        Raises
        ------
        ScenarioTerminatedError
            A ``terminate`` fault struck and recovery is off.
        SkillCrashError
            A ``crash`` fault struck.
        """
        action = self.planner.action_for(call)
        step = call.args[0] if call.args else ""
        self.time += DURATIONS.get((call.name, step), 10.0)
        if self.arm_fault and _uses_arm(call.name, step):
            return Outcome(INTERNAL_ERROR, "the arm's controller is faulted since its last "
                           "internal error: re-initialise it (SysRes)", {"diagnosis": "arm"})
        index, reason = self._nominal(call.name, step)
        detail: dict = {}
        for kind in self.faults.for_call(call.name, call.args):
            draw = self._draw(kind.name)
            if draw.random() >= kind.rate:
                continue
            if kind.effect == "crash":
                self.events.append(FaultEvent(kind.name, kind.category, str(call), self.time,
                                              None))
                raise SkillCrashError(f"{kind.skill} raised during {call} ({kind.name})")
            self.events.append(FaultEvent(kind.name, kind.category, str(call), self.time,
                                          False if self.recovery else None))
            if kind.effect == "terminate":
                self._undo(call.name, step)
                if not self.recovery:
                    raise ScenarioTerminatedError(kind, call)
                self._strand(kind, call.name, step)
                symbol = INTERNAL_ERROR if kind.reports == INTERNAL_ERROR else None
                reason = f"{kind.name}: the skill's diagnostics report it"
                detail = {"fault": kind.name, "event": len(self.events) - 1}
                if symbol is not None:
                    return Outcome(symbol, reason, detail)
                index = 2
                break
            index, reason = 3 - index, f"{kind.name}: {reason}"
            if self.recovery:  # the skill's confidence in its answer is low
                detail = {"fault": kind.name, "event": len(self.events) - 1,
                          "uncertain": True}
        outcome = self.planner.outcome(action, index, reason)
        if call.name == "call":  # what the notifier reports of a call (carebook.tasks.notifier)
            detail = {**detail, "contact": call.args[0], "emergency": False,
                      "delivered": index == 1}
        return Outcome(outcome.symbol, reason, detail) if detail else outcome

    def wait(self, seconds: float) -> None:
        """Let simulated time pass (a recovery's re-localisation, waiting for the person)."""
        self.time += seconds

    def recheck_intake(self) -> Outcome:
        """Perc3 again after an uncertain recognition: look at the table and the pill box's
        compartment (empty once the dose was taken while the robot watched)."""
        self.time += DURATIONS[("monitor_intake", "")] / 2
        if self.intake_happened:
            return Outcome("intake_detected", "the compartment of this dose is empty")
        return Outcome("intake_not_detected", "the dose is still in its compartment")

    def _strand(self, kind: FaultKind, task: str, step: str) -> None:
        """Leave the world as a diagnosed ``terminate`` fault leaves it."""
        if kind.reports == INTERNAL_ERROR:
            self.arm_fault = True
        if task == "fetch_pill_box" and step == "grasp":
            self.box = "shelf"  # the grasp never closed: the box is where it stood
        if task == "fetch_pill_box" and step == "navigate":
            self.robot_at = "shelf_misparked"
        if task == "request_medication":
            self.person_back_at = self.time + (kind.recovery.seconds if kind.recovery
                                               else 180.0)

    # -- the skills as designed ------------------------------------------------------
    def _nominal(self, task: str, step: str) -> tuple[int, str]:
        """Observation index (1 = w1) of a call in the current state, with a reason."""
        t = self.truth
        if task == "look_for_person":
            self.person_found = True
            return 1, "found the person"
        if task in ("search_and_approach_person", "approach_person"):
            if not self.person_found:
                return 2, "the person was not found yet"
            self.robot_at = "person"
            return 1, "beside the person"
        if task == "remind_medication":
            if self.robot_at != "person":
                return 2, "the person did not hear the reminder"
            return (1, "the person says it was taken") if t.taken else (
                2, "the person says not yet")
        if task == "fetch_pill_box":
            return self._fetch(step)
        if task == "bring_pill_box":
            if self.box != "held":
                return 2, "not holding the pill box"
            if step == "navigate":
                self.robot_at = "table"
                return 1, "parked at the table"
            if self.robot_at != "table":
                return 2, "not at the table"
            self.box = "table"
            return 1, "the pill box is on the table"
        if task == "request_medication":
            if self.time < self.person_back_at:
                return 2, "the person is busy with something else"
            accepts = self.box == "table" and not t.taken and t.follows_request
            self.asked = self.asked or accepts
            return (1, "the person accepts") if accepts else (2, "the person dismisses the robot")
        if task == "monitor_intake":
            if self.asked and not t.taken:
                t.taken = self.intake_happened = True
                return 1, "the intake was seen"
            return 2, "no intake seen"
        if task == "call":
            return 1, "the relative was informed"
        if task == "return_pill_box":
            if step == "grasp":
                if self.box != "table":
                    return 2, "the pill box is not on the table"
                self.box = "held"
                return 1, "holding the pill box"
            if self.box != "held":
                return 2, "not holding the pill box"
            self.box, self.robot_at = "shelf", "shelf"
            return 1, "the pill box is back on its shelf"
        if task == "monitor":
            self.robot_at = "dock"
            return 1, "back at the parking position, monitoring"
        if task == "reset_task":
            self.arm_fault = False
            return 1, "the task was re-initialised"
        return 2, f"{INTERNAL_ERROR}: no skill for {task}"

    def _fetch(self, step: str) -> tuple[int, str]:
        """Fetch from wherever the box is: its shelf, or the floor after a slip."""
        if step == "navigate":
            self.robot_at = "shelf" if self.box != "floor" else "floor"
            return 1, f"parked at the pill box ({self.robot_at})"
        if self.robot_at != self.box and self.robot_at != "shelf":
            return 2, "not at the pill box"
        if step == "detect":
            self.box_detected = self.box in ("shelf", "floor") and self.robot_at == self.box
            return (1, "pill box detected") if self.box_detected else (2, "no pill box")
        if not self.box_detected or self.box not in ("shelf", "floor"):
            return 2, "no pill box to grasp"
        self.box = "held"
        return 1, "grasped the pill box"

    def _undo(self, task: str, step: str) -> None:
        """A terminated skill leaves the world as the fault left it (the box not held)."""
        if task in ("fetch_pill_box", "bring_pill_box") and self.box == "held":
            self.box = "floor"


def _uses_arm(task: str, step: str) -> bool:
    """Whether a call moves the arm (refused while its controller is faulted)."""
    return (task, step) in (("fetch_pill_box", "grasp"), ("bring_pill_box", "release"),
                            ("return_pill_box", "grasp"), ("return_pill_box", "release"))
