"""The region-of-attraction certificate depends on work budgets only (issue 26, item 1).

`ctrlcheck.verify.roa` under simulated machine speeds: the clocks of the `time`
module are replaced by ones that jump by a nanosecond or by an hour per reading,
and the certificate (its JSON without the wall times) must be the one a normal run
gives. Oracles for the level itself, independent of the search: the closed form
ρ = minᵢ hᵢ²/(P⁻¹)ᵢᵢ of the PD + g pendulum without saturation (an exactly linear
loop, so V̇ = −eᵀQe < 0 everywhere and the largest sublevel set in the search box
is the answer), and V̇ = 2eᵀPė < 0 on samples of Ω_ρ with ė from the plant's own
numeric forward dynamics (`Plant.forward_dynamics`) for the saturated loop.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from ctrlcheck.errors import SpecError, WallClockLimit
from ctrlcheck.spec import load_spec
from ctrlcheck.verify import roa
from ctrlcheck.verify.registry import CheckContext

SPECS = Path(__file__).resolve().parents[3] / "specs"
GOOD = Path(__file__).resolve().parents[3] / "tests" / "data" / "specs" / "good"


class _Clock:
    """A clock that advances by ``step`` seconds at every reading (a machine of that speed)."""

    def __init__(self, step: float) -> None:
        self.t, self.step, self.reads = 1.0e6, step, 0

    def __call__(self) -> float:
        self.reads += 1
        self.t += self.step
        return self.t


def _at_speed(monkeypatch: pytest.MonkeyPatch, step: float | None,
              run: Callable[[], roa.RoaCertificate]) -> dict[str, Any]:
    """Run ``run`` with every clock of `time` jumping by ``step`` s per reading (None: real)."""
    clock = _Clock(step or 0.0)
    if step is not None:
        with monkeypatch.context() as m:
            for name in ("monotonic", "perf_counter", "time", "process_time"):
                m.setattr(time, name, clock)
            cert = run()
        assert clock.reads > 0  # the run did read the (fake) clock
    else:
        cert = run()
    return roa.without_timing(cert.to_dict())[0]


_LOOPS: dict[str, tuple[roa.RoaLoop, np.ndarray]] = {}


def _loop(limit: str, tmp_path_factory: pytest.TempPathFactory) -> tuple[roa.RoaLoop, np.ndarray]:
    """The PD + g loop of specs/pendulum-1dof.yaml with the given effort limit (built once)."""
    if limit not in _LOOPS:
        text = (SPECS / "pendulum-1dof.yaml").read_text()
        assert "limits: {q1: {effort: 15}}" in text
        path = tmp_path_factory.mktemp("roa") / "p.yaml"
        path.write_text(text.replace("limits: {q1: {effort: 15}}",
                                     f"limits: {{q1: {{effort: {limit}}}}}"))
        rl = roa.loop_of(CheckContext(load_spec(path)), "pd")
        _LOOPS[limit] = rl, roa.candidate_P(rl)
    return _LOOPS[limit]


def test_exactly_linear_loop_certified_at_the_closed_form_on_a_slow_machine(
        monkeypatch: pytest.MonkeyPatch, tmp_path_factory: pytest.TempPathFactory) -> None:
    rl, P = _loop("1.0e9", tmp_path_factory)  # no saturation: the loop is exactly linear
    slow = _at_speed(monkeypatch, 3600.0, lambda: roa.certify(rl, P, max_boxes=20_000))
    # the level is the closed form (oracle above) although every clock reading took an hour
    M = 1.2 * 0.2**2 + 0.012  # m lc² + I_r
    A = np.array([[0.0, -1.0], [9.0 / M, -(1.5 + 0.05) / M]])  # ė = −q̇, M q̈ = Kp e − (Kv+b) q̇
    Pd = np.array(slow["P"])
    np.testing.assert_allclose(Pd @ A + A.T @ Pd, (Pd @ A + A.T @ Pd)[0, 0] * np.eye(2),
                               atol=1e-9)
    h = np.array([np.pi, 20.0])  # the default search box: angle π, velocity 20
    rho = float(np.min(h**2 / np.diag(np.linalg.inv(Pd))))
    assert slow["verdict"] == "pass"
    np.testing.assert_allclose(slow["level"], rho, rtol=1e-5)


def _pendulum_vdot(P: np.ndarray, E_: np.ndarray) -> np.ndarray:
    """V̇ = 2eᵀPė of the saturated PD + g pendulum (Pérez Méndez 2022, §2.7.1), in numpy."""
    m, lc, ir, b, g0, q_d = 1.2, 0.2, 0.012, 0.05, 9.81, np.pi / 2
    e, v = E_[:, 0], E_[:, 1]
    g = m * g0 * lc * np.sin(q_d - e)
    tau = np.clip(9.0 * e - 1.5 * v + g, -15.0, 15.0)
    f = np.column_stack([-v, (tau - g - b * v) / (m * lc**2 + ir)])
    return 2 * np.einsum("bi,ij,bj->b", E_, P, f)


def test_budget_bound_search_same_certificate_at_any_speed(
        monkeypatch: pytest.MonkeyPatch, tmp_path_factory: pytest.TempPathFactory) -> None:
    """A budget that runs out mid-search (the case a time budget made load-dependent)."""
    rl, P = _loop("15", tmp_path_factory)

    def run() -> roa.RoaCertificate:
        return roa.certify(rl, P, max_boxes=40)

    fast = _at_speed(monkeypatch, 1e-9, run)  # a nanosecond per clock reading
    slow = _at_speed(monkeypatch, 3600.0, run)  # an hour per clock reading
    assert slow == fast
    assert fast["proof"]["stopped"] == "budget" and 40 <= fast["boxes"] <= 40 + 2048
    # whatever level the budget allowed is a true one: V̇ < 0 on Ω_ρ (numpy dynamics)
    rho = fast["level"]
    assert rho > 0
    rng = np.random.default_rng(5)
    y = rng.normal(size=(3000, 2))
    y *= (np.sqrt(rho / np.einsum("bi,ij,bj->b", y, P, y))
          * np.sqrt(rng.uniform(1e-4, 1.0, 3000)))[:, None]
    assert np.all(_pendulum_vdot(P, y) < 0)


def test_spec_time_budget_is_a_wall_clock_limit_not_a_verdict(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """``time_budget: 600`` of a spec: on a machine slower than that, an error naming it."""
    spec = load_spec(GOOD / "roa-pendulum.yaml")
    ctx = CheckContext(spec, entries=[{"key": k, **e.model_dump()}
                                      for k, e in spec.model.verify.items()])
    roa.loop_of(ctx, "pd")  # the model is built before the clock jumps (its cache locks)
    with monkeypatch.context() as m:
        m.setattr(time, "monotonic", _Clock(3600.0))
        with pytest.raises(WallClockLimit) as info:
            roa.certificate_for(ctx, "pd")
    msg = str(info.value)
    assert msg.startswith("wall-clock limit time_budget = 600 s (")
    assert "roa-pendulum.yaml:62: verify.roa.pd.certified.options.time_budget)" in msg
    assert "no verdict" in msg


@pytest.mark.parametrize(("option", "value", "expect"), [
    ("max_boxes", "0", "option 'max_boxes': expected a whole number of boxes from 1 to"),
    ("max_boxes", "2.5e6", "option 'max_boxes': expected a whole number, found '2.5e6'"),
    ("max_boxes", "2500000.0", "option 'max_boxes': expected a whole number, found 2500000.0"),
    ("max_boxes", "1000000000", "found 1000000000"),
    ("time_budget", "soon", "option 'time_budget': expected a number, found 'soon'"),
    ("time_budget", "-5", "option 'time_budget': expected a number of seconds > 0, found -5"),
    ("time_budget", "0", "option 'time_budget': expected a number of seconds > 0, found 0"),
    ("gap", "1.5", "option 'gap': expected a number in (0, 1), found 1.5"),
    ("max_box", "10", "unknown option 'max_box' for the roa checks"),
])
def test_bad_budget_options_name_file_and_line(tmp_path: Path, option: str, value: str,
                                               expect: str) -> None:
    text = (GOOD / "roa-pendulum.yaml").read_text()
    old = "options: {time_budget: 600, "
    assert old in text
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace(old, f"options: {{{option}: {value}, "))
    spec = load_spec(bad)
    ctx = CheckContext(spec, entries=[{"key": k, **e.model_dump()}
                                      for k, e in spec.model.verify.items()])
    with pytest.raises(SpecError) as info:
        roa.options_for(ctx, "pd")
    assert info.value.exit_code == 2
    (issue,) = info.value.issues
    assert issue.file == str(bad) and issue.line == 62
    assert issue.path == ("verify", "roa.pd.certified", "options", option)
    assert expect in issue.message


def test_certify_time_budget_keyword_is_a_wall_clock_limit(
        monkeypatch: pytest.MonkeyPatch, tmp_path_factory: pytest.TempPathFactory) -> None:
    rl, P = _loop("15", tmp_path_factory)
    with monkeypatch.context() as m:
        m.setattr(time, "monotonic", _Clock(3600.0))
        with pytest.raises(WallClockLimit, match=r"^wall-clock limit time_budget = 60 s reached"):
            roa.certify(rl, P, time_budget=60)
