"""``carebook bench home`` runs and reports every figure (speed targets are not asserted);
its ``--json`` output is JSON and nothing else (pybullet's import banner is swallowed)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from carebook.bench import home as bench_home
from carebook.cli import main
from carebook.home import HomeOptions
from carebook.home.bullet import quiet_fds

CLI = "import sys; from carebook.cli import main; sys.exit(main(sys.argv[1:]))"


class TickingClock:
    """A stand-in for ``time`` whose ``perf_counter`` moves on ``tick`` seconds per call:
    every timed stretch of the benchmark then lasts exactly one tick, so each figure has
    a known value in its own unit."""

    def __init__(self, tick: float) -> None:
        self.tick, self.calls = tick, 0

    def perf_counter(self) -> float:
        self.calls += 1
        return self.calls * self.tick

    process_time = perf_counter  # CPU time ticks the same way


@pytest.mark.parametrize(("tick", "meets"), [(0.25, False), (0.001, True)])
def test_bench_home_reports_its_figures(capsys: pytest.CaptureFixture,
                                        monkeypatch: pytest.MonkeyPatch,
                                        tick: float, meets: bool) -> None:
    clock = TickingClock(tick)
    monkeypatch.setattr(bench_home, "time", clock)
    assert main(["bench", "home", "--json", "--seed", "1", "--steps", "50"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert clock.calls > 0
    assert figures["seed"] == 1
    assert figures["build_s"] == {"default": pytest.approx(tick), "apartment": pytest.approx(tick)}
    assert figures["steps_per_s"] == pytest.approx(50 / tick)  # 50 steps in one tick
    assert figures["sim_seconds_per_s"] == pytest.approx(50 * HomeOptions().dt / tick)
    assert figures["raw_steps_per_s"] == pytest.approx(50 / tick)  # the bare physics steps
    assert figures["step_ratio"] == pytest.approx(1.0)
    assert figures["camera_frame_ms"] == pytest.approx(1000 * tick)  # milliseconds
    assert figures["laser_scan_ms"] == pytest.approx(1000 * tick)
    assert figures["evening_4h_s"] == pytest.approx(tick)  # seconds, the whole evening
    assert figures["person_walks"] >= 1
    assert figures["evening_events"] > 0  # four hours of a late-stage evening
    # the documented targets: every build within 1 s and at least 1,000 steps a second
    assert figures["meets_targets"] is meets
    assert figures["meets_targets"] is (max(figures["build_s"].values()) <= 1.0
                                        and figures["steps_per_s"] >= 1000
                                        and figures["step_ratio"] <= 1.5)


def test_bench_home_misses_its_target_when_a_home_step_costs_too_much(
        capsys: pytest.CaptureFixture, monkeypatch: pytest.MonkeyPatch) -> None:
    """Fast enough in steps/s but 2x a bare physics step: the ratio target is not met."""
    clock = TickingClock(0.001)
    monkeypatch.setattr(bench_home, "time", clock)
    monkeypatch.setattr(bench_home, "_raw_physics", lambda home, steps: 0.0005)
    assert main(["bench", "home", "--json", "--steps", "50"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert figures["step_ratio"] == pytest.approx(2.0)
    assert figures["steps_per_s"] >= 1000 and figures["meets_targets"] is False


def test_bench_home_json_is_all_that_is_printed() -> None:
    env = {**os.environ, "CAREBOOK_TEST": "1"}
    proc = subprocess.run([sys.executable, "-c", CLI, "bench", "home", "--json", "--steps", "20"],
                          capture_output=True, text=True, env=env, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr
    figures = json.loads(proc.stdout)  # the whole of stdout, not a prefix of it
    assert figures["seed"] == 0 and figures["steps_per_s"] > 0
    assert figures["sim_seconds_per_s"] == pytest.approx(figures["steps_per_s"]
                                                         * HomeOptions().dt)
    assert figures["raw_steps_per_s"] > 0
    assert figures["step_ratio"] == pytest.approx(figures["raw_steps_per_s"]
                                                  / figures["steps_per_s"])
    assert figures["meets_targets"] is (max(figures["build_s"].values()) <= 1.0
                                        and figures["steps_per_s"] >= 1000
                                        and figures["step_ratio"] <= 1.5)
    assert "pybullet build time" not in proc.stdout + proc.stderr


def test_quiet_fds_silences_file_descriptors(capfd: pytest.CaptureFixture) -> None:
    print("before", flush=True)
    with quiet_fds():
        os.write(1, b"from C, on stdout\n")
        os.write(2, b"from C, on stderr\n")
    os.write(1, b"after\n")
    out, err = capfd.readouterr()
    assert out == "before\nafter\n" and err == ""
