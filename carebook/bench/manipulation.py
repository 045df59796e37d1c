"""``carebook bench manipulation`` — RAMCIP's arm and grasping skills, measured (seed 001
§4.2–4.3).

Figures: the IK step time (target ≤ 0.1 ms) and pinocchio's Jacobian alone; the minimum
normalised distance to the joint limits over the same seeded reaches (table height,
shelf height, across the turntable) with the plain pseudo-inverse, the velocity metric
and the online joint-limit weighting; one compliant landing's peak and settled force
against its bound; slip detection, false-alarm rate and delay on held-out recordings;
grasp success over seeded trials from the table and from the shelf
(target ≥ 90 % each, and ≥ 90 % by the seed's own strategy for that surface: from the
shelf the drag and snap, a second run from a new IGS included, not the from-above
fallback), with how many trials reached each of the seed's grasp states
(IGS → PGS → FGS → held).  Wall-clock time is read with ``perf_counter`` here only.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from collections import Counter

import carebook
from carebook.commands import arguments

HELP = "measure the arm and the grasps: IK step, joint-limit weighting, landing, grasp success"
TARGET_IK_MS = 0.1  # [ms]
TARGET_SUCCESS = 0.9
#: The seed's grasp states (§4.3) and what marks each in a trial.
GRASP_STATES = (
    ("IGS", "initial grasp state: a reachable, collision-free hand pose chosen"),
    ("PGS", "pregrasp: the hand (table) or dominant finger (shelf) landed compliantly"),
    ("FGS", "final grasp: the measured contacts are in force closure"),
    ("held", "the box is off the surface, in the hand, after the lift"),
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print figures as JSON")
    parser.add_argument("--seed", type=arguments.seed, default=0)
    parser.add_argument("--trials", type=arguments.count(0), default=None,
                        help="grasp trials per surface (default 50)")


def _stages(result: object) -> int:
    """How many of :data:`GRASP_STATES` a grasp result reached."""
    reached = 0
    if getattr(result, "chosen", None) is not None and result.chosen.feasible:  # type: ignore
        reached = 1
        if result.landing is not None and result.landing.landed:  # type: ignore
            reached = 2
            if result.closure is not None and result.closure.closed:  # type: ignore
                reached = 3
                if result.success:  # type: ignore
                    reached = 4
    return reached


def _ik_timing(repeats: int) -> dict:
    import numpy as np

    from carebook.skills.manipulation.kinematics import arm_kinematics
    from carebook.skills.manipulation.reaches import READY
    from carebook.skills.manipulation.redundancy import IkState, ik_step

    arm = arm_kinematics()
    state = IkState(READY)
    twist = np.array([0.02, 0.01, -0.02, 0.0, 0.05, 0.0])
    steps, jac = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        ik_step(arm, state, twist, 1e-3)
        t1 = time.perf_counter()
        arm.jacobian(state.q)
        steps.append(t1 - t0)
        jac.append(time.perf_counter() - t1)
    return {"ik_step_ms": 1000 * statistics.median(steps),
            "jacobian_ms": 1000 * statistics.median(jac)}


def _grasps(seed: int, trials: int) -> dict:
    from carebook.skills.manipulation.trials import shelf_trial, table_trial

    return {surface: summarise(surface, [trial(seed + i).result for i in range(trials)])
            for surface, trial in (("table", table_trial), ("shelf", shelf_trial))}


def summarise(surface: str, results: list) -> dict:
    """The figures of grasp ``results`` from ``surface`` (``table`` or ``shelf``)."""
    n = len(results)
    stages = [_stages(r) for r in results]
    # the seed's own strategy: the table's on the table, the shelf's (any run of it) on
    # the shelf; the from-above fallback does not count there
    own = [r for r in results if r.success and r.strategy == surface]
    return {
        "trials": n,
        "success": sum(r.success for r in results) / n if n else 0.0,
        "reached": {name: int(sum(s > k for s in stages))
                    for k, (name, _) in enumerate(GRASP_STATES)},
        "failures": dict(Counter(r.reason for r in results if not r.success)),
        "succeeded_by": dict(Counter(r.strategy for r in results if r.success)),
        "by_own_strategy": len(own) / n if n else 0.0,
        "own_strategy_retried": sum(r.attempts > 1 for r in own),
        "peak_landing_force_n": max((r.landing.peak_force for r in results
                                     if r.landing is not None), default=0.0),
        "sim_seconds": sum(r.duration for r in results) / n if n else 0.0,
    }


def _landing() -> dict:
    import numpy as np

    from carebook.home import Home
    from carebook.skills.manipulation.arm_control import ArmController, manipulation_options
    from carebook.skills.manipulation.kinematics import HandPose, arm_kinematics
    from carebook.skills.manipulation.reaches import HAND_DOWN, READY

    arm = arm_kinematics()
    with Home("default", seed=0, script="quiet_evening", options=manipulation_options()) as home:
        home.robot.set_base_pose(5.0, 2.45, -np.pi / 2)
        home.robot.set_joint_positions(arm.named(READY))
        ctl = ArmController(home)
        ctl.move_to(HandPose(np.array([0.65, 0.0, 0.9]), HAND_DOWN))
        ctl.tare()
        r = ctl.land(np.array([0.0, 0.0, 1.0]), 0.2, 3.0, home.bodies["kitchen_table"])
    return {"landed": r.landed, "desired_n": r.desired_force, "bound_n": r.force_bound,
            "peak_n": r.peak_force, "settled_n": r.settled_force, "duration_s": r.duration}


def _slip(seed: int) -> dict:
    from carebook.skills.manipulation.slippage import SlipDetector, evaluate, load_recordings

    recordings = load_recordings(carebook.asset_path("manipulation", "slip_recordings.npz"))
    train, held_out = recordings[::2], recordings[1::2]
    f = evaluate(SlipDetector(seed=seed).fit(train), held_out)
    return {"train_recordings": len(train), "held_out_recordings": len(held_out),
            "events": f.events, "detection_rate": f.detection_rate,
            "false_alarm_rate": f.false_alarm_rate, "mean_delay_s": f.mean_delay}


def measure(seed: int = 0, trials: int | None = None) -> dict:
    """Run the measurements and return the figures."""
    from carebook.skills.manipulation.reaches import compare_weighting

    small = carebook.running_as_test()
    trials = (2 if small else 50) if trials is None else trials
    figures: dict = {"seed": seed, **_ik_timing(200 if small else 5000)}
    comparison = compare_weighting(seed, 3 if small else 10)
    figures["limit_distance"] = {
        family: {name: {"reached": fam[family].reached, "mean": fam[family].mean_min_distance,
                        "worst": fam[family].worst_min_distance}
                 for name, fam in comparison.figures.items()}
        for family in ("table", "shelf", "across")}
    figures["landing"] = _landing()
    figures["slip"] = _slip(seed)
    figures["grasp"] = _grasps(seed, trials)
    figures["grasp_states"] = dict(GRASP_STATES)
    figures["meets_targets"] = bool(
        figures["ik_step_ms"] <= TARGET_IK_MS
        and all(g["success"] >= TARGET_SUCCESS and g["by_own_strategy"] >= TARGET_SUCCESS
                for g in figures["grasp"].values()))
    return figures


def run(args: argparse.Namespace) -> int:
    figures = measure(args.seed, args.trials)
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    print(f"IK step (weighted, damped)  {figures['ik_step_ms'] * 1000:8.1f} µs"
          f"   (target <= {TARGET_IK_MS * 1000:.0f} µs; Jacobian alone "
          f"{figures['jacobian_ms'] * 1000:.1f} µs)")
    print("min normalised distance to the joint limits over seeded reaches (mean / worst,"
          " reached):")
    print(f"  {'family':<8} {'plain W=I':>22} {'metric W0':>22} {'weighted W0·w(q,q̇)':>22}")
    for family, row in figures["limit_distance"].items():
        cells = [f"{v['mean']:.3f} / {v['worst']:.3f} {v['reached']:4.0%}" for v in row.values()]
        print(f"  {family:<8} " + " ".join(f"{c:>22}" for c in cells))
    land = figures["landing"]
    print(f"compliant landing: peak {land['peak_n']:.2f} N, settled {land['settled_n']:.2f} N"
          f" (F_d {land['desired_n']:.1f} N, bound |F_d| + F_max = {land['bound_n']:.1f} N)")
    slip = figures["slip"]
    print(f"slip detection on {slip['held_out_recordings']} held-out recordings: "
          f"{slip['detection_rate']:.0%} of {slip['events']} slips within 0.3 s, mean delay "
          f"{slip['mean_delay_s'] * 1000:.0f} ms, false alarms {slip['false_alarm_rate']:.1%}"
          " of quiet windows")
    print("grasp states (seed §4.3):")
    for name, meaning in GRASP_STATES:
        print(f"  {name:<5} {meaning}")
    for surface, g in figures["grasp"].items():
        reached = "  ".join(f"{k} {v}/{g['trials']}" for k, v in g["reached"].items())
        print(f"grasp from the {surface:<5} success {g['success']:6.1%}"
              f" (target >= {TARGET_SUCCESS:.0%})   {reached}")
        print(f"    by the seed's own {surface} strategy {g['by_own_strategy']:6.1%}"
              f" (target >= {TARGET_SUCCESS:.0%})" + (f", {g['own_strategy_retried']} of them"
                                                      " from a second IGS"
                                                      if g["own_strategy_retried"] else ""))
        for strategy, n in g["succeeded_by"].items():
            print(f"    {n:3d} x held by: {strategy}")
        for reason, n in g["failures"].items():
            print(f"    {n:3d} x {reason}")
    print("targets met" if figures["meets_targets"] else "TARGETS NOT MET")
    return 0
