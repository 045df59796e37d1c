"""The simulated clock and the care schedule."""

from __future__ import annotations

import pytest

from carebook.home import Clock, Home, Schedule, format_time, parse_time


def test_parse_and_format() -> None:
    assert parse_time("20:00") == 72_000.0
    assert parse_time("20:00:30") == 72_030.0
    assert format_time(72_000.0) == "20:00:00"
    assert format_time(86_400.0 + 3600) == "+1d 01:00:00"


def test_clock_only_moves_forward() -> None:
    clock = Clock.at("19:30")
    clock.advance(1800)
    assert clock.time_of_day == "20:00:00"
    with pytest.raises(ValueError, match="backwards"):
        clock.advance(-1)


def test_schedule_night_wraps_midnight_and_next_dose() -> None:
    schedule = Schedule(("08:00", "20:00"), ("21:00", "07:00"))
    assert schedule.is_night(parse_time("22:00")) and schedule.is_night(parse_time("03:00"))
    assert not schedule.is_night(parse_time("20:59"))
    assert schedule.next_medication(parse_time("09:00")) == parse_time("20:00")
    assert schedule.next_medication(parse_time("21:00")) == 86_400 + parse_time("08:00")
    assert schedule.due(0, 86_400) == [parse_time("08:00"), parse_time("20:00")]


def test_home_time_comes_from_its_clock() -> None:
    with Home("apartment", start="18:00") as home:
        assert home.schedule.medication == ("09:00", "21:00")  # from the layout
        home.advance(3 * 3600)
        assert home.clock.time_of_day == "21:00:00"
        home.advance_to("22:30")
        assert home.clock.time_of_day == "22:30:00"
        assert home.schedule.is_night(home.clock.now)


def test_a_schedule_without_doses_has_no_next_dose() -> None:
    schedule = Schedule((), ("21:00", "07:00"))
    assert schedule.next_medication(parse_time("09:00")) is None
    assert schedule.due(0.0, 3 * 86_400.0) == []
