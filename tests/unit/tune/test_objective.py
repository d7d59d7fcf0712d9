"""The objective grammar: weighted sums of named indices, parsed without eval."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctrlcheck.errors import SynthesisError
from ctrlcheck.tune.objective import INDICES, parse_objective


def test_weighted_sum() -> None:
    obj = parse_objective("settling + 0.1*effort + 2*3*sse + 1")
    assert obj.terms == ((1.0, "settling"), (0.1, "effort"), (6.0, "sse"))
    assert obj.constant == 1.0
    vals = {k: np.array([float(i + 1)]) for i, k in enumerate(INDICES)}
    # settling = 2, effort = 5, sse = 4 by the order of INDICES
    assert list(INDICES) == ["l2", "settling", "overshoot", "sse", "effort", "itae"]
    np.testing.assert_allclose(obj.value(vals), [2 + 0.5 + 24 + 1])


@pytest.mark.parametrize("text", ["", "settling+", "settling*effort", "2", "speed",
                                  "__import__('os')", "settling-effort", "settling**2",
                                  "settling + + effort", "1e999*settling"])
def test_rejected(text: str) -> None:
    with pytest.raises(SynthesisError):
        parse_objective(text)


@given(st.lists(st.tuples(st.floats(0, 1e3, allow_nan=False), st.sampled_from(list(INDICES))),
                min_size=1, max_size=6),
       st.lists(st.floats(-1e3, 1e3, allow_nan=False), min_size=6, max_size=6))
def test_value_is_the_weighted_sum(terms: list[tuple[float, str]], xs: list[float]) -> None:
    text = " + ".join(f"{w!r}*{n}" for w, n in terms)
    obj = parse_objective(text)
    vals = dict(zip(INDICES, (np.array([x]) for x in xs), strict=True))
    want = sum(w * vals[n][0] for w, n in terms)
    np.testing.assert_allclose(obj.value(vals), [want], rtol=1e-12, atol=1e-9)
