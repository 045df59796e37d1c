"""The person's walking routes: the vectorised clearance test of :class:`RouteGraph`
answers exactly as sampling the segment point by point against each grown piece of
furniture (the slow reference kept here), and door edges are known both ways."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.home.layout import load_layout
from carebook.home.paths import RouteGraph


def clear_by_points(routes: RouteGraph, p: tuple[float, float], q: tuple[float, float]) -> bool:
    """The reference: one sample at a time, one polygon at a time."""
    n = max(2, int(np.hypot(q[0] - p[0], q[1] - p[1]) / routes.options.sample_step) + 1)
    for t in np.linspace(0.0, 1.0, n):
        if routes.blocked(p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])):
            return False
    return True


@pytest.mark.parametrize("layout", ["default", "apartment"])
def test_vectorised_clearance_equals_the_point_by_point_reference(layout: str) -> None:
    routes = RouteGraph(load_layout(layout))
    x0, y0, x1, y1 = routes.layout.bounds(margin=0.0)
    rng = np.random.default_rng(7)
    answers = []
    for _ in range(400):
        p = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
        q = (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)))
        answers.append(routes.clear(p, q))
        assert answers[-1] == clear_by_points(routes, p, q), (p, q)
    assert 0 < sum(answers) < len(answers)  # both answers occur: the check means something


def test_every_door_edge_names_its_door_both_ways() -> None:
    routes = RouteGraph(load_layout("default"))
    doors = {d for _, _, d in routes.graph.edges(data="door") if d}
    assert doors == set(routes.layout.doors)
    for a, b, door in routes.graph.edges(data="door"):
        assert routes.door_edges.get((a, b)) == routes.door_edges.get((b, a)) == door
