"""``carebook bench navigation`` — the door-aware planner vs D* Lite vs A*, DWA speed,
success in both homes.

Figures (seed 001 §4.1; issue 17's targets in brackets), for the default home and the
apartment:

* **first plan**: building the grid graph and the door graph at 5 cm, making the
  door-aware planner (the goal's tree) and its first search, on the longest route
  between the home's named places (≤ 0.2 s);
* **replanning**: the robot on that route; a new obstacle appears and the door-aware
  planner repairs its plan (edge updates + search + path) while plain D* Lite repairs its
  own and A* plans from scratch, all on the same updated grid.  Medians over
  ``--insertions`` seeded insertions of each kind, with the three path costs checked
  equal (ratio ≥ 10× for *blob* and *door*):

  - *blob*: a small obstacle (5–15 cm radius) on the path 0.5–3 m ahead of the robot,
    where its laser first shows a new obstacle, away from walls;
  - *blob anywhere*: the same anywhere along the path (reported, no target);
  - *door*: a doorway on the path becomes blocked (a person standing in it, a closed
    door), seen from a seeded point of the path before it.  In the default home the
    rooms form a ring and the robot goes round; the apartment's rooms form a tree, so
    a blocked door on the route cuts it and every planner must prove the goal
    unreachable (A* by exhausting the cells it can still reach);

* **DWA step** with 200 obstacle points in the local window (≤ 5 ms);
* **success rate** of the navigate skill over seeded start/goal pairs in both layouts,
  without and with the localisation error of seed 001 §5 (±5 cm lateral, ±2°) injected;
* **crowd** (issue 18; :mod:`carebook.bench.crowd`): ``--crowd-runs`` seeded runs of a
  crowded 1.2 m corridor (five people walking at 0–1 m/s) and of a person in a doorway —
  robot-caused contacts (target 0), person-caused contacts, near misses under 5 cm,
  the smallest gap and the success rate; ``--before`` adds the same seeds without the
  close-range safety (laser only, no clearance, no hard stop, no predicted motion,
  people who do not give way).

Times are medians of this process's CPU time (``time.process_time``: the machine may be
shared, and wall-clock time would count the other programs' turns); everything else is
seeded.  The
cells each planner expanded are reported beside the times, because they explain them:
after a blob D* Lite (which the door-aware planner runs while the doorways are as built)
expands ~16 cells where A* expands ~4,000; after a blocked doorway D* Lite raises ~900
cells and is only ~3× faster than A*, while the door graph answers by look-ups in its
gate trees, settling no cells at all unless a gate-to-gate path brushed the doorway.
"""

from __future__ import annotations

import argparse

from carebook.commands import arguments

HELP = ("door-aware planner and D* Lite replanning vs A*, first-plan and DWA step times, "
        "navigation success rates")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print the figures as JSON")
    parser.add_argument("--seed", type=arguments.seed, default=0, help="seed of every random draw")
    parser.add_argument("--insertions", type=arguments.count(1), default=50,
                        help="obstacles per kind and layout")
    parser.add_argument("--pairs", type=arguments.count(0), default=100,
                        help="start/goal pairs per layout for the success rate (0: skip)")
    parser.add_argument("--crowd-runs", type=arguments.count(0), default=100,
                        help="seeded runs per crowd scenario (corridor, doorway; 0: skip)")
    parser.add_argument("--before", action="store_true",
                        help="also run the crowd scenarios without the close-range safety")


def run(args: argparse.Namespace) -> int:
    # numpy, the home and the skills load only when the benchmark runs (fast --help)
    from carebook.bench.navigation_figures import run_figures

    return run_figures(args)
