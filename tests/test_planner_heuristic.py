"""The relaxation heuristic and successor index: same answers as the plain algorithms,
without paying for every ground action (issue 14 item 2)."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, given, settings
from test_planner_properties import parsed, problems

from carebook.planner import PlannerOptions, ground, plan, validate
from carebook.planner.belief import BeliefSpace
from carebook.planner.classics import CLASSICS
from carebook.planner.families import FAMILIES
from carebook.planner.heuristic import RelaxedPlanHeuristic
from carebook.planner.masks import bits


def plain_cost(rules, literals, blocked, goal, additive=True):
    """h_add / h_max by Bellman-Ford over the unmerged rules: the textbook fixpoint."""
    best = dict.fromkeys(literals, 0)
    changed = True
    while changed:
        changed = False
        for cost, pre, effects in rules:
            if all(p in best for p in pre):
                paid = (sum if additive else lambda xs: max(xs, default=0))(
                    [best[p] for p in set(pre)])
                for effect in effects:
                    if effect not in blocked and cost + paid < best.get(effect, math.inf):
                        best[effect] = cost + paid
                        changed = True
    return best.get(goal, math.inf)


def plain_value(part, every, some, keep, knowledge, changeable, additive):
    """The start and blocked literals as the heuristic's docstring defines them."""
    deleted, added = changeable
    literals, blocked = [], set()
    for atom in bits(part.atoms):
        bit = 1 << atom
        if not keep & bit:
            if not knowledge:
                literals += [2 * atom, 2 * atom + 1]
            continue
        if every & bit and not deleted & bit:
            blocked.add(2 * atom + 1)
        elif not some & bit and not added & bit:
            blocked.add(2 * atom)
        if knowledge:
            literals += [2 * atom] if every & bit else [2 * atom + 1] if not some & bit else []
        else:
            literals += ([2 * atom] if some & bit else []) + (
                [2 * atom + 1] if not every & bit else [])
    return plain_cost(part.rules, literals, blocked, part.goal_literal, additive)


def reachable_beliefs(space, limit=60):
    seen, stack = [space.initial], [space.initial]
    while stack and len(seen) < limit:
        for _, children in space.successors(stack.pop()):
            for child in children:
                if child not in seen:
                    seen.append(child)
                    stack.append(child)
    return seen


def check_against_plain(space):
    heuristic = RelaxedPlanHeuristic(space)
    for belief in reachable_beliefs(space):
        every, some = space.masks(belief)
        keep = space.keep(belief)
        for part in heuristic.parts:
            for knowledge in (True, False):
                for additive in (True, False):
                    assert part.value(every, some, keep, knowledge, space.changeable,
                                      additive) == plain_value(
                        part, every, some, keep, knowledge, space.changeable, additive)


def check_successors_against_every_action(task):
    """The indexed successors equal those found by trying every relevant action."""
    indexed, plain = BeliefSpace(task), BeliefSpace(task)
    plain._triggered = lambda reached: (list(plain.relevance(reached)[1]), {}, 0)
    for belief in reachable_beliefs(indexed):
        assert indexed.successors(belief) == plain.successors(belief)


def test_family_values_match_the_textbook_fixpoint():
    for family, size in (("find-person-complete", 5), ("find-person", 6),
                         ("medications", 3), ("escalation", 4)):
        task = ground(*FAMILIES[family].instance(size))
        check_against_plain(BeliefSpace(task))
        check_successors_against_every_action(task)


@settings(max_examples=80, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.too_slow])
@given(problems(sensing_effects=True))
def test_random_problem_values_match_the_textbook_fixpoint(texts):
    task = ground(*parsed(texts))
    check_against_plain(BeliefSpace(task))
    check_successors_against_every_action(task)


def test_successors_try_only_actions_whose_trigger_fluent_is_known():
    space = BeliefSpace(ground(*FAMILIES["find-person-complete"].instance(30)))
    always, by_atom, _ = space._triggered(0)
    assert not always  # every action needs the robot in some room
    assert max(len(indices) for indices in by_atom.values()) <= 30 + 1  # moves + look
    every, _ = space.masks(space.initial)
    tried = sum(len(by_atom.get(atom, ())) for atom in bits(every))
    assert tried <= 32 < len(space.task.actions) // 20  # not the 870 ground moves


def test_complete_graph_find_person_plans_validate_and_expand_a_few_beliefs_per_room():
    for rooms in (3, 8, 40):
        domain, problem = FAMILIES["find-person-complete"].instance(rooms)
        graph = plan(domain, problem, PlannerOptions(time_limit=math.inf))
        assert graph.solved and validate(graph, domain, problem)
        assert graph.height() == 2 * rooms - 1  # look, move, look, ..., remind
        # the sensing split is weighed like h: not every move of the plateau first
        assert graph.stats["expanded"] <= 3 * rooms


FORK = ("""(define (domain fork) (:requirements :strips)
  (:predicates (p) (q) (g1) (g2))
  (:action make_p :effect (p))
  (:action make_q :effect (q))
  (:action use_p_once :precondition (p) :effect (g1))
  (:action use_p_twice :precondition (p) :effect (g2)))""",
        """(define (problem fork_1) (:domain fork) (:init) (:goal (and (g1) (g2))))""")


def test_the_relaxed_plan_names_the_helpful_action_and_keeps_h_add():
    space = BeliefSpace(ground(*parsed(FORK)))
    heuristic = RelaxedPlanHeuristic(space)
    every, some = space.masks(space.initial)
    keep = space.keep(space.initial)
    (part,) = heuristic.parts
    assert part.value(every, some, keep, True, space.changeable) == 4  # h_add: p twice
    assert heuristic(space.initial) == 4
    names = {a.name: i for i, a in enumerate(space.task.actions)}
    assert heuristic.helpful(space.initial, names["make_p"])
    assert not heuristic.helpful(space.initial, names["make_q"])  # applicable, useless


def test_a_goal_fact_lost_for_good_in_one_world_is_a_dead_end():
    domain, problem = CLASSICS["medpks"].instance(3)
    space = BeliefSpace(ground(domain, problem))
    heuristic = RelaxedPlanHeuristic(space)
    names = {a.name: i for i, a in enumerate(space.task.actions)}
    (child,), = [c for i, c in space.successors(space.initial)
                 if i == names["medicate illness_1"]]
    _, some = space.masks(child)
    assert some >> space.task.atom_index["dead"] & 1  # the worlds it was not illness 1
    assert heuristic(child) == math.inf and heuristic.lower_bound(child) == math.inf
    assert heuristic(space.initial) < math.inf


def test_grid_is_solved_expanding_about_one_belief_per_plan_node():
    domain, problem = CLASSICS["grid"].instance(5)
    graph = plan(domain, problem, PlannerOptions(time_limit=math.inf))
    assert graph.solved and validate(graph, domain, problem)
    # every successor (not the helpful actions first): 5,615 beliefs for 352 plan nodes
    assert graph.stats["expanded"] <= 2 * len(graph.nodes)


def test_children_of_a_belief_only_possibility_guides_are_evaluated_when_taken():
    domain, problem = CLASSICS["medpks"].instance(20)
    graph = plan(domain, problem, PlannerOptions(time_limit=math.inf))
    assert graph.solved and validate(graph, domain, problem)
    assert graph.height() == 21  # stain test, then inspect and medicate one by one
    # the knowledge relaxation cannot tell which illness a stain shows, so possibility's
    # estimate guides: evaluating every child when it is made took 496 evaluations
    assert graph.stats["heuristic_calls"] <= 350
