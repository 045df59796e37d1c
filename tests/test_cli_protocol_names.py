"""``carebook plan NAME`` plans a shipped protocol; ``carebook protocols list`` shows them
(issue 16, item 13)."""

from __future__ import annotations

import json

import pytest

from carebook import pddl_path
from carebook.cli import main
from carebook.resources import shipped_protocols


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("protocol", ["medication", "wandering"])
@pytest.mark.parametrize("form", [[], ["--format", "plain"], ["--format", "cff"], ["--json"]])
def test_plan_by_name_is_plan_by_files(capsys, protocol, form):
    by_files = run(capsys, "plan", pddl_path(protocol, "domain.pddl"),
                   pddl_path(protocol, "problem.pddl"), *form)
    by_name = run(capsys, "plan", protocol, *form)
    assert by_name[0] == 0
    if form == ["--json"]:  # the timing differs
        assert json.loads(by_name[1])["nodes"] == json.loads(by_files[1])["nodes"]
    else:
        assert by_name == by_files


def test_plan_by_name_with_another_problem(capsys, tmp_path):
    problem = tmp_path / "p.pddl"
    problem.write_text(pddl_path("medication", "problem.pddl").read_text())
    code, out, _ = run(capsys, "plan", "medication", problem, "--format", "plain")
    assert code == 0 and out.startswith("1. The robot looks for the person")


def test_an_unknown_name_lists_the_shipped_protocols(capsys):
    code, out, err = run(capsys, "plan", "medicaton")
    assert code == 2 and out == ""
    assert "medicaton: no such file, nor a shipped protocol (shipped: medication, ramcip, " \
           "wandering)" in err
    assert "Traceback" not in err


def test_a_domain_file_alone_asks_for_the_problem(capsys):
    code, _, err = run(capsys, "plan", pddl_path("medication", "domain.pddl"))
    assert code == 2 and "give its PROBLEM file too" in err


def test_protocols_list_shows_each_with_what_it_is_and_where(capsys):
    code, out, _ = run(capsys, "protocols", "list")
    assert code == 0
    lines = out.splitlines()
    assert lines[0].split(None, 1) == ["medication", "Medication reminder care protocol"]
    assert lines[1].strip() == str(pddl_path("medication")) + "/"
    assert lines[2].split(None, 1)[0] == "ramcip" and "(no questionnaire)" in lines[2]
    assert lines[4].split(None, 1) == ["wandering", "Preventing wandering at night"]
    assert lines[-1] == "Plan one with: carebook plan medication"


def test_protocols_list_json_names_the_files(capsys):
    code, out, _ = run(capsys, "protocols", "list", "--json")
    listed = json.loads(out)
    assert code == 0 and [p["name"] for p in listed] == ["medication", "ramcip",
                                                              "wandering"]
    for entry in listed:
        assert entry["domain"] == str(pddl_path(entry["name"], "domain.pddl"))
        assert entry["problem"] == str(pddl_path(entry["name"], "problem.pddl"))


def test_a_new_protocol_folder_is_found_without_code(tmp_path, monkeypatch):
    import carebook.resources as resources

    for name in ("pddl", "assets"):
        (tmp_path / name).mkdir()
    folder = tmp_path / "pddl" / "night_fall"
    folder.mkdir()
    (folder / "domain.pddl").write_text(";; Falls at night -- a new protocol.\n(define)\n")
    (folder / "problem.pddl").write_text("(define)\n")
    (tmp_path / "pddl" / "wildcard").mkdir()  # no domain and problem: not a protocol
    monkeypatch.setattr(resources, "data_root", lambda: tmp_path)
    (found,) = shipped_protocols()
    assert (found.name, found.summary, found.customisable) == ("night_fall", "Falls at night",
                                                               False)
