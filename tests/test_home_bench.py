"""``carebook bench home`` runs and reports every figure (speed targets are not asserted)."""

from __future__ import annotations

import json

import pytest

from carebook.cli import main


def test_bench_home_reports_its_figures(capsys: pytest.CaptureFixture) -> None:
    assert main(["bench", "home", "--json", "--seed", "1", "--steps", "50"]) == 0
    figures = json.loads(capsys.readouterr().out.split("pybullet build time")[0])
    assert set(figures["build_s"]) == {"default", "apartment"}
    for key in ("steps_per_s", "camera_frame_ms", "laser_scan_ms", "evening_4h_s"):
        assert figures[key] > 0
    assert isinstance(figures["meets_targets"], bool)
