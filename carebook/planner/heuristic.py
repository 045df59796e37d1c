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

The knowledge relaxation cannot reason by cases, so it may call a solvable belief
hopeless.  It is therefore only a guide; dead ends are decided by the same relaxation run
over *possibility* literals (``p`` may be true in some world), which over-approximates
every world's future and so never declares a solvable belief dead.
"""

from __future__ import annotations

import heapq
import math

from carebook.planner.belief import Belief, BeliefSpace, bits
from carebook.planner.grounding import Condition

INFINITY = math.inf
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
    """``h_add`` over knowledge literals, with a possibility-level dead-end test."""

    def __init__(self, space: BeliefSpace) -> None:
        self.space = space
        task = space.task
        self.goal_literal = 2 * len(task.atoms)
        rules: list[tuple[int, tuple[int, ...], tuple[int, ...]]] = []

        def add_rules(cost: int, condition: Condition, extra: tuple[int, ...],
                      effects: tuple[int, ...]) -> None:
            terms = _dnf(condition)
            if terms is None:
                terms = [()]  # too large to relax exactly: optimistic
            for term in terms:
                rules.append((cost, tuple(dict.fromkeys(term + extra)), effects))

        for index in space.relevance(0)[1]:
            action = task.actions[index]
            pre = _dnf(action.precondition)
            pre_terms = pre if pre is not None else [()]
            for pre_term in pre_terms:
                if action.observe is not None:
                    rules.append((1, pre_term, (2 * action.observe, 2 * action.observe + 1)))
                for effect in action.effects:
                    literals = tuple([2 * a for a in bits(effect.add & space.relevant)]
                                     + [2 * a + 1 for a in bits(effect.delete & space.relevant)])
                    if literals:
                        add_rules(1, effect.condition, pre_term, literals)
        for kind, parts in task.constraints:
            if kind == "oneof" and len(parts) == 2 and all(p[0] == "atom" for p in parts):
                p, q = parts[0][1], parts[1][1]
                rules += [(0, (2 * p + 1,), (2 * q,)), (0, (2 * q + 1,), (2 * p,)),
                          (0, (2 * p,), (2 * q + 1,)), (0, (2 * q,), (2 * p + 1,))]
        goal = _dnf(task.goal)
        for term in goal if goal is not None else [()]:
            rules.append((0, term, (self.goal_literal,)))
        self.rules = rules
        self.needs = [len(set(pre)) for _, pre, _ in rules]
        self.by_literal: list[list[int]] = [[] for _ in range(self.goal_literal + 1)]
        for number, (_, pre, _) in enumerate(rules):
            for literal in set(pre):
                self.by_literal[literal].append(number)
        self.free_rules = [n for n, need in enumerate(self.needs) if need == 0]
        self.atoms = bits(space.relevant)
        added = deleted = 0
        for action in task.actions:
            for effect in action.effects:
                added |= effect.add
                deleted |= effect.delete
        self.added, self.deleted = added, deleted
        self.cache: dict[Belief, float] = {}

    def _cost(self, literals: list[int], blocked: frozenset[int] | set[int]) -> float:
        """``h_add``: the summed cost of reaching the goal literal from ``literals``."""
        rules, by_literal = self.rules, self.by_literal
        waiting = list(self.needs)
        paid = [0] * len(rules)
        best: dict[int, float] = dict.fromkeys(literals, 0)
        queue = [(0, literal) for literal in literals]
        for number in self.free_rules:
            cost, _, effects = rules[number]
            for effect in effects:
                if cost < best.get(effect, INFINITY) and effect not in blocked:
                    best[effect] = cost
                    queue.append((cost, effect))
        heapq.heapify(queue)
        done = set()
        goal = self.goal_literal
        while queue:
            cost, literal = heapq.heappop(queue)
            if literal in done:
                continue
            if literal == goal:
                return cost
            done.add(literal)
            for number in by_literal[literal]:
                paid[number] += cost
                waiting[number] -= 1
                if waiting[number] == 0:
                    step, _, effects = rules[number]
                    total = paid[number] + step
                    for effect in effects:
                        if total < best.get(effect, INFINITY) and effect not in blocked:
                            best[effect] = total
                            heapq.heappush(queue, (total, effect))
        return INFINITY

    def __call__(self, belief: Belief) -> float:
        """An estimate of the actions still needed; ``inf`` only for a proven dead end."""
        cached = self.cache.get(belief)
        if cached is not None:
            return cached
        every, some = self.space.masks(belief)
        keep = self.space.keep(belief)
        knowledge = []
        possible = []
        blocked = set()  # literals no world can ever reach: false now, nothing adds it
        for atom in self.atoms:
            bit = 1 << atom
            if not keep & bit:
                possible += (2 * atom, 2 * atom + 1)
                continue
            if every & bit:
                knowledge.append(2 * atom)
                if not self.deleted & bit:
                    blocked.add(2 * atom + 1)
            elif not some & bit:
                knowledge.append(2 * atom + 1)
                if not self.added & bit:
                    blocked.add(2 * atom)
            if some & bit:
                possible.append(2 * atom)
            if not every & bit:
                possible.append(2 * atom + 1)
        value = self._cost(knowledge, blocked)
        if value == INFINITY:
            value = self._cost(possible, blocked)
        self.cache[belief] = value
        return value

