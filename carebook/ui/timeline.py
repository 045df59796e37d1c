"""Timeline plot of smart-home sensor events (seed 000, "Smart Home and IoT Devices").

One row per sensor; a bar while a motion sensor is ``active`` or the door contact is
``open``; the person's ground-truth events (``took_medication``, ``opened_door`` ...)
as labelled ticks underneath.  Takes plain data (the hub's events, the person's log),
so it can plot a live home or a saved episode.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from carebook.home.clock import format_time
from carebook.home.person import PersonEvent
from carebook.home.sensors import SensorEvent

ON_VALUES = ("active", "open")
#: Tick spacings [s] a reader can count in: seconds, minutes, hours, days.
TICK_STEPS = (1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800,
              3600, 7200, 10800, 21600, 43200, 86400)


def time_ticks(start: float, end: float, most: int = 8) -> tuple[list[float], list[str]]:
    """Tick positions and labels for a time axis from ``start`` to ``end`` [s].

    Parameters
    ----------
    start, end
        The axis limits, seconds since midnight of day 0.
    most
        The largest number of ticks wanted.

    Returns
    -------
    ticks, labels
        Ticks on whole multiples of the smallest step in :data:`TICK_STEPS` that gives at
        most ``most`` ticks; labels are ``HH:MM`` when the step is whole minutes, else
        ``HH:MM:SS`` (with ``+1d`` on later days), so no two ticks read the same.
    """
    span = max(end - start, 0.0)
    step = next((s for s in TICK_STEPS if span / s < most), None)
    if step is None:
        step = TICK_STEPS[-1] * math.ceil(span / (TICK_STEPS[-1] * (most - 1)))
    first, last = math.ceil(start / step - 1e-9), math.floor(end / step + 1e-9)
    ticks = [float(k * step) for k in range(first, last + 1)]
    labels = [format_time(t) if step % 60 else format_time(t)[:-3] for t in ticks]
    return ticks, labels


def sensor_intervals(events: Sequence[SensorEvent], end: float) -> dict[str, list[tuple]]:
    """``{sensor: [(start, duration), ...]}`` of the periods each sensor was on."""
    spans: dict[str, list[tuple]] = {}
    since: dict[str, float] = {}
    for e in sorted(events, key=lambda e: (e.time, e.sensor)):
        spans.setdefault(e.sensor, [])
        if e.value in ON_VALUES:
            since.setdefault(e.sensor, e.time)
        elif e.sensor in since:
            t0 = since.pop(e.sensor)
            spans[e.sensor].append((t0, e.time - t0))
    for sensor, t0 in since.items():
        spans[sensor].append((t0, max(0.0, end - t0)))
    return spans


def plot_sensor_timeline(events: Sequence[SensorEvent], start: float, end: float,
                         sensors: Sequence[str] | None = None,
                         person_log: Sequence[PersonEvent] = (), ax: Axes | None = None) -> Axes:
    """Draw sensor on-periods between ``start`` and ``end`` [s] on ``ax`` (or a new figure)."""
    if ax is None:
        fig = Figure(figsize=(10, 3.5))
        ax = fig.add_subplot()
    spans = sensor_intervals([e for e in events if e.time <= end], end)
    names = list(sensors) if sensors is not None else sorted(spans)
    for row, name in enumerate(names):
        bars = [(t0, d) for t0, d in spans.get(name, []) if t0 + d >= start]
        ax.broken_barh(bars, (row - 0.35, 0.7),
                       color="tab:red" if "door" in name else "tab:blue")
    shown = [e for e in person_log if start <= e.time <= end and e.what != "reminded"]
    for e in shown:
        ax.axvline(e.time, color="0.6", lw=0.8, ls=":")
        ax.text(e.time, len(names) - 0.3, e.what.replace("_", " "), rotation=60,
                fontsize=7, va="bottom")
    ax.set_yticks(range(len(names)), names)
    ax.set_ylim(-0.7, len(names) + (1.8 if shown else 0.0))
    ax.set_xlim(start, end)
    ax.set_xticks(*time_ticks(start, end))
    ax.set_xlabel("simulated time")
    return ax
