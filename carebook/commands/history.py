"""``carebook history PROTOCOL`` -- the versions of a protocol; ``--diff A B``,
``--revert N``.

Every role may look (*read*); reverting changes the protocol and needs *write* (seed
000, "Task Layer").  Reverting makes a new version, so nothing is lost.
"""

from __future__ import annotations

import argparse
import json

from carebook.commands.customise import PROTOCOLS, add_store_arguments

HELP = "list a protocol's saved versions, compare two (--diff) or revert (--revert)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("protocol", choices=PROTOCOLS, help="the care protocol")
    action = parser.add_mutually_exclusive_group()
    action.add_argument("--diff", nargs=2, type=int, metavar=("OLD", "NEW"),
                        help="compare versions OLD and NEW (0 is the baseline)")
    action.add_argument("--revert", type=int, metavar="N",
                        help="make a new version with the content of version N")
    add_store_arguments(parser, default_role="read")
    parser.add_argument("--json", action="store_true", help="print JSON")


def run(args: argparse.Namespace) -> int:
    if args.diff is not None:
        return show_diff(args, *args.diff)
    if args.revert is not None:
        return revert(args, args.revert)
    return show_history(args)


def _store(args: argparse.Namespace):
    from carebook.knowledge.store import ProtocolStore

    return ProtocolStore(args.store)


def show_history(args: argparse.Namespace) -> int:
    versions = _store(args).history(args.protocol, args.role)
    if args.json:
        print(json.dumps([{"version": v.number, "time": v.time, "role": v.role,
                           "reverts": v.reverts, "changes": list(v.changes)}
                          for v in versions], indent=2))
        return 0
    for version in versions:
        print(version.summary())
    return 0


def show_diff(args: argparse.Namespace, old: int, new: int) -> int:
    diff = _store(args).diff(args.protocol, old, new, args.role)
    if args.json:
        print(json.dumps({"old": old, "new": new, "lines": list(diff.lines),
                          "domain": diff.domain}, indent=2))
    else:
        print(diff.text(), end="")
    return 0


def revert(args: argparse.Namespace, number: int) -> int:
    version = _store(args).revert(args.protocol, number, args.role)
    print(f"== {args.protocol}: version {version.number} reverts to version {number}")
    print("\n".join(version.changes) or "No change to the plan.")
    return 0
