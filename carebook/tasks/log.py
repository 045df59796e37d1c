"""The episode log: one JSON object per line, one line per thing that happened.

DESIGN, "Contracts between rooms": "Episode log: JSON lines, one event per line (sensor
event, task call, outcome, belief, decision), enough to replay and to plot."  Every
event has ``t`` (simulated seconds on the home's clock) and ``event`` (``sensor``,
``trigger``, ``plan``, ``node``, ``task``, ``outcome``, ``did``, ``replan``, ``call``,
``verdict``, the navigation's ``nav_replan`` and ``nav_drive``
(:mod:`carebook.skills.navigation.replan_log`) ...); the rest is the event's own plain
data.  The log is kept in memory and
saved in one atomic write (:mod:`carebook.atomic`), so a crash never leaves half a log.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from carebook.atomic import write_text
from carebook.errors import CarebookError
from carebook.text_files import read_text


class LogError(CarebookError):
    """An episode log that cannot be read (names the file and line)."""


class EpisodeLog:
    """An in-memory JSON-lines log over a clock.

    Parameters
    ----------
    clock
        Returns the simulated time [s] stamped on each event.
    """

    def __init__(self, clock: Callable[[], float] = lambda: 0.0) -> None:
        self.clock = clock
        self.events: list[dict[str, Any]] = []
        self._listeners: list[Callable[[dict[str, Any]], None]] = []

    def write(self, event: str, **data: Any) -> dict[str, Any]:
        """Add one event stamped with the clock's time; returns it."""
        entry = {"t": round(float(data.pop("t", self.clock())), 3), "event": event, **data}
        json.dumps(entry)  # a value the log cannot hold fails here, not when saving
        self.events.append(entry)
        for listener in list(self._listeners):
            listener(entry)
        return entry

    def listen(self, callback: Callable[[dict[str, Any]], None]) -> Callable[[], None]:
        """Call ``callback(event)`` for each new event (a live view); returns an unsubscribe."""
        self._listeners.append(callback)
        return lambda: self._listeners.remove(callback)

    def of(self, *kinds: str) -> list[dict[str, Any]]:
        """The events of the given kinds, in order."""
        return [e for e in self.events if e["event"] in kinds]

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return iter(self.events)

    def __len__(self) -> int:
        return len(self.events)

    def dumps(self) -> str:
        return "".join(json.dumps(e, sort_keys=False) + "\n" for e in self.events)

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the log as JSON lines, atomically."""
        return write_text(path, self.dumps())

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> EpisodeLog:
        """Read a log written by :meth:`save`.

        Raises
        ------
        LogError
            If the file is missing or a line is not a JSON event (file and line named).
        """
        path = Path(path)
        text = read_text(path, lambda why: LogError(f"{path}: {why}"),
                         missing="there is no such episode log")
        log = cls()
        for number, line in enumerate(text.splitlines(), 1):
            if not line.strip():
                continue
            try:
                entry = json.loads(line)
            except json.JSONDecodeError as error:
                raise LogError(f"{path}:{number}:{error.colno}: not JSON: {error.msg}") from None
            if not isinstance(entry, dict) or "event" not in entry or "t" not in entry:
                raise LogError(f"{path}:{number}:1: an event needs 't' and 'event'")
            log.events.append(entry)
        return log
