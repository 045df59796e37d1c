"""Close-range safety of the local planner (issue 18, item 1): the proximity ring sees
what the laser cannot, velocities that would come closer than the clearance are not
admissible, people's predicted motion enters the time to collision, and anything inside
the stop margin stops the robot."""

from __future__ import annotations

import math

import numpy as np
import pytest

from carebook.home import Home
from carebook.skills.navigation import dwa
from carebook.skills.navigation.clearance import (
    arc_poses,
    grow_polygon,
    moving_time_to_collision,
    polygon_distance,
)
from carebook.skills.navigation.home_geometry import robot_footprint

ROBOT = dwa.rectangle(0.5, 0.5)  # a 0.5 m square robot, centred on its base frame


@pytest.fixture(scope="module")
def reproducer() -> Home:
    """Issue 18's reproducer: a 10 cm post 2 cm in front of the robot's outline."""
    home = Home("default")
    home.robot.set_base_pose(1.5, 2, 0)
    home.add_obstacle("p", at=(1.84, 2.0), half=(0.05, 0.05))
    yield home
    home.close()


def test_the_proximity_ring_sees_what_the_laser_cannot(reproducer: Home) -> None:
    pose = reproducer.robot.base_pose()
    laser = reproducer.robot.laser_scan()
    post = reproducer.bodies["p"]
    assert post not in set(laser.hits.tolist())  # inside the laser's minimum range
    ring = reproducer.robot.proximity_scan()
    seen = ring.points(pose)[ring.hits[ring.hits >= 0] == post]
    assert len(seen) >= 1
    assert np.allclose(seen[:, 0], 1.79, atol=0.01)  # the post's near face


def test_the_issue_reproducer_no_longer_drives_forward(reproducer: Home) -> None:
    robot = reproducer.robot
    pose = np.array(robot.base_pose())
    points = np.vstack([robot.laser_scan().points(tuple(pose)),
                        robot.proximity_scan().points(tuple(pose))])
    polygon = robot_footprint(robot)
    for velocity in ((0.26, 0.0), (0.0, 0.0)):
        step = dwa.evaluate(pose, velocity, np.array([3.0, 2.0]), points, polygon)
        assert step.hard_stop
        assert step.gap < 0.03
        assert step.command is None or step.command[0] <= 0.0  # stop, turn or back off
    # the same update on the laser alone is today's bug: a forward command
    blind = dwa.evaluate(pose, (0.26, 0.0), np.array([3.0, 2.0]),
                         robot.laser_scan().points(tuple(pose)), polygon)
    assert blind.command is not None and blind.command[0] > 0.2


def _wall(x: float) -> np.ndarray:
    return np.c_[np.full(41, x), np.linspace(-1.0, 1.0, 41)]


def test_no_admissible_velocity_brakes_inside_the_clearance() -> None:
    options = dwa.DwaOptions(clearance=0.08)
    wall = _wall(0.25 + 0.25)  # 25 cm ahead of the robot's front
    step = dwa.evaluate(np.zeros(3), (0.3, 0.0), np.array([3.0, 0.0]), wall, ROBOT, options)
    assert step.safe.any()
    for i, j in zip(*np.nonzero(step.safe), strict=True):
        v, w = step.v[i], step.w[j]
        braking = max(abs(v) / options.max_accel, abs(w) / options.max_yaw_accel)
        stop = options.period + braking / 2 + options.safety_time
        poses = arc_poses(np.array([v]), np.array([w]), np.linspace(0.0, stop, 20))[0]
        for x, y, theta in poses:
            local = dwa.to_robot_frame(np.array([x, y, theta]), wall)
            assert polygon_distance(local, ROBOT).min() >= 0.08 - 1e-6
    # without the clearance the fastest of these velocities is admissible
    plain = dwa.evaluate(np.zeros(3), (0.3, 0.0), np.array([3.0, 0.0]), wall, ROBOT,
                         dwa.DwaOptions(clearance=0.0))
    assert plain.safe.sum() > step.safe.sum()


def test_grown_polygon_and_distance_agree() -> None:
    grown = grow_polygon(ROBOT, 0.1)
    rng = np.random.default_rng(0)
    points = rng.uniform(-0.6, 0.6, size=(500, 2))
    inside = dwa.points_in_polygon(points, grown)
    dist = polygon_distance(points, ROBOT)
    # the grown square holds every point within 0.1 m, and nothing beyond its mitred
    # corners (0.1·√2 out); along the sides it is exactly 0.1 m out
    assert np.all(inside[dist <= 0.1])
    assert not np.any(inside[dist > 0.1 * math.sqrt(2) + 1e-9])
    assert np.abs(grown).max(axis=0) == pytest.approx([0.35, 0.35])
    # distance to a square, by hand
    assert polygon_distance(np.array([[0.55, 0.0], [0.55, 0.55], [0.1, 0.1]]), ROBOT) == \
        pytest.approx([0.3, math.hypot(0.3, 0.3), 0.0])


def test_moving_time_to_collision_against_the_closed_form() -> None:
    # standing robot (a pure turn of ω ≈ 0 is no motion); a person 1 m ahead walks at it
    person = np.array([[1.0, 0.0, -0.5, 0.0, 0.2]])
    t = moving_time_to_collision(ROBOT, person, np.array([1e-12]), np.array([0.0]),
                                 horizon=3.0, step=0.01)
    assert t[0] == pytest.approx((1.0 - 0.25 - 0.2) / 0.5, abs=0.01)
    # the robot driving at them closes at 0.8 m/s
    t = moving_time_to_collision(ROBOT, person, np.array([0.3]), np.array([0.0]), 3.0, 0.01)
    assert t[0] == pytest.approx(0.55 / 0.8, abs=0.01)
    # walking away faster than the robot follows: never
    away = person * [1, 1, -1, 1, 1]
    assert np.isinf(moving_time_to_collision(ROBOT, away, np.array([0.3]), np.zeros(1), 3.0))


def test_a_person_crossing_ahead_is_seen_coming() -> None:
    # the person is beside the path now and will cross it in front of the robot in ~1 s
    person = np.array([[0.9, -1.0, 0.0, 1.0, 0.2]])
    snapshot = dwa.evaluate(np.zeros(3), (0.5, 0.0), np.array([3.0, 0.0]),
                            np.zeros((0, 2)), ROBOT)
    predicted = dwa.evaluate(np.zeros(3), (0.5, 0.0), np.array([3.0, 0.0]),
                             np.zeros((0, 2)), ROBOT, movers=person)
    straight = (slice(None), int(np.argmin(np.abs(predicted.w))))
    assert np.all(np.isinf(snapshot.time_to_collision[straight]))
    assert np.all(predicted.time_to_collision[straight] < 2.0)
    assert predicted.command != snapshot.command
    assert predicted.command is None or predicted.command[0] < snapshot.command[0]


def test_hard_stop_only_turns_away_or_stays() -> None:
    near = np.array([[0.27, 0.0], [0.27, 0.05], [0.27, -0.05]])  # 2 cm off the front
    step = dwa.evaluate(np.zeros(3), (0.4, 0.0), np.array([3.0, 0.0]), near, ROBOT)
    assert step.hard_stop and step.gap == pytest.approx(0.02)
    if step.command is not None:
        v, w = step.command
        end = arc_poses(np.array([v]), np.array([w]), np.array([0.3]))[0, 0]
        assert polygon_distance(dwa.to_robot_frame(end, near), ROBOT).min() > 0.02
    # a post behind the robot: it may drive away from it
    behind = -near
    away = dwa.evaluate(np.zeros(3), (0.0, 0.0), np.array([3.0, 0.0]), behind, ROBOT)
    assert away.hard_stop and away.command is not None and away.command[0] > 0


def test_inside_the_clearance_the_robot_slides_along_but_not_below_the_floor() -> None:
    options = dwa.DwaOptions()
    gap = 0.04  # a wall beside the robot, inside the 5 cm clearance, above the 3.5 cm floor
    wall = np.c_[np.linspace(-1.0, 1.0, 81), np.full(81, 0.25 + gap)]
    step = dwa.evaluate(np.zeros(3), (0.2, 0.0), np.array([3.0, 0.0]), wall, ROBOT, options)
    assert not step.hard_stop and step.command is not None
    straight = int(np.argmin(np.abs(step.w)))
    assert step.safe[step.v > 0, straight].all()  # driving along the wall is admissible
    for i, j in zip(*np.nonzero(step.safe), strict=True):
        braking = max(step.v[i] / options.max_accel, abs(step.w[j]) / options.max_yaw_accel)
        stop = options.period + braking / 2 + options.safety_time
        poses = arc_poses(step.v[i:i + 1], step.w[j:j + 1], np.linspace(0.0, stop, 5)[1:])[0]
        gaps = [polygon_distance(dwa.to_robot_frame(p, wall), ROBOT).min() for p in poses]
        assert min(gaps) >= options.clearance_floor - 1e-9
    assert not step.safe[step.v > 0.15][:, step.w > 0.3].any()  # nor turning into it


def test_below_the_floor_the_robot_does_not_creep_closer() -> None:
    options = dwa.DwaOptions()
    wall = np.c_[np.linspace(-1.0, 1.0, 81), np.full(81, 0.25 + 0.032)]
    step = dwa.evaluate(np.zeros(3), (0.1, 0.0), np.array([3.0, 1.0]), wall, ROBOT, options)
    assert not step.hard_stop  # 3.2 cm: above the stop margin
    for i, j in zip(*np.nonzero(step.safe & (step.v[:, None] > 1e-9)), strict=True):
        end = arc_poses(step.v[i:i + 1], step.w[j:j + 1], np.array([0.2]))[0, 0]
        assert polygon_distance(dwa.to_robot_frame(end, wall), ROBOT).min() >= 0.032 - 1e-3


def test_escape_backs_away_from_what_is_ahead() -> None:
    ahead = _wall(0.25 + 0.08)  # 8 cm ahead: no hard stop, but the navigator is stuck
    step = dwa.evaluate(np.zeros(3), (0.0, 0.0), np.array([3.0, 0.0]), ahead, ROBOT,
                        escape=True)
    assert not step.hard_stop and step.command is not None
    end = arc_poses(np.array([step.command[0]]), np.array([step.command[1]]),
                    np.array([0.3]))[0, 0]
    assert polygon_distance(dwa.to_robot_frame(end, ahead), ROBOT).min() > 0.08
    assert step.command[0] <= 0.0  # a wall right across: back off (or turn away)


def test_the_path_term_pulls_back_towards_the_global_path() -> None:
    goal = np.array([0.6, 0.0])
    path = np.c_[np.linspace(0.0, 1.0, 21), np.full(21, -0.4)]  # the path runs to the right
    plain = dwa.evaluate(np.zeros(3), (0.3, 0.0), goal, np.zeros((0, 2)), ROBOT)
    pulled = dwa.evaluate(np.zeros(3), (0.3, 0.0), goal, np.zeros((0, 2)), ROBOT, path=path)
    gain = pulled.utility - plain.utility  # w4·P: more for the arcs ending nearer the path
    right, left = pulled.w < -1e-9, pulled.w > 1e-9
    assert np.all(gain[:, right].mean(axis=1) > gain[:, left].mean(axis=1))
    assert np.all(gain >= 0.0) and np.all(gain <= dwa.DwaOptions().weight_path)
