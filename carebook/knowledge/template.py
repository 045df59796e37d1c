"""Filling the wildcard template's placeholders (seed 000, Figure 9).

PDDL is case-insensitive and the placeholders (``ACTION``, ``OBJECT``, ``AS`` ...) are
upper-case, so they are replaced textually *before* parsing -- and only by slugs, so a
caregiver's text never reaches the PDDL.  :mod:`carebook.knowledge.wildcard` wires the
filled template to its attachment point.
"""

from __future__ import annotations

import re

from carebook.knowledge.vocabulary import SLUG

PLACEHOLDERS = ("ASOBJECT", "ASTYPE", "AFOBJECT", "AFTYPE", "ACTION", "OBJECT", "OTYPE",
                "TYPES", "AS", "AF")
_PLACEHOLDER = re.compile(r"(?<![A-Za-z0-9])(" + "|".join(PLACEHOLDERS) + r")(?![A-Za-z0-9])")


def fill_template(text: str, values: dict[str, str]) -> str:
    """Replace the upper-case placeholders of a template; comments are dropped.

    Every value must be a slug (``TYPES``: slugs separated by spaces), so nothing but
    names can enter the PDDL; a placeholder without a value is an error.
    """
    for key, value in values.items():
        if key not in PLACEHOLDERS:
            raise ValueError(f"unknown placeholder {key!r}")
        if not all(SLUG.match(part) for part in value.split(" ")):
            raise ValueError(f"placeholder {key}: {value!r} is not a slug")
    body = "\n".join(line.split(";", 1)[0] for line in text.splitlines())

    def replace(match: re.Match[str]) -> str:
        if match.group(1) not in values:
            raise ValueError(f"no value for placeholder {match.group(1)}")
        return values[match.group(1)]

    return _PLACEHOLDER.sub(replace, body)
