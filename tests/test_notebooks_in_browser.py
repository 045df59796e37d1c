"""The notebooks as a student sees them (issue 16, item 9): each is executed, its 3D views
are opened in headless Chromium and photographed, and its outputs are checked.

* every meshcat view shows the house and the robot: the picture is not near-uniform
  (spread of grey levels, number of colours), most of it is scene rather than sky, and
  the robot is in sight -- the same page with the robot taken out differs from it in a
  visible patch of pixels (a robot hidden behind a wall changes nothing);
* every image fits JupyterLab's output width (figures and the plan walk's picture);
* no cell shows a traceback or a warning.

Notebooks run with ``CAREBOOK_TEST=1`` (small sizes, as under nbval); ``make test``
installs Chromium (the ``browser`` target).
"""

from __future__ import annotations

import base64
import html
import os
import re
import shutil
import struct
import subprocess
from pathlib import Path

import matplotlib.image
import nbformat
import numpy as np
import pytest
import umsgpack
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parents[1]
#: the notebooks with 3D views and plan pictures (the others are nbval's alone)
NOTEBOOKS = ("00_the_home.ipynb", "01_medication_reminder.ipynb", "05_navigation.ipynb")
OUTPUT_WIDTH = 1000  # [px] JupyterLab's output area in a 1280 px wide window, about
VIEW = (900, 450)  # [px] a 3D view in the output area: its width, and HomeView.show's height
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
         "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         f"--window-size={VIEW[0]},{VIEW[1]}", "--virtual-time-budget=5000"]
BLOB = re.compile(r'"data:application/octet-binary;base64,([A-Za-z0-9+/=]+)"')
ROBOT = "/meshcat/home/robot"


def _chromium() -> str:
    for name in ("chromium", "chromium-browser"):
        if found := shutil.which(name):
            return found
    pytest.fail("chromium is not installed: `make browser` (run by `make test`) installs it")


@pytest.fixture(scope="module")
def executed() -> dict[str, nbformat.NotebookNode]:
    """Each notebook, run top to bottom in a fresh kernel as under test."""
    os.environ.setdefault("MPLBACKEND", "Agg")
    os.environ["CAREBOOK_TEST"] = "1"
    done = {}
    for name in NOTEBOOKS:
        notebook = nbformat.read(ROOT / "notebooks" / name, as_version=4)
        NotebookClient(notebook, timeout=600, kernel_name="python3",
                       resources={"metadata": {"path": str(ROOT / "notebooks")}}).execute()
        done[name] = notebook
    return done


def outputs(notebook: nbformat.NotebookNode):
    """``(cell number, output)`` of every output of every code cell."""
    for number, cell in enumerate(notebook.cells):
        for output in cell.get("outputs", []):
            yield number, output


def views(notebook: nbformat.NotebookNode) -> list[tuple[int, str]]:
    """``(cell, page)`` of every 3D view shown (``HomeView.show``'s inline page)."""
    found = []
    for number, output in outputs(notebook):
        text = output.get("data", {}).get("text/html", "")
        found += [(number, html.unescape(page))
                  for page in re.findall(r'<iframe srcdoc="([^"]*)"', text)]
    return found


def without(page: str, prefix: str | None) -> str:
    """The page with the animation dropped (the view as it opens) and, given ``prefix``,
    every command on the bodies under it."""
    head, rest = page.split("var commands = [\n", 1)
    blobs, tail = rest.split("];", 1)
    kept = []
    for blob in BLOB.finditer(blobs):
        command = umsgpack.unpackb(base64.b64decode(blob.group(1)))
        if command["type"] == "set_animation" or (
                prefix is not None and command.get("path", "").startswith(prefix)):
            continue
        kept.append(blob.group(0))
    return head + "var commands = [\n" + ",\n".join(kept) + "];" + tail


def photograph(pages: dict[str, str], folder: Path) -> dict[str, np.ndarray]:
    """Screenshots (RGB, 0-255) of the pages, rendered side by side in Chromium."""
    chromium, runs = _chromium(), {}
    for name, page in pages.items():
        path = folder / f"{name}.html"
        path.write_text(page, encoding="utf-8")
        png = folder / f"{name}.png"
        runs[name] = (png, subprocess.Popen(
            [chromium, *FLAGS, f"--user-data-dir={folder / name}", f"--screenshot={png}",
             path.as_uri()], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True))
    shots = {}
    for name, (png, process) in runs.items():
        _, stderr = process.communicate(timeout=120)
        assert process.returncode == 0 and png.is_file(), f"chromium failed:\n{stderr[-2000:]}"
        shots[name] = matplotlib.image.imread(png)[..., :3] * 255
    return shots


@pytest.fixture(scope="module")
def pictures(executed, tmp_path_factory) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """``(where, picture, picture without the robot)`` of every 3D view of the notebooks."""
    pages, where = {}, {}
    for name, notebook in executed.items():
        for index, (cell, page) in enumerate(views(notebook)):
            key = f"{name[:2]}-{index}"
            where[key] = f"{name} cell {cell}"
            pages[key], pages[key + "-no-robot"] = without(page, None), without(page, ROBOT)
    shots = photograph(pages, tmp_path_factory.mktemp("notebook-views"))
    return [(where[key], shots[key], shots[key + "-no-robot"]) for key in where]


def test_the_notebooks_with_3d_views_show_them(executed) -> None:
    counts = {name: len(views(nb)) for name, nb in executed.items()}
    assert counts["00_the_home.ipynb"] >= 2 and counts["05_navigation.ipynb"] >= 1, counts


def test_every_3d_view_shows_the_house_not_a_uniform_picture(pictures) -> None:
    for where, image, _ in pictures:
        assert image.shape == (VIEW[1], VIEW[0], 3)
        colours = len(np.unique((image // 16).astype(int).reshape(-1, 3), axis=0))
        assert image.std() > 25 and colours > 40, f"{where}: a near-uniform picture"
        sky = (image[..., 2] > image[..., 0] + 40) & (image[..., 2] > 100)  # meshcat's blue
        assert 1 - sky.mean() > 0.35, f"{where}: mostly sky, the house is small or missing"
        walls = (image.min(axis=2) > 170) & (np.ptp(image, axis=2) < 30)  # light grey walls
        assert walls.mean() > 0.04, f"{where}: no walls in sight"


def test_every_3d_view_shows_the_robot(pictures) -> None:
    for where, image, no_robot in pictures:
        changed = np.abs(image - no_robot).max(axis=2) > 30
        assert changed.sum() > 150, f"{where}: the robot is hidden ({changed.sum()} px)"


def _png_width(data: bytes) -> int:
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">I", data[16:20])[0]


def test_every_picture_fits_the_output_width(executed) -> None:
    too_wide = []
    for name, notebook in executed.items():
        for cell, output in outputs(notebook):
            png = output.get("data", {}).get("image/png")
            if png and _png_width(base64.b64decode(png)) > OUTPUT_WIDTH:
                too_wide.append(f"{name} cell {cell}: {_png_width(base64.b64decode(png))} px")
        state = notebook.metadata.get("widgets", {}).get(
            "application/vnd.jupyter.widget-state+json", {}).get("state", {})
        for model in state.values():  # the plan walk's picture is an ipywidgets Image
            for buffer in model.get("buffers", []):
                if model["model_name"] != "ImageModel" or buffer["path"] != ["value"]:
                    continue
                if model["state"].get("format") == "svg+xml":  # scaled down by its CSS
                    layout = state[model["state"]["layout"].removeprefix("IPY_MODEL_")]
                    if layout["state"].get("max_width") != "100%":
                        too_wide.append(f"{name} widget picture: SVG not fitted")
                    continue
                width = _png_width(base64.b64decode(buffer["data"]))
                if width > OUTPUT_WIDTH:
                    too_wide.append(f"{name} widget picture: {width} px")
    assert too_wide == []


def test_no_cell_shows_a_traceback_or_a_warning(executed) -> None:
    shown = []
    for name, notebook in executed.items():
        for cell, output in outputs(notebook):
            data = output.get("data", {})
            page = re.sub(r'<iframe srcdoc="[^"]*"', "<iframe", data.get("text/html", ""))
            texts = [output.get("text", ""), data.get("text/plain", ""), page]  # not the viewer
            if output["output_type"] == "error" or output.get("name") == "stderr" or any(
                    re.search(r"Traceback|Warning\b|warn\(", text) for text in texts):
                shown.append(f"{name} cell {cell}: {str(output)[:300]}")
    assert shown == []
