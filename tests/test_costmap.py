"""The cost map's sensed layer (seed 001 §4.1.1): a laser scan marks what it hits, inflated
by the robot's lethal radius, clears what its rays pass through, and never takes the
home's own walls for new obstacles."""

from __future__ import annotations

import numpy as np

from carebook.skills.navigation.costmap import Costmap, CostmapOptions

RES = 0.05  # [m]
SIZE = 60  # cells: a 3 m × 3 m room
SENSOR = np.array([1.5, 1.5])


def room(options: CostmapOptions | None = None) -> Costmap:
    """A square room whose walls are the outermost ring of cells, robot radius 10 cm."""
    static = np.zeros((SIZE, SIZE), dtype=bool)
    static[[0, -1], :] = static[:, [0, -1]] = True
    return Costmap(static, (0.0, 0.0), options or CostmapOptions(resolution=RES),
                   robot_radius=0.10)


def cell(costmap: Costmap, xy) -> tuple[int, int]:
    row, col = costmap.world_to_cell(np.asarray(xy, dtype=float))
    return int(row), int(col)


def expected_cost(costmap: Costmap, static_cost: np.ndarray, obstacles) -> np.ndarray:
    """Static costs, and lethal wherever a cell centre is nearer a sensed cell's centre
    than the robot radius plus the safety margin (brute force over every cell)."""
    rows, cols = np.indices(costmap.shape)
    cost = static_cost.copy()
    for xy in obstacles:
        row, col = cell(costmap, xy)
        near = np.hypot(rows - row, cols - col) * RES < costmap.lethal_radius
        cost[near] = np.inf
    return cost


def assert_changes_reported(costmap: Costmap, before: np.ndarray, changed) -> None:
    """The returned cells are exactly those whose cost changed, with their new costs —
    what D* Lite is told to repair."""
    cells, costs = changed
    moved = np.flatnonzero(costmap.cost.ravel() != before.ravel())
    assert sorted(np.asarray(cells).tolist()) == moved.tolist()
    assert np.array_equal(np.asarray(costs), costmap.cost.ravel()[np.asarray(cells)])


def test_a_scan_marks_its_end_points_inflated_by_the_lethal_radius():
    costmap = room()
    static_cost = costmap.cost.copy()
    hits = np.array([[2.2, 1.5], [1.5, 0.8], [1.02, 2.03]])  # well away from the walls
    changed = costmap.update_from_scan(SENSOR, hits)
    marked = np.argwhere(costmap.sensed)
    assert sorted(map(tuple, marked.tolist())) == sorted(cell(costmap, h) for h in hits)
    assert np.array_equal(costmap.cost, expected_cost(costmap, static_cost, hits))
    assert_changes_reported(costmap, static_cost, changed)
    assert len(changed[0]) > 3 * len(hits)  # the inflation, not just the hit cells
    for hit in hits:
        assert not costmap.is_free(hit)
        assert costmap.is_free(hit + (hit - SENSOR) / np.linalg.norm(hit - SENSOR) * -0.25)


def test_a_scan_clears_what_its_rays_pass_through_and_keeps_the_rest():
    costmap = room()
    static_cost = costmap.cost.copy()
    person, chair = np.array([1.9, 1.5]), np.array([1.5, 2.3])
    costmap.mark(np.array([person, chair]))
    before = costmap.cost.copy()
    assert not costmap.is_free(person)
    # the person has walked on: the ray through where they stood now ends at the far wall
    # side of the room; no ray goes towards the chair
    hits = np.array([[2.4, 1.5], [2.4, 1.2]])
    changed = costmap.update_from_scan(SENSOR, hits)
    assert not costmap.sensed[cell(costmap, person)]
    assert costmap.sensed[cell(costmap, chair)]
    assert np.array_equal(costmap.cost, expected_cost(costmap, static_cost, [chair, *hits]))
    assert costmap.is_free(person)
    assert_changes_reported(costmap, before, changed)


def test_rays_beyond_the_laser_range_clear_but_do_not_mark():
    costmap = room(CostmapOptions(resolution=RES, max_range=0.6))
    static_cost = costmap.cost.copy()
    costmap.mark(np.array([[1.9, 1.5]]))
    changed = costmap.update_from_scan(SENSOR, np.array([[2.4, 1.5]]))  # 0.9 m: no return
    assert not costmap.sensed.any()
    assert np.array_equal(costmap.cost, static_cost)
    assert len(changed[0]) > 0


def test_a_scan_never_marks_the_static_walls_again():
    costmap = room()
    static_cost = costmap.cost.copy()
    along = np.linspace(0.3, 2.7, 9)
    # the laser sees the walls' faces (x = 0.05 m and 2.95 m, the same in y), a little in
    # front of or inside them as range noise puts it
    walls = np.r_[
        np.c_[np.full(9, 0.05), along], np.c_[np.full(9, 2.95), along],
        np.c_[along, np.full(9, 0.07)], np.c_[along, np.full(9, 2.93)],
        np.c_[np.full(9, 0.04), along], np.c_[along, np.full(9, 2.97)],
    ]
    box = np.array([0.35, 1.5])  # a box 30 cm from the wall is new, though
    changed = costmap.update_from_scan(SENSOR, np.vstack([walls, box]))
    assert np.argwhere(costmap.sensed).tolist() == [list(cell(costmap, box))]
    assert np.array_equal(costmap.cost, expected_cost(costmap, static_cost, [box]))
    assert_changes_reported(costmap, static_cost, changed)
