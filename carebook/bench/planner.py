"""``carebook bench planner`` — the contingent planner on growing care protocols.

For each family of :mod:`carebook.planner.families` and each size: planning seconds in
process (grounding included), the same instance timed as the command users run --
``carebook plan DOMAIN PROBLEM`` as a fresh process on the instance's files (start-up,
reading, planning, printing) --, the plan's steps (its longest branch), plan-graph
nodes, the leaves the same plan has as a tree, expanded beliefs, and the validation
verdict -- every plan is validated (:func:`carebook.planner.validate`, world by world
when small, on factored beliefs otherwise).  Then both baseline protocols, median of
repeated runs in process.

Targets (issue 3; benchmarks, never timed tests): find-person 40 ≤ 0.5 s and 80 ≤ 3 s;
medications 8 ≤ 1 s and 12 ≤ 3 s, whole process; each baseline protocol ≤ 20 ms.
Issue 14: find-person-complete (moves between any two rooms, N (N-1) ground moves)
40 ≤ 1 s and 80 ≤ 5 s, in process and whole process.  Each row also gives the
heuristic's calls (beliefs evaluated, not cache hits) and microseconds per call.

``--family classics`` (or one of its names) runs the classic contingent benchmarks of
:mod:`carebook.planner.classics`; ``--against-cff PATH`` runs them (or any family)
beside Contingent-FF, both as whole processes (:mod:`carebook.bench.versus_cff`).

Where the time goes
-------------------
{profile_note}
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time

from carebook.commands import arguments
from carebook.errors import CarebookError
from carebook.planner.classics import CLASSICS
from carebook.planner.families import FAMILIES
from carebook.resources import PROTOCOLS

PROFILE_NOTE = """\
Measured with cProfile on this machine class (2 cores; ``--profile`` prints it again):

* find-person 80 (one group of 80 worlds, 318 ground actions, 238 beliefs expanded,
  ~0.1 s of planning): grounding is ~5 ms (``move``'s bindings are pruned by the static
  ``adjacent`` facts as they are made, not 6,400 enumerated), about half the ``h_add``
  relaxation (one Dijkstra over ~400 relaxed rules per new belief, ~0.2 ms each) and
  the rest successor generation (two mask tests per relevant action) and the frozenset
  rebuilt by each ``move``.
  Validation in all 80 worlds and the lark parse add ~0.05 s.
* medications M (2M groups of 2 worlds, 6M actions; 6M beliefs expanded, but each has
  ~M useful actions, so ~2M^2 children are generated and evaluated): the time is
  per-child bookkeeping that is O(M) -- the belief masks over 2M groups
  (``BeliefSpace.masks``) and the sum over the M independent relaxation components
  of the heuristic (each component's ``h_add`` is cached, so only the medication that
  changed is re-relaxed).  Hence O(M^3): 12 in ~0.05 s, 40 in ~0.7 s, 80 in ~4 s.
  Deriving a child's masks from its parent's would make it O(M^2).
* escalation k: like medications with one useful action per belief, O(k^2).
* find-person-complete 80 (6,480 ground actions, 238 beliefs expanded, 12,720
  heuristic calls): the relaxation merges the 79 moves out of a room into one rule with
  a bit-mask effect, so a call settles ~the 160 literals and costs ~0.1-0.2 ms, not
  the ~13 ms of a Dijkstra over every ground rule; the successors are found through a
  trigger fluent per action (only the 80 actions of the robot's room are tried).  Before:
  858 beliefs expanded for 40 rooms (the sensing split's extra work, weighed at full
  weight, put every move of the plateau before the first look) and 12-26 s; 80 rooms
  did not finish in 120 s.  Now the heuristic is ~2/3 of the time.  With the relaxed
  plan's helpful actions tried first, 238 heuristic calls (one per plan node) instead
  of 12,720: 1.1 s of CPU whole process.
* grid 5 (10 locks of unknown shape): trying every successor, 5,615 beliefs expanded
  and 9,190 heuristic calls for 352 plan nodes -- walking back for the other key looks
  like climbing to ``h_add``, which pays a shared step once per goal, so the search
  flooded the plateau.  With FF's helpful actions (the relaxed plan's first steps)
  tried first, 154 beliefs and 167 calls; the time is now the relaxation itself (~0.4-1
  ms a call on grid 5-7, every literal settled because the goal is the farthest
  corner).
* medpks N: the knowledge relaxation cannot reach the goal (it cannot tell which
  illness a stain shows), so possibility's estimate guides; medicating blindly is a
  dead end (``dead`` in some world, and nothing deletes it) and the children of such
  beliefs are evaluated only when taken.
* Every whole-process figure carries ~0.17 s of CPU of interpreter start-up, imports and
  the lark grammar (the floor: ``python -c pass`` 0.03 s in this virtualenv).
"""
__doc__ = __doc__.format(profile_note=PROFILE_NOTE)

HELP = "time the contingent planner on generated care-protocol families and the baselines"
#: every family ``--family`` accepts: the project's own and the classic benchmarks
ALL_FAMILIES = {**FAMILIES, **CLASSICS}
#: ``--family classics`` stands for every classic benchmark family
CLASSICS_GROUP = "classics"
PROTOCOL_RUNS = 20


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--family", action="append",
                        choices=[*sorted(ALL_FAMILIES), CLASSICS_GROUP],
                        help="family to run (repeatable; 'classics' = every classic "
                             "contingent benchmark; default: the care-protocol families)")
    parser.add_argument("--sizes", type=sizes, default="5,10,20,40,80",
                        help="comma-separated sizes (default 5,10,20,40,80)")
    parser.add_argument("--time-limit", type=arguments.positive_seconds, default=60.0, metavar="S",
                        help="planning time limit per instance (default 60 s)")
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    parser.add_argument("--no-process", action="store_true",
                        help="skip the whole-process timing of each instance")
    parser.add_argument("--profile", action="store_true",
                        help="also print a cProfile summary of the largest instance "
                             "(on stderr with --json)")
    parser.add_argument("--against-cff", metavar="PATH",
                        help="also run Contingent-FF (the binary at PATH) and carebook as "
                             "whole processes, alternating, each capped at --time-limit "
                             "seconds of CPU; "
                             "print solved / time / plan size for both, both plans "
                             "validated (never required: 'not installed' if PATH is none)")
    parser.add_argument("--cff-options", action="append", metavar="OPTIONS",
                        help="with --against-cff: one Contingent-FF configuration, as "
                             "--cff-options='-h 1' (repeatable, each its own column; "
                             "default: its preset and '-h 1')")
    parser.add_argument("--repeats", type=arguments.count(1, 9), default=1, metavar="N",
                        help="with --against-cff: runs of each solved instance, median "
                             "time (default 1)")


#: Largest instance size accepted: beyond it building the instance alone takes minutes.
MAX_SIZE = 1000


def sizes(text: str) -> list[int]:
    """``"5,10,20"`` -> ``[5, 10, 20]``; anything else is refused (argparse: exit 2)."""
    try:
        values = [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        values = []
    if not values or min(values) < 1 or max(values) > MAX_SIZE:
        raise argparse.ArgumentTypeError(
            f"expected whole numbers from 1 to {MAX_SIZE} separated by commas, got {text!r}")
    return values


def solve(family: str, size: int, time_limit: float = 60.0) -> dict:
    """Plan and validate one instance; the figures as a dict."""
    from carebook.planner import PlannerOptions, plan, validate

    started = time.perf_counter()
    domain, problem = ALL_FAMILIES[family].instance(size)
    graph = plan(domain, problem, PlannerOptions(time_limit=time_limit))
    seconds = time.perf_counter() - started
    row = {"family": family, "size": size, "status": graph.status,
           "seconds": round(seconds, 4), "nodes": len(graph),
           "steps": graph.height() if graph.solved else None,
           "tree_leaves": graph.tree_leaves() if graph.solved else None,
           "expanded": graph.stats.get("expanded"),
           "heuristic_calls": graph.stats.get("heuristic_calls"),
           "heuristic_us_per_call": graph.stats.get("heuristic_us_per_call"),
           "valid": None, "validated_by": None}
    if graph.solved:
        verdict = validate(graph, domain, problem)
        row["valid"], row["validated_by"] = verdict.valid, verdict.method
    return row


def process_seconds(family: str, size: int, time_limit: float) -> float:
    """Wall time of ``python -m carebook plan DOMAIN PROBLEM`` on the instance's files.

    The command users run, as a fresh process: interpreter start-up, imports, reading and
    checking the files, grounding, planning and printing the plan.  The domain and problem
    are written to a temporary folder first (not timed).

    Raises
    ------
    CarebookError
        If the command fails or finds no plan: its exit status and the last line it wrote
        (on stderr, else on stdout).
    """
    import tempfile
    from pathlib import Path

    if family not in ALL_FAMILIES:
        raise CarebookError(f"bench planner: no family {family!r}; "
                            f"the families are {', '.join(sorted(ALL_FAMILIES))}")
    chosen = ALL_FAMILIES[family]
    with tempfile.TemporaryDirectory(prefix="carebook-bench-") as folder:
        domain, problem = Path(folder, "domain.pddl"), Path(folder, "problem.pddl")
        domain.write_text(chosen.domain_text, encoding="utf-8")
        problem.write_text(chosen.problem_text(size), encoding="utf-8")
        argv = [sys.executable, "-m", "carebook", "plan", str(domain), str(problem),
                "--time-limit", f"{time_limit:g}"]
        started = time.perf_counter()
        child = subprocess.run(argv, capture_output=True, text=True, errors="replace")
        seconds = time.perf_counter() - started
    if child.returncode != 0:
        said = [line for text in (child.stderr, child.stdout) if text
                for line in text.splitlines() if line.strip()]
        raise CarebookError(
            f"bench planner: the whole-process run of {family} {size} failed "
            f"(exit status {child.returncode}): {said[-1] if said else 'no message'}"
            " (--no-process skips it)")
    return seconds


def protocol_figures() -> list[dict]:
    """Both baseline protocols: median planning time over repeated runs, in process."""
    from carebook.knowledge.customise import baseline  # not needed by the subprocesses
    from carebook.planner import plan, validate

    rows = []
    for name in PROTOCOLS:
        domain, problem = baseline(name)
        times = []
        for _ in range(PROTOCOL_RUNS):
            started = time.perf_counter()
            graph = plan(domain, problem)
            times.append(time.perf_counter() - started)
        rows.append({"protocol": name, "status": graph.status,
                     "median_ms": round(1000 * statistics.median(times), 3),
                     "nodes": len(graph), "tree_leaves": graph.tree_leaves(),
                     "valid": validate(graph, domain, problem).valid})
    return rows


def profile(family: str, size: int, time_limit: float, top: int = 12) -> str:
    import cProfile
    import io
    import pstats

    profiler = cProfile.Profile()
    profiler.runcall(solve, family, size, time_limit)
    out = io.StringIO()
    pstats.Stats(profiler, stream=out).sort_stats("tottime").print_stats(top)
    return out.getvalue()


def chosen_families(named: list[str] | None) -> list[str]:
    """The ``--family`` choices in order, ``classics`` expanded, each once."""
    names: list[str] = []
    for name in named or sorted(FAMILIES):
        names += sorted(CLASSICS) if name == CLASSICS_GROUP else [name]
    return list(dict.fromkeys(names))


def run_against_cff(args: argparse.Namespace, families: list[str]) -> int:
    """Both planners side by side (:mod:`carebook.bench.versus_cff`) and the summary."""
    from carebook.bench import versus_cff

    echo = None if args.json else (lambda line: print(line, flush=True))
    configurations = tuple(args.cff_options or versus_cff.CFF_CONFIGURATIONS)
    rows = versus_cff.compare(ALL_FAMILIES, families, args.sizes, args.against_cff,
                              args.time_limit, args.repeats, echo, configurations)
    summary = versus_cff.format_summary(rows)
    if args.json:
        print(json.dumps({"against_cff": args.against_cff, "time_limit": args.time_limit,
                          "rows": rows}, indent=2))
    else:
        print(f"\nlargest size solved within 10 s and 60 s of CPU (whole process, capped at "
              f"{args.time_limit:g} s of CPU):")
        print(summary)
    invalid = [r for row in rows for r in row["runs"].values() if r["status"] == "invalid"]
    return 1 if any(r["planner"] == "carebook" for r in invalid) else 0


def run(args: argparse.Namespace) -> int:
    families = chosen_families(args.family)
    if args.against_cff is not None:
        return run_against_cff(args, families)
    rows = []
    for family in families:
        for size in args.sizes:
            row = solve(family, size, args.time_limit)
            if not args.no_process and row["status"] == "solved":
                row["process_seconds"] = round(
                    process_seconds(family, size, args.time_limit), 3)
            rows.append(row)
            if not args.json:
                print(_format_row(row), flush=True)
    protocols = protocol_figures()
    if args.json:
        print(json.dumps({"families": rows, "protocols": protocols}, indent=2))
    else:
        print()
        for row in protocols:
            print(f"{row['protocol']:<12} {row['status']}  {row['median_ms']:.2f} ms "
                  f"(median of {PROTOCOL_RUNS}, in process)  nodes {row['nodes']}  "
                  f"tree leaves {row['tree_leaves']}  "
                  f"{'valid' if row['valid'] else 'NOT VALID'}")
        print("\nevery solved plan above was validated in every initial world "
              "(world by world, or on factored beliefs when there are too many)")
    if args.profile:  # with --json on stderr, so stdout stays one JSON document
        print(profile(families[-1], max(args.sizes), args.time_limit),
              file=sys.stderr if args.json else sys.stdout)
    ok = all(r["valid"] is not False for r in rows) and all(r["valid"] for r in protocols)
    return 0 if ok else 1


def _format_row(row: dict) -> str:
    process = row.get("process_seconds")
    leaves = row["tree_leaves"]
    verdict = {True: f"valid ({row['validated_by']})", False: "NOT VALID", None: "-"}
    steps = row.get("steps")
    return (f"{row['family']:<12} {row['size']:>4}  {row['status']:<10} "
            f"{row['seconds']:>8.3f} s  process {process if process is not None else '-':>7} s"
            f"  steps {steps if steps is not None else '-':>4}"
            f"  nodes {row['nodes']:>5}  tree leaves {leaves if leaves is not None else '-'}"
            f"  expanded {row['expanded']}  h {row['heuristic_calls']} calls x "
            f"{row['heuristic_us_per_call']} us  {verdict[row['valid']]}")
