"""Smart-home sensors and their hub (seed 000, "Smart Home and IoT Devices").

The seed's robot learns about the person from commercial IoT devices: motion sensors,
a multipurpose (contact) sensor on the front door, and a hub that forwards their
events through a local server.  Here the devices are simulated over the home's clock:

* :class:`MotionSensor` — ``active`` while the person moves inside its zone (a room, or
  a disc around a spot such as the medication spot), ``inactive`` after
  ``SensorOptions.motion_timeout`` seconds without motion, as a PIR sensor reports;
* :class:`ContactSensor` — ``open`` / ``closed`` as a door's leaf moves;
* :class:`Hub` — the local server: an event log, the latest state of every sensor,
  subscribers called on every delivered event, and injected faults
  (:class:`Dropout`, :class:`Delay`, :class:`Stuck`) so protocols can be tested against
  unreliable devices.  Every event carries the simulated time it happened and the time
  the hub received it.
"""

from __future__ import annotations

import heapq
from collections.abc import Callable
from dataclasses import asdict, dataclass, field

import numpy as np

from carebook.home.layout import Layout, SensorSpec


@dataclass(frozen=True)
class SensorOptions:
    """How the simulated smart-home sensors respond (seed 000, "Smart Home and IoT Devices")."""

    motion_timeout: float = 20.0  # [s] without motion before a motion sensor reports inactive
    motion_detects_robot: bool = False  # whether the robot's motion triggers motion sensors


@dataclass(frozen=True, order=True)
class SensorEvent:
    """One state change reported by a sensor.

    ``time`` is when it happened, ``received`` when the hub got it (later under a
    :class:`Delay` fault), both [s] on the home clock.
    """

    time: float
    sensor: str
    kind: str  # "motion" or "contact"
    value: str  # "active"/"inactive" or "open"/"closed"
    received: float

    def to_dict(self) -> dict:
        return asdict(self)


class MotionSensor:
    """A PIR motion sensor watching a room rectangle or a disc around a spot."""

    kind = "motion"

    def __init__(self, spec: SensorSpec, layout: Layout, options: SensorOptions) -> None:
        self.id = spec.id
        self.options = options
        if spec.room is not None:
            self.rect: tuple[float, float, float, float] | None = layout.rooms[spec.room].rect
            self.disc: tuple[float, float, float] | None = None
        else:
            x, y = layout.spots[spec.spot]
            self.rect, self.disc = None, (x, y, spec.radius)
        self.value = "inactive"
        self.last_motion = -np.inf

    def sees(self, x: float, y: float) -> bool:
        """True if the point ``(x, y)`` is inside the sensor's zone."""
        rect = self.rect
        if rect is not None:
            return rect[0] <= x <= rect[2] and rect[1] <= y <= rect[3]
        cx, cy, r = self.disc
        return (x - cx) ** 2 + (y - cy) ** 2 <= r * r

    def poll(self, now: float, movers: list[tuple[float, float]]) -> list[tuple[float, str]]:
        """Update from the moving bodies' positions; return ``(time, value)`` changes."""
        changes = []
        if self.value == "active" and now - self.last_motion >= self.options.motion_timeout:
            self.value = "inactive"
            changes.append((self.last_motion + self.options.motion_timeout, "inactive"))
        for x, y in movers:  # (a loop, not any() over a generator: this runs every step)
            if self.sees(x, y):
                self.last_motion = now
                if self.value != "active":
                    self.value = "active"
                    changes.append((now, "active"))
                break
        return changes

    def next_change(self) -> float:
        """Time at which the sensor would turn inactive if nothing moves [s]."""
        if self.value == "active":
            return self.last_motion + self.options.motion_timeout
        return np.inf


class ContactSensor:
    """A multipurpose contact sensor on a door leaf."""

    kind = "contact"

    def __init__(self, spec: SensorSpec) -> None:
        self.id = spec.id
        self.door = spec.door
        self.value = "closed"

    def poll(self, now: float, door_open: bool) -> list[tuple[float, str]]:
        value = "open" if door_open else "closed"
        if value == self.value:
            return []
        self.value = value
        return [(now, value)]


@dataclass(frozen=True)
class Fault:
    """A fault on one sensor during ``[start, end)`` [s] (``end=None``: forever)."""

    sensor: str
    start: float = 0.0
    end: float | None = None

    def active(self, t: float) -> bool:
        return self.start <= t and (self.end is None or t < self.end)


@dataclass(frozen=True)
class Dropout(Fault):
    """Events are lost with probability ``probability`` (the Zigbee link drops them)."""

    probability: float = 1.0


@dataclass(frozen=True)
class Delay(Fault):
    """Events reach the hub ``seconds`` late (the cloud round trip of seed 000)."""

    seconds: float = 30.0


@dataclass(frozen=True)
class Stuck(Fault):
    """The sensor keeps reporting ``value`` whatever happens."""

    value: str = "inactive"


@dataclass
class Hub:
    """The smart hub and local server: event log, latest states, subscribers, faults.

    Each sensor's events reach the hub in the order they happened, also while a
    :class:`Delay` holds them back.  A :class:`Stuck` sensor shows its value from the
    fault's start (or its injection, if later) and its real value again from the
    fault's end or :meth:`clear_faults`; both changes are stamped with those times.

    Parameters
    ----------
    seed
        Seeds the random draws of :class:`Dropout` faults.
    """

    seed: int = 0
    events: list[SensorEvent] = field(default_factory=list)
    faults: list[Fault] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._rng = np.random.default_rng(self.seed)
        self._states: dict[str, str] = {}  # delivered
        self._kinds: dict[str, str] = {}
        self._truth: dict[str, str] = {}  # what the sensor really reads
        self._sent: dict[str, tuple[float, str]] = {}  # last queued (received, value)
        self._pending: list[tuple[float, int, SensorEvent]] = []
        self._counter = 0
        self._now = -np.inf  # the last delivery time
        self._since: dict[int, float] = {}  # id(Stuck) -> when it began to apply
        self._done: set[tuple[int, float]] = set()  # Stuck boundaries already applied
        self._subscribers: list[tuple[str | None, Callable[[SensorEvent], None]]] = []

    # -- sensors report -------------------------------------------------------------
    def register(self, sensor_id: str, kind: str, value: str) -> None:
        """Declare a sensor and its initial state."""
        self._kinds[sensor_id] = kind
        self._states[sensor_id] = self._truth[sensor_id] = value
        self._sent[sensor_id] = (-np.inf, value)

    def report(self, time: float, sensor_id: str, value: str) -> None:
        """A sensor reports a change that happened at ``time``; faults apply here."""
        self._stuck_boundaries(sensor_id, time)
        self._truth[sensor_id] = value
        if self._fault(Stuck, sensor_id, time) is not None:
            return
        dropout = self._fault(Dropout, sensor_id, time)
        if dropout is not None and self._rng.random() < dropout.probability:
            return
        self._queue(time, sensor_id, value)

    def _queue(self, time: float, sensor_id: str, value: str) -> None:
        """Send one event over the (maybe delayed) link, after the sensor's last one."""
        delay = self._fault(Delay, sensor_id, time)
        received = max(time + (delay.seconds if delay is not None else 0.0),
                       self._sent[sensor_id][0])
        self._sent[sensor_id] = (received, value)
        event = SensorEvent(time, sensor_id, self._kinds[sensor_id], value, received)
        self._counter += 1
        heapq.heappush(self._pending, (received, self._counter, event))

    def _shown(self, sensor_id: str, t: float) -> str:
        """What the sensor shows at ``t``: a Stuck fault's value, or its real value."""
        stuck = self._fault(Stuck, sensor_id, t)
        return stuck.value if stuck is not None else self._truth[sensor_id]

    def _boundaries(self, sensor_id: str | None = None) -> list[tuple[float, Stuck]]:
        """Start and end times of the Stuck faults (of one sensor) not yet applied."""
        out = []
        for fault in self.faults:
            if isinstance(fault, Stuck) and sensor_id in (None, fault.sensor):
                since = self._since.get(id(fault), fault.start)
                out += [(t, fault) for t in (since, fault.end)
                        if t is not None and (id(fault), t) not in self._done]
        return sorted(out, key=lambda b: b[0])

    def _stuck_boundaries(self, sensor_id: str, until: float) -> None:
        """Apply the starts and ends of Stuck faults on a sensor up to ``until``."""
        for t, fault in self._boundaries(sensor_id):
            if t > until:
                break
            self._done.add((id(fault), t))
            shown = self._shown(sensor_id, t)
            if shown != self._sent[sensor_id][1]:
                self._queue(t, sensor_id, shown)

    def deliver(self, now: float) -> list[SensorEvent]:
        """Deliver every event received by ``now``: log it, update state, notify."""
        self._now = now
        for sensor_id in {f.sensor for f in self.faults if isinstance(f, Stuck)}:
            self._stuck_boundaries(sensor_id, now)
        delivered = []
        while self._pending and self._pending[0][0] <= now:
            _, _, event = heapq.heappop(self._pending)
            if self._states.get(event.sensor) == event.value:
                continue
            self._states[event.sensor] = event.value
            self.events.append(event)
            delivered.append(event)
            for wanted, callback in list(self._subscribers):
                if wanted is None or wanted == event.sensor:
                    callback(event)
        return delivered

    def next_delivery(self) -> float:
        """Time of the next pending delivery [s] (``inf`` if none)."""
        return self._pending[0][0] if self._pending else np.inf

    def next_fault_change(self, now: float) -> float:
        """When a :class:`Stuck` fault next starts or ends [s] (``inf``: never); ``now``
        if one is due and not yet applied."""
        boundaries = self._boundaries()
        return max(now, boundaries[0][0]) if boundaries else np.inf

    # -- faults -----------------------------------------------------------------------
    def inject(self, fault: Fault) -> Fault:
        """Add a fault (:class:`Dropout`, :class:`Delay` or :class:`Stuck`).

        A Stuck fault that starts before the last delivery applies from then on.
        """
        if fault.sensor not in self._kinds:
            raise KeyError(f"unknown sensor {fault.sensor!r}; known: {sorted(self._kinds)}")
        self.faults.append(fault)
        if isinstance(fault, Stuck):
            self._since[id(fault)] = max(fault.start, self._now)
        return fault

    def clear_faults(self) -> None:
        """Remove every fault; stuck sensors show their real values again from the last
        delivery on."""
        stuck = {f.sensor for f in self.faults if isinstance(f, Stuck) and f.active(self._now)}
        self.faults.clear()
        self._since.clear()
        self._done.clear()
        for sensor_id in sorted(stuck):
            if self._truth[sensor_id] != self._sent[sensor_id][1]:
                self._queue(max(self._now, 0.0), sensor_id, self._truth[sensor_id])

    def _fault(self, kind: type, sensor_id: str, t: float) -> Fault | None:
        for fault in self.faults:
            if isinstance(fault, kind) and fault.sensor == sensor_id and fault.active(t):
                return fault
        return None

    # -- what the robot reads ------------------------------------------------------------
    def state(self, sensor_id: str) -> str:
        """Latest delivered value of a sensor (the seed's "sensor monitor" task)."""
        return self._states[sensor_id]

    @property
    def states(self) -> dict[str, str]:
        return dict(self._states)

    @property
    def sensor_ids(self) -> list[str]:
        return list(self._kinds)

    def events_since(self, t: float, sensor: str | None = None) -> list[SensorEvent]:
        """Delivered events that happened at or after ``t`` (optionally of one sensor)."""
        return [e for e in self.events if e.time >= t and (sensor is None or e.sensor == sensor)]

    def subscribe(self, callback: Callable[[SensorEvent], None],
                  sensor: str | None = None) -> Callable[[], None]:
        """Call ``callback(event)`` for each delivered event; returns an unsubscribe."""
        entry = (sensor, callback)
        self._subscribers.append(entry)
        return lambda: self._subscribers.remove(entry)
