"""``carebook bench home`` — how fast the simulated home builds, steps and renders.

Figures: build time per layout (target ≤ 1 s), simulation steps per second with the
robot driving and the person walking (target ≥ 1,000), the same number of bare
``pybullet.stepSimulation`` calls on the same world and the ratio of the two (target: a
home step within 1.5× a bare physics step), laser scan time and RGB-D camera frame
time (TinyRenderer, DIRECT mode).  Steps are timed in this process's CPU time
(``process_time``: the machine may be shared); the other figures in wall-clock time
(``perf_counter``).  The simulation itself never reads either.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from collections.abc import Callable

import carebook
from carebook.commands import arguments

HELP = "time the simulated home: build, steps/s with robot and person moving, camera frame"
TARGET_BUILD = 1.0  # [s]
TARGET_STEPS = 1000.0  # [steps/s] of CPU time
TARGET_RATIO = 1.5  # a home step / a bare physics step of the same world (CPU time)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print figures as JSON")
    parser.add_argument("--seed", type=arguments.seed, default=0)
    parser.add_argument("--steps", type=arguments.count(1), default=None,
                        help="simulation steps to time")


def measure(seed: int = 0, steps: int | None = None) -> dict:
    """Run the measurements and return the figures."""
    from carebook.home import Home

    small = carebook.running_as_test()
    steps = steps or (300 if small else 5000)
    figures: dict = {"seed": seed, "build_s": {}}
    for layout in ("default", "apartment"):
        times = []
        for _ in range(1 if small else 3):
            t0 = time.perf_counter()
            Home(layout, seed=seed).close()
            times.append(time.perf_counter() - t0)
        figures["build_s"][layout] = min(times)
    with Home("default", seed=seed, script="quiet_evening") as home:
        spots = ["medication_spot", "front_door_inside", "bed_side", "sofa_seat"]
        home.person.intentions.clear()
        home.robot.set_base_pose(1.5, 2.0, 0.0)
        home.robot.drive(0.3, 0.4)  # a circle in the hall
        home.robot.set_joint_positions({"turntable_joint": 1.5, "elevation_joint": 0.4},
                                       teleport=False)
        t0, k, swing = time.process_time(), 0, 1.5
        for i in range(steps):
            if not home.person.busy:
                home.person.start(f"visit:{spots[k % len(spots)]}")
                k += 1
            if i % 100 == 50:
                swing = -swing
                home.robot.set_joint_positions({"turntable_joint": swing}, teleport=False)
            home.step()
        elapsed = time.process_time() - t0
        figures["steps_per_s"] = steps / elapsed
        figures["sim_seconds_per_s"] = steps * home.options.dt / elapsed
        figures["person_walks"] = k
        figures["raw_steps_per_s"] = steps / _raw_physics(home, steps)
        figures["step_ratio"] = figures["raw_steps_per_s"] / figures["steps_per_s"]
        figures["camera_frame_ms"] = _median_ms(lambda: home.robot.camera_image(home.clock.now),
                                                3 if small else 10)
        figures["camera_size"] = [home.robot.options.camera_width,
                                  home.robot.options.camera_height]
        figures["laser_scan_ms"] = _median_ms(lambda: home.robot.laser_scan(home.clock.now),
                                              10 if small else 100)
    with Home("default", seed=seed, start="19:00", behaviour="late") as home:
        t0 = time.perf_counter()
        home.advance(4 * 3600)  # a drawn evening: doses, bedtime, maybe the door
        figures["evening_4h_s"] = time.perf_counter() - t0
        figures["evening_events"] = len(home.hub.events)
    figures["meets_targets"] = bool(max(figures["build_s"].values()) <= TARGET_BUILD
                                    and figures["steps_per_s"] >= TARGET_STEPS
                                    and figures["step_ratio"] <= TARGET_RATIO)
    return figures


def _raw_physics(home: object, steps: int) -> float:
    """CPU seconds of ``steps`` bare physics steps on the home's own world
    (:func:`carebook.home.physics.bare_physics_steps`): what a home step costs at least."""
    from carebook.home.physics import bare_physics_steps

    t0 = time.process_time()
    bare_physics_steps(home, steps)
    return time.process_time() - t0


def _median_ms(call: Callable[[], object], repeats: int) -> float:
    """Median wall-clock time of ``call()`` over ``repeats`` calls [ms]."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        call()
        times.append(time.perf_counter() - t0)
    return 1000 * statistics.median(times)


def run(args: argparse.Namespace) -> int:
    figures = measure(args.seed, args.steps)
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    for layout, seconds in figures["build_s"].items():
        print(f"build {layout:<10} {seconds * 1000:8.1f} ms   (target <= {TARGET_BUILD:.0f} s)")
    print(f"steps/s (robot + person moving) {figures['steps_per_s']:8.0f}"
          f"   (target >= {TARGET_STEPS:.0f}; {figures['sim_seconds_per_s']:.0f}x real time)")
    print(f"bare physics steps/s            {figures['raw_steps_per_s']:8.0f}"
          f"   (a home step costs {figures['step_ratio']:.2f}x one; target <= {TARGET_RATIO})")
    w, h = figures["camera_size"]
    print(f"camera frame {w}x{h}        {figures['camera_frame_ms']:8.1f} ms")
    print(f"laser scan (360 rays)           {figures['laser_scan_ms']:8.2f} ms")
    print(f"a 4 h evening (late stage)      {figures['evening_4h_s'] * 1000:8.1f} ms"
          f"   ({figures['evening_events']} sensor events)")
    print("targets met" if figures["meets_targets"] else "TARGETS NOT MET")
    return 0
