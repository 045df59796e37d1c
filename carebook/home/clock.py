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
        return cls(parse_time(time))

    def advance(self, seconds: float) -> float:
        """Move time forward by ``seconds`` (>= 0) and return the new time."""
        if seconds < 0:
            raise ValueError("the clock never runs backwards")
        self.now = round(self.now + seconds, 9)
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

    def next_medication(self, t: float) -> float:
        """Absolute time [s] of the first dose due at or after ``t``."""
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
