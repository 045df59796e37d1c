"""Benchmark families: care protocols that grow with one size parameter.

Generators, not stored files: each family writes its domain and problem as PDDL text in
the seed's dialect (Contingent-FF's, seed 000 Figures 2-3), so the same instance can be
fed to carebook or to Contingent-FF.  The seed's Discussion expects the state space to
grow exponentially as protocols are enriched; these families make that growth
measurable.

``find-person``
    The person is in one of N rooms along a corridor; the robot looks into a room, moves
    to the next, and reminds the person once found.  N leaves.
``find-person-complete``
    The same search where the robot may move between any two rooms: ``N (N-1)`` ground
    move actions (issue 14's many-ground-actions case).  N leaves.
``medications``
    M medications, each checked; if not taken, the person is reminded and it is checked
    again; if still not taken, the caregiver is called.  ``3^M`` leaves as a tree.
``escalation``
    The front door opened at night: k prompts, each followed by a look at the door; if it
    is still open after the last one, the caregiver is called.  k + 1 leaves.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

from carebook.pddl.model import Domain, Problem

FIND_PERSON_DOMAIN = """
(define (domain find_person)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (robot_at ?r - room) (adjacent ?a ?b - room) (person_in ?r - room)
               (reminded))
  (:action move
    :parameters (?from ?to - room)
    :precondition (and (robot_at ?from) (adjacent ?from ?to))
    :effect (and (robot_at ?to) (not (robot_at ?from))))
  (:action look
    :parameters (?r - room)
    :precondition (robot_at ?r)
    :observe (person_in ?r))
  (:action remind
    :parameters (?r - room)
    :precondition (and (robot_at ?r) (person_in ?r))
    :effect (reminded)))
"""

MEDICATIONS_DOMAIN = """
(define (domain medications)
  (:requirements :strips :typing)
  (:types medication)
  (:predicates (taken ?m - medication) (not_taken ?m - medication)
               (reminded ?m - medication)
               (taken_after_reminder ?m - medication)
               (not_taken_after_reminder ?m - medication)
               (caregiver_called ?m - medication) (handled ?m - medication))
  (:action check_medication
    :parameters (?m - medication)
    :observe (taken ?m))
  (:action confirm_taken
    :parameters (?m - medication)
    :precondition (taken ?m)
    :effect (handled ?m))
  (:action remind
    :parameters (?m - medication)
    :precondition (not_taken ?m)
    :effect (reminded ?m))
  (:action recheck_medication
    :parameters (?m - medication)
    :precondition (reminded ?m)
    :observe (taken_after_reminder ?m))
  (:action confirm_taken_after_reminder
    :parameters (?m - medication)
    :precondition (taken_after_reminder ?m)
    :effect (handled ?m))
  (:action call_caregiver
    :parameters (?m - medication)
    :precondition (and (reminded ?m) (not_taken_after_reminder ?m))
    :effect (and (caregiver_called ?m) (handled ?m))))
"""

ESCALATION_DOMAIN = """
(define (domain escalation)
  (:requirements :strips :typing)
  (:types prompt)
  (:predicates (first ?p - prompt) (after ?p ?q - prompt) (last ?p - prompt)
               (prompted ?p - prompt) (door_closed_after ?p - prompt)
               (door_open_after ?p - prompt) (caregiver_called) (is_safe))
  (:action give_first_prompt
    :parameters (?p - prompt)
    :precondition (first ?p)
    :effect (prompted ?p))
  (:action give_next_prompt
    :parameters (?p ?q - prompt)
    :precondition (and (after ?p ?q) (door_open_after ?p))
    :effect (prompted ?q))
  (:action check_door
    :parameters (?p - prompt)
    :precondition (prompted ?p)
    :observe (door_closed_after ?p))
  (:action confirm_safe
    :parameters (?p - prompt)
    :precondition (door_closed_after ?p)
    :effect (is_safe))
  (:action call_caregiver
    :parameters (?p - prompt)
    :precondition (and (last ?p) (door_open_after ?p))
    :effect (and (caregiver_called) (is_safe))))
"""


def _paired_unknown(true: str, false: str) -> str:
    """``(unknown a) (unknown b) (oneof a b)``: the dialect's way to say "a or not a"."""
    return f"(unknown {true}) (unknown {false}) (oneof {true} {false})"


def find_person_problem(rooms: int) -> str:
    names = [f"room_{i}" for i in range(1, rooms + 1)]
    adjacent = " ".join(f"(adjacent {a} {b}) (adjacent {b} {a})"
                        for a, b in itertools.pairwise(names))
    unknown = " ".join(f"(unknown (person_in {r}))" for r in names)
    members = " ".join(f"(person_in {r})" for r in names)
    return f"""(define (problem find_person_{rooms}) (:domain find_person)
  (:objects {" ".join(names)} - room)
  (:init (robot_at {names[0]}) {adjacent} {unknown} (oneof {members}))
  (:goal (reminded)))"""


def find_person_complete_problem(rooms: int) -> str:
    """Find-person where the robot may move between any two rooms (issue 14): ``N (N-1)``
    ground moves, every room one step from every other."""
    names = [f"room_{i}" for i in range(1, rooms + 1)]
    adjacent = " ".join(f"(adjacent {a} {b})" for a in names for b in names if a != b)
    unknown = " ".join(f"(unknown (person_in {r}))" for r in names)
    members = " ".join(f"(person_in {r})" for r in names)
    return f"""(define (problem find_person_complete_{rooms}) (:domain find_person)
  (:objects {" ".join(names)} - room)
  (:init (robot_at {names[0]}) {adjacent} {unknown} (oneof {members}))
  (:goal (reminded)))"""


def medications_problem(medications: int) -> str:
    names = [f"medication_{i}" for i in range(1, medications + 1)]
    init = " ".join(
        _paired_unknown(f"(taken {m})", f"(not_taken {m})") + " "
        + _paired_unknown(f"(taken_after_reminder {m})", f"(not_taken_after_reminder {m})")
        for m in names)
    goal = " ".join(f"(handled {m})" for m in names)
    return f"""(define (problem medications_{medications}) (:domain medications)
  (:objects {" ".join(names)} - medication)
  (:init {init})
  (:goal (and {goal})))"""


def escalation_problem(prompts: int) -> str:
    names = [f"prompt_{i}" for i in range(1, prompts + 1)]
    chain = " ".join(f"(after {a} {b})" for a, b in itertools.pairwise(names))
    doors = " ".join(_paired_unknown(f"(door_closed_after {p})", f"(door_open_after {p})")
                     for p in names)
    return f"""(define (problem escalation_{prompts}) (:domain escalation)
  (:objects {" ".join(names)} - prompt)
  (:init (first {names[0]}) (last {names[-1]}) {chain} {doors})
  (:goal (is_safe)))"""


@dataclass(frozen=True)
class Family:
    """A benchmark family: PDDL generators and the plan's leaf count as a tree.

    ``tree_leaves`` is ``None`` where the number of leaves depends on the plan found
    (the classic families of :mod:`carebook.planner.classics`).
    """

    name: str
    size_name: str
    domain_text: str
    problem_text: Callable[[int], str]
    tree_leaves: Callable[[int], int] | None = None

    def instance(self, size: int) -> tuple[Domain, Problem]:
        """Parse the instance of the given size."""
        if size < 1:
            raise ValueError(f"{self.name}: size must be at least 1, got {size}")
        from carebook.pddl.parser import parse_domain, parse_problem  # lark: when used

        domain = parse_domain(self.domain_text, f"<{self.name} domain>")
        return domain, parse_problem(self.problem_text(size), f"<{self.name} {size}>",
                                     domain=domain)


FAMILIES: dict[str, Family] = {
    "find-person": Family("find-person", "rooms", FIND_PERSON_DOMAIN, find_person_problem,
                          lambda n: n),
    "find-person-complete": Family("find-person-complete", "rooms", FIND_PERSON_DOMAIN,
                                   find_person_complete_problem, lambda n: n),
    "medications": Family("medications", "medications", MEDICATIONS_DOMAIN,
                          medications_problem, lambda m: 3 ** m),
    "escalation": Family("escalation", "prompts", ESCALATION_DOMAIN, escalation_problem,
                         lambda k: k + 1),
}
