"""Shared fixtures: the baseline protocols, parsed once per session.

Property tests are derandomised (the same examples on every run, as everything else in
carebook is seeded); ``HYPOTHESIS_PROFILE=explore pytest`` draws fresh examples instead.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import settings

from carebook import pddl_path
from carebook.pddl import Domain, Problem, load_domain, load_problem

PROTOCOLS = ("medication", "wandering")

settings.register_profile("deterministic", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "deterministic"))


def load_protocol(name: str) -> tuple[Domain, Problem]:
    domain = load_domain(pddl_path(name, "domain.pddl"))
    return domain, load_problem(pddl_path(name, "problem.pddl"), domain=domain)


@pytest.fixture(scope="session")
def medication() -> tuple[Domain, Problem]:
    return load_protocol("medication")


@pytest.fixture(scope="session")
def wandering() -> tuple[Domain, Problem]:
    return load_protocol("wandering")
