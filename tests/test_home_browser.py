"""The static 3D page in a real browser: headless chromium renders what a user would see.

``make test`` installs chromium when it is missing (the ``browser`` target); without it
these tests fail, on purpose, with a message that says so.
"""

from __future__ import annotations

import re
import shutil
import subprocess

import matplotlib.image
import numpy as np
import pytest
from scipy import ndimage

from carebook.home import Home
from carebook.ui.meshcat_view import HomeView

WIDTH, HEIGHT = 1000, 700
SKY_TOP = np.array([135, 206, 250])  # meshcat's background gradient, top ...
SKY_BOTTOM = np.array([25, 25, 112])  # ... to bottom of the page
CONTROLS = 24  # [px] dat.gui's "Open Controls" bar along the top
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
         "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--enable-logging=stderr", "--v=0", f"--window-size={WIDTH},{HEIGHT}",
         "--virtual-time-budget=5000"]


def _chromium() -> str:
    for name in ("chromium", "chromium-browser"):
        if found := shutil.which(name):
            return found
    pytest.fail("chromium is not installed: `make browser` (run by `make test`) installs it")


class Page:
    """One exported page as the browser showed it: the picture and its console."""

    def __init__(self, image: np.ndarray, console: list[str], commands: int) -> None:
        self.image, self.console, self.commands = image, console, commands

    def scene_mask(self) -> np.ndarray:
        """Pixels that are neither sky nor thin lines (the grid), below the controls bar."""
        rows = (np.arange(HEIGHT) + 0.5) / HEIGHT
        sky = SKY_TOP + np.outer(rows, SKY_BOTTOM - SKY_TOP)
        differs = np.abs(self.image - sky[:, None, :]).max(axis=2) > 24
        differs[:CONTROLS] = False
        return ndimage.binary_opening(differs, structure=np.ones((7, 7)))


@pytest.fixture(scope="module")
def pages(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Page]:
    """The default home exported with the ``top`` and ``overview`` cameras, rendered."""
    chromium = _chromium()
    folder = tmp_path_factory.mktemp("browser")
    runs, counts = {}, {}
    with Home("default", seed=0, start="19:00") as home:
        view = HomeView(home)
        for preset in ("top", "overview"):
            view.set_camera(preset)
            html = view.save_html(folder / f"{preset}.html")
            counts[preset] = len(view.window.commands())
            png = folder / f"{preset}.png"
            runs[preset] = (png, subprocess.Popen(  # both pages render at the same time
                [chromium, *FLAGS, f"--user-data-dir={folder / preset}",
                 f"--screenshot={png}", html.as_uri()],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True))
    result = {}
    for preset, (png, proc) in runs.items():
        _, stderr = proc.communicate(timeout=60)
        assert proc.returncode == 0 and png.is_file(), f"chromium failed:\n{stderr[-2000:]}"
        image = matplotlib.image.imread(png)[..., :3] * 255
        assert image.shape == (HEIGHT, WIDTH, 3)
        console = re.findall(r':CONSOLE[^\]]*\] "(.*)", source:', stderr)
        result[preset] = Page(image, console, counts[preset])
    return result


@pytest.mark.parametrize("preset", ["top", "overview"])
def test_page_loads_without_errors(pages: dict[str, Page], preset: str) -> None:
    page = pages[preset]
    # software WebGL reports its own slowness ("GPU stall due to ReadPixels"): not the page
    messages = [m for m in page.console
                if not (m.startswith("[.WebGL-") and "Performance" in m)]
    assert not [m for m in messages if "Uncaught" in m or "rror" in m], messages
    assert messages == [f"carebook: scene loaded ({page.commands} commands)"]


@pytest.mark.parametrize("preset", ["top", "overview"])
def test_picture_is_not_blank(pages: dict[str, Page], preset: str) -> None:
    page = pages[preset]
    assert page.image.std() > 20  # not one flat colour (no WebGL, or a camera in a wall)
    assert page.scene_mask().mean() > 0.15  # the house, not just sky and grid


def _box(mask: np.ndarray) -> tuple[int, int, int, int]:
    rows, cols = np.flatnonzero(mask.any(axis=1)), np.flatnonzero(mask.any(axis=0))
    return int(cols[0]), int(rows[0]), int(cols[-1]) + 1, int(rows[-1]) + 1


def test_top_view_shows_the_whole_house_centred_from_above(pages: dict[str, Page]) -> None:
    mask = pages["top"].scene_mask()
    x0, y0, x1, y1 = _box(mask)
    assert abs((x0 + x1) / 2 - WIDTH / 2) < 0.15 * WIDTH, (x0, y0, x1, y1)
    assert abs((y0 + y1) / 2 - HEIGHT / 2) < 0.15 * HEIGHT, (x0, y0, x1, y1)
    assert (x1 - x0) * (y1 - y0) > 0.35 * WIDTH * HEIGHT  # a good part of the picture
    assert y1 - y0 > 0.75 * HEIGHT
    assert x0 > 0.05 * WIDTH and x1 < 0.95 * WIDTH  # sky on both sides: nothing cut off
    # straight down, the house and its plot are an upright rectangle, not a tilted one
    assert mask[y0:y1, x0:x1].mean() > 0.95


def test_overview_shows_the_whole_house_at_an_angle(pages: dict[str, Page]) -> None:
    image = pages["overview"].image
    # the walls: light, unsaturated pixels (neither the blue sky nor the green plot)
    walls = (image.min(axis=2) > 150) & (np.ptp(image, axis=2) < 40)
    walls[:CONTROLS] = False
    walls = ndimage.binary_opening(walls, structure=np.ones((5, 5)))
    x0, y0, x1, y1 = _box(walls)
    inside = x0 > 5 and y0 > CONTROLS + 5 and x1 < WIDTH - 5 and y1 < HEIGHT - 5
    assert inside, (x0, y0, x1, y1)  # no wall runs off the picture
    assert (x1 - x0) > 0.4 * WIDTH and (y1 - y0) > 0.5 * HEIGHT
    assert walls[y0:y1, x0:x1].mean() < 0.8  # seen at an angle, the outline is no box
