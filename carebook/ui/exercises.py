"""The "your turn" cells at the end of each notebook: a check that runs the student's
answer and says what is wrong with it, as a graded lab does.

Every check takes the student's ``answer`` (``None``: not answered yet) and the objects
the notebook built, and returns :class:`Feedback`, shown under the cell: a tick and what
the answer achieved, or what is wrong and a hint.  Under the test suite
(:func:`carebook.running_as_test`) an unanswered exercise uses the reference answer in
:data:`REFERENCE`, and a reference that fails raises: the exercise itself is checked.
"""

from __future__ import annotations

import html
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

import carebook
from carebook.home.clock import format_time

#: the reference answers, by exercise (notebook number and name)
REFERENCE: dict[str, Any] = {
    "00.first_sensor": "motion_living_room",  # seed 7: the person starts in the living room
    "01.world_for_call": {"person_is_approached": True, "is_on mediciness": False},
    "02.world_for_emergency": {"is_on door_after_request": True,
                               "is_on door_after_video": True},
    "03.light_sentence": "Before the reminder, turn on the light.",
    "04.task_of_act3": None,  # read from the task planner's bindings (see the check)
    "05.dwa_weights": {"weight_heading": 5.0, "weight_speed": 0.35, "weight_distance": 0.6},
    "05.blocked_door": None,  # the door the repair avoided, read from the notebook
    "06.best_weighting": "weighted",
    "07.missing_triplet": None,  # read from the report (see the check)
    "08.first_action": "Perc1",
    "09.top_category": None,  # read from the trial (see the check)
    "10.second_door": "hall_kitchen",
}
UNANSWERED = "Write your answer in `answer` above, then run this cell again."


@dataclass(frozen=True)
class Feedback:
    """The verdict on one answer: ``ok`` and the words for the student."""

    exercise: str
    ok: bool
    message: str

    def __str__(self) -> str:
        return f"{'✓' if self.ok else '✗'} {self.message}"

    def _repr_html_(self) -> str:
        colour = "#1b7f1b" if self.ok else "#b00020"
        return (f"<div style='border-left:4px solid {colour};padding:4px 10px'>"
                f"<b style='color:{colour}'>{'✓ well done' if self.ok else '✗ not yet'}"
                f"</b> — {html.escape(self.message)}</div>")

    def __repr__(self) -> str:
        return str(self)


def _answer(exercise: str, answer: Any, reference: Any = None) -> Any:
    if answer is None and carebook.running_as_test():
        return REFERENCE[exercise] if reference is None else reference
    return answer


def _grade(exercise: str, answer: Any, judge: Callable[[Any], str | None], success: str,
           reference: Any = None) -> Feedback:
    """Run ``judge(answer)`` (a message saying what is wrong, or None) into Feedback."""
    given = _answer(exercise, answer, reference)
    if given is None:
        return Feedback(exercise, False, UNANSWERED)
    wrong = judge(given)
    feedback = Feedback(exercise, wrong is None, success if wrong is None else wrong)
    if answer is None and not feedback.ok:  # the reference itself fails: a broken lab
        raise AssertionError(f"the reference answer of {exercise} fails: {feedback.message}")
    return feedback


# -- 00 the home ----------------------------------------------------------------------
def check_first_sensor(home, since: float, answer: str | None) -> Feedback:
    """Which sensor of the hub saw the person first after ``since``?"""
    events = [e for e in home.hub.events_since(since) if e.value in ("active", "open")]

    def judge(name: str) -> str | None:
        sensors = sorted({e.sensor for e in home.hub.events})
        if name not in sensors:
            return f"there is no sensor {name!r}; the hub has {', '.join(sensors)}"
        first = events[0]
        if name != first.sensor:
            mine = next((e for e in events if e.sensor == name), None)
            when = (f"fired at {format_time(mine.time)}" if mine
                    else "never fired")
            return (f"{name} {when}, but {first.sensor} fired first, at "
                    f"{format_time(first.time)}: look at the event list")
        return None

    return _grade("00.first_sensor", answer, judge,
                  f"{events[0].sensor} was the first to see the person.")


# -- 01 / 02 plans ----------------------------------------------------------------------
def _world_check(exercise: str, graph, task, answer: Mapping[str, bool] | None,
                 wanted: str, wording: str) -> Feedback:
    from carebook.planner import execute, world_where

    def judge(facts: Mapping[str, bool]) -> str | None:
        if not isinstance(facts, Mapping):
            return ("the answer is a dict of unknown facts and their values, e.g. "
                    "{'person_is_approached': True}")
        try:
            run = execute(graph, task, world_where(task, dict(facts)))
        except (ValueError, KeyError) as error:
            return f"that is not a world of this problem: {error}"
        done = [step.action.split()[0] for step in run.steps]
        if wanted not in done:
            return (f"in that world the robot does {' → '.join(done)}, and never "
                    f"{wording}; change what it observes")
        return None

    return _grade(exercise, answer, judge, f"in that world the robot ends up to {wording}.")


def check_world_for_call(graph, task, answer: Mapping[str, bool] | None) -> Feedback:
    """A world in which the medication plan calls the caregiver about the medication."""
    return _world_check("01.world_for_call", graph, task, answer, "call_caregiver",
                        "call you about the medication")


def check_world_for_emergency(graph, task, answer: Mapping[str, bool] | None) -> Feedback:
    """A world in which the wandering plan calls emergency personnel."""
    return _world_check("02.world_for_emergency", graph, task, answer, "call_emergency",
                        "call emergency personnel")


# -- 03 customisation ---------------------------------------------------------------------
def check_light_sentence(answer: str | None) -> Feedback:
    """A sentence for the medication form that turns the light on before the reminder."""
    from carebook.knowledge.customise import customise
    from carebook.knowledge.errors import AnswerError, PlanningFailed
    from carebook.knowledge.questionnaire import load_questionnaire

    asked = load_questionnaire("medication").question("instructions").text

    def judge(sentence: str) -> str | None:
        try:
            result = customise("medication", {"instructions": [str(sentence)]})
        except AnswerError as error:
            return error.told(asked)
        except PlanningFailed as failure:
            return str(failure)
        for branch in result.graph.branches():
            schemas = [action.split()[0] for action, _ in branch]
            if "notify" in schemas and "turn_on_light" not in schemas[:schemas.index("notify")]:
                return ("carebook understood the sentence, but the robot does not turn on "
                        "the light before the reminder: " + result.diff.text().split("\n")[0])
        return None

    return _grade("03.light_sentence", answer, judge,
                  "the robot now turns on the light before every reminder.")


# -- 04 RAMCIP on the robot ---------------------------------------------------------------
def check_task_of_act3(planner, answer: str | None) -> Feedback:
    """The name of the task that the POMDP action Act3 runs on the robot."""
    wanted = planner.bindings["Act3"].call.name

    def judge(name: str) -> str | None:
        tasks = sorted({b.call.name for b in planner.bindings.values()})
        if name not in tasks:
            return f"{name!r} is no task of the mapping; the tasks are {', '.join(tasks)}"
        if name != wanted:
            runs = [a for a, b in planner.bindings.items() if b.call.name == name]
            return f"{name} is the task of {', '.join(runs)}, not of Act3"
        return None

    return _grade("04.task_of_act3", answer, judge, f"Act3 runs the task {wanted}.", wanted)


# -- 05 navigation --------------------------------------------------------------------------
def check_dwa_weights(polygon: np.ndarray, answer: Mapping[str, float] | None) -> Feedback:
    """DWA weights with which the robot, 1 m before a wall with its goal behind it, keeps
    its heading (ω = 0) but slows down (v ≤ 0.25 m/s) instead of turning away."""
    from carebook.skills.navigation import dwa

    wall = np.c_[np.full(15, 1.0), np.linspace(-0.4, 0.4, 15)]
    space = (np.linspace(0.0, 0.5, 11), np.linspace(-1.0, 1.0, 21))

    def judge(weights: Mapping[str, float]) -> str | None:
        names = ("weight_heading", "weight_speed", "weight_distance")
        if not isinstance(weights, Mapping) or set(weights) - set(names):
            return f"give a dict with some of {', '.join(names)}"
        if any(not isinstance(w, int | float) or w < 0 for w in weights.values()):
            return "weights are numbers of zero or more"
        options = dwa.DwaOptions(**{k: float(v) for k, v in weights.items()})
        result = dwa.evaluate(np.zeros(3), (0.3, 0.0), np.array([3.0, 0.0]), wall, polygon,
                              options, window=space)
        v, w = (round(float(x), 2) for x in result.command)
        if abs(w) > 1e-9:
            return (f"the robot still turns (v {v:g} m/s, ω {w:g} rad/s): the heading "
                    f"term w1 is outweighed by speed and distance")
        if v > 0.25:
            return (f"the robot keeps its heading but drives at {v:g} m/s at the wall: "
                    f"the distance term w3 must count for more against the speed term w2")
        return None

    return _grade("05.dwa_weights", answer, judge,
                  "the robot keeps its heading and slows down before the wall.")


def check_blocked_door(door_name: str, answer: str | None, doors) -> Feedback:
    """Which doorway did the person block in the repair above?  ``doors``: the home's
    door names (``home.layout.doors``)."""
    def judge(name: str) -> str | None:
        known = list(doors)
        if name not in known:
            return f"there is no door {name!r}; the home's doors are {', '.join(known)}"
        return None if name == door_name else (
            f"{name} stayed open; look at where the red crosses are in the pictures")

    return _grade("05.blocked_door", answer, judge, f"{door_name} was blocked.", door_name)


# -- 10 doors and parking ----------------------------------------------------------------
def _connected(layout, start: str, goal: str, shut: set[str]) -> bool:
    """Whether ``goal`` can be reached from room ``start`` through interior doors not in
    ``shut`` (a breadth-first walk over the rooms)."""
    seen, frontier = {start}, [start]
    while frontier:
        room = frontier.pop()
        for door in layout.doors.values():
            if door.exterior or door.name in shut or room not in door.between:
                continue
            other = door.between[1] if door.between[0] == room else door.between[0]
            if other not in seen:
                seen.add(other)
                frontier.append(other)
    return goal in seen


def check_second_door(layout, shut: str, start: str, goal: str,
                      answer: str | None) -> Feedback:
    """With door ``shut`` closed the robot drove round from room ``start`` to ``goal``:
    which second door, shut too, leaves it no way at all (``door_shut``)?"""
    def judge(name: str) -> str | None:
        doors = layout.doors
        if name not in doors:
            return f"there is no door {name!r}; the home's doors are {', '.join(doors)}"
        if name == shut:
            return f"{name} is the door already shut; name a second one"
        if doors[name].exterior:
            return f"{name} leads outside: the way round from the {start} stays inside"
        if _connected(layout, start, goal, {shut, name}):
            return (f"with {shut} and {name} shut there is still a way from the {start} to "
                    f"the {goal}; look at the rooms the robot drove through")
        return None

    return _grade("10.second_door", answer, judge,
                  "right: with both doors shut the robot has no way round and reports "
                  "the door shut.")


# -- 06 manipulation -------------------------------------------------------------------------
def check_best_weighting(comparison, answer: str | None) -> Feedback:
    """Which weighting reached the most targets over all families?"""
    totals: dict[str, float] = {}
    for name, figures in comparison.figures.items():
        totals[name] = float(sum(f.reached for f in figures.values()))
    best = max(totals, key=totals.get)

    def judge(name: str) -> str | None:
        if name not in totals:
            return f"the weightings are {', '.join(totals)}"
        return None if totals[name] >= totals[best] else (
            f"{name} reached {totals[name]:.0%} summed over the families, {best} "
            f"{totals[best]:.0%}: read the 'reached' column again")

    return _grade("06.best_weighting", answer, judge, f"{best} reached the most.", best)


# -- 07 perception ----------------------------------------------------------------------------
def check_missing_triplet(report, answer: str | None) -> Feedback:
    """One triplet the monitor never saw on the evening without an intake."""
    def judge(name: str) -> str | None:
        if name in report.missing:
            return None
        seen = [str(s.triplet) for s in report.seen]
        if name in seen:
            return f"{name!r} was seen; the missing ones are what the monitor did not see"
        return f"{name!r} is none of the triplets; print away_report.missing"

    first = report.missing[0] if report.missing else None
    return _grade("07.missing_triplet", answer, judge, "that step of the intake was missing.",
                  first)


# -- 08 POMDP -----------------------------------------------------------------------------
def check_first_action(tables, alphas, answer: str | None) -> Feedback:
    """The action the PBVI policy takes at the start belief b0."""
    wanted = tables.action_names[alphas.action(tables.b0)]

    def judge(name: str) -> str | None:
        if name not in tables.action_names:
            return f"{name!r} is no action; the actions are {', '.join(tables.action_names)}"
        return None if name == wanted else (
            f"at b0 the policy's best alpha vector says {wanted}, not {name}")

    return _grade("08.first_action", answer, judge, f"the policy starts with {wanted}.")


# -- 09 trials ---------------------------------------------------------------------------
def check_top_category(trial, answer: str | None) -> Feedback:
    """The error category that ended the most episodes of the trial."""
    counts: dict[str, int] = {}
    for record in trial.records:
        if not record.correct:
            counts[record.category] = counts.get(record.category, 0) + 1
    top = max(counts, key=counts.get) if counts else None

    def judge(name: str) -> str | None:
        if name not in counts:
            return (f"no episode failed with {name!r}; the categories that did are "
                    f"{', '.join(sorted(counts))}")
        return None if counts[name] == counts[top] else (
            f"{name} ended {counts[name]} episodes, {top} {counts[top]}")

    return _grade("09.top_category", answer, judge, f"{top} caused the most failures.", top)
