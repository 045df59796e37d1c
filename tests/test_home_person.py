"""The simulated person: scripted walks, medication, the door at night, reminders, profiles."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from carebook.home import PROFILES, Home, HomeError, Schedule, make_routine, parse_time


def _t(text: str) -> float:
    return parse_time(text)


def test_opens_the_door_at_2200_and_the_sensors_follow_the_walk() -> None:
    with Home("default", seed=3, start="21:55", script="opens_door_2200") as home:
        home.advance_to("22:02")
        person = home.person
        opened = [e for e in person.events("opened_door") if e.detail == "front"]
        assert len(opened) == 1 and _t("22:00") < opened[0].time < _t("22:01")
        contact = home.hub.events_since(_t("22:00"), "front_door_contact")
        assert [e.value for e in contact] == ["open"]
        assert contact[0].time == pytest.approx(opened[0].time)
        hall = home.hub.events_since(_t("22:00"), "motion_hall")
        assert hall and hall[0].value == "active" and hall[0].time < contact[0].time
        assert home.hub.state("front_door_contact") == "open"
        assert home.door_open("front")
        home.advance(120)  # no one stops them: out after hesitating at the door
        assert person.room == "outside" and person.events("went_outside")


def test_reminder_brings_the_person_back_and_the_door_closes() -> None:
    with Home("default", seed=0, start="21:59", behaviour="early",
              script="opens_door_2200") as home:
        home.advance_to("22:00:30")
        assert home.person.events("opened_door")
        assert home.person.remind("stay_inside") is True  # early stage: 0.95
        home.advance(60)
        assert not home.door_open("front")
        assert home.hub.state("front_door_contact") == "closed"
        assert home.person.room == "bedroom" and home.person.activity == "in_bed"
        assert not home.person.events("went_outside")


def test_forgets_the_2000_medication() -> None:
    with Home("default", seed=1, start="19:30", script="forgets_medication_2000") as home:
        home.advance_to("20:30")
        assert [e.time for e in home.person.events("forgot_medication")] == [_t("20:00")]
        assert not home.person.events("took_medication")
        spot = home.hub.events_since(_t("19:30"), "motion_medication")
        assert spot and all(e.time < _t("20:00") for e in spot)  # the 19:40 visit only


def test_takes_medication_when_the_pill_box_is_within_reach() -> None:
    with Home("default", seed=1, start="19:59", script="takes_medication_2000") as home:
        home.place_object("pill_box", on="kitchen_table", at=(5.2, 1.8))
        home.advance_to("20:05")
        what = [e.what for e in home.person.log]
        assert what.index("picked_up") < what.index("took_medication") < what.index("drank")
        took = home.person.events("took_medication")[0].time
        spot = home.hub.events_since(_t("20:00"), "motion_medication")
        assert spot[0].value == "active" and spot[0].time < took
        assert home.semantic_map.where_is("pill_box").parent == "kitchen_table"
        assert home.object_position("pill_box")[:2] == pytest.approx((5.2, 1.8), abs=1e-3)
        assert home.person.holding is None and home.person.room == "living_room"


def test_pill_box_on_the_high_shelf_is_out_of_reach() -> None:
    with Home("default", seed=1, start="19:59", script="takes_medication_2000") as home:
        home.advance_to("20:05")
        assert home.person.events("could_not_find_pill_box")
        assert not home.person.events("took_medication")
        assert home.semantic_map.where_is("pill_box").parent == "high_shelf"


def test_hand_goes_to_the_mouth() -> None:
    with Home("apartment", seed=2, start="20:59", script=None, behaviour="early") as home:
        home.place_object("pill_box", on="dining_table")
        home.person.intentions.clear()
        home.person.start("take_medication")
        heights = []
        home.on_step(lambda h: heights.append(h.person.hand[2]))
        home.advance(60)
        assert not home.person.events("could_not_find_pill_box")  # seed 2 misses the 5 % draw
        assert max(heights) > 1.4  # the mouth is at 1.5 m
        assert home.person.events("took_medication")


def test_walks_between_rooms_of_both_layouts() -> None:
    for name in ("default", "apartment"):
        with Home(name, seed=0) as home:
            spots = home.layout.spots
            for a in spots:
                for b in spots:
                    path = home.routes.route(spots[a], spots[b])
                    assert path[0] == pytest.approx(spots[a]) and path[-1] == pytest.approx(
                        spots[b])
                    assert all(home.routes.clear(p, q) for p, q in itertools.pairwise(path))


def test_same_seed_same_evening_and_profiles_differ() -> None:
    def evening(seed: int) -> list:
        with Home("default", seed=seed, start="19:00", behaviour="late") as home:
            home.advance_to("23:30")
            return [(e.time, e.sensor, e.value) for e in home.hub.events]

    assert evening(5) == evening(5)
    schedule = Schedule(("08:00", "20:00"), ("21:00", "07:00"))
    rng = np.random.default_rng(0)
    forgets = {}
    for name, behaviour in PROFILES.items():
        days = [make_routine(behaviour, schedule, 0.0, 86_400.0, rng) for _ in range(300)]
        doses = [i for day in days for i in day if i.activity == "take_medication"]
        forgets[name] = np.mean([i.forget for i in doses])
    assert forgets["early"] < forgets["middle"] < forgets["late"]


def test_reminder_answers_follow_the_profile() -> None:
    follows = {}
    for name in ("early", "late"):
        with Home("default", seed=4, behaviour=name, script="quiet_evening") as home:
            answers = [home.person.remind("medication") for _ in range(200)]
            follows[name] = np.mean(answers)
    assert follows["early"] > 0.85 > follows["late"]


def _holding_the_pill_box(home: Home) -> None:
    home.place_object("pill_box", on="kitchen_table", at=(5.2, 1.8))
    while home.person.holding is None and home.clock.now < _t("20:10"):
        home.step()
    assert home.person.holding == "pill_box"


def _remind_until_followed(home: Home, topic: str) -> None:
    assert any(home.person.remind(topic) for _ in range(20))


def _pill_box_is_back(home: Home) -> None:
    assert home.person.holding is None
    assert home.semantic_map.where_is("pill_box").parent == "kitchen_table"
    assert home.object_position("pill_box")[:2] == pytest.approx((5.2, 1.8), abs=1e-3)
    steps = []
    home.on_step(steps.append)
    home.advance(3600)  # nothing in hand: the quiet hour is jumped over
    assert len(steps) < 100


def test_a_medication_reminder_while_holding_the_pill_box_carries_on() -> None:
    with Home("default", seed=1, start="19:59", script="takes_medication_2000",
              behaviour="early") as home:
        _holding_the_pill_box(home)
        _remind_until_followed(home, "medication")
        home.advance_to("20:30")
        assert not home.person.events("could_not_find_pill_box")
        assert len(home.person.events("took_medication")) == 1  # no second dose
        _pill_box_is_back(home)


def test_a_stay_inside_reminder_while_holding_puts_the_pill_box_back_first() -> None:
    with Home("default", seed=1, start="19:59", script="takes_medication_2000",
              behaviour="early") as home:
        _holding_the_pill_box(home)
        _remind_until_followed(home, "stay_inside")
        home.advance(300)
        assert not home.person.events("could_not_find_pill_box")
        assert home.person.activity == "in_bed"
        _pill_box_is_back(home)


@pytest.mark.parametrize("seed", range(6))
def test_an_unknown_reminder_is_a_home_error_and_draws_nothing(seed: int) -> None:
    def first_answer(home: Home) -> bool:
        return home.person.remind("medication", modality="video")

    with Home("default", seed=seed, behaviour="late", script="quiet_evening") as home:
        expected = first_answer(home)
    with Home("default", seed=seed, behaviour="late", script="quiet_evening") as home:
        with pytest.raises(HomeError, match=r"topic 'bogus'.*'medication', 'stay_inside'"):
            home.person.remind("bogus")
        with pytest.raises(HomeError, match=r"modality 'telepathy'.*'speech', 'video'"):
            home.person.remind("medication", modality="telepathy")
        assert not home.person.events("reminded")
        assert first_answer(home) == expected


def test_night_wandering_falls_in_the_first_three_hours_of_the_night() -> None:
    schedule = Schedule(("08:00", "20:00"), ("21:00", "07:00"))
    hours = []
    for seed in range(300):
        routine = make_routine(PROFILES["late"], schedule, _t("19:00"), _t("19:00") + 3 * 86_400,
                               np.random.default_rng(seed))
        hours += [(i.time - _t("21:00")) % 86_400 / 3600 for i in routine
                  if i.activity == "go_to_door"]
    assert hours and max(hours) <= 3.0
    assert min(hours) < 0.5 and max(hours) > 2.5  # uniform over the three hours


def test_a_night_already_under_way_at_the_start_is_not_skipped() -> None:
    schedule = Schedule(("08:00", "20:00"), ("21:00", "07:00"))
    start, end = _t("23:00"), _t("23:00") + 6 * 3600
    doors = 0
    for seed in range(200):
        routine = make_routine(PROFILES["late"], schedule, start, end,
                               np.random.default_rng(seed))
        beds = [i.time for i in routine if i.activity == "go_to_bed"]
        assert len(beds) == 1 and start <= beds[0] <= start + 3600
        wanders = [i.time for i in routine if i.activity == "go_to_door"]
        assert all(start <= t <= start + 3 * 3600 for t in wanders)
        doors += len(wanders)
    assert 60 < doors < 140  # the late stage wanders on half the nights


def test_an_unknown_activity_is_a_home_error_and_changes_nothing() -> None:
    with Home("default", seed=0, script="quiet_evening") as home:
        home.person.start("visit:medication_spot")
        for bad in ("dance", "visit:moon"):
            with pytest.raises(HomeError, match="choose from"):
                home.person.start(bad)
        assert [a.target for a in home.person.queue] == ["medication_spot"]
