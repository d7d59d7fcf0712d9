"""Unit tests of `ctrlcheck.verify.sdp_cache`: stored SDP answers are the solver's, bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ctrlcheck.verify import _lmi, sdp_cache


def test_encode_decode_is_exact():
    """Floats (also -0, nan, inf, subnormals), arrays, tuples and dicts come back identical."""
    a = np.array([[1 / 3, -0.0, 5e-324], [np.nan, np.inf, -np.inf]])
    v = {"P": a, "t": (1.0, "optimal"), "n": [1, 2], "x": 0.1 + 0.2, "none": None,
         "i": np.arange(3)}
    back = sdp_cache.decode(sdp_cache.encode(v))
    assert back["P"].dtype == a.dtype and back["P"].shape == a.shape
    assert back["P"].tobytes() == a.tobytes()  # bit-identical, nan included
    assert back["t"] == (1.0, "optimal") and isinstance(back["t"], tuple)
    assert back["x"].hex() == (0.1 + 0.2).hex()
    assert back["none"] is None and back["n"] == [1, 2]
    assert back["i"].dtype == np.arange(3).dtype
    assert math.copysign(1.0, back["P"][0, 1]) == -1.0


def test_unencodable_values_are_refused():
    with pytest.raises(sdp_cache.Unencodable):
        sdp_cache.encode(object())
    with pytest.raises(sdp_cache.Unencodable):
        sdp_cache.encode(np.array([1 + 2j]))


def _loop():
    # a damped double integrator under u = sat(-K x), |u| <= 1
    A = np.array([[0.0, 1.0], [0.0, -0.5]])
    B = np.array([[0.0], [1.0]])
    K = np.array([[2.0, 1.5]])
    return A, B, K


@pytest.mark.solver
def test_memo_returns_the_solvers_answer_bit_for_bit(tmp_path, monkeypatch):
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("CTRLCHECK_NO_CACHE", raising=False)
    A, B, K = _loop()
    args = (A, B, K, np.array([1.0]), np.array([[1.0, 0.0]]))
    first = _lmi.saturated_ellipsoid(*args, sigma=0.01)
    entries = list((tmp_path / "sdp").glob("*.json"))
    assert len(entries) == 1
    monkeypatch.setattr(sdp_cache, "_write", lambda *a: pytest.fail("a hit must not write"))
    again = _lmi.saturated_ellipsoid(*args, sigma=0.01)
    assert first.P is not None and again.P is not None
    assert again.P.tobytes() == first.P.tobytes()
    assert again.value == first.value and again.status is first.status
    assert again.solver == first.solver and again.solves == first.solves
    for k in ("G", "T", "W", "state_scaling"):
        assert np.asarray(again.extra[k]).tobytes() == np.asarray(first.extra[k]).tobytes()
    # a different argument is another key: solved, not looked up
    monkeypatch.setattr(sdp_cache, "_write", lambda *a: None)
    other = _lmi.saturated_ellipsoid(*args, sigma=0.02)
    assert other.value != first.value


@pytest.mark.solver
def test_damaged_entry_is_recomputed_and_no_cache_bypasses(tmp_path, monkeypatch):
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("CTRLCHECK_NO_CACHE", raising=False)
    A = np.array([[-1.0, 2.0], [0.0, -3.0]])
    first = _lmi.decay_sdp([A])
    (entry,) = (tmp_path / "sdp").glob("*.json")
    raw = entry.read_bytes()
    entry.write_bytes(raw[:-5] + b"0000}")  # body no longer matches its checksum
    again = _lmi.decay_sdp([A])
    assert again.P is not None and first.P is not None
    assert again.P.tobytes() == first.P.tobytes()
    assert entry.read_bytes() == raw  # rewritten with the solver's answer
    monkeypatch.setenv("CTRLCHECK_NO_CACHE", "1")
    entry.unlink()
    _lmi.decay_sdp([A])
    assert not entry.exists()
    # the certified rate never exceeds the spectral bound −max Re λ = 1
    assert first.value <= 1.0 + 1e-9


def test_linear_loop_run_is_memoized_and_v_never_grows(tmp_path, monkeypatch):
    """A Lyapunov P of the unsaturated loop: V = eᵀPe cannot grow from V(0) = 1 (Khalil Thm 4.6)."""
    import scipy.linalg

    from ctrlcheck.simulate.ellipsoid_checks import linear_saturated_max_v

    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("CTRLCHECK_NO_CACHE", raising=False)
    A, B, K = _loop()
    Acl = A - B @ K
    P = scipy.linalg.solve_continuous_lyapunov(Acl.T, -np.eye(2))
    x0 = np.array([1e-3, 0.0])
    x0 = x0 / np.sqrt(x0 @ P @ x0)  # V(0) = 1, |K x0| far below the limit: no saturation
    args = (A, B, K, np.zeros(1), np.array([1e3]), P, x0, 5.0)
    v = linear_saturated_max_v(*args)
    assert 1.0 - 1e-9 <= v <= 1.0 + 1e-9  # the start is the largest V of the run
    monkeypatch.setattr(sdp_cache, "_write", lambda *a: pytest.fail("a hit must not write"))
    assert linear_saturated_max_v(*args) == v
