"""The versioned protocol store: every customisation is kept, nothing is lost.

Seed 000 lets caregivers change a protocol "at any time"; carebook keeps every change.
Each saved customisation is a new version folder ``<store>/<protocol>/v0001/`` holding
the answers, the merged domain and problem, the plan, the diff against the previous
version and ``meta.json`` (time, role, what it reverts).  A version is written into a
temporary folder and renamed into place, so a reader never sees half a version and a
failure leaves nothing behind.  Version 0 is the baseline in ``pddl/``, which is never
written.  Reverting makes a *new* version with an old one's content.

Time comes from the clock the store is given (DESIGN: no wall time in tested logic);
the default store folder is the user's data folder (platformdirs).
"""

from __future__ import annotations

import difflib
import json
import os
import re
import shutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import platformdirs
import yaml

from carebook.errors import CarebookError
from carebook.knowledge.access import Role, require
from carebook.knowledge.customise import Customisation, baseline, baseline_plan, customise
from carebook.knowledge.diff import plan_diff
from carebook.knowledge.vocabulary import SLUG
from carebook.pddl import Domain, parse_domain, write_domain, write_problem
from carebook.planner import PlanGraph
from carebook.planner.wording import Wording
from carebook.text_files import read_text

Clock = Callable[[], datetime]
_VERSION = re.compile(r"v(\d{4,})\Z")


def default_store() -> Path:
    """``<user data folder>/carebook/protocols``."""
    return Path(platformdirs.user_data_dir("carebook", appauthor=False)) / "protocols"


def system_clock() -> datetime:
    """The computer's clock, in UTC -- for people, never for tests."""
    return datetime.now(UTC)


class StoreError(CarebookError):
    """A version that does not exist, or a store folder carebook cannot use."""


@dataclass(frozen=True)
class Version:
    """One stored version of a protocol (0 is the baseline)."""

    protocol: str
    number: int
    time: str
    role: str
    answers: dict[str, Any]
    changes: tuple[str, ...]
    reverts: int | None
    domain_text: str
    problem_text: str
    plan: dict

    def graph(self) -> PlanGraph:
        return PlanGraph.from_json(self.plan)

    def summary(self) -> str:
        what = (f"revert to version {self.reverts}" if self.reverts is not None
                else f"{len(self.changes)} change(s)" if self.number else "baseline")
        return f"v{self.number}  {self.time or '-'}  {self.role or '-'}  {what}"


@dataclass(frozen=True)
class VersionDiff:
    """Two versions compared: the plan change in plain words and the domain text diff."""

    old: int
    new: int
    lines: tuple[str, ...]
    domain: str

    def text(self) -> str:
        head = f"v{self.old} -> v{self.new}"
        body = "\n".join(self.lines) if self.lines else "No change to the plan."
        return f"{head}\n{body}\n{self.domain}".rstrip() + "\n"


class ProtocolStore:
    """Versions of customised protocols under one folder.

    Parameters
    ----------
    root
        The store folder (default :func:`default_store`).
    clock
        Returns the time of a new version (default :func:`system_clock`).
    """

    def __init__(self, root: str | os.PathLike[str] | None = None,
                 clock: Clock | None = None) -> None:
        self.root = Path(root) if root is not None else default_store()
        self.clock = clock or system_clock

    # -- reading ----------------------------------------------------------------------
    def _folder(self, protocol: str) -> Path:
        if not SLUG.match(protocol):
            raise StoreError(f"{protocol!r} is not a protocol name")
        return self.root / protocol

    def numbers(self, protocol: str) -> list[int]:
        """The saved version numbers of ``protocol`` (folders ``vNNNN``), ascending."""
        folder = self._folder(protocol)
        if not folder.is_dir():
            return []
        try:
            return sorted(int(m.group(1)) for p in folder.iterdir()
                          if p.is_dir() and (m := _VERSION.match(p.name)))
        except OSError as error:
            raise StoreError(f"cannot read the store folder {folder}: "
                             f"{error.strerror or error}") from None

    def _baseline(self, protocol: str) -> Version:
        domain, problem = baseline(protocol)
        return Version(protocol, 0, "", "", {}, (), None, write_domain(domain),
                       write_problem(problem), baseline_plan(protocol).to_json())

    def _read(self, protocol: str, number: int) -> Version:
        if number == 0:
            return self._baseline(protocol)
        folder = self._folder(protocol) / f"v{number:04d}"
        if not folder.is_dir():
            have = ", ".join(str(n) for n in [0, *self.numbers(protocol)])
            raise StoreError(f"{protocol} has no version {number}; versions: {have}")
        meta = _meta(folder / "meta.json", _json(folder / "meta.json"))
        answers = _load(folder / "answers.yaml", yaml.safe_load, "YAML") or {}
        if not isinstance(answers, dict):
            raise _damaged(folder / "answers.yaml", "expected a mapping of answers")
        plan = _json(folder / "plan.json")
        try:
            PlanGraph.from_json(plan)
        except (AttributeError, KeyError, TypeError, ValueError):
            raise _damaged(folder / "plan.json", "not a carebook plan graph") from None
        return Version(protocol, number, meta["time"], meta["role"], answers,
                       tuple(meta["changes"]), meta["reverts"],
                       _text(folder / "domain.pddl"), _text(folder / "problem.pddl"), plan)

    def version(self, protocol: str, number: int, role: Role | str = Role.READ) -> Version:
        """Version ``number`` of ``protocol`` (0: the baseline)."""
        require(role, "see")
        return self._read(protocol, number)

    def current(self, protocol: str, role: Role | str = Role.READ) -> Version:
        """The newest version (the baseline if nothing was saved)."""
        require(role, "see")
        numbers = self.numbers(protocol)
        return self._read(protocol, numbers[-1] if numbers else 0)

    def history(self, protocol: str, role: Role | str = Role.READ) -> list[Version]:
        """Every version, the baseline first."""
        require(role, "see")
        return [self._read(protocol, n) for n in [0, *self.numbers(protocol)]]

    def diff(self, protocol: str, old: int, new: int, role: Role | str = Role.READ
             ) -> VersionDiff:
        """Compare two versions: plan steps added and gone, and the domain text diff."""
        require(role, "see")
        a, b = self._read(protocol, old), self._read(protocol, new)
        domain = "".join(difflib.unified_diff(
            a.domain_text.splitlines(keepends=True), b.domain_text.splitlines(keepends=True),
            f"v{old}/domain.pddl", f"v{new}/domain.pddl"))
        return VersionDiff(old, new, _plan_lines(a, b), domain)

    # -- writing ----------------------------------------------------------------------
    def save(self, result: Customisation, role: Role | str) -> Version:
        """Save a customisation as the next version (needs the *write* role)."""
        checked = require(role, "change")
        previous = self.current(result.protocol, checked)
        lines = _lines(previous, _words(previous), result.graph, result.domain,
                       (result.wording, result.reasons, result.same))
        return self._write(result.protocol, checked, result.answers, result.domain_text,
                           result.problem_text, result.graph.to_json(), lines, None)

    def revert(self, protocol: str, number: int, role: Role | str) -> Version:
        """Make a new version with the content of version ``number`` (needs *write*)."""
        checked = require(role, "change")
        target = self._read(protocol, number)
        previous = self.current(protocol, checked)
        lines = _plan_lines(previous, target)
        return self._write(protocol, checked, target.answers, target.domain_text,
                           target.problem_text, target.plan, lines, number)

    def _write(self, protocol: str, role: Role, answers: dict, domain: str, problem: str,
               plan: dict, changes: tuple[str, ...], reverts: int | None) -> Version:
        folder = self._folder(protocol)
        number = max(self.numbers(protocol), default=0) + 1
        time = self.clock().isoformat()
        meta = {"protocol": protocol, "version": number, "time": time, "role": role.value,
                "reverts": reverts, "changes": list(changes)}
        try:
            folder.mkdir(parents=True, exist_ok=True)
            temporary = Path(tempfile.mkdtemp(prefix=f".v{number:04d}.", dir=folder))
        except OSError as error:
            raise StoreError(f"cannot write to the store {self.root}: "
                             f"{error.strerror or error}") from None
        try:
            files = {"answers.yaml": yaml.safe_dump(answers, sort_keys=False,
                                                    allow_unicode=False),
                     "domain.pddl": domain, "problem.pddl": problem,
                     "plan.json": json.dumps(plan, indent=2) + "\n",
                     "diff.json": json.dumps({"lines": list(changes)}, indent=2) + "\n",
                     "meta.json": json.dumps(meta, indent=2) + "\n"}
            for name, text in files.items():
                with open(temporary / name, "w", encoding="utf-8") as handle:
                    handle.write(text)
                    handle.flush()
                    os.fsync(handle.fileno())
            # atomic, all or nothing; never replaces: a non-empty folder or a file in the
            # way makes it fail, and an empty leftover folder was counted in ``number``
            os.rename(temporary, folder / f"v{number:04d}")
        except OSError as error:
            shutil.rmtree(temporary, ignore_errors=True)
            raise StoreError(f"cannot save version {number} in {folder}: "
                             f"{error.strerror or error}; nothing was written") from None
        except BaseException:
            shutil.rmtree(temporary, ignore_errors=True)
            raise
        return self._read(protocol, number)


# -- reading a version's files: a damaged store is named, never a traceback --------------
#: meta.json's fields and the types they must have
_META = {"time": (str,), "role": (str,), "changes": (list,), "reverts": (int, type(None))}
_JSON_NAMES = {str: "a string", list: "a list", int: "a whole number", dict: "an object",
               type(None): "null", float: "a number", bool: "true/false"}


def _damaged(path: Path, what: str) -> StoreError:
    return StoreError(f"{path}: damaged protocol store: {what}")


def _text(path: Path) -> str:
    """A version file's text; a missing file means the folder was changed from outside."""
    return read_text(path, lambda what: _damaged(path, what),
                     missing=f"the file is missing (carebook writes whole versions only, "
                             f"so {path.parent.name} was changed by something else; "
                             f"move that folder out of the store)")


def _load(path: Path, parse: Callable[[str], Any], language: str) -> Any:
    try:
        return parse(_text(path))
    except (ValueError, yaml.YAMLError) as error:  # JSONDecodeError is a ValueError
        raise _damaged(path, f"not valid {language}: {error}") from None


def _json(path: Path) -> Any:
    return _load(path, json.loads, "JSON")


def _meta(path: Path, meta: Any) -> dict[str, Any]:
    """meta.json checked: an object with the fields of :data:`_META`."""
    if not isinstance(meta, dict):
        raise _damaged(path, f"expected a JSON object, got {_JSON_NAMES[type(meta)]}")
    meta = {"changes": [], "reverts": None, **meta}
    for key, types in _META.items():
        if key not in meta:
            raise _damaged(path, f"the field {key!r} is missing")
        value = meta[key]
        if not isinstance(value, types) or isinstance(value, bool):
            expected = " or ".join(_JSON_NAMES[t] for t in types)
            raise _damaged(path, f"the field {key!r} should be {expected}, "
                                 f"got {json.dumps(value)}")
    if not all(isinstance(line, str) for line in meta["changes"]):
        raise _damaged(path, "the field 'changes' should be a list of strings")
    return meta


def _plan_lines(old: Version, new: Version) -> tuple[str, ...]:
    """Plan changes between two stored versions, in plain words.

    The words of a customised version come from customising its stored answers again
    (deterministic); if that no longer gives the stored domain (the vocabulary changed
    since), the steps are told from their PDDL names.
    """
    return _lines(old, _words(old), new.graph(), _domain(new), _words(new))


_Words = tuple[Wording, dict[str, str], dict[str, str]]


def _lines(old: Version, old_words: _Words, graph: PlanGraph, domain: Domain,
           words: _Words) -> tuple[str, ...]:
    """Plan changes from stored version ``old`` to ``graph`` (of ``domain``).

    ``old_words`` and ``words`` are the (wording, reasons, same) of the two sides: steps
    are worded with both wordings, re-read sensors of either side count as their sensor
    and the steps gone are worded in the old domain -- for saving, reverting and diffing
    alike.
    """
    wording = Wording({**old_words[0].actions, **words[0].actions},
                      {**old_words[0].observations, **words[0].observations},
                      {**old_words[0].objects, **words[0].objects})
    return plan_diff(old.graph(), graph, domain, wording, words[1],
                     {**old_words[2], **words[2]}, _domain(old)).lines


def _domain(version: Version) -> Domain:
    return parse_domain(version.domain_text, f"<{version.protocol} v{version.number}>")


def _words(version: Version) -> _Words:
    """(wording, reasons, same) of a version, from customising its answers again."""
    if version.number == 0 or not version.answers:
        return Wording.load(), {}, {}
    try:
        again = customise(version.protocol, version.answers)
    except CarebookError:
        return Wording.load(), {}, {}
    if again.domain_text != version.domain_text:
        return Wording.load(), {}, {}
    return again.wording, again.reasons, again.same
