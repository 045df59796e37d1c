"""``carebook bench navigation`` reports every figure (speed targets are not asserted):
the repaired and the fresh paths cost the same, and D* Lite's repair after a small blob
does less search than A* from scratch."""

from __future__ import annotations

import json

import pytest

from carebook.cli import main


def test_bench_navigation_reports_its_figures(capsys: pytest.CaptureFixture) -> None:
    args = ["bench", "navigation", "--json", "--seed", "3", "--insertions", "3", "--pairs", "2"]
    assert main(args) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["first_plan_total_s"] > 0 and figures["dwa_step_ms"] > 0
    replanning = figures["replanning"]
    assert set(replanning) == {"blob", "blob_anywhere", "door"}
    for kind in replanning.values():
        assert kind["costs_equal"] is True
        assert kind["insertions"] == 3
        assert kind["dstar_lite_ms"] > 0 and kind["astar_ms"] > 0
        assert kind["ratio"] == pytest.approx(kind["astar_ms"] / kind["dstar_lite_ms"])
        for planner in ("dstar_lite_expanded", "astar_expanded"):
            assert kind[planner] == int(kind[planner]) and kind[planner] >= 1  # cells
    assert figures["first_plan_total_s"] == pytest.approx(figures["graph_build_s"]
                                                          + figures["first_plan_s"])
    rows, cols = figures["grid"]
    assert rows > 50 and cols > 50  # the default home at 5 cm
    # a blob only raises costs, so A* from the route's start goes at least as far as the
    # route; each step on it costs at most 1414 units × the dearest free cell (2) and A*
    # expands every cell of its path
    cells_at_least = figures["route_m"] / 0.05 * 1000 / (1414 * 2)
    assert cells_at_least > 20
    for kind in ("blob", "blob_anywhere"):
        assert replanning[kind]["astar_expanded"] >= cells_at_least
    blob = replanning["blob"]
    assert blob["dstar_lite_expanded"] < blob["astar_expanded"]
    for layout in ("default", "apartment"):
        success = figures["success"][layout]
        assert success["pairs"] == 2
        assert sum(success["outcomes"].values()) == 2
        assert success["succeeded"] == success["outcomes"].get("succeeded", 0) / 2
