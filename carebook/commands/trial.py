"""``carebook trial SCENARIO`` — a seeded batch of episodes scored like seed 001 §6.

``ramcip`` runs RAMCIP's medication-intake scenario: the POMDP decider (``--decider
pomdp``, default), the plan tree of the contingent protocol ``pddl/ramcip`` (``--decider
plan``) or Table 1's fixed script (``--decider script``), all on the same task calls in
:mod:`carebook.trials.ramcip_world` — a simulated world that carries them out.
``--recovery`` lets the skills' diagnostics catch a fault and re-runs the skill
(:mod:`carebook.trials.recovery`).  ``medication``,
``wandering`` or a protocol folder run the care protocol's plan-tree decider on the
home, with the fault file's hub faults.  Prints Table 2 (success rate, Wilson interval),
Table 3 (error categories beside the seed's) and, with ``--compare``, the paired arms.
Exit 0 whatever the success rate, 2 for bad input.  Heavy imports happen in :func:`run`.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from carebook.commands import arguments
from carebook.errors import CarebookError

HELP = "run a seeded batch of episodes with fault injection; the seed's Tables 2 and 3"
PROFILES = ("early", "middle", "late")


class TrialError(CarebookError):
    """A trial asked for something that cannot run (a decider the scenario lacks)."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scenario", help="ramcip, medication, wandering, or a protocol folder")
    parser.add_argument("--episodes", type=arguments.count(1), default=84,
                        help="episodes in the batch (default: 84, as seed 001 §6)")
    parser.add_argument("--seed", type=arguments.seed, default=0, help="seed of the batch")
    parser.add_argument("--faults", default="none",
                        help="none, paper (seed 001 Table 3) or a fault file (YAML)")
    parser.add_argument("--decider", choices=("plan", "pomdp", "script"), default=None,
                        help="ramcip: pomdp (default), plan (the plan tree of pddl/ramcip) "
                        "or script (Table 1's fixed script); the care protocols run plan")
    parser.add_argument("--world", choices=("tasks", "home"), default="tasks",
                        help="ramcip: tasks (a simulated world of task calls, fast; default) "
                        "or home (the real task layer on the pybullet home: slow, a few "
                        "episodes; pomdp or plan)")
    parser.add_argument("--recovery", action="store_true",
                        help="carebook's recovery on: diagnosed faults re-run the skill "
                        "(default: off, as the seed)")
    parser.add_argument("--compare", action="store_true",
                        help="also run the paired arms on the same seeds: plan tree and "
                        "script vs POMDP and recovery flipped (ramcip), the baseline "
                        "(a protocol at --version)")
    parser.add_argument("--version", type=arguments.count(0), default=None,
                        help="a stored customised version of the protocol")
    parser.add_argument("--store", type=Path, default=None, help="the protocol store folder")
    parser.add_argument("--profile", choices=PROFILES, default="middle",
                        help="the person's behaviour profile (default: middle)")
    parser.add_argument("--workers", type=arguments.count(1), default=1,
                        help="local processes (default: 1)")
    parser.add_argument("--dask", default=None, metavar="ADDRESS",
                        help="run on a Dask scheduler, e.g. tcp://10.0.0.5:8786")
    parser.add_argument("--json", action="store_true", help="print the trial as JSON")
    parser.add_argument("--report", type=arguments.output_path, default=None,
                        help="write the tables and figures into one HTML file")


def run(args: argparse.Namespace) -> int:
    import sys

    from carebook.trials.batch import run_trial
    from carebook.trials.episodes import RAMCIP
    from carebook.trials.faults import load_faults
    from carebook.trials.summary import compare, describe, summarise

    faults = load_faults(args.faults)
    scenario = args.scenario
    decider = args.decider or ("pomdp" if scenario == RAMCIP else "plan")
    if scenario != RAMCIP:
        if decider != "plan":
            raise TrialError("the care protocols run the plan-tree decider; the POMDP decider "
                             "and the fixed script run the ramcip scenario (carebook trial "
                             "ramcip)")
        _check_protocol(scenario, args.version, args.store)
    elif args.version is not None:
        raise TrialError("--version applies to a care protocol, not to ramcip")
    if args.world == "home" and (scenario != RAMCIP or decider == "script" or args.recovery):
        raise TrialError("--world home runs the ramcip scenario with the pomdp or the plan "
                         "decider, without --recovery (the home's skills fail on their own)")
    dask = args.dask
    if dask is not None:
        dask = _client(dask)
    progress = not args.json and sys.stderr.isatty() and args.episodes >= 20
    store = str(args.store) if args.store else None
    main = run_trial(scenario, args.episodes, args.seed, faults, decider=decider,
                     recovery=args.recovery, version=args.version, store=store,
                     profile=args.profile, workers=args.workers, dask=dask, progress=progress,
                     world=args.world)
    summary = (compare(main, faults, store=store, workers=args.workers, dask=dask,
                       progress=progress) if args.compare else summarise(main))
    if args.report is not None:
        from carebook.atomic import write_text
        from carebook.ui.trial_plots import report_html

        write_text(args.report, report_html(summary))
    if args.json:
        print(json.dumps(summary.to_json(), indent=2))
    else:
        print(describe(summary))
        if args.report is not None:
            print(f"report: {args.report}")
    return 0


def _check_protocol(scenario: str, version: int | None, store: Path | None) -> None:
    """A bad protocol or version is one error now, not a batch of crashed episodes."""
    from carebook.executive.protocol import load_protocol, protocol_file
    from carebook.home import load_layout

    load_protocol(protocol_file(scenario), load_layout("default"))
    if version:
        from carebook.knowledge.store import ProtocolStore

        ProtocolStore(store).version(scenario, version)


def _client(address: str):
    try:
        from distributed import Client
    except ImportError:
        raise TrialError("--dask needs dask.distributed: reinstall carebook") \
            from None
    try:
        return Client(address, timeout=10)
    except (OSError, TimeoutError, ValueError) as error:
        raise TrialError(f"cannot reach the Dask scheduler at {address}: {error}") from None
