"""The grid graph's vectorised build equals a cell-by-cell reference edge for edge, on
random grids and on the cost maps of both homes, and stays equal after cost changes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from carebook.home import load_layout, occupancy_grid, robot_geometry
from carebook.skills.navigation.costmap import Costmap, CostmapOptions
from carebook.skills.navigation.grid_graph import GridGraph


def reference_graph(cost: np.ndarray) -> tuple[list[list[int]], list[list[float]]]:
    """The graph as the module docstring defines it, one cell and one move at a time:
    a move costs its length (1000 or 1414) times the mean traversal cost of its two
    cells, rounded to a whole unit; it is blocked if its end cell or, for a diagonal,
    either cell it brushes past is an obstacle; -1 / inf outside the grid."""
    rows, cols = cost.shape
    moves = [(-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1)]

    def at(r: int, c: int) -> float:
        return float(cost[r, c]) if 0 <= r < rows and 0 <= c < cols else math.inf

    neighbours, edges = [], []
    for r in range(rows):
        for c in range(cols):
            ids, costs = [], []
            for dr, dc in moves:
                inside = 0 <= r + dr < rows and 0 <= c + dc < cols
                ids.append((r + dr) * cols + c + dc if inside else -1)
                blocked = (math.isinf(at(r + dr, c + dc)) or math.isinf(at(r + dr, c))
                           or math.isinf(at(r, c + dc)))
                move = (1414.0 if dr and dc else 1000.0) * (at(r, c) + at(r + dr, c + dc)) / 2
                # (round() halves to even, as numpy's rint; a move out of an obstacle is inf)
                costs.append(math.inf if blocked or math.isinf(move) else float(round(move)))
            neighbours.append(ids)
            edges.append(costs)
    return neighbours, edges


def random_costs(seed: int, shape: tuple[int, int]) -> np.ndarray:
    rng = np.random.default_rng(seed)
    cost = rng.choice([1.0, 1.0, 1.0, 2.5, 7.0, 250.0], size=shape)
    cost[rng.random(shape) < 0.2] = np.inf
    return cost


@pytest.mark.parametrize(("seed", "shape"), [(0, (1, 1)), (1, (1, 9)), (2, (9, 1)),
                                             (3, (13, 17)), (4, (40, 31))])
def test_vectorised_graph_equals_the_cell_by_cell_reference(seed: int,
                                                            shape: tuple[int, int]) -> None:
    cost = random_costs(seed, shape)
    graph = GridGraph(cost)
    neighbours, edges = reference_graph(cost)
    assert graph.neighbours == neighbours
    assert graph.edge_cost == edges
    assert np.array_equal(graph.edge_rows(np.arange(graph.size)), np.array(edges))


@pytest.mark.parametrize("layout", ["default", "apartment"])
def test_home_graphs_equal_the_reference_edge_for_edge(layout: str) -> None:
    options = CostmapOptions()
    grid = occupancy_grid(load_layout(layout), options.resolution)
    costmap = Costmap(grid.grid, grid.origin, options,
                      robot_radius=robot_geometry().footprint_radius)
    graph = GridGraph(costmap.cost, costmap.resolution)
    neighbours, edges = reference_graph(costmap.cost)
    assert graph.neighbours == neighbours
    assert graph.edge_cost == edges
    finite = np.isfinite(np.array(edges))
    assert 0 < finite.mean() < 1  # walls and free floor both present


def test_graph_after_cost_changes_equals_the_reference_of_the_new_grid() -> None:
    cost = random_costs(5, (25, 22))
    graph = GridGraph(cost)
    rng = np.random.default_rng(5)
    for _ in range(20):
        cells = rng.choice(cost.size, size=int(rng.integers(1, 12)), replace=False)
        costs = rng.choice([1.0, 3.0, np.inf], size=cells.size)
        graph.set_costs(cells, costs)
        cost.reshape(-1)[cells] = costs
    neighbours, edges = reference_graph(cost)
    assert graph.neighbours == neighbours
    assert graph.edge_cost == edges
