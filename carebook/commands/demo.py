"""``carebook demo`` — the main job, headless, on the default home.

Plans both baseline care protocols of seed 000 (medication reminder, preventing
wandering at night), prints them in plain language and writes, per protocol, the plan
as JSON, as a text tree, as plain-language steps and as a figure under ``--out``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from carebook.atomic import write_text
from carebook.pddl import load_domain, load_problem
from carebook.planner import plan, validate
from carebook.planner.wording import as_plain, as_text
from carebook.resources import pddl_path

HELP = "plan both baseline care protocols, print them in plain language, write out/"
PROTOCOLS = ("medication", "wandering")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, default=Path("out"),
                        help="folder for plans and figures (default: out)")


def run(args: argparse.Namespace) -> int:
    from carebook.ui.plan_figure import save_plan_figure

    failures = 0
    for protocol in PROTOCOLS:
        domain = load_domain(pddl_path(protocol, "domain.pddl"))
        problem = load_problem(pddl_path(protocol, "problem.pddl"), domain=domain)
        graph = plan(domain, problem)
        check = validate(graph, domain, problem)
        print(f"== {protocol}: {graph.status} in {graph.seconds * 1000:.1f} ms, "
              f"{len(graph)} steps, {graph.tree_leaves()} outcomes, "
              f"valid in {check.worlds} possible worlds: {bool(check)}")
        if not (graph.solved and check):
            failures += 1
            continue
        plain = as_plain(graph, domain)
        print(plain, end="\n\n")
        folder = args.out / protocol
        write_text(folder / "plan.json", graph.dumps() + "\n")
        write_text(folder / "plan.txt", as_text(graph) + "\n")
        write_text(folder / "plan_plain.txt", plain + "\n")
        save_plan_figure(graph, folder / "plan.svg", title=f"{protocol}: baseline plan")
        save_plan_figure(graph, folder / "plan.png", title=f"{protocol}: baseline plan")
    print(f"wrote plans and figures under {args.out}/")
    return 1 if failures else 0
