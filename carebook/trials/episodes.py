"""One trial episode from its spec: bounded, seeded, always ending in a terminal state.

An :class:`EpisodeSpec` is plain data (it travels to a process pool or a Dask worker);
:func:`run_spec` turns it into an :class:`EpisodeRecord` and never raises: a crashed
episode is recorded with its traceback and the batch goes on.

Terminal states: ``completed`` (the decider sent the robot back to monitoring with a
verdict), ``aborted`` (the plan tree could not go on), ``terminated`` (a fault the
pipeline could not recover ended the scenario, seed 001 §6), ``step_limit``,
``time_limit``, ``crashed``.

Scoring (seed 001 §6): "a repetition was marked as correct only when the robot had
returned to the monitoring state, disengaged from the scenario and was aware about
whether the participant had taken the medication" — an episode is correct when it is
``completed``, its verdict matches the world's ground truth and the verdict's belief is
decided (≥ ``KNOWS`` either way).  An incorrect episode is attributed to the Table 3
category of the first fault that struck and was not recovered, else to ``other``.

The care protocols of seed 000 (``medication``, ``wandering``, a protocol folder) run on
the pybullet home through :func:`carebook.executive.run_protocol`, with the fault file's
hub faults injected when the trigger fires; such an episode is correct when its verdict
is not ``aborted``.
"""

from __future__ import annotations

import functools
import random
import traceback
from dataclasses import asdict, dataclass, field
from typing import Any

from carebook.trials.faults import FaultModel

#: The RAMCIP scenario's name for ``carebook trial``.
RAMCIP = "ramcip"
#: A verdict's belief must be at least this far to either side to count as knowing.
KNOWS = 0.8
#: The RAMCIP scenario's deciders: the POMDP, the plan tree, Table 1's fixed script.
RAMCIP_DECIDERS = ("pomdp", "plan", "script")
#: Bounds of one RAMCIP episode: task calls and simulated seconds.
MAX_STEPS = 60
MAX_SIMULATED_S = 3600.0


@dataclass(frozen=True)
class EpisodeSpec:
    """Everything one episode needs: picklable, the same on any worker."""

    scenario: str  # "ramcip", "medication", "wandering" or a protocol folder
    seed: int
    faults: FaultModel
    decider: str = "pomdp"  # "pomdp" | "plan" | "script" (RAMCIP_DECIDERS)
    recovery: bool = False
    version: int | None = None
    store: str | None = None
    profile: str = "middle"
    index: int = 0
    world: str = "tasks"  # ramcip: "tasks" (RamcipWorld) or "home" (the pybullet home)


@dataclass
class EpisodeRecord:
    """How one episode ended, scored; plain data for tables, JSON and plots."""

    index: int
    seed: int
    scenario: str
    decider: str
    recovery: bool
    terminal: str
    correct: bool
    category: str | None  # Table 3 category of an incorrect episode
    verdict: str | None = None
    belief: float | None = None
    truth: bool | None = None  # ground truth: the medication was taken
    steps: int = 0
    simulated_s: float = 0.0
    calls_made: int = 0  # calls for help (a relative, a caregiver, the police)
    faults: list[dict] = field(default_factory=list)
    path: list[str] = field(default_factory=list)
    traceback: str | None = None

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


def run_spec(spec: EpisodeSpec) -> EpisodeRecord:
    """Run one episode; a crash becomes a ``crashed`` record with its traceback."""
    try:
        if spec.scenario == RAMCIP and spec.world == "home":
            from carebook.trials.ramcip_home import run_home_spec

            return run_home_spec(spec)
        if spec.scenario == RAMCIP:
            return _ramcip(spec)
        return _protocol(spec)
    except Exception:
        return EpisodeRecord(spec.index, spec.seed, spec.scenario, spec.decider,
                             spec.recovery, "crashed", False, "crashed",
                             traceback=traceback.format_exc())


@functools.lru_cache(maxsize=4)
def _pomdp(profile: str):
    """The model, tables and PBVI vectors, solved once per process (seeded: identical)."""
    from carebook.pomdp.model import RamcipModel
    from carebook.pomdp.parameters import load_parameters
    from carebook.pomdp.pbvi import PbviOptions, solve_pbvi
    from carebook.pomdp.tables import build_tables

    model = RamcipModel(load_parameters(profile=profile))
    tables = build_tables(model)
    return model, tables, solve_pbvi(tables, PbviOptions())


@functools.lru_cache(maxsize=1)
def _ramcip_protocol():
    """``pddl/ramcip``, loaded and checked once per process."""
    from carebook.executive.ramcip_plan import ramcip_protocol

    return ramcip_protocol()


def ramcip_decider(name: str, profile: str = "middle"):
    """A decider of the RAMCIP scenario by name (:data:`RAMCIP_DECIDERS`).

    ``pomdp``: RAMCIP's POMDP decider (PBVI); ``plan``: the plan tree of the contingent
    protocol ``pddl/ramcip`` (seed 000's planner on the same task calls); ``script``:
    Table 1's fixed script, observations taken at face value.
    """
    if name == "plan":
        from carebook.executive.ramcip_plan import RamcipPlanDecider

        return RamcipPlanDecider(_ramcip_protocol())
    from carebook.pomdp.decider import POMDPDecider
    from carebook.pomdp.simulation import ScriptDecider

    model, tables, alphas = _pomdp(profile)
    if name == "pomdp":
        return POMDPDecider(model, alphas=alphas, tables=tables, max_steps=MAX_STEPS)
    if name == "script":
        return ScriptDecider(model, max_steps=MAX_STEPS)
    raise ValueError(f"decider must be one of {', '.join(RAMCIP_DECIDERS)}, not {name!r}")


def _ramcip(spec: EpisodeSpec) -> EpisodeRecord:
    from carebook.tasks.contract import Situation
    from carebook.trials.ramcip_world import RamcipWorld, ScenarioTerminatedError
    from carebook.trials.recovery import RecoveringExecutor

    model, _, _ = _pomdp(spec.profile)
    person = model.params.person  # the behaviour profile's two probabilities
    world = RamcipWorld(spec.faults, spec.recovery, spec.seed, person["taken_before"],
                        person["follows_request"])
    executor = RecoveringExecutor(world, spec.recovery)
    decider = ramcip_decider(spec.decider, spec.profile)
    decider.start(Situation("medication", world.time, "medication time 20:00"))
    path = executor.path
    terminal, last = None, None
    while terminal is None and not decider.done:
        if len(path) >= MAX_STEPS:
            terminal = "step_limit"
        elif world.time - world.start > MAX_SIMULATED_S:
            terminal = "time_limit"
        elif (call := decider.next_task()) is None:
            break
        else:
            try:
                outcome = executor.run(call)
            except ScenarioTerminatedError:
                path.append(f"{call} -> terminated")
                terminal = "terminated"
                break
            decider.observe(outcome)
            last = call
    verdict = decider.verdict
    if terminal is None:
        if verdict is not None and verdict.kind == "aborted":
            terminal = "aborted"
        else:
            terminal = "completed" if decider.done and last is not None and \
                last.name == "monitor" else "step_limit"
    verdict = verdict if terminal == "completed" else None
    kind = verdict.kind if verdict else None
    belief = verdict.belief if verdict else None
    knows = belief is None or belief >= KNOWS or belief <= 1 - KNOWS
    correct = (terminal == "completed" and knows
               and (kind == "medication_taken") == world.truth.taken)
    category = None
    if not correct:
        unrecovered = [e for e in world.events if not e.recovered]
        category = unrecovered[0].category if unrecovered else "other"
    return EpisodeRecord(spec.index, spec.seed, spec.scenario, spec.decider, spec.recovery,
                         terminal, correct, category, kind, belief, world.truth.taken,
                         len(path), world.time - world.start,
                         sum(p.startswith("call(") for p in path),
                         [e.to_json() for e in world.events], list(path))


def _protocol(spec: EpisodeSpec) -> EpisodeRecord:
    from carebook.executive import run_protocol

    if spec.decider != "plan":
        raise ValueError("the care protocols run the plan-tree decider; the POMDP decider "
                         "runs the ramcip scenario")
    drawn: list[dict] = []

    def inject(home) -> None:
        drawn.extend(inject_hub_faults(home, spec.faults, spec.seed))

    result = run_protocol(spec.scenario, seed=spec.seed, profile=spec.profile,
                          version=spec.version, store=spec.store, on_trigger=inject)
    verdict = result.verdict.kind
    correct = verdict != "aborted"
    return EpisodeRecord(spec.index, spec.seed, spec.scenario, spec.decider, spec.recovery,
                         "completed" if correct else "aborted", correct,
                         None if correct else "other", verdict, result.verdict.belief, None,
                         len(result.steps), result.simulated_s, len(result.calls), drawn,
                         [f"{s.task}({', '.join(s.args)}) -> {s.outcome}"
                          for s in result.steps])


def inject_hub_faults(home, faults: FaultModel, seed: int) -> list[dict]:
    """Draw the fault file's hub faults for this episode and inject them from now on.

    Each sensor of the hub, in id order, gets each kind with its per-episode rate.
    """
    from carebook.home.sensors import Delay, Dropout, Stuck

    rng = random.Random(seed * 7919 + 17)
    now = home.clock.now
    injected = []
    for sensor in sorted(home.hub.sensor_ids):
        for fault in faults.sensors:
            if rng.random() >= fault.rate:
                continue
            if fault.kind == "dropout":
                made = Dropout(sensor, now, None, fault.probability)
            elif fault.kind == "delay":
                made = Delay(sensor, now, None, fault.seconds)
            else:
                made = Stuck(sensor, now, None, home.hub.state(sensor))
            home.hub.inject(made)
            injected.append({"kind": fault.kind, "sensor": sensor, "time": now})
    return injected
