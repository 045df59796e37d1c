"""Enumerating initial worlds: assignments of the unknowns that satisfy ``oneof``/``or``.

Used by :attr:`carebook.planner.grounding.GroundTask.initial_worlds` (all worlds at
once) and by :class:`carebook.planner.belief.BeliefSpace` (one group of unknowns at a
time, :func:`initial_groups_of`).  Seed 000, Figure 3; Contingent-FF's initial-state
semantics (Hoffmann & Brafman 2005).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterator

from carebook.planner.grounding import Condition, condition_atoms
from carebook.planner.masks import bits

#: a ``oneof``/``or`` clause of ``:init``, compiled
Clause = tuple[str, list[Condition]]


def initial_worlds_of(
    base: int, unknown: list[int], constraints: list[tuple[str, list[Condition]]]
) -> Iterator[int]:
    """Enumerate every assignment of the unknown fluents that satisfies the constraints.

    ``oneof``: exactly one part holds; ``or``: at least one does.  Backtracking over the
    unknown fluents; after each assignment every constraint that reads the fluent is
    evaluated three-valued, so a ``oneof`` over n fluents costs n worlds, not ``2^n``.
    """
    assigned_base = ~sum(1 << a for a in unknown)
    compiled = [(kind, parts, _plain_atoms(parts)) for kind, parts in constraints]
    watch: dict[int, list[tuple[str, list[Condition], int | None]]] = {}
    for constraint in compiled:
        atoms = {a for part in constraint[1] for a in condition_atoms(part)}
        for atom in sorted(atoms):
            watch.setdefault(atom, []).append(constraint)

    def possible(constraint: tuple[str, list[Condition], int | None], world: int,
                 assigned: int) -> bool:
        kind, parts, atoms = constraint
        if atoms is not None:  # the usual case, in O(1): bit counts
            true = (world & assigned & atoms).bit_count()
            open_ = atoms & ~assigned
            if kind == "oneof":
                return true <= 1 and (true == 1 or open_ != 0)
            return true >= 1 or open_ != 0
        values = [_holds3(part, world, assigned) for part in parts]
        true = values.count(True)
        if kind == "oneof":
            return true <= 1 and (true == 1 or None in values)
        return true >= 1 or None in values

    if not all(possible(constraint, base, assigned_base) for constraint in compiled):
        return

    def extend(position: int, world: int, assigned: int) -> Iterator[int]:
        if position == len(unknown):
            yield world
            return
        atom = unknown[position]
        now = assigned | 1 << atom
        for value in (0, 1):
            candidate = world | (value << atom)
            if all(possible(constraint, candidate, now) for constraint in watch.get(atom, ())):
                yield from extend(position + 1, candidate, now)

    yield from extend(0, base, assigned_base)


def initial_groups_of(base: int, unknown: int, constraints: list[Clause], clauses: list[int],
                      members: dict[int, int], relevant: int, tick: Callable[[], None]
                      ) -> tuple[list[int], list[frozenset[int]], bool]:
    """The initial partial worlds of each group of correlated fluents.

    Parameters
    ----------
    base, unknown
        The fluents known true, and those unknown, initially (bit masks).
    constraints, clauses
        The ``oneof``/``or`` clauses and, for each, the uncertain fluents it reads
        (a clause lies within one group, or reads none).
    members
        ``{root: the fluents of its group}`` (:meth:`~carebook.planner.masks.Components.members`).
    relevant
        The fluents tracked; a group with none is only checked for consistency.
    tick
        Called once per group (the caller's clock).

    Returns
    -------
    tuple
        ``(tracked fluents of each group, its initial partial worlds, contradictory)``,
        groups in order of their lowest fluent; ``contradictory`` if some group, or the
        clauses reading no uncertain fluent, allow no world at all.
    """
    root_of = {atom: root for root, mask in members.items() for atom in bits(mask)}
    clauses_of: dict[int, list[Clause]] = {}
    free: list[Clause] = []
    for constraint, mask in zip(constraints, clauses, strict=True):
        if not mask:
            free.append(constraint)
            continue
        lowest = (mask & -mask).bit_length() - 1  # its group holds all its fluents
        clauses_of.setdefault(root_of[lowest], []).append(constraint)
    group_masks: list[int] = []
    groups: list[frozenset[int]] = []
    contradictory = False
    for root in sorted(members, key=lambda r: members[r] & -members[r]):
        tick()
        full = members[root]
        worlds = initial_worlds_of(base, bits(full & unknown), clauses_of.get(root, []))
        tracked = full & relevant
        if not tracked:
            contradictory |= next(itertools.islice(worlds, 1), None) is None
            continue
        seen = [w & full for w in worlds]
        contradictory |= not seen
        group_masks.append(tracked)
        groups.append(frozenset(w & tracked for w in seen))
    if free and next(initial_worlds_of(base, [], free), None) is None:
        contradictory = True
    return group_masks, groups, contradictory


def _plain_atoms(parts: list[Condition]) -> int | None:
    """The mask of the parts if every part is a distinct plain atom, else None."""
    mask = 0
    for part in parts:
        if part[0] != "atom" or mask >> part[1] & 1:
            return None
        mask |= 1 << part[1]
    return mask


def _holds3(condition: Condition, world: int, assigned: int) -> bool | None:
    """Three-valued :func:`holds`: ``None`` while it depends on unassigned fluents."""
    kind = condition[0]
    if kind == "atom":
        return bool(world >> condition[1] & 1) if assigned >> condition[1] & 1 else None
    if kind == "not":
        inner = _holds3(condition[1], world, assigned)
        return None if inner is None else not inner
    if kind in ("and", "or"):
        values = [_holds3(c, world, assigned) for c in condition[1]]
        decisive = kind == "or"
        if decisive in values:
            return decisive
        return None if None in values else not decisive
    return kind == "true"
