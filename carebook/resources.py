"""Where carebook's data lives: the ``pddl/`` and ``assets/`` folders.

Protocols, questionnaires, homes and robots are data, not code (DESIGN, "Rules of the
house").  In a source checkout or an editable install they sit at the top of the
repository; in a wheel they are shipped inside the package as ``carebook/_data``.  Both
are found the same way: the first folder that holds both ``pddl/`` and ``assets/``.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent

#: The baseline care protocols of seed 000 (``pddl/<name>/``, ``assets/vocabulary/<name>.yaml``)
PROTOCOLS = ("medication", "wandering")


@cache
def data_root() -> Path:
    """Return the folder holding ``pddl/`` and ``assets/``.

    Raises
    ------
    FileNotFoundError
        If neither the wheel layout nor the source layout is present.
    """
    for candidate in (_PACKAGE / "_data", _PACKAGE.parent):
        if (candidate / "pddl").is_dir() and (candidate / "assets").is_dir():
            return candidate
    raise FileNotFoundError(
        f"carebook data (pddl/ and assets/) not found next to {_PACKAGE}; "
        "reinstall the package"
    )


def pddl_path(*parts: str) -> Path:
    """Path of a file under ``pddl/``, e.g. ``pddl_path("medication", "domain.pddl")``."""
    return data_root().joinpath("pddl", *parts)


def asset_path(*parts: str) -> Path:
    """Path of a file under ``assets/``, e.g. ``asset_path("homes", "default.yaml")``."""
    return data_root().joinpath("assets", *parts)
