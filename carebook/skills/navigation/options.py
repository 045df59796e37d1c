"""Options of the navigate skill (seed 001 §4.1): rates, tolerances, the final approach.

:class:`NavigationOptions` gathers every number :class:`~.navigate.Navigator` drives by —
the sub-options of the cost map, DWA and parking (§4.1.1, §4.1.2), the control and
replanning rates, the tolerances of the final approach and of the turn in place, and the
sizes it assumes of the person and of the arm — each with its unit.  The robot's own size
is not here: it is the robot description's (:attr:`carebook.home.Robot.footprint_radius`).
:class:`LocalisationError` is the pose error that can be injected (seed 001 §5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from carebook.skills.navigation.costmap import CostmapOptions
from carebook.skills.navigation.dwa import DwaOptions
from carebook.skills.navigation.parking import ParkingOptions


@dataclass(frozen=True)
class LocalisationError:
    """Bounds of the pose error the robot does not know about (seed 001 §5: ±5 cm, 2°)."""

    lateral: float = 0.05  # [m] sideways offset of the believed pose, drawn in ±lateral
    rotational: float = math.radians(2.0)  # [rad] heading offset, drawn in ±rotational
    seed: int = 0

    def draw(self, index: int) -> tuple[float, float]:
        """The ``(lateral, rotational)`` offset of navigation number ``index``."""
        rng = np.random.default_rng([self.seed, index])
        return (float(rng.uniform(-self.lateral, self.lateral)),
                float(rng.uniform(-self.rotational, self.rotational)))


@dataclass(frozen=True)
class BackOutOptions:
    """How the base backs out of the inflated zone."""

    speed: float = 0.1  # [m/s] straight creep, either way
    max_distance: float = 0.6  # [m] the longest straight drive tried
    clearance: float = 0.05  # [m] driven on past the first clear pose
    step: float = 0.01  # [m] the sweep is checked for a clear pose this often


@dataclass(frozen=True)
class NavigationOptions:
    """Rates, tolerances, the final approach and the options of cost map, DWA and parking."""

    costmap: CostmapOptions = field(default_factory=CostmapOptions)
    dwa: DwaOptions = field(default_factory=DwaOptions)
    parking: ParkingOptions = field(default_factory=ParkingOptions)
    back_out: BackOutOptions = field(default_factory=BackOutOptions)  # off a surface first
    control_period: float = 0.1  # [s] simulated time per DWA update
    replan_period: float = 0.2  # [s] global replanning at 5 Hz (§4.1.2)
    lookahead: float = 0.6  # [m] local goal distance along the global path
    approach_distance: float = 0.12  # [m] DWA hands over to the final approach here
    goal_tolerance: float = 0.01  # [m] believed distance at which the approach ends
    heading_tolerance: float = math.radians(1.0)  # [rad] final turn in place
    slow_down: float = 0.8  # [1/s] speed limit = slow_down · distance near the goal
    parking_accuracy: float = 0.10  # [m] true position error allowed at the end
    parking_yaw_accuracy: float = math.radians(4.0)  # [rad] true heading error allowed
    grasp_accuracy: float = 0.04  # [m] the pill box needs cm accuracy (§5)
    grasp_yaw_accuracy: float = math.radians(1.5)  # [rad]
    blocked_patience: float = 8.0  # [s] how long to wait for a cut path to reopen
    #: [m] while the path is cut farther ahead than this the robot drives on along it
    #: (queueing behind people who walk on); closer, it waits (inf: always waits)
    queue_distance: float = 0.8
    timeout: float = 120.0  # [s] simulated time per navigation
    #: [s] driving this long without getting anywhere (a dead end at a doorframe, a
    #: standoff with a person): the robot backs off (``back_off_time``) and tries again
    stuck_time: float = 3.0
    stuck_distance: float = 0.05  # [m] moving less than this is getting nowhere ...
    stuck_turn: float = 0.35  # [rad] ... and so is turning less than this
    back_off_time: float = 1.5  # [s] of backing off or turning away (DWA escape)
    candidates_tried: int = 6  # [-] parking candidates checked for a path
    min_speed_limit: float = 0.05  # [m/s] floor of the slow-down limit near the goal
    # -- final approach and turn in place (a differential drive cannot converge by arcs)
    approach_tries: int = 8  # [-] turn-or-drive steps of the final approach at most
    approach_turn: float = math.radians(5.0)  # [rad] bearing error that calls for a turn first
    spin_skip: float = 2.0  # [-] closer than spin_skip · goal_tolerance, no turn: stop there
    turn_gain: float = 2.0  # [1/s] turn rate = turn_gain · heading error, clipped to the DWA's
    min_turn_rate: float = 0.1  # [rad/s] slowest turn commanded (no creeping at the end)
    turn_extra_periods: int = 20  # [-] control periods allowed beyond one full turn
    # -- geometry the navigator assumes besides the robot's own footprint
    start_search: int = 12  # [cells] half-width of the window searched for a free start cell
    arm_ring: float = 0.05  # [m] margin grown around each arm link in the DWA footprint
    person_outline: float = 0.25  # [m] radius of the person's disc among parking obstacles
    person_extent: float = 0.3  # [m] the person's own radius: it does not block the sight
    surface_margin: float = 0.05  # [m] added to the reach across a surface to an object
    #: [-] share of a doorway's width the laser must see filled for the door to count as shut
    door_seen_shut: float = 0.5
    localisation_error: LocalisationError | None = None
    #: the proximity ring's returns join the laser's (what lies inside its minimum range)
    close_range_sensing: bool = True
    predict_people: bool = True  # people tracked over the scans enter the DWA as movers
