"""Atomic file writes: a temp file in the same folder, then ``os.replace``.

Bad input or a crash never leaves a half-written file behind (DESIGN, "Rules of the
house").  A place that cannot be written (a missing permission, a file where a folder
should be) is the user's mistake: it raises :class:`~carebook.errors.CarebookError`.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path

from carebook.errors import CarebookError


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; on success it replaces ``path``.

    For libraries that write by file name (``figure.savefig(tmp)``).  On an exception
    the temporary file is removed and ``path`` is left as it was.  The new file gets the
permissions the old one had, or those of a plain ``open`` under the umask.

    Raises
    ------
    CarebookError
        If the folder cannot be made or the file cannot be put in place.
    """
    target = Path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        handle, name = tempfile.mkstemp(prefix=f".{target.name}.", suffix=target.suffix,
                                        dir=target.parent)
    except OSError as error:
        raise _cannot_write(target, error) from None
    os.close(handle)
    temporary = Path(name)
    try:
        yield temporary
        os.chmod(temporary, _mode_for(target))  # mkstemp makes it private (0600)
        os.replace(temporary, target)
    except OSError as error:
        raise _cannot_write(target, error) from None
    finally:
        temporary.unlink(missing_ok=True)


def _mode_for(target: Path) -> int:
    """The permissions a plain ``open(target, "w")`` would give: the old file's if it
    exists, else ``0o666`` less the process's umask."""
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _cannot_write(target: Path, error: OSError) -> CarebookError:
    return CarebookError(f"cannot write {target}: {error.strerror or error}")


def write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically; returns the path."""
    with atomic_path(path) as temporary:
        temporary.write_text(text, encoding="utf-8")
    return Path(path)


def write_bytes(path: str | os.PathLike[str], data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically; returns the path."""
    with atomic_path(path) as temporary:
        temporary.write_bytes(data)
    return Path(path)
