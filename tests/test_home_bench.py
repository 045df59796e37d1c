"""``carebook bench home`` runs and reports every figure (speed targets are not asserted);
its ``--json`` output is JSON and nothing else (pybullet's import banner is swallowed)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from carebook.cli import main
from carebook.home.bullet import quiet_fds

CLI = "import sys; from carebook.cli import main; sys.exit(main(sys.argv[1:]))"


def test_bench_home_reports_its_figures(capsys: pytest.CaptureFixture) -> None:
    assert main(["bench", "home", "--json", "--seed", "1", "--steps", "50"]) == 0
    figures = json.loads(capsys.readouterr().out)
    assert set(figures["build_s"]) == {"default", "apartment"}
    for key in ("steps_per_s", "camera_frame_ms", "laser_scan_ms", "evening_4h_s"):
        assert figures[key] > 0
    assert isinstance(figures["meets_targets"], bool)


def test_bench_home_json_is_all_that_is_printed() -> None:
    env = {**os.environ, "CAREBOOK_TEST": "1"}
    proc = subprocess.run([sys.executable, "-c", CLI, "bench", "home", "--json", "--steps", "20"],
                          capture_output=True, text=True, env=env, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr
    figures = json.loads(proc.stdout)  # the whole of stdout, not a prefix of it
    assert figures["seed"] == 0 and "steps_per_s" in figures
    assert "pybullet build time" not in proc.stdout + proc.stderr


def test_quiet_fds_silences_file_descriptors(capfd: pytest.CaptureFixture) -> None:
    print("before", flush=True)
    with quiet_fds():
        os.write(1, b"from C, on stdout\n")
        os.write(2, b"from C, on stderr\n")
    os.write(1, b"after\n")
    out, err = capfd.readouterr()
    assert out == "before\nafter\n" and err == ""
