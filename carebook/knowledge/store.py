"""The versioned protocol store: every customisation is kept, nothing is lost.

Seed 000 lets caregivers change a protocol "at any time"; carebook keeps every change.
Each saved customisation is a new version folder ``<store>/<protocol>/v0001/`` holding
the answers, the merged domain and problem, the plan, the diff against the previous
version and ``meta.json`` (time, user, role, the version it follows, what it reverts,
the SHA-256 of every file) -- see :mod:`.version_files`.  Version 0 is the baseline in
``pddl/``, which is never written.  Reverting makes a *new* version with an old one's
content.

What the store guarantees:

* **Serialised saves.**  Saves and reverts of one protocol hold a lock file
  (``<store>/.<protocol>.lock``, through ``filelock``), so each new version's change
  lines are computed against the version it really follows (``follows`` in its meta);
  a save that cannot get the lock within ``lock_timeout`` seconds is refused with a
  message saying so, and nothing is written.
* **All or nothing.**  A version is written into a temporary folder and renamed into
  place; a killed save leaves a temporary folder that the next save removes.
* **Integrity.**  Reading a version checks every file's hash and that its plan carries
  out its domain and problem in every world (:func:`carebook.planner.validate`); a
  version that fails is *damaged*: reported with its folder and file, never re-saved.
* **One damaged version never blocks the rest.**  History lists it as damaged, the
  newest intact version is the current one, reverts to intact versions and new saves
  work (a new version takes the number after the damaged one).
* **Roles from the store.**  Who may look, change or drive is in the store's access file
  (:mod:`.access`); the store acts for one user (default: the operating-system account).

Time comes from the clock the store is given (DESIGN: no wall time in tested logic);
the default store folder is the user's data folder (platformdirs).
"""

from __future__ import annotations

import difflib
import json
import os
from collections.abc import Callable
from datetime import UTC, datetime
from pathlib import Path

import platformdirs
import yaml

from carebook.errors import CarebookError
from carebook.knowledge.access import (
    Access,
    Role,
    change_roles,
    check_user,
    create_access,
    current_user,
    read_access,
    require,
)
from carebook.knowledge.answers_file import RefusedYaml, parse_answers_yaml
from carebook.knowledge.customise import Customisation, baseline, baseline_plan, customise
from carebook.knowledge.diff import plan_diff
from carebook.knowledge.errors import StoreError
from carebook.knowledge.version_files import (
    VERSION,
    ProtocolLock,
    Version,
    VersionDiff,
    check_plan,
    damaged,
    domain_of,
    read_plan,
    read_version,
    sha256,
    write_version,
)
from carebook.knowledge.vocabulary import SLUG
from carebook.pddl import Domain, write_domain, write_problem
from carebook.planner import PlanGraph
from carebook.planner.wording import Wording

__all__ = ["LOCK_TIMEOUT", "MAX_VERSION", "ProtocolStore", "StoreError", "Version",
           "VersionDiff", "default_store", "system_clock"]

Clock = Callable[[], datetime]
LOCK_TIMEOUT = 30.0  #: [s] how long a save waits for another save of the same protocol
MAX_VERSION = 9_999_999  #: the largest version number a store holds


def default_store() -> Path:
    """``<user data folder>/carebook/protocols``."""
    return Path(platformdirs.user_data_dir("carebook", appauthor=False)) / "protocols"


def system_clock() -> datetime:
    """The computer's clock, in UTC -- for people, never for tests."""
    return datetime.now(UTC)


class ProtocolStore:
    """Versions of customised protocols under one folder, used by one user.

    Parameters
    ----------
    root
        The store folder (default :func:`default_store`).  A folder given here must
        exist to be read (the default one reads as "nothing saved yet").
    clock
        Returns the time of a new version (default :func:`system_clock`).
    user
        Who is acting (default :func:`carebook.knowledge.access.current_user`); the
        role comes from the store's access file.
    lock_timeout
        [s] how long a save waits for another save of the same protocol.
    """

    def __init__(self, root: str | os.PathLike[str] | None = None,
                 clock: Clock | None = None, user: str | None = None,
                 lock_timeout: float = LOCK_TIMEOUT) -> None:
        if root is not None and not os.fspath(root).strip():
            raise StoreError("the store folder name is empty")
        self.explicit = root is not None
        self.root = Path(root) if root is not None else default_store()
        self.clock = clock or system_clock
        self.user = check_user(user) if user is not None else current_user()
        self.lock_timeout = lock_timeout
        self._valid: set[str] = set()  # meta.json hashes of versions already validated

    # -- access -----------------------------------------------------------------------
    def _exists(self) -> bool:
        try:
            return self.root.is_dir()
        except OSError as error:  # a name too long, no permission to look
            raise StoreError(f"cannot use the store folder {self.root}: "
                             f"{error.strerror or error}") from None

    def access(self) -> Access | None:
        """The store's access file (``None`` for a store that has none yet)."""
        return read_access(self) if self._exists() else None

    def require(self, permission: str) -> Role:
        """The role of :attr:`user` that holds ``permission`` (raises AccessDenied).

        A store that does not exist yet, or was made by an older carebook without an
        access file, may be looked at, and changed by anyone who can write its folder:
        the first change writes its access file with the changing user as its owner.
        """
        if self.access() is None and permission in ("see", "change"):
            return Role.READ if permission == "see" else Role.WRITE
        return require(self, self.user, permission)

    def _claim(self) -> Role:
        """Before a change: the store is created (owner: :attr:`user`) if need be, then
        the user's role must hold *change*."""
        if self.access() is None:
            create_access(self, self.user)
        return self.require("change")

    def grant(self, user: str, role: Role | str) -> Access:
        """Give ``user`` the ``role`` (only the owner may; a new store is created with
        :attr:`user` as its owner)."""
        if self.access() is None:
            create_access(self, self.user)
        return change_roles(self, self.user, user, role, grant=True)

    def revoke(self, user: str, role: Role | str) -> Access:
        """Take ``role`` from ``user`` (only the owner may)."""
        if self.access() is None:
            raise StoreError(f"there is no protocol store at {self.root}")
        return change_roles(self, self.user, user, role, grant=False)

    # -- reading ----------------------------------------------------------------------
    def _folder(self, protocol: str) -> Path:
        if not isinstance(protocol, str) or not SLUG.match(protocol):
            raise StoreError(f"{str(protocol)[:40]!r} is not a protocol name")
        return self.root / protocol

    def _see(self, protocol: str) -> bool:
        """Check the user may look; False if there is no store (yet) to look in."""
        self._folder(protocol)
        if not self._exists():
            if self.explicit:
                raise StoreError(f"there is no protocol store at {self.root}; a store is "
                                 "made by its first save (carebook customize PROTOCOL "
                                 f"--answers A.yaml --store {self.root})")
            return False
        self.require("see")
        return True

    def numbers(self, protocol: str) -> list[int]:
        """The saved version numbers of ``protocol`` (folders ``vNNNN``, damaged ones
        too), ascending."""
        folder = self._folder(protocol)
        try:
            if not folder.is_dir():
                return []
            return sorted(int(m.group(1)) for p in folder.iterdir()
                          if (m := VERSION.match(p.name)) and p.is_dir())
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
        if not isinstance(number, int) or not 0 < number <= MAX_VERSION:
            raise StoreError(f"{protocol} has no version {_number(number)}; versions: "
                             f"{', '.join(str(n) for n in [0, *self.numbers(protocol)])}")
        folder = self._folder(protocol) / f"v{number:04d}"
        try:
            present = folder.is_dir()
        except OSError as error:
            raise StoreError(f"cannot read {folder}: {error.strerror or error}") from None
        if not present:
            have = ", ".join(str(n) for n in [0, *self.numbers(protocol)])
            raise StoreError(f"{protocol} has no version {number}; versions: {have}")
        meta, texts = read_version(folder)
        try:
            answers = parse_answers_yaml(texts["answers.yaml"], str(folder / "answers.yaml"))
        except RefusedYaml as refused:
            raise damaged(folder / "answers.yaml", f"not valid YAML: {refused.problem}"
                          ) from None
        if not isinstance(answers, dict):
            raise damaged(folder / "answers.yaml", "expected a mapping of answers")
        plan = read_plan(folder, texts["plan.json"])
        version = Version(protocol, number, meta["time"], meta["role"], answers,
                          tuple(meta["changes"]), meta["reverts"], texts["domain.pddl"],
                          texts["problem.pddl"], plan, meta["user"], meta["follows"], folder)
        seal = sha256(repr(sorted(texts.items())))
        if seal not in self._valid:
            check_plan(folder, version.graph(), _domain(version), version.problem_text)
            self._valid.add(seal)
        return version

    def version(self, protocol: str, number: int) -> Version:
        """Version ``number`` of ``protocol`` (0: the baseline); a damaged one raises
        :class:`StoreError` naming its folder and file."""
        self._see(protocol)
        return self._read(protocol, number)

    def current(self, protocol: str) -> Version:
        """The newest intact version (the baseline if nothing intact was saved)."""
        if not self._see(protocol):
            return self._baseline(protocol)
        return self._newest(protocol)

    def _newest(self, protocol: str) -> Version:
        for number in reversed(self.numbers(protocol)):
            try:
                return self._read(protocol, number)
            except StoreError:
                continue
        return self._baseline(protocol)

    def history(self, protocol: str) -> list[Version]:
        """Every version, the baseline first; a damaged one is listed with its
        :attr:`Version.damage`."""
        if not self._see(protocol):
            return [self._baseline(protocol)]
        versions = [self._baseline(protocol)]
        for number in self.numbers(protocol):
            try:
                versions.append(self._read(protocol, number))
            except StoreError as error:
                versions.append(Version(protocol, number, "", "", {}, (), None, "", "", {},
                                        damage=str(error)))
        return versions

    def diff(self, protocol: str, old: int, new: int) -> VersionDiff:
        """Compare two versions: plan steps added and gone, and the domain text diff."""
        self._see(protocol)
        a, b = self._read(protocol, old), self._read(protocol, new)
        domain = "".join(difflib.unified_diff(
            a.domain_text.splitlines(keepends=True), b.domain_text.splitlines(keepends=True),
            f"v{old}/domain.pddl", f"v{new}/domain.pddl"))
        return VersionDiff(old, new, _plan_lines(a, b), domain)

    # -- writing ----------------------------------------------------------------------
    def save(self, result: Customisation) -> Version:
        """Save a customisation as the next version (needs the *write* role).

        Its change lines are computed, under the protocol's lock, against the newest
        intact version -- the one it follows; a call for help the caregiver confirmed
        taking away (:mod:`carebook.knowledge.safety`) stays on record as the first lines.
        """
        role = self._claim()
        with self._lock(result.protocol):
            previous = self._newest(result.protocol)
            lines = result.diff.warning_lines() + _lines(
                previous, _words(previous), result.graph, result.domain,
                (result.wording, result.reasons, result.same))
            return self._write(result.protocol, role, result.answers, result.domain_text,
                               result.problem_text, result.graph.dumps(), lines, None,
                               previous.number)

    def revert(self, protocol: str, number: int) -> Version:
        """Make a new version with the content of version ``number`` (needs *write*);
        a damaged version is never saved again."""
        role = self._claim()
        with self._lock(protocol):
            try:
                target = self._read(protocol, number)
            except StoreError as error:
                if "no version" in str(error):
                    raise
                raise StoreError(f"version {number} of {protocol} is damaged and is not "
                                 f"saved again: {error}") from None
            previous = self._newest(protocol)
            lines = _plan_lines(previous, target)
            return self._write(protocol, role, target.answers, target.domain_text,
                               target.problem_text, target.graph().dumps(), lines, number,
                               previous.number)

    def _lock(self, protocol: str) -> ProtocolLock:
        return ProtocolLock(self.root, protocol, self.lock_timeout)

    def _write(self, protocol: str, role: Role, answers: dict, domain: str, problem: str,
               plan: str, changes: tuple[str, ...], reverts: int | None,
               follows: int) -> Version:
        folder = self._folder(protocol)
        number = max(self.numbers(protocol), default=0) + 1
        meta = {"protocol": protocol, "version": number, "time": self.clock().isoformat(),
                "user": self.user, "role": role.value, "follows": follows,
                "reverts": reverts, "changes": list(changes)}
        texts = {"answers.yaml": yaml.safe_dump(answers, sort_keys=False, allow_unicode=False),
                 "domain.pddl": domain, "problem.pddl": problem, "plan.json": plan + "\n",
                 "diff.json": json.dumps({"lines": list(changes)}, indent=2) + "\n"}
        write_version(folder, number, texts, meta)
        return self._read(protocol, number)


def _number(number: object) -> str:
    """A version number as a message shows it (a huge one is not printed whole)."""
    if isinstance(number, int) and not isinstance(number, bool) and number.bit_length() > 64:
        return f"with about {int(number.bit_length() * 0.30103)} digits"
    return str(number)[:30]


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


def _domain(version: Version) -> Domain:
    """The version's domain, parsed (named by its file in the version folder)."""
    if version.folder is None:
        return baseline(version.protocol)[0]
    return domain_of(version.folder, version.domain_text)

