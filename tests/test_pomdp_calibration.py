"""The POMDP's skill rates measured by carebook's own benches (issue 12, calibration):
every rate in ``assets/pomdp/ramcip.yaml`` whose source is a ``carebook bench`` run is
the Laplace estimate (k+1)/(n+2) of the counts that source reports, and a probability.
(The benches themselves take minutes; their figures are in the source strings.)"""

from __future__ import annotations

import re

import pytest

from carebook.pomdp.parameters import load_parameters

COUNTS = re.compile(r"(\d+) of (\d+)")
ESTIMATE = re.compile(r"\(k\+1\)/\(n\+2\) = (\d+)/(\d+)")


def bench_sourced() -> list[tuple[str, float, str]]:
    params = load_parameters()
    out = []
    for spec in params.actions.values():
        for key, value in spec.p.items():
            source = params.sources[f"actions.{spec.name}.{key}"]
            if source.startswith("carebook bench"):
                out.append((f"{spec.name}.{key}", value, source))
    return out


def test_the_skill_rates_are_measured_by_the_benches():
    measured = {name for name, _, _ in bench_sourced()}
    for rate in ("Act1.success", "Act2.success", "Act4.success", "Perc2.success"):
        assert rate in measured, rate


@pytest.mark.parametrize(("name", "value", "source"), bench_sourced())
def test_a_measured_rate_is_the_estimate_of_its_counts(name, value, source):
    k, n = map(int, COUNTS.search(source).groups())
    a, b = map(int, ESTIMATE.search(source).groups())
    assert 0 <= k <= n and (a, b) == (k + 1, n + 2), source
    assert value == pytest.approx(a / b, abs=5e-4), name
    assert 0.0 < value < 1.0
