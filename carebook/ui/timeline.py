"""Timeline plot of smart-home sensor events (seed 000, "Smart Home and IoT Devices").

One row per sensor; a bar while a motion sensor is ``active`` or the door contact is
``open``; the person's ground-truth events (``took_medication``, ``opened_door`` ...)
as labelled ticks underneath.  Takes plain data (the hub's events, the person's log),
so it can plot a live home or a saved episode.
"""

from __future__ import annotations

from collections.abc import Sequence

from matplotlib.axes import Axes
from matplotlib.figure import Figure

from carebook.home.clock import format_time
from carebook.home.person import PersonEvent
from carebook.home.sensors import SensorEvent

ON_VALUES = ("active", "open")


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
    ticks = [start + k * (end - start) / 6 for k in range(7)]
    ax.set_xticks(ticks, [format_time(t)[-8:-3] for t in ticks])
    ax.set_xlabel("simulated time")
    return ax
