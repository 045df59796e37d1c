"""Refuse notebooks committed with outputs (STYLE: notebooks are committed clean).

Run as ``python -m carebook.notebook_lint notebooks``; exits 1 naming each notebook
with stored outputs or execution counts.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path


def notebooks_with_outputs(folder: Path) -> list[str]:
    """Return the notebooks under ``folder`` that store outputs or execution counts."""
    dirty = []
    for path in sorted(folder.glob("*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8")).get("cells", [])
        for cell in cells:
            if cell.get("cell_type") == "code" and (
                cell.get("outputs") or cell.get("execution_count") is not None
            ):
                dirty.append(path.name)
                break
    return dirty


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    folder = Path(args[0] if args else "notebooks")
    dirty = notebooks_with_outputs(folder)
    for name in dirty:
        print(f"{folder / name}: stored outputs; clear them before committing")
    return 1 if dirty else 0


if __name__ == "__main__":
    raise SystemExit(main())
