"""The home's error family: a name or value given to the home that it does not know.

An unknown scenario or behaviour profile, a time that is not ``HH:MM``: user mistakes
(DESIGN, "Rules of the house"), so they are :class:`~carebook.errors.CarebookError`\\ s
that the CLI prints as one line.  A malformed layout file is the specialisation
:class:`~carebook.home.layout.LayoutError`, which also names the file and the field.
"""

from __future__ import annotations

from carebook.errors import CarebookError


class HomeError(CarebookError, ValueError):
    """A scenario, behaviour profile or time the home does not know; says what it accepts."""
