"""``carebook bench planner --against-cff PATH``: carebook and Contingent-FF side by side.

Both planners run as whole processes on the same instance files -- ``python -m carebook
plan DOMAIN PROBLEM --format cff`` and ``PATH -o DOMAIN -f PROBLEM`` (Hoffmann &
Brafman 2005's Contingent-FF) --, alternating which one goes first from run to run, each
stopped at the time cap.  Both print a plan in Contingent-FF's layered format; both
plans are read back with :func:`carebook.planner.cff.read_cff` and checked with
:func:`carebook.planner.validate`, the same code for both, so a plan counts as solved
only when it is valid.  Contingent-FF is never required: when ``PATH`` is no
executable file its columns say "not installed".

Time is each process's CPU time (user + system, from the operating system's account of
its children), and the cap is a CPU-time limit (``RLIMIT_CPU``): on a shared machine --
this one has 2 cores and often a load of 10 -- wall time measures the neighbours as
much as the planner.  Wall time is kept beside it, and a wall cap of
:data:`WALL_FACTOR` times the CPU cap stops a process that waits instead of computing.

Plan size is counted on the plan as read back, for both planners alike: its nodes
(steps with equal action and equal sons shared, so a tree and the DAG it folds into
count the same) and its longest branch in steps.
"""

from __future__ import annotations

import math
import os
import resource
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

from carebook.planner.families import Family

NOT_INSTALLED = "not installed"
#: a process is also stopped after this many times the CPU cap in wall time
WALL_FACTOR = 4


@dataclass
class Run:
    """One planner on one instance: its status, wall seconds (median) and plan size."""

    planner: str
    status: str  # solved | timeout | (wrongly) unsolvable | failed | invalid | skipped |
    #              not installed
    seconds: float | None = None  # [s] CPU time of the process (median of the repeats)
    wall_seconds: float | None = None  # [s] its wall time
    nodes: int | None = None
    steps: int | None = None
    valid: bool | None = None
    note: str = ""

    @property
    def solved(self) -> bool:
        return self.status == "solved"


def installed(path: str | None) -> bool:
    """Whether ``path`` names an executable file."""
    return bool(path) and os.path.isfile(str(path)) and os.access(str(path), os.X_OK)


def carebook_argv(domain: Path, problem: Path, cap: float) -> list[str]:
    """``carebook plan``; its own (wall-clock) limit is the wall cap: the CPU cap rules."""
    return [sys.executable, "-m", "carebook", "plan", str(domain), str(problem),
            "--format", "cff", "--time-limit", f"{WALL_FACTOR * cap:g}"]


def cff_argv(binary: str, domain: Path, problem: Path, options: str = "") -> list[str]:
    return [str(binary), *options.split(), "-o", str(domain), "-f", str(problem)]


@dataclass
class Timing:
    """How long one process ran: CPU seconds (user + system) and wall seconds."""

    cpu: float
    wall: float
    stopped_by: str = ""  # "" (it finished), "CPU cap" or "wall cap"


def _cpu_cap(cap: float) -> Callable[[], None]:
    """Limit the child to ``cap`` CPU seconds (SIGXCPU, then SIGKILL one second later)."""
    seconds = max(1, math.ceil(cap))

    def limit() -> None:
        resource.setrlimit(resource.RLIMIT_CPU, (seconds, seconds + 1))
    return limit


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _timed(argv: list[str], cap: float) -> tuple[Timing, subprocess.CompletedProcess | None]:
    """Run ``argv`` under the CPU cap; its timing and the finished process, ``None`` if a
    cap stopped it."""
    before, started = _children_cpu(), time.perf_counter()
    try:
        child = subprocess.run(argv, capture_output=True, text=True, errors="replace",
                               timeout=WALL_FACTOR * cap + 5, preexec_fn=_cpu_cap(cap))
    except subprocess.TimeoutExpired:  # run() has killed and reaped it
        return Timing(_children_cpu() - before, time.perf_counter() - started,
                      "wall cap"), None
    timing = Timing(_children_cpu() - before, time.perf_counter() - started)
    if child.returncode in (-signal.SIGXCPU, -signal.SIGKILL):
        timing.stopped_by = "CPU cap"
        return timing, None
    return timing, child


def judge(planner: str, timing: Timing | float, child: subprocess.CompletedProcess | None,
          domain_text: str, problem_text: str, cap: float) -> Run:
    """Read the plan a finished process printed and validate it in every initial world.

    ``timing``: a :class:`Timing`, or CPU seconds alone.
    """
    from carebook.errors import CarebookError
    from carebook.pddl.parser import parse_domain, parse_problem
    from carebook.planner import ground, validate
    from carebook.planner.cff import HEADER, read_cff

    if not isinstance(timing, Timing):
        timing = Timing(timing, timing)
    seconds, wall = timing.cpu, round(timing.wall, 3)
    if child is None:
        cap_text = (f"the {cap:g} s CPU cap" if timing.stopped_by != "wall cap" else
                    f"the {WALL_FACTOR * cap + 5:g} s wall cap, after {seconds:.1f} s of CPU")
        return Run(planner, "timeout", wall_seconds=wall, note=f"stopped at {cap_text}")
    out = child.stdout or ""
    if HEADER not in out.lower():
        said = [line.strip() for text in (child.stdout, child.stderr) if text
                for line in text.splitlines() if line.strip()]
        last = said[-1] if said else f"exit status {child.returncode}, no output"
        lowered = (out + (child.stderr or "")).lower()
        # carebook says "No plan found in time (...): gave up: time limit ...": a timeout
        if "time limit" in lowered or "timeout" in lowered or "gave up" in lowered:
            return Run(planner, "timeout", round(seconds, 3), wall, note=last)
        if "unsolvable" in lowered or "no plan" in lowered:
            return Run(planner, "unsolvable", round(seconds, 3), wall, note=last)
        return Run(planner, "failed", round(seconds, 3), wall, note=last)
    domain = parse_domain(domain_text, "<domain>")
    problem = parse_problem(problem_text, "<problem>", domain=domain)
    task = ground(domain, problem)
    try:
        graph = read_cff(out[out.lower().index(HEADER):], task, f"<{planner} plan>")
    except CarebookError as error:
        return Run(planner, "invalid", round(seconds, 3), wall, valid=False, note=str(error))
    verdict = validate(graph, domain, problem, task=task)
    return Run(planner, "solved" if verdict.valid else "invalid", round(seconds, 3), wall,
               len(graph), graph.height(), verdict.valid,
               "" if verdict.valid else "; ".join(verdict.problems[:2]))


#: Contingent-FF's configurations run by default: the binary's preset heuristic (``-h 3``,
#: FF's relaxed plan taking every unknown as true) and ``-h 1`` (the implication-graph
#: heuristic of Hoffmann & Brafman's paper).  Neither wins everywhere on the classics.
CFF_CONFIGURATIONS = ("", "-h 1")


def cff_name(options: str) -> str:
    """The column of one Contingent-FF configuration: ``contingent-ff -h 1``."""
    return " ".join(("contingent-ff", *options.split()))


def side_by_side(family: Family, size: int, cff: str | None, cap: float,
                 repeats: int = 1, skip: frozenset[str] = frozenset(),
                 configurations: tuple[str, ...] = CFF_CONFIGURATIONS) -> dict[str, Run]:
    """Both planners on one instance, ``repeats`` times each, alternating who goes first.

    Contingent-FF runs once per configuration (its command-line options, e.g.
    ``"-h 1"``), each its own column.  ``seconds`` is the median over the repeats; a
    planner not solved on its first run is not repeated.  A planner named in ``skip``
    is not run (status ``skipped``: it failed on a smaller size).
    """
    domain_text, problem_text = family.domain_text, family.problem_text(size)
    options = {cff_name(o): o for o in configurations}
    planners = ["carebook", *options]
    times: dict[str, list[Timing]] = {p: [] for p in planners}
    runs: dict[str, Run] = {}
    if not installed(cff):
        for name in options:
            runs[name] = Run(name, NOT_INSTALLED,
                             note=f"{cff!r} is no executable file" if cff else "")
    for planner in skip:
        runs.setdefault(planner, Run(planner, "skipped", note="failed at a smaller size"))
    with tempfile.TemporaryDirectory(prefix="carebook-versus-") as folder:
        domain, problem = Path(folder, "domain.pddl"), Path(folder, "problem.pddl")
        domain.write_text(domain_text, encoding="utf-8")
        problem.write_text(problem_text, encoding="utf-8")
        for repeat in range(repeats):
            order = planners if repeat % 2 == 0 else planners[::-1]
            for planner in order:
                if planner in runs and (repeat == 0 or not runs[planner].solved):
                    continue
                argv = (carebook_argv(domain, problem, cap) if planner == "carebook"
                        else cff_argv(str(cff), domain, problem, options[planner]))
                timing, child = _timed(argv, cap)
                if repeat == 0:
                    runs[planner] = judge(planner, timing, child, domain_text,
                                          problem_text, cap)
                if runs[planner].solved:
                    times[planner].append(timing)
    for planner, run in runs.items():
        if run.solved and times[planner]:
            run.seconds = round(statistics.median(t.cpu for t in times[planner]), 3)
            run.wall_seconds = round(statistics.median(t.wall for t in times[planner]), 3)
    proof = next((p for p, r in runs.items() if r.solved), None)
    for run in runs.values():  # "no plan" next to a plan that validates is a wrong claim
        if run.status == "unsolvable" and proof is not None:
            run.status = "wrongly unsolvable"
            run.note = f"says no plan, but {proof}'s plan is valid; {run.note}".rstrip("; ")
    return {p: runs[p] for p in planners}


def largest_within(rows: list[dict], limit: float) -> dict[tuple[str, str], int | None]:
    """``{(family, planner): largest size solved within limit CPU seconds}`` (None: none)."""
    best: dict[tuple[str, str], int | None] = {}
    for row in rows:
        for planner, run in row["runs"].items():
            key = (row["family"], planner)
            best.setdefault(key, None)
            if run["status"] == "solved" and run["seconds"] <= limit:
                best[key] = max(best[key] or 0, row["size"])
    return best


def compare(families: dict[str, Family], names: list[str], sizes: list[int],
            cff: str | None, cap: float, repeats: int, echo=None,
            configurations: tuple[str, ...] = CFF_CONFIGURATIONS) -> list[dict]:
    """Every family at every size, side by side; a planner that fails is not run on
    larger sizes of that family (its later rows say ``skipped``)."""
    rows = []
    for name in names:
        failed: set[str] = set()
        for size in sizes:
            runs = side_by_side(families[name], size, cff, cap, repeats, frozenset(failed),
                                configurations)
            failed |= {p for p, r in runs.items()
                       if r.status not in ("solved", "skipped", NOT_INSTALLED)}
            row = {"family": name, "size": size,
                   "runs": {p: asdict(r) for p, r in runs.items()}}
            rows.append(row)
            if echo is not None:
                echo(format_row(row))
    return rows


def format_row(row: dict) -> str:
    cells = []
    for planner, run in row["runs"].items():
        if run["status"] == "solved":
            cells.append(f"{planner} solved {run['seconds']:>7.2f} s CPU "
                         f"({run['wall_seconds']:.2f} s wall) "
                         f"nodes {run['nodes']:>5} steps {run['steps']:>4} valid")
        else:
            note = f" ({run['note']})" if run["note"] else ""
            cells.append(f"{planner} {run['status']}{note}")
    return f"{row['family']:<12} {row['size']:>4}  " + "  |  ".join(cells)


def format_summary(rows: list[dict]) -> str:
    """The README's table: the largest size each planner solves within 10 s and 60 s."""
    ten, sixty = largest_within(rows, 10.0), largest_within(rows, 60.0)
    families = list(dict.fromkeys(row["family"] for row in rows))
    planners = list(dict.fromkeys(p for row in rows for p in row["runs"]))
    tried = {f: [r["size"] for r in rows if r["family"] == f] for f in families}
    head = " | ".join(f"{p} ≤ {limit} s" for p in planners for limit in (10, 60))
    lines = [f"| family | sizes tried | {head} |",
             "|---|---|" + "---|" * (2 * len(planners))]
    for f in families:
        cells = [_cell(rows, table, f, planner) for planner in planners
                 for table in (ten, sixty)]
        lines.append(f"| {f} | {','.join(map(str, tried[f]))} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _cell(rows: list[dict], table: dict, family: str, planner: str) -> str:
    status = {r["runs"][planner]["status"] for r in rows if r["family"] == family}
    if status == {NOT_INSTALLED}:
        return NOT_INSTALLED
    value = table.get((family, planner))
    return "-" if value is None else str(value)
