"""``carebook run ramcip`` — RAMCIP's medication-intake pipeline on the robot (seed 001
§5–6): the schedule triggers, the POMDP decides, the tasks run in the simulated home, and
the verdict (``medication taken: yes, belief 0.97``) is printed beside the ground truth.

``--decider plan`` runs the plan tree of ``pddl/ramcip`` (the same scenario as a
contingent protocol, the same task calls) on the same evening.  ``--json`` prints the
episode with ``"belief"`` and ``"truth"``; ``--log`` writes the
JSON-lines episode log (a ``belief`` event after each observation).  Exit 0 for any
verdict, 2 for bad input.  Heavy imports happen inside :func:`run_ramcip_command`.
"""

from __future__ import annotations

import argparse
import json

from carebook.errors import CarebookError

#: options of ``carebook run`` that mean nothing for the RAMCIP pipeline
NOT_FOR_RAMCIP = ("version", "store", "html", "outbox")


def run_ramcip_command(args: argparse.Namespace) -> int:
    """Run one RAMCIP episode from ``carebook run ramcip``'s arguments and print it."""
    given = [f"--{n}" for n in NOT_FOR_RAMCIP if getattr(args, n, None) is not None]
    if given:
        raise CarebookError(f"carebook run ramcip does not take {', '.join(given)}")
    from carebook.executive.ramcip import run_ramcip

    result = run_ramcip(seed=args.seed, profile=args.profile, script=args.script,
                        decider=args.decider or "pomdp", layout=args.layout,
                        start=args.start, log=args.log)
    if args.json:
        print(json.dumps(result.to_json(), indent=2))
    else:
        print(result.plain())
        if args.log is not None:
            print(f"episode log: {args.log}")
    return 0
