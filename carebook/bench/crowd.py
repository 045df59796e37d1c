"""Seeded crowd scenarios for ``carebook bench navigation``: never drive into a person.

Two scenarios in the ``corridor`` home (``assets/homes/corridor.yaml``: a corridor
1.2 m wide between its walls, a living room and a bedroom off it), each run from one
seed (issue 18, item 6):

* **crowded corridor** — the robot drives the corridor's length (7.6 m) while five
  people (:class:`~carebook.home.passersby.Passerby`) walk it back and forth, each in
  its own lane (0.35–0.95 m from the south wall), from a seeded place, in a seeded
  direction, at a seeded speed in 0–1 m/s;
* **person in a doorway** — the robot drives from the corridor through the living
  room's doorway (0.9 m) into the room while a person stands in the doorway for 0–5 s
  and then walks on — into the room, or out along the corridor either way — at
  0–1 m/s.

Every contact between the robot's body and a person's is detected by pybullet and
logged by the home's :class:`~carebook.home.contacts.ContactMonitor`, which says who was
moving towards whom.  A run reports the robot-caused contacts (target 0), the
person-caused ones, the near misses (closest approach under 5 cm without touching), the
smallest gap and whether the navigation succeeded.  ``safety=False`` runs the same
seeds as the navigation stood before issue 18 (laser only, no clearance, no hard stop,
no predicted motion, people who do not give way) — the *before* of the figures.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
from dataclasses import asdict, dataclass, fields, replace

import numpy as np

from carebook.home import Home
from carebook.home.give_way import GiveWay, GiveWayOptions
from carebook.home.passersby import add_passerby
from carebook.skills.navigation.dwa import DwaOptions
from carebook.skills.navigation.navigate import Navigator
from carebook.skills.navigation.options import NavigationOptions

SCENARIOS = ("corridor", "doorway")
LAYOUT = "corridor"
WALL_Y = (0.05, 1.25)  # [m] the corridor's clear width lies between these (1.2 m)
NOT_GIVING_WAY = GiveWayOptions(keep=-math.inf)  # walks straight through the robot
PATIENCE = 30.0  # [s] among people a cut path reopens: wait this long before "blocked"
TIMEOUT = 180.0  # [s] simulated time per run


@dataclass(frozen=True)
class CrowdRun:
    """One seeded run of a scenario."""

    scenario: str
    seed: int
    reason: str  # the navigation's outcome
    duration: float  # [s] simulated
    robot_contacts: int  # contacts while the robot moved towards the person
    person_contacts: int  # contacts while only the person moved towards the robot
    near_misses: int  # encounters under 5 cm that did not touch
    min_gap: float  # [m] smallest robot-person gap seen (inf: none within 5 cm)
    hard_stops: int  # control periods with something inside the stop margin

    @property
    def succeeded(self) -> bool:
        return self.reason == "succeeded"


@dataclass(frozen=True)
class CrowdFigures:
    """A scenario over many seeds."""

    scenario: str
    safety: bool
    runs: int
    success_rate: float  # [-]
    robot_contacts: int  # summed over the runs (target 0)
    runs_with_robot_contact: int
    person_contacts: int
    near_misses: int
    min_gap: float  # [m] smallest gap over all runs
    median_duration: float  # [s] simulated, of the successful runs
    outcomes: dict  # reason -> runs


def navigation_options(safety: bool = True) -> NavigationOptions:
    """The navigate skill's options with (default) or without issue 18's safety."""
    crowd = NavigationOptions(blocked_patience=PATIENCE, timeout=TIMEOUT)
    if safety:
        return crowd
    before = replace(DwaOptions(), clearance=0.0, stop_margin=-1.0)
    return replace(crowd, dwa=before, close_range_sensing=False, predict_people=False,
                   queue_distance=math.inf)


def run_scenario(scenario: str, seed: int, safety: bool = True) -> CrowdRun:
    """One run of ``scenario`` (``"corridor"`` or ``"doorway"``) from ``seed``.

    Raises
    ------
    ValueError
        For a scenario not in :data:`SCENARIOS`.
    """
    if scenario not in SCENARIOS:
        raise ValueError(f"unknown scenario {scenario!r}; choose from {list(SCENARIOS)}")
    rng = np.random.default_rng([seed, SCENARIOS.index(scenario)])
    give_way = None if safety else NOT_GIVING_WAY
    with Home(LAYOUT, seed=seed, script=[]) as home:
        if not safety:
            home.person.give_way = GiveWay(home, NOT_GIVING_WAY)
        if scenario == "corridor":
            start, goal = (0.7, 0.65, 0.0), (8.3, 0.65, 0.0)
            for i in range(5):
                lane = float(rng.uniform(0.35, 0.95))
                x0 = float(rng.uniform(1.8, 8.2))
                ends = [(0.4, lane), (8.6, lane)]
                if rng.random() < 0.5:
                    ends.reverse()
                add_passerby(home, f"walker_{i}", ends, float(rng.uniform(0.0, 1.0)),
                             give_way, start=(x0, lane))
        else:
            start, goal = (0.9, 0.65, 0.0), (2.5, 3.0, math.pi / 2)
            at = (2.5 + float(rng.uniform(-0.2, 0.2)), 1.3 + float(rng.uniform(-0.25, 0.25)))
            way = int(rng.integers(3))
            route = ([(2.5, 3.6), (3.8, 3.6)] if way == 0
                     else [(2.5, 0.65), (0.4 if way == 1 else 8.6, 0.65)])
            add_passerby(home, "in_doorway", route, float(rng.uniform(0.0, 1.0)), give_way,
                         start=at, leave_at=home.clock.now + float(rng.uniform(0.0, 5.0)))
        home.robot.set_base_pose(*start)
        outcome = Navigator(home, navigation_options(safety)).navigate_to(goal)
        events = home.contacts.events()
    contacts = [e for e in events if e.kind == "contact"]
    return CrowdRun(scenario, seed, outcome.reason, outcome.duration,
                    sum(e.cause == "robot" for e in contacts),
                    sum(e.cause == "person" for e in contacts),
                    sum(e.kind == "near_miss" for e in events),
                    min((e.gap for e in events), default=math.inf), outcome.hard_stops)


def crowd_figures(scenario: str, runs: int, seed: int = 0, safety: bool = True
                  ) -> CrowdFigures:
    """``runs`` seeded runs of ``scenario`` (seeds ``seed, seed + 1, ...``), summed up."""
    return summarise(scenario, safety,
                     [run_scenario(scenario, seed + k, safety) for k in range(runs)])


def summarise(scenario: str, safety: bool, done: list[CrowdRun]) -> CrowdFigures:
    """The figures of a scenario over the runs ``done`` (e.g. seed ranges run apart)."""
    runs = len(done)
    outcomes: dict[str, int] = {}
    for r in done:
        outcomes[r.reason] = outcomes.get(r.reason, 0) + 1
    ok = [r.duration for r in done if r.succeeded]
    return CrowdFigures(
        scenario, safety, runs, sum(r.succeeded for r in done) / max(runs, 1),
        sum(r.robot_contacts for r in done), sum(r.robot_contacts > 0 for r in done),
        sum(r.person_contacts for r in done), sum(r.near_misses for r in done),
        min((r.min_gap for r in done), default=math.inf),
        statistics.median(ok) if ok else math.nan, dict(sorted(outcomes.items())))


def crowd_json(scenario: str, runs: int, seed: int = 0, safety: bool = True) -> dict:
    """:func:`crowd_figures` as JSON-ready data (no infinities: ``None`` for none)."""
    return _finite(asdict(crowd_figures(scenario, runs, seed, safety)))


def _finite(data: dict) -> dict:
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in data.items()}


def main(argv: list[str] | None = None) -> int:
    """``python -m carebook.bench.crowd SCENARIO --runs N --seed S [--before]``: one JSON
    line per run as it finishes (so a long batch can be split over seed ranges and
    stopped at any time), then the scenario's figures; ``--summarise FILE ...`` sums up
    the run lines of earlier batches instead."""
    parser = argparse.ArgumentParser(prog="python -m carebook.bench.crowd",
                                     description=main.__doc__)
    parser.add_argument("scenario", choices=SCENARIOS)
    parser.add_argument("--runs", type=int, default=100, help="seeded runs (default 100)")
    parser.add_argument("--seed", type=int, default=0, help="first seed (default 0)")
    parser.add_argument("--before", action="store_true",
                        help="without the close-range safety (people do not give way)")
    parser.add_argument("--summarise", nargs="+", metavar="FILE",
                        help="JSON-lines files of runs to sum up (no runs are made)")
    args = parser.parse_args(argv)
    safety = not args.before
    if args.summarise:
        names = {f.name for f in fields(CrowdRun)}
        done = []
        for name in args.summarise:
            try:
                with open(name, encoding="utf-8") as lines:
                    rows = [json.loads(line) for line in lines if line.strip()]
            except (OSError, ValueError) as err:
                parser.error(f"cannot read runs from {name}: {err}")
            done += [CrowdRun(**{k: (math.inf if v is None and k == "min_gap" else v)
                                 for k, v in row.items() if k in names})
                     for row in rows if row.get("scenario") == args.scenario
                     and row.get("safety", safety) == safety]
    else:
        done = []
        for seed in range(args.seed, args.seed + args.runs):
            done.append(run_scenario(args.scenario, seed, safety))
            print(json.dumps({**_finite(asdict(done[-1])), "safety": safety}), flush=True)
    print(json.dumps(_finite(asdict(summarise(args.scenario, safety, done)))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
