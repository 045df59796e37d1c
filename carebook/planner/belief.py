"""Factored belief states: independent groups of unknowns, only what can still matter.

A belief is the set of worlds the robot cannot yet tell apart (seed 000, "A
Knowledge-engineering-enhanced AI planner": Contingent-FF's semantics, Hoffmann & Brafman
2005).  Enumerating it explodes as protocols grow -- M medications, each unknown, are
``2^M`` worlds -- so :class:`BeliefSpace` stores a belief as ``(known, groups)``:

* ``known`` -- the fluents whose value is the same in every world, as one bit mask;
* ``groups`` -- one ``frozenset`` of partial worlds per *group* of fluents that may be
  correlated.  The belief is the cross product of its groups.

Groups are the connected components of the fluents that can ever be uncertain, linked by
the ``oneof``/``or`` clauses of ``:init`` and by every conditional effect whose condition
reads an uncertain fluent (the effect's fluents then depend on it).  Nothing else can
correlate two fluents: an unconditional effect sets a fluent alike in every world, and a
sensing action only selects worlds.  So the product form is exact, not an approximation.

*Relevance* (:mod:`~carebook.planner.relevance`) drops what cannot matter (Bonet &
Geffner's relevance analysis, as used by Contingent-FF's and K-planner's reductions): a
fluent is tracked only if the goal, the precondition or an effect condition of an action
that can change a tracked fluent, or an observation correlated with a tracked fluent
reads it.  It is recomputed as goals are
reached for good: a goal fact that holds in every world and that no action can undo frees
every fluent that only served it, so "medication 3 was taken" and "the caregiver was
called about medication 3" become the same belief once medication 3 is handled.  That
is what keeps plan graphs linear where their trees are exponential.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass

from carebook.planner.grounding import (
    Condition,
    Countdown,
    GroundAction,
    GroundTask,
    holds,
)
from carebook.planner.masks import Components, atom_mask, bits, literal_masks
from carebook.planner.relevance import Relevance
from carebook.planner.worlds import initial_groups_of

#: ``(known, groups)``: a bit mask and one frozenset of partial worlds per group
Belief = tuple[int, tuple[frozenset[int], ...]]
#: ``(condition, add mask, delete mask)``
Effect = tuple[Condition, int, int]


class BeliefSpaceTimeoutError(Exception):
    """Building or re-projecting a :class:`BeliefSpace` passed its ``deadline``.

    Like :class:`~carebook.planner.grounding.GroundingTimeoutError`: a planner status
    (``"timeout"``), which :func:`carebook.planner.search.plan_task` reports.
    """


@dataclass(frozen=True)
class CompiledAction:
    """A ground action compiled for factored beliefs."""

    index: int
    action: GroundAction
    literals: tuple[int, int] | None  # precondition as (positive, negative) masks
    known_effects: tuple[Effect, ...]
    group_effects: tuple[tuple[int, tuple[Effect, ...]], ...]
    observe_group: int  # group of the observed fluent; -1 if it is known or none
    reads: int  # fluents read by the precondition, the observation and effect conditions


class BeliefSpace:
    """The factored belief states of one grounded task (see the module docstring).

    Parameters
    ----------
    task
        The grounded task.
    deadline
        A :func:`time.perf_counter` value: building the space, and each later relevance
        fixpoint (``relevance``, :meth:`Relevance.relevance`), stops past it with
        :class:`BeliefSpaceTimeoutError`.  The clock is read at the first and then every
        :data:`~carebook.planner.grounding.CLOCK_EVERY` actions visited, as grounding
        does.  ``None``: no limit.
    """

    def __init__(self, task: GroundTask, deadline: float | None = None) -> None:
        self.task = task
        self._tick = Countdown(deadline, lambda: BeliefSpaceTimeoutError(
            "building the belief space passed the deadline"), time.perf_counter).tick
        actions = task.actions
        analysis = Relevance(task, self._tick)
        self.goal_mask, self.goal_literals = analysis.goal_mask, analysis.goal_literals
        self.uncertain, self.changeable = analysis.uncertain, analysis.changeable
        self.relevance = analysis.relevance
        self.reached_for_good = analysis.reached_for_good
        uncertain, clauses = self.uncertain, analysis.clauses
        self._triggers: dict[int, tuple[list[int], dict[int, list[int]], int]] = {}
        self.relevant = self.relevance(0)[0]
        # -- the groups actually tracked --------------------------------------------
        narrow = Components()
        for mask in clauses:
            narrow.union(mask)
        for action in actions:
            self._tick()
            for effect in action.effects:
                reads = atom_mask(effect.condition) & uncertain
                touched = effect.add | effect.delete
                if reads and touched & self.relevant:
                    narrow.union(reads | touched)
        self.group_masks, initial_groups, self.contradictory = initial_groups_of(
            task.base, analysis.unknown_mask, task.constraints, clauses,
            narrow.members(uncertain), self.relevant, self._tick)
        self.group_of = {a: g for g, mask in enumerate(self.group_masks) for a in bits(mask)}
        self.grouped = sum(self.group_masks)
        self.known_mask = self.relevant & ~self.grouped
        self.compiled = [self._compile(i, a) for i, a in enumerate(actions)]
        self._stats: dict[frozenset[int], tuple[int, int]] = {}
        self._masks: dict[Belief, tuple[int, int]] = {}
        self.initial: Belief = self.canonical(
            (task.base & self.known_mask, tuple(initial_groups)), self.relevant)

    # -- compiling -------------------------------------------------------------------
    def _compile(self, index: int, action: GroundAction) -> CompiledAction:
        self._tick()
        known: list[Effect] = []
        by_group: dict[int, list[Effect]] = {}
        reads = atom_mask(action.precondition)
        for effect in action.effects:
            add, delete = effect.add & self.known_mask, effect.delete & self.known_mask
            if add | delete:
                known.append((effect.condition, add, delete))
            touched = (effect.add | effect.delete) & self.grouped
            for group in sorted({self.group_of[a] for a in bits(touched)}):
                mask = self.group_masks[group]
                add, delete = effect.add & mask, effect.delete & mask
                if add | delete:
                    by_group.setdefault(group, []).append((effect.condition, add, delete))
            if (effect.add | effect.delete) & self.relevant:
                reads |= atom_mask(effect.condition)
        observe_group = -1
        if action.observe is not None:
            reads |= 1 << action.observe
            observe_group = self.group_of.get(action.observe, -1)
        return CompiledAction(index, action, literal_masks(action.precondition),
                              tuple(known), tuple((g, tuple(e)) for g, e in by_group.items()),
                              observe_group, reads)

    # -- reading beliefs ---------------------------------------------------------------
    def masks(self, belief: Belief) -> tuple[int, int]:
        """``(true in every world, true in some world)`` as bit masks (cached)."""
        cached = self._masks.get(belief)
        if cached is not None:
            return cached
        known, groups = belief
        every = some = known
        stats = self._stats
        for worlds in groups:
            pair = stats.get(worlds)
            if pair is None:
                both = -1
                either = 0
                for world in worlds:
                    both &= world
                    either |= world
                pair = stats[worlds] = (both, either)
            every |= pair[0]
            some |= pair[1]
        self._masks[belief] = (every, some)
        return every, some

    def worlds(self, belief: Belief) -> int:
        """How many worlds the belief holds."""
        count = 1
        for worlds in belief[1]:
            count *= len(worlds)
        return count

    def holds(self, condition: Condition, belief: Belief,
              masks: tuple[int, int] | None = None) -> bool:
        """True if ``condition`` holds in every world of ``belief``."""
        every, some = masks or self.masks(belief)
        literals = literal_masks(condition)
        if literals is not None:
            return every & literals[0] == literals[0] and not some & literals[1]
        if condition[0] == "and":
            return all(self.holds(part, belief, (every, some)) for part in condition[1])
        known, groups = belief
        reads = atom_mask(condition)
        involved = [groups[g] for g, mask in enumerate(self.group_masks) if mask & reads]
        for combo in itertools.product(*involved):
            world = known
            for part in combo:
                world |= part
            if not holds(condition, world):
                return False
        return True

    def is_goal(self, belief: Belief, masks: tuple[int, int] | None = None) -> bool:
        return self.holds(self.task.goal, belief, masks)

    def applicable(self, action: CompiledAction, belief: Belief,
                   masks: tuple[int, int]) -> bool:
        if action.literals is not None:
            positive, negative = action.literals
            return masks[0] & positive == positive and not masks[1] & negative
        return self.holds(action.action.precondition, belief, masks)

    # -- changing beliefs ----------------------------------------------------------------
    def canonical(self, belief: Belief, keep: int) -> Belief:
        """Drop untracked fluents; re-project if a goal was just reached for good."""
        known, groups = belief
        reached = self.reached_for_good(*self.masks(belief))
        tracked = self.relevance(reached)[0]
        if tracked & keep != keep:
            keep &= tracked
            groups = tuple(frozenset(w & keep for w in ws) if self.group_masks[g] & ~keep
                           else ws for g, ws in enumerate(groups))
        return known & keep, groups

    def apply(self, action: CompiledAction, belief: Belief, keep: int) -> Belief:
        """The belief after a non-sensing action (effects apply per world)."""
        known, groups = belief
        add = delete = 0
        for condition, plus, minus in action.known_effects:
            if condition[0] == "true" or holds(condition, known):
                add |= plus
                delete |= minus
        if action.group_effects:
            changed = list(groups)
            for group, effects in action.group_effects:
                changed[group] = frozenset(
                    _apply_world(effects, known, world) & keep for world in groups[group])
            groups = tuple(changed)
        return self.canonical((((known & ~delete) | add) & keep, groups), keep)

    def split(self, action: CompiledAction, belief: Belief,
              keep: int) -> tuple[Belief | None, Belief | None]:
        """The beliefs after sensing: worlds where the observed fluent is true / false.

        The effects apply first and the observation reads the world they leave
        (Contingent-FF's and CLG's semantics: a sensing action's observation is made in
        the state the action results in).  Either side is ``None`` when no world gives
        that observation.
        """
        if action.known_effects or action.group_effects:
            belief = self.apply(action, belief, keep)
        known, groups = belief
        bit = 1 << int(action.action.observe)  # type: ignore[arg-type]
        if action.observe_group < 0:
            sides: tuple[Belief | None, Belief | None] = (
                (belief, None) if known & bit else (None, belief))
        else:
            worlds = groups[action.observe_group]
            yes = frozenset(w for w in worlds if w & bit)
            no = worlds - yes
            sides = tuple(_replace(belief, action.observe_group, part) if part else None
                          for part in (yes, no))  # type: ignore[assignment]
        return tuple(None if side is None else self.canonical(side, keep)
                     for side in sides)  # type: ignore[return-value]

    def successors(self, belief: Belief) -> list[tuple[int, tuple[Belief, ...]]]:
        """Every useful ``(action index, children)``: one child, or two for sensing.

        Only relevant, applicable actions; an action that changes nothing tracked is left
        out.  A sensing action whose outcome is already known teaches nothing, but its
        effect may still be what the plan needs: it is kept, with that one outcome as
        both children (the plan node's other branch can never be taken).
        """
        masks = self.masks(belief)
        reached = self.reached_for_good(*masks)
        keep, _ = self.relevance(reached)
        always, by_atom, triggers = self._triggered(reached)
        candidates = list(always)
        for atom in bits(masks[0] & triggers):
            candidates += by_atom[atom]
        candidates.sort()  # grounding order, as if every relevant action were tried
        out = []
        for index in candidates:
            action = self.compiled[index]
            if not self.applicable(action, belief, masks):
                continue
            if action.action.observe is not None:
                yes, no = self.split(action, belief, keep)
                if yes is not None and no is not None:
                    out.append((index, (yes, no)))
                else:
                    only = yes if no is None else no
                    if only is not None and only != belief:
                        out.append((index, (only, only)))
            else:
                after = self.apply(action, belief, keep)
                if after != belief:
                    out.append((index, (after,)))
        return out

    def _triggered(self, reached: int) -> tuple[list[int], dict[int, list[int]], int]:
        """The relevant actions indexed by one fluent their precondition needs true.

        ``(always, by_atom, triggers)``: an action whose precondition is a conjunction of
        literals with a positive one is filed under one such fluent (a changeable one if
        it has any, so not a static fact true everywhere), and is only tried in a belief
        where that fluent holds in every world; the others are always tried.  So finding
        the applicable actions costs the fluents known true, not the ground actions (the
        N (N-1) moves of a complete graph of rooms).  Cached per relevance.
        """
        cached = self._triggers.get(reached)
        if cached is not None:
            return cached
        changeable = self.changeable[0] | self.changeable[1]
        always: list[int] = []
        by_atom: dict[int, list[int]] = {}
        for index in self.relevance(reached)[1]:
            literals = self.compiled[index].literals
            if literals is None or not literals[0]:
                always.append(index)
                continue
            choice = literals[0] & changeable or literals[0]
            by_atom.setdefault((choice & -choice).bit_length() - 1, []).append(index)
        triggers = sum(1 << atom for atom in by_atom)
        result = self._triggers[reached] = (always, by_atom, triggers)
        return result

    def reads(self, action: CompiledAction, belief: Belief) -> int:
        """The fluents ``action`` reads in ``belief``.

        Effects that can only change untracked fluents, or goal facts reached for good
        (which no action can undo), are left out: they change nothing that matters.
        """
        masks = self.masks(belief)
        reached = self.reached_for_good(*masks)
        keep = self.relevance(reached)[0] & ~reached
        ground_action = action.action
        mask = atom_mask(ground_action.precondition)
        if ground_action.observe is not None:
            mask |= 1 << ground_action.observe
        for effect in ground_action.effects:
            if (effect.add | effect.delete) & keep:
                mask |= atom_mask(effect.condition)
        return mask

    def keep(self, belief: Belief) -> int:
        """The fluents tracked in ``belief``."""
        return self.relevance(self.reached_for_good(*self.masks(belief)))[0]


def _apply_world(effects: tuple[Effect, ...], known: int, world: int) -> int:
    add = delete = 0
    full = known | world
    for condition, plus, minus in effects:
        if condition[0] == "true" or holds(condition, full):
            add |= plus
            delete |= minus
    return (world & ~delete) | add


def _replace(belief: Belief, group: int, worlds: frozenset[int]) -> Belief:
    known, groups = belief
    return known, (*groups[:group], worlds, *groups[group + 1:])
