"""The classic contingent benchmarks: every generator's instances plan and validate."""

from __future__ import annotations

import re

import pytest

from carebook.planner import PlannerOptions, ground, plan, validate
from carebook.planner.classics import CLASSICS
from carebook.planner.classics.grids import ladder
from carebook.planner.reference import reference_plan
from carebook.planner.worlds import count_initial_worlds

#: the smallest sizes of each family, planned and validated world by world on every run
SMALL = {"btcs": [1, 2, 6], "ebtcs": [1, 2, 6], "medpks": [1, 2, 6], "doors": [2, 3, 5],
         "localize": [2, 3, 4], "colorballs": [1, 2], "wumpus": [2, 3, 5],
         "grid": [2, 3, 4], "unix": [1, 2, 3]}
#: instances small enough for the exhaustive reference planner (a brute-force AND-OR search)
TINY = [("btcs", 2), ("btcs", 3), ("ebtcs", 3), ("medpks", 3), ("doors", 3),
        ("localize", 2), ("localize", 3), ("wumpus", 3), ("grid", 2), ("unix", 1),
        ("unix", 2)]


def test_every_family_has_small_sizes_under_test():
    assert set(SMALL) == set(CLASSICS)


@pytest.mark.parametrize(("family", "size"),
                         [(f, n) for f, sizes in SMALL.items() for n in sizes])
def test_small_instances_plan_and_validate_in_every_world(family, size):
    domain, problem = CLASSICS[family].instance(size)
    graph = plan(domain, problem, PlannerOptions(time_limit=30))
    assert graph.solved, graph.reason
    verdict = validate(graph, domain, problem, method="worlds")
    assert verdict, verdict.problems
    if CLASSICS[family].tree_leaves is not None:
        assert graph.tree_leaves() == CLASSICS[family].tree_leaves(size)


@pytest.mark.parametrize(("family", "size"), TINY)
def test_tiny_instances_agree_with_the_brute_force_search(family, size):
    """Solvable by the exhaustive AND-OR search exactly when carebook solves it, and
    carebook's plan is never shorter than the least height the brute force proves."""
    domain, problem = CLASSICS[family].instance(size)
    fast = plan(domain, problem)
    exhaustive = reference_plan(domain, problem, PlannerOptions(time_limit=30))
    assert exhaustive.status == fast.status == "solved"
    assert validate(exhaustive, domain, problem, method="worlds")
    assert fast.height() >= exhaustive.height()


@pytest.mark.parametrize(("family", "size", "worlds"), [
    ("btcs", 7, 7), ("medpks", 5, 5),
    ("doors", 5, 5 ** 2), ("doors", 6, 6 ** 2),  # one hidden door per wall column
    ("localize", 5, len(ladder(5))),
    ("colorballs", 2, 18 ** 2),  # 9 cells x 2 colours per ball
    ("wumpus", 4, 2 ** 3), ("grid", 4, 2 ** 4),  # one lock column of 4 cells
    ("unix", 3, 2 ** 4 - 2),
])
def test_the_instances_have_the_documented_initial_worlds(family, size, worlds):
    assert count_initial_worlds(ground(*CLASSICS[family].instance(size))) == worlds


def test_the_ladder_is_both_outer_columns_and_the_odd_rows():
    assert sorted(ladder(3)) == [(1, 1), (1, 2), (1, 3), (2, 1), (2, 3), (3, 1), (3, 2),
                                 (3, 3)]


@pytest.mark.parametrize("family", sorted(CLASSICS))
def test_the_texts_use_only_what_contingent_ff_reads(family):
    """Contingent-FF stops with a syntax error at requirement keys it does not know
    (``:negative-preconditions``, ``:contingent``): the generators declare none."""
    texts = CLASSICS[family].domain_text + CLASSICS[family].problem_text(2)
    assert set(re.findall(r"\(:requirements([^)]*)\)", texts)[0].split()) <= {":strips",
                                                                            ":typing"}
    assert ":contingent" not in texts and "(either" not in texts


@pytest.mark.parametrize("family", ["doors", "localize", "wumpus", "grid", "unix"])
def test_a_size_too_small_for_the_family_is_refused(family):
    with pytest.raises(ValueError, match=family):
        CLASSICS[family].problem_text(0)


def test_a_deep_plan_counts_its_leaves_without_recursion():
    """unix 6 walks 126 directories depth-first: its plan is hundreds of steps deep,
    past Python's recursion limit for a recursive leaf count."""
    domain, problem = CLASSICS["unix"].instance(6)
    graph = plan(domain, problem)
    assert graph.solved and graph.height() > 300
    assert graph.tree_leaves() == 2 ** 7 - 2  # one leaf per directory the file may be in
