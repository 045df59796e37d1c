"""Binding an action schema's parameters, pruned by the static facts of its precondition.

Enumerating the cross product of the typed object pools and folding static atoms
afterwards (what :mod:`carebook.planner.grounding` once did) costs ``|pool|^k``
bindings for ``k`` parameters: 9 million for the escalation family's
``give_next_prompt ?p ?q`` at 3000 prompts, of which 2999 survive.  Here the parameters
are bound one at a time, in declaration order, by backtracking; each static literal that
is a conjunct of the precondition is

* a *test* once all its variables are bound -- a positive static atom must be possibly
  true (known or unknown initially), a negative one must not be known true; and
* for a positive atom, an *index* that restricts the next parameter's pool to the values
  the static facts allow given the parameters already bound (the projection of the
  facts on the atom's bound positions, built once per schema and depth, for pools of
  :data:`INDEX_FROM` objects or more).

This is the usual static-precondition pruning of planner grounders (the "invariant
synthesis"-free part of Helmert 2009, "Concise finite-domain representations for PDDL
planning tasks", Section 6, and FF's inertia pruning, Hoffmann & Nebel 2001, Section 3).
A binding is dropped only when :meth:`~carebook.planner.grounding._Grounder.condition`
would fold its precondition to ``false`` anyway, and the survivors come in the same
(lexicographic, pool) order as :func:`itertools.product`, so the ground actions are
exactly those of the naive enumeration.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple

from carebook.pddl import And, Atom, Forall, Formula, Not, TypedName, When

#: fewest bindings worth pruning (below, the plain product is cheaper, and the grounder's
#: folding of static atoms drops the same bindings)
PRUNE_FROM = 64
#: smallest pool worth an index (below it, the tests alone prune: cheaper than indexing)
INDEX_FROM = 16
#: an index entry: the allowed values in pool order, and the same as a set
Entry = tuple[tuple[str, ...], frozenset[str]]
_EMPTY: Entry = ((), frozenset())


@dataclass
class StaticFacts:
    """What the initial state says about the atoms of the static predicates.

    ``possible[p]``: argument tuples of ``p`` that are known or unknown initially (a
    positive precondition atom outside them is false); ``certain``: the keys
    ``"p a b"`` known true and not unknown (a negative atom on one of them is false).
    """

    changing: frozenset[str]  # the predicates some effect may change
    possible: dict[str, set[tuple[str, ...]]] = field(default_factory=dict)
    certain: frozenset[str] = frozenset()

    @classmethod
    def of(cls, changing: set[str], known_true: set[str], uncertain: set[str]
           ) -> StaticFacts:
        possible: dict[str, set[tuple[str, ...]]] = {}
        for key in known_true | uncertain:
            predicate, *args = key.split(" ")
            if predicate not in changing:
                possible.setdefault(predicate, set()).add(tuple(args))
        certain = frozenset(k for k in known_true - uncertain
                            if k.split(" ", 1)[0] not in changing)
        return cls(frozenset(changing), possible, certain)

    def is_static(self, predicate: str) -> bool:
        return predicate not in self.changing


class _Literal(NamedTuple):
    atom: Atom
    positive: bool
    depth: int  # the last parameter it reads (-1: none, it is ground)


def static_literals(formula: Formula | None, facts: StaticFacts) -> list[tuple[Atom, bool]]:
    """The literals on static predicates among the conjuncts of ``formula``."""
    if formula is None:
        return []
    if isinstance(formula, And):
        return [lit for part in formula.parts for lit in static_literals(part, facts)]
    if isinstance(formula, Atom) and facts.is_static(formula.predicate):
        return [(formula, True)]
    if isinstance(formula, Not) and isinstance(formula.arg, Atom) \
            and facts.is_static(formula.arg.predicate):
        return [(formula.arg, False)]
    return []


class _Schema:
    """The pruning plan of one schema: tests and indexes per parameter depth."""

    def __init__(self, params: Sequence[TypedName], literals: list[tuple[Atom, bool]],
                 objects_of: dict[str, list[str]], facts: StaticFacts) -> None:
        self.names = [p.name for p in params]
        self.pools = [objects_of.get(p.type, []) for p in params]
        self.facts = facts
        depth_of = {name: i for i, name in enumerate(self.names)}
        self.depth_of = depth_of
        self.tests: list[list[_Literal]] = [[] for _ in range(len(params) + 1)]
        self.restrict: list[list[tuple[Atom, tuple[int, ...], dict]]] = [
            [] for _ in params]
        for atom, positive in literals:
            depth = max((depth_of[a] for a in atom.args if a in depth_of), default=-1)
            self.tests[depth + 1].append(_Literal(atom, positive, depth))
            if positive:
                for d in sorted({depth_of[a] for a in atom.args if a in depth_of}):
                    if len(self.pools[d]) >= INDEX_FROM:
                        self.restrict[d].append(self._index(atom, d))

    def _index(self, atom: Atom, depth: int) -> tuple[Atom, tuple[int, ...], dict]:
        """Map the values of the atom's bound positions to the allowed values of ``depth``."""
        name = self.names[depth]
        keyed = tuple(i for i, a in enumerate(atom.args)
                      if self.depth_of.get(a, -1) < depth)  # constants and earlier params
        targets = [i for i, a in enumerate(atom.args) if a == name]
        allowed: dict[tuple[str, ...], set[str]] = {}
        for args in self.facts.possible.get(atom.predicate, ()):
            if len(args) != len(atom.args) or len({args[i] for i in targets}) != 1:
                continue
            allowed.setdefault(tuple(args[i] for i in keyed), set()).add(args[targets[0]])
        position = {v: i for i, v in enumerate(self.pools[depth])}
        index = {key: (tuple(sorted((v for v in values if v in position),
                                    key=position.__getitem__)), frozenset(values))
                 for key, values in allowed.items()}
        return atom, keyed, index

    def passes(self, literal: _Literal, binding: dict[str, str]) -> bool:
        args = tuple(binding.get(a, a) for a in literal.atom.args)
        if literal.positive:
            return args in self.facts.possible.get(literal.atom.predicate, ())
        return " ".join((literal.atom.predicate, *args)) not in self.facts.certain

    def candidates(self, depth: int, binding: dict[str, str]) -> Sequence[str]:
        if not self.restrict[depth]:
            return self.pools[depth]
        entries = [index.get(tuple(binding.get(a, a) for a in (atom.args[i] for i in keyed)),
                           _EMPTY) for atom, keyed, index in self.restrict[depth]]
        ordered, _ = min(entries, key=lambda e: len(e[0]))
        others = [values for _, values in entries]
        return [v for v in ordered if all(v in values for values in others)]


def pruned_bindings(params: Sequence[TypedName], precondition: Formula | None,
                    objects_of: dict[str, list[str]], facts: StaticFacts,
                    tick: Callable[[], None]) -> Iterator[dict[str, str]]:
    """The bindings of ``params`` that the static precondition conjuncts allow.

    Parameters
    ----------
    params, precondition
        The schema's parameters and precondition.
    objects_of
        ``{type: objects}`` (:meth:`carebook.pddl.Domain.objects_by_type`).
    facts
        The static facts of the initial state.
    tick
        Called once per partial binding tried (the grounder's clock).

    Yields
    ------
    dict
        ``{parameter: object}``, in :func:`itertools.product` order.
    """
    names = [p.name for p in params]
    pools = [objects_of.get(p.type, []) for p in params]
    literals = static_literals(precondition, facts)
    if not literals or math.prod(len(pool) for pool in pools) < PRUNE_FROM:
        for combo in itertools.product(*pools):  # nothing (worth) pruning: the product
            tick()
            yield dict(zip(names, combo, strict=True))
        return
    schema = _Schema(params, literals, objects_of, facts)
    binding: dict[str, str] = {}
    if not all(schema.passes(lit, binding) for lit in schema.tests[0]):
        return

    def extend(depth: int) -> Iterator[dict[str, str]]:
        if depth == len(names):
            yield dict(binding)
            return
        name, tests = names[depth], schema.tests[depth + 1]
        for value in schema.candidates(depth, binding):
            tick()
            binding[name] = value
            if all(schema.passes(lit, binding) for lit in tests):
                yield from extend(depth + 1)
        binding.pop(name, None)

    yield from extend(0)


def effect_atoms(formula: Formula | None) -> Iterator[Atom]:
    """Atoms an effect may change (not those only read in ``when`` conditions).

    A predicate none of whose atoms any effect may change is *static*.
    """
    if formula is None:
        return
    if isinstance(formula, Atom):
        yield formula
    elif isinstance(formula, Not):
        yield from effect_atoms(formula.arg)
    elif isinstance(formula, Forall):
        yield from effect_atoms(formula.body)
    elif isinstance(formula, When):
        yield from effect_atoms(formula.effect)
    elif isinstance(formula, And):
        for part in formula.parts:
            yield from effect_atoms(part)
