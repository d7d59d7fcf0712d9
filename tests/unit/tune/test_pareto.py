"""The Pareto filter (brute-force oracle) and the plot's byte-for-byte determinism."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctrlcheck.report.pareto import pareto_svg
from ctrlcheck.tune.pareto import ParetoFront, non_dominated

pts = st.lists(st.tuples(st.floats(0, 100, allow_nan=False), st.floats(0, 100, allow_nan=False)),
               min_size=1, max_size=40, unique=True)


@given(pts)
def test_non_dominated_matches_brute_force(p: list[tuple[float, float]]) -> None:
    def dominated(i: int) -> bool:
        return any(q[0] <= p[i][0] and q[1] <= p[i][1] and q != p[i] for q in p)

    want = {i for i in range(len(p)) if not dominated(i)}
    assert set(non_dominated(p)) == want


@pytest.mark.slow
def test_svg_is_deterministic() -> None:
    front = ParetoFront("settling", "effort",
                        [{"settling": 0.5, "effort": 0.9}, {"settling": 1.2, "effort": 0.4}],
                        [0.4, 1.0], [(0.6, 0.8), (2.0, 0.3)])
    a = pareto_svg(front, title="t")
    b = pareto_svg(front, title="t")
    assert a == b
    assert a.startswith("<svg") and "dc:date" not in a
