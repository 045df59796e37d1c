"""``carebook protocols history|diff|revert PROTOCOL ...`` -- the protocol store.

The same actions as ``carebook history`` (:mod:`carebook.commands.history`), as
sub-commands: ``protocols history medication``, ``protocols diff medication 1 2``,
``protocols revert medication 1``.
"""

from __future__ import annotations

import argparse

from carebook.commands import history
from carebook.commands.customise import PROTOCOLS, add_store_arguments

HELP = "the saved versions of care protocols: history, diff, revert"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="action", metavar="ACTION")
    sub.required = True
    shown = sub.add_parser("history", help="list a protocol's versions")
    shown.add_argument("protocol", choices=PROTOCOLS)
    compared = sub.add_parser("diff", help="compare two versions (0 is the baseline)")
    compared.add_argument("protocol", choices=PROTOCOLS)
    compared.add_argument("old", type=int)
    compared.add_argument("new", type=int)
    reverted = sub.add_parser("revert", help="make a new version with an old one's content")
    reverted.add_argument("protocol", choices=PROTOCOLS)
    reverted.add_argument("number", type=int)
    for command, role in ((shown, "read"), (compared, "read"), (reverted, "write")):
        add_store_arguments(command, default_role=role)
        command.add_argument("--json", action="store_true", help="print JSON")


def run(args: argparse.Namespace) -> int:
    if args.action == "diff":
        return history.show_diff(args, args.old, args.new)
    if args.action == "revert":
        return history.revert(args, args.number)
    return history.show_history(args)
