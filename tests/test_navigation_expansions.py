"""Which cells each planner touched (issue 17, item 5): the traces agree with the
planners' own counts and paths, and show why repairs differ -- a blocked doorway makes
D* Lite re-expand about as much as A* from scratch, the door graph only its gates."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.home import Home
from carebook.skills.navigation import DStarLite
from carebook.skills.navigation.costmap import disc_points
from carebook.skills.navigation.door_planner import DoorAwarePlanner
from carebook.skills.navigation.expansions import astar_expansions, traced
from carebook.skills.navigation.home_geometry import doors_crossed
from carebook.skills.navigation.navigate import Navigator


@pytest.fixture(scope="module")
def doorway():
    home = Home("default", seed=3, start="19:00")
    navigator = Navigator(home)
    costmap, graph = navigator.costmap, navigator.graph
    start, goal = costmap.cell_id(home.robot.base_pose()), costmap.cell_id((1.5, 1.2))
    dstar = DStarLite(graph, start, goal)
    aware = DoorAwarePlanner(graph, navigator.doors, start, goal)
    before = [astar_expansions(graph, start, goal), traced(dstar), traced(aware)]
    first = before[1].path
    free_before = all(graph.is_free(int(c)) for found in before for c in found.cells)
    door = home.layout.doors[doors_crossed(home.layout, costmap.cell_centre(first.cells))[0]]
    robot = first.cells[20]
    dstar.move_to(robot)
    aware.move_to(robot)
    cells, costs = costmap.mark(disc_points(door.at, 0.25))
    dstar.update_costs(cells, costs)
    aware.update_costs(cells, costs)
    after = [astar_expansions(graph, robot, goal), traced(dstar), traced(aware)]
    yield free_before, before, after, dstar
    home.close()


def test_the_traces_match_the_counts_and_hold_only_free_cells(doorway) -> None:
    free_before, before, after, _ = doorway
    for found in [*before, *after]:
        assert found.path is not None and found.cells.size > 0
        assert np.array_equal(found.cells, np.unique(found.cells))
    assert free_before  # no search expands a wall or a lethal cell
    a_star, dstar = before[0], before[1]
    assert a_star.cells.size == a_star.count == a_star.path.expanded  # each expanded once
    assert dstar.cells.size <= dstar.count  # a D* Lite vertex can be expanded twice
    assert set(a_star.path.cells) <= set(a_star.cells)  # the path runs over expanded cells


def test_a_blocked_doorway_d_star_lite_floods_and_the_door_graph_does_not(doorway) -> None:
    _, _, after, _ = doorway
    a_star, dstar, aware = after
    assert aware.planner == "door-aware (door graph)"
    assert a_star.path.cost == dstar.path.cost == aware.path.cost  # all exact
    assert dstar.cells.size > 0.5 * a_star.cells.size  # the raise wave
    assert aware.cells.size * 10 < a_star.cells.size


def test_tracing_is_switched_off_after_the_plan(doorway) -> None:
    _, _, _, dstar = doorway
    assert dstar.trace is None
