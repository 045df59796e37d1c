"""``carebook bench parking`` — parking that keeps the object in view and the person fallbacks.

Figures (seed 001 §4.1.1, issue 18): for every surface of both homes with small objects
on it, the farthest object's distance from the chosen surface pose (target: within the
detector's 1.5 m); over seeded person poses drawn where a person can stand (facing any
way, corners and walls included), the share that the seed's ring in front of the person
serves, the share of each fallback (wider ring, side approach, ask to turn) and the
share that still has no parking pose (target 0).  Selection only, nothing is driven.
"""

from __future__ import annotations

import argparse
import json

import carebook
from carebook.commands import arguments

HELP = "parking: objects within detection range, person fallbacks over seeded poses"
DETECTION_RANGE = 1.5  # [m] seed 001 §4.1.1


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print figures as JSON")
    parser.add_argument("--seed", type=arguments.seed, default=0)
    parser.add_argument("--poses", type=arguments.count(1), default=None,
                        help="seeded person poses per home (default 400)")


def measure(seed: int = 0, poses: int | None = None) -> dict:
    """Run the measurements and return the figures."""
    import numpy as np

    from carebook.home import Home
    from carebook.skills.navigation.navigate import Navigator
    from carebook.skills.navigation.parking_survey import survey_person_parking
    from carebook.skills.navigation.targets import surface_target

    poses = poses or (30 if carebook.running_as_test() else 400)
    figures: dict = {"seed": seed, "poses": poses, "surfaces": {}, "person": {}}
    for layout in ("default", "apartment"):
        with Home(layout, seed=seed) as home:
            navigator = Navigator(home)
            for surface in home.layout.furniture:
                names = home.semantic_map.objects_on(surface)
                if not names:
                    continue
                chosen = navigator.parking_for(surface_target(home, surface)).chosen
                far = (max(float(np.hypot(*(home.object_position(n)[:2] - chosen.xy)))
                           for n in names) if chosen else None)
                figures["surfaces"][f"{layout}/{surface}"] = {"objects": names,
                                                              "farthest_m": far}
            survey = survey_person_parking(navigator, poses, seed)
            figures["person"][layout] = {k: survey.share(k) for k in survey.used}
    figures["meets_targets"] = bool(
        all(s["farthest_m"] is not None and s["farthest_m"] <= DETECTION_RANGE
            for s in figures["surfaces"].values())
        and all(p["none"] == 0 for p in figures["person"].values()))
    return figures


def run(args: argparse.Namespace) -> int:
    figures = measure(args.seed, args.poses)
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    print(f"surface parking: farthest object from the chosen pose "
          f"(target <= {DETECTION_RANGE} m)")
    for name, s in figures["surfaces"].items():
        far = "no pose" if s["farthest_m"] is None else f"{s['farthest_m']:.2f} m"
        print(f"  {name:<26} {', '.join(s['objects']):<18} {far}")
    print(f"person parking over {figures['poses']} seeded poses per home "
          f"(share of poses; 'none': no pose fits, target 0)")
    for layout, shares in figures["person"].items():
        print(f"  {layout:<10} " + "  ".join(f"{k} {v * 100:5.1f} %" for k, v in shares.items()))
    print("targets met" if figures["meets_targets"] else "TARGETS NOT MET")
    return 0
