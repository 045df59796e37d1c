"""RAMCIP's tasks on the home: one registered task per row of Table 1 (seed 001 §5.2).

The task planner of §5.2 "plans the respective task T_i as a sequence of robotic skills"
for each POMDP action and hands back "higher level pass/fail observations".  The mapping
``assets/pomdp/tasks.yaml`` names, per action, the task and its arguments; these are the
tasks it names that the seed-000 task layer did not already have.  Each is a thin adapter
over the skills and the plain pill-box functions (:mod:`carebook.tasks.handling`,
:mod:`carebook.tasks.monitoring`), split into Table 1's steps:

* ``look_for_person`` (Perc1): rooms in order, a turn on the spot, the face seen;
* ``approach_person`` (Act1): park in front of the person, re-targeting while they walk;
* ``remind_medication m`` (Com1): the reminder; the person answers whether they took it;
* ``fetch_pill_box step place`` (Act2 navigate / Perc2 detect / Act3 grasp), from
  wherever the semantic map says the box is — the shelf strategy from a shelf (§4.3.2),
  the table strategy from anything else (§4.3.1);
* ``bring_pill_box step place`` (Act4 navigate / Act5 release at the clear spot);
* ``request_medication m`` (Com2): ask the person to take it; they accept or dismiss;
* ``monitor_intake`` (Perc3): the intake triplets (§3.3, Fig. 5) at the table; a watch
  that saw nothing after the person had been at the table unwatched says it is not
  ``conclusive`` (:mod:`carebook.tasks.monitoring`), and so does every later one;
* ``return_pill_box step place`` (Act6 grasp at the table / Act7 release in storage);
* ``monitor place`` (Monitor): back to the parking position;
* ``reset_task`` (SysRes): stop, arm to its driving posture, check the robot is free.

The place symbols (``shelf``, ``table``, ``parking``) resolve through the episode's
bindings (``landmarks``), as a protocol's PDDL objects do.  Registered on import.
"""

from __future__ import annotations

import numpy as np

from carebook.tasks.communication import (
    EARSHOT,
    WORDS_PER_SECOND,
    _distance_to_person,
    _within,
)
from carebook.tasks.communication import message as message_of
from carebook.tasks.contract import Outcome
from carebook.tasks.docking import PILL_BOX, dock, grasp_parking, resting_on, stow_arm
from carebook.tasks.people import look_around, lookout, room_order
from carebook.tasks.registry import TaskContext, task

PLACES = {"shelf": "high_shelf", "table": "kitchen_table", "parking": "charging_station"}
INTAKE_WATCH = 150.0  # [s] simulated time the robot watches for the intake (Perc3)
APPROACH_DEADLINE = 300.0  # [s] simulated time to reach the person before speaking anyway
APPROACH_LEG = 40.0  # [s] one leg of the approach before it aims at the person again
MOVED = 0.3  # [m] the person moved this far during a leg: aim again
APPROACHED = 2.0  # [m] Act1 has approached: the parking ring in front of a person is 1.3-1.7 m


def place(context: TaskContext, symbol: str) -> str:
    """The furniture (or ``charging_station``) a place symbol stands for in this home."""
    return context.bindings.landmarks.get(symbol, PLACES.get(symbol, symbol))


def _parked(outcomes: list, w1: str, w2: str, what: str) -> Outcome:
    last = outcomes[-1]
    if last.succeeded:
        return Outcome(w1, f"parked {what}", {"navigation": last.reason})
    return Outcome(w2, f"could not park {what}: {last.reason}", {"navigation": last.reason})


def _holding(context: TaskContext) -> bool:
    home = context.home
    return home.robot.held is not None and home.robot.held == home.bodies[PILL_BOX]


@task("look_for_person", timeout=600.0, outcomes=("person_is_found", "person_is_not_found"))
def look_for_person(context: TaskContext) -> Outcome:
    """Perc1: look for the person's face room by room (no approach yet)."""
    home = context.home
    stow_arm(home)
    visited = []
    for room in ["here", *room_order(context)]:
        if room != "here":
            goal = lookout(context, room)
            if goal is None:
                continue
            drive = context.navigator.navigate_to(goal)
            if drive.reason in ("goal_unreachable", "blocked"):
                continue
        visited.append(home.layout.room_at(*home.robot.base_pose()[:2]))
        seen, _ = look_around(context)
        if seen is not None:
            context.did("saw_person", room=visited[-1], **seen)
            return Outcome("person_is_found", f"saw the person's face in the {visited[-1]}",
                           {"rooms": visited, **seen})
    return Outcome("person_is_not_found", f"the person was not seen in any room visited "
                   f"({', '.join(visited)})", {"rooms": visited})


def approach_person(context: TaskContext, reach: float = EARSHOT,
                    deadline: float = APPROACH_DEADLINE) -> bool:
    """Go to the person until they are within ``reach`` in the robot's room, re-targeting
    as they move, for at most ``deadline`` simulated seconds; whether the robot got there.

    One approach (§4.1.1's parking pose in front of the person) aims where the person
    stood when it started; a person walking away leaves that pose behind, and a pose
    they walk onto stays blocked.  So each leg is short (:data:`APPROACH_LEG`, two
    candidate poses at most) and the next leg aims at the person's new place.
    """
    from dataclasses import replace

    navigator, person = context.navigator, context.home.person
    end = context.now + deadline
    legs = 0
    while not _within(context, reach) and context.now < end:
        was = np.array(person.position[:2], dtype=float)
        saved = navigator.options
        navigator.options = replace(saved, timeout=min(APPROACH_LEG, end - context.now),
                                    candidates_tried=2)
        try:
            drive = navigator.go_to_person()
        finally:
            navigator.options = saved
        legs += 1
        context.did("approach", reason=drive.reason, leg=legs,
                    distance=round(_distance_to_person(context), 2))
        if drive.succeeded and np.hypot(*(person.position[:2] - was)) < MOVED:
            break  # parked in front of a person who stayed put: as close as it gets
        if not drive.succeeded and drive.duration < 1.0:
            context.wait(2.0)  # no pose fits beside the person now: let them move on
    return _within(context, reach)


@task("approach_person", timeout=APPROACH_DEADLINE + 60.0,
      outcomes=("person_is_approached", "person_is_not_approached"))
def approach_person_task(context: TaskContext) -> Outcome:
    """Act1: navigate close to the person Perc1 found (their pose is known, §3.3),
    following them if they walk (:func:`approach_person`)."""
    stow_arm(context.home)
    if approach_person(context, APPROACHED):
        gap = round(_distance_to_person(context), 2)
        return Outcome("person_is_approached", f"parked {gap} m from the person in the "
                       f"{context.home.person.room}", {"distance": gap})
    return Outcome("person_is_not_approached", f"could not get within {APPROACHED:g} m of "
                   f"the person in time", {"distance": round(_distance_to_person(context), 2)})


def _say(context: TaskContext, name: str) -> tuple[str, str | None, bool]:
    msg = message_of(context, name)
    stow_arm(context.home)
    approach_person(context, EARSHOT)
    context.home.robot.say(msg.text, context.now)
    context.wait(max(1.0, len(msg.text.split()) / WORDS_PER_SECOND))
    return msg.text, msg.topic, _within(context, EARSHOT)


@task("remind_medication", params=("message",), timeout=600.0,
      outcomes=("person_says_taken", "person_says_not_taken"))
def remind_medication(context: TaskContext, name: str) -> Outcome:
    """Com1: remind the person and ask whether they took the dose; they answer from what
    they did (``took_medication`` in the person's log) and may follow the reminder."""
    person = context.home.person
    text, topic, heard = _say(context, name)
    took = bool(person.events("took_medication"))
    follows = person.remind(topic, "speech") if heard and topic and not took else None
    context.did("said", text=text, heard=heard, answer="taken" if took else "not taken",
                follows=follows)
    if not heard:
        return Outcome("person_says_not_taken", "the person was out of earshot",
                       {"heard": False})
    if took:
        return Outcome("person_says_taken", "the person says the medication was taken",
                       {"heard": True})
    return Outcome("person_says_not_taken", "the person says the medication was not taken",
                   {"heard": True, "follows": follows})


@task("request_medication", params=("message",), timeout=600.0,
      outcomes=("person_accepts", "person_dismisses"))
def request_medication(context: TaskContext, name: str) -> Outcome:
    """Com2: ask the person to take the medication now; they accept (and go to take it)
    or dismiss the robot (Person.remind with the profile's ``follow_reminder``)."""
    text, topic, heard = _say(context, name)
    follows = bool(context.home.person.remind(topic or "medication", "speech")) if heard else False
    context.did("said", text=text, heard=heard, follows=follows)
    if follows:
        return Outcome("person_accepts", "the person agreed to take the medication",
                       {"heard": heard})
    why = "the person dismissed the robot" if heard else "the person was out of earshot"
    return Outcome("person_dismisses", why, {"heard": heard})


@task("fetch_pill_box", params=("step", "place"), timeout=600.0,
      outcomes=("parked_at_shelf", "not_parked_at_shelf", "pill_box_detected",
                "pill_box_not_detected", "pill_box_grasped", "pill_box_not_grasped"))
def fetch_pill_box(context: TaskContext, step: str, where: str) -> Outcome:
    """Act2 / Perc2 / Act3: park at the box's surface, detect it, grasp it."""
    return _pick(context, step, "shelf")


def _pick(context: TaskContext, step: str, tag: str) -> Outcome:
    from carebook.tasks.handling import _ready

    home, nav = context.home, context.navigator
    surface = home.semantic_map.where_is(PILL_BOX).parent
    if step == "navigate":
        if surface is None:
            return Outcome(f"not_parked_at_{tag}", "the pill box is not on any surface")
        stow_arm(home)
        return _parked(grasp_parking(nav, surface), f"parked_at_{tag}",
                       f"not_parked_at_{tag}", f"within reach of the pill box on the {surface}")
    if step == "detect":
        if surface is None:
            return Outcome("pill_box_not_detected", "the pill box is not on any surface")
        from carebook.skills.perception.watch import IntakeWatcher

        dock(home, home.object_position(PILL_BOX)[:2])
        arm = home.robot.joint_positions()
        # aim where the semantic map last put the box: from the docked pose a long
        # counter's centre can lie outside the camera's view of the box
        expected = np.asarray(home.semantic_map.where_is(PILL_BOX).pose[:3], dtype=float)
        found = IntakeWatcher(home, surface, home.seed).start(aim=expected)
        home.robot.set_joint_positions(arm)  # the arm back from behind the head
        if PILL_BOX not in found:
            return Outcome("pill_box_not_detected", f"the camera did not find the pill box "
                           f"on the {surface}", {"detected": sorted(found)})
        return Outcome("pill_box_detected", f"found the pill box on the {surface}",
                       {"detected": sorted(found)})
    if step == "grasp":
        if _holding(context):
            return Outcome("pill_box_grasped", "the robot already holds the pill box")
        if surface is None:
            return Outcome("pill_box_not_grasped", "the pill box is not on any surface")
        from carebook.skills.manipulation.grasp_states import observed_box, surface_of
        from carebook.skills.manipulation.grasping import grasp_from_table
        from carebook.skills.manipulation.shelf_grasp import grasp_from_shelf

        dock(home, home.object_position(PILL_BOX)[:2])
        ctl = _ready(home)
        shelf = home.semantic_map.large_objects[surface].label == "shelf"
        result = (grasp_from_shelf if shelf else grasp_from_table)(
            ctl, PILL_BOX, observed_box(home, PILL_BOX), surface_of(home, surface))
        detail = {"surface": surface, "strategy": result.strategy,
                  "lifted_m": round(float(result.lifted), 3)}
        stow_arm(home)  # the box to the chest, or the empty arm back over the base
        if result.success:
            return Outcome("pill_box_grasped", f"holds the pill box from the {surface}", detail)
        return Outcome("pill_box_not_grasped", f"the grasp from the {surface} failed: "
                       f"{result.reason}", detail)
    raise ValueError(f"unknown step {step!r}: navigate, detect or grasp")


def _put(context: TaskContext, step: str, surface: str, tag: str) -> Outcome:
    from carebook.skills.manipulation.arm_control import ArmController
    from carebook.skills.manipulation.grasp_states import surface_of
    from carebook.skills.manipulation.grasping import release_on_surface
    from carebook.skills.navigation.parking import largest_clear_spot

    home = context.home
    if not _holding(context):
        if step == "release" and resting_on(home, surface):  # a retry after an off-spot
            return Outcome("pill_box_released", f"the pill box is on the {surface} already")
        fail = f"not_parked_at_{tag}" if step == "navigate" else "pill_box_not_released"
        return Outcome(fail, "the robot is not holding the pill box")
    if step == "navigate":
        stow_arm(home)  # carry it close
        return _parked(context.navigator.approach_for_release(surface), f"parked_at_{tag}",
                       f"not_parked_at_{tag}", f"in front of the {surface}")
    if step == "release":
        outline = np.array(home.layout.furniture[surface].footprint())
        names = [n for n in home.semantic_map.objects_on(surface) if n != PILL_BOX]
        objects = np.array([home.object_position(n)[:2] for n in names]).reshape(-1, 2)
        spot = largest_clear_spot(outline, objects)
        dock(home, spot)
        result = release_on_surface(ArmController(home), PILL_BOX, surface_of(home, surface),
                                    spot)
        stow_arm(home)
        off = float(np.hypot(*(np.asarray(result.rest[:2]) - result.spot)))
        detail = {"surface": surface, "spot": [round(float(v), 3) for v in result.spot],
                  "off_spot_m": round(off, 3)}
        if result.success:
            return Outcome("pill_box_released", f"the pill box is on the {surface}", detail)
        if resting_on(home, surface):  # let go, it slid: still on the surface, upright
            return Outcome("pill_box_released", f"the pill box is on the {surface}, "
                           f"{off * 100:.0f} cm from the spot aimed at", detail)
        return Outcome("pill_box_not_released", f"the release on the {surface} failed: "
                       f"{result.reason}", detail)
    raise ValueError(f"unknown step {step!r}: navigate or release")


@task("bring_pill_box", params=("step", "place"), timeout=600.0,
      outcomes=("parked_at_table", "not_parked_at_table", "pill_box_released",
                "pill_box_not_released"))
def bring_pill_box(context: TaskContext, step: str, where: str) -> Outcome:
    """Act4 / Act5: carry the held box to the table, put it down at the clear spot."""
    return _put(context, step, place(context, where), "table")


@task("return_pill_box", params=("step", "place"), timeout=600.0,
      outcomes=("pill_box_grasped", "pill_box_not_grasped", "pill_box_released",
                "pill_box_not_released"))
def return_pill_box(context: TaskContext, step: str, where: str) -> Outcome:
    """Act6 (``grasp table``): pick the box up again; Act7 (``release shelf``): park at
    its storage place and put it back."""
    if step == "grasp":
        if not _holding(context):
            parked = _pick(context, "navigate", "table")
            if parked.symbol != "parked_at_table":
                return Outcome("pill_box_not_grasped", parked.reason, parked.detail)
        return _pick(context, "grasp", "table")
    if step == "release":
        storage = place(context, where)
        if not _holding(context) and resting_on(context.home, storage):
            return _put(context, "release", storage, "storage")  # back already: say so
        parked = _put(context, "navigate", storage, "storage")
        if parked.symbol != "parked_at_storage":
            return Outcome("pill_box_not_released", parked.reason, parked.detail)
        return _put(context, "release", storage, "storage")
    raise ValueError(f"unknown step {step!r}: grasp or release")


@task("monitor_intake", timeout=INTAKE_WATCH + 300.0,
      outcomes=("intake_detected", "intake_not_detected"))
def monitor_intake(context: TaskContext) -> Outcome:
    """Perc3: watch the table for the intake's triplets (§3.3, Fig. 5)."""
    from carebook.tasks.monitoring import TAKEN
    from carebook.tasks.monitoring import watch_intake as watch

    stow_arm(context.home)
    outcome, _ = watch(context.home, place(context, "table"), timeout=INTAKE_WATCH,
                       seed=context.home.seed, navigator=context.navigator)
    if outcome.symbol == TAKEN:
        return Outcome("intake_detected", outcome.reason, outcome.detail)
    if outcome.detail.get("conclusive", True) and missed_before(context):
        return Outcome("intake_not_detected", f"{outcome.reason}; an earlier watch since the "
                       "request could not tell, and an intake before it cannot be seen now",
                       {**outcome.detail, "conclusive": False})
    return Outcome("intake_not_detected", outcome.reason, outcome.detail)


def missed_before(context: TaskContext) -> bool:
    """An earlier watch since the last request was inconclusive (the robot's own episode
    log): a later one that sees nothing cannot rule out an intake before the first."""
    for event in reversed(context.log.of("outcome")):
        if event.get("task") == "request_medication":
            return False
        if event.get("task") == "monitor_intake" and (
                (event.get("detail") or {}).get("conclusive") is False):
            return True
    return False


@task("monitor", params=("place",), timeout=600.0,
      outcomes=("nothing_triggered", "medication_scenario_triggered"))
def monitor(context: TaskContext, where: str) -> Outcome:
    """Monitor: drive back to the parking position and watch the home again."""
    home = context.home
    stow_arm(home)
    target = place(context, where)
    if target == "charging_station":
        goal = home.layout.charging_station
    else:
        pose = home.semantic_map.parking_poses(target)[0]
        goal = (pose.x, pose.y, pose.theta)
    drive = context.navigator.navigate_to(goal)
    context.did("drive", to=target, reason=drive.reason)
    return Outcome("nothing_triggered", f"back at the {target.replace('_', ' ')} "
                   f"({drive.reason}), monitoring", {"navigation": drive.reason})


@task("reset_task", timeout=120.0, outcomes=("task_reinitialised", "task_not_reinitialised"))
def reset_task(context: TaskContext) -> Outcome:
    """SysRes: read the diagnostics — stop the base, the arm to its driving posture — and
    re-initialise if the robot is free to move; otherwise give the task up."""
    home = context.home
    stow_arm(home)
    ignore = tuple(b for n, b in home.bodies.items() if n.startswith("floor"))
    if home.robot.in_collision(margin=0.0, ignore=ignore):
        return Outcome("task_not_reinitialised", "the robot is in contact with the home")
    return Outcome("task_reinitialised", "the robot stopped and its arm is ready again")
