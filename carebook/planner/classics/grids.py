"""The grid classics: doors, localize, colorballs, wumpus and grid.

Generators, from the published descriptions (CLG: Albore, Palacios & Geffner 2009;
Contingent-FF: Hoffmann & Brafman 2005), in the dialect Contingent-FF reads.  Cells
are ``p<column>-<row>``, 1-based; ``adj`` is the 4-neighbourhood, both ways.

``doors``  (size N: an N x N grid)
    Every even column but the last is a wall with one door at an unknown row; the
    agent must sense a door from a neighbouring cell before stepping through it, from
    the middle of the first column to the middle of the last.  ``N^(N//2)`` worlds,
    factored: one hidden door per wall.
``localize``  (size N: an N x N ladder)
    The robot is in an unknown cell of a ladder-shaped maze (both outer columns and
    every odd row); moves have conditional effects (a wall stops it), and it senses
    which of the four sides are free -- ``check_walls`` sets the readings, ``sense_*``
    observe them.  It must reach the top-right corner.  One group of ``~N^2/2``
    worlds, the hardest shape for a planner whose beliefs are sets of worlds.
``colorballs``  (size K: K balls on a 3 x 3 grid, two colours)
    Each ball is in an unknown cell and of an unknown colour; the agent looks for a
    ball in its cell, picks it up, looks at its colour and drops it in the garbage of
    that colour.  ``18^K`` worlds, factored per ball.
``wumpus``  (size N: an N x N cave)
    Between each pair of consecutive diagonal cells one of the two connecting cells
    hides a wumpus or a pit (alternately); a stench or a breeze sensed from a
    neighbouring cell tells which.  The agent walks from the bottom-left corner to the
    gold in the top-right corner and grabs it.  ``2^(N-1)`` worlds.
``grid``  (size N: an N x N grid)
    Contingent-FF's Grid: every even column but the last is locked, each lock of an
    unknown shape (circle or square); the two keys lie at the start and the robot holds
    one at a time; it senses a lock's shape from a neighbouring cell and opens it with
    the matching key, from the bottom-left to the top-right corner.
"""

from __future__ import annotations

from collections.abc import Iterator


def _cell(column: int, row: int) -> str:
    return f"p{column}-{row}"


def _cells(n: int) -> list[str]:
    return [_cell(c, r) for c in range(1, n + 1) for r in range(1, n + 1)]


def _neighbours(n: int) -> Iterator[tuple[str, str]]:
    """Every ordered pair of 4-neighbours of an n x n grid."""
    for c in range(1, n + 1):
        for r in range(1, n + 1):
            for dc, dr in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                if 1 <= c + dc <= n and 1 <= r + dr <= n:
                    yield _cell(c, r), _cell(c + dc, r + dr)


def _adjacent(n: int) -> str:
    return " ".join(f"(adj {a} {b})" for a, b in _neighbours(n))


def _one_of(atoms: list[str]) -> str:
    return " ".join(f"(unknown {a})" for a in atoms) + f" (oneof {' '.join(atoms)})"


def _walls(n: int) -> list[int]:
    """The columns that are walls (doors) or locks: even columns before the last."""
    return [c for c in range(2, n) if c % 2 == 0]


DOORS_DOMAIN = """
(define (domain doors)
  (:requirements :strips :typing)
  (:types pos)
  (:predicates (adj ?i ?j - pos) (at ?i - pos) (opened ?i - pos))
  (:action sense_door
    :parameters (?i ?j - pos)
    :precondition (and (at ?i) (adj ?i ?j))
    :observe (opened ?j))
  (:action move
    :parameters (?i ?j - pos)
    :precondition (and (adj ?i ?j) (at ?i) (opened ?j))
    :effect (and (not (at ?i)) (at ?j))))
"""


def doors_problem(n: int) -> str:
    if n < 2:
        raise ValueError(f"doors: the grid needs at least 2 columns, got {n}")
    middle = (n + 1) // 2
    walls = _walls(n)
    open_cells = " ".join(f"(opened {_cell(c, r)})" for c in range(1, n + 1)
                          if c not in walls for r in range(1, n + 1))
    doors = " ".join(_one_of([f"(opened {_cell(c, r)})" for r in range(1, n + 1)])
                     for c in walls)
    return f"""(define (problem doors_{n}) (:domain doors)
  (:objects {" ".join(_cells(n))} - pos)
  (:init (at {_cell(1, middle)}) {_adjacent(n)} {open_cells} {doors})
  (:goal (at {_cell(n, middle)})))"""


SIDES = ("up", "down", "left", "right")
_STEP = {"up": (0, 1), "down": (0, -1), "left": (-1, 0), "right": (1, 0)}

LOCALIZE_DOMAIN = """
(define (domain localize)
  (:requirements :strips :typing)
  (:types pos)
  (:predicates (at ?p - pos)
               (up_of ?p ?q - pos) (down_of ?p ?q - pos)
               (left_of ?p ?q - pos) (right_of ?p ?q - pos)
               (free_up) (free_down) (free_left) (free_right))
{moves}
  (:action check_walls
    :effect (and {readings}))
{senses})
"""


def localize_domain() -> str:
    forget = " ".join(f"(not (free_{s}))" for s in SIDES)
    moves = "\n".join(
        f"""  (:action move_{side}
    :effect (and {forget}
              (forall (?p ?q - pos)
                (when (and (at ?p) ({side}_of ?q ?p)) (and (at ?q) (not (at ?p)))))))"""
        for side in SIDES)
    readings = " ".join(f"(forall (?p ?q - pos) (when (and (at ?p) ({s}_of ?q ?p)) (free_{s})))"
                        for s in SIDES)
    senses = "\n".join(f"  (:action sense_{s}\n    :observe (free_{s}))" for s in SIDES)
    return LOCALIZE_DOMAIN.format(moves=moves, readings=readings, senses=senses)


def ladder(n: int) -> list[tuple[int, int]]:
    """The ladder's cells: both outer columns and every odd row."""
    return [(c, r) for c in range(1, n + 1) for r in range(1, n + 1)
            if c in (1, n) or r % 2 == 1]


def localize_problem(n: int) -> str:
    if n < 2:
        raise ValueError(f"localize: the grid needs at least 2 columns, got {n}")
    cells = set(ladder(n))
    passages = []
    for c, r in sorted(cells):
        for side, (dc, dr) in _STEP.items():
            if (c + dc, r + dr) in cells:  # (side_of q p): q is the cell on p's `side`
                passages.append(f"({side}_of {_cell(c + dc, r + dr)} {_cell(c, r)})")
    where = _one_of([f"(at {_cell(c, r)})" for c, r in sorted(cells)])
    return f"""(define (problem localize_{n}) (:domain localize)
  (:objects {" ".join(_cell(c, r) for c, r in sorted(cells))} - pos)
  (:init {" ".join(passages)} {where})
  (:goal (at {_cell(n, n)})))"""


COLORBALLS_DOMAIN = """
(define (domain colorballs)
  (:requirements :strips :typing)
  (:types pos ball colour garbage)
  (:predicates (adj ?i ?j - pos) (at ?i - pos) (ball_at ?o - ball ?i - pos)
               (holding ?o - ball) (colour_of ?o - ball ?c - colour)
               (garbage_at ?t - garbage ?i - pos) (garbage_colour ?t - garbage ?c - colour)
               (trashed ?o - ball))
  (:action observe_ball
    :parameters (?i - pos ?o - ball)
    :precondition (at ?i)
    :observe (ball_at ?o ?i))
  (:action observe_colour
    :parameters (?o - ball ?c - colour)
    :precondition (holding ?o)
    :observe (colour_of ?o ?c))
  (:action move
    :parameters (?i ?j - pos)
    :precondition (and (adj ?i ?j) (at ?i))
    :effect (and (not (at ?i)) (at ?j)))
  (:action pickup
    :parameters (?o - ball ?i - pos)
    :precondition (and (at ?i) (ball_at ?o ?i))
    :effect (and (holding ?o) (not (ball_at ?o ?i))))
  (:action trash
    :parameters (?o - ball ?c - colour ?t - garbage ?i - pos)
    :precondition (and (holding ?o) (colour_of ?o ?c) (garbage_colour ?t ?c)
                       (garbage_at ?t ?i) (at ?i))
    :effect (and (trashed ?o) (not (holding ?o)))))
"""

#: colorballs' grid side and colours (the balls are the size)
COLORBALLS_SIDE = 3
COLOURS = ("red", "blue")


def colorballs_problem(balls: int) -> str:
    n = COLORBALLS_SIDE
    names = [f"ball_{i}" for i in range(1, balls + 1)]
    cans = " ".join(f"(garbage_colour bin_{c} {c})" for c in COLOURS)
    where = (f"(garbage_at bin_{COLOURS[0]} {_cell(1, n)}) "
             f"(garbage_at bin_{COLOURS[1]} {_cell(n, n)})")
    hidden = " ".join(
        _one_of([f"(ball_at {o} {p})" for p in _cells(n)]) + " "
        + _one_of([f"(colour_of {o} {c})" for c in COLOURS]) for o in names)
    goal = " ".join(f"(trashed {o})" for o in names)
    return f"""(define (problem colorballs_{balls}) (:domain colorballs)
  (:objects {" ".join(_cells(n))} - pos {" ".join(names)} - ball {" ".join(COLOURS)} - colour
            {" ".join(f"bin_{c}" for c in COLOURS)} - garbage)
  (:init (at {_cell(1, 1)}) {_adjacent(n)} {cans} {where} {hidden})
  (:goal (and {goal})))"""


WUMPUS_DOMAIN = """
(define (domain wumpus)
  (:requirements :strips :typing)
  (:types pos)
  (:predicates (adj ?i ?j - pos) (at ?i - pos) (wumpus_at ?i - pos) (pit_at ?i - pos)
               (gold_at ?i - pos) (got_gold))
  (:action smell
    :parameters (?i ?j - pos)
    :precondition (and (at ?i) (adj ?i ?j))
    :observe (wumpus_at ?j))
  (:action feel_breeze
    :parameters (?i ?j - pos)
    :precondition (and (at ?i) (adj ?i ?j))
    :observe (pit_at ?j))
  (:action move
    :parameters (?i ?j - pos)
    :precondition (and (adj ?i ?j) (at ?i) (not (wumpus_at ?j)) (not (pit_at ?j)))
    :effect (and (not (at ?i)) (at ?j)))
  (:action grab
    :parameters (?i - pos)
    :precondition (and (at ?i) (gold_at ?i))
    :effect (got_gold)))
"""


def wumpus_problem(n: int) -> str:
    if n < 2:
        raise ValueError(f"wumpus: the cave needs at least 2 x 2 cells, got {n}")
    hazards = []
    for i in range(1, n):
        kind = "wumpus_at" if i % 2 else "pit_at"
        hazards.append(_one_of([f"({kind} {_cell(i + 1, i)})", f"({kind} {_cell(i, i + 1)})"]))
    return f"""(define (problem wumpus_{n}) (:domain wumpus)
  (:objects {" ".join(_cells(n))} - pos)
  (:init (at {_cell(1, 1)}) (gold_at {_cell(n, n)}) {_adjacent(n)} {" ".join(hazards)})
  (:goal (got_gold)))"""


GRID_DOMAIN = """
(define (domain grid)
  (:requirements :strips :typing)
  (:types pos key shape)
  (:predicates (adj ?i ?j - pos) (at ?i - pos) (open ?i - pos) (locked ?i - pos)
               (lock_shape ?i - pos ?s - shape) (key_shape ?k - key ?s - shape)
               (key_at ?k - key ?i - pos) (holding ?k - key) (arm_empty))
  (:action move
    :parameters (?i ?j - pos)
    :precondition (and (adj ?i ?j) (at ?i) (open ?j))
    :effect (and (not (at ?i)) (at ?j)))
  (:action pickup
    :parameters (?k - key ?i - pos)
    :precondition (and (at ?i) (key_at ?k ?i) (arm_empty))
    :effect (and (holding ?k) (not (key_at ?k ?i)) (not (arm_empty))))
  (:action putdown
    :parameters (?k - key ?i - pos)
    :precondition (and (at ?i) (holding ?k))
    :effect (and (key_at ?k ?i) (arm_empty) (not (holding ?k))))
  (:action sense_lock
    :parameters (?i ?j - pos ?s - shape)
    :precondition (and (at ?i) (adj ?i ?j) (locked ?j))
    :observe (lock_shape ?j ?s))
  (:action unlock
    :parameters (?i ?j - pos ?k - key ?s - shape)
    :precondition (and (at ?i) (adj ?i ?j) (locked ?j) (holding ?k) (key_shape ?k ?s)
                       (lock_shape ?j ?s))
    :effect (and (open ?j) (not (locked ?j)))))
"""

SHAPES = ("circle", "square")


def grid_problem(n: int) -> str:
    if n < 2:
        raise ValueError(f"grid: the grid needs at least 2 columns, got {n}")
    locks = _walls(n)
    opened = " ".join(f"(open {_cell(c, r)})" for c in range(1, n + 1) if c not in locks
                      for r in range(1, n + 1))
    locked = " ".join(
        f"(locked {_cell(c, r)}) "
        + _one_of([f"(lock_shape {_cell(c, r)} {s})" for s in SHAPES])
        for c in locks for r in range(1, n + 1))
    keys = " ".join(f"(key_shape key_{s} {s}) (key_at key_{s} {_cell(1, 1)})" for s in SHAPES)
    return f"""(define (problem grid_{n}) (:domain grid)
  (:objects {" ".join(_cells(n))} - pos {" ".join(f"key_{s}" for s in SHAPES)} - key
            {" ".join(SHAPES)} - shape)
  (:init (at {_cell(1, 1)}) (arm_empty) {_adjacent(n)} {opened} {keys} {locked})
  (:goal (at {_cell(n, n)})))"""
