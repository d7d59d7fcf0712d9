"""Dask scheduler addresses, bounded waits and missing samples (issue 29 item 3).

Oracles: the address grammar (RFC 3986 host:port with an IPv6 literal in brackets,
``ipaddress`` for the literals, ports 1–65535); a freshly closed loopback port, on which
nothing answers; a real `distributed` scheduler on 127.0.0.1 with no workers; and the
draws themselves (`ctrlcheck.sweep.sampling.draw`), which a missing sample keeps.
"""

from __future__ import annotations

import math
import socket
import time
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from ctrlcheck.cli.app import app
from ctrlcheck.errors import SweepError
from ctrlcheck.sweep.engine import execute, plan_sweep
from ctrlcheck.sweep.result import SweepResult
from ctrlcheck.sweep.sampling import draw
from ctrlcheck.sweep.scheduler import parse_address
from tests.conftest import SPECS

BAD = ["tcp://127.0.0.1:notaport", "tcp://", "tcp://[::1", "tcp://[::1]", "tcp://::1:8786",
       "tcp://127.0.0.1:0", "tcp://127.0.0.1:65536", "tcp://127.0.0.1:-1", "udp://h:8786",
       "tcp://bad_host:8786", "tcp://999.0.0.1:8786", "tcp://h:8786/path", "tcp://u@h:8786",
       "tcp://[zz::1]:8786", "tcp://h:", "inproc://", "tcp://-h:8786"]


@pytest.mark.parametrize("address", BAD)
def test_malformed_addresses_are_refused_before_connecting(address):
    with pytest.raises(SweepError, match="--scheduler"):
        parse_address(address)


@pytest.mark.parametrize(("address", "normal"), [
    ("tcp://127.0.0.1:8786", "tcp://127.0.0.1:8786"),
    ("TCP://scheduler.example.org:08786", "tcp://scheduler.example.org:8786"),
    ("tcp://[::1]:8786", "tcp://[::1]:8786"),
    ("tls://[2001:db8::1]:443", "tls://[2001:db8::1]:443"),
    ("ws://localhost:1", "ws://localhost:1"),
    ("inproc://10.0.0.1/1234/1", "inproc://10.0.0.1/1234/1"),
])
def test_well_formed_addresses_pass(address, normal):
    assert parse_address(address) == normal


@given(st.integers(-10**6, 10**6))
def test_port_range(port):
    text = f"tcp://127.0.0.1:{port}"
    if 1 <= port <= 65535:
        assert parse_address(text) == text
    else:
        with pytest.raises(SweepError):
            parse_address(text)


@pytest.mark.parametrize("address", ["tcp://127.0.0.1:notaport", "tcp://", "tcp://[::1"])
def test_cli_bad_address_exits_2_at_once(runner, address):
    t0 = time.monotonic()
    res = runner.invoke(app, ["sweep", str(SPECS / "cart-pole.yaml"), "--scheduler", address])
    assert res.exit_code == 2, res.output
    assert "--scheduler" in res.stderr and "Traceback" not in res.stderr
    assert time.monotonic() - t0 < 5  # checked before the model is derived


@pytest.fixture(scope="module")
def plan(tmp_path_factory):
    from ctrlcheck.model import derive_plant
    from ctrlcheck.spec import load_spec

    text = (SPECS / "cart-pole.yaml").read_text().replace("  duration: 5\n", "  duration: 0.2\n")
    p = tmp_path_factory.mktemp("sched") / "cp.yaml"
    p.write_text(text)
    spec = load_spec(p)
    return plan_sweep(spec, derive_plant(spec), "lqr", samples=12, seed=0)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_dead_scheduler_is_an_error_within_the_timeout(plan):
    address = f"tcp://127.0.0.1:{_free_port()}"  # closed again: nothing listens there
    t0 = time.monotonic()
    with pytest.raises(SweepError, match=r"no Dask scheduler answered at .* within 0.5 s "
                                         r"\(--connect-timeout\)"):
        execute(plan, scheduler=address, connect_timeout=0.5)
    assert time.monotonic() - t0 < 5


@pytest.fixture
def empty_scheduler():
    """A distributed scheduler on 127.0.0.1 (in this process) with no workers."""
    import logging

    from distributed import LocalCluster

    cluster = LocalCluster(n_workers=0, processes=False, protocol="tcp://", host="127.0.0.1",
                           dashboard_address=None, silence_logs=logging.CRITICAL)
    try:
        yield cluster
    finally:
        cluster.close()


def test_scheduler_without_workers_is_an_error_within_the_timeout(plan, empty_scheduler):
    address = empty_scheduler.scheduler_address
    assert address.startswith("tcp://127.0.0.1:")
    t0 = time.monotonic()
    with pytest.raises(SweepError, match=r"has no workers after 0.5 s \(--worker-timeout\)"):
        execute(plan, scheduler=address, worker_timeout=0.5, connect_timeout=5)
    assert time.monotonic() - t0 < 5


def test_chunks_dask_gives_up_on_are_reported_missing(plan, monkeypatch):
    """A chunk failing with KilledWorker (its workers died) is missing, not lost, not a pass."""
    import logging

    from distributed import KilledWorker, LocalCluster

    import ctrlcheck.sweep.engine as engine

    real = engine.run_chunk

    def flaky(p, a, b):
        if a == 4:
            raise KilledWorker("chunk-4", SimpleNamespace(address="tcp://127.0.0.1:1"), 3)
        return real(p, a, b)

    monkeypatch.setattr(engine, "run_chunk", flaky)
    cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                           dashboard_address=None, silence_logs=logging.CRITICAL)
    try:
        parts, ex = execute(plan, scheduler=cluster.scheduler_address, chunk=4)
    finally:
        cluster.close()
    assert [(a, b) for a, b, _ in ex.missing] == [(4, 8)]
    res = SweepResult.gather(plan, parts, ex, 1.0)
    s = res.summary()
    assert (s["requested"], s["completed"]) == (12, 8)
    assert s["missing"][0]["samples"] == 4 and "KilledWorker" in s["missing"][0]["reason"]
    assert s["passed"] <= 8 < s["samples"]  # never a pass
    assert not res.all_passed[4:8].any()
    # the missing rows still hold their own draws (sample i's stream)
    np.testing.assert_array_equal(res.values[4:8],
                                  draw(plan.parameters + plan.initial, plan.seed, 4, 8))
    assert all(w["sample"] not in range(4, 8) for w in s["worst"])
    assert all(math.isnan(x) for x in res.measured[4:8].ravel())


def test_exit_code_with_missing_samples():
    from ctrlcheck.cli.commands.sweep import _exit_code

    base = {"spec": "s.yaml", "requested": 10, "samples": 10,
            "missing": [{"start": 5, "stop": 10, "samples": 5, "reason": "KilledWorker"}]}
    assert _exit_code({**base, "passed": 5, "completed": 5}) == 3  # undecided, not a pass
    assert _exit_code({**base, "passed": 4, "completed": 5}) == 1  # a sample that ran failed
    assert _exit_code({**base, "passed": 10, "completed": 10, "missing": []}) == 0


def test_every_worker_leaving_mid_run_is_an_error_within_the_timeout(plan, monkeypatch):
    import logging
    import threading

    from distributed import LocalCluster

    import ctrlcheck.sweep.engine as engine

    def slow(p, a, b):
        time.sleep(0.6)
        raise AssertionError("never gathered")

    monkeypatch.setattr(engine, "run_chunk", slow)
    cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                           dashboard_address=None, silence_logs=logging.CRITICAL)
    try:
        stop = threading.Timer(0.1, lambda: cluster.scale(0))
        stop.start()
        t0 = time.monotonic()
        with pytest.raises(SweepError, match=r"every worker .* left and none came back within "
                                             r"0.3 s \(--worker-timeout\); 12 sample\(s\)"):
            execute(plan, scheduler=cluster.scheduler_address, chunk=4, worker_timeout=0.3)
        assert time.monotonic() - t0 < 8
        stop.join()
    finally:
        cluster.close()
