"""RAMCIP's medication-intake pipeline end to end on the robot (seed 001 §5–6, Fig. 13).

``run_ramcip(seed=..., profile=..., script=...)`` builds the simulated home (arm as
motors for manipulation), waits for the schedule's medication time, and lets the POMDP
decider (:class:`~carebook.pomdp.decider.POMDPDecider`, its offline policy solved once
and cached) drive the RAMCIP tasks (:mod:`carebook.tasks.ramcip`) through the executive
(:func:`~carebook.executive.episode.run_episode`) until the robot is back at monitoring.
The verdict — ``medication_taken`` / ``medication_not_taken`` with the belief — is
scored against the person's ground truth (``took_medication`` in ``home.person.log``),
as §6 scored the robot against the external camera.  The episode log (JSON lines)
carries, after each observation, a ``belief`` event.

``decider="plan"`` runs the plan tree of ``pddl/ramcip`` (the same scenario as a
contingent protocol, :mod:`carebook.executive.ramcip_plan`) on the same evening, for
comparison.
"""

from __future__ import annotations

import hashlib
import os
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from carebook.errors import CarebookError
from carebook.executive.episode import EpisodeResult, run_episode
from carebook.executive.protocol import load_protocol, protocol_file
from carebook.resources import asset_path, user_cache_dir
from carebook.tasks.bindings import Bindings, Contact, Message
from carebook.tasks.contract import Outcome, Situation, TaskCall
from carebook.tasks.log import EpisodeLog
from carebook.text_files import read_text

DECIDERS = ("pomdp", "plan")


class RamcipEpisodeError(CarebookError):
    """A RAMCIP episode file or task mapping that cannot run: names the file and entry."""


def check_task_mapping(planner: Any, where: str | os.PathLike[str] | None = None) -> None:
    """Refuse a POMDP task mapping that names a task nobody registered, or calls it with
    the wrong number of arguments.

    Raises
    ------
    RamcipEpisodeError
        ``<file>: <action>: no registered task 'x'; tasks: ...``.
    """
    from carebook.tasks.registry import task_names, task_spec

    where = where or asset_path("pomdp", "tasks.yaml")
    names = task_names()
    for action, binding in planner.bindings.items():
        if binding.task not in names:
            raise RamcipEpisodeError(f"{where}: {action}: no registered task "
                                     f"{binding.task!r}; tasks: {', '.join(names)}")
        params = task_spec(binding.task).params
        if len(params) != len(binding.args):
            raise RamcipEpisodeError(
                f"{where}: {action}: task {binding.task} takes {len(params)} argument(s) "
                f"({', '.join(params) or 'none'}), the mapping gives {list(binding.args)}")


def load_task_planner(path: str | os.PathLike[str] | None = None, actions: list[str] | None = None):
    """The POMDP's task mapping, every entry checked against the registered tasks."""
    from carebook.pomdp.task_planner import TaskPlanner

    planner = TaskPlanner.load(path, actions)
    check_task_mapping(planner, path)
    return planner


@dataclass(frozen=True)
class EpisodeSetup:
    """``assets/pomdp/episode.yaml``: bindings, the pill box's place, the default evening."""

    bindings: Bindings
    pill_box: dict[str, dict[str, Any]]
    episode: dict[str, Any]

    def pill_box_for(self, script: str | None) -> dict[str, Any]:
        return self.pill_box.get(script or "", self.pill_box["default"])


def load_setup(path: str | os.PathLike[str] | None = None) -> EpisodeSetup:
    """Read the episode file (default ``assets/pomdp/episode.yaml``)."""
    where = Path(path) if path is not None else asset_path("pomdp", "episode.yaml")
    data = yaml.safe_load(read_text(where, lambda why: RamcipEpisodeError(f"{where}: {why}")))
    try:
        bindings = Bindings(
            landmarks=dict(data.get("landmarks") or {}),
            messages={k: Message(v["text"], v.get("topic")) for k, v in data["messages"].items()},
            contacts={k: Contact(k, str(v["number"]), bool(v.get("emergency", False)))
                      for k, v in data["contacts"].items()},
            call_message=str(data.get("call_message", Bindings.call_message)))
        pill_box = {str(k): dict(v) for k, v in data["pill_box"].items()}
        if "default" not in pill_box:
            raise KeyError("pill_box: default")
    except (KeyError, TypeError, AttributeError) as error:
        raise RamcipEpisodeError(f"{where}: missing or malformed entry {error}") from None
    return EpisodeSetup(bindings, pill_box, dict(data.get("episode") or {}))


def policy_cache_path(params_text: str, profile: str) -> Path | None:
    """Where the solved policy of these parameters is cached (the user's cache folder,
    :func:`carebook.resources.user_cache_dir`); ``None`` with ``CAREBOOK_NO_CACHE=1``."""
    folder = user_cache_dir()
    if folder is None:
        return None
    digest = hashlib.sha256(f"{profile}\n{params_text}".encode()).hexdigest()[:16]
    return folder / f"ramcip-policy-{digest}.npz"


def cached_policy(tables: Any, profile: str):
    """The PBVI alpha vectors of ``tables``, solved once and kept as ``.npz``
    (:meth:`AlphaVectors.save` / :meth:`~AlphaVectors.load`)."""
    from carebook.pomdp.pbvi import AlphaVectors, PbviOptions, solve_pbvi

    params_text = asset_path("pomdp", "ramcip.yaml").read_text("utf-8")
    path = policy_cache_path(params_text, profile)
    if path is not None and path.is_file():
        try:
            return AlphaVectors.load(path)
        except (OSError, KeyError, ValueError):
            pass  # a damaged cache is solved again
    alphas = solve_pbvi(tables, PbviOptions())
    if path is not None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            alphas.save(path)
        except (OSError, CarebookError):
            pass  # no cache folder: solve every time
    return alphas


class BeliefLog:
    """The POMDP decider with a ``belief`` event in the episode log after each update; a
    task the watchdog stopped (``timed_out``) is observed as an internal error (§5.2's
    diagnostics), i.e. the action's ``w2``, which SysRes may then clear."""

    def __init__(self, decider: Any, log: EpisodeLog):
        self.decider, self.log = decider, log

    def start(self, situation: Situation) -> None:
        self.decider.start(situation)
        self.log.write("belief", step=0, p_taken=round(self.decider.p_taken, 6))

    def next_task(self) -> TaskCall | None:
        return self.decider.next_task()

    def observe(self, outcome: Outcome) -> None:
        from carebook.pomdp.task_planner import INTERNAL_ERROR
        from carebook.tasks.registry import TIMED_OUT

        if outcome.symbol == TIMED_OUT:  # the watchdog stopped the task: a fault (SysRes)
            outcome = Outcome(INTERNAL_ERROR, outcome.reason, outcome.detail)
        self.decider.observe(outcome)
        s = self.decider.history[-1]
        self.log.write("belief", step=s.step, action=s.action, observation=s.observation,
                       p_taken=round(s.p_taken, 6), stage=s.stage, p_stage=round(s.p_stage, 6),
                       p_fault=round(s.p_fault, 6))

    @property
    def done(self) -> bool:
        return self.decider.done

    @property
    def verdict(self):
        return self.decider.verdict


@dataclass
class RamcipResult:
    """One RAMCIP episode: the verdict with its belief beside the ground truth."""

    seed: int
    profile: str
    script: str | None
    decider: str
    episode: EpisodeResult
    taken: bool  # ground truth: the person took the medication this evening
    truth: list[dict] = field(default_factory=list)  # the person's log entries that say so
    actions: list[str] = field(default_factory=list)  # POMDP actions, in order
    observations: list[str] = field(default_factory=list)
    beliefs: list[float] = field(default_factory=list)  # p(taken) at b0, then after each
    history: list = field(default_factory=list)  # the decider's DecisionSteps (for plots)
    #: where the pill box is when the episode ends (its surface, or ``None`` if held)
    pill_box_on: str | None = None
    pill_box_stored_on: str = ""  # its storage place (the episode's ``shelf`` binding)

    @property
    def verdict(self):
        return self.episode.verdict

    @property
    def belief(self) -> float | None:
        return self.episode.verdict.belief

    @property
    def correct(self) -> bool:
        """The verdict says what the person really did."""
        if self.verdict.kind not in ("medication_taken", "medication_not_taken"):
            return False
        return (self.verdict.kind == "medication_taken") == self.taken

    @property
    def pill_box_returned(self) -> bool:
        """The pill box is back at its storage place."""
        return self.pill_box_on == self.pill_box_stored_on

    def to_json(self) -> dict[str, Any]:
        out = self.episode.to_json()
        out.update({"pipeline": "ramcip", "decider": self.decider, "seed": self.seed,
                    "profile": self.profile, "script": self.script, "belief": self.belief,
                    "truth": {"medication_taken": self.taken, "events": self.truth},
                    "correct": self.correct, "actions": self.actions,
                    "pill_box": {"on": self.pill_box_on, "stored_on": self.pill_box_stored_on,
                                 "returned": self.pill_box_returned},
                    "observations": self.observations,
                    "beliefs": [round(b, 6) for b in self.beliefs]})
        return out

    def plain(self) -> str:
        lines = self.episode.plain().splitlines()
        if self.actions:
            lines.insert(-2, "path: " + " ".join(f"{a}:{o.rsplit('_', 1)[1]}" for a, o in
                                                 zip(self.actions, self.observations,
                                                     strict=True)))
        if self.belief is not None:
            said = "yes" if self.verdict.kind == "medication_taken" else "no"
            lines.insert(-1, f"medication taken: {said}, belief {self.belief:.2f}")
        lines.insert(-1, f"ground truth: the person {'took' if self.taken else 'did not take'} "
                     f"the medication -- the verdict is {'right' if self.correct else 'wrong'}")
        if self.pill_box_on is not None or self.pill_box_stored_on:
            where = (f"on the {self.pill_box_on.replace('_', ' ')}" if self.pill_box_on
                     else "in the robot's hand")
            lines.insert(-1, f"pill box: {where}"
                         + (" (its storage place)" if self.pill_box_returned else ""))
        return "\n".join(lines)


def run_ramcip(*, seed: int = 0, profile: str = "middle", script: str | None = None,
               decider: str = "pomdp", layout: str = "default", start: str | None = None,
               log: str | os.PathLike[str] | None = None, setup: EpisodeSetup | None = None,
               tasks: str | os.PathLike[str] | None = None, home_options: Any = None,
               on_trigger: Any = None) -> RamcipResult:
    """Run one RAMCIP episode on the robot (module docstring).

    Parameters
    ----------
    seed
        Seeds the home (the person, the sensors, the camera noise).
    profile
        The person's behaviour profile and the POMDP's (``early|middle|late``).
    script
        A scripted evening of the home (default: the episode file's); ``routine`` draws
        it from the profile.
    decider
        ``pomdp`` (RAMCIP's) or ``plan`` (the plan tree of ``pddl/ramcip``).
    log
        Write the JSON-lines episode log here.
    tasks
        Another POMDP task mapping (checked against the registered tasks).

    Raises
    ------
    RamcipEpisodeError
        For a decider not in :data:`DECIDERS` or a mapping that names no registered task.
    """
    from carebook.executive.runner import ROUTINE
    from carebook.home import Home, load_layout
    from carebook.skills.manipulation.arm_control import manipulation_options

    if decider not in DECIDERS:
        raise RamcipEpisodeError(f"unknown decider {decider!r}; choose from {list(DECIDERS)}")
    setup = setup or load_setup()
    plan = load_layout(layout)
    scenario = script or setup.episode.get("script")
    options = home_options or manipulation_options()
    wall0 = time.perf_counter()
    events = EpisodeLog()
    with Home(plan, seed=seed, start=start or setup.episode.get("start", "19:55"),
              behaviour=profile, script=None if scenario in (None, ROUTINE) else scenario,
              options=options) as home:
        events = EpisodeLog(lambda: home.clock.now)
        box = setup.pill_box_for(scenario)
        home.place_object("pill_box", at=tuple(box["at"]), on=box["surface"])
        if decider == "pomdp":
            medication = load_protocol(protocol_file("medication"), plan)
            protocol = replace(medication, name="ramcip", bindings=setup.bindings)
            chosen = _pomdp_decider(profile, tasks, events)
        else:
            from carebook.executive.ramcip_plan import RamcipPlanDecider, ramcip_protocol

            protocol = ramcip_protocol(plan, landmarks=setup.bindings.landmarks)
            chosen = RamcipPlanDecider(protocol, log=events)
        hours = float(setup.episode.get("hours", 2))
        episode = run_episode(protocol, home, decider=chosen, log=events, hours=hours,
                              on_trigger=on_trigger)
        truth = [{"t": round(e.time, 3), "what": e.what, "detail": e.detail}
                 for e in home.person.log
                 if e.what in ("took_medication", "forgot_medication", "could_not_find_pill_box")]
        taken = any(e["what"] == "took_medication" for e in truth)
        events.write("truth", medication_taken=taken, events=truth)
        box_on = home.semantic_map.where_is("pill_box").parent if home.robot.held is None else None
    episode.wall_s = time.perf_counter() - wall0
    history = chosen.decider.history if decider == "pomdp" else []
    result = RamcipResult(seed, profile, scenario, decider, episode, taken, truth,
                          [s.action for s in history], [s.observation for s in history],
                          [b["p_taken"] for b in events.of("belief")], list(history), box_on,
                          setup.bindings.landmarks.get("shelf", ""))
    if log is not None:
        events.save(Path(log))
    return result


def _pomdp_decider(profile: str, tasks: Any, log: EpisodeLog) -> BeliefLog:
    from carebook.pomdp.decider import POMDPDecider
    from carebook.pomdp.model import RamcipModel
    from carebook.pomdp.parameters import load_parameters
    from carebook.pomdp.tables import build_tables

    model = RamcipModel(load_parameters(profile=profile))
    planner = load_task_planner(tasks, [a.name for a in model.actions])
    tables = build_tables(model)
    return BeliefLog(POMDPDecider(model, alphas=cached_policy(tables, profile), tables=tables,
                                  task_planner=planner), log)
