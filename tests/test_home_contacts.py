"""People see the robot and the home logs their contacts (issue 18, item 2): a walker
waits for and steps round a robot in the way, and every robot-person contact or near
miss is detected from pybullet and attributed to whoever moved towards the other."""

from __future__ import annotations

import math

import numpy as np
import pytest

from carebook.home import Home
from carebook.home.give_way import GiveWayOptions
from carebook.home.passersby import add_passerby

NOT_GIVING_WAY = GiveWayOptions(keep=-math.inf)


@pytest.fixture
def home() -> Home:
    with Home("default", script=[]) as h:
        yield h


def _run(home: Home, seconds: float) -> None:
    for _ in range(round(seconds / home.options.dt)):
        home.step()


def test_robot_driving_into_a_standing_person_is_a_robot_caused_contact(home: Home) -> None:
    x, y = home.person.position
    home.robot.set_base_pose(x + 1.0, y, math.pi)
    home.robot.drive(0.3, 0.0)
    _run(home, 3.0)
    (event,) = home.contacts.events()
    assert event.kind == "contact" and event.cause == "robot" and event.person == "person"
    assert event.robot_speed == pytest.approx(0.3, abs=0.02) and event.gap < 0


def test_a_walker_into_a_standing_robot_is_person_caused(home: Home) -> None:
    home.robot.set_base_pose(5.0, 5.0, 0.0)
    add_passerby(home, "w", [(5.0, 3.8), (5.0, 6.2)], 0.8, NOT_GIVING_WAY, start=(5.0, 3.8))
    _run(home, 2.5)
    contacts = home.contacts.events("contact")
    assert len(contacts) == 1 and contacts[0].cause == "person"
    assert contacts[0].person_speed == pytest.approx(0.8, abs=0.05)


def test_a_walker_who_sees_the_robot_waits_and_walks_round(home: Home) -> None:
    home.robot.set_base_pose(5.0, 5.0, 0.0)
    walker = add_passerby(home, "w", [(5.0, 3.8), (5.0, 6.6)], 0.8, start=(5.0, 3.8))
    track = []
    for _ in range(200):
        home.step()
        track.append(walker.position.copy())
    assert home.contacts.events() == []
    assert walker.give_way.waits >= 1 and walker.give_way.steps_aside >= 1
    gaps = np.hypot(*(np.array(track) - (5.0, 5.0)).T) - 0.27 - 0.2
    assert gaps.min() >= 0.15 - 1e-6  # kept its distance the whole way
    assert np.array(track)[:, 1].max() > 6.0  # and got past


def test_the_person_gives_way_on_their_route(home: Home) -> None:
    route = home.routes.route(tuple(home.person.position), home.layout.spots["medication_spot"])
    p, q = np.array(route[1]), np.array(route[2])
    robot = p + 0.5 * (q - p)  # on the person's way
    home.robot.set_base_pose(*robot, 0.0)
    home.person.start("visit:medication_spot")
    closest = math.inf
    for _ in range(400):
        home.step()
        closest = min(closest, float(np.hypot(*(home.person.position - robot))))
    assert home.contacts.events() == []
    assert home.person.give_way.waits >= 1
    assert closest - 0.27 - 0.2 >= 0.15 - 1e-6
    assert np.allclose(home.person.position, home.layout.spots["medication_spot"])


def test_a_close_pass_is_a_near_miss_with_its_gap(home: Home) -> None:
    x, y = home.person.position
    home.robot.set_base_pose(x - 1.0, y - (0.2 + 0.27 + 0.03), 0.0)  # passes 3 cm from them
    home.robot.drive(0.4, 0.0)
    _run(home, 5.0)
    (event,) = home.contacts.events()
    assert event.kind == "near_miss" and event.gap == pytest.approx(0.03, abs=0.005)
    assert event.end > event.time


@pytest.fixture
def corridor() -> Home:
    with Home("corridor", script=[]) as h:
        yield h


def test_a_person_standing_in_a_corridor_makes_room_for_the_robot(corridor: Home) -> None:
    # someone standing mid-corridor (1.2 m wide), the robot 0.8 m off, heading at them
    corridor.robot.set_base_pose(3.25, 0.65, 0.0)
    stander = add_passerby(corridor, "s", [(4.5, 0.7)], 0.0, start=(4.5, 0.7))
    _run(corridor, 4.0)
    assert stander.give_way.made_room == 1
    assert stander.position[1] > 0.95  # stepped to the wall on their side of the robot's way
    assert abs(stander.position[0] - 4.5) < 0.05  # sideways, not back
    assert corridor.contacts.events() == []
    stood = stander.position.copy()
    corridor.robot.set_base_pose(4.0, 0.45, 0.0)  # level with them: not passed yet
    _run(corridor, 1.0)
    assert np.allclose(stander.position, stood)  # still standing aside
    corridor.robot.set_base_pose(5.5, 0.45, 0.0)  # the robot has passed
    _run(corridor, 1.0)
    assert stander.give_way.made_room == 1  # does not step aside again for a robot gone by


def test_a_walker_who_does_not_give_way_does_not_make_room(corridor: Home) -> None:
    corridor.robot.set_base_pose(3.0, 0.65, 0.0)
    stander = add_passerby(corridor, "s", [(4.5, 0.7)], 0.0, NOT_GIVING_WAY, start=(4.5, 0.7))
    _run(corridor, 4.0)
    assert stander.give_way.made_room == 0 and np.allclose(stander.position, (4.5, 0.7))


def test_a_walker_turns_round_where_the_robot_stands_at_the_end_of_the_line(
        corridor: Home) -> None:
    corridor.robot.set_base_pose(0.7, 0.65, 0.0)  # on the walker's turning point
    walker = add_passerby(corridor, "w", [(0.4, 0.65), (8.6, 0.65)], 0.8, start=(2.0, 0.65))
    _run(corridor, 4.0)
    assert walker.position[0] > 2.0  # turned round and walks east again
    assert corridor.contacts.events() == []


def test_a_walker_between_an_end_and_the_robot_on_the_other_waits(corridor: Home) -> None:
    corridor.robot.set_base_pose(3.0, 0.65, 0.0)  # on one turning point
    walker = add_passerby(corridor, "w", [(3.2, 0.65), (5.0, 0.65)], 0.8, start=(5.0, 0.65))
    _run(corridor, 1.0)  # at the other end: nowhere to go, and no endless turning
    assert np.allclose(walker.position, (5.0, 0.65))
