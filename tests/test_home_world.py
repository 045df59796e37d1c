"""The home as a whole: its pybullet client's lifetime, and running its clock."""

from __future__ import annotations

import gc
import math

import pytest

import carebook.home.world as world
from carebook.home import Home, HomeError, format_time
from carebook.home.bullet import pb


def _clients() -> int:
    """pybullet clients connected in this process."""
    return sum(pb.getConnectionInfo(i)["isConnected"] for i in range(1024))


@pytest.mark.parametrize("bad", [{"behaviour": "bogus"}, {"script": "nope"},
                                 {"start": "25:00"}])
def test_a_bad_argument_is_a_home_error_and_leaks_no_client(bad: dict) -> None:
    before = _clients()
    for _ in range(3):
        with pytest.raises(HomeError):
            Home("default", **bad)
    assert _clients() == before


def test_a_failure_while_building_leaks_no_client(monkeypatch: pytest.MonkeyPatch) -> None:
    def broken(layout: object) -> None:
        raise HomeError("no routes")

    monkeypatch.setattr(world, "RouteGraph", broken)
    before = _clients()
    with pytest.raises(HomeError, match="no routes"):
        Home("default")
    assert _clients() == before


def test_a_home_dropped_without_close_lets_its_client_go() -> None:
    before = _clients()
    home = Home("default")
    assert _clients() == before + 1
    del home
    gc.collect()
    assert _clients() == before
    home = Home("default")
    home.close()
    home.close()  # closing twice is harmless
    assert _clients() == before


@pytest.mark.parametrize("start", [math.nan, -5.0, math.inf, "bogus", None])
def test_a_start_that_is_no_time_is_a_home_error(start: object) -> None:
    with pytest.raises(HomeError, match="expected a time"):
        Home("default", start=start)


def test_advance_to_a_time_of_day_already_passed_runs_to_tomorrow() -> None:
    with Home("default", seed=0, start="23:00", script="quiet_evening") as home:
        home.advance_to("01:00")
        assert format_time(home.clock.now) == "+1d 01:00:00"
        home.advance_to("01:00")  # the clock shows it now: nothing to run
        assert format_time(home.clock.now) == "+1d 01:00:00"
        home.advance_to("00:30")
        assert format_time(home.clock.now) == "+2d 00:30:00"


def test_running_the_clock_backwards_or_to_nonsense_is_a_home_error() -> None:
    with Home("default", seed=0, start="20:00", script="quiet_evening") as home:
        now = home.clock.now
        with pytest.raises(HomeError, match="has passed"):
            home.advance_to(now - 60.0)
        for bad in (-100.0, math.nan, math.inf, "ten"):
            with pytest.raises(HomeError, match="seconds >= 0"):
                home.advance(bad)
        with pytest.raises(HomeError, match="HH:MM"):
            home.advance_to("bogus")
        assert home.clock.now == now
        home.advance_to(now + 60.0)  # an absolute time still ahead
        assert home.clock.now == now + 60.0
