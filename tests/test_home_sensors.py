"""Smart-home sensors and hub: events, state, subscribers, and injected faults."""

from __future__ import annotations

import pytest

from carebook.home import Delay, Dropout, Home, Hub, Stuck, parse_time


def _t(text: str) -> float:
    return parse_time(text)


def _walk_to_kitchen(home: Home) -> None:
    home.person.intentions.clear()
    home.person.start("visit:medication_spot")
    home.advance(60)


def test_motion_sensors_report_active_then_inactive() -> None:
    with Home("default", seed=0, start="10:00", script="quiet_evening") as home:
        t0 = home.clock.now
        home.person.intentions.clear()
        home.person.start("visit:medication_spot")
        last_motion = None  # the last step at which the person was still walking
        while home.clock.now < t0 + 60:
            home.step()
            if home.person.moving:
                last_motion = home.clock.now
        assert last_motion is not None and last_motion < t0 + 30
        kitchen = home.hub.events_since(t0, "motion_kitchen")
        assert [e.value for e in kitchen] == ["active", "inactive"]
        timeout = home.options.sensors.motion_timeout
        # a PIR sensor turns inactive exactly its timeout after the last motion it saw
        # (the person stopped at the medication spot, in the kitchen)
        assert kitchen[1].time == pytest.approx(last_motion + timeout, abs=1e-6)
        medication = home.hub.events_since(t0, "motion_medication")
        assert [e.value for e in medication] == ["active", "inactive"]
        assert medication[1].time == pytest.approx(last_motion + timeout, abs=1e-6)
        assert all(e.received == e.time for e in home.hub.events)
        assert home.hub.state("motion_kitchen") == "inactive"
        assert home.hub.state("motion_bedroom") == "inactive"
        assert not home.hub.events_since(t0, "motion_bedroom")


def test_subscribers_get_events_and_can_unsubscribe() -> None:
    with Home("default", seed=0, start="10:00", script="quiet_evening") as home:
        everything, kitchen = [], []
        home.hub.subscribe(everything.append)
        stop = home.hub.subscribe(kitchen.append, sensor="motion_kitchen")
        _walk_to_kitchen(home)
        assert kitchen and all(e.sensor == "motion_kitchen" for e in kitchen)
        assert set(kitchen) <= set(everything)
        stop()
        n = len(kitchen)
        _walk_to_kitchen(home)
        assert len(kitchen) == n


def test_dropout_loses_events_in_its_window() -> None:
    with Home("default", seed=0, start="10:00", script="quiet_evening") as home:
        t0 = home.clock.now
        home.hub.inject(Dropout("motion_kitchen", start=t0, end=t0 + 3600))
        _walk_to_kitchen(home)
        assert not home.hub.events_since(t0, "motion_kitchen")
        assert home.hub.events_since(t0, "motion_medication")  # others unaffected


def test_delay_shifts_delivery_but_keeps_the_time_it_happened() -> None:
    with Home("default", seed=0, start="10:00", script="quiet_evening") as home:
        t0 = home.clock.now
        home.hub.inject(Delay("motion_medication", seconds=30.0))
        seen = []
        home.hub.subscribe(lambda e: seen.append((home.clock.now, e)), "motion_medication")
        home.person.intentions.clear()
        home.person.start("visit:medication_spot")
        home.advance(20)
        assert home.hub.state("motion_medication") == "inactive"  # not delivered yet
        home.advance(40)
        event = home.hub.events_since(t0, "motion_medication")[0]
        assert event.received == pytest.approx(event.time + 30.0)
        assert seen[0][0] >= event.received


def test_stuck_sensor_keeps_its_value() -> None:
    with Home("default", seed=0, start="21:55", script="opens_door_2200") as home:
        home.hub.inject(Stuck("front_door_contact", value="closed"))
        home.advance_to("22:02")
        assert home.door_open("front")  # the door really is open
        assert home.hub.state("front_door_contact") == "closed"
        assert not home.hub.events_since(parse_time("21:55"), "front_door_contact")
        home.hub.clear_faults()


def test_unknown_sensor_fault_is_refused() -> None:
    with Home("default") as home, pytest.raises(KeyError, match="unknown sensor"):
        home.hub.inject(Dropout("smoke_alarm"))


def test_every_layout_sensor_is_on_the_hub() -> None:
    for name in ("default", "apartment"):
        with Home(name) as home:
            assert set(home.hub.sensor_ids) == {s.id for s in home.layout.sensors}
            kinds = {s.kind for s in home.layout.sensors}
            assert kinds == {"motion", "contact"}


def test_a_stuck_sensor_shows_its_real_value_again_when_the_fault_ends() -> None:
    with Home("default", seed=1, start="19:55", script="takes_medication_2000") as home:
        home.hub.inject(Stuck("motion_medication", start=_t("19:56"), end=_t("20:30"),
                              value="active"))
        home.advance_to("21:00")
        assert home.sensors["motion_medication"].value == "inactive"
        assert home.hub.state("motion_medication") == "inactive"
        events = home.hub.events_since(_t("19:55"), "motion_medication")
        assert [(e.time, e.value) for e in events] == [(_t("19:56"), "active"),
                                                        (_t("20:30"), "inactive")]


def test_clearing_a_stuck_fault_brings_back_the_real_value() -> None:
    with Home("default", seed=1, start="19:55", script="takes_medication_2000") as home:
        home.hub.inject(Stuck("motion_medication", value="active"))
        home.advance_to("20:30")
        assert home.hub.state("motion_medication") == "active"
        home.hub.clear_faults()
        home.advance(1.0)
        assert home.hub.state("motion_medication") == "inactive"
        assert home.hub.events[-1].time == pytest.approx(_t("20:30"))


def test_a_stuck_window_in_a_quiet_evening_is_stamped_at_its_start_and_end() -> None:
    """The clock jumps over quiet hours; it must not jump over a fault's start or end."""
    with Home("default", seed=1, start="19:00", script="quiet_evening") as home:
        home.hub.inject(Stuck("front_door_contact", start=_t("19:30"), end=_t("19:40"),
                              value="open"))
        home.advance_to("21:00")
        events = home.hub.events_since(0.0, "front_door_contact")
        assert [(e.time, e.value) for e in events] == [(_t("19:30"), "open"),
                                                        (_t("19:40"), "closed")]
    with Home("default", seed=1, start="19:00", script="quiet_evening") as home:
        home.hub.inject(Stuck("front_door_contact", start=_t("19:30"), value="open"))
        home.advance_to("19:35")
        assert home.hub.state("front_door_contact") == "open"
        assert home.hub.events[-1].time == _t("19:30")


def test_a_delay_that_ends_keeps_the_sensors_events_in_order() -> None:
    hub = Hub()
    hub.register("m", "motion", "inactive")
    hub.inject(Delay("m", start=0.0, end=5.0, seconds=30.0))
    hub.report(1.0, "m", "active")  # delayed to 31 s
    hub.report(10.0, "m", "inactive")  # after the delay: must not overtake it
    for t in range(60):
        hub.deliver(float(t))
    assert hub.state("m") == "inactive"
    assert [e.value for e in hub.events] == ["active", "inactive"]
    assert [e.time for e in hub.events] == [1.0, 10.0]
