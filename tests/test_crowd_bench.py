"""The crowd scenarios of ``carebook bench navigation`` (issue 18, items 2 and 6) and the
tracking of walking people that feeds the local planner (item 1)."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.bench.crowd import run_scenario
from carebook.home import Home
from carebook.home.passersby import add_passerby
from carebook.skills.navigation.home_geometry import home_costmap
from carebook.skills.navigation.people_tracks import PeopleTracks


def test_walking_people_are_tracked_with_their_velocity() -> None:
    with Home("corridor", script=[]) as home:
        home.robot.set_base_pose(0.7, 0.65, 0.0)
        walker = add_passerby(home, "w", [(8.5, 0.45)], 0.6, start=(2.5, 0.45))
        tracks = PeopleTracks(home_costmap(home).obstacle_points(sensed=False))
        for _ in range(20):  # 2 s of scans at 10 Hz
            home.step()
            home.step()
            movers = tracks.step(home.clock.now, home.robot.laser_scan(home.clock.now),
                                 home.robot.base_pose())
        (mover,) = movers
        assert np.hypot(*(mover[:2] - walker.position)) < 0.15
        assert mover[2:4] == pytest.approx([0.6, 0.0], abs=0.15)
        assert mover[4] >= 0.2  # at least the body's radius


def test_unknown_scenario_is_refused() -> None:
    with pytest.raises(ValueError, match="corridor"):
        run_scenario("stairs", 0)


def test_doorway_with_close_range_safety_touches_nobody() -> None:
    after = run_scenario("doorway", 1)
    assert after.succeeded
    assert after.robot_contacts == after.person_contacts == 0
    assert after.near_misses == 0  # it kept its distance: never within 5 cm of them
    before = run_scenario("doorway", 1, safety=False)  # the same seed as it stood before
    assert before.person_contacts >= 1  # the person walked through the robot



def test_runs_split_over_seed_ranges_sum_up(tmp_path, capsys) -> None:
    import json
    from dataclasses import asdict

    from carebook.bench.crowd import CrowdRun, main

    runs = [CrowdRun("doorway", 0, "succeeded", 12.0, 0, 1, 0, -0.02, 3),
            CrowdRun("doorway", 1, "blocked", 40.0, 0, 0, 2, 0.03, 9),
            CrowdRun("corridor", 0, "succeeded", 30.0, 0, 0, 0, float("inf"), 0)]
    first, second = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    first.write_text(json.dumps(asdict(runs[0])) + "\n")
    second.write_text("\n".join(json.dumps({**asdict(r), "min_gap": r.min_gap
                                            if r.min_gap != float("inf") else None})
                                for r in runs[1:]) + "\n")
    assert main(["doorway", "--summarise", str(first), str(second)]) == 0
    figures = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert figures["runs"] == 2 and figures["success_rate"] == 0.5  # the corridor's left out
    assert figures["person_contacts"] == 1 and figures["near_misses"] == 2
    assert figures["min_gap"] == -0.02 and figures["outcomes"] == {"blocked": 1, "succeeded": 1}
    with pytest.raises(SystemExit):
        main(["doorway", "--summarise", str(tmp_path / "missing.jsonl")])
    assert "cannot read runs" in capsys.readouterr().err
