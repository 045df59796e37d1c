"""A trial and its comparisons summed up: what ``carebook trial`` prints, writes as JSON
and draws into its report (seed 001 §6, Tables 2 and 3; issue 13, items 3-5).

Arms of a comparison run the same episodes (the same seeds, the same fault draws in the
same order) and differ in one thing: the decider, the recovery, or the protocol version.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from carebook.trials.batch import Trial, run_trial
from carebook.trials.episodes import RAMCIP
from carebook.trials.faults import FaultModel
from carebook.trials.tables import (
    SEED_TABLE2,
    ErrorRow,
    PairedRow,
    SuccessRate,
    error_categories,
    format_errors,
    format_paired,
    paired,
    success_rate,
)


@dataclass
class Comparison:
    """Arm ``b`` against arm ``a`` over the same episodes."""

    name: str
    a: str
    b: str
    rate_a: SuccessRate
    rate_b: SuccessRate
    rows: list[PairedRow]


@dataclass
class TrialSummary:
    """The main trial's tables and the paired comparisons run beside it."""

    trial: Trial
    success: SuccessRate
    errors: list[ErrorRow]
    terminals: dict[str, int]
    comparisons: list[Comparison] = field(default_factory=list)
    arms: dict[str, Trial] = field(default_factory=dict)

    def to_json(self, records: bool = True) -> dict:
        return {"trial": {k: v for k, v in self.trial.to_json().items()
                          if records or k != "records"},
                "episodes_per_s": self.trial.episodes_per_s,
                "table2": self.success.__dict__, "seed_table2": SEED_TABLE2,
                "table3": [r.__dict__ for r in self.errors], "terminals": self.terminals,
                "comparisons": [{"name": c.name, "a": c.a, "b": c.b,
                                 "rate_a": c.rate_a.__dict__, "rate_b": c.rate_b.__dict__,
                                 "rows": [r.__dict__ for r in c.rows]}
                                for c in self.comparisons]}


def summarise(trial: Trial) -> TrialSummary:
    """Table 2, Table 3 and the terminal states of one trial."""
    return TrialSummary(trial, success_rate(trial.records), error_categories(trial.records),
                        dict(sorted(Counter(r.terminal for r in trial.records).items())))


def arm_label(options: dict) -> str:
    """``pomdp, recovery off`` / ``plan, version 2``."""
    words = [str(options.get("decider"))]
    if options.get("version"):
        words.append(f"version {options['version']}")
    words.append("recovery on" if options.get("recovery") else "recovery off")
    return ", ".join(words)


def compare(main: Trial, faults: FaultModel, *, store: str | None = None,
            workers: int = 1, dask=None, progress: bool = False) -> TrialSummary:
    """Summarise ``main`` and run its paired arms on the same seeds.

    For ``ramcip``: the plan tree (``pddl/ramcip``) against the POMDP, Table 1's fixed
    script against the POMDP, and recovery flipped; for a care protocol run at a
    version: the baseline (version 0).
    """
    summary = summarise(main)
    options = dict(main.options)
    episodes = len(main.records)
    arms: list[tuple[str, dict]] = []
    home = options.get("world") == "home"
    if main.scenario == RAMCIP:
        other = "plan" if options["decider"] == "pomdp" else "pomdp"
        arms.append(("deciders", {**options, "decider": other}))
        if home:
            pass  # the home runs the plan tree and the POMDP; its skills fail on their own
        elif "script" not in (options["decider"], other):
            arms.append(("script", {**options, "decider": "script"}))
        if not home:
            arms.append(("recovery", {**options, "recovery": not options["recovery"]}))
    elif options.get("version"):
        arms.append(("versions", {**options, "version": None}))
    for name, arm in arms:
        trial = run_trial(main.scenario, episodes, main.seed, faults,
                          decider=arm["decider"], recovery=arm["recovery"],
                          version=arm["version"], store=store, profile=arm["profile"],
                          workers=workers, dask=dask, progress=progress,
                          world=arm.get("world", "tasks"))
        first, second = (trial, main) if name == "versions" else (main, trial)
        if name == "recovery" and options["recovery"]:
            first, second = trial, main  # always recovery off -> on
        if name == "deciders" and options["decider"] == "pomdp":
            first, second = trial, main  # always plan (or script) -> pomdp
        if name == "script":
            pomdp = main if options["decider"] == "pomdp" else summary.arms.get(
                arm_label({**options, "decider": "pomdp"}), main)
            first, second = trial, pomdp  # the fixed script -> the POMDP
        summary.arms[arm_label(arm)] = trial
        summary.comparisons.append(Comparison(
            name, arm_label(first.options), arm_label(second.options),
            success_rate(first.records), success_rate(second.records),
            paired(first.records, second.records)))
    return summary


def describe(summary: TrialSummary) -> str:
    """The trial in words: what ran, Table 2, Table 3, terminal states, comparisons."""
    t = summary.trial
    lines = [f"{t.scenario}: {len(t.records)} episodes, seed {t.seed}, faults {t.faults}, "
             f"{arm_label(t.options)} ({t.engine}, {t.wall_s:.1f} s, "
             f"{t.episodes_per_s:.2f} episodes/s)"]
    if t.scenario == RAMCIP and t.options.get("world") == "home":
        lines.append("  (the RAMCIP scenario on the pybullet home: the real task layer, its "
                     "skills failing on their own; plan = the plan tree of pddl/ramcip)")
    elif t.scenario == RAMCIP:
        lines.append("  (the RAMCIP scenario runs on carebook.trials.ramcip_world, a simulated "
                     "world of task calls; plan = the plan tree of pddl/ramcip, script = "
                     "Table 1's fixed script)")
    if t.scenario == RAMCIP:
        seed = SEED_TABLE2["correct"] / SEED_TABLE2["runs"]
        lines.append(f"Table 2: {summary.success}   seed: {SEED_TABLE2['correct']} of "
                     f"{SEED_TABLE2['runs']} = {100 * seed:.2f} %")
        lines.append("Table 3:")
        lines += ["  " + line for line in format_errors(summary.errors).splitlines()]
    else:
        lines.append(f"ended with a verdict (not aborted): {summary.success}")
        lines.append("verdicts: " + ", ".join(f"{k} {v}" for k, v in sorted(
            Counter(r.verdict or r.terminal for r in t.records).items())))
        faulted = sum(bool(r.faults) for r in t.records)
        lines.append(f"episodes with hub faults injected: {faulted}")
    lines.append("terminal states: " + ", ".join(f"{k} {v}" for k, v in
                                                  summary.terminals.items()))
    crashed = [r for r in t.records if r.terminal == "crashed"]
    if crashed:
        last = crashed[0].traceback.strip().splitlines()[-1]
        lines.append(f"crashed: {len(crashed)} episode(s), first (seed {crashed[0].seed}): "
                     f"{last}  (--json has each traceback)")
    for c in summary.comparisons:
        lines.append(f"paired comparison ({c.name}), a = {c.a}, b = {c.b}:")
        lines.append(f"  a: {c.rate_a}")
        lines.append(f"  b: {c.rate_b}")
        lines += ["  " + line for line in format_paired(c.rows, "a", "b").splitlines()]
    return "\n".join(lines)
