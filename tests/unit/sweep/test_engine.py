"""Sweeps on the cart-pole: determinism across schedulers and chunkings, requirements, verdicts."""

from __future__ import annotations

import json
import math
import os
import signal

import numpy as np
import pytest

from ctrlcheck.linearize import controller_gain, linearize
from ctrlcheck.model import derive_plant
from ctrlcheck.spec import load_spec
from ctrlcheck.sweep import run_sweep
from ctrlcheck.sweep.engine import chunks
from ctrlcheck.verify.result import Verdict
from tests.conftest import SPECS


def _spec(tmp_path, verify: str | None = None, duration: float = 1.0, name: str = "cp.yaml"):
    text = (SPECS / "cart-pole.yaml").read_text()
    text = text.replace("  duration: 5\n", f"  duration: {duration}\n")
    if verify is not None:
        text = text[:text.index("\nverify:")] + "\nverify:\n" + verify
    p = tmp_path / name
    p.write_text(text)
    spec = load_spec(p)
    return spec, derive_plant(spec)


@pytest.fixture(scope="module")
def cartpole(tmp_path_factory):
    return _spec(tmp_path_factory.mktemp("cp"))


def _same(a, b) -> None:
    np.testing.assert_array_equal(a.values, b.values)
    np.testing.assert_array_equal(a.measured, b.measured)
    np.testing.assert_array_equal(a.passed, b.passed)
    sa, sb = a.summary(), b.summary()
    sa.pop("timing")
    sb.pop("timing")
    assert json.dumps(sa, sort_keys=True) == json.dumps(sb, sort_keys=True)


def test_chunks_cover_every_sample_once():
    assert chunks(10, 4) == [(0, 4), (4, 8), (8, 10)]
    assert sum(b - a for a, b in chunks(1001, 7)) == 1001


def test_results_do_not_depend_on_chunking_or_threads(cartpole):
    spec, plant = cartpole
    a = run_sweep(spec, plant, "lqr", samples=40, seed=3, scheduler="threads", workers=1,
                  chunk=40)
    b = run_sweep(spec, plant, "lqr", samples=40, seed=3, scheduler="threads", workers=2,
                  chunk=7)
    _same(a, b)
    # a longer sweep starts with the same samples (per-sample streams)
    c = run_sweep(spec, plant, "lqr", samples=50, seed=3, scheduler="threads", chunk=13)
    np.testing.assert_array_equal(c.values[:40], a.values)
    np.testing.assert_array_equal(c.measured[:40], a.measured)
    # and another seed draws other samples
    d = run_sweep(spec, plant, "lqr", samples=40, seed=4, scheduler="threads")
    assert not np.array_equal(d.values, a.values)


def test_samples_lie_in_the_spec_ranges(cartpole):
    spec, plant = cartpole
    r = run_sweep(spec, plant, "lqr", samples=60, seed=0, scheduler="threads")
    assert r.names == ("mc", "mp", "l", "theta")
    for j, n in enumerate(r.names[:3]):
        lo, hi = spec.ranges[n]
        assert lo <= r.values[:, j].min() and r.values[:, j].max() <= hi
    assert np.abs(r.values[:, 3]).max() <= math.radians(5) + 1e-15


def test_failing_requirement_is_the_physical_one(tmp_path):
    """peak tilt <= 4°: the LQR brings the pole straight back, so the peak is the initial
    tilt and exactly the samples released beyond 4° fail."""
    spec, plant = _spec(tmp_path, "  simulate.lqr.peak_tilt: {max: 4}\n")
    r = run_sweep(spec, plant, "lqr", samples=80, seed=1, scheduler="threads")
    ids = [q.check_id for q in r.plan.requirements]
    assert ids == ["simulate.lqr.completed", "simulate.lqr.peak_tilt", "closed_loop.lqr.stable"]
    tilt0 = np.degrees(np.abs(r.values[:, r.names.index("theta")]))
    c = ids.index("simulate.lqr.peak_tilt")
    np.testing.assert_allclose(r.measured[:, c], tilt0, rtol=1e-9)
    np.testing.assert_array_equal(r.passed[:, c], tilt0 <= 4.0)
    assert r.margin[~r.passed[:, c], c].max() < 0
    s = r.summary()
    k = int((tilt0 <= 4.0).sum())
    assert s["passed"] == k and s["success_rate"] == k / 80
    worst = s["worst"][0]
    assert worst["check_id"] == "simulate.lqr.peak_tilt"
    assert worst["sample"] == int(np.argmax(tilt0))
    assert worst["margin"] == pytest.approx(4.0 - tilt0.max(), rel=1e-9)
    # the initial tilt is what matters, and the scatter shows it
    assert r.most_influential(1) == ["theta"] or abs(r.influence()["theta"]) > 0.5


def test_linear_certificate_matches_linearize_at_the_sample(cartpole):
    spec, plant = cartpole
    r = run_sweep(spec, plant, "lqr", samples=6, seed=2, scheduler="threads")
    c = [q.check_id for q in r.plan.requirements].index("closed_loop.lqr.stable")
    for i in range(6):
        values = dict(zip(r.names[:3], r.values[i, :3].tolist(), strict=True))
        ss = linearize(plant.with_params(**values), spec, point="home")
        K, _ = controller_gain(spec, ss, "lqr")
        expected = np.linalg.eigvals(ss.A - ss.B @ K).real.max()
        assert r.measured[i, c] == pytest.approx(expected, rel=1e-10, abs=1e-12)
        assert r.measured[i, c] < 0


def test_destabilizing_gain_fails_the_certificate_and_the_run(tmp_path):
    spec, plant = _spec(tmp_path, "  simulate.lqr.peak_tilt: {max: 30}\n")
    text = spec.text.replace("[-1.0, -31.8681, -2.30297, -8.17507]",
                             "[1.0, 31.8681, 2.30297, 8.17507]")
    p = tmp_path / "bad-gain.yaml"
    p.write_text(text)
    spec = load_spec(p)
    r = run_sweep(spec, plant, "lqr", samples=10, seed=0, scheduler="threads")
    ids = [q.check_id for q in r.plan.requirements]
    stable = r.measured[:, ids.index("closed_loop.lqr.stable")]
    assert np.all(stable > 0)
    assert not r.all_passed.any()
    assert r.success_rate()[0] == 0.0


@pytest.mark.slow
def test_montecarlo_check_is_a_wilson_lower_bound(tmp_path):
    from ctrlcheck.pipeline import RunOptions, run
    from ctrlcheck.sweep.stats import wilson_interval

    def verdict(threshold: str, tilt: float):
        _spec(tmp_path, f"  simulate.lqr.peak_tilt: {{max: {tilt}}}\n"
              f"  montecarlo.lqr.success_rate: {threshold}\n", name="mc.yaml")
        rec = run(tmp_path / "mc.yaml", RunOptions(only=("montecarlo.*",)))
        (o,) = rec.outcomes
        return o.result

    r = verdict("{min: 0.9, samples: 120}", 30.0)
    assert r.verdict is Verdict.PASS
    assert r.measured == pytest.approx(wilson_interval(120, 120)[0])
    assert "Wilson" in r.equation
    # about 20 % of the samples start beyond 4°: rate ~0.8 whose whole interval is below 0.99
    r = verdict("{min: 0.99, samples: 120}", 4.0)
    assert r.verdict is Verdict.FAIL
    assert r.details["ci95_high"] < 0.99
    assert r.measured == pytest.approx(wilson_interval(r.details["passed"], 120)[0])
    # an interval that straddles the bound cannot decide
    k = verdict("{min: 0.99, samples: 120}", 4.0).details["passed"]
    lo, hi = wilson_interval(k, 120)
    r = verdict(f"{{min: {(lo + hi) / 2}, samples: 120}}", 4.0)
    assert r.verdict is Verdict.INCONCLUSIVE


@pytest.mark.slow
def test_local_cluster_gives_the_threaded_result(cartpole):
    spec, plant = cartpole
    a = run_sweep(spec, plant, "lqr", samples=120, seed=5, scheduler="threads")
    b = run_sweep(spec, plant, "lqr", samples=120, seed=5, scheduler="processes", workers=2,
                  chunk=25)
    assert b.timing["scheduler"] == "processes" and b.timing["chunks"] == 5
    _same(a, b)


@pytest.mark.slow
def test_killed_worker_chunks_are_recomputed(cartpole):
    import logging

    from distributed import Client, LocalCluster

    spec, plant = cartpole
    ref = run_sweep(spec, plant, "lqr", samples=300, seed=9, scheduler="threads")
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None, silence_logs=logging.CRITICAL)
    try:
        # this client only asks for the workers' pids and is closed before the sweep opens its
        # own: two live clients in one process can bind one asyncio object to two event loops
        with Client(cluster) as client:
            pids = sorted(client.run(os.getpid).values())
        killed: list[int] = []

        def kill_one(done: int, total: int, passed: int) -> None:
            if not killed:  # after the first chunk, while the others run
                os.kill(pids[0], signal.SIGKILL)
                killed.append(pids[0])

        got = run_sweep(spec, plant, "lqr", samples=300, seed=9,
                        scheduler=cluster.scheduler_address, chunk=20, progress=kill_one)
        assert killed
        with pytest.raises(ProcessLookupError):
            os.kill(killed[0], 0)
    finally:
        cluster.close()
    _same(ref, got)
