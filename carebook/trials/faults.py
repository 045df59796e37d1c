"""Fault models as data: per-skill failure kinds and rates (``assets/faults/*.yaml``).

Seed 001 §6 (Table 3) names what went wrong in 16 of RAMCIP's 84 runs: the robot parked
with the wrong orientation (localisation), the activity was misrecognised, an arm
trajectory timed out or a grasp pose was wrong or the pill box slipped (planning), an
answer was misheard (communication), the person started another task (other).  A fault
file lists such kinds, each striking one task call (``task`` and, for a task that covers
several Table-1 actions, its ``step`` — the first argument) with a probability ``rate``
per call, and says what it does:

* ``terminate`` -- the skill fails in a way the seed's pipeline could not mitigate; the
  scenario is terminated (seed §6: "the robot was unable to recover ... and the scenario
  was terminated");
* ``flip`` -- the task reports the other observation (a misheard "yes", a missed intake);
* ``crash`` -- the skill's software raises (tests that a batch survives a crashed episode).

``recovery`` names carebook's strategy for the kind (re-localise and re-park, grasp
again, a confirmation question, re-observation, waiting for the person; the strategies
of :mod:`carebook.trials.recovery`) and the simulated seconds its diagnosis costs; with
recovery on, a fault is caught by the skill's diagnostics and the strategy re-runs the
skill in the world — whether it works is what the re-runs meet, not a number in the
file.  ``reports`` is what the failed call returns to the decider: its ``failure``
observation (default) or ``internal_error`` (the diagnostics of §5.2, which ``SysRes``
clears).  Trials run with recovery on or off.  ``sensors`` are the smart home's hub faults for the
care-protocol trials (``carebook.home.sensors``: ``dropout``, ``stuck``, ``delay``), each
with a per-episode, per-sensor rate.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from carebook.errors import CarebookError
from carebook.resources import asset_path
from carebook.text_files import read_text

#: Table 3's error categories, in its order.
CATEGORIES = ("localisation", "action_recognition", "planning", "communication", "other")
EFFECTS = ("terminate", "flip", "crash")
SENSOR_FAULTS = ("dropout", "stuck", "delay")
BUILT_IN = ("none", "paper")


class FaultFileError(CarebookError, ValueError):
    """A fault file that does not fit the schema: names the file and the field."""


REPORTS = ("failure", "internal_error")


@dataclass(frozen=True)
class Recovery:
    """carebook's recovery for a fault kind: the strategy that re-runs the skill and
    the simulated time its diagnosis takes (re-localising, waiting for the person)."""

    strategy: str
    seconds: float  # [s]


@dataclass(frozen=True)
class FaultKind:
    """One kind of failure of one skill, struck with probability ``rate`` per call."""

    name: str
    skill: str
    task: str
    step: str | None
    category: str
    effect: str
    rate: float
    recovery: Recovery | None = None
    source: str = ""
    target: int | None = None  # runs of the seed's 84 this kind is calibrated to
    reports: str = "failure"  # what a caught fault returns: failure | internal_error

    def strikes(self, task: str, args: tuple[str, ...]) -> bool:
        """Whether a call of ``task`` with ``args`` is one this kind can strike."""
        return task == self.task and (self.step is None or (args[:1] == (self.step,)))


@dataclass(frozen=True)
class SensorFault:
    """A hub fault drawn per episode and sensor (``carebook.home.sensors``)."""

    kind: str  # dropout | stuck | delay
    rate: float  # P(a given sensor has it in an episode)
    probability: float = 1.0  # dropout: P(an event is lost)
    seconds: float = 30.0  # delay: how late


@dataclass(frozen=True)
class FaultModel:
    """A fault file: its kinds and hub faults (``FaultModel.none()`` has neither)."""

    name: str
    kinds: tuple[FaultKind, ...] = ()
    sensors: tuple[SensorFault, ...] = ()
    about: str = ""
    path: str = ""
    targets: dict[str, int] = field(default_factory=dict)  # Table 3 counts calibrated to

    @classmethod
    def none(cls) -> FaultModel:
        return cls("none", about="no faults: every skill works as designed")

    def for_call(self, task: str, args: tuple[str, ...]) -> list[FaultKind]:
        """The kinds that can strike this call, in the file's order."""
        return [k for k in self.kinds if k.strikes(task, args)]

    def with_rates(self, rates: dict[str, float]) -> FaultModel:
        """The same model with some kinds' rates replaced (a what-if, or calibration)."""
        kinds = tuple(FaultKind(**{**k.__dict__, "rate": rates.get(k.name, k.rate)})
                      for k in self.kinds)
        return FaultModel(self.name, kinds, self.sensors, self.about, self.path,
                          dict(self.targets))


def load_faults(name_or_path: str | os.PathLike[str]) -> FaultModel:
    """Read ``none``, ``paper`` (``assets/faults/paper.yaml``) or a fault file.

    Raises
    ------
    FaultFileError
        Naming the file and the field, for a missing file, bad YAML, an unknown key, a
        category outside Table 3's, an unknown effect, or a rate outside [0, 1].
    """
    text = str(name_or_path)
    if text == "none":
        return FaultModel.none()
    path = asset_path("faults", f"{text}.yaml") if text in BUILT_IN else Path(text)
    raw = read_text(path, lambda why: FaultFileError(f"{path}: {why}"))
    try:
        data = yaml.safe_load(raw)
    except yaml.YAMLError as error:
        raise FaultFileError(f"{path}: not valid YAML: {error}") from None
    return _model(data, path)


def _model(data: Any, path: Path) -> FaultModel:
    where = str(path)
    _mapping(data, where, "the file", {"name", "about", "faults", "sensors", "targets"})
    faults = data.get("faults") or {}
    _mapping(faults, where, "faults", None)
    kinds = tuple(_kind(str(n), spec, where) for n, spec in faults.items())
    sensors_data = data.get("sensors") or {}
    _mapping(sensors_data, where, "sensors", set(SENSOR_FAULTS))
    sensors = tuple(_sensor(str(n), spec, where) for n, spec in sensors_data.items())
    targets = data.get("targets") or {}
    _mapping(targets, where, "targets", set(CATEGORIES))
    for category, count in targets.items():
        if not isinstance(count, int) or count < 0:
            raise FaultFileError(f"{where}: targets.{category}: expected a count >= 0, "
                                 f"got {count!r}")
    return FaultModel(str(data.get("name", path.stem)), kinds, sensors,
                      str(data.get("about", "")), where, dict(targets))


def _kind(name: str, spec: Any, where: str) -> FaultKind:
    at = f"faults.{name}"
    _mapping(spec, where, at, {"skill", "task", "step", "category", "effect", "rate",
                               "recovery", "source", "target", "reports"})
    for key in ("skill", "task", "category", "effect", "rate"):
        if key not in spec:
            raise FaultFileError(f"{where}: {at}.{key}: missing")
    if spec["category"] not in CATEGORIES:
        raise FaultFileError(f"{where}: {at}.category: {spec['category']!r} is not one of "
                             f"Table 3's: {', '.join(CATEGORIES)}")
    if spec["effect"] not in EFFECTS:
        raise FaultFileError(f"{where}: {at}.effect: {spec['effect']!r} is not one of "
                             f"{', '.join(EFFECTS)}")
    recovery = None
    if spec.get("recovery") is not None:
        r = spec["recovery"]
        _mapping(r, where, f"{at}.recovery", {"strategy", "seconds"})
        if "strategy" not in r:
            raise FaultFileError(f"{where}: {at}.recovery.strategy: missing")
        from carebook.trials.recovery import STRATEGIES

        if r["strategy"] not in STRATEGIES:
            raise FaultFileError(f"{where}: {at}.recovery.strategy: {r['strategy']!r} is "
                                 f"not one of {', '.join(STRATEGIES)}")
        recovery = Recovery(str(r["strategy"]),
                            _seconds(r.get("seconds", 30.0), where, f"{at}.recovery.seconds"))
    reports = spec.get("reports", "failure")
    if reports not in REPORTS:
        raise FaultFileError(f"{where}: {at}.reports: {reports!r} is not one of "
                             f"{', '.join(REPORTS)}")
    step = spec.get("step")
    return FaultKind(name, str(spec["skill"]), str(spec["task"]),
                     None if step is None else str(step), spec["category"], spec["effect"],
                     _probability(spec["rate"], where, f"{at}.rate"), recovery,
                     str(spec.get("source", "")), _count(spec.get("target"), where, at),
                     str(reports))


def _sensor(kind: str, spec: Any, where: str) -> SensorFault:
    at = f"sensors.{kind}"
    _mapping(spec, where, at, {"rate", "probability", "seconds"})
    if "rate" not in spec:
        raise FaultFileError(f"{where}: {at}.rate: missing")
    return SensorFault(kind, _probability(spec["rate"], where, f"{at}.rate"),
                       _probability(spec.get("probability", 1.0), where, f"{at}.probability"),
                       _seconds(spec.get("seconds", 30.0), where, f"{at}.seconds"))


def _mapping(value: Any, where: str, at: str, allowed: set[str] | None) -> None:
    if not isinstance(value, dict):
        raise FaultFileError(f"{where}: {at}: expected a mapping, got {type(value).__name__}")
    if allowed is not None:
        unknown = sorted(str(k) for k in value if k not in allowed)
        if unknown:
            prefix = "" if at == "the file" else f"{at}."
            raise FaultFileError(f"{where}: {prefix}{unknown[0]}: unknown field; accepted: "
                                 f"{', '.join(sorted(allowed))}")


def _probability(value: Any, where: str, at: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not 0 <= value <= 1:
        raise FaultFileError(f"{where}: {at}: expected a probability in [0, 1], got {value!r}")
    return float(value)


def _count(value: Any, where: str, at: str) -> int | None:
    if value is not None and (isinstance(value, bool) or not isinstance(value, int)
                              or value < 0):
        raise FaultFileError(f"{where}: {at}.target: expected a count >= 0, got {value!r}")
    return value


def _seconds(value: Any, where: str, at: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or value < 0:
        raise FaultFileError(f"{where}: {at}: expected seconds >= 0, got {value!r}")
    return float(value)
