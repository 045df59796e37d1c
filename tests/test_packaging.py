"""The wheel ships pddl/ and assets/, and the package finds them there as it does in a
source checkout (issue 2, item 1)."""

from __future__ import annotations

import json
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import carebook

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("dist")
    subprocess.run([sys.executable, "-m", "hatchling", "build", "-t", "wheel", "-d", str(out)],
                   cwd=REPO, check=True, capture_output=True)
    (built,) = out.glob("carebook-*.whl")
    return built


def test_source_checkout_finds_its_data():
    assert carebook.data_root() == REPO
    assert carebook.pddl_path("medication", "domain.pddl").is_file()
    assert carebook.asset_path("language", "en.yaml").is_file()


def test_wheel_ships_protocols_and_assets(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for protocol in ("medication", "wandering", "ramcip"):
        for part in ("domain.pddl", "problem.pddl", "protocol.yaml"):
            assert f"carebook/_data/pddl/{protocol}/{part}" in names
    assert "carebook/_data/assets/language/en.yaml" in names
    assert "carebook/cli.py" in names


def test_installed_wheel_finds_data_inside_the_package(wheel, tmp_path):
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    probe = (
        "import carebook, carebook.commands.demo as demo\n"
        "from carebook.pddl import load_domain\n"
        "print(carebook.data_root())\n"
        "print(load_domain(carebook.pddl_path('medication', 'domain.pddl')).name)\n"
    )
    result = subprocess.run([sys.executable, "-c", probe], cwd=tmp_path, check=True,
                            capture_output=True, text=True, env={"PYTHONPATH": str(site)})
    root, name = result.stdout.split()
    assert Path(root) == site / "carebook" / "_data"
    assert name == "shr_contingent"


def test_installed_wheel_plans_and_lists_the_shipped_protocols_by_name(wheel, tmp_path):
    site = tmp_path / "site"
    zipfile.ZipFile(wheel).extractall(site)
    (tmp_path / "medication").mkdir()  # a folder of that name in the cwd does not shadow it

    def carebook_json(*argv: str):
        done = subprocess.run([sys.executable, "-m", "carebook", *argv, "--json"],
                              cwd=tmp_path, capture_output=True, text=True, check=True,
                              env={"PYTHONPATH": str(site)})
        return json.loads(done.stdout)

    listed = carebook_json("protocols", "list")
    assert [p["name"] for p in listed] == ["medication", "ramcip", "wandering"]
    data = site / "carebook" / "_data" / "pddl"
    assert [Path(p["domain"]) for p in listed] == [data / "medication" / "domain.pddl",
                                                   data / "ramcip" / "domain.pddl",
                                                   data / "wandering" / "domain.pddl"]
    # RAMCIP's scenario has no caregiver questionnaire; the seed-000 protocols do
    assert [p["customisable"] for p in listed] == [True, False, True]
    assert carebook_json("plan", "medication")["status"] == "solved"
