"""``carebook bench planner --against-cff``: both plans read back and validated alike.

Contingent-FF is never needed here: a stand-in script prints a plan in its format
(one carebook wrote, or one broken on purpose), so what is tested is the reading,
validating and tabulating of whatever the other planner prints.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest

from carebook.bench import versus_cff
from carebook.bench.planner import chosen_families
from carebook.cli import main
from carebook.planner import ground, plan
from carebook.planner.cff import read_cff, write_cff
from carebook.planner.classics import CLASSICS


def finished(stdout: str, code: int = 0) -> subprocess.CompletedProcess:
    return subprocess.CompletedProcess([], code, stdout=stdout, stderr="")


def texts(family: str, size: int) -> tuple[str, str]:
    return CLASSICS[family].domain_text, CLASSICS[family].problem_text(size)


def test_a_valid_plan_in_cff_format_is_solved_with_its_size():
    domain, problem = CLASSICS["ebtcs"].instance(4)
    graph = plan(domain, problem)
    run = versus_cff.judge("contingent-ff", 0.25, finished("noise\n" + write_cff(graph)),
                           *texts("ebtcs", 4), cap=10)
    assert run.solved and run.valid
    # the size is counted on the plan as read back: equal steps with equal sons shared
    shared = read_cff(write_cff(graph), ground(domain, problem))
    assert (run.nodes, run.steps, run.seconds) == (len(shared), graph.height(), 0.25)
    assert run.nodes <= len(graph)


def test_a_plan_that_fails_in_some_world_is_invalid_not_solved():
    graph = plan(*CLASSICS["ebtcs"].instance(3))
    text = write_cff(graph)
    first = next(line for line in text.splitlines() if "TRUESON" in line)
    package = first.split("---")[1].split()[-1]
    # dunk without sensing first: in the worlds where the bomb is elsewhere it cannot run
    broken = text.replace(first, f"  0||0 --- DUNK {package} TOILET_1 --- SON: 1||-1")
    broken = "\n".join(line for line in broken.splitlines()
                       if not line.strip().startswith(tuple(f"{i}||" for i in range(1, 9))))
    run = versus_cff.judge("contingent-ff", 0.1, finished(broken), *texts("ebtcs", 3), cap=10)
    assert run.status == "invalid" and run.valid is False and run.note


@pytest.mark.parametrize(("child", "status"), [
    (None, "timeout"),
    (finished("ff: goal can be simplified to FALSE. No plan will solve it\n"), "unsolvable"),
    (finished("No plan found in time (240.04 s): gave up: time limit of 240 s reached.\n",
              code=1), "timeout"),
    (finished("d.pddl: syntax error in line 3, ':CONTINGENT':\n"), "failed"),
    (finished("ff: found plan as follows\n  0||0 --- FLY TO_MARS --- SON: 1||-1\n"), "invalid"),
])
def test_what_the_other_planner_printed_decides_its_status(child, status):
    run = versus_cff.judge("contingent-ff", 1.0, child, *texts("btcs", 2), cap=5)
    assert run.status == status and not run.solved


def test_a_missing_binary_says_not_installed_and_carebook_still_runs(tmp_path):
    runs = versus_cff.side_by_side(CLASSICS["medpks"], 2, str(tmp_path / "nothing"), cap=60)
    assert runs["contingent-ff"].status == versus_cff.NOT_INSTALLED
    assert runs["contingent-ff -h 1"].status == versus_cff.NOT_INSTALLED
    assert runs["carebook"].solved and runs["carebook"].valid


def test_a_stand_in_planner_runs_as_a_whole_process_and_is_validated(tmp_path):
    """A script in Contingent-FF's place, taking ``-o DOMAIN -f PROBLEM`` and printing
    carebook's plan in the layered format, is run, timed and validated."""
    script = tmp_path / "fake-cff"
    script.write_text(
        f"#!{sys.executable}\n"
        "import sys\n"
        "from carebook.pddl.parser import load_domain, load_problem\n"
        "from carebook.planner import plan\n"
        "from carebook.planner.cff import write_cff\n"
        "a = sys.argv\n"
        "assert a[1:3] == ['-h', '1'] or len(a) == 5, a\n"
        "d = load_domain(a[a.index('-o') + 1])\n"
        "print(write_cff(plan(d, load_problem(a[a.index('-f') + 1], domain=d))))\n",
        encoding="utf-8")
    script.chmod(0o755)
    runs = versus_cff.side_by_side(CLASSICS["doors"], 3, str(script), cap=60, repeats=2)
    assert list(runs) == ["carebook", "contingent-ff", "contingent-ff -h 1"]
    assert [run.planner for run in runs.values()] == list(runs)
    assert all(run.solved and run.valid for run in runs.values())
    assert runs["carebook"].nodes == runs["contingent-ff"].nodes


def test_no_plan_beside_a_valid_plan_is_called_wrong(tmp_path):
    """Contingent-FF -h 1 says "initial state failed! problem proved unsolvable!" on
    wumpus 3, which carebook solves with a plan that validates."""
    script = tmp_path / "gloomy-cff"
    script.write_text(f"#!{sys.executable}\nprint('problem proved unsolvable!')\n",
                      encoding="utf-8")
    script.chmod(0o755)
    runs = versus_cff.side_by_side(CLASSICS["wumpus"], 2, str(script), cap=60,
                                   configurations=("",))
    assert runs["carebook"].solved
    assert runs["contingent-ff"].status == "wrongly unsolvable"
    assert "carebook's plan is valid" in runs["contingent-ff"].note


def test_a_planner_that_computes_past_the_cpu_cap_is_stopped_as_a_timeout(tmp_path):
    script = tmp_path / "busy-cff"
    script.write_text(f"#!{sys.executable}\nwhile True:\n    pass\n", encoding="utf-8")
    script.chmod(0o755)
    runs = versus_cff.side_by_side(CLASSICS["btcs"], 1, str(script), cap=1,
                                   configurations=("",))
    assert runs["contingent-ff"].status == "timeout"
    # the CPU cap, or on a loaded machine the wall cap behind it -- said which
    assert re.search(r"stopped at the \d+ s (CPU cap|wall cap, after)", runs["contingent-ff"].note)
    assert runs["carebook"].solved  # well within a second of CPU


def test_the_summary_takes_the_largest_size_within_each_limit():
    def row(size, carebook, cff):
        return {"family": "doors", "size": size, "runs": {
            "carebook": {"status": "solved", "seconds": carebook},
            "contingent-ff": ({"status": "timeout", "seconds": None} if cff is None
                              else {"status": "solved", "seconds": cff})}}

    rows = [row(3, 0.5, 0.1), row(5, 8.0, 30.0), row(7, 20.0, None), row(9, 70.0, None)]
    assert versus_cff.largest_within(rows, 10.0) == {("doors", "carebook"): 5,
                                                     ("doors", "contingent-ff"): 3}
    assert versus_cff.largest_within(rows, 60.0) == {("doors", "carebook"): 7,
                                                     ("doors", "contingent-ff"): 5}
    assert versus_cff.format_summary(rows).splitlines()[-1] == "| doors | 3,5,7,9 | 5 | 7 | 3 | 5 |"


def test_an_uninstalled_planner_is_named_so_in_the_summary():
    rows = [{"family": "unix", "size": 1, "runs": {
        "carebook": {"status": "solved", "seconds": 0.4},
        "contingent-ff": {"status": versus_cff.NOT_INSTALLED, "seconds": None}}}]
    assert versus_cff.format_summary(rows).splitlines()[-1] == (
        "| unix | 1 | 1 | 1 | not installed | not installed |")


def test_each_contingent_ff_configuration_is_its_own_column():
    assert versus_cff.cff_name("") == "contingent-ff"
    assert versus_cff.cff_name(" -h  1 ") == "contingent-ff -h 1"
    assert versus_cff.cff_argv("cff", "d", "p", "-h 1") == ["cff", "-h", "1", "-o", "d", "-f", "p"]


def test_classics_on_the_command_line_stands_for_every_classic_family():
    assert chosen_families(["classics", "btcs"]) == sorted(CLASSICS)
    assert chosen_families(["find-person", "classics"])[0] == "find-person"


def test_the_command_prints_json_rows_for_both_planners(tmp_path, capsys):
    code = main(["bench", "planner", "--family", "wumpus", "--sizes", "2", "--json",
                 "--time-limit", "60", "--against-cff", str(tmp_path / "absent"),
                 "--cff-options=-h 2"])
    out = json.loads(capsys.readouterr().out)
    assert code == 0
    (row,) = out["rows"]
    assert list(row["runs"]) == ["carebook", "contingent-ff -h 2"]
    assert row["runs"]["carebook"]["status"] == "solved"
    assert row["runs"]["contingent-ff -h 2"]["status"] == versus_cff.NOT_INSTALLED
