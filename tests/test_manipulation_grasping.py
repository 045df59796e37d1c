"""Grasping (seed 001 §4.3): force closure, initial grasp states, the table strategy."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.home import Home
from carebook.skills.manipulation.arm_control import ArmController, manipulation_options
from carebook.skills.manipulation.force_closure import force_closure
from carebook.skills.manipulation.grasp_states import (
    observed_box,
    shelf_grasp_states,
    surface_of,
    table_grasp_states,
)
from carebook.skills.manipulation.grasping import grasp_from_table
from carebook.skills.manipulation.hand import ROOTS, SHELF_OPEN, TABLE_OPEN, fingertip_offset
from carebook.skills.manipulation.kinematics import arm_kinematics
from carebook.skills.manipulation.reaches import READY

X = np.array([1.0, 0.0, 0.0])


def test_two_antipodal_point_contacts_cannot_resist_a_twist_about_their_axis() -> None:
    result = force_closure([[-0.04, 0, 0], [0.04, 0, 0]], [X, -X], np.zeros(3), 0.5, 0.07)
    assert not result.closed and result.rank == 5


def test_three_fingers_on_opposite_faces_are_in_force_closure() -> None:
    points = [[0.04, 0.035, 0], [0.04, -0.035, 0], [-0.04, 0, 0]]
    normals = [-X, -X, X]
    assert force_closure(points, normals, np.zeros(3), 0.5, 0.07).closed
    # without friction, or all on one side, they are not
    assert not force_closure(points, normals, np.zeros(3), 0.0, 0.07).closed
    assert not force_closure(points, [-X, -X, -X], np.zeros(3), 0.5, 0.07).closed


def test_soft_fingers_close_a_two_finger_pinch_point_contacts_do_not() -> None:
    points, normals = [[-0.04, 0, 0], [0.04, 0, 0]], [X, -X]
    assert force_closure(points, normals, np.zeros(3), 0.5, 0.07, torsion=0.005).closed
    assert not force_closure(points, normals, np.zeros(3), 0.5, 0.07).closed
    # a wedge: both contacts push the object the same way along x
    wedge = [np.array([0.7, 0, -0.7]), np.array([0.7, 0, 0.7])]
    assert not force_closure(points, wedge, np.zeros(3), 0.5, 0.07, torsion=0.005).closed


def test_shelf_grasp_states_follow_eqs_9_and_10() -> None:
    with Home("default", seed=0, script="quiet_evening") as home:
        shelf = surface_of(home, "high_shelf")
        robot_xy = np.array([6.1, 2.6])  # in front of the shelf's west edge (x = 6.65)
        home.place_object("pill_box", at=(6.74, 2.6), on="high_shelf", yaw=0.2)
        box = observed_box(home, "pill_box")
        near = shelf_grasp_states(box, shelf, robot_xy)
        home.place_object("pill_box", at=(6.8, 2.6), on="high_shelf")
        far = shelf_grasp_states(observed_box(home, "pill_box"), shelf, robot_xy)
    s_l, d = shelf.nearest_edge(np.array([6.74, 2.6]), robot_xy)
    assert s_l == pytest.approx([-1, 0, 0]) and d == pytest.approx(0.09)
    assert far == []  # Eq. 9: its near end (9 cm in) is beyond the finger's reach
    assert len(near) == 2 * 3 * 3 * 5  # insets x squares x tilts x thetas
    u = box.rotation[:, 0] * np.sign(box.rotation[:, 0] @ s_l)  # the end face's normal
    top = box.center[2] + 0.025
    for gs in near:
        z, x = gs.palm.rotation[:, 2], gs.palm.rotation[:, 0]
        if "square=1.0" in gs.label:
            assert z @ -u > 0.95  # fingers point back over the shelf, square to the box's end
        if "square=0.0" in gs.label:  # Eq. 10: square to the edge (ŝ_l), not to the box
            assert z @ -s_l > 0.95
        assert x[2] < -0.9  # the closing axis points down: c on top, a and b below
        # forward kinematics of SHELF_OPEN: the dominant fingertip on the box's top...
        tip_c = gs.palm.position + gs.palm.rotation @ fingertip_offset("c", gs.fingers)
        assert tip_c[2] == pytest.approx(top + 0.011, abs=1e-6)
        assert (box.center - tip_c)[:2] @ -u[:2] == pytest.approx(0.06 - gs.inset, abs=1e-6)
        # ...the residual fingers' roots below the shelf top (5 mm below it when the hand
        # is not turned about its axis; a turned hand lifts one root by up to 1 cm),
        # beyond its edge
        low = 1.75 + (-0.005 if "theta=+0.00" in gs.label else 0.01)
        for f in ("a", "b"):
            root = gs.palm.position + gs.palm.rotation @ ROOTS[f]
            assert root[2] < low and root[0] < 6.65 - 0.01
    assert min(g.cost for g in near) == 0.0


def test_fingertip_kinematics_match_pybullet() -> None:
    from carebook.home.bullet import pb

    with Home("default", seed=0, script="quiet_evening") as home:
        robot = home.robot
        for posture in (SHELF_OPEN, TABLE_OPEN):
            robot.set_joint_positions(posture)
            origin, quat = robot.link_pose("grasp_frame")
            rot = np.array(pb.getMatrixFromQuaternion(list(quat))).reshape(3, 3)
            for f in "abc":
                tip = robot.link_pose(f"finger_{f}_tip")[0]
                assert rot.T @ (tip - origin) == pytest.approx(fingertip_offset(f, posture),
                                                               abs=1e-6)


def test_table_grasp_states_face_the_surface_one_per_side_face() -> None:
    with Home("default", seed=0, script="quiet_evening") as home:
        home.place_object("pill_box", at=(5.0, 1.75), on="kitchen_table")
        box = observed_box(home, "pill_box")
        states = table_grasp_states(box, surface_of(home, "kitchen_table"), lam=0.03)
    assert len(states) == 4  # ±x_O, ±y_O: the faces not parallel to the table
    for s in states:
        rot = s.palm.rotation
        assert rot @ rot.T == pytest.approx(np.eye(3), abs=1e-9)
        assert np.linalg.det(rot) == pytest.approx(1.0)
        assert rot[:, 2] == pytest.approx([0, 0, -1])  # the palm faces the table
        assert s.palm.position[2] == pytest.approx(0.75 + 0.0475 + 0.03, abs=2e-3)
    assert sorted(s.aperture for s in states) == pytest.approx([0.08, 0.08, 0.12, 0.12])


@pytest.mark.parametrize(("at", "yaw_base"), [((5.0, 1.75), -np.pi / 2), ((4.85, 1.8), -1.3)])
def test_grasp_from_the_table_lifts_the_pill_box(at: tuple[float, float], yaw_base: float
                                                 ) -> None:
    arm = arm_kinematics()
    with Home("default", seed=0, script="quiet_evening", options=manipulation_options()) as home:
        home.place_object("pill_box", at=at, on="kitchen_table")
        home.robot.set_base_pose(at[0] + 0.7 * np.cos(yaw_base + np.pi),
                                 at[1] + 0.7 * np.sin(yaw_base + np.pi), yaw_base)
        home.robot.set_joint_positions({**arm.named(READY), **TABLE_OPEN})
        ctl = ArmController(home)
        result = grasp_from_table(ctl, "pill_box", observed_box(home, "pill_box"),
                                  surface_of(home, "kitchen_table"))
        hand = home.robot.link_pose("grasp_frame")[0]
        box = home.object_position("pill_box")
    assert result.success, result.reason
    assert result.landing is not None and result.landing.peak_force <= result.landing.force_bound
    assert result.closure is not None and result.closure.closed
    assert result.lifted > 0.1
    assert np.linalg.norm(hand - box) < 0.1  # in the hand, not knocked away
    assert result.chosen is result.candidates[0] and result.chosen.feasible


@pytest.mark.parametrize(("seed", "attempts"), [(0, 1), (2, 1), (3, 2)])
def test_grasp_from_the_high_shelf_on_fixed_seeds(seed: int, attempts: int) -> None:
    from carebook.skills.manipulation.trials import shelf_trial

    trial = shelf_trial(seed)
    result = trial.result
    assert result.success, result.reason
    # the seed's own strategy: seed 2's box is turned -0.14 rad (it tipped under the
    # dominant finger and went to the fallback before the fingertip alone pressed on it);
    # seed 3's first snap fails, and a second IGS planned on a new look at the box holds
    assert result.strategy == "shelf" and result.attempts == attempts
    assert result.closure is not None and result.closure.closed
    assert result.landing is not None and result.landing.peak_force <= result.landing.force_bound
    assert result.lifted > 0.01
