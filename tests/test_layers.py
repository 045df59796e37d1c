"""The layer rules README.md and DESIGN.md state, checked over every module's imports.

Each ``.py`` file under ``carebook/`` belongs to a room (its first folder, or its own
name for a top-level module).  The imports of every file -- at the top, inside functions
and under ``TYPE_CHECKING`` alike, read with ``ast`` -- must keep to :data:`MAY_IMPORT`
(a room imports only rooms below it), heavy libraries to their rooms
(:data:`HEAVY_ROOMS`), and no room reaches into another's private names.  A fresh
interpreter then checks what actually loads: the planning core and the layout reader
load none of the heavy libraries.
"""

from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "carebook"

#: modules every room may import: the package root, errors, access roles, files, data
BASE = frozenset({"carebook", "errors", "roles", "atomic", "resources", "text_files",
                  "lazy_names"})
#: DESIGN's order -- ui/trials > executive > pomdp/planner/knowledge > tasks > skills > home;
#: pddl is the dialect under the plan-tree decider.  Room -> the other rooms it may import.
_DECIDERS = frozenset({"pomdp", "planner", "knowledge", "pddl", "tasks", "skills", "home"})
MAY_IMPORT: dict[str, frozenset[str]] = {
    "home": frozenset(),
    "skills": frozenset({"home"}),
    "tasks": frozenset({"skills", "home"}),
    "pddl": frozenset(),
    "planner": frozenset({"pddl", "tasks"}),
    "knowledge": frozenset({"pddl", "planner", "tasks"}),
    "pomdp": frozenset({"tasks", "skills", "home"}),
    "executive": _DECIDERS,
    "trials": _DECIDERS | {"executive"},
    "ui": _DECIDERS | {"executive", "trials"},
    # the command line and the benchmarks are on top; only the CLI's commands show the ui
    "bench": _DECIDERS | {"executive", "trials", "commands"},
    "commands": _DECIDERS | {"executive", "trials", "ui", "bench"},
    "cli": frozenset({"commands"}),
    "__main__": frozenset({"cli"}),
    "notebook_lint": frozenset(),
    **{name: frozenset() for name in BASE - {"carebook"}},
}
#: heavy library -> the rooms (or sub-rooms) that may import it (DESIGN, "Rules of the house")
HEAVY_ROOMS: dict[str, tuple[str, ...]] = {
    "pybullet": ("home", "skills"),  # the home, and skills that act through it
    "pinocchio": ("skills.manipulation",),
    "pomdp_py": ("pomdp",),
    "ipywidgets": ("ui",),
    "meshcat": ("ui",),
    "matplotlib": ("ui",),
    "IPython": ("ui",),
}
#: carebook modules that stand for a heavy library: pybullet, imported quietly
PRIVATE_MODULES = {"carebook.home.bullet": ("home", "skills")}


def room_of(path: Path) -> tuple[str, str]:
    """``(room, sub-room)`` of a file: ``skills/navigation/dwa.py`` -> ``skills``,
    ``skills.navigation``; ``cli.py`` -> ``cli``, ``cli``."""
    parts = path.relative_to(PACKAGE).with_suffix("").parts
    if len(parts) == 1:
        return ("carebook", "carebook") if parts[0] == "__init__" else (parts[0], parts[0])
    return parts[0], ".".join(parts[:2]) if len(parts) > 2 else parts[0]


def imports_of(path: Path) -> list[tuple[int, str, tuple[str, ...]]]:
    """``(line, absolute module, names)`` of every import in a file."""
    found = []
    package = ".".join(("carebook", *path.relative_to(PACKAGE).parent.parts))
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name, ()) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join([*base, module] if module else base)
            found.append((node.lineno, module, tuple(a.name for a in node.names)))
    return found


def targets(module: str, names: tuple[str, ...]) -> list[str]:
    """The carebook rooms an import reaches (``from carebook import pddl`` reaches pddl)."""
    parts = module.split(".")
    if parts[0] != "carebook":
        return []
    if len(parts) > 1:
        return [parts[1]]
    return [n if n in MAY_IMPORT else "carebook" for n in names] or ["carebook"]


def sources() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py"))


def test_every_room_is_in_the_rule_table() -> None:
    rooms = {room_of(path)[0] for path in sources()}
    assert sorted(rooms - set(MAY_IMPORT) - {"carebook"}) == [], \
        "a new room: give it its place in MAY_IMPORT (DESIGN's order of layers)"


def test_each_room_imports_only_the_rooms_below_it() -> None:
    wrong = []
    for path in sources():
        room, _ = room_of(path)
        allowed = BASE | {room} | MAY_IMPORT.get(room, frozenset())
        for line, module, names in imports_of(path):
            wrong += [f"{path.relative_to(ROOT)}:{line}: {room} imports {target}"
                      for target in targets(module, names) if target not in allowed]
    assert wrong == []


def test_heavy_libraries_stay_in_their_rooms() -> None:
    wrong = []
    for path in sources():
        room, sub_room = room_of(path)
        for line, module, _ in imports_of(path):
            rooms = HEAVY_ROOMS.get(module.split(".")[0]) or next(
                (r for m, r in PRIVATE_MODULES.items() if module == m), None)
            if rooms is not None and room not in rooms and sub_room not in rooms:
                wrong.append(f"{path.relative_to(ROOT)}:{line}: {sub_room} imports {module}")
    assert wrong == []


def test_no_room_imports_another_rooms_private_names() -> None:
    wrong = []
    for path in sources():
        room, _ = room_of(path)
        for line, module, names in imports_of(path):
            if not module.startswith("carebook.") or targets(module, names) == [room]:
                continue
            wrong += [f"{path.relative_to(ROOT)}:{line}: {module}.{name}"
                      for name in names if name.startswith("_")]
    assert wrong == []


def test_the_rules_read_imports_as_they_mean_them() -> None:
    """Rooms, relative imports and ``from carebook import room`` are read as the rules mean
    them, so a green run means something."""
    assert room_of(PACKAGE / "pddl" / "unified.py") == ("pddl", "pddl")
    assert room_of(PACKAGE / "skills" / "navigation" / "dwa.py") == ("skills", "skills.navigation")
    assert targets("carebook.planner.graph", ("PlanGraph",)) == ["planner"]
    assert targets("carebook", ("pddl", "__version__")) == ["pddl", "carebook"]
    assert "pddl" not in MAY_IMPORT["home"] and "ui" not in MAY_IMPORT["bench"]
    assert "planner" not in MAY_IMPORT["pddl"] and "cli" not in MAY_IMPORT["commands"]


LOADED = """
import importlib, json, pkgutil, sys
for name in json.loads(sys.argv[1]):
    module = importlib.import_module(name)
    for info in pkgutil.walk_packages(getattr(module, "__path__", []), name + "."):
        importlib.import_module(info.name)
print(json.dumps(sorted({m.split(".")[0] for m in sys.modules})))
"""


def loaded_by(*modules: str) -> set[str]:
    """Top-level packages loaded by importing ``modules`` (and, for packages, every
    submodule) in a fresh interpreter."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-c", LOADED, json.dumps(modules)], env=env,
                          capture_output=True, text=True, check=True)
    return set(json.loads(done.stdout))


HEAVY = {"pybullet", "pinocchio", "pomdp_py", "ipywidgets", "meshcat", "matplotlib", "IPython"}


def test_the_planning_core_loads_no_heavy_library() -> None:
    loaded = loaded_by("carebook.pddl", "carebook.planner", "carebook.knowledge")
    assert {"lark", "carebook"} <= loaded
    assert sorted(loaded & HEAVY) == []


def loaded_after(code: str) -> set[str]:
    """Top-level packages loaded after running ``code`` in a fresh interpreter."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    code += "\nimport json, sys; print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))"
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                          text=True, check=True)
    return set(json.loads(done.stdout.splitlines()[-1]))


@pytest.mark.parametrize("code", [
    "from carebook.home.layout import load_layout; load_layout('default').room_at(1.0, 1.0)",
    "from carebook.home import load_layout, parse_time; load_layout('apartment')",
    "from carebook.home import robot_geometry; robot_geometry()",
    "import carebook.home",
])
def test_reading_a_layout_loads_no_pybullet(code: str) -> None:
    loaded = loaded_after(code)
    assert "carebook" in loaded
    assert sorted(loaded & HEAVY) == []


def test_a_home_still_loads_pybullet_when_built() -> None:
    assert "pybullet" in loaded_after("from carebook.home import Home")
