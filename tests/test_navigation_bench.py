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
    blob = replanning["blob"]
    assert blob["dstar_lite_expanded"] < blob["astar_expanded"]
    for layout in ("default", "apartment"):
        success = figures["success"][layout]
        assert success["pairs"] == 2
        assert sum(success["outcomes"].values()) == 2
