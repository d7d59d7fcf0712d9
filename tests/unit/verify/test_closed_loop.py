"""Closed-loop eigenvalue checks decided at magnitudes spanning hundreds of orders (issue 29)."""

from __future__ import annotations

from decimal import Decimal, localcontext

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ctrlcheck.verify.closed_loop import STABILITY_TOL, certified_spectrum
from ctrlcheck.verify.result import Verdict


def _max_real_root(b: float, c: float) -> float:
    """Max Re of the roots of s² + b s + c (the companion matrix [[0, 1], [−c, −b]]).

    Closed form in 80-digit decimal arithmetic (no overflow of b², no cancellation):
    complex roots have Re = −b/2; real roots are −b/2 ± √(b²/4 − c), the larger one
    written as c / (−b/2 − √(b²/4 − c)) when b > 0 (Vieta: the product of the roots is c).
    """
    with localcontext() as ctx:
        ctx.prec = 80
        ctx.Emin, ctx.Emax = -10**6, 10**6
        B, C = Decimal(b), Decimal(c)
        disc = B * B / 4 - C
        if disc < 0:
            return float(-B / 2)
        r = disc.sqrt()
        big = -B / 2 - r if b > 0 else -B / 2 + r
        return float(C / big) if b > 0 and big != 0 else float(-B / 2 + r)


def test_tiny_parameter_spec_is_decided(tmp_path):
    """B = [0, 1/p]ᵀ with p = 1e-300 and K = [2, 3]: s² + 3e300 s + 2e300, roots −2/3 and −3e300.

    numpy's eigvals returns 0 for the small root (inconclusive before); the certified
    enclosure decides it.
    """
    from ctrlcheck import api

    spec = tmp_path / "tiny.yaml"
    spec.write_text("name: tiny\nparameters:\n  p: 1e-300\nplant:\n  kind: linear\n"
                    "  states: [x, v]\n  inputs: [u]\n  A: [[0, 1], [0, 0]]\n"
                    "  B: [[0], [1/p]]\ncontrollers:\n  k:\n    kind: state_feedback\n"
                    "    K: [[2, 3]]\n")
    rec = api.verify(spec, only="closed_loop.*")
    (res,) = [o.result for o in rec.outcomes if o.result.check_id == "closed_loop.k.stable"]
    assert res.verdict is Verdict.PASS
    oracle = _max_real_root(3 / 1e-300, 2 / 1e-300)
    np.testing.assert_allclose(oracle, -2 / 3, rtol=1e-15)
    np.testing.assert_allclose(res.measured, oracle, rtol=1e-12)
    lo, hi = res.details["enclosure"]
    assert lo <= res.measured <= hi and hi < 0


def test_numpy_alone_cannot_decide_it():
    """The reason for the enclosures: numpy puts the −2/3 root at 0 (err ~ ε ‖M‖)."""
    M = np.array([[0.0, 1.0], [-2e300, -3e300]])
    assert abs(np.linalg.eigvals(M).real.max() - (-2 / 3)) > 0.1
    sp = certified_spectrum(M)
    assert sp.hi < -0.6 and sp.lo > -0.7


@settings(max_examples=60, deadline=None)
@given(st.floats(-300, 300), st.floats(-300, 300), st.sampled_from([1.0, -1.0]),
       st.sampled_from([1.0, -1.0]))
def test_companion_matrices_at_any_magnitude(eb, ec, sb, sc):
    """s² + b s + c: the enclosure holds the closed form; Hurwitz iff b > 0 and c > 0."""
    b, c = sb * 10.0 ** eb, sc * 10.0 ** ec
    M = np.array([[0.0, 1.0], [-c, -b]])
    oracle = _max_real_root(b, c)
    sp = certified_spectrum(M)
    assert sp.lo <= oracle <= sp.hi
    if abs(oracle) > 2 * STABILITY_TOL:
        # decided: the whole enclosure on the oracle's side of 0
        assert (sp.hi < 0) if oracle < 0 else (sp.lo > 0)
        assert (oracle < 0) == (b > 0 and c > 0)
        np.testing.assert_allclose(sp.value, oracle, rtol=1e-9)


@pytest.mark.parametrize("d", [[-1.0, -2.0, -1e-250], [-1e200, 3e-200, -1.0]])
def test_triangular_eigenvalues_are_the_diagonal(d):
    """An upper-triangular matrix has its diagonal as eigenvalues (exact oracle)."""
    M = np.diag(d) + np.triu(np.ones((3, 3)), 1)
    sp = certified_spectrum(M)
    assert sp.lo <= max(d) <= sp.hi


def test_the_sweeps_linear_certificate_uses_the_enclosure_when_numpy_is_noise():
    """`sweep`'s per-sample closed_loop.<c>.stable: the same −2/3 (closed form), not 0."""
    from ctrlcheck.sweep.engine import _abscissa

    M = np.array([[0.0, 1.0], [-2e300, -3e300]])
    np.testing.assert_allclose(_abscissa(M), _max_real_root(3e300, 2e300), rtol=1e-12)
    # an ordinary matrix keeps numpy's value: s² + 3 s + 2 = (s + 1)(s + 2)
    assert _abscissa(np.array([[0.0, 1.0], [-2.0, -3.0]])) == pytest.approx(-1.0, rel=1e-14)
