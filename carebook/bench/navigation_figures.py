"""The figures of ``carebook bench navigation`` (what each one is and its target: see
:mod:`carebook.bench.navigation`), kept apart so that the command's ``--help`` loads
neither numpy nor the skills."""

from __future__ import annotations

import argparse
import json
import statistics
import time
from typing import TYPE_CHECKING

import numpy as np

from carebook.skills.navigation import dwa
from carebook.skills.navigation.astar import astar
from carebook.skills.navigation.costmap import Costmap, disc_points
from carebook.skills.navigation.door_graph import DoorGraph
from carebook.skills.navigation.door_planner import DoorAwarePlanner
from carebook.skills.navigation.dstar_lite import DStarLite
from carebook.skills.navigation.grid_graph import GridGraph, GridPath
from carebook.skills.navigation.home_geometry import door_crossings, door_lines, home_costmap
from carebook.skills.navigation.navigate import Navigator
from carebook.skills.navigation.options import LocalisationError, NavigationOptions

if TYPE_CHECKING:
    from carebook.home.layout import Door

_clock = time.process_time  #: [s] CPU time of this process (see carebook.bench.navigation)
LAYOUTS = ("default", "apartment")


def run_figures(args: argparse.Namespace) -> int:
    """Measure every figure, print them (or JSON); 1 when a path cost differs from A*'s."""
    from carebook.home import Home  # pybullet: imported only when the benchmark runs

    figures: dict[str, object] = {"seed": args.seed, "layouts": {}}
    for name in LAYOUTS:
        with Home(name, seed=args.seed) as home:
            costmap = home_costmap(home)
            doors = list(home.layout.doors.values())
            places = _places(home)
            timings, route = first_plan(costmap, places, doors)
            navigator = navigator_first_plan(home, route)
        figures["layouts"][name] = {
            "grid": list(costmap.shape), **timings, "navigator_first_plan_s": navigator,
            "replanning": replanning(costmap, route, doors, args.seed, args.insertions)}
    figures["dwa_step_ms"] = dwa_step_time(args.seed)
    if args.pairs:
        figures["success"] = {name: success_rate(name, args.seed, args.pairs)
                              for name in LAYOUTS}
        error = LocalisationError(seed=args.seed)
        figures["success_localisation_error"] = {
            name: success_rate(name, args.seed, args.pairs, error) for name in LAYOUTS}
    crowd_runs = getattr(args, "crowd_runs", 0)
    if crowd_runs:
        from carebook.bench.crowd import SCENARIOS, crowd_json

        figures["crowd"] = {n: crowd_json(n, crowd_runs, args.seed) for n in SCENARIOS}
        if getattr(args, "before", False):
            figures["crowd_before"] = {n: crowd_json(n, crowd_runs, args.seed, safety=False)
                                       for n in SCENARIOS}
    if args.json:
        print(json.dumps(figures, indent=2))
    else:
        _print(figures)
    unequal = [f"{name} {kind}" for name, f in figures["layouts"].items()
               for kind, r in f["replanning"].items() if not r["costs_equal"]]
    if unequal:  # a planner that disagrees with A* is a bug, not a figure
        print(f"path costs differ from A*'s: {', '.join(unequal)}")
        return 1
    return 0


# -- planners ---------------------------------------------------------------------------


def _places(home: object) -> list[tuple[float, float]]:
    spots = [s for name, s in home.layout.spots.items() if name != "outside"]
    return [*spots, tuple(home.layout.charging_station[:2])]


def first_plan(costmap: Costmap, places: list[tuple[float, float]], doors: list[Door]
               ) -> tuple[dict[str, float], tuple[int, int]]:
    """Graph builds and the door-aware planner's first search on the longest route
    between named places."""
    t = _clock()
    graph = GridGraph(costmap.cost, costmap.resolution)
    build = _clock() - t
    free = [costmap.cell_id(np.array(p)) for p in places if costmap.is_free(np.array(p))]
    routes = [(a, b) for a in free for b in free if a != b]
    costs = [(DStarLite(graph, a, b).plan(), (a, b)) for a, b in routes]  # the robot's paths
    # the longest route with open floor 0.5–3 m from its start (for the blobs)
    _, (start, goal) = max(((p.cost if p and _open_cells(
        costmap, p.cells, _metres(costmap, p.cells), (0.5, 3.0)) else -1.0), r)
        for p, r in costs)
    t = _clock()
    door_graph = DoorGraph(graph, door_lines(costmap, doors))
    door_build = _clock() - t
    t = _clock()
    path = DoorAwarePlanner(graph, door_graph, start, goal).plan()
    search = _clock() - t
    timings = {"graph_build_s": build, "door_graph_build_s": door_build,
               "first_plan_s": search, "first_plan_total_s": build + door_build + search,
               "route_m": graph.metres(path.cost), "gates": int(door_graph.gates.size),
               "regions": len(door_graph.regions)}
    return timings, (start, goal)


def navigator_first_plan(home: object, route: tuple[int, int]) -> float:
    """What a user pays before the robot moves: ``Navigator(home)`` (cost map, grid
    graph, door graph, free-cell look-up) and its door-aware planner's first plan on
    ``route`` — CPU seconds."""
    t = _clock()
    navigator = Navigator(home)
    DoorAwarePlanner(navigator.graph, navigator.doors, *route).plan()
    return _clock() - t


def _timed(planner: DoorAwarePlanner | DStarLite, cells: np.ndarray, costs: np.ndarray
           ) -> tuple[float, GridPath | None]:
    t = _clock()
    planner.update_costs(cells, costs)
    path = planner.plan()
    return _clock() - t, path


def _cost(path: GridPath | None) -> float | None:
    return None if path is None else path.cost


def replanning(costmap: Costmap, route: tuple[int, int], doors: list[Door], seed: int,
               insertions: int) -> dict[str, object]:
    """Median repairs of the door-aware planner and of D* Lite vs A* from scratch, for
    blobs and blocked doors (each planner on its own copy of the grid)."""
    start, goal = route
    graph = GridGraph(costmap.cost, costmap.resolution)
    planner = DoorAwarePlanner(graph, DoorGraph(graph, door_lines(costmap, doors)), start, goal)
    plain = DStarLite(GridGraph(costmap.cost, costmap.resolution), start, goal)
    base = planner.plan()
    plain.plan()
    metres = _metres(costmap, base.cells)
    inner = [d for d in doors if not d.exterior]
    out: dict[str, object] = {}
    kinds = {"blob": (0.5, 3.0), "blob_anywhere": (0.5, float(metres[-1]) - 0.5), "door": None}
    for k, (kind, span) in enumerate(kinds.items()):
        records = []
        for i in range(insertions):
            rng = np.random.default_rng([seed, i, k])
            if kind == "door":
                points, robot = _door_on_path(costmap, base.cells, metres, inner, rng)
            else:
                open_cells = _open_cells(costmap, base.cells, metres, span)
                centre = costmap.cell_centre(open_cells[int(rng.integers(len(open_cells)))])
                points = disc_points(centre, rng.uniform(0.05, 0.15), count=24)
                robot = start
            for p in (planner, plain):
                p.move_to(robot)
                p.plan()  # the robot's plan is up to date when the obstacle appears
            cells, costs = costmap.mark(points)
            if i % 2:  # each planner goes first in half the insertions (warm caches)
                t_plain, plain_path = _timed(plain, cells, costs)
                t_door, repaired = _timed(planner, cells, costs)
            else:
                t_door, repaired = _timed(planner, cells, costs)
                t_plain, plain_path = _timed(plain, cells, costs)
            t = _clock()
            fresh = astar(graph, robot, goal)
            t_astar = _clock() - t
            same = _cost(repaired) == _cost(fresh) == _cost(plain_path)
            effort = fresh.expanded if fresh else int(np.isfinite(_reach(graph, robot)).sum())
            records.append((t_door, t_plain, t_astar, same, planner.expanded, plain.expanded,
                            effort, planner.answered_by, fresh is None))
            cells, costs = costmap.clear_sensed()  # remove it again (not timed)
            planner.update_costs(cells, costs)
            plain.update_costs(cells, costs)
        t_d, t_p, t_a = (statistics.median(r[j] for r in records) for j in range(3))
        out[kind] = {"planner_ms": 1e3 * t_d, "dstar_lite_ms": 1e3 * t_p, "astar_ms": 1e3 * t_a,
                     "ratio": t_a / t_d, "dstar_lite_ratio": t_a / t_p,
                     "costs_equal": all(r[3] for r in records), "insertions": len(records),
                     "unreachable": sum(r[8] for r in records),
                     "answered_by": {who: sum(r[7] == who for r in records)
                                     for who in sorted({r[7] for r in records})},
                     "planner_expanded": statistics.median(r[4] for r in records),
                     "dstar_lite_expanded": statistics.median(r[5] for r in records),
                     "astar_expanded": statistics.median(r[6] for r in records)}
    return out


def _metres(costmap: Costmap, cells: list[int]) -> np.ndarray:
    """Distance [m] along a path of cells from its first one."""
    steps = np.hypot(*np.diff(costmap.cell_centre(cells), axis=0).T)
    return np.r_[0.0, np.cumsum(steps)]


def _open_cells(costmap: Costmap, cells: list[int], metres: np.ndarray,
                span: tuple[float, float]) -> list[int]:
    """Cells of a path ``span[0]``–``span[1]`` m from its start and 0.8 m from any wall
    or furniture: where a small new obstacle leaves room to drive round it."""
    clearance = costmap.static_distance.ravel()
    return [c for c, m in zip(cells, metres, strict=True)
            if span[0] <= m <= span[1] and clearance[c] > 0.8]


def _reach(graph: GridGraph, start: int) -> np.ndarray:
    """Costs from ``start`` to every cell it can reach (what A* expands to prove a goal
    unreachable), by Dijkstra in C."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    every = np.arange(graph.size)
    nbr, cost = graph.neighbour_ids(every), graph.edge_rows(every)
    keep = (nbr >= 0) & np.isfinite(cost)
    rows = np.repeat(every, 8).reshape(-1, 8)
    matrix = csr_matrix((cost[keep], (rows[keep], nbr[keep])), shape=(graph.size,) * 2)
    return dijkstra(matrix, indices=start)


def _door_on_path(costmap: Costmap, cells: list[int], metres: np.ndarray, doors: list[Door],
                  rng: np.random.Generator) -> tuple[np.ndarray, int]:
    """Points across a doorway the path goes through, and a robot cell before it."""
    crossings = door_crossings(doors, costmap.cell_centre(cells))
    k, door = crossings[int(rng.integers(len(crossings)))]
    (x, y), along = door.at, np.linspace(-door.width / 2 - 0.1, door.width / 2 + 0.1, 30)
    points = (np.c_[x + along, np.full(30, y)] if door.axis == "x"
              else np.c_[np.full(30, x), y + along])
    before = [i for i in range(k) if metres[k] - metres[i] > 1.0] or [0]
    return points, cells[before[int(rng.integers(len(before)))]]


# -- local planner and the skill ----------------------------------------------------------


def dwa_step_time(seed: int, points: int = 200, steps: int = 200) -> float:
    """Median time of one DW_update with ``points`` obstacle points in the window [ms]."""
    rng = np.random.default_rng(seed)
    polygon = dwa.robot_polygon(dwa.rectangle(0.6, 0.5), np.array([[0.55, 0.1], [0.6, 0.0]]))
    times = []
    for _ in range(steps):
        cloud = rng.uniform(-1.5, 1.5, (4 * points, 2))
        cloud = cloud[np.hypot(*cloud.T) > 0.7][:points]
        velocity = (float(rng.uniform(0.0, 0.5)), float(rng.uniform(-0.5, 0.5)))
        t = _clock()
        dwa.evaluate(np.zeros(3), velocity, np.array([2.0, 0.5]), cloud, polygon)
        times.append(_clock() - t)
    return 1e3 * statistics.median(times)


def success_rate(layout: str, seed: int, pairs: int,
                 error: LocalisationError | None = None) -> dict[str, object]:
    """Navigate between seeded free start/goal poses; count the outcomes (with the
    localisation ``error`` injected, if given: seed 001 §5's ±5 cm, ±2°)."""
    from carebook.home import Home

    reasons: dict[str, int] = {}
    with Home(layout, seed=seed) as home:
        navigator = Navigator(home, NavigationOptions(localisation_error=error))
        room = navigator.costmap.static_distance > 0.45
        cells = np.flatnonzero(room.ravel() & np.isfinite(navigator.costmap.cost.ravel()))
        indoors = [home.layout.room_at(*navigator.costmap.cell_centre(int(c))) != "outside"
                   for c in cells]
        cells = cells[np.array(indoors)]
        rng = np.random.default_rng(seed)
        t = time.perf_counter()
        for _ in range(pairs):
            pair = rng.choice(cells, 2, replace=False)
            start, goal = (navigator.costmap.cell_centre(int(c)) for c in pair)
            home.robot.set_base_pose(float(start[0]), float(start[1]), rng.uniform(-np.pi, np.pi))
            outcome = navigator.navigate_to((goal[0], goal[1], rng.uniform(-np.pi, np.pi)))
            why = outcome.reason  # blocked and unreachable say why (parking errors vary)
            if outcome.detail and why in {"blocked", "goal_unreachable"}:
                why = f"{why} ({outcome.detail})"
            reasons[why] = reasons.get(why, 0) + 1
        wall = time.perf_counter() - t
    return {"pairs": pairs, "succeeded": reasons.get("succeeded", 0) / pairs,
            "outcomes": dict(sorted(reasons.items())), "wall_s": wall}


def _print(f: dict) -> None:
    print(f"seed {f['seed']}; medians; ratio = A* from scratch / repair (targets ≥ 10×)")
    for name, lay in f["layouts"].items():
        print(f"{name} home {lay['grid'][0]}×{lay['grid'][1]} cells at 5 cm, "
              f"{lay['gates']} gates, {lay['regions']} regions")
        print(f"  first plan: graph {lay['graph_build_s'] * 1e3:.1f} ms + door graph "
              f"{lay['door_graph_build_s'] * 1e3:.1f} ms + search {lay['first_plan_s'] * 1e3:.1f}"
              f" ms = {lay['first_plan_total_s'] * 1e3:.1f} ms (route {lay['route_m']:.2f} m;"
              " target ≤ 200 ms)")
        print(f"  first plan as a user pays it: Navigator(home) + plan "
              f"{lay['navigator_first_plan_s'] * 1e3:.1f} ms (target ≤ 200 ms)")
        for kind, r in lay["replanning"].items():
            print(f"  replan {kind:13s}: door-aware {r['planner_ms']:6.2f} ms"
                  f"  D* Lite {r['dstar_lite_ms']:6.2f} ms  A* {r['astar_ms']:6.2f} ms"
                  f"  ratio {r['ratio']:5.1f}× (D* Lite {r['dstar_lite_ratio']:4.1f}×)"
                  f"  costs equal: {r['costs_equal']}  ({r['insertions']} insertions)")
            print(f"  {'':20s} cells expanded: door-aware {r['planner_expanded']:6.0f}"
                  f"  D* Lite {r['dstar_lite_expanded']:6.0f}  A* {r['astar_expanded']:6.0f};"
                  f" answered by {r['answered_by']}; unreachable {r['unreachable']}")
    print(f"DWA step, 200 points: {f['dwa_step_ms']:.2f} ms (target ≤ 5 ms)")
    for key, label in (("success", ""), ("success_localisation_error",
                                          " with localisation error ±5 cm, ±2°")):
        for name, s in f.get(key, {}).items():
            print(f"success {name}{label}: {s['succeeded']:.0%} of {s['pairs']} pairs "
                  f"{s['outcomes']} ({s['wall_s']:.0f} s)")
    for key, label in (("crowd", ""), ("crowd_before", " (before: no close-range safety)")):
        for name, c in f.get(key, {}).items():
            gap = "none under 5 cm" if c["min_gap"] is None else f"{c['min_gap'] * 100:.1f} cm"
            print(f"crowd {name}{label}: {c['runs']} runs, robot-caused contacts "
                  f"{c['robot_contacts']} (target 0; in {c['runs_with_robot_contact']} runs), "
                  f"person-caused {c['person_contacts']}, near misses <5 cm "
                  f"{c['near_misses']}, smallest gap {gap}, success "
                  f"{c['success_rate']:.0%} {c['outcomes']}")
