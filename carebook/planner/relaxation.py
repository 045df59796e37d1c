"""The delete relaxation over literals, as merged rules and bit masks (the engine).

``h_add`` and ``h_max`` (Bonet & Geffner 2001) and the relaxed plan read back from
``h_add``'s best supporters (Hoffmann & Nebel 2001; Keyder & Geffner 2008), whose first
steps are FF's helpful actions, over fixed rules ``(cost, needed literals, given
literals)`` to one goal literal.  What the literals mean -- knowledge or possibility
over a belief -- is :mod:`carebook.planner.heuristic`'s business.
"""

from __future__ import annotations

import heapq
import math

INFINITY = math.inf

Rule = tuple[int, tuple[int, ...], tuple[int, ...]]  # (cost, needed literals, given literals)


class Relaxation:
    """``h_add`` / ``h_max`` (Bonet & Geffner 2001) over fixed rules, to one goal literal.

    Made so a call does not pay for every ground action (issue 14):

    * rules with the same cost and the same needed literals are merged into one whose
      effects are the union (exact for both ``h_add`` and ``h_max``: such rules always
      fire together at the same cost) -- the N-1 moves out of a room of a complete graph
      are one rule;
    * literals are bits of one integer and a rule's effects one mask, and the cost
      buckets are masks (a Dial-style bucket queue over the integer costs, with lazy
      deletion: a literal is settled by the first bucket that holds it), so firing a rule
      is two integer operations whatever its number of effects.

    A call therefore costs the literals it settles and the rules they complete, not the
    ground actions.
    """

    def __init__(self, rules: list[Rule], goal_literal: int, atoms: int,
                 actions: list[int | None] | None = None) -> None:
        self.rules = rules
        self.goal_literal = goal_literal
        self.atoms = atoms  # the fluents whose literals this relaxation reads
        # bit layout: fluent i's literal "i true" is bit i, "i false" bit i + shift
        self.shift = shift = goal_literal // 2

        def place(literal: int) -> int:
            return literal if literal == goal_literal else literal // 2 + shift * (literal % 2)

        merged: dict[tuple[int, tuple[int, ...]], int] = {}
        origins: dict[tuple[int, tuple[int, ...]], list[tuple[int, int | None]]] = {}
        for number, (cost, pre, effects) in enumerate(rules):
            key = (cost, tuple(sorted({place(literal) for literal in pre})))
            own = 0
            for effect in effects:
                own |= 1 << place(effect)
            merged[key] = merged.get(key, 0) | own
            origins.setdefault(key, []).append((own, actions[number] if actions else None))
        self.steps = [cost for cost, _ in merged]
        self.effects = list(merged.values())
        self.needs = [len(pre) for _, pre in merged]
        self.pres = [pre for _, pre in merged]
        #: per merged rule, the action each of its effects comes from (None: a oneof's)
        self.origins = list(origins.values())
        # rules needing one literal fire as soon as it settles: one mask per (literal, cost)
        unary: dict[int, dict[int, int]] = {}
        self.by_literal: dict[int, list[int]] = {}  # the rules needing two or more
        #: the merged rules behind each unary mask, for the relaxed plan's extraction
        self.unary_rules: dict[tuple[int, int], list[int]] = {}
        for number, (cost, pre) in enumerate(merged):
            if len(pre) == 1:
                masks = unary.setdefault(pre[0], {})
                masks[cost] = masks.get(cost, 0) | self.effects[number]
                self.unary_rules.setdefault((pre[0], cost), []).append(number)
                continue
            for literal in pre:
                self.by_literal.setdefault(literal, []).append(number)
        self.unary = {literal: tuple(masks.items()) for literal, masks in unary.items()}
        # the same two indices as lists over the bit layout (a list index is cheaper
        # than a dictionary look-up in the inner loop)
        width = 2 * shift + 1
        self.unary_at: list[tuple[tuple[int, int], ...]] = [()] * width
        for literal, pairs in self.unary.items():
            self.unary_at[literal] = pairs
        self.multi_at: list[tuple[int, ...]] = [()] * width
        for literal, numbers in self.by_literal.items():
            self.multi_at[literal] = tuple(numbers)
        self.free_rules = [n for n, need in enumerate(self.needs) if need == 0]
        self.least_step = min(self.steps, default=0)  # 0 with a oneof's free rules
        self.needed = sum(1 << literal for literal in {*self.by_literal, *self.unary})
        self.cache: dict[tuple[int, int, int, bool, bool], float] = {}
        self.plans: dict[tuple[int, int, int], tuple[float, int]] = {}
        #: per action, the literals (bit layout) its rules give, with what a oneof's
        #: free rules derive from them (so sensing p or its oneof partner are alike)
        self.gives: dict[int, int] = {}
        for own_rules in self.origins:
            for own, action in own_rules:
                if action is not None:
                    self.gives[action] = self.gives.get(action, 0) | own
        derived = [(1 << pre[0], self.effects[n]) for n, (cost, pre) in enumerate(merged)
                   if cost == 0 and len(pre) == 1]
        for action, given in self.gives.items():
            grown = None
            while grown != given:
                grown = given
                for literal, effect in derived:
                    if given & literal:
                        given |= effect
            self.gives[action] = given

    def value(self, every: int, some: int, keep: int, knowledge: bool,
              changeable: tuple[int, int], additive: bool = True) -> float:
        """The cost of the goal literal in a belief (``every``/``some``/``keep`` masks).

        ``knowledge``: start from what holds in every world (else from what holds in
        some); ``changeable`` = (fluents some action deletes, fluents some action adds);
        ``additive``: ``h_add`` (else ``h_max``, Bonet & Geffner 2001: a rule costs its
        dearest precondition, so the value never exceeds a real plan's length).
        """
        mask = self.atoms
        key = (every & mask, some & mask, keep & mask, knowledge, additive)
        cached = self.cache.get(key)
        if cached is not None:
            return cached
        start, blocked = self._start(every, some, keep, knowledge, changeable)
        value = self.cache[key] = self._cost(start, blocked, additive)
        return value

    def _start(self, every: int, some: int, keep: int, knowledge: bool,
               changeable: tuple[int, int]) -> tuple[int, int]:
        """The literals a belief starts from and those it can never reach (bit layout)."""
        mask = self.atoms
        deleted, added = changeable
        tracked = keep & mask
        if knowledge:  # K p where p holds in every world, K not p where in none
            positive, negative = every & tracked, ~some & tracked
        else:  # p where it holds in some world; both literals of an untracked fluent
            loose = mask & ~keep
            positive, negative = some & tracked | loose, ~every & tracked | loose
        shift = self.shift
        # no world can ever reach it: false now and nothing makes it true
        blocked = tracked & ~some & ~added | (tracked & every & ~deleted) << shift
        return positive | negative << shift, blocked

    def relaxed_plan(self, every: int, some: int, keep: int,
                     changeable: tuple[int, int]) -> tuple[float, int]:
        """``(h_add, first literals)`` over knowledge literals.

        The relaxed plan is read back from ``h_add``'s best supporters (Hoffmann & Nebel
        2001; Keyder & Geffner 2008): from the goal literal, each literal not held at the
        start takes the rule that first reached it at its cost, and that rule's needed
        literals in turn.  Its first literals are those one action away from the start
        (FF's goals at layer 1): an action that gives one is one of FF's *helpful
        actions*.  ``(inf, 0)`` when the goal literal cannot be reached.

        The estimate stays ``h_add``: the relaxed plan's size (``h_FF``), which pays a
        step that several goals need once, expanded fewer beliefs on grid 7 (2,243
        against 2,880) but made colorballs' plans less shared (13,853 nodes against
        8,296 for 4 balls); the helpful actions are what pays on both.
        """
        mask = self.atoms
        key = (every & mask, some & mask, keep & mask)
        cached = self.plans.get(key)
        if cached is not None:
            return cached
        start, blocked = self._start(every, some, keep, True, changeable)
        sources: dict[int, list[tuple[int, int | tuple[int, int]]]] = {}
        levels: list[tuple[int, int]] = []
        cost = self._cost(start, blocked, True, sources, levels)
        result = (cost, 0 if cost == INFINITY else self._first(start, sources, levels))
        self.plans[key] = result
        return result

    def _first(self, start: int, sources: dict, levels: list[tuple[int, int]]) -> int:
        """The relaxed plan's first literals (see :meth:`relaxed_plan`), as a mask."""
        first = 0
        todo = [2 * self.shift]
        seen = start
        while todo:
            literal = todo.pop()
            bit = 1 << literal
            if seen & bit:
                continue
            seen |= bit
            cost = next(level for level, settled in levels if settled & bit)
            ref = next(ref for gained, ref in sources[cost] if gained & bit)
            if isinstance(ref, tuple):  # a unary mask: the merged rule giving the literal
                number = next(n for n in self.unary_rules[ref] if self.effects[n] & bit)
            else:
                number = ref
            if cost <= 1:  # one action from the start (oneof rules are free)
                first |= bit
            todo.extend(self.pres[number])
        return first

    def _cost(self, start: int, blocked: int, additive: bool = True,
              sources: dict | None = None, levels: list | None = None) -> float:
        """The goal's cost from the literals of ``start`` (masks of the bit layout).

        With ``sources`` and ``levels``: record, per cost, which rule put which literals
        in that bucket, and the literals settled at each cost (for :meth:`_first`).
        """
        steps, effects = self.steps, self.effects
        unary_at, multi_at = self.unary_at, self.multi_at
        waiting = list(self.needs)
        paid = [0] * len(steps)
        allowed = ~blocked
        buckets: dict[int, int] = {0: start}
        for number in self.free_rules:
            cost = steps[number]
            buckets[cost] = buckets.get(cost, 0) | effects[number] & allowed
            if sources is not None:
                sources.setdefault(cost, []).append((effects[number] & allowed, number))
        keys = list(buckets)
        heapq.heapify(keys)
        done = 0
        goal = 1 << 2 * self.shift
        needed = self.needed
        while keys:
            cost = heapq.heappop(keys)
            while True:  # zero-cost rules may add to the bucket being settled
                fresh = buckets.pop(cost, 0) & ~done
                if not fresh:
                    break
                if levels is not None:
                    levels.append((cost, fresh))
                if fresh & goal:
                    return cost
                done |= fresh
                open_ = allowed & ~done  # what may still be gained
                # nothing settled from now on can reach the goal for less than this
                soonest = cost + self.least_step
                left = fresh & needed
                while left:  # each settled literal, lowest first
                    low = left & -left
                    left ^= low
                    literal = low.bit_length() - 1
                    fired: list[tuple[int, int, object]] = []
                    for step, mask in unary_at[literal]:
                        gained = mask & open_
                        if gained:
                            fired.append((cost + step, gained, (literal, step)))
                    for number in multi_at[literal]:
                        if additive:
                            paid[number] += cost
                        elif cost > paid[number]:
                            paid[number] = cost
                        waiting[number] -= 1
                        if waiting[number] == 0:
                            gained = effects[number] & open_
                            if gained:
                                fired.append((paid[number] + steps[number], gained, number))
                    for total, gained, ref in fired:
                        if sources is not None:
                            sources.setdefault(total, []).append((gained, ref))
                        if gained & goal and total <= soonest:
                            if levels is not None:
                                levels.append((total, goal))
                            return total
                        if total not in buckets:
                            buckets[total] = gained
                            if total != cost:
                                heapq.heappush(keys, total)
                        else:
                            buckets[total] |= gained
        return INFINITY
