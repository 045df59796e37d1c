"""The dynamic window approach (seed 001 §4.1.2, Algorithm 1) and parking (§4.1.1)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from carebook.home import robot_geometry
from carebook.skills.navigation import dwa
from carebook.skills.navigation.parking import (
    ParkingOptions,
    ParkingTarget,
    ParkingTask,
    candidate_poses,
    largest_clear_spot,
    select_parking,
)

FOOTPRINT = robot_geometry().footprint_radius  # [m] the URDF base, as the home's robot has it
POLYGON = dwa.robot_polygon(dwa.rectangle(0.6, 0.5), np.array([[0.55, 0.1], [0.6, 0.0]]))


def simulated_collision_time(points, v, w, horizon=4.0, dt=0.002):
    """First sampled time the moving polygon contains a point (brute force)."""
    for t in np.arange(0.0, horizon, dt):
        local = dwa.to_robot_frame(dwa.integrate(np.zeros(3), (v, w), t), points)
        if dwa.points_in_polygon(local, POLYGON).any():
            return t
    return math.inf


def test_robot_polygon_includes_the_arm_and_is_counter_clockwise():
    x, y = POLYGON[:, 0], POLYGON[:, 1]
    signed_area = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    assert signed_area > 0
    assert POLYGON[:, 0].max() == 0.6  # the gripper sticks out in front


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 1000),
    v=st.floats(-0.5, 0.5),
    w=st.one_of(st.just(0.0), st.floats(-1.5, 1.5)),
)
@example(seed=0, v=2.2250738585e-313, w=2.2250738585e-313)  # subnormal ω: no overflow
def test_time_to_collision_matches_a_brute_force_simulation(seed, v, w):
    rng = np.random.default_rng(seed)
    points = rng.uniform(-1.2, 1.2, (4, 2))
    points = points[~dwa.points_in_polygon(points, POLYGON)]
    exact = dwa.time_to_collision(POLYGON, points, np.array([v]), np.array([w]))[0]
    simulated = simulated_collision_time(points, v, w)
    if math.isinf(simulated):
        assert exact >= 4.0 - 0.01
    else:
        assert abs(exact - simulated) < 0.01


def test_point_inside_the_polygon_means_immediate_collision():
    ttc = dwa.time_to_collision(POLYGON, np.array([[0.0, 0.0]]), np.array([0.3]), np.array([0.0]))
    assert ttc[0] == 0.0


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_dwa_never_picks_a_velocity_that_collides_before_it_can_stop(seed):
    rng = np.random.default_rng(seed)
    options = dwa.DwaOptions()
    obstacles = rng.uniform(-1.5, 1.5, (60, 2))
    obstacles = obstacles[np.linalg.norm(obstacles, axis=1) > 0.75]
    velocity = (float(rng.uniform(0.0, 0.5)), float(rng.uniform(-1.0, 1.0)))
    result = dwa.evaluate(np.zeros(3), velocity, np.array([2.0, 0.0]), obstacles, POLYGON, options)
    if result.command is None:
        return
    v, w = result.command
    ttc = dwa.time_to_collision(POLYGON, obstacles, np.array([v]), np.array([w]))[0]
    braking = max(abs(v) / options.max_accel, abs(w) / options.max_yaw_accel)
    assert ttc > options.period + braking / 2.0
    # braking from the command along its arc stops short of every obstacle
    pose, speed = np.zeros(3), np.array([v, w])
    for _ in range(int(braking / 0.01) + 30):
        pose = dwa.integrate(pose, tuple(speed), 0.01)
        local = dwa.to_robot_frame(pose, obstacles)
        assert not dwa.points_in_polygon(local, POLYGON).any()
        speed = speed * max(0.0, 1.0 - 0.01 / max(braking, 1e-9))


def test_boxed_in_robot_stops_and_asks_for_a_new_plan():
    angles = np.linspace(0, 2 * np.pi, 120, endpoint=False)
    box = 0.5 * np.c_[np.cos(angles), np.sin(angles)] / np.max(
        np.abs(np.c_[np.cos(angles), np.sin(angles)]), axis=1, keepdims=True
    )
    result = dwa.evaluate(np.zeros(3), (0.2, 0.0), np.array([2.0, 0.0]), box * 0.85, POLYGON)
    assert result.stop_and_replan
    assert not result.safe.any()


def test_free_space_drives_towards_the_goal():
    result = dwa.evaluate(np.zeros(3), (0.3, 0.0), np.array([3.0, 0.0]), np.zeros((0, 2)), POLYGON)
    v, w = result.command
    assert v >= 0.3
    assert abs(w) < 0.05


def test_obstacle_ahead_lowers_the_value_of_driving_straight():
    """Fig. 7: an obstacle in the x-direction makes the value drop towards it."""
    wall = np.c_[np.full(20, 0.9), np.linspace(-0.3, 0.3, 20)]
    full = (np.linspace(0.0, 0.5, 11), np.linspace(-1.0, 1.0, 21))
    clear = dwa.evaluate(np.zeros(3), (0.3, 0.0), np.array([3.0, 0.0]), np.zeros((0, 2)),
                         POLYGON, window=full)
    blocked = dwa.evaluate(np.zeros(3), (0.3, 0.0), np.array([3.0, 0.0]), wall, POLYGON,
                           window=full)
    straight = int(np.argmin(np.abs(full[1])))
    assert np.all(blocked.distance[:, straight] <= clear.distance[:, straight])
    assert blocked.distance[-1, straight] < clear.distance[-1, straight]
    assert blocked.utility[-1, straight] < clear.utility[-1, straight]
    assert abs(blocked.command[1]) > 0.1  # it swerves
    assert not blocked.safe[-1, straight]


# -- parking (§4.1.1) ----------------------------------------------------------------


def test_person_parking_is_outside_personal_space_in_front_and_facing():
    options = ParkingOptions()
    person = ParkingTarget(2.0, 2.0, math.radians(90), ParkingTask.PERSON, options.facing_sector)
    outline = np.array([[2.0, 2.0]]) + 0.2 * np.c_[np.cos(np.arange(8)), np.sin(np.arange(8))]
    result = select_parking(person, np.array([0.0, 0.0]), outline, options,
                            footprint_radius=FOOTPRINT)
    chosen = result.chosen
    assert chosen is not None
    assert chosen.radius > options.personal_space
    bearing = math.atan2(chosen.y - 2.0, chosen.x - 2.0)  # person -> robot
    assert abs(np.angle(np.exp(1j * (bearing - person.theta)))) <= options.facing_sector + 1e-9
    facing = math.atan2(2.0 - chosen.y, 2.0 - chosen.x)  # robot -> person
    assert abs(np.angle(np.exp(1j * (chosen.theta - facing)))) < 1e-9


def test_parking_drops_candidates_whose_footprint_hits_an_obstacle():
    options = ParkingOptions()
    target = ParkingTarget(0.0, 0.0, 0.0, ParkingTask.GRASP, radius=0.1)
    wall = np.c_[np.full(300, 0.4), np.linspace(-3, 3, 300)]  # a wall right of the object
    result = select_parking(target, np.array([3.0, 0.0]), wall, options,
                            footprint_radius=FOOTPRINT)
    assert result.feasible.any()
    assert not result.feasible.all()
    for pose in result.ranked:
        assert np.min(np.hypot(*(wall - pose.xy).T)) > FOOTPRINT + options.clearance
        assert pose.radius <= options.arm_reach + 1e-9
    assert result.chosen.x < 0.4  # not behind the wall, though that is nearer the robot


def test_parking_chooses_the_feasible_candidate_closest_to_the_robot():
    target = ParkingTarget(0.0, 0.0, 0.0, ParkingTask.SURFACE)
    result = select_parking(target, np.array([0.0, -4.0]), np.zeros((0, 2)),
                            footprint_radius=FOOTPRINT)
    distances = [p.robot_distance for p in result.ranked]
    assert distances == sorted(distances)
    assert result.chosen.radius <= ParkingOptions().detection_range + 1e-9
    assert result.chosen.y < 0


def test_no_parking_when_everything_is_blocked():
    target = ParkingTarget(0.0, 0.0, 0.0, ParkingTask.PERSON)
    grid = np.stack(np.meshgrid(np.linspace(-3, 3, 61), np.linspace(-3, 3, 61)), -1).reshape(-1, 2)
    assert select_parking(target, np.zeros(2), grid, footprint_radius=FOOTPRINT).chosen is None


def test_shelf_sector_keeps_candidates_in_front():
    shelf = ParkingTarget(0.0, 0.0, math.pi / 2, ParkingTask.SURFACE, math.radians(45))
    poses = candidate_poses(shelf, ParkingOptions())
    assert np.all(poses[:, 1] > 0)


def test_a_sector_too_narrow_for_two_candidates_keeps_the_one_straight_ahead():
    target = ParkingTarget(1.0, 2.0, 0.3, ParkingTask.SURFACE, math.radians(1))
    poses = candidate_poses(target, ParkingOptions())
    bearing = np.arctan2(poses[:, 1] - 2.0, poses[:, 0] - 1.0)
    assert np.allclose(bearing, 0.3)  # one bearing per ring, on the target's axis


def test_release_spot_avoids_the_objects_on_the_table():
    table = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 0.6], [0.0, 0.6]])
    cup = np.array([[0.2, 0.3], [0.25, 0.3]])
    spot = largest_clear_spot(table, cup)
    assert np.min(np.hypot(*(cup - spot).T)) >= 0.24
    assert 0.0 < spot[1] < 0.6


@pytest.mark.parametrize(
    ("v0", "w0"),
    [(0.0, 0.0), (0.25, 0.0), (0.5, 0.9), (0.02, -1.0), (0.3, -0.4), (0.45, 0.15)],
)
def test_dynamic_window_holds_what_one_period_of_acceleration_reaches(v0, w0):
    """SpanVelocityGrid: only velocities reachable from (v0, ω0) within one period, inside
    the velocity limits, and the current velocity (clipped to the limits) is among them."""
    o = dwa.DwaOptions()
    v, w = dwa.dynamic_window(v0, w0, o)
    eps = 1e-9
    assert len(v) == o.v_samples and len(w) == o.w_samples
    assert np.all(np.abs(v - v0) <= o.max_accel * o.period + eps)
    assert np.all((v >= o.min_speed - eps) & (v <= o.max_speed + eps))
    assert np.all(np.abs(w - w0) <= o.max_yaw_accel * o.period + eps)
    assert np.all(np.abs(w) <= o.max_yaw_rate + eps)
    v_now = min(max(v0, o.min_speed), o.max_speed)
    w_now = min(max(w0, -o.max_yaw_rate), o.max_yaw_rate)
    assert v.min() - eps <= v_now <= v.max() + eps
    assert w.min() - eps <= w_now <= w.max() + eps
    # the window spans everything reachable: its edges are the reachable limits
    assert v.min() == pytest.approx(max(o.min_speed, v0 - o.max_accel * o.period))
    assert v.max() == pytest.approx(min(o.max_speed, v0 + o.max_accel * o.period))
    assert w.min() == pytest.approx(max(-o.max_yaw_rate, w0 - o.max_yaw_accel * o.period))
    assert w.max() == pytest.approx(min(o.max_yaw_rate, w0 + o.max_yaw_accel * o.period))


def _release_clearance(table: np.ndarray, objects: np.ndarray, points: np.ndarray,
                       margin: float) -> tuple[np.ndarray, np.ndarray]:
    """Distance of each point to the table's edges (inside: positive) and its clearance:
    the smaller of that distance less the margin and the distance to the nearest object."""
    start, end = table, np.roll(table, -1, axis=0)
    edge = end - start
    rel = points[:, None, :] - start[None, :, :]
    inside = (edge[None, :, 0] * rel[..., 1] - edge[None, :, 1] * rel[..., 0]) / np.hypot(
        edge[:, 0], edge[:, 1])
    to_edges = inside.min(axis=1)
    to_objects = np.min(np.hypot(*(points[:, None, :] - objects[None, :, :]).transpose(2, 0, 1)),
                        axis=1)
    return to_edges, np.minimum(to_edges - margin, to_objects)


def _rotated(points: np.ndarray, angle: float, about=(0.0, 0.0)) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return (np.asarray(points) - about) @ np.array([[c, s], [-s, c]]) + about


TABLE = np.array([[0.0, 0.0], [1.2, 0.0], [1.2, 0.8], [0.0, 0.8]])


@pytest.mark.parametrize(
    ("table", "objects"),
    [
        (TABLE, np.array([[0.6, 0.4], [0.62, 0.42]])),  # a cup in the middle of the table
        (TABLE, np.array([[0.3, 0.3], [0.9, 0.5], [0.6, 0.15]])),  # three things on it
        (TABLE, np.array([[1.0, 0.6], [0.2, 0.6], [0.2, 0.2]])),  # three corners taken
        (_rotated(TABLE, 0.6), _rotated(np.array([[0.45, 0.4], [0.5, 0.45]]), 0.6)),
    ],
)
def test_release_spot_is_the_centre_of_the_largest_clear_part_of_the_table(table, objects):
    """§4.1.1: the object is released where it is farthest from what already stands on the
    table and from its edges — as clear as the best point of the table, found here on a
    grid four times finer than the one the function searches."""
    margin, step = 0.05, 0.02
    spot = largest_clear_spot(table, objects, margin=margin, step=step)
    lo, hi = table.min(axis=0), table.max(axis=0)
    fine = np.stack(np.meshgrid(np.arange(lo[0], hi[0], 0.005), np.arange(lo[1], hi[1], 0.005)),
                    -1).reshape(-1, 2)
    best = _release_clearance(table, objects, fine, margin)[1].max()
    to_edges, clearance = _release_clearance(table, objects, spot[None, :], margin)
    assert to_edges[0] >= margin - 1e-9  # on the table, the margin kept from its edges
    assert clearance[0] >= best - step / math.sqrt(2)  # no more than the search grid's error
    assert best > 0.15  # the layouts leave room: a poor spot could not pass the line above
