"""Small objects stay where they are put at the home's coarse 50 ms step, and still
move when something touches them."""

from __future__ import annotations

import numpy as np
import pytest

from carebook.home import Home
from carebook.home.bullet import pb

TABLE_TOP = 0.75  # [m] the default layout's kitchen table


def _rest_height(home: Home, name: str) -> float:
    return TABLE_TOP + home.layout.objects[name].size[2] / 2


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_placed_objects_neither_sink_nor_walk_over_thirty_seconds(seed: int) -> None:
    rng = np.random.default_rng(seed)
    with Home("default", seed=seed, script="quiet_evening") as home:
        assert home.options.dt == pytest.approx(0.05)  # the coarse step this is about
        home.place_object("pill_box", at=(5.0 + rng.uniform(-0.3, 0.3),
                                          1.7 + rng.uniform(-0.1, 0.1)),
                          on="kitchen_table", yaw=rng.uniform(-np.pi, np.pi))
        home.place_object("cup", at=(4.7 + rng.uniform(-0.1, 0.1), 1.6 + rng.uniform(-0.1, 0.1)),
                          on="kitchen_table")
        names = ("pill_box", "cup")
        start = {n: home.object_position(n) for n in names}
        rest = {n: _rest_height(home, n) for n in names}
        sink = dict.fromkeys(names, 0.0)
        for _ in range(600):  # 30 s
            home.step()
            for n in names:
                sink[n] = max(sink[n], rest[n] - home.object_position(n)[2])
        end = {n: home.object_position(n) for n in names}
        home.sync_semantic_map()
        parents = {n: home.semantic_map.where_is(n).parent for n in names}
    for n in names:
        assert sink[n] < 0.005, f"{n} sank {sink[n] * 1000:.1f} mm into the table"
        assert np.linalg.norm(end[n][:2] - start[n][:2]) < 0.002, f"{n} walked"
        assert end[n][2] == pytest.approx(rest[n], abs=0.002)
        assert parents[n] == "kitchen_table"


def test_an_object_at_rest_still_moves_when_it_is_pushed() -> None:
    with Home("default", seed=0, script="quiet_evening") as home:
        home.place_object("pill_box", at=(5.1, 1.7), on="kitchen_table")
        for _ in range(100):  # 5 s: long enough for a still body to fall asleep
            home.step()
        before = home.object_position("pill_box")
        c = home.client
        ball = pb.createMultiBody(0.5, pb.createCollisionShape(pb.GEOM_SPHERE, radius=0.03,
                                                               physicsClientId=c),
                                  -1, [5.1, 1.55, 0.8], physicsClientId=c)
        pb.resetBaseVelocity(ball, [0.0, 1.0, 0.0], physicsClientId=c)
        for _ in range(20):
            home.step()
        moved = home.object_position("pill_box") - before
    assert moved[1] > 0.05  # pushed along +y by the ball, not frozen in place
