"""What the simulated person means to do: behaviour profiles, routines and scenarios.

The two care protocols of seed 000 ("Care-protocols") exist because a person with
dementia may forget a dose or leave the house at night; seed 001 §2.1 adds that the
pill box may be stored too high, or not be found.  A :class:`BehaviourProfile` puts
numbers on those tendencies for an early, middle and late stage; :func:`make_routine`
draws, from a seeded generator, the evening's *intentions* (take the 20:00 dose or
forget it, go to bed, head for the front door in the night).  Scripted scenarios
(:data:`SCENARIOS`) fix the intentions for teaching and tests, e.g. "forgets the 20:00
medication" or "opens the door at 22:00".

The numbers are illustrative teaching values, not clinical estimates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from carebook.home.clock import DAY, Schedule, parse_time
from carebook.home.errors import HomeError

#: Activities a person can intend; ``visit:<spot>`` walks to a named spot,
#: ``open_door:<door>`` / ``close_door:<door>`` walks to a door and works its leaf.
#: ``touch_pill_box`` (picks the box up and puts it back) and ``take_pill_box_away``
#: (a pill to the mouth, then off with the box, never drinking) are the incomplete
#: intakes activity recognition must not mistake for one (seed 001 §3.3, Fig. 5).
ACTIVITIES = ("take_medication", "go_to_door", "go_to_bed", "sit", "touch_pill_box",
              "take_pill_box_away")


@dataclass(frozen=True)
class BehaviourProfile:
    """Tendencies of one stage of dementia (probabilities per occasion)."""

    name: str
    forget_medication: float  # a due dose is not taken without a reminder
    wander_at_night: float  # heads for the front door once during a night
    follow_reminder: float  # follows a spoken reminder from the robot
    follow_video: float  # follows the caregiver's pre-recorded video (seed 000)
    cannot_find_pill_box: float  # does not find the pill box even when it is within reach
    walk_speed: float  # [m/s]
    reach_height: float = 1.55  # [m] highest surface the person takes things from
    hesitate_at_door: float = 60.0  # [s] stands in the open door before stepping out


PROFILES: dict[str, BehaviourProfile] = {
    "early": BehaviourProfile("early", forget_medication=0.15, wander_at_night=0.05,
                              follow_reminder=0.95, follow_video=0.98,
                              cannot_find_pill_box=0.05, walk_speed=0.9),
    "middle": BehaviourProfile("middle", forget_medication=0.4, wander_at_night=0.25,
                               follow_reminder=0.75, follow_video=0.85,
                               cannot_find_pill_box=0.2, walk_speed=0.7),
    "late": BehaviourProfile("late", forget_medication=0.75, wander_at_night=0.5,
                             follow_reminder=0.45, follow_video=0.6,
                             cannot_find_pill_box=0.45, walk_speed=0.5),
}


def profile(name: str | BehaviourProfile) -> BehaviourProfile:
    """Look up a profile by name (``early``, ``middle``, ``late``)."""
    if isinstance(name, BehaviourProfile):
        return name
    try:
        return PROFILES[name]
    except KeyError:
        raise HomeError(f"unknown behaviour profile {name!r}; choose from {sorted(PROFILES)}") \
            from None


@dataclass(frozen=True, order=True)
class Intention:
    """At ``time`` [s] the person sets out to do ``activity`` — or, if ``forget``,
    lets the moment pass (a forgotten dose)."""

    time: float
    activity: str
    forget: bool = False


def make_routine(behaviour: BehaviourProfile, schedule: Schedule, start: float, end: float,
                 rng: np.random.Generator) -> list[Intention]:
    """Draw the intentions between ``start`` and ``end`` [s] for one profile.

    Per due dose: take it a few minutes late, or forget it (``forget_medication``).
    Per night: go to bed at a uniform time in the first hour of the night; with
    ``wander_at_night``, head for the front door at a uniform time in its first three
    hours.  A night already under way at ``start`` counts from ``start`` (to its end).
    """
    out = []
    for t in schedule.due(start, end):
        late = float(rng.uniform(0.0, 300.0))
        out.append(Intention(t + late, "take_medication",
                             forget=bool(rng.random() < behaviour.forget_medication)))
    night0 = parse_time(schedule.night[0])
    length = (parse_time(schedule.night[1]) - night0) % DAY or DAY  # as Schedule.is_night
    day = (start // DAY) * DAY
    for k in range(-1, int((end - day) // DAY) + 1):
        t_night = day + k * DAY + night0
        if t_night + length <= start or t_night >= end:
            continue
        begin = max(t_night, start)
        left = t_night + length - begin
        bed = begin + float(rng.uniform(0.0, min(3600.0, left)))
        if bed < end:
            out.append(Intention(bed, "go_to_bed"))
        if rng.random() < behaviour.wander_at_night:
            wander = begin + float(rng.uniform(0.0, min(3 * 3600.0, left)))
            if wander < end:
                out.append(Intention(wander, "go_to_door"))
    return sorted(out)


def _at(time: str, activity: str, forget: bool = False) -> Intention:
    return Intention(parse_time(time), activity, forget)


#: Scripted scenarios: fixed intentions (times of day 0) for teaching and tests.
SCENARIOS: dict[str, list[Intention]] = {
    "forgets_medication_2000": [_at("19:40", "visit:medication_spot"), _at("19:42", "sit"),
                                _at("20:00", "take_medication", forget=True)],
    "takes_medication_2000": [_at("20:00", "take_medication")],
    "opens_door_2200": [_at("21:30", "go_to_bed"), _at("22:00", "go_to_door")],
    "quiet_evening": [_at("21:15", "go_to_bed")],
    "touches_pill_box_2000": [_at("20:00", "touch_pill_box")],
    "takes_pill_box_away_2000": [_at("20:00", "take_pill_box_away")],
    # the default home's kitchen door: the person walks to it and shuts it
    "shuts_kitchen_door_1905": [_at("19:05", "close_door:kitchen_living"), _at("19:06", "sit")],
}


def scenario(name: str) -> list[Intention]:
    """The intentions of a scripted scenario (see :data:`SCENARIOS`)."""
    try:
        return list(SCENARIOS[name])
    except KeyError:
        raise HomeError(f"unknown scenario {name!r}; choose from {sorted(SCENARIOS)}") from None
