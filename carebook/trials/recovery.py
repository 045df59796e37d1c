"""carebook's recovery beyond the seed: diagnose a failed skill and run it again in the
world (issue 13, item 4; seed 001 §6 lists the failures its pipeline "was unable to
recover" from).

With recovery on, :class:`~carebook.trials.ramcip_world.RamcipWorld` lets the skills'
diagnostics catch a fault: the call reports its failure (or ``internal_error``) and
names the fault in its detail, or reports an answer with low confidence (``uncertain``).
:class:`RecoveringExecutor` stands between the decider and the world: for such an
outcome it runs the fault kind's strategy — real calls in the same world, which meet the
fault model again at its rates — and hands the decider the outcome the strategy ends
with.  A strategy that does not mend the failure hands over the failure observation, and
the decider chooses again (the POMDP retries or re-initialises with ``SysRes``; the plan
tree re-plans, which runs the step again).

The strategies, by the name a fault file gives (``recovery.strategy``):

* ``confirmation_question`` — ask the question again; the re-asked answer counts;
* ``observe_again`` — look at the pill box's compartment after an uncertain
  recognition of the intake;
* ``relocalise_and_repark`` — re-localise (the kind's seconds), park again;
* ``detect_again_and_regrasp`` — detect the box again, grasp again;
* ``replan_from_another_parking_pose`` — SysRes (the arm's controller after its
  time-out), park again, detect, grasp again;
* ``pick_up_again_from_the_floor`` — the slipped box: park at it, detect, grasp from
  the floor, then carry it on;
* ``replan_when_the_person_returns`` — wait for the person (the kind's seconds), ask
  again.

Recovery calls go into the episode's path, marked ``(recovery: strategy)``, and count
as steps: what recovery costs is measured with what it buys.
"""

from __future__ import annotations

from collections.abc import Callable

from carebook.tasks.contract import Outcome, TaskCall

#: How deep a recovery's own re-runs may recover again.
MAX_DEPTH = 2


class RecoveringExecutor:
    """Runs task calls in ``world``; with ``enabled``, recovers diagnosed faults.

    Parameters
    ----------
    world
        A :class:`~carebook.trials.ramcip_world.RamcipWorld`.
    enabled
        Whether recovery runs (the world must have been built with ``recovery=True``
        for its skills to report faults instead of ending the scenario).
    """

    def __init__(self, world, enabled: bool) -> None:
        self.world, self.enabled = world, enabled
        self.path: list[str] = []
        self._depth = 0
        self._strategy = ""

    def run(self, call: TaskCall) -> Outcome:
        """Carry out ``call`` (and, for a diagnosed fault, its recovery)."""
        outcome = self.world.run(call)
        self._note(call, outcome)
        name = outcome.detail.get("fault") if outcome.detail else None
        if not self.enabled or name is None or self._depth >= MAX_DEPTH:
            return outcome
        kind = next((k for k in self.world.faults.kinds if k.name == name), None)
        if kind is None or kind.recovery is None:
            return outcome
        event = self.world.events[outcome.detail["event"]]
        strategy = kind.recovery.strategy
        outer, self._strategy = self._strategy, strategy
        self._depth += 1
        try:
            self.world.wait(kind.recovery.seconds)
            final = STRATEGIES[strategy](self, call, outcome)
        finally:
            self._depth -= 1
            self._strategy = outer
        event.recovered = self._mended(call, kind.effect, final)
        event.strategy = strategy
        return final

    def action(self, name: str) -> Outcome:
        """Run a Table-1 action's task (``"Perc2"``) as part of a recovery."""
        return self.run(self.world.planner.task_call(name))

    def succeeded(self, call: TaskCall, outcome: Outcome) -> bool:
        """Whether ``outcome`` is the call's success observation (``w1``)."""
        binding = self.world.planner.bindings[self.world.planner.action_for(call)]
        return outcome.symbol == binding.w1

    def _mended(self, call: TaskCall, effect: str, final: Outcome) -> bool:
        if effect == "flip":  # an answer is mended once it is trusted, whatever it says
            return not (final.detail or {}).get("uncertain", False)
        return self.succeeded(call, final)

    def _note(self, call: TaskCall, outcome: Outcome) -> None:
        mark = f" (recovery: {self._strategy})" if self._strategy else ""
        self.path.append(f"{call} -> {outcome.symbol}{mark}")


Strategy = Callable[[RecoveringExecutor, TaskCall, Outcome], Outcome]


def _ask_again(ex: RecoveringExecutor, call: TaskCall, outcome: Outcome) -> Outcome:
    return ex.run(call)


def _observe_again(ex: RecoveringExecutor, call: TaskCall, outcome: Outcome) -> Outcome:
    checked = ex.world.recheck_intake()
    ex.path.append(f"{call} -> {checked.symbol} (recovery: observe_again, the pill box's "
                   "compartment)")
    return checked


def _park_again(ex: RecoveringExecutor, call: TaskCall, outcome: Outcome) -> Outcome:
    return ex.run(call)


def _regrasp(ex: RecoveringExecutor, call: TaskCall, outcome: Outcome) -> Outcome:
    seen = ex.action("Perc2")
    return ex.run(call) if ex.succeeded(ex.world.planner.task_call("Perc2"), seen) else outcome


def _from_another_pose(ex: RecoveringExecutor, call: TaskCall, outcome: Outcome) -> Outcome:
    ex.action("SysRes")
    for step in ("Act2", "Perc2"):
        got = ex.action(step)
        if not ex.succeeded(ex.world.planner.task_call(step), got):
            return outcome
    return ex.run(call)


def _from_the_floor(ex: RecoveringExecutor, call: TaskCall, outcome: Outcome) -> Outcome:
    for step in ("Act2", "Perc2", "Act3"):
        got = ex.action(step)
        if not ex.succeeded(ex.world.planner.task_call(step), got):
            return outcome
    return ex.run(call)


#: The strategies a fault file may name (module docstring).
STRATEGIES: dict[str, Strategy] = {
    "confirmation_question": _ask_again,
    "observe_again": _observe_again,
    "relocalise_and_repark": _park_again,
    "detect_again_and_regrasp": _regrasp,
    "replan_from_another_parking_pose": _from_another_pose,
    "pick_up_again_from_the_floor": _from_the_floor,
    "replan_when_the_person_returns": _ask_again,
}
