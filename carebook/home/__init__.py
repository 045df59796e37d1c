"""carebook.home — the simulated smart home every notebook, skill and decider shares.

Both seeds' robots live in real homes with smart-home sensors (seed 000, "Smart Home
and IoT Devices"; seed 001 §2.2 and §3.1); carebook's live in this one.  Names are
loaded on first use (PEP 562): reading a layout (``carebook.home.layout``, YAML only) or
the clock loads no pybullet; ``Home``, ``Robot`` and the rest of the simulation load it —
once, without its ``pybullet build time`` banner, in :mod:`carebook.home.bullet` (code
inside ``carebook.home`` that needs pybullet uses ``from carebook.home.bullet import
pb``; the 3D views get shapes and frames from :mod:`carebook.home.visuals`).

Quick tour
----------
>>> from carebook.home import Home
>>> with Home("default", seed=1, start="19:55", script="takes_medication_2000") as home:
...     home.advance_to("20:10")
...     [e.value for e in home.hub.events_since(0, "motion_medication")][:1]
['active']

API
---
Building
    ``Home(layout="default" | "apartment" | path | Layout, *, seed, start="19:00",
    behaviour="early" | "middle" | "late", script=None | scenario name | [Intention],
    options=HomeOptions())`` — owns one pybullet DIRECT client; ``close()`` or use
    as a context manager.  ``load_layout(name_or_path) -> Layout``,
    ``available_layouts()``; an unknown scenario, profile or time raises
    :class:`HomeError`, a malformed layout :class:`LayoutError` (names file and field).
Time
    ``home.clock`` (:class:`Clock`: ``now`` [s since midnight of day 0],
    ``time_of_day``), ``home.schedule`` (:class:`Schedule`: ``is_night(t)``,
    ``next_medication(t)``), ``home.step(dt=None)``, ``home.advance(seconds)``,
    ``home.advance_to("22:00")``, ``home.on_step(callback) -> unsubscribe``.
Geometry (navigation)
    ``home.occupancy_grid(resolution=0.05, doors_closed=None) -> OccupancyGrid``
    (unpacks as ``grid[iy, ix] bool, origin (x, y), resolution``; helpers
    ``world_to_cell``, ``cell_to_world``, ``occupied``), ``home.layout`` (rooms,
    doors, furniture, spots, ``room_at(x, y)``, ``wall_segments()``),
    ``home.routes`` (the person's :class:`RouteGraph`).
Robot (:class:`Robot`, ``home.robot``)
    ``base_pose() -> (x, y, yaw)``, ``set_base_pose(x, y, yaw)``, ``drive(v, omega)``,
    ``stop()``, ``joint_positions()``, ``set_joint_positions({name: q})``,
    ``ARM_CHAIN`` (8 joints), ``link_pose(link)``, ``laser_scan(time) -> LaserScan``,
    ``camera_image(time) -> CameraImage`` (rgb, depth [m], segmentation),
    ``fingertip_forces()``, ``wrist_wrench()``, ``contacts(other, links)``,
    ``in_collision(margin, ignore)``,
    ``say(text, time)``, ``show(media, time)``, ``outputs``; ``footprint_radius`` [m] and
    ``geometry`` (:class:`RobotGeometry`), read from the URDF's base collision shape —
    also without a client: ``robot_geometry(urdf="care_robot.urdf")``.
Person (:class:`Person`, ``home.person``)
    ``position``, ``yaw``, ``room``, ``activity``, ``holding``, ``moving``,
    ``remind(topic="medication" | "stay_inside", modality="speech" | "video") -> bool``,
    ``start(activity)`` (also ``open_door:<door>`` / ``close_door:<door>``),
    ``turn_towards(xy)``, ground truth ``log`` / ``events(what)`` (``took_medication``,
    ``forgot_medication``, ``could_not_find_pill_box``, ``opened_door``,
    ``went_outside`` ...); profiles in ``PROFILES``, scenarios in ``SCENARIOS``.
Smart home (:class:`Hub`, ``home.hub``; sensors in ``home.sensors``)
    ``state(sensor_id)``, ``states``, ``events``, ``events_since(t, sensor)``,
    ``subscribe(callback, sensor=None) -> unsubscribe``, ``inject(Dropout(...) |
    Delay(...) | Stuck(...))``, ``clear_faults()``; :class:`SensorEvent` (``time``,
    ``sensor``, ``kind``, ``value``, ``received``).
Doors and objects
    ``home.front_door``, ``door_open(name)``, ``set_door(name, open)``,
    ``open_door(name)`` / ``close_door(name)`` (refused while the robot or the person
    stands in the gap), ``door_state(name) -> "open" | "closed"``, ``in_doorway(name)``
    (every door of the shipped homes has a hinged or sliding leaf,
    :mod:`carebook.home.doors`),
    ``object_position(name)``, ``place_object(name, at=(x, y) | on=furniture)``,
    ``grasp_object(name)``, ``carry_object(name, xyz)``, ``sync_semantic_map()``,
    ``add_obstacle(name, at, half, height=1.0)`` / ``remove_obstacle(name)`` (a box the
    layout and so the maps do not know), ``home.bodies`` (name -> pybullet body id),
    ``home.client``.
Semantic map (:class:`SemanticMap`, ``home.semantic_map``, seed 001 §3.1)
    ``where_is(name) -> Location``, ``parking_poses(large_object)``,
    ``objects_on(large_object)``, ``large_objects_in(room)``,
    ``with_affordance(a)``, ``supporting_object(x, y, z)``,
    ``move_small_object(name, pose, parent)``, ``to_xml()`` / ``from_xml(text)``,
    ``save(path)`` / ``load(path)``.

3D views live in :mod:`carebook.ui.meshcat_view`; the sensor timeline plot in
:mod:`carebook.ui.timeline`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

# bound now: the function shares its module's name, and a submodule imported later would
# otherwise shadow it as the package's attribute (it is light: the URDF read as XML)
from carebook.home.robot_geometry import RobotGeometry, robot_geometry
from carebook.lazy_names import lazy_names

#: public name -> the submodule that defines it
_WHERE = {
    **dict.fromkeys(("PROFILES", "SCENARIOS", "BehaviourProfile", "Intention", "make_routine",
                     "scenario"), "behaviour"),
    **dict.fromkeys(("Clock", "Schedule", "format_time", "parse_time"), "clock"),
    "HomeError": "errors",
    **dict.fromkeys(("OccupancyGrid", "occupancy_grid"), "grid"),
    **dict.fromkeys(("Layout", "LayoutError", "available_layouts", "load_layout"), "layout"),
    **dict.fromkeys(("NoRouteError", "RouteGraph"), "paths"),
    **dict.fromkeys(("Person", "PersonEvent"), "person"),
    **dict.fromkeys(("ARM_CHAIN", "FINGERTIPS", "CameraImage", "LaserScan", "Robot",
                     "RobotOptions"), "robot"),
    **dict.fromkeys(("RobotGeometry", "robot_geometry"), "robot_geometry"),
    **dict.fromkeys(("Location", "ParkingPose", "SemanticMap"), "semantic_map"),
    **dict.fromkeys(("Delay", "Dropout", "Hub", "SensorEvent", "SensorOptions", "Stuck"),
                    "sensors"),
    **dict.fromkeys(("Home", "HomeOptions"), "world"),
}

__all__ = [
    "ARM_CHAIN", "FINGERTIPS", "PROFILES", "SCENARIOS", "BehaviourProfile", "CameraImage",
    "Clock", "Delay", "Dropout", "Home", "HomeError", "HomeOptions", "Hub", "Intention",
    "LaserScan", "Layout", "LayoutError", "Location", "NoRouteError", "OccupancyGrid",
    "ParkingPose", "Person", "PersonEvent", "Robot", "RobotGeometry", "RobotOptions", "RouteGraph",
    "Schedule",
    "SemanticMap", "SensorEvent", "SensorOptions", "Stuck", "available_layouts", "format_time",
    "load_layout", "make_routine", "occupancy_grid", "parse_time", "robot_geometry", "scenario",
]

if TYPE_CHECKING:
    from carebook.home.behaviour import (
        PROFILES,
        SCENARIOS,
        BehaviourProfile,
        Intention,
        make_routine,
        scenario,
    )
    from carebook.home.clock import Clock, Schedule, format_time, parse_time
    from carebook.home.errors import HomeError
    from carebook.home.grid import OccupancyGrid, occupancy_grid
    from carebook.home.layout import Layout, LayoutError, available_layouts, load_layout
    from carebook.home.paths import NoRouteError, RouteGraph
    from carebook.home.person import Person, PersonEvent
    from carebook.home.robot import (
        ARM_CHAIN,
        FINGERTIPS,
        CameraImage,
        LaserScan,
        Robot,
        RobotOptions,
    )
    from carebook.home.semantic_map import Location, ParkingPose, SemanticMap
    from carebook.home.sensors import Delay, Dropout, Hub, SensorEvent, SensorOptions, Stuck
    from carebook.home.world import Home, HomeOptions


__getattr__, __dir__ = lazy_names(__name__, _WHERE, globals())
