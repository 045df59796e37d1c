"""``carebook bench planner``: a failing whole-process child is one clean error."""

from __future__ import annotations

import subprocess

import pytest

from carebook.bench import planner as bench
from carebook.cli import main
from carebook.errors import CarebookError


def failing_child(stderr: str, code: int = 1):
    calls = []

    def run(argv, **kwargs):
        calls.append((argv, kwargs))
        return subprocess.CompletedProcess(argv, code, stdout=None, stderr=stderr)

    return run, calls


def test_a_failing_child_is_a_carebook_error_with_its_last_stderr_line(monkeypatch):
    run, calls = failing_child("Traceback (most recent call last):\n  File ...\n"
                               "MemoryError: out of memory\n\n", code=137)
    monkeypatch.setattr(bench.subprocess, "run", run)
    with pytest.raises(CarebookError) as error:
        bench.process_seconds("escalation", 3, 5.0)
    assert str(error.value) == (
        "bench planner: the whole-process run of escalation 3 failed (exit status 137): "
        "MemoryError: out of memory (--no-process skips it)")
    (argv, kwargs), = calls
    assert "solve('escalation', 3, 5.0)" in argv[-1]
    assert kwargs["stderr"] is subprocess.PIPE and "check" not in kwargs


def test_a_silent_failing_child_still_says_it_failed(monkeypatch):
    monkeypatch.setattr(bench.subprocess, "run", failing_child("")[0])
    with pytest.raises(CarebookError, match=r"exit status 1\): no message"):
        bench.process_seconds("medications", 2, 5.0)


def test_bench_cli_reports_the_failure_without_a_traceback(monkeypatch, capsys):
    monkeypatch.setattr(bench.subprocess, "run", failing_child("ValueError: boom\n")[0])
    code = main(["bench", "planner", "--family", "escalation", "--sizes", "2"])
    out, err = capsys.readouterr()
    assert code == 2 and "Traceback" not in err
    assert "the whole-process run of escalation 2 failed (exit status 1): ValueError: boom" in err
    assert "escalation" not in out  # no row printed for it


def test_a_real_failing_child_is_reported_with_its_error():
    with pytest.raises(CarebookError, match=r"exit status 1\): KeyError: 'no-such-family'"):
        bench.process_seconds("no-such-family", 2, 5.0)


def test_a_working_child_is_timed(monkeypatch):
    run = lambda argv, **kwargs: subprocess.CompletedProcess(argv, 0, None, "")  # noqa: E731
    monkeypatch.setattr(bench.subprocess, "run", run)
    assert 0 <= bench.process_seconds("escalation", 2, 5.0) < 5
