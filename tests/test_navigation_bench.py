"""``carebook bench navigation`` reports every figure (speed targets are not asserted):
the three planners' paths cost the same, D* Lite's repair after a small blob does less
search than A* from scratch, and the door graph repairs a blocked door without a grid
search, in both layouts."""

from __future__ import annotations

import json

import pytest

from carebook.cli import main


def test_bench_navigation_reports_its_figures(capsys: pytest.CaptureFixture) -> None:
    args = ["bench", "navigation", "--json", "--seed", "3", "--insertions", "3", "--pairs", "2",
            "--crowd-runs", "1"]
    assert main(args) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["dwa_step_ms"] > 0
    assert set(figures["layouts"]) == {"default", "apartment"}
    for layout in figures["layouts"].values():
        assert layout["first_plan_total_s"] == pytest.approx(
            layout["graph_build_s"] + layout["door_graph_build_s"] + layout["first_plan_s"])
        assert layout["navigator_first_plan_s"] > 0  # what a user pays before moving
        rows, cols = layout["grid"]
        assert rows > 50 and cols > 50  # a home at 5 cm
        assert layout["gates"] > 0 and layout["regions"] >= 4  # the rooms and the outside
        replanning = layout["replanning"]
        assert set(replanning) == {"blob", "blob_anywhere", "door"}
        for kind in replanning.values():
            assert kind["costs_equal"] is True
            assert kind["insertions"] == 3
            assert min(kind["planner_ms"], kind["dstar_lite_ms"], kind["astar_ms"]) > 0
            assert kind["ratio"] == pytest.approx(kind["astar_ms"] / kind["planner_ms"])
            assert sum(kind["answered_by"].values()) == 3
            for planner in ("planner_expanded", "dstar_lite_expanded", "astar_expanded"):
                assert kind[planner] == int(kind[planner]) and kind[planner] >= 0  # cells
        # a blob only raises costs, so A* from the route's start goes at least as far as
        # the route; each step on it costs at most 1414 units × the dearest free cell (2)
        # and A* expands every cell of its path
        cells_at_least = layout["route_m"] / 0.05 * 1000 / (1414 * 2)
        assert cells_at_least > 20
        for kind in ("blob", "blob_anywhere"):
            assert replanning[kind]["astar_expanded"] >= cells_at_least
            assert replanning[kind]["answered_by"] == {"dstar_lite": 3}
        blob = replanning["blob"]
        assert blob["dstar_lite_expanded"] < blob["astar_expanded"]
        door = replanning["door"]
        assert door["answered_by"] == {"door_graph": 3}  # a blocked doorway: the door graph
        assert door["planner_expanded"] * 10 < door["astar_expanded"]
        assert door["planner_expanded"] < door["dstar_lite_expanded"]
    for key in ("success", "success_localisation_error"):
        for layout in ("default", "apartment"):
            success = figures[key][layout]
            assert success["pairs"] == 2
            assert sum(success["outcomes"].values()) == 2
            assert success["succeeded"] == success["outcomes"].get("succeeded", 0) / 2
    for name in ("corridor", "doorway"):
        crowd = figures["crowd"][name]
        assert crowd["runs"] == 1 and crowd["safety"] is True
        assert sum(crowd["outcomes"].values()) == 1
        assert crowd["robot_contacts"] == 0  # the target
        assert crowd["success_rate"] == crowd["outcomes"].get("succeeded", 0)
    assert "crowd_before" not in figures  # only with --before
