"""pybullet, imported once and quietly: ``from carebook.home.bullet import pb``.

pybullet's extension module prints ``pybullet build time: ...`` from C when it is first
imported — on stdout in some builds, on stderr in others — which pollutes command
output that must be machine-readable (``carebook bench home --json``).  Every module
of carebook that needs pybullet imports it from here; the banner is swallowed at the
file-descriptor level (``os.dup``/``os.dup2`` on fds 1 and 2, restored in ``finally``),
so it is silenced whatever Python's ``sys.stdout`` happens to be.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import sys
from collections.abc import Iterator
from types import ModuleType

__all__ = ["pb", "quiet_fds"]


def _flush_c_stdio() -> None:
    """Flush the C library's stdio buffers (a piped ``printf`` is held there until exit)."""
    with contextlib.suppress(Exception):  # no libc to load (e.g. Windows): nothing held
        ctypes.CDLL(None).fflush(None)


@contextlib.contextmanager
def quiet_fds(fds: tuple[int, ...] = (1, 2)) -> Iterator[None]:
    """Send whatever is written to the file descriptors ``fds`` to ``os.devnull``.

    Parameters
    ----------
    fds
        File descriptors to silence (default stdout and stderr).

    Notes
    -----
    Python's own streams are flushed first and the C library's after, so nothing
    written before the block is lost and nothing written inside it leaks out later.
    A descriptor that is not open is left alone.
    """
    for stream in (sys.stdout, sys.stderr):
        with contextlib.suppress(Exception):
            stream.flush()
    _flush_c_stdio()
    saved: list[tuple[int, int]] = []
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        for fd in fds:
            try:
                saved.append((fd, os.dup(fd)))
            except OSError:  # not open: nothing to silence
                continue
            os.dup2(devnull, fd)
        yield
    finally:
        _flush_c_stdio()
        for fd, copy in saved:
            os.dup2(copy, fd)
            os.close(copy)
        os.close(devnull)


def _import_pybullet() -> ModuleType:
    if "pybullet" in sys.modules:  # already imported (and its banner already printed)
        return sys.modules["pybullet"]
    with quiet_fds():
        import pybullet
    return pybullet


pb = _import_pybullet()
