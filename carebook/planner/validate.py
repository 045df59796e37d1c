"""Plan validation: simulate a plan graph in every initial world.

A contingent plan is valid when, started in any world the initial belief allows, every
action it reaches is applicable in that world, every sensing node observes the fact its
action senses, and execution ends at ``goal`` with the goal true (Hoffmann & Brafman
2005).  The validator shares only grounding with the planner, not its search, so tests use
it as an independent check on every plan they produce.

Past a few thousand worlds (M medications are ``4^M``) simulating world by world is out
of reach; ``method="beliefs"`` then runs the plan on factored belief states instead
(:mod:`carebook.planner.belief`): each node is checked once per distinct belief that
reaches it, applicability and the goal in every world at once.  It is exact for plans
whose actions read only fluents the belief tracks -- all of carebook's own plans; a plan
with a step that reads an untracked fluent is reported, not guessed.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from carebook.pddl import Domain, Problem
from carebook.planner.belief import BeliefSpace
from carebook.planner.graph import GOAL, PlanGraph
from carebook.planner.grounding import (
    Condition,
    GroundTask,
    apply_effects,
    ground,
    holds,
)
from carebook.planner.masks import Components, atom_mask_all
from carebook.planner.worlds import _holds3

#: ``method="auto"`` simulates world by world up to this many initial worlds
EXPLICIT_WORLDS = 4096


@dataclass
class Validation:
    """The verdict of :func:`validate`: ``valid`` and, if not, what went wrong where.

    ``worlds`` is the number of initial worlds of the task, whichever ``method`` ran
    (:func:`count_initial_worlds`; 0 for a plan that was not run).
    """

    valid: bool
    worlds: int
    problems: list[str] = field(default_factory=list)
    method: str = "worlds"

    def __bool__(self) -> bool:
        return self.valid


def validate(graph: PlanGraph, domain: Domain, problem: Problem,
             task: GroundTask | None = None, max_problems: int = 10,
             method: str = "auto") -> Validation:
    """Check ``graph`` against ``domain``/``problem`` in every initial world.

    Parameters
    ----------
    graph
        A solved plan graph.
    domain, problem
        The task it claims to solve.
    task
        The grounded task, if already at hand.
    max_problems
        Stop collecting after this many problems.
    method
        ``"worlds"`` (one simulation per initial world), ``"beliefs"`` (factored belief
        states) or ``"auto"``: worlds up to :data:`EXPLICIT_WORLDS` initial worlds.

    Returns
    -------
    Validation
        ``valid``, the number of initial worlds covered, the problems found and the
        method used.
    """
    if method not in ("auto", "worlds", "beliefs"):
        raise ValueError(f"method must be auto, worlds or beliefs, got {method!r}")
    if not graph.solved or graph.root is None:
        return Validation(False, 0, [f"plan status is {graph.status}, not solved"])
    task = task or ground(domain, problem)
    loop = _find_loop(graph)
    if loop is not None:
        return Validation(False, 0, [f"{loop}: the plan loops without reaching the goal"])
    if method == "beliefs" or (method == "auto"
                               and count_initial_worlds(task) > EXPLICIT_WORLDS):
        return _validate_beliefs(graph, BeliefSpace(task), max_problems)
    problems: list[str] = []
    for number, world in enumerate(task.initial_worlds):
        trouble = execute(graph, task, world).problem
        if trouble:
            facts = ", ".join(task.describe_world(world)) or "nothing true"
            problems.append(f"initial world {number} ({facts}): {trouble}")
            if len(problems) >= max_problems:
                break
    return Validation(not problems, len(task.initial_worlds), problems, "worlds")


@dataclass(frozen=True)
class Step:
    """One executed plan node: its action and, for a sensing node, the value observed."""

    node: str
    action: str
    observed: bool | None = None


@dataclass
class Execution:
    """A plan run in one world: the steps taken and, if it went wrong, what happened."""

    steps: list[Step]
    problem: str | None
    world: int

    @property
    def reached_goal(self) -> bool:
        return self.problem is None


def execute(graph: PlanGraph, task: GroundTask, world: int) -> Execution:
    """Run ``graph`` from its root in one initial ``world`` (a bit mask of ``task``).

    Each node's action must be applicable in the current world; a sensing node follows
    the branch of the value its fact has in that world.  The run ends at ``goal`` (with
    ``problem=None`` if the goal then holds) or at the first thing that goes wrong.
    """
    steps: list[Step] = []
    node_id = graph.root

    def stop(problem: str | None) -> Execution:
        return Execution(steps, problem, world)

    for _ in range(len(graph.nodes) + 1):
        if node_id == GOAL:
            return stop(None if holds(task.goal, world) else
                        "reaches 'goal' but the goal is false")
        node = graph.nodes.get(str(node_id))
        if node is None:
            return stop(f"successor {node_id!r} is not a node of the plan")
        action = task.action_named(node.action)
        if action is None:
            return stop(f"{node.id}: '{node.action}' is not an action of the task")
        if not holds(action.precondition, world):
            return stop(f"{node.id}: '{node.action}' is not applicable")
        if node.is_sensing:
            if action.observe is None or task.atom_name(action.observe) != node.observe:
                return stop(f"{node.id}: '{node.action}' does not observe ({node.observe})")
            observed = bool(world >> action.observe & 1)
            steps.append(Step(node.id, node.action, observed))
            world = apply_effects(action, world)
            node_id = node.true if observed else node.false
        else:
            if action.is_sensing:
                return stop(f"{node.id}: sensing action '{node.action}' has a single successor")
            steps.append(Step(node.id, node.action))
            world = apply_effects(action, world)
            node_id = node.next
    return stop("the plan loops without reaching the goal")


def world_where(task: GroundTask, facts: Mapping[str, bool]) -> int:
    """The first initial world in which each named fact has the given truth value.

    Parameters
    ----------
    task
        The grounded task.
    facts
        Grounded fact -> value, e.g. ``{"person_is_approached": True,
        "is_on mediciness": False}``.

    Raises
    ------
    ValueError
        If a fact is not a fluent of the task, or no initial world matches.
    """
    for fact in facts:
        if fact not in task.atom_index:
            raise ValueError(f"{fact!r} is not a fact of this task; facts that can vary: "
                             f"{', '.join(sorted(task.atom_index))}")
    for world in task.initial_worlds:
        if all(bool(world >> task.atom_index[f] & 1) == v for f, v in facts.items()):
            return world
    raise ValueError(f"no initial world has {dict(facts)}")


def _find_loop(graph: PlanGraph) -> str | None:
    """The id of a node on a cycle of the plan graph, if it has one."""
    state: dict[str, int] = {}  # 1 on the current path, 2 finished
    for start in graph.nodes:
        if start in state:
            continue
        stack = [(start, iter(graph.nodes[start].successors()))]
        state[start] = 1
        while stack:
            node_id, children = stack[-1]
            for _, child in children:
                if child == GOAL or child not in graph.nodes:
                    continue
                if state.get(child) == 1:
                    return child
                if child not in state:
                    state[child] = 1
                    stack.append((child, iter(graph.nodes[child].successors())))
                    break
            else:
                state[node_id] = 2
                stack.pop()
    return None


def _validate_beliefs(graph: PlanGraph, space: BeliefSpace, max_problems: int) -> Validation:
    """Run the plan on factored beliefs: each (node, belief) pair is checked once."""
    task = space.task
    by_name = {action.name: number for number, action in enumerate(task.actions)}
    problems: list[str] = []
    if space.contradictory:
        return Validation(True, 0, [], "beliefs")
    seen: set[tuple[str, object]] = set()
    stack = [(str(graph.root), space.initial)]
    while stack and len(problems) < max_problems:
        node_id, belief = stack.pop()
        if (node_id, belief) in seen:
            continue
        seen.add((node_id, belief))
        if node_id == GOAL:
            if not space.is_goal(belief):
                problems.append("reaches 'goal' but the goal is false in some world")
            continue
        node = graph.nodes.get(node_id)
        if node is None:
            problems.append(f"successor {node_id!r} is not a node of the plan")
            continue
        number = by_name.get(node.action)
        if number is None:
            problems.append(f"{node.id}: '{node.action}' is not an action of the task")
            continue
        action = space.compiled[number]
        keep = space.keep(belief)
        untracked_mask = space.reads(action, belief) & ~keep
        if untracked_mask:
            untracked = ", ".join(task.atoms[i] for i in range(len(task.atoms))
                                  if untracked_mask >> i & 1)
            problems.append(f"{node.id}: '{node.action}' reads fluents the belief simulation "
                            f"does not track ({untracked}); use method='worlds'")
            continue
        if not space.holds(action.action.precondition, belief):
            problems.append(f"{node.id}: '{node.action}' is not applicable in every world")
            continue
        if node.is_sensing:
            if action.action.observe is None or task.atom_name(
                    action.action.observe) != node.observe:
                problems.append(f"{node.id}: '{node.action}' does not observe ({node.observe})")
                continue
            yes, no = space.split(action, belief, keep)
            stack.extend((str(child), side) for child, side in
                         ((node.false, no), (node.true, yes)) if side is not None)
        elif action.action.is_sensing:
            problems.append(f"{node.id}: sensing action '{node.action}' has a single successor")
        else:
            stack.append((str(node.next), space.apply(action, belief, keep)))
    return Validation(not problems, count_initial_worlds(task), problems, "beliefs")


def count_initial_worlds(task: GroundTask) -> int:
    """How many initial worlds ``task`` has, without enumerating them.

    The same number as ``len(task.initial_worlds)``: the unknowns fall into groups
    coupled by ``oneof``/``or`` clauses; the count is the product of the groups' counts,
    an unknown read by no clause doubling it.  A group that is one clause over distinct
    plain atoms is counted in closed form, any other by a search over its unknowns that
    counts ``2^k`` at once for the k unknowns no open clause reads any more (a satisfied
    ``or`` is closed) and sets the rest of a ``oneof`` false once one part holds.
    """
    unknown = sum(1 << a for a in task.unknown)
    groups = Components()
    clauses: list[tuple[str, list[Condition], int]] = []
    grouped = 0
    for kind, parts in task.constraints:
        reads = atom_mask_all(parts) & unknown
        if not reads and not _possible(kind, parts, task.base, ~0):
            return 0
        if reads:
            groups.union(reads)
            clauses.append((kind, parts, reads))
            grouped |= reads
    members = groups.members(grouped)
    by_group: dict[int, list[tuple[str, list[Condition], int]]] = {}
    for clause in clauses:
        lowest = (clause[2] & -clause[2]).bit_length() - 1
        by_group.setdefault(groups.find(lowest), []).append(clause)
    count = 1 << (unknown & ~grouped).bit_count()
    for root, mine in by_group.items():
        count *= _count_group(task.base, members[root], unknown, mine)
        if not count:
            return 0
    return count


def _count_group(base: int, mask: int, unknown: int,
                 clauses: list[tuple[str, list[Condition], int]]) -> int:
    """The assignments of the unknowns ``mask`` that satisfy ``clauses``."""
    plain = [_plain_mask(parts) for _, parts, _ in clauses]
    if len(clauses) == 1 and plain[0] is not None and clauses[0][2] == mask:
        known_true = (plain[0] & ~mask & base).bit_count()
        free = mask.bit_count()
        if clauses[0][0] == "oneof":
            return free if known_true == 0 else int(known_true == 1)
        return (1 << free) - (known_true == 0)
    total = 0
    stack = [(base & ~mask, ~unknown, mask)]  # (world, assigned fluents, unknowns left)
    while stack:
        world, assigned, left = stack.pop()
        forced = 0  # a plain oneof that holds makes its other fluents false
        for (kind, _, _), atoms in zip(clauses, plain, strict=True):
            if kind == "oneof" and atoms is not None and atoms & left and (
                    world & assigned & atoms):
                forced |= atoms & left
        if forced:  # their bits are clear in ``world`` already
            assigned, left = assigned | forced, left & ~forced
            if not all(_possible(kind, parts, world, assigned, atoms)
                       for (kind, parts, reads), atoms in zip(clauses, plain, strict=True)
                       if reads & forced):
                continue
        live = 0  # the fluents of clauses an assignment of ``left`` may still break
        for (kind, parts, reads), atoms in zip(clauses, plain, strict=True):
            if reads & left and not (kind == "or" and _satisfied(parts, atoms, world,
                                                                  assigned)):
                live |= reads
        if not live & left:
            total += 1 << left.bit_count()
            continue
        bit = (live & left) & -(live & left)
        now = assigned | bit
        for candidate in (world & ~bit, world | bit):
            if all(_possible(kind, parts, candidate, now, atoms)
                   for (kind, parts, reads), atoms in zip(clauses, plain, strict=True)
                   if reads & bit):
                stack.append((candidate, now, left & ~bit))
    return total


def _plain_mask(parts: list[Condition]) -> int | None:
    """The mask of the parts if every part is a distinct plain atom, else None."""
    atoms = [p[1] for p in parts if p[0] == "atom"]
    if len(atoms) != len(parts) or len(set(atoms)) != len(atoms):
        return None
    return sum(1 << a for a in atoms)


def _satisfied(parts: list[Condition], atoms: int | None, world: int, assigned: int
               ) -> bool:
    """Whether some part of a clause already holds, whatever the unassigned fluents."""
    if atoms is not None:
        return bool(world & assigned & atoms)
    return any(_holds3(part, world, assigned) for part in parts)


def _possible(kind: str, parts: list[Condition], world: int, assigned: int,
              atoms: int | None = None) -> bool:
    """Whether a clause can still hold once the unassigned fluents are chosen."""
    if atoms is not None:  # distinct plain atoms: bit counts
        true, open_ = (world & assigned & atoms).bit_count(), atoms & ~assigned
    else:
        values = [_holds3(part, world, assigned) for part in parts]
        true, open_ = values.count(True), None in values
    if kind == "oneof":
        return true <= 1 and (true == 1 or bool(open_))
    return true >= 1 or bool(open_)
