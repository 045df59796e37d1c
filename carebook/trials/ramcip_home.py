"""RAMCIP trial episodes on the pybullet home: the real task layer, not the world of task
calls (issue 13, item 5; ``carebook trial ramcip --world home``).

Each episode is one evening of the simulated home drawn from the behaviour profile
(``--script routine``): the schedule triggers, the decider drives the registered RAMCIP
tasks (:mod:`carebook.tasks.ramcip`) — navigation, grasping, perception on pybullet —
and the verdict is scored against the person's log, as in
:mod:`carebook.trials.episodes`.  ``pomdp`` runs :func:`carebook.executive.ramcip.
run_ramcip`; ``plan`` runs the plan tree of ``pddl/ramcip`` on the same home set-up
(``decider="plan"``).  The
skills fail on their own here, so the fault file's per-call kinds do not apply; its hub
faults (dropout, stuck) are injected when the trigger fires.  An incorrect episode is
attributed to Table 3's category of its first failed step.

Slow: an evening takes tens of seconds to minutes of wall time; run a handful of
episodes (``--episodes 3``), on ``--workers`` or Dask for more.
"""

from __future__ import annotations

from typing import Any

from carebook.trials.episodes import KNOWS, EpisodeRecord, EpisodeSpec, inject_hub_faults

#: Table 3's category of a failed step, by task and step (the seed's §6 attribution).
STEP_CATEGORIES = {
    ("fetch_pill_box", "navigate"): "localisation",
    ("fetch_pill_box", "detect"): "localisation",
    ("bring_pill_box", "navigate"): "localisation",
    ("fetch_pill_box", "grasp"): "planning",
    ("bring_pill_box", "release"): "planning",
    ("return_pill_box", "grasp"): "planning",
    ("return_pill_box", "release"): "planning",
    ("monitor_intake", ""): "action_recognition",
    ("look_for_person", ""): "localisation",
    ("search_and_approach_person", ""): "localisation",
    ("approach_person", ""): "localisation",
}
#: Outcomes that are a step's failure (the other outcome of a sensing step is an answer).
FAILURES = ("not_parked_at_shelf", "not_parked_at_table", "pill_box_not_detected",
            "pill_box_not_grasped", "pill_box_not_released", "person_is_not_approached",
            "person_is_not_found", "internal_error", "timed_out")


def run_home_spec(spec: EpisodeSpec) -> EpisodeRecord:
    """One RAMCIP evening on the home, scored (module docstring)."""
    drawn: list[dict] = []

    def inject(home) -> None:
        drawn.extend(inject_hub_faults(home, spec.faults, spec.seed))

    if spec.decider not in ("pomdp", "plan"):
        raise ValueError(f"--world home runs the pomdp or the plan decider, not "
                         f"{spec.decider!r}")
    from carebook.executive.ramcip import run_ramcip

    result = run_ramcip(seed=spec.seed, profile=spec.profile, script="routine",
                        decider=spec.decider, on_trigger=inject)
    episode, taken = result.episode, result.taken
    return _record(spec, episode, taken, drawn)


def _record(spec: EpisodeSpec, episode: Any, taken: bool, drawn: list[dict]) -> EpisodeRecord:
    steps = episode.steps
    verdict = episode.verdict
    back = bool(steps) and steps[-1].task == "monitor"
    medication = verdict.kind in ("medication_taken", "medication_not_taken")
    terminal = ("completed" if back and medication else
                "aborted" if verdict.kind == "aborted" else "step_limit")
    belief = verdict.belief
    knows = belief is None or belief >= KNOWS or belief <= 1 - KNOWS
    correct = terminal == "completed" and knows and (verdict.kind == "medication_taken") == taken
    category = None
    if not correct:
        failed = next((s for s in steps if s.outcome in FAILURES), None)
        category = "other" if failed is None else STEP_CATEGORIES.get(
            (failed.task, failed.args[0] if failed.args else ""), "other")
        if failed is None and any(s.task == "remind_medication" for s in steps):
            category = "communication"  # every step worked: an answer was wrong
    return EpisodeRecord(spec.index, spec.seed, spec.scenario, spec.decider, spec.recovery,
                         terminal, correct, category, verdict.kind if medication else None,
                         belief, taken, len(steps), episode.simulated_s, len(episode.calls),
                         drawn, [f"{s.task}({', '.join(s.args)}) -> {s.outcome}"
                                 for s in steps])
