"""A bad option value is refused by the parser — exit 2, the option named, no traceback —
before any work is done or any file written (``carebook.commands.arguments``)."""

from __future__ import annotations

import pytest

from carebook.cli import main

BAD = [
    (["demo", "--seed", "-1"], "--seed"),
    (["home", "--seed", "-3"], "--seed"),
    (["home", "--run", "inf"], "--run"),
    (["home", "--run", "-5"], "--run"),
    (["home", "--html", ""], "--html"),
    (["home", "--map-xml", "."], "--map-xml"),
    (["plan", "d.pddl", "p.pddl", "--time-limit", "nan"], "--time-limit"),
    (["plan", "d.pddl", "p.pddl", "--time-limit", "0"], "--time-limit"),
    (["bench", "home", "--steps", "0"], "--steps"),
    (["bench", "home", "--seed", "-1"], "--seed"),
    (["bench", "navigation", "--insertions", "0"], "--insertions"),
    (["bench", "navigation", "--pairs", "-3"], "--pairs"),
    (["bench", "navigation", "--seed", "x"], "--seed"),
    (["bench", "planner", "--sizes", "99999999999"], "--sizes"),
    (["bench", "planner", "--time-limit", "-1"], "--time-limit"),
]


@pytest.mark.parametrize(("argv", "option"), BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_option_values_exit_2_naming_the_option(argv, option, capsys, tmp_path,
                                                    monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as stop:
        main(argv)
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert f"argument {option}" in err and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []  # nothing written
