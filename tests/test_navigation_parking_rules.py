"""The §4.1.1 parking rules as a check a notebook (and a student) can call: the chosen
pose passes, and a pose that breaks a rule is told in words."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from carebook.skills.navigation.parking import (
    ParkingPose,
    ParkingTarget,
    ParkingTask,
    rule_breaks,
    select_parking,
)


def _person_result():
    person = ParkingTarget(0.0, 0.0, 0.0, ParkingTask.PERSON, math.radians(60))
    return select_parking(person, np.array([3.0, 0.5]), np.zeros((0, 2)), footprint_radius=0.3)


def test_the_chosen_pose_keeps_every_rule() -> None:
    result = _person_result()
    assert result.chosen is not None and rule_breaks(result) == []


def test_a_pose_too_close_behind_and_looking_away_is_told_in_words() -> None:
    result = _person_result()
    bad = ParkingPose(-0.8, 0.0, math.pi, 0.8, 1.0)  # behind the person, 0.8 m, facing away
    broken = rule_breaks(dataclasses.replace(result, ranked=[bad]))
    assert broken == ["the pose is 180° off the target's front, outside its ±60° sector",
                      "the robot looks 180.0° away from the target",
                      "0.80 m from the person, inside the 1.2 m personal space"]
    assert rule_breaks(dataclasses.replace(result, ranked=[])) == [
        "no feasible parking pose for the person target"]
