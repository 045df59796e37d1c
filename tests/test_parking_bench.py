"""``carebook bench parking`` reports the surface distances and the person fallbacks."""

from __future__ import annotations

import json

import pytest

from carebook.cli import main


def test_bench_parking_reports_objects_in_range_and_fallback_shares(
        capsys: pytest.CaptureFixture) -> None:
    assert main(["bench", "parking", "--json", "--seed", "2", "--poses", "25"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert set(figures["surfaces"]) == {"default/kitchen_table", "default/high_shelf",
                                        "apartment/dining_table", "apartment/wall_shelf"}
    assert all(s["farthest_m"] <= 1.5 for s in figures["surfaces"].values())
    for shares in figures["person"].values():
        assert set(shares) == {"ring", "wider_ring", "side", "ask_to_turn", "none"}
        assert sum(shares.values()) == pytest.approx(1.0)
    assert figures["meets_targets"] is (all(s["none"] == 0 for s in figures["person"].values()))


def test_bench_parking_prints_a_table(capsys: pytest.CaptureFixture) -> None:
    assert main(["bench", "parking", "--poses", "5"]) == 0
    out = capsys.readouterr().out
    assert "default/kitchen_table" in out and "ask_to_turn" in out
