"""D* Lite against A* on the same grid (seed 001 §4.1.1; Koenig & Likhachev 2002)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from carebook.home import load_layout, occupancy_grid, robot_geometry
from carebook.skills.navigation.astar import astar
from carebook.skills.navigation.costmap import Costmap, CostmapOptions, disc_points
from carebook.skills.navigation.dstar_lite import DStarLite
from carebook.skills.navigation.grid_graph import INF, GridGraph


def random_grid(seed: int, size: int, density: float) -> np.ndarray:
    """Random traversal costs in [1, 3) with a fraction of obstacles."""
    rng = np.random.default_rng(seed)
    cost = rng.uniform(1.0, 3.0, (size, size))
    cost[rng.random((size, size)) < density] = INF
    return cost


def free_cells(graph: GridGraph, rng: np.random.Generator, count: int) -> list[int]:
    free = [c for c in range(graph.size) if graph.is_free(c)]
    return [int(c) for c in rng.choice(free, count)]


def assert_valid_path(graph: GridGraph, cells: list[int], start: int, goal: int) -> None:
    assert cells[0] == start
    assert cells[-1] == goal
    assert all(graph.is_free(c) for c in cells)
    assert np.isfinite(graph.path_cost(cells))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), size=st.integers(2, 24), density=st.floats(0.0, 0.4))
def test_dstar_lite_cost_equals_astar_on_random_grids(seed: int, size: int, density: float):
    graph = GridGraph(random_grid(seed, size, density))
    rng = np.random.default_rng(seed + 1)
    if not any(graph.is_free(c) for c in range(graph.size)):
        return
    start, goal = free_cells(graph, rng, 2)
    reference = astar(graph, start, goal)
    path = DStarLite(graph, start, goal).plan()
    if reference is None:
        assert path is None
        return
    assert path is not None
    assert path.cost == reference.cost
    assert_valid_path(graph, path.cells, start, goal)
    assert graph.path_cost(path.cells) == path.cost


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10_000), rounds=st.integers(1, 5))
def test_repair_after_random_changes_equals_a_fresh_astar(seed: int, rounds: int):
    size = 20
    graph = GridGraph(random_grid(seed, size, 0.15))
    rng = np.random.default_rng(seed)
    start, goal = free_cells(graph, rng, 2)
    planner = DStarLite(graph, start, goal)
    path = planner.plan()
    for _ in range(rounds):
        # the robot moves a few cells along its path, then senses changes anywhere
        if path is not None and len(path.cells) > 3:
            planner.move_to(path.cells[int(rng.integers(1, len(path.cells) - 1))])
        cells = rng.choice(graph.size, int(rng.integers(1, 30)), replace=False)
        cells = [int(c) for c in cells if c not in (planner.s_start, goal)]
        costs = np.where(rng.random(len(cells)) < 0.5, INF, rng.uniform(1.0, 3.0, len(cells)))
        planner.update_costs(cells, costs)
        path = planner.plan()
        reference = astar(graph, planner.s_start, goal)
        if reference is None:
            assert path is None
        else:
            assert path is not None
            assert path.cost == reference.cost
            assert_valid_path(graph, path.cells, planner.s_start, goal)


def test_no_corner_cutting_between_two_obstacles():
    cost = np.ones((3, 3))
    cost[0, 1] = cost[1, 0] = INF  # a diagonal gap between (0,0) and (1,1)
    graph = GridGraph(cost)
    assert astar(graph, graph.cell_id(0, 0), graph.cell_id(1, 1)) is None
    assert DStarLite(graph, graph.cell_id(0, 0), graph.cell_id(1, 1)).plan() is None


def test_unreachable_goal_becomes_reachable_after_a_door_opens():
    cost = np.ones((5, 9))
    cost[:, 4] = INF  # a wall with no door
    graph = GridGraph(cost)
    planner = DStarLite(graph, graph.cell_id(2, 0), graph.cell_id(2, 8))
    assert planner.plan() is None
    assert planner.update_costs([graph.cell_id(2, 4)], 1.0) > 0
    path = planner.plan()
    assert path is not None
    assert graph.cell_id(2, 4) in path.cells
    assert path.cost == astar(graph, graph.cell_id(2, 0), graph.cell_id(2, 8)).cost


def test_repair_in_the_default_home_matches_astar_after_sensing_a_blob():
    layout = load_layout("default")
    options = CostmapOptions()
    grid = occupancy_grid(layout, options.resolution)
    costmap = Costmap(grid.grid, grid.origin, options,
                      robot_radius=robot_geometry().footprint_radius)
    graph = GridGraph(costmap.cost, costmap.resolution)
    start = costmap.cell_id(np.array(layout.charging_station[:2]))  # in the living room
    goal = costmap.cell_id(np.array([1.5, 1.2]))  # in the hall
    planner = DStarLite(graph, start, goal)
    first = planner.plan()
    assert first is not None
    assert first.cost == astar(graph, start, goal).cost
    blob = disc_points(costmap.cell_centre(first.cells[len(first.cells) // 3]), 0.1)
    planner.move_to(first.cells[10])
    cells, costs = costmap.mark(blob)
    assert planner.update_costs(cells, costs) > 0
    repaired = planner.plan()
    assert repaired is not None
    assert repaired.cost == astar(graph, first.cells[10], goal).cost
    assert repaired.cost >= first.cost - graph.path_cost(first.cells[:11])
    assert not set(repaired.cells) & set(np.flatnonzero(np.isinf(costmap.cost)).tolist())


@pytest.mark.parametrize(
    ("start", "goal"), [((0, 0), (39, 39)), ((0, 0), (39, 10)), ((20, 0), (20, 39)),
                        ((39, 0), (0, 39)), ((3, 30), (36, 2))],
)
def test_astar_on_an_open_floor_expands_little_more_than_its_path(start, goal):
    """The octile heuristic is what makes A* cheaper than Dijkstra: on an open floor it
    heads straight for the goal, while a blind search expands every cell closer to the
    start than the goal is — most of the room."""
    graph = GridGraph(np.ones((40, 40)))
    path = astar(graph, graph.cell_id(*start), graph.cell_id(*goal))
    assert path is not None
    octile = 1000.0 * max(abs(goal[0] - start[0]), abs(goal[1] - start[1])) + 414.0 * min(
        abs(goal[0] - start[0]), abs(goal[1] - start[1]))
    assert path.cost == octile  # the straight octile route: nothing stands in the way
    assert len(path.cells) <= path.expanded <= 2 * len(path.cells)
    assert path.expanded < graph.size // 8


def test_graph_rejects_costs_below_one():
    with pytest.raises(ValueError, match=">= 1"):
        GridGraph(np.zeros((2, 2)))


@pytest.mark.parametrize(
    ("start", "goal"), [((0, 0), (39, 39)), ((20, 0), (20, 39)), ((3, 30), (36, 2))],
)
def test_dstar_lite_key_heuristic_bounds_the_cells_expanded_on_an_open_floor(start, goal):
    """D* Lite's key ``min(g, rhs) + h(s_start, s) + km`` focuses its backward search on
    the robot: on an open floor it expands a few cells per cell of the path.  Without
    the heuristic in the key (:meth:`DStarLite.calculate_key`, and the same formula
    inlined in the search's loop) the search becomes Dijkstra's and expands nearly the
    whole floor (~1,500 cells)."""
    graph = GridGraph(np.ones((40, 40)))
    planner = DStarLite(graph, graph.cell_id(*start), graph.cell_id(*goal))
    first = planner.plan()
    assert first is not None
    assert first.expanded <= 6 * len(first.cells) and first.expanded < graph.size // 8
    planner.move_to(first.cells[3])  # and a repair still finds A*'s cost
    post = first.cells[8]
    around = graph.neighbour_ids(np.array([post])).ravel()
    planner.update_costs([post, *around[around >= 0].tolist()], INF)
    repaired = planner.plan()
    assert repaired.cost == astar(graph, first.cells[3], graph.cell_id(*goal)).cost


def read_out(graph: GridGraph, g: list[float], start: int, goal: int) -> list[int]:
    """The path D* Lite's ``g`` values give, read afresh: from ``start`` always the first
    neighbour with the least ``c + g`` (the reference for the planner's reused steps)."""
    cells = [start]
    while cells[-1] != goal:
        values = [c + g[v] for v, c in zip(graph.neighbours[cells[-1]],
                                           graph.edge_cost[cells[-1]], strict=True)]
        cells.append(graph.neighbours[cells[-1]][values.index(min(values))])
        assert len(cells) <= graph.size
    return cells


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_long_repair_sequences_with_blobs_on_the_path_equal_astar(seed: int):
    """A raise wave leaves cells whose ``rhs`` is only a bound (lazy rhs) in the queue;
    later changes (blobs that come and go) and robot moves — onto such cells too — must
    still give A*'s cost, and the path read off with reused steps must be the one a fresh
    read-out of ``g`` gives."""
    size = 26
    graph = GridGraph(random_grid(seed, size, 0.08))
    rng = np.random.default_rng(seed)
    start, goal = free_cells(graph, rng, 2)
    planner = DStarLite(graph, start, goal)
    path = planner.plan()
    blobs: list[list[int]] = []
    for _ in range(30):
        bounds = [c for c in range(graph.size) if planner.dirty[c]]
        if bounds and rng.random() < 0.5:  # the robot is put down (or localised anew) on
            planner.move_to(bounds[int(rng.integers(len(bounds)))])  # a cell left a bound
        elif path is not None and len(path.cells) > 2:
            planner.move_to(path.cells[int(rng.integers(0, min(4, len(path.cells) - 1)))])
        if blobs and rng.random() < 0.35:  # a blob goes away again (costs get cheaper)
            cells = blobs.pop(int(rng.integers(len(blobs))))
            costs = rng.uniform(1.0, 3.0, len(cells))
        else:  # a blob appears on the path ahead (or anywhere when there is none)
            centre = (path.cells[int(rng.integers(len(path.cells)))] if path is not None
                      else int(rng.integers(graph.size)))
            around = graph.neighbour_ids(np.array([centre])).ravel()
            cells = [c for c in [centre, *around.tolist()] if c >= 0]
            blobs.append(cells)
            costs = np.full(len(cells), INF)
        keep = [i for i, c in enumerate(cells)
                if c not in (planner.s_start, goal) or costs[i] < INF]
        planner.update_costs([cells[i] for i in keep], np.asarray(costs)[keep])
        path = planner.plan()
        reference = astar(graph, planner.s_start, goal)
        if reference is None:
            assert path is None
            continue
        assert path is not None
        assert path.cost == reference.cost
        assert graph.path_cost(path.cells) == path.cost
        assert path.cells == read_out(graph, planner.g, planner.s_start, goal)
