"""Names of a package loaded on first use (PEP 562).

``carebook.pddl`` and ``carebook.home`` export their public names without importing
the submodules that define them, so importing the package costs nothing until a name is
used (the command line's start-up time, issue 14).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from typing import Any


def lazy_names(package: str, where: Mapping[str, str],
               namespace: dict[str, Any]) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """The module ``__getattr__`` and ``__dir__`` of ``package``.

    Parameters
    ----------
    package
        The package's ``__name__``.
    where
        Public name -> the submodule (relative to ``package``) that defines it.
    namespace
        The package's ``globals()``: a name, once loaded, is kept there, so the next use
        is a plain attribute look-up.
    """

    def get(name: str) -> Any:
        module = where.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(f"{package}.{module}"), name)
        namespace[name] = value
        return value

    def names() -> list[str]:
        return sorted({*namespace, *where})

    return get, names
