"""Relaxed-plan heuristics on the knowledge level of a belief.

The delete relaxation (Bonet & Geffner 2001, ``h_add``) is run over *knowledge literals*:
``K p`` ("p holds in every world") and ``K not p``.  A relaxed action needs the knowledge
literals of its precondition and gives those of its effects; a relaxed sensing action
gives both ``K o`` and ``K not o`` -- the optimistic determinisation in which the robot
may pick the outcome it likes (Contingent-FF's relaxed planning over beliefs, Hoffmann &
Brafman 2005, and the K-translation of Palacios & Geffner 2009 work the same way) --
except an outcome that is false in every world of the belief and that no action can
make true.  A two-member ``oneof`` adds the rules ``K not p -> K q`` and
``K p -> K not q``.

The relaxed plan behind ``h_add``'s value is read back from its best supporters
(Hoffmann & Nebel 2001); its first steps name FF's *helpful actions*, which the search
tries first (:mod:`carebook.planner.search`): in ``grid`` walking back for the other key
looks like climbing to ``h_add``, and without them the weak-plan search flooded the
plateau in every direction (5,615 beliefs expanded for grid 5 against 154).  The engine
-- merged rules, bit masks, a bucket queue -- is :mod:`carebook.planner.relaxation`.

The knowledge relaxation cannot reason by cases, so it may call a solvable belief
hopeless.  It is therefore only a guide; dead ends are decided by the same relaxation run
over *possibility* literals (``p`` may be true in some world), which over-approximates
every world's future and so never declares a solvable belief dead, and by a goal fact
lost for good in some world (false there, and no action adds it), which the
relaxations, judging each literal over all worlds at once, cannot see.
"""

from __future__ import annotations

import time

from carebook.planner.belief import Belief, BeliefSpace
from carebook.planner.grounding import Condition
from carebook.planner.masks import Components, bits
from carebook.planner.relaxation import INFINITY, Relaxation, Rule

__all__ = ["INFINITY", "RelaxedPlanHeuristic"]

_MAX_DISJUNCTS = 16


def _dnf(condition: Condition, negate: bool = False) -> list[tuple[int, ...]] | None:
    """The condition as a list of literal tuples (``2*i`` true, ``2*i+1`` false).

    ``None`` when the form would be too large; ``[()]`` means always true, ``[]`` never.
    """
    kind = condition[0]
    if kind == "not":
        return _dnf(condition[1], not negate)
    if kind in ("true", "false"):
        return [()] if (kind == "true") != negate else []
    if kind == "atom":
        return [(2 * condition[1] + (1 if negate else 0),)]
    parts = [_dnf(part, negate) for part in condition[1]]
    if any(p is None for p in parts):
        return None
    conjunctive = (kind == "and") != negate
    if not conjunctive:
        out = [term for part in parts for term in part]  # type: ignore[union-attr]
        return out if len(out) <= _MAX_DISJUNCTS else None
    out: list[tuple[int, ...]] = [()]
    for part in parts:
        out = [a + b for a in out for b in part]  # type: ignore[union-attr]
        if len(out) > _MAX_DISJUNCTS:
            return None
    return out


class RelaxedPlanHeuristic:
    """``h_add`` over knowledge literals, with a possibility-level dead-end test.

    When the goal is a conjunction, the relaxation splits into *components* -- literals
    linked by some rule -- and ``h_add`` of the goal is the sum over components of the
    cost of their goal literals.  Each component's cost is cached by the literals that
    hold in it, so a step that changes one medication re-computes one medication.
    """

    def __init__(self, space: BeliefSpace) -> None:
        self.space = space
        task = space.task
        goal_literal = 2 * len(task.atoms)
        rules: list[Rule] = []
        actions: list[int | None] = []  # the action each rule relaxes; None: a oneof's

        def add_rules(cost: int, condition: Condition, extra: tuple[int, ...],
                      effects: tuple[int, ...], index: int) -> None:
            terms = _dnf(condition)
            if terms is None:
                terms = [()]  # too large to relax exactly: optimistic
            for term in terms:
                rules.append((cost, tuple(dict.fromkeys(term + extra)), effects))
                actions.append(index)

        for index in space.relevance(0)[1]:
            action = task.actions[index]
            pre = _dnf(action.precondition)
            pre_terms = pre if pre is not None else [()]
            for pre_term in pre_terms:
                if action.observe is not None:
                    rules.append((1, pre_term, (2 * action.observe, 2 * action.observe + 1)))
                    actions.append(index)
                for effect in action.effects:
                    literals = tuple([2 * a for a in bits(effect.add & space.relevant)]
                                     + [2 * a + 1 for a in bits(effect.delete & space.relevant)])
                    if literals:
                        add_rules(1, effect.condition, pre_term, literals, index)
        for kind, parts in task.constraints:
            if kind == "oneof" and len(parts) == 2 and all(p[0] == "atom" for p in parts):
                p, q = parts[0][1], parts[1][1]
                rules += [(0, (2 * p + 1,), (2 * q,)), (0, (2 * q + 1,), (2 * p,)),
                          (0, (2 * p,), (2 * q + 1,)), (0, (2 * q,), (2 * p + 1,))]
                actions += [None] * 4
        goal = _dnf(task.goal)
        terms = goal if goal is not None else [()]
        if len(terms) == 1:
            self.parts = self._components(rules, actions, terms[0], goal_literal,
                                          space.relevant)
        else:
            self.parts = [Relaxation([*rules, *((0, t, (goal_literal,)) for t in terms)],
                                      goal_literal, space.relevant,
                                      [*actions, *(None for _ in terms)])]
        self.changeable = space.changeable
        self.cache: dict[Belief, float] = {}
        self.first: dict[Belief, int] = {}  # the relaxed plan's first literals
        #: beliefs whose knowledge relaxation misses the goal (a possibility estimate)
        self.blind: set[Belief] = set()
        #: per action index, the literals its relaxed rules give (one bit layout for all)
        self.gives: dict[int, int] = {}
        for part in self.parts:
            for action, own in part.gives.items():
                self.gives[action] = self.gives.get(action, 0) | own
        self.computed = 0  # beliefs evaluated (not answered from the cache)
        self.seconds = 0.0  # [s] spent evaluating them

    @staticmethod
    def _components(rules: list[Rule], actions: list[int | None], goal: tuple[int, ...],
                    goal_literal: int, relevant: int) -> list[Relaxation]:
        """One relaxation per group of linked literals that holds goal literals."""
        linked = Components()
        for _, pre, effects in rules:
            linked.join([*pre, *effects])
        find = linked.find
        grouped: dict[int, list[int]] = {}
        for literal in goal:
            grouped.setdefault(find(literal), []).append(literal)
        parts = []
        for root, goals in grouped.items():
            atoms = 0
            for literal in {*(x for x in linked.parent if find(x) == root), *goals}:
                atoms |= 1 << (literal // 2)
            own = [n for n, r in enumerate(rules) if find((*r[1], *r[2])[0]) == root]
            parts.append(Relaxation([*(rules[n] for n in own), (0, tuple(goals), (goal_literal,))],
                                     goal_literal, atoms & relevant,
                                     [*(actions[n] for n in own), None]))
        return parts

    def lower_bound(self, belief: Belief) -> float:
        """An admissible bound on the steps any plan from ``belief`` takes on its longest
        branch: ``h_max`` over possibility literals.

        Every world of the belief holds the possibility literals it starts from, so the
        relaxation is a relaxation of each world's own classical problem, and ``h_max``
        never exceeds a relaxed plan's length; the longest branch serves some world and is
        at least that world's classical distance.  ``inf`` only for a proven dead end.
        """
        every, some = self.space.masks(belief)
        if self.goal_lost(every, some):
            return INFINITY
        keep = self.space.keep(belief)
        return max((part.value(every, some, keep, False, self.changeable, additive=False)
                    for part in self.parts), default=0.0)

    def __call__(self, belief: Belief) -> float:
        """An estimate of the actions still needed; ``inf`` only for a proven dead end.

        ``h_add`` over knowledge literals, summed over components (with the relaxed
        plan's first literals kept for :meth:`helpful`); where the knowledge relaxation
        cannot reach the goal, ``h_add`` over possibility literals, which decides dead
        ends.
        """
        cached = self.cache.get(belief)
        if cached is not None:
            return cached
        started = time.perf_counter()
        every, some = self.space.masks(belief)
        keep = self.space.keep(belief)
        value, first = self._estimate(every, some, keep)
        self.cache[belief] = value
        self.first[belief] = first
        if first < 0:  # the knowledge relaxation missed: the value is possibility's
            self.first[belief] = 0
            self.blind.add(belief)
        self.computed += 1  # per-call figures for `carebook bench planner`
        self.seconds += time.perf_counter() - started
        return value

    def _estimate(self, every: int, some: int, keep: int) -> tuple[float, int]:
        """``(value, first literals)`` of a belief's masks (see :meth:`__call__`).

        First literals ``-1``: the knowledge relaxation missed the goal, the value is
        possibility's ``h_add``.
        """
        if self.goal_lost(every, some):
            return INFINITY, 0
        value = 0.0
        first = 0
        for part in self.parts:
            size, part_first = part.relaxed_plan(every, some, keep, self.changeable)
            value += size
            if value == INFINITY:
                break
            first |= part_first
        if value < INFINITY:
            return value, first
        value = 0.0  # possibility decides dead ends
        for part in self.parts:
            value += part.value(every, some, keep, False, self.changeable)
            if value == INFINITY:
                return value, 0
        return value, -1  # finite, but only possibility's estimate

    def goal_lost(self, every: int, some: int) -> bool:
        """Is a goal literal false in some world for good (a proven dead end)?

        A goal fluent false in some world that no action adds, or true in some world
        that no action deletes: that world never reaches the goal, and a plan must reach
        it in every world.  Neither relaxation sees it -- each literal is judged over all
        worlds at once -- so medicating blindly in medpks looked one step from the goal.
        """
        literals = self.space.goal_literals
        if literals is None:
            return False
        positive, negative = literals
        deleted, added = self.changeable
        return bool(positive & ~every & ~added or negative & some & ~deleted)

    def helpful(self, belief: Belief, action: int) -> bool:
        """Is ``action`` (an index) one of FF's helpful actions in ``belief``?

        True if a relaxed rule of it gives a literal the relaxed plan reaches first
        (Hoffmann & Nebel 2001, section 5.1; :meth:`Relaxation.relaxed_plan`).
        """
        if belief not in self.first:
            self(belief)
        return bool(self.gives.get(action, 0) & self.first[belief])
