"""Tasks that handle the pill box: fetch it, bring it to the table, return it to the shelf
(seed 001 §5.2, the task planner's manipulation tasks over §4.1–4.3).

Each task is a plain function ``(home, navigator, ...) -> Outcome``: it parks with the
two-step parking of §4.1.1 (``Navigator.approach_for_grasp`` / ``approach_for_release``)
and runs the grasp or release skills of :mod:`carebook.skills.manipulation`.  The
outcome's symbol is what a decider branches on; its reason says what happened in a
sentence; ``detail`` carries the figures for the episode log.  The home must run the
arm as motors (:func:`carebook.skills.manipulation.arm_control.manipulation_options`).
"""

from __future__ import annotations

import numpy as np

from carebook.home import Home
from carebook.skills.manipulation.arm_control import ArmController, driving_step
from carebook.skills.manipulation.grasp_states import Surface, observed_box, surface_of
from carebook.skills.manipulation.grasping import grasp_from_table, release_on_surface
from carebook.skills.manipulation.hand import TABLE_OPEN
from carebook.skills.manipulation.kinematics import HandPose
from carebook.skills.manipulation.reaches import READY
from carebook.skills.manipulation.redundancy import reach
from carebook.skills.manipulation.shelf_grasp import grasp_from_shelf, tuck_for_shelf
from carebook.skills.manipulation.shelf_release import holds_by_shelf_grip, release_shelf_grip
from carebook.skills.navigation.navigate import Navigator
from carebook.skills.navigation.parking import largest_clear_spot
from carebook.tasks.contract import Outcome
from carebook.tasks.docking import PILL_BOX, dock

NEAR = 1.0  # [m] a release spot this close needs no navigation, only docking
SHELF_STANDOFF = 0.55  # [m] base to the shelf's edge for the high-shelf grasp
#: [m] base to the edge where a box held by the shelf grasp is set down (the hand's grasp
#: frame then ~0.58 m ahead, the pushed box ~0.75 m: within the arm's reach)
SHELF_RELEASE_STANDOFF = 0.64
#: [m] base frame: where the hand carries an object while driving, first reachable
#: one (above the 0.27 m base disc, so the arm adds nothing to the footprint navigation
#: keeps clear), the hand keeping the grasp's orientation
TUCK = np.array([0.35, 0.0, 1.2])  # [m] the hand close to the chest, base frame
CARRY = (np.array([0.15, 0.0, 1.4]), np.array([0.2, 0.0, 1.6]), TUCK)


def _square_up(home: Home, navigator: Navigator, surface: Surface,
               xy: np.ndarray | None = None, standoff: float = SHELF_STANDOFF,
               symbol: str = "pill_box_not_fetched") -> Outcome | None:
    """Park ``standoff`` in front of the edge of ``surface`` nearest ``xy`` (default the
    pill box), facing it (as the shelf grasp trials do): the two-step parking leaves the
    robot wherever the map had room, often at a slant, where the hand cannot face the
    box's end square on."""
    xy = home.object_position(PILL_BOX)[:2] if xy is None else np.asarray(xy, float)
    s_l, d = surface.nearest_edge(xy, np.array(home.robot.base_pose()[:2]))
    goal = xy + (d + standoff) * s_l[:2]
    with driving_step(home):
        parked = navigator.navigate_to((*goal, float(np.arctan2(-s_l[1], -s_l[0]))))
    if parked.succeeded:
        return None
    return Outcome(symbol, "the robot could not park square in front of "
                   f"the {surface.name}: {parked.reason}", {"navigation": parked.reason})


def _ready(home: Home) -> ArmController:
    """The arm in its ready posture (fingers open), for a grasp or a release."""
    ctl = ArmController(home)
    if home.robot.held is None:
        home.robot.set_joint_positions({**ctl.arm.named(READY), **TABLE_OPEN}, teleport=False)
        for _ in range(int(1.0 / home.options.dt)):
            home.step()
        ctl = ArmController(home)
    return ctl


def _parked(outcomes: list, symbol: str, what: str) -> Outcome | None:
    last = outcomes[-1]
    if last.succeeded:
        return None
    return Outcome(symbol, f"the robot could not park {what}: {last.reason}",
                   {"navigation": last.reason, "detail": last.detail})


def fetch_pill_box(home: Home, navigator: Navigator) -> Outcome:
    """Go to wherever the semantic map says the pill box is and pick it up: the high
    shelf strategy from a shelf, the table strategy from anything else (§4.3)."""
    surface = home.semantic_map.where_is(PILL_BOX).parent
    if surface is None:
        return Outcome("pill_box_not_fetched", "the pill box is not on any surface")
    with driving_step(home):
        parked = navigator.approach_for_grasp(surface, PILL_BOX)
    failed = _parked(parked, "pill_box_not_fetched",
                     f"within reach of the pill box on the {surface}")
    if failed:
        return failed
    s = surface_of(home, surface)
    shelf = home.semantic_map.large_objects[surface].label == "shelf"
    if shelf:  # the high-shelf strategy works square to the edge nearest the box
        failed = _square_up(home, navigator, s)
        if failed:
            return failed
    else:
        dock(home, home.object_position(PILL_BOX)[:2])
    if shelf:  # straight to the tucked hand: the ready posture would sweep the shelf
        ctl = ArmController(home)
        tuck_for_shelf(ctl)
    else:
        ctl = _ready(home)
    box = observed_box(home, PILL_BOX)
    result = (grasp_from_shelf if shelf else grasp_from_table)(ctl, PILL_BOX, box, s)
    detail = {"surface": surface, "strategy": result.strategy, "lifted_m": result.lifted,
              "grasp_s": result.duration}
    if result.success:
        return Outcome("pill_box_fetched", f"the robot holds the pill box from the {surface}",
                       detail)
    return Outcome("pill_box_not_fetched", f"the grasp from the {surface} failed: "
                   f"{result.reason}", detail)


def release_spot(home: Home, surface: str) -> np.ndarray:
    """The largest clear spot (x, y) on ``surface`` (§4.1.1), the pill box aside."""
    outline = np.array(home.layout.furniture[surface].footprint())
    names = [n for n in home.semantic_map.objects_on(surface) if n != PILL_BOX]
    objects = np.array([home.object_position(n)[:2] for n in names]).reshape(-1, 2)
    return largest_clear_spot(outline, objects)


def carry_pill_box(home: Home, navigator: Navigator, surface: str) -> Outcome:
    """Drive the held pill box to the parking pose for a release on ``surface``
    (``approach_for_release``, §4.1.1), the hand pulled in over the base: at the home's
    50 ms step with the arm held kinematically, the box on the grasp constraint
    (:func:`~carebook.skills.manipulation.arm_control.driving_step`).  Outcomes
    ``pill_box_carried`` / ``pill_box_not_carried``."""
    if home.robot.held != home.bodies[PILL_BOX]:
        return Outcome("pill_box_not_carried", "the robot is not holding the pill box")
    spot = release_spot(home, surface)
    if np.hypot(*(spot - np.array(home.robot.base_pose()[:2]))) <= NEAR:
        return Outcome("pill_box_carried", f"the {surface} is within reach already")
    ctl = ArmController(home)
    rotation = ctl.commanded_pose().rotation
    # carry it close: above the base, inside the footprint navigation keeps clear
    carry = next((HandPose(p, rotation) for p in CARRY
                  if reach(ctl.arm, ctl.state.q, HandPose(p, rotation)).reached), None)
    if carry is not None:
        ctl.move_to(carry)
    t0 = home.clock.now
    with driving_step(home):  # the box rides on the grasp constraint
        parked = navigator.approach_for_release(surface)
    failed = _parked(parked, "pill_box_not_carried", f"in front of the {surface}")
    if failed:
        return failed
    held = home.robot.held == home.bodies[PILL_BOX]
    return Outcome("pill_box_carried" if held else "pill_box_not_carried",
                   f"the robot brought the pill box in front of the {surface}" if held else
                   "the pill box left the hand on the way",
                   {"surface": surface, "drive_s": home.clock.now - t0})


def _release(home: Home, navigator: Navigator, surface: str, symbol: str) -> Outcome:
    if home.robot.held != home.bodies[PILL_BOX]:
        return Outcome(f"{symbol}_not", "the robot is not holding the pill box")
    carried = carry_pill_box(home, navigator, surface)
    if carried.symbol != "pill_box_carried":
        return Outcome(f"{symbol}_not", carried.reason, carried.detail)
    spot = release_spot(home, surface)
    s = surface_of(home, surface)
    detail: dict = {"surface": surface, "spot": [float(v) for v in spot]}
    if holds_by_shelf_grip(home):  # the residual fingers are under the box
        failed = _put_down_shelf_grip(home, navigator, s, spot, symbol, detail)
        if failed is not None or home.semantic_map.large_objects[surface].label == "shelf":
            return failed or Outcome(symbol, f"the pill box is on the {surface}", detail)
    dock(home, spot)
    result = release_on_surface(ArmController(home), PILL_BOX, s, spot)
    detail["rest"] = [float(v) for v in result.rest]
    if result.success:
        return Outcome(symbol, f"the pill box is on the {surface}", detail)
    return Outcome(f"{symbol}_not", f"the release on the {surface} failed: {result.reason}",
                   detail)


def _put_down_shelf_grip(home: Home, navigator: Navigator, surface: Surface,
                         spot: np.ndarray, symbol: str, detail: dict) -> Outcome | None:
    """Set a box held by the shelf grasp down at the edge of ``surface`` in front of
    ``spot`` (the shelf strategy backwards, then a push clear of the edge) and, on a
    table, take it again from above (§4.3.1) so the table release can carry it to
    ``spot``; None when that went well (the box in the hand by the table grip, or on a
    shelf at rest), else the failure's outcome."""
    failed = _square_up(home, navigator, surface, spot, SHELF_RELEASE_STANDOFF,
                        f"{symbol}_not")
    if failed is not None:
        return failed
    put = release_shelf_grip(ArmController(home), PILL_BOX, surface)
    detail["edge_rest"] = [float(v) for v in put.rest]
    detail["rest"] = detail["edge_rest"]
    if not put.success:
        return Outcome(f"{symbol}_not", f"setting the pill box down on the {surface.name}'s "
                       f"edge failed: {put.reason}", detail)
    if home.semantic_map.large_objects[surface.name].label == "shelf":
        return None
    dock(home, home.object_position(PILL_BOX)[:2])
    ctl = _ready(home)
    again = grasp_from_table(ctl, PILL_BOX, observed_box(home, PILL_BOX), surface)
    detail["regrasp"] = again.reason
    if not again.success:
        return Outcome(f"{symbol}_not", f"the pill box is on the {surface.name}'s edge; "
                       f"taking it again from above failed: {again.reason}", detail)
    return None


def bring_pill_box_to_table(home: Home, navigator: Navigator,
                            table: str = "kitchen_table") -> Outcome:
    """Fetch the pill box if it is not in the hand, then put it down on ``table`` at the
    largest clear spot (§4.1.1)."""
    if home.robot.held != home.bodies[PILL_BOX]:
        fetched = fetch_pill_box(home, navigator)
        if fetched.symbol != "pill_box_fetched":
            return Outcome("pill_box_not_on_table", fetched.reason, fetched.detail)
    out = _release(home, navigator, table, "pill_box_on_table")
    return out if out.symbol == "pill_box_on_table" else Outcome(
        "pill_box_not_on_table", out.reason, out.detail)


def return_pill_box_to_shelf(home: Home, navigator: Navigator,
                             shelf: str = "high_shelf") -> Outcome:
    """Pick the pill box up from wherever it is and put it back on ``shelf``."""
    if home.robot.held != home.bodies[PILL_BOX]:
        fetched = fetch_pill_box(home, navigator)
        if fetched.symbol != "pill_box_fetched":
            return Outcome("pill_box_not_returned", fetched.reason, fetched.detail)
    out = _release(home, navigator, shelf, "pill_box_returned")
    return out if out.symbol == "pill_box_returned" else Outcome(
        "pill_box_not_returned", out.reason, out.detail)
