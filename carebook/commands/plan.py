"""``carebook plan DOMAIN PROBLEM`` — plan a care protocol and show the plan."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from carebook.pddl import load_domain, load_problem
from carebook.planner import PlanGraph, PlannerOptions, plan
from carebook.planner.wording import as_plain, as_text

HELP = "plan a contingent care protocol (PDDL domain + problem) and print the plan"
FORMATS = ("text", "plain")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("domain", type=Path, help="the PDDL domain file")
    parser.add_argument("problem", type=Path, help="the PDDL problem file")
    parser.add_argument("--format", choices=FORMATS, default="text",
                        help="text: indented tree; plain: numbered steps for a caregiver")
    parser.add_argument("--json", action="store_true",
                        help="print the plan graph as JSON instead")
    parser.add_argument("--figure", type=Path, metavar="FILE",
                        help="also draw the plan to FILE (.svg, .png or .pdf)")
    parser.add_argument("--time-limit", type=float, default=60.0, metavar="S",
                        help="give up after S seconds (default 60)")


def run(args: argparse.Namespace) -> int:
    domain = load_domain(args.domain)
    problem = load_problem(args.problem, domain=domain)
    graph = plan(domain, problem, PlannerOptions(time_limit=args.time_limit))
    if args.json:
        print(json.dumps(graph.to_json(), indent=2))
    elif graph.solved:
        print(as_plain(graph, domain) if args.format == "plain" else as_text(graph))
    if not graph.solved:
        print(unsolved_sentence(graph), file=sys.stderr if args.json else sys.stdout)
        return 1
    if args.figure is not None:
        from carebook.ui.plan_figure import save_plan_figure

        save_plan_figure(graph, args.figure, title=f"{domain.name} / {problem.name}")
    return 0


def unsolved_sentence(graph: PlanGraph) -> str:
    """One sentence saying why there is no plan."""
    if graph.status == "timeout":
        return f"No plan found in time ({graph.seconds:.2f} s): {graph.reason}."
    return f"The problem has no plan: {graph.reason}."
