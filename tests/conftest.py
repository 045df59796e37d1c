"""Shared fixtures: the baseline protocols, parsed once per session."""

from __future__ import annotations

import pytest

from carebook import pddl_path
from carebook.pddl import Domain, Problem, load_domain, load_problem

PROTOCOLS = ("medication", "wandering")


def load_protocol(name: str) -> tuple[Domain, Problem]:
    domain = load_domain(pddl_path(name, "domain.pddl"))
    return domain, load_problem(pddl_path(name, "problem.pddl"), domain=domain)


@pytest.fixture(scope="session")
def medication() -> tuple[Domain, Problem]:
    return load_protocol("medication")


@pytest.fixture(scope="session")
def wandering() -> tuple[Domain, Problem]:
    return load_protocol("wandering")
