"""The base of carebook's user-facing error families (DESIGN, "Rules of the house").

Each family has one type (``PddlError``, ``AnswerError``, ``AccessDenied``,
``PlanningFailed``, ``LayoutError`` ...), all subclasses of :class:`CarebookError`.  The
CLI prints a ``CarebookError`` as one clear message and exits 2 — never a traceback for
a user's mistake.
"""

from __future__ import annotations


class CarebookError(Exception):
    """A mistake in what the user gave carebook (a file, an answer, a command)."""
