"""A care protocol as data: domain, problem template and the protocol file that binds
them to the home (seed 000, "The SAR platform"; DESIGN, "Rules of the house").

``pddl/<name>/protocol.yaml`` holds the trigger, the facts the executive writes from the
home, how each PDDL object binds to the home (landmarks -> rooms, sensors -> hub sensor
ids, messages -> words, media -> files in ``assets/media``, contacts -> numbers) and the
task each action runs.  A sensing pair (``X_success``/``X_fail``) maps to one task whose
outcome picks the branch.  Actions a customisation adds from the wildcard template bind
through ``templates`` (``"call_*"``: every call the caregiver's answers add).

:func:`load_protocol` checks everything against the domain, the problem and the home's
layout and refuses, naming the file and the action or object, a domain action with no
binding, an argument that is no parameter, a task that does not exist, and an object
bound to a sensor, room or media file the home does not have.  A new protocol is a new
folder of files; no Python.
"""

from __future__ import annotations

import fnmatch
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from carebook.errors import CarebookError
from carebook.pddl import Domain, Problem, load_domain, load_problem, parse_domain, parse_problem
from carebook.resources import asset_path, pddl_path
from carebook.tasks.bindings import Bindings, Contact, Media, Message, SensorBinding
from carebook.tasks.contract import TaskCall
from carebook.tasks.registry import task_names, task_spec
from carebook.text_files import read_text

#: what a task parameter of this name must be bound to
ROLES = {"sensor": "sensors", "message": "messages", "video": "media", "contact": "contacts"}


class ProtocolError(CarebookError):
    """A protocol file the executive cannot run: names the file and what is wrong."""


@dataclass(frozen=True)
class ActionBinding:
    """The task an action runs: arguments are literals or ``?param`` of the action;
    ``true_if`` is the task outcome that makes a sensing action's observation true
    (default: the observed predicate's name), or that a plain action succeeds with
    (default: the task's first outcome)."""

    task: str
    args: tuple[str, ...] = ()
    true_if: str | None = None


@dataclass(frozen=True)
class Trigger:
    """A condition that starts the protocol: a hub sensor event or a scheduled dose."""

    sensor: str | None = None
    becomes: str | None = None
    night: bool | None = None
    near_dose: float | None = None  # [s] only this close to a scheduled dose
    schedule: str | None = None  # "medication": at each dose time

    def describe(self) -> str:
        if self.schedule:
            return f"the {self.schedule} time on the schedule"
        when = " at night" if self.night else ""
        return f"{self.sensor} {self.becomes}{when}"


@dataclass(frozen=True)
class CareProtocol:
    """A loaded, checked protocol (see the module docstring)."""

    name: str
    file: Path
    domain: Domain
    problem: Problem
    bindings: Bindings
    actions: dict[str, ActionBinding]
    triggers: tuple[Trigger, ...]
    facts: dict[str, Any]
    episode: dict[str, Any] = field(default_factory=dict)
    version: int = 0

    def binding(self, action: str) -> ActionBinding:
        return self.actions[action]

    def call_for(self, grounded: str) -> TaskCall:
        """The task call for a grounded plan action, e.g. ``"notify medicine_robot_msg"``."""
        name, *values = grounded.split(" ")
        schema = self.domain.action(name)
        binding = self.actions[name]
        params = {p.name: v for p, v in zip(schema.parameters, values, strict=True)}
        return TaskCall(binding.task, tuple(params[a] if a.startswith("?") else a
                                            for a in binding.args))


def protocol_file(name_or_path: str | os.PathLike[str]) -> Path:
    """``medication`` -> ``pddl/medication/protocol.yaml``; a folder -> its protocol.yaml."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml"):
        return path
    if path.is_dir():
        return path / "protocol.yaml"
    return pddl_path(str(name_or_path), "protocol.yaml")


def load_protocol(name_or_path: str | os.PathLike[str], layout: Any, *,
                  domain: Domain | str | None = None, problem: Problem | str | None = None,
                  version: int = 0) -> CareProtocol:
    """Read and check a protocol against a home ``layout``.

    Parameters
    ----------
    name_or_path
        A protocol name (``"medication"``), its folder or its ``protocol.yaml``.
    layout
        The home's :class:`~carebook.home.Layout` (rooms, sensors).
    domain, problem
        A customised domain and problem (objects or PDDL text) to run instead of the
        folder's files -- a stored version binds through the same file.
    version
        The stored version number, for logs.

    Raises
    ------
    ProtocolError
        Naming the file and the action, object or field that is wrong.
    PddlError
        For a domain or problem file with a mistake (file, line and column).
    """
    file = protocol_file(name_or_path)
    text = read_text(file, lambda why: ProtocolError(f"{file}: {why}"),
                     missing="there is no such protocol file (a protocol folder holds "
                             "domain.pddl, problem.pddl and protocol.yaml)")
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f":{mark.line + 1}:{mark.column + 1}" if mark else ""
        raise ProtocolError(f"{file}{where}: not YAML: {getattr(error, 'problem', error)}") \
            from None
    if not isinstance(data, dict):
        raise ProtocolError(f"{file}: expected a mapping of protocol fields")
    reader = _Reader(file, data)
    name = str(data.get("protocol") or file.parent.name)
    if isinstance(domain, str):
        domain = parse_domain(domain, f"<{name} v{version} domain>")
    if domain is None:
        domain = load_domain(file.parent / reader.text("domain", "domain.pddl"))
    if isinstance(problem, str):
        problem = parse_problem(problem, f"<{name} v{version} problem>", domain)
    if problem is None:
        problem = load_problem(file.parent / reader.text("problem", "problem.pddl"), domain)
    bindings = reader.bindings(layout)
    actions = reader.actions(domain)
    triggers = reader.triggers(layout)
    facts = reader.mapping("facts")
    protocol = CareProtocol(name, file, domain, problem, bindings, actions, triggers, facts,
                            reader.mapping("episode"), version)
    _check_objects(protocol, reader)
    return protocol


class _Reader:
    """Field-by-field reading of one protocol file; every error names the file."""

    def __init__(self, file: Path, data: dict) -> None:
        self.file, self.data = file, data

    def error(self, where: str, what: str) -> ProtocolError:
        return ProtocolError(f"{self.file}: {where}: {what}")

    def text(self, key: str, default: str) -> str:
        value = self.data.get(key, default)
        if not isinstance(value, str):
            raise self.error(key, "expected a file name")
        return value

    def mapping(self, key: str) -> dict:
        value = self.data.get(key) or {}
        if not isinstance(value, dict):
            raise self.error(key, "expected a mapping")
        return value

    def entries(self, key: str) -> dict[str, dict]:
        out = {}
        for name, body in self.mapping(key).items():
            if not isinstance(body, dict):
                raise self.error(f"{key}.{name}", "expected a mapping")
            out[str(name)] = body
        return out

    def bindings(self, layout: Any) -> Bindings:
        rooms = set(layout.rooms)
        hub = {s.id for s in layout.sensors}
        landmarks = {}
        for name, room in self.mapping("landmarks").items():
            if room != "charging_station" and room not in rooms:
                raise self.error(f"landmarks.{name}", f"the home has no room {room!r}; rooms: "
                                 f"{', '.join(sorted(rooms))} (or charging_station)")
            landmarks[str(name)] = str(room)
        sensors = {}
        for name, body in self.entries("sensors").items():
            sensor = body.get("sensor")
            if sensor not in hub:
                raise self.error(f"sensors.{name}", f"the home has no hub sensor {sensor!r}; "
                                 f"sensors: {', '.join(sorted(hub))}")
            if body.get("until", "on") not in ("on", "off"):
                raise self.error(f"sensors.{name}.until", "expected on or off")
            sensors[name] = SensorBinding(str(sensor), str(body.get("on", "active")),
                                          float(body.get("within", 0.0)),
                                          str(body.get("until", "on")))
        messages = {name: Message(str(body.get("text", "")), body.get("topic"),
                                  str(body.get("modality", "speech")))
                    for name, body in self.entries("messages").items()}
        media = {}
        for name, body in self.entries("media").items():
            file = str(body.get("file", ""))
            if not file or not asset_path("media", file).is_file():
                raise self.error(f"media.{name}", f"there is no media file {file!r} in "
                                 f"{asset_path('media')}")
            media[name] = Media(file, body.get("topic"), float(body.get("seconds", 30.0)))
        contacts = {name: Contact(name, str(body.get("number", "")),
                                  bool(body.get("emergency", False)))
                    for name, body in self.entries("contacts").items()}
        return Bindings(landmarks, sensors, messages, media, contacts,
                        str(self.data.get("call_message", Bindings.call_message)))

    def actions(self, domain: Domain) -> dict[str, ActionBinding]:
        explicit = self.entries("actions")
        templates = self.entries("templates")
        known = set(task_names())
        out = {}
        for action in domain.actions:
            body = explicit.get(action.name)
            where = f"actions.{action.name}"
            if body is None:
                pattern = next((p for p in templates if fnmatch.fnmatchcase(action.name, p)),
                               None)
                if pattern is None:
                    raise self.error(action.name, f"the domain's action {action.name!r} is "
                                     "bound to no task: add it under 'actions' (or a "
                                     "'templates' pattern)")
                body, where = templates[pattern], f"templates.{pattern}"
            name = body.get("task")
            if name not in known:
                raise self.error(where, f"no task named {name!r}; tasks: "
                                 f"{', '.join(sorted(known))}")
            args = tuple(str(a) for a in body.get("args", []))
            params = {p.name for p in action.parameters}
            for arg in args:
                if arg.startswith("?") and arg not in params:
                    raise self.error(where, f"{arg} is not a parameter of {action.name} "
                                     f"({', '.join(sorted(params)) or 'none'})")
            spec = task_spec(name)
            if len(args) != len(spec.params):
                raise self.error(where, f"task {name} takes {len(spec.params)} argument(s) "
                                 f"({', '.join(spec.params) or 'none'}), the binding gives "
                                 f"{len(args)}")
            true_if = body.get("true_if")
            if true_if is not None and true_if not in spec.outcomes:
                raise self.error(f"{where}.true_if", f"task {name} has no outcome "
                                 f"{true_if!r}; its outcomes: {', '.join(spec.outcomes)}")
            out[action.name] = ActionBinding(name, args, true_if)
        return out

    def triggers(self, layout: Any) -> tuple[Trigger, ...]:
        raw = self.data.get("trigger") or []
        raw = [raw] if isinstance(raw, dict) else raw
        hub = {s.id for s in layout.sensors}
        out = []
        for i, body in enumerate(raw):
            if not isinstance(body, dict):
                raise self.error(f"trigger[{i}]", "expected a mapping")
            if "schedule" in body:
                out.append(Trigger(schedule=str(body["schedule"])))
                continue
            if body.get("sensor") not in hub:
                raise self.error(f"trigger[{i}]", f"the home has no hub sensor "
                                 f"{body.get('sensor')!r}; sensors: {', '.join(sorted(hub))}")
            out.append(Trigger(str(body["sensor"]), str(body.get("becomes", "active")),
                               body.get("night"), body.get("near_dose")))
        if not out:
            raise self.error("trigger", "a protocol needs at least one trigger")
        return tuple(out)


def _check_objects(protocol: CareProtocol, reader: _Reader) -> None:
    """Every object a task may receive is bound to something in the home."""
    domain, bindings = protocol.domain, protocol.bindings
    objects = domain.objects_by_type(protocol.problem.objects)
    for action in domain.actions:
        binding = protocol.actions[action.name]
        spec = task_spec(binding.task)
        types = {p.name: p.type for p in action.parameters}
        for role, arg in zip(spec.params, binding.args, strict=True):
            table = ROLES.get(role)
            values = objects.get(types[arg], []) if arg.startswith("?") else [arg]
            for value in values:
                if table is None or value == "-":
                    continue
                found = (bindings.sensor(value) if table == "sensors"
                         else getattr(bindings, table).get(value))
                if found is None:
                    raise reader.error(action.name, f"{value!r} ({role} of task "
                                       f"{binding.task}) is bound to nothing: add it under "
                                       f"'{table}'")
