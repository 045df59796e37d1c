"""The DWA's clearance check (issue 18 item 1, issue 17's step cost): the culled
braking-arc gaps of :mod:`carebook.skills.navigation.braking_gap` agree with measuring
every point at every pose, and with a finely sampled arc."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.skills.navigation import dwa
from carebook.skills.navigation.braking_gap import POSES, arc_pose_grid, braking_gaps
from carebook.skills.navigation.clearance import arc_poses, polygon_distance

POLYGON = dwa.robot_polygon(dwa.rectangle(0.6, 0.5), np.array([[0.55, 0.1], [0.6, 0.0]]))


def _brute(polygon, points, v, w, stopping, poses):
    """Every point at every one of ``poses`` sampled times of every arc."""
    out = np.full(v.shape, np.inf)
    for s in range(v.size):
        times = stopping[s] * np.arange(1, poses + 1) / poses
        for x, y, theta in arc_poses(v[s:s + 1], w[s:s + 1], times)[0]:
            local = dwa.to_robot_frame(np.array([x, y, theta]), points)
            out[s] = min(out[s], float(polygon_distance(local, polygon).min()))
    return out


@pytest.mark.parametrize("seed", range(6))
def test_culled_gaps_equal_measuring_everything(seed: int) -> None:
    rng = np.random.default_rng(seed)
    points = rng.uniform(-1.5, 1.5, (12, 2))
    points = points[polygon_distance(points, POLYGON) > 0.0]
    v = rng.uniform(-0.1, 0.6, 40)
    w = rng.uniform(-1.0, 1.0, 40)
    w[:5] = 0.0  # straight lines too
    stopping = rng.uniform(0.2, 0.7, 40)
    exact = _brute(POLYGON, points, v, w, stopping, POSES)
    threshold = float(np.median(exact))  # half the samples come closer than this
    fast = braking_gaps(POLYGON, points, v, w, stopping, threshold)
    below = exact < threshold
    assert below.any() and (~below).any()  # the cases exercise both answers
    np.testing.assert_allclose(fast[below], exact[below], atol=1e-12)
    assert np.all(fast[~below] >= threshold)  # the same decision everywhere
    assert np.all(fast >= exact - 1e-12)  # never a gap smaller than the true one


def test_the_sampled_arc_is_close_to_a_fine_one() -> None:
    rng = np.random.default_rng(7)
    points = rng.uniform(-1.0, 1.0, (200, 2))
    points = points[polygon_distance(points, POLYGON) > 0.0]
    v, w = rng.uniform(0.0, 0.6, 30), rng.uniform(-1.0, 1.0, 30)
    stopping = np.full(30, 0.6)
    coarse = braking_gaps(POLYGON, points, v, w, stopping, 0.3)
    fine = _brute(POLYGON, points, v, w, stopping, 60)
    near = fine < 0.3
    # between two of the poses the outline moves at most (|v| + |ω|·0.65 m)·0.12 s
    bound = (np.abs(v) + np.abs(w) * 0.65) * 0.6 / POSES
    assert np.all(coarse[near] - fine[near] <= bound[near] + 1e-9)


def test_arc_pose_grid_matches_the_exact_arcs() -> None:
    v, w = np.array([0.3, 0.3, -0.1]), np.array([0.0, 0.8, -0.5])
    times = np.array([[0.5], [0.5], [0.5]])
    grid = arc_pose_grid(v[:, None], w[:, None], times)[:, 0]
    for k in range(3):
        expected = dwa.integrate(np.zeros(3), (v[k], w[k]), 0.5)
        np.testing.assert_allclose(grid[k], expected, atol=1e-12)


def test_nothing_near_means_no_gap() -> None:
    far = np.array([[3.0, 0.0], [0.0, -3.0]])
    gaps = braking_gaps(POLYGON, far, np.array([0.5]), np.array([0.0]), np.array([0.6]), 0.05)
    assert np.isinf(gaps).all()
