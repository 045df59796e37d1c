"""The home's simulated clock and the care schedule.

Every episode is reproducible from its seed, so nothing in carebook reads wall time
(DESIGN, "Rules of the house"): sensors timestamp events, the person follows a
routine and the deciders wait, all by this clock.  Time is seconds since midnight of
day 0 of the episode; ``"20:00"`` on day 1 is ``86400 + 72000``.

The schedule holds what the care protocols of seed 000 ("Care-protocols") need: the
medication times and the night window ("after 9 pm") in which leaving the house is
unusual.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from carebook.home.errors import HomeError

DAY = 86_400.0  # [s]


def parse_time(text: str | float) -> float:
    """``"20:00"`` or ``"20:00:30"`` -> seconds since midnight; numbers pass through.

    Raises
    ------
    HomeError
        If ``text`` is not a time of day ``HH:MM`` or ``HH:MM:SS``.
    """
    if isinstance(text, int | float):
        return float(text)
    parts = str(text).split(":")
    if not (len(parts) in (2, 3) and all(p.isdigit() for p in parts)
            and int(parts[0]) < 24 and all(int(p) < 60 for p in parts[1:])):
        raise HomeError(f"expected a time of day HH:MM or HH:MM:SS, got {text!r}")
    hours, minutes, seconds = (int(p) for p in [*parts, "0"][:3])
    return float(hours * 3600 + minutes * 60 + seconds)


def _seconds(value: object) -> float:
    """``value`` as a float if it is a finite number ``>= 0``, else ``nan``."""
    try:
        t = float(value)
    except (TypeError, ValueError):
        return math.nan
    return t if not isinstance(value, bool) and math.isfinite(t) and t >= 0 else math.nan


def _absolute(time: str | float) -> float:
    """``"HH:MM"`` or a finite number of seconds ``>= 0`` -> seconds; else HomeError."""
    if isinstance(time, str):
        return parse_time(time)
    t = _seconds(time)
    if math.isnan(t):
        raise HomeError(f"expected a time HH:MM or a finite number of seconds >= 0 since "
                        f"midnight of day 0, got {time!r}")
    return t


def duration(seconds: float) -> float:
    """``seconds`` as a float if it is a finite number ``>= 0``, else HomeError."""
    t = _seconds(seconds)
    if math.isnan(t):
        backwards = isinstance(seconds, int | float) and seconds < 0
        raise HomeError(f"expected a finite number of seconds >= 0, got {seconds!r}"
                        + (" (the clock never runs backwards)" if backwards else ""))
    return t


def format_time(seconds: float) -> str:
    """Seconds since midnight of day 0 -> ``"HH:MM:SS"`` (with ``"+1d "`` on later days)."""
    day, rest = divmod(float(seconds), DAY)
    h, rest = divmod(int(rest), 3600)
    m, s = divmod(rest, 60)
    prefix = f"+{int(day)}d " if day >= 1 else ""
    return f"{prefix}{h:02d}:{m:02d}:{s:02d}"


@dataclass
class Clock:
    """Simulated time [s since midnight of day 0]; only :class:`~carebook.home.Home`
    advances it.

    Examples
    --------
    >>> clock = Clock.at("19:30")
    >>> _ = clock.advance(1800.0)
    >>> clock.time_of_day
    '20:00:00'
    """

    now: float = 0.0  # [s]

    @classmethod
    def at(cls, time: str | float) -> Clock:
        """A clock showing ``time``: ``"HH:MM"`` of day 0, or seconds since its midnight.

        Raises
        ------
        HomeError
            If ``time`` is not a time of day, or a number of seconds that is not finite
            and ``>= 0``.
        """
        return cls(_absolute(time))

    def next_showing(self, time: str | float) -> float:
        """The time [s] the clock will next show ``time``.

        A time of day ``"HH:MM"`` (or ``"HH:MM:SS"``) is the next moment, now or later,
        at which the clock shows it: ``"01:00"`` at 23:00 is 01:00 tomorrow.  A number
        is an absolute time [s since midnight of day 0] and must not have passed.

        Raises
        ------
        HomeError
            If ``time`` is not a time of day, not a finite number of seconds, or an
            absolute time before now (the clock never runs backwards).
        """
        if isinstance(time, str):
            t = self.day * DAY + parse_time(time)
            return t if t >= self.now - 1e-9 else t + DAY
        t = _absolute(time)
        if t < self.now - 1e-9:
            raise HomeError(f"{format_time(t)} ({t:g} s) has passed: the clock shows "
                            f"{format_time(self.now)} and never runs backwards")
        return max(t, self.now)

    def advance(self, seconds: float) -> float:
        """Move time forward by ``seconds`` (finite, >= 0) and return the new time.

        Raises
        ------
        HomeError
            If ``seconds`` is negative (the clock never runs backwards) or not finite.
        """
        self.now = round(self.now + duration(seconds), 9)
        return self.now

    @property
    def time_of_day(self) -> str:
        return format_time(self.now % DAY)

    @property
    def seconds_of_day(self) -> float:
        return self.now % DAY

    @property
    def day(self) -> int:
        return int(self.now // DAY)

    def __str__(self) -> str:
        return format_time(self.now)


@dataclass(frozen=True)
class Schedule:
    """Medication times and the night window, as ``"HH:MM"`` strings.

    Parameters
    ----------
    medication
        Times of the day at which a dose is due (seed 001 §2.1: "be aware of the
        medication schedule of the user").
    night
        ``(start, end)`` of the night; seed 000's wandering protocol acts "after 9 pm".
    """

    medication: tuple[str, ...] = ("08:00", "20:00")
    night: tuple[str, str] = ("21:00", "07:00")

    def is_night(self, t: float) -> bool:
        """True if time ``t`` [s] falls in the night window (which may wrap midnight)."""
        start, end = parse_time(self.night[0]), parse_time(self.night[1])
        s = t % DAY
        return start <= s < end if start < end else s >= start or s < end

    def medication_times(self) -> list[float]:
        """Dose times as seconds since midnight, sorted."""
        return sorted(parse_time(m) for m in self.medication)

    def next_medication(self, t: float) -> float | None:
        """Absolute time [s] of the first dose due at or after ``t``; ``None`` when the
        schedule has no medication times."""
        if not self.medication:
            return None
        day = (t // DAY) * DAY
        candidates = [day + m + k * DAY for k in (0, 1) for m in self.medication_times()]
        return min(c for c in candidates if c >= t)

    def due(self, t0: float, t1: float) -> list[float]:
        """Absolute dose times in ``[t0, t1)``."""
        out, t = [], t0
        while self.medication and (nxt := self.next_medication(t)) < t1:
            out.append(nxt)
            t = nxt + 1e-6
        return out
