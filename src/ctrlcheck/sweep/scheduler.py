"""Dask schedulers for sweeps: addresses checked up front, bounded waits, no lost samples.

``--scheduler tcp://host:8786`` is parsed before anything connects (`parse_address`): the
schemes Dask speaks over a network (``tcp``, ``tls``, ``ws``, ``wss``) need a host (a
name, an IPv4 address or an IPv6 address in brackets) and a port 1–65535; ``inproc://``
names a scheduler in this process. A malformed address is a `SweepError` (exit 2) at once.

Connecting waits at most ``connect_timeout`` seconds, and a scheduler must have a worker
within ``worker_timeout`` seconds, at the start and whenever every worker has left during
the run; either wait running out is a `SweepError` (exit 2) saying which. These are limits
on how long the run waits, never inputs of a verdict. A chunk that Dask gives up on after
its retries (its workers died, `distributed.KilledWorker`) is not lost silently: its
samples are reported as missing (`Execution.missing`), and a sweep with missing samples
never passes.
"""

from __future__ import annotations

import ipaddress
import logging
import re
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any

from ctrlcheck.errors import PkgError, SweepError

#: schemes of Dask's network comms (distributed.comm), and the in-process one
NETWORK_SCHEMES = ("tcp", "tls", "ws", "wss")
SCHEMES = (*NETWORK_SCHEMES, "inproc")
#: default waits (s): connecting to the scheduler, and for a first worker
CONNECT_TIMEOUT = 10.0
WORKER_TIMEOUT = 60.0
#: how often (s) the run looks at the workers while it waits for chunks
POLL_S = 0.5
#: a host name: dot-separated labels of letters, digits and inner hyphens (RFC 1123)
_LABEL = re.compile(r"(?!-)[A-Za-z0-9-]{1,63}(?<!-)")


def _usage(text: str, problem: str) -> SweepError:
    return SweepError(f"--scheduler {text!r}: {problem}; expected a Dask scheduler address "
                      "such as tcp://127.0.0.1:8786, tcp://[::1]:8786 or tls://host:8786 (or "
                      "threads, processes, auto)")


def _host(text: str, host: str) -> str:
    """Validate the host part of an address (a name, IPv4, or IPv6 in brackets)."""
    if host.startswith("["):
        if not host.endswith("]"):
            raise _usage(text, "an IPv6 address needs its closing bracket")
        try:
            ipaddress.IPv6Address(host[1:-1])
        except ValueError:
            raise _usage(text, f"{host[1:-1]!r} is not an IPv6 address") from None
        return host
    if ":" in host:
        raise _usage(text, "an IPv6 address goes in brackets, e.g. tcp://[::1]:8786")
    if not host:
        raise _usage(text, "the host is missing")
    if re.fullmatch(r"[0-9.]+", host):
        try:
            ipaddress.IPv4Address(host)
        except ValueError:
            raise _usage(text, f"{host!r} is not an IPv4 address") from None
        return host
    labels = host.rstrip(".").split(".")
    if len(host) > 253 or not all(_LABEL.fullmatch(x) for x in labels):
        raise _usage(text, f"{host!r} is not a host name (letters, digits, hyphens and dots)")
    return host


def parse_address(text: str) -> str:
    """Check a Dask scheduler address and return it normalized (scheme in lower case).

    Parameters
    ----------
    text
        ``scheme://host:port`` (``tcp``, ``tls``, ``ws``, ``wss``), or ``inproc://...``.

    Returns
    -------
    str

    Raises
    ------
    SweepError
        The address is malformed (exit 2), before anything connects.
    """
    scheme, sep, rest = text.strip().partition("://")
    scheme = scheme.lower()
    if not sep or scheme not in SCHEMES:
        raise _usage(text, f"the scheme must be one of {', '.join(s + '://' for s in SCHEMES)}")
    if scheme == "inproc":
        if not rest or any(c.isspace() for c in rest):
            raise _usage(text, "inproc:// needs the address of a scheduler in this process")
        return f"inproc://{rest}"
    if not rest:
        raise _usage(text, "the host and port are missing")
    if any(c in rest for c in "/?#@ \t"):
        raise _usage(text, "only host:port may follow the scheme (no path, user or spaces)")
    if rest.startswith("[") and "]" in rest:
        close = rest.index("]")
        host, port = rest[:close + 1], rest[close + 1:]
        if port and not port.startswith(":"):
            raise _usage(text, "':port' must follow the bracketed IPv6 address")
        port = port[1:]
        have_port = bool(rest[close + 1:])
    else:
        host, have, port = rest.rpartition(":")
        have_port = bool(have)
        if not have_port:
            host = rest
    host = _host(text, host)
    if not have_port or not port:
        raise _usage(text, "the port is missing (Dask's default scheduler port is 8786)")
    if not port.isdigit() or not 1 <= int(port) <= 65535:
        raise _usage(text, f"the port must be an integer 1-65535, found {port!r}")
    return f"{scheme}://{host}:{int(port)}"


@dataclass
class Execution:
    """How the chunks ran (for ``timing``), and the sample ranges that did not."""

    scheduler: str
    workers: int
    startup_s: float = 0.0
    shutdown_s: float = 0.0
    #: (start, stop, reason) of every chunk Dask gave up on
    missing: list[tuple[int, int, str]] = field(default_factory=list)


def _workers(client: Any) -> int:
    return sum(int(w.get("nthreads", 1)) for w in client.scheduler_info()["workers"].values())


def _wait_for_workers(client: Any, address: str, timeout: float) -> None:
    try:
        client.wait_for_workers(1, timeout=timeout)
    except TimeoutError:
        raise SweepError(f"the Dask scheduler at {address} has no workers after {timeout:g} s "
                         f"(--worker-timeout); start some with `dask worker {address}`"
                         ) from None


@contextmanager
def dask_client(address: str | None, workers: int, execution: Execution, *,
                connect_timeout: float = CONNECT_TIMEOUT,
                worker_timeout: float = WORKER_TIMEOUT) -> Iterator[Any]:
    """Open a distributed Client on ``address``, or on a LocalCluster (127.0.0.1, no dashboard).

    Raises
    ------
    SweepError
        No scheduler answered within ``connect_timeout`` s, or it had no worker within
        ``worker_timeout`` s.
    """
    import distributed

    # distributed has no type annotations
    Client: Any = distributed.Client
    LocalCluster: Any = distributed.LocalCluster
    t0 = time.perf_counter()
    if address is not None:
        quiet = logging.getLogger("distributed")
        level = quiet.level
        quiet.setLevel(logging.CRITICAL)  # its retries are reported once, below
        try:
            client = Client(address, timeout=f"{connect_timeout}s")
        except Exception as exc:  # every way distributed fails to connect (OSError, ...)
            raise SweepError(f"no Dask scheduler answered at {address} within "
                             f"{connect_timeout:g} s (--connect-timeout): "
                             f"{type(exc).__name__}: {exc}; is `dask scheduler` running "
                             "there, on that port?") from None
        finally:
            quiet.setLevel(level)
        try:
            _wait_for_workers(client, address, worker_timeout)
            execution.workers = max(1, _workers(client))
            execution.startup_s = time.perf_counter() - t0
            yield client
        finally:
            client.close()
        return
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           host="127.0.0.1", dashboard_address=None,
                           silence_logs=logging.CRITICAL)
    t1 = time.perf_counter()
    try:
        client = Client(cluster)
        try:
            execution.startup_s = time.perf_counter() - t0
            yield client
        finally:
            t1 = time.perf_counter()
            client.close()
    finally:
        cluster.close()
        execution.shutdown_s = time.perf_counter() - t1


def _lost(exc: BaseException) -> bool:
    """Tell whether a chunk failed because its workers or the connection went away."""
    import distributed
    from distributed.comm.core import CommClosedError

    return isinstance(exc, (distributed.KilledWorker, CommClosedError)) and not isinstance(
        exc, PkgError)


def _describe(exc: BaseException | None) -> str:
    if exc is None:
        return "cancelled"
    try:
        return f"{type(exc).__name__}: {exc}"
    except Exception:  # distributed's exceptions format their own state
        return type(exc).__name__


def gather(client: Any, futures: list[Any], parts: list[tuple[int, int]],
           execution: Execution, done: Callable[[Any], None], *,
           worker_timeout: float = WORKER_TIMEOUT) -> None:
    """Hand each finished chunk to ``done``; record the chunks Dask gave up on as missing.

    Waits in steps of `POLL_S`; when the scheduler has had no worker for ``worker_timeout``
    s while chunks are pending, the run ends with a `SweepError` (how many samples were
    done is in the message).
    """
    import distributed

    wait: Any = distributed.wait
    where = dict(zip((f.key for f in futures), parts, strict=True))
    pending = set(futures)
    idle_since: float | None = None
    while pending:
        try:
            finished, pending = wait(list(pending), timeout=POLL_S,
                                     return_when="FIRST_COMPLETED")
        except TimeoutError:
            finished = set()
        except OSError as exc:
            raise SweepError(f"lost the Dask scheduler {execution.scheduler} during the "
                             f"sweep: {exc}") from None
        pending = set(pending)
        for f in finished:
            a, b = where[f.key]
            if f.status == "finished":
                done(f.result())
                continue
            error = f.exception()
            if f.status == "cancelled" or _lost(error):
                execution.missing.append((a, b, _describe(error)))
                continue
            raise error  # an error of run_chunk itself: the same as in a thread
        if finished:
            idle_since = None
            continue
        try:
            alive = _workers(client)
        except OSError as exc:
            raise SweepError(f"lost the Dask scheduler {execution.scheduler} during the "
                             f"sweep: {exc}") from None
        now = time.monotonic()
        idle_since = None if alive else (idle_since or now)
        if idle_since is not None and now - idle_since > worker_timeout:
            left = sum(where[f.key][1] - where[f.key][0] for f in pending)
            client.cancel(list(pending))
            raise SweepError(f"every worker of the Dask scheduler {execution.scheduler} left "
                             f"and none came back within {worker_timeout:g} s "
                             f"(--worker-timeout); {left} sample(s) were not run")
