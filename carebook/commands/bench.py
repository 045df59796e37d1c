"""``carebook bench TARGET`` — run one benchmark and print its figures."""

from __future__ import annotations

import argparse
import importlib

from carebook.commands import available

HELP = "run a benchmark (planner, home, navigation, ...) and print its figures"
TARGETS = ("planner", "home", "navigation", "pomdp", "suggestions", "perception",
           "manipulation", "episode", "trials", "parking")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="target", metavar="TARGET")
    sub.required = True
    for name in available("carebook.bench", TARGETS):
        module = importlib.import_module(f"carebook.bench.{name}")
        target = sub.add_parser(name, help=module.HELP, description=module.HELP)
        module.add_arguments(target)
        target.set_defaults(_bench=module.run)


def run(args: argparse.Namespace) -> int:
    return int(args._bench(args) or 0)
