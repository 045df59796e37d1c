"""What can still matter in a grounded task: uncertainty, couplings and relevance.

The analyses :class:`~carebook.planner.belief.BeliefSpace` builds its factored beliefs on
(seed 000, "A Knowledge-engineering-enhanced AI planner": Contingent-FF's semantics,
Hoffmann & Brafman 2005):

* *uncertain* fluents -- the unknowns of ``:init`` and every fluent a conditional effect
  on an uncertain fluent may change;
* the *wide* coupling of uncertain fluents (``oneof``/``or`` clauses and conditional
  effects that read one), which says which observations can tell something about a
  fluent;
* *relevance* (Bonet & Geffner's relevance analysis, as used by Contingent-FF's and
  K-planner's reductions): a fluent is tracked only if the goal, the precondition or an
  effect condition of an action that can change a tracked fluent, or an observation
  coupled with a tracked fluent reads it; recomputed once goal facts are reached for
  good (they hold in every world and no action can undo them).
"""

from __future__ import annotations

from collections.abc import Callable

from carebook.planner.grounding import GroundTask
from carebook.planner.masks import Components, atom_mask, atom_mask_all, bits, literal_masks


class Relevance:
    """The uncertainty and relevance analyses of one grounded task (module docstring).

    ``tick`` is called once per action visited, so a deadline can stop each fixpoint.
    """

    def __init__(self, task: GroundTask, tick: Callable[[], None]) -> None:
        self.task = task
        self._tick = tick
        actions = task.actions
        self.goal_mask = atom_mask(task.goal)
        self.goal_literals = literal_masks(task.goal)
        self.unknown_mask = sum(1 << a for a in task.unknown)
        uncertain = self.unknown_mask
        changed = True
        while changed:  # fluents that a condition on an uncertain fluent may change
            changed = False
            for action in actions:
                tick()
                for effect in action.effects:
                    touched = effect.add | effect.delete
                    if atom_mask(effect.condition) & uncertain and touched & ~uncertain:
                        uncertain |= touched
                        changed = True
        self.uncertain = uncertain
        #: per ``:init`` clause, the uncertain fluents it couples
        self.clauses = [atom_mask_all(parts) & uncertain for _, parts in task.constraints]
        wide = Components()  # every coupling: used for relevance of observations
        for mask in self.clauses:
            wide.union(mask)
        for action in actions:
            tick()
            for effect in action.effects:
                reads = atom_mask(effect.condition) & uncertain
                if reads:
                    wide.union(reads | effect.add | effect.delete)
        roots = wide.members(uncertain)
        self._wide = {atom: roots[wide.find(atom)] for atom in bits(uncertain)}
        deleted = added = 0
        for action in actions:
            for effect in action.effects:
                deleted |= effect.delete
                added |= effect.add
        self.changeable = (deleted, added)  # fluents some action deletes, adds
        self._relevance: dict[int, tuple[int, tuple[int, ...]]] = {}

    def relevance(self, reached: int) -> tuple[int, tuple[int, ...]]:
        """``(tracked fluents, relevant action indices)`` once ``reached`` goals hold for good.

        A fixpoint: start from the goal fluents not yet reached for good; an action is
        relevant if an effect may change a tracked fluent or if it observes a fluent
        coupled with one; its precondition, its observation and the conditions of
        those effects are then tracked too.
        """
        cached = self._relevance.get(reached)
        if cached is not None:
            return cached
        tracked = self.goal_mask & ~reached
        relevant: dict[int, None] = {}
        changed = True
        while changed:
            changed = False
            for index, action in enumerate(self.task.actions):
                self._tick()
                grown = tracked
                hit = False
                for effect in action.effects:
                    if (effect.add | effect.delete) & tracked:
                        hit = True
                        grown |= atom_mask(effect.condition)
                if action.observe is not None and self._wide.get(
                        action.observe, 1 << action.observe) & tracked:
                    hit = True
                if hit:
                    relevant[index] = None
                    grown |= atom_mask(action.precondition)
                    if action.observe is not None:
                        grown |= 1 << action.observe
                if grown != tracked:
                    tracked = grown
                    changed = True
        result = (tracked | self.goal_mask, tuple(sorted(relevant)))
        self._relevance[reached] = result
        return result

    def reached_for_good(self, and_mask: int, or_mask: int) -> int:
        """Goal literals that hold in every world and that no action can undo."""
        if self.goal_literals is None:
            return 0
        positive, negative = self.goal_literals
        deleted, added = self.changeable
        return (and_mask & positive & ~deleted) | (~or_mask & negative & ~added)
