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

from carebook.knowledge.access import Role, require
from carebook.knowledge.errors import PlanningFailed
from carebook.resources import PROTOCOLS

HELP = "customise a care protocol from a caregiver's answers; save it as a new version"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("protocol", choices=PROTOCOLS, help="the care protocol")
    parser.add_argument("--answers", type=Path, required=True, metavar="ANSWERS.yaml",
                        help="the caregiver's answers (question id -> answer)")
    add_store_arguments(parser, default_role="write")
    parser.add_argument("--json", action="store_true",
                        help="print the version, diff and plan as JSON")
    parser.add_argument("--dry-run", action="store_true",
                        help="show the result without saving a version")


def add_store_arguments(parser: argparse.ArgumentParser, default_role: str) -> None:
    """``--store DIR`` and ``--role ROLE``, shared with ``carebook protocols``."""
    parser.add_argument("--store", type=Path, metavar="DIR",
                        help="the protocol store (default: your user data folder)")
    parser.add_argument("--role", choices=[r.value for r in Role], default=default_role,
                        help=f"your access role (default {default_role})")


def run(args: argparse.Namespace) -> int:
    from carebook.knowledge.customise import customise
    from carebook.knowledge.questionnaire import load_answers
    from carebook.knowledge.store import ProtocolStore

    if not args.dry_run:
        require(args.role, "change")  # before any work: AccessDenied -> exit 2
    answers = load_answers(args.answers)
    try:
        result = customise(args.protocol, answers)
    except PlanningFailed as failure:
        print(f"carebook: {failure}", file=sys.stderr)
        return 1
    version = None
    if not args.dry_run:
        version = ProtocolStore(args.store).save(result, args.role)
    if args.json:
        print(json.dumps({"protocol": args.protocol,
                          "version": version.number if version else None,
                          "diff": result.diff.to_json(), "plan": result.graph.to_json()},
                         indent=2))
        return 0
    print(f"== {args.protocol}: " + (f"saved as version {version.number}" if version
                                     else "not saved (dry run)"))
    print(result.diff.text())
    print()
    print(result.plain())
    return 0
