"""Bomb-in-the-toilet with sensing, and medical diagnosis: the sensing classics.

Generators, from the published descriptions, in the dialect Contingent-FF reads
(Hoffmann & Brafman 2005, "Contingent planning via heuristic forward search with
implicit belief states", ICAPS; Albore, Palacios & Geffner 2009, "A translation-based
approach to contingent planning", IJCAI -- CLG).

``btcs``
    Bomb in the toilet with clogging and sensing (Contingent-FF's BTCS): the bomb is in
    one of N packages; dunking a package into the toilet disarms the bomb if it is in
    that package and clogs the toilet; flushing unclogs it; a package can be sensed for
    the bomb.  The toilet must end unclogged.  A conformant plan exists (dunk and flush
    every package); sensing makes it shorter on most branches.
``ebtcs``
    CLG's variant: a package may only be dunked when it is *known* to hold the bomb, so
    the plan must sense package after package -- N leaves.
``medpks``
    Medical diagnosis with sensing (Petrick & Bacchus's PKS example, as Contingent-FF and
    CLG use it): the patient has one of N illnesses; the matching medicine cures it and any
    other kills the patient; a stain test colours stain ``s_i`` for illness ``i`` and
    each stain can be inspected.  N leaves.
"""

from __future__ import annotations

BTCS_DOMAIN = """
(define (domain btcs)
  (:requirements :strips :typing)
  (:types package toilet)
  (:predicates (bomb_in ?p - package) (disarmed) (clogged ?t - toilet))
  (:action sense_package
    :parameters (?p - package)
    :observe (bomb_in ?p))
  (:action dunk
    :parameters (?p - package ?t - toilet)
    :precondition (not (clogged ?t))
    :effect (and (when (bomb_in ?p) (disarmed)) (clogged ?t)))
  (:action flush
    :parameters (?t - toilet)
    :effect (not (clogged ?t))))
"""

EBTCS_DOMAIN = """
(define (domain ebtcs)
  (:requirements :strips :typing)
  (:types package toilet)
  (:predicates (bomb_in ?p - package) (disarmed) (clogged ?t - toilet))
  (:action sense_package
    :parameters (?p - package)
    :observe (bomb_in ?p))
  (:action dunk
    :parameters (?p - package ?t - toilet)
    :precondition (and (bomb_in ?p) (not (clogged ?t)))
    :effect (and (disarmed) (clogged ?t)))
  (:action flush
    :parameters (?t - toilet)
    :effect (not (clogged ?t))))
"""

MEDPKS_DOMAIN = """
(define (domain medpks)
  (:requirements :strips :typing)
  (:types illness stain)
  (:predicates (ill ?i - illness) (shows ?i - illness ?s - stain) (stained ?s - stain)
               (cured) (dead))
  (:action stain_test
    :precondition (not (dead))
    :effect (forall (?i - illness ?s - stain)
              (when (and (ill ?i) (shows ?i ?s)) (stained ?s))))
  (:action inspect_stain
    :parameters (?s - stain)
    :precondition (not (dead))
    :observe (stained ?s))
  (:action medicate
    :parameters (?i - illness)
    :precondition (not (dead))
    :effect (and (when (ill ?i) (cured)) (when (not (ill ?i)) (dead)))))
"""


def _one_of(atoms: list[str]) -> str:
    """``(unknown a) ... (oneof a ...)``: exactly one of ``atoms`` holds, which is hidden."""
    return " ".join(f"(unknown {a})" for a in atoms) + f" (oneof {' '.join(atoms)})"


def btcs_problem(packages: int, name: str = "btcs") -> str:
    """N packages, one toilet, the bomb in one package (worlds: N)."""
    names = [f"package_{i}" for i in range(1, packages + 1)]
    return f"""(define (problem {name}_{packages}) (:domain {name})
  (:objects {" ".join(names)} - package toilet_1 - toilet)
  (:init {_one_of([f"(bomb_in {p})" for p in names])})
  (:goal (and (disarmed) (not (clogged toilet_1)))))"""


def ebtcs_problem(packages: int) -> str:
    """CLG's ebtcs: as :func:`btcs_problem`, for the ``ebtcs`` domain."""
    return btcs_problem(packages, "ebtcs")


def medpks_problem(illnesses: int) -> str:
    """N illnesses, one stain each (worlds: N)."""
    ill = [f"illness_{i}" for i in range(1, illnesses + 1)]
    stains = [f"stain_{i}" for i in range(1, illnesses + 1)]
    shows = " ".join(f"(shows {i} {s})" for i, s in zip(ill, stains, strict=True))
    return f"""(define (problem medpks_{illnesses}) (:domain medpks)
  (:objects {" ".join(ill)} - illness {" ".join(stains)} - stain)
  (:init {shows} {_one_of([f"(ill {i})" for i in ill])})
  (:goal (and (cured) (not (dead)))))"""
