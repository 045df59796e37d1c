"""``carebook customize PROTOCOL --answers ANSWERS.yaml`` -- a caregiver's customisation.

(``carebook customise`` is the same command.)

Reads the answers, customises the protocol (seed 000, "A Knowledge-engineering-enhanced
AI planner"), saves it as a new version in the store and prints what changed and the
new plan.  Bad answers: exit 2 with the :class:`AnswerError` message, store unchanged.
No plan: exit 1 with the diagnosis, store unchanged.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from carebook.commands import arguments
from carebook.knowledge.errors import PlanningFailed
from carebook.resources import PROTOCOLS

HELP = "customise a care protocol from a caregiver's answers; save it as a new version"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("protocol", choices=PROTOCOLS, help="the care protocol")
    parser.add_argument("--answers", type=Path, required=True, metavar="ANSWERS.yaml",
                        help="the caregiver's answers (question id -> answer)")
    add_store_arguments(parser)
    add_wait_argument(parser)
    parser.add_argument("--json", action="store_true",
                        help="print the version, diff and plan as JSON")
    parser.add_argument("--dry-run", action="store_true",
                        help="show the result without saving a version")


def add_store_arguments(parser: argparse.ArgumentParser) -> None:
    """``--store DIR`` and ``--user NAME``, shared with ``carebook protocols``.

    The user's role is not an option: it comes from the store's access file
    (:mod:`carebook.knowledge.access`).
    """
    parser.add_argument("--store", type=store_folder, metavar="DIR",
                        help="the protocol store (default: your user data folder)")
    parser.add_argument("--user", metavar="NAME",
                        help="who is acting (default: your operating-system account); "
                             "the role comes from the store's access file")


def add_wait_argument(parser: argparse.ArgumentParser) -> None:
    """``--wait SECONDS``: how long a save waits for another save of the protocol."""
    parser.add_argument("--wait", type=arguments.duration(3600), default=30.0,
                        metavar="SECONDS",
                        help="how long to wait for another save of the same protocol to "
                             "finish (default 30)")


def store_folder(text: str) -> Path:
    """``--store DIR``: a folder name that is not empty."""
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a folder name, got an empty one")
    return Path(text)


def open_store(args: argparse.Namespace):
    """The store of ``--store`` acting for ``--user``."""
    from carebook.knowledge.store import LOCK_TIMEOUT, ProtocolStore

    return ProtocolStore(args.store, user=args.user,
                         lock_timeout=getattr(args, "wait", LOCK_TIMEOUT))


def run(args: argparse.Namespace) -> int:
    from carebook.knowledge.customise import customise
    from carebook.knowledge.questionnaire import load_answers
    from carebook.knowledge.safety import LostCallError

    store = None if args.dry_run else open_store(args)
    if store is not None:
        store.require("change")  # before any work: AccessDenied -> exit 2
    answers = load_answers(args.answers)
    unconfirmed = ""  # a dry run shows a loss of a call for help instead of refusing it
    try:
        result = customise(args.protocol, answers)
    except LostCallError as lost:
        if store is not None:
            raise
        result, unconfirmed = lost.result, str(lost)
    except PlanningFailed as failure:
        if args.json:
            print(json.dumps({"protocol": args.protocol, "version": None, "saved": False,
                              "status": "no plan", "reason": failure.summary,
                              "missing": list(failure.missing),
                              "remedies": list(failure.remedies)}, indent=2))
        print(f"carebook: {failure}", file=sys.stderr)
        return 1
    version = store.save(result) if store is not None else None
    if args.json:
        print(json.dumps({"protocol": args.protocol,
                          "version": version.number if version else None,
                          "saved": version is not None, "status": "solved",
                          "needs_confirmation": bool(unconfirmed),
                          "diff": result.diff.to_json(), "plan": result.graph.to_json()},
                         indent=2))
        return 0
    print(f"== {args.protocol}: " + (f"saved as version {version.number} by {version.user}"
                                     if version else "not saved (dry run)"))
    if unconfirmed:
        print(f"A save would be refused: {unconfirmed}")
    print(result.diff.text())
    print()
    print(result.plain())
    return 0
