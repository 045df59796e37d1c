"""The simulated person — the individual with dementia — as a body in the home.

A kinematic body (a capsule with a head, and a right hand) that walks between rooms
along routes over the room graph (:mod:`carebook.home.paths`), opens and closes the
front door, picks up the pill box and the cup and brings the hand to the mouth, and
answers the robot's reminders — the behaviours the care protocols of seed 000 and the
medication pipeline of seed 001 §2.1 must observe.  What the person *means* to do comes
from :mod:`carebook.home.behaviour` (seeded profiles or scripted scenarios); this module
turns each intention into a queue of timed actions.

Ground truth for evaluating deciders is kept in :attr:`Person.log` (``took_medication``,
``forgot_medication``, ``could_not_find_pill_box``, ``opened_door``, ``went_outside`` ...).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from carebook.home.behaviour import ACTIVITIES, BehaviourProfile, Intention
from carebook.home.bullet import pb
from carebook.home.errors import HomeError
from carebook.home.give_way import GiveWay

if TYPE_CHECKING:
    from carebook.home.world import Home

BODY_RADIUS = 0.2  # [m]
BODY_HEIGHT = 1.65  # [m]
REACH = 0.95  # [m] horizontal reach from the body centre
HAND_REST = (0.1, -0.28, 0.85)  # [m] right hand at the hip, body frame
MOUTH = (0.14, 0.0, 1.5)  # [m] body frame
REMINDER_TOPICS = ("medication", "stay_inside")  # what the robot may remind of
MODALITIES = ("speech", "video")  # how: the robot speaks, or plays the caregiver's video


@dataclass(frozen=True)
class PersonEvent:
    """A ground-truth record of what the person did at ``time`` [s]."""

    time: float
    what: str
    detail: str = ""


@dataclass
class _Action:
    kind: str  # walk, pause, pick_up, put_down, to_mouth, door, note
    target: object = None
    duration: float = 0.0  # [s]
    label: str = ""
    elapsed: float = 0.0
    path: list | None = None


class Person:
    """The person's body, state and action queue inside one :class:`Home`."""

    def __init__(self, home: Home, behaviour: BehaviourProfile, rng: np.random.Generator,
                 intentions: list[Intention]) -> None:
        self.home, self.behaviour, self.rng = home, behaviour, rng
        self.intentions = deque(sorted(intentions))
        self.seat = home.layout.person_start
        x, y = home.layout.spots[self.seat]
        self.position = np.array([x, y], dtype=float)
        self.velocity = np.zeros(2)  # [m/s] over the last step
        self.yaw = 0.0
        #: waits for and steps aside from the robot in the way (:mod:`~.give_way`)
        self.give_way = GiveWay(home)
        self.hand = self._body_to_world(HAND_REST)
        self.holding: str | None = None
        self.activity = "sitting"
        self.queue: deque[_Action] = deque()
        self.log: list[PersonEvent] = []
        self.moving = False
        c = home.client
        body = pb.createCollisionShape(pb.GEOM_CAPSULE, radius=BODY_RADIUS,
                                       height=BODY_HEIGHT - 2 * BODY_RADIUS - 0.25,
                                       physicsClientId=c)
        body_vis = pb.createVisualShape(pb.GEOM_CAPSULE, radius=BODY_RADIUS,
                                        length=BODY_HEIGHT - 2 * BODY_RADIUS - 0.25,
                                        rgbaColor=[0.85, 0.55, 0.45, 1], physicsClientId=c)
        head_vis = pb.createVisualShape(pb.GEOM_SPHERE, radius=0.12,
                                        rgbaColor=[0.95, 0.8, 0.7, 1], physicsClientId=c)
        self._z = (BODY_HEIGHT - 0.25) / 2
        self.body = pb.createMultiBody(
            0, body, body_vis, [x, y, self._z], linkMasses=[0], linkCollisionShapeIndices=[-1],
            linkVisualShapeIndices=[head_vis], linkPositions=[[0, 0, self._z + 0.05]],
            linkOrientations=[[0, 0, 0, 1]], linkInertialFramePositions=[[0, 0, 0]],
            linkInertialFrameOrientations=[[0, 0, 0, 1]], linkParentIndices=[0],
            linkJointTypes=[pb.JOINT_FIXED], linkJointAxis=[[0, 0, 1]], physicsClientId=c)
        hand_vis = pb.createVisualShape(pb.GEOM_SPHERE, radius=0.05,
                                        rgbaColor=[0.95, 0.8, 0.7, 1], physicsClientId=c)
        self.hand_body = pb.createMultiBody(0, -1, hand_vis, self.hand.tolist(),
                                            physicsClientId=c)
        self._sync()

    # -- state -----------------------------------------------------------------------
    @property
    def room(self) -> str:
        return self.home.layout.room_at(*self.position)

    @property
    def busy(self) -> bool:
        return bool(self.queue)

    def next_wake(self) -> float:
        """When the person will next do something on their own [s] (``inf``: never)."""
        if self.queue:
            return self.home.clock.now
        return self.intentions[0].time if self.intentions else math.inf

    def note(self, what: str, detail: str = "") -> None:
        self.log.append(PersonEvent(self.home.clock.now, what, detail))

    def events(self, what: str | None = None) -> list[PersonEvent]:
        return [e for e in self.log if what is None or e.what == what]

    # -- intentions -> actions --------------------------------------------------------------
    def start(self, activity: str, *, put_back: bool = True) -> None:
        """Begin an activity now, replacing whatever the person was doing.

        With ``put_back``, whatever the person holds is first put back where it was
        picked up from.

        Raises
        ------
        HomeError
            For an activity not in :data:`~carebook.home.behaviour.ACTIVITIES` nor
            ``visit:<spot>`` of a spot of the layout.
        """
        kind, _, arg = activity.partition(":")
        spot = arg if kind == "visit" else None
        leaves = [d for d, door in self.home.layout.doors.items() if door.leaf]
        door_arg = kind in ("open_door", "close_door") and arg in leaves
        if activity not in ACTIVITIES and spot not in self.home.layout.spots and not door_arg:
            raise HomeError(f"unknown activity {activity!r}; choose from {list(ACTIVITIES)}, "
                            f"visit:<spot> of {sorted(self.home.layout.spots)} or "
                            f"open_door:<door> / close_door:<door> of {leaves}")
        self.queue.clear()
        spots = self.home.layout.spots
        a = _Action
        if put_back:
            self.queue.extend(self._put_back())
        if activity == "take_medication":
            if self.rng.random() < self.behaviour.cannot_find_pill_box:
                self.queue.extend([a("walk", "medication_spot"),
                                   a("pause", None, 30.0, "searching"),
                                   a("note", "could_not_find_pill_box"), a("walk", self.seat)])
            else:
                self.queue.extend([a("walk", "medication_spot"), a("pick_up", "pill_box", 2.0),
                                   a("to_mouth", "pill_box", 4.0), a("put_down", "pill_box", 2.0),
                                   a("pick_up", "cup", 2.0), a("to_mouth", "cup", 4.0),
                                   a("put_down", "cup", 2.0), a("walk", self.seat)])
        elif activity == "touch_pill_box":
            self.queue.extend([a("walk", "medication_spot"), a("pick_up", "pill_box", 2.0),
                               a("pause", None, 2.0, "looking at the box"),
                               a("put_down", "pill_box", 2.0), a("walk", self.seat)])
        elif activity == "take_pill_box_away":
            self.queue.extend([a("walk", "medication_spot"), a("pick_up", "pill_box", 2.0),
                               a("to_mouth", "pill_box", 4.0), a("walk", self.seat)])
        elif activity == "go_to_door":
            door = self.home.front_door
            self.queue.extend([a("walk", "front_door_inside"), a("door", (door, True), 2.0),
                               a("pause", None, self.behaviour.hesitate_at_door, "at_door"),
                               a("walk", "outside"), a("note", "went_outside")])
        elif activity == "go_to_bed":
            bed = "bed_side" if "bed_side" in spots else self.seat
            self.queue.extend(self._shut_for_the_night(spots[bed]))
            self.queue.extend([a("walk", bed), a("note", "in_bed")])
        elif door_arg:
            self.queue.extend([a("walk", self._door_side(arg, self.room)),
                               a("door", (arg, kind == "open_door"), 2.0)])
        elif activity == "sit":
            self.queue.extend([a("walk", self.seat), a("note", "sitting")])
        else:
            self.queue.append(a("walk", activity.split(":", 1)[1]))
        self.activity = activity

    def remind(self, topic: str, modality: str = "speech") -> bool:
        """The robot reminds the person; returns True if they follow the reminder.

        A person already taking their medication when reminded of it carries on.

        Parameters
        ----------
        topic
            ``"medication"`` (go and take the dose) or ``"stay_inside"`` (come back in,
            close the door, go to bed).
        modality
            ``"speech"`` or ``"video"`` (the caregiver's recorded request, seed 000).

        Raises
        ------
        HomeError
            For a topic or modality not in :data:`REMINDER_TOPICS` / :data:`MODALITIES`.
        """
        for what, value, accepted in (("topic", topic, REMINDER_TOPICS),
                                      ("modality", modality, MODALITIES)):
            if value not in accepted:
                raise HomeError(f"unknown reminder {what} {value!r}; choose from "
                                f"{list(accepted)}")
        p = self.behaviour.follow_video if modality == "video" else self.behaviour.follow_reminder
        follows = bool(self.rng.random() < p)
        self.note("reminded", f"{topic}/{modality}/{'follows' if follows else 'ignores'}")
        if not follows:
            return False
        if topic == "medication":
            if not (self.activity == "take_medication" and self.queue):
                self.start("take_medication")
        else:
            self.queue.clear()
            door = self.home.front_door
            steps = self._put_back()
            if self.room == "outside":
                steps.append(_Action("walk", "front_door_inside"))
            if self.home.door_open(door):
                steps.append(_Action("door", (door, False), 2.0))
            self.queue.extend(steps)
            self.start_after("go_to_bed")
        return True

    def turn_towards(self, xy: tuple[float, float]) -> None:
        """The person turns on the spot to face ``xy`` (asked to by the robot)."""
        self.yaw = math.atan2(xy[1] - self.position[1], xy[0] - self.position[0])
        self.note("turned_towards", f"{xy[0]:.2f},{xy[1]:.2f}")
        self._sync()

    def start_after(self, activity: str) -> None:
        """Append an activity after the current queue."""
        pending = list(self.queue)
        self.start(activity, put_back=False)
        self.queue.extendleft(reversed(pending))

    def _door_side(self, door: str, room: str) -> tuple[float, float]:
        """Where to stand to work a door: in front of it, on the side of ``room`` (or of
        the door's first room when ``room`` is not one of its two)."""
        d = self.home.layout.doors[door]
        clearance = self.home.routes.options.door_clearance
        sides = [(d.at[0] + k * clearance * d.normal[0], d.at[1] + k * clearance * d.normal[1])
                 for k in (-1.0, 1.0)]
        rooms = [self.home.layout.room_at(*p) for p in sides]
        room = room if room in rooms else d.between[0]
        return sides[rooms.index(room)] if room in rooms else sides[0]

    def _shut_for_the_night(self, bed: tuple[float, float]) -> list[_Action]:
        """Going to bed: close the bedroom's ``closed_at_night`` doors from inside."""
        room = self.home.layout.room_at(*bed)
        steps = []
        for name, door in self.home.layout.doors.items():
            if door.leaf and door.closed_at_night and room in door.between:
                steps += [_Action("walk", self._door_side(name, room)),
                          _Action("door", (name, False), 2.0)]
        return steps

    def _put_back(self) -> list[_Action]:
        """Putting down what the person holds (nothing if their hand is empty)."""
        return [] if self.holding is None else [_Action("put_down", self.holding, 2.0)]

    # -- simulation ---------------------------------------------------------------------
    def update(self, dt: float) -> None:
        """Advance the person by ``dt`` [s]: start due intentions, run the action queue."""
        now = self.home.clock.now
        while not self.queue and self.intentions and self.intentions[0].time <= now:
            intention = self.intentions.popleft()
            if intention.forget:
                self.note("forgot_medication" if intention.activity == "take_medication"
                          else "forgot", intention.activity)
            else:
                self.start(intention.activity)
        self.moving = False
        budget, before = dt, self.position.copy()
        while self.queue and budget > 0:
            budget = self._run(self.queue[0], budget)
        self.velocity = (self.position - before) / dt if dt > 0 else np.zeros(2)
        if not self.queue and self.activity not in ("idle", "sitting", "in_bed", "outside"):
            self.activity = {"go_to_bed": "in_bed", "go_to_door": "outside"}.get(
                self.activity, "sitting" if self._at(self.seat) else "idle")
        self._sync()

    def _at(self, spot: str) -> bool:
        return math.dist(self.position, self.home.layout.spots[spot]) < 0.1

    def _run(self, act: _Action, budget: float) -> float:
        """Run ``act`` for up to ``budget`` seconds; return the time left over."""
        if act.kind == "walk":
            return self._walk(act, budget)
        if act.kind == "note":
            self.note(str(act.target))
            self.queue.popleft()
            return budget
        if act.kind == "door" and not act.target[1] and self.home.in_doorway(act.target[0]):
            act.elapsed = 0.0  # someone stands in the doorway: wait, then start again
            return 0.0
        if act.elapsed == 0.0 and not self._begin(act):
            return budget
        used = min(budget, act.duration - act.elapsed)
        act.elapsed += used
        self._animate(act, min(1.0, act.elapsed / act.duration))
        if act.elapsed >= act.duration - 1e-9:
            self._finish(act)
            self.queue.popleft()
        return budget - used

    def _begin(self, act: _Action) -> bool:
        if act.kind == "pick_up":
            where = self.home.object_position(str(act.target))
            near = math.dist(where[:2], self.position) <= REACH
            if self.holding is not None or not near or where[2] > self.behaviour.reach_height:
                self.note("could_not_find_pill_box" if act.target == "pill_box"
                          else "could_not_reach", str(act.target))
                self.queue.clear()
                self.queue.append(_Action("walk", self.seat))
                return False
            act.path = [where]
        return True

    def _animate(self, act: _Action, s: float) -> None:
        rest = self._body_to_world(HAND_REST)
        if act.kind == "pick_up":
            goal = np.asarray(act.path[0])
            self.hand = rest + (goal - rest) * math.sin(math.pi * s)
        elif act.kind == "to_mouth":
            self.hand = rest + (self._body_to_world(MOUTH) - rest) * math.sin(math.pi * s)
            self.moving = True
        elif act.kind == "put_down":
            self.hand = rest + (np.asarray(self._put_down_point(act)) - rest) * math.sin(
                math.pi * s)
        if act.kind in ("pick_up", "put_down", "door"):
            self.moving = True

    def _finish(self, act: _Action) -> None:
        if act.kind == "pick_up":
            self.holding = str(act.target)
            self.home.grasp_object(self.holding)
            self.note("picked_up", self.holding)
        elif act.kind == "put_down" and self.holding:
            self.home.place_object(self.holding, at=self._put_down_point(act)[:2])
            self.note("put_down", self.holding)
            self.holding = None
        elif act.kind == "to_mouth":
            self.note("took_medication" if act.target == "pill_box" else "drank",
                      str(act.target))
        elif act.kind == "door":
            door, want_open = act.target
            self.home.set_door(door, want_open)
            self.note("opened_door" if want_open else "closed_door", door)

    def _put_down_point(self, act: _Action) -> tuple[float, float, float]:
        """Things go back where they were picked up from."""
        return tuple(self.home.last_grasped_from[str(act.target)])

    def _walk(self, act: _Action, budget: float) -> float:
        if act.path is None:
            goal = (act.target if isinstance(act.target, tuple)
                    else self.home.layout.spots[str(act.target)])
            act.path = self.home.routes.route(tuple(self.position), goal)[1:]
            act.label = str(act.target)
        speed = self.behaviour.walk_speed
        while act.path and budget > 0:
            # (plain floats: numpy on 2-vectors cost more than the walk itself)
            tx, ty = float(act.path[0][0]), float(act.path[0][1])
            x, y = float(self.position[0]), float(self.position[1])
            door = self.home.door_between((x, y), (tx, ty))
            if door is not None and not self.home.door_open(door):
                self.queue.appendleft(_Action("door", (door, True), 2.0))
                return budget
            dx, dy = tx - x, ty - y
            dist = float(np.hypot(dx, dy))  # (libm hypot, as before: same walk to the ulp)
            if dist > 1e-9:
                self.yaw = math.atan2(dy, dx)
            step = min(dist, speed * budget)
            new = (np.array([x + dx / dist * step, y + dy / dist * step]) if dist > 1e-9
                   else self.position)
            if not self.give_way.allows(self.position, new):  # the robot is in the way
                if self.give_way.skip(self.position, act.path):
                    act.path.pop(0)
                    continue
                aside = self.give_way.spot_aside(self.position, np.array([dx, dy]))
                if aside is None:
                    return 0.0  # wait this step out
                act.path.insert(0, aside)
                continue
            self.position = new
            budget -= step / speed
            self.moving = self.moving or step > 0
            if dist - step <= 1e-9:
                act.path.pop(0)
        if not act.path:
            self.queue.popleft()
        return budget

    def _body_to_world(self, local: tuple[float, float, float]) -> np.ndarray:
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        x, y, z = local
        return np.array([self.position[0] + c * x - s * y, self.position[1] + s * x + c * y, z])

    def _sync(self) -> None:
        c = self.home.client
        quat = pb.getQuaternionFromEuler([0, 0, self.yaw])
        pb.resetBasePositionAndOrientation(self.body, [*self.position, self._z], quat,
                                           physicsClientId=c)
        if not self.queue or self.queue[0].kind == "walk":
            self.hand = self._body_to_world(HAND_REST)
        pb.resetBasePositionAndOrientation(self.hand_body, self.hand.tolist(), [0, 0, 0, 1],
                                           physicsClientId=c)
        if self.holding is not None:
            self.home.carry_object(self.holding, self.hand)
