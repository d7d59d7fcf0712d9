"""On-disk memo of SDP answers: the same problem, solver and versions give the stored answer.

The Lyapunov SDPs (`ctrlcheck.verify._lmi.decay_sdp`, `ctrlcheck.verify._lmi.saturated_ellipsoid`)
are the slow step of a warm ``verify`` (a 14-state invariant-ellipsoid SDP of a 7-joint arm
takes 30 s in Clarabel). An interior-point solve is a deterministic function of its data on
one machine, so its answer is stored under ``$CTRLCHECK_CACHE_DIR/sdp/`` and returned for
the same arguments: the key covers every argument (arrays by their bytes, floats by their
exact hex), the source of `ctrlcheck.verify._lmi`, the versions of ctrlcheck, numpy, scipy,
cvxpy, Clarabel and SCS, the machine and the BLAS kernel override (``OPENBLAS_CORETYPE``).
The answer is a candidate, never a verdict: the certificates re-check it in numpy as if it
came from the solver; the memoized linearized-loop runs (`memoize_value`) are values a check
compares with its bound. An entry is data only (JSON with floats written exactly, never a
pickle), authenticated with an HMAC-SHA256 under the user's cache key
(`ctrlcheck.model.cacheauth`, kept outside the cache folder), written atomically, and ignored
(recomputed) when damaged, of another key, or not authenticated by this user's key (one
warning line: a cache copied in from elsewhere is rebuilt, never trusted), as the model cache
(docs/cache.md). ``CTRLCHECK_NO_CACHE=1`` bypasses it.
"""

from __future__ import annotations

import functools
import hashlib
import inspect
import json
import math
import os
import platform
import time
from collections.abc import Callable
from importlib import metadata
from pathlib import Path
from typing import Any, TypeVar

import numpy as np

from ctrlcheck import __version__
from ctrlcheck.model import cache as model_cache
from ctrlcheck.model import cacheauth, cachedir

MAGIC = b"ctrlcheck-sdp-cache 2 "
#: the HMAC domain of an entry
DOMAIN = "sdp-entry"
#: an entry larger than this is ignored (bytes)
MAX_ENTRY_BYTES = 64 * 1024 * 1024
#: environment variables that select BLAS kernels or threads (answers may depend on them)
BLAS_ENV = ("OPENBLAS_CORETYPE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_CBWR",
            "MKL_NUM_THREADS", "MKL_DEBUG_CPU_TYPE")
_DISTRIBUTIONS = ("numpy", "scipy", "cvxpy", "clarabel", "scs")

F = TypeVar("F", bound=Callable[..., Any])


class Unencodable(TypeError):
    """A value the memo cannot store exactly (then the call is simply not memoized)."""


def _key_part(v: Any, h: Any) -> None:
    """Feed an exact, typed encoding of ``v`` into the hash ``h``."""
    if isinstance(v, np.ndarray):
        a = np.ascontiguousarray(v)
        h.update(f"nd:{a.dtype.str}:{a.shape}:".encode())
        h.update(a.tobytes())
    elif isinstance(v, bool | None | str | int) and not isinstance(v, np.generic):
        h.update(f"{type(v).__name__}:{v!r};".encode())
    elif isinstance(v, float | np.floating):
        h.update(f"f:{float(v).hex()};".encode())
    elif isinstance(v, list | tuple):
        h.update(f"{type(v).__name__}[{len(v)}:".encode())
        for x in v:
            _key_part(x, h)
        h.update(b"]")
    else:
        raise Unencodable(f"cannot key a {type(v).__name__}")


def _environment() -> str:
    vers = []
    for dist in _DISTRIBUTIONS:
        try:
            vers.append(f"{dist}={metadata.version(dist)}")
        except metadata.PackageNotFoundError:
            vers.append(f"{dist}=-")
    env = [f"{k}={os.environ.get(k, '')}" for k in BLAS_ENV]
    return ";".join([__version__, *vers, *env, platform.machine(), platform.processor()])


def source_hash(fn: Callable[..., Any]) -> str:
    """Hash the source file of ``fn``'s module (read once, at the first look-up).

    Parameters
    ----------
    fn
        A function.

    Returns
    -------
    str
        Hex sha256 of the file ("" when it has no source file).
    """
    path = inspect.getsourcefile(fn)
    return _file_hash(path) if path else ""


@functools.cache
def _file_hash(path: str) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def call_key(fn: Callable[..., Any], args: tuple[Any, ...], kwargs: dict[str, Any],
             src: str = "") -> str:
    """Hash ``fn(*args, **kwargs)`` into its memo key (every argument, defaults included).

    Parameters
    ----------
    fn
        The memoized function.
    args, kwargs
        Its arguments.
    src
        `source_hash` of ``fn``.

    Returns
    -------
    str
        Hex sha256.

    Raises
    ------
    Unencodable
        An argument has no exact encoding.
    """
    bound = inspect.signature(fn).bind(*args, **kwargs)
    bound.apply_defaults()
    h = hashlib.sha256()
    # this module's own source too: it decides how an answer is stored and read back
    h.update(f"{fn.__module__}.{fn.__qualname__};{src};{_file_hash(__file__)};"
             f"{_environment()};".encode())
    for name, v in bound.arguments.items():
        h.update(name.encode() + b"=")
        _key_part(v, h)
    return h.hexdigest()


def encode(v: Any) -> Any:
    """``v`` as JSON data that `decode` turns back into an equal value (floats exact).

    Parameters
    ----------
    v
        Arrays, floats, ints, strings, None, lists, tuples, str-keyed dicts, enums of str.

    Returns
    -------
    Any
        JSON-serializable data.
    """
    if isinstance(v, np.ndarray):
        if v.dtype.kind not in "fiub":
            raise Unencodable(f"array of dtype {v.dtype}")
        return {"__nd__": v.dtype.str, "shape": list(v.shape),
                "data": [encode(x) for x in v.reshape(-1).tolist()]}
    if isinstance(v, bool | None | str) or (isinstance(v, int) and not isinstance(v, bool)):
        return v.value if hasattr(v, "value") and isinstance(v, str) else v
    if isinstance(v, float | np.floating):
        x = float(v)
        return x if math.isfinite(x) else {"__float__": repr(x)}
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, tuple):
        return {"__tuple__": [encode(x) for x in v]}
    if isinstance(v, list):
        return [encode(x) for x in v]
    if isinstance(v, dict) and all(isinstance(k, str) for k in v):
        return {"__dict__": {k: encode(x) for k, x in v.items()}}
    raise Unencodable(f"cannot store a {type(v).__name__}")


def decode(d: Any) -> Any:
    """Return the value `encode` stored.

    Parameters
    ----------
    d
        Data read from JSON.

    Returns
    -------
    Any
        The value (arrays as numpy arrays of their dtype).
    """
    if isinstance(d, list):
        return [decode(x) for x in d]
    if isinstance(d, dict):
        if "__nd__" in d:
            data = [decode(x) for x in d["data"]]
            return np.array(data, dtype=np.dtype(d["__nd__"])).reshape(d["shape"])
        if "__float__" in d:
            return float(d["__float__"])
        if "__tuple__" in d:
            return tuple(decode(x) for x in d["__tuple__"])
        if "__dict__" in d:
            return {k: decode(x) for k, x in d["__dict__"].items()}
        raise ValueError("unknown entry")
    return d


def _folder() -> Path | None:
    if not model_cache.enabled():
        return None
    root = cachedir.trusted_dir(model_cache.cache_dir())
    if root is None or model_cache.auth_key() is None:
        return None
    return cachedir.trusted_dir(root / "sdp", private=True)


def _read(path: Path, key: str) -> Any:
    raw = cachedir.read_entry(path, MAX_ENTRY_BYTES, "")  # an unreadable memo: recomputed
    if raw is None:
        return None
    auth = model_cache.auth_key()
    if auth is None or len(raw) > MAX_ENTRY_BYTES:
        return None
    head, _, body = raw.partition(b"\n")
    if not head.startswith(MAGIC):
        return None  # not an entry of this version: recomputed and overwritten
    if not cacheauth.verify(auth, head[len(MAGIC):], DOMAIN, key.encode(), body):
        cacheauth.foreign_entry(path.parent, "SDP memo entries")
        return None
    try:
        doc = json.loads(body.decode("utf-8"))
        if doc.get("key") != key:
            return None
        return doc["value"]
    except (ValueError, KeyError, TypeError, AttributeError):
        return None


def _write(path: Path, key: str, value: Any) -> None:
    auth = model_cache.auth_key()
    if auth is None:
        return
    body = json.dumps({"key": key, "value": value}, separators=(",", ":")).encode("utf-8")
    data = MAGIC + cacheauth.sign(auth, DOMAIN, key.encode(), body).encode() + b"\n" + body
    try:
        cachedir.atomic_write(path, data, mode=0o600)
    except OSError:
        return


def memoize_solution(fn: F) -> F:
    """Decorate an `ctrlcheck.verify._lmi` SDP routine returning an `LMISolution` with the memo.

    Parameters
    ----------
    fn
        The routine (its arguments: arrays, floats, bools, None, strings and sequences).

    Returns
    -------
    callable
        ``fn`` that first looks the call up in ``$CTRLCHECK_CACHE_DIR/sdp/``; a hit returns
        the stored solution (its ``solve_time`` is the time of the look-up, its
        ``construction_time`` 0).
    """
    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        from ctrlcheck.verify._lmi import LMISolution, SolveStatus

        t0 = time.perf_counter()
        folder = _folder()
        try:
            key = call_key(fn, args, kwargs, source_hash(fn)) if folder is not None else None
        except Unencodable:
            key = None
        if folder is None or key is None:
            return fn(*args, **kwargs)
        path = folder / f"{key}.json"
        stored = _read(path, key)
        if stored is not None:
            try:
                return LMISolution(decode(stored["P"]), decode(stored["value"]),
                                   SolveStatus(stored["status"]), stored["solver"], 0.0,
                                   time.perf_counter() - t0, int(stored["solves"]),
                                   decode(stored["extra"]))
            except (ValueError, KeyError, TypeError):
                pass  # damaged: recompute and overwrite
        sol = fn(*args, **kwargs)
        try:
            value = {"P": encode(sol.P), "value": encode(sol.value),
                     "status": sol.status.value, "solver": sol.solver, "solves": sol.solves,
                     "extra": encode(sol.extra)}
        except Unencodable:
            return sol
        _write(path, key, value)
        return sol

    return wrapper  # type: ignore[return-value]


def memoize_value(fn: F) -> F:
    """Decorate a deterministic numeric routine whose result `encode` can store, with the memo.

    Used for the linearized-loop runs of the boundary simulations
    (`ctrlcheck.simulate.ellipsoid_checks.linear_saturated_max_v`): numpy and scipy only,
    so a function of its arguments, the code and the versions in the key.

    Parameters
    ----------
    fn
        The routine (arguments as for `memoize_solution`).

    Returns
    -------
    callable
        ``fn`` that first looks the call up in ``$CTRLCHECK_CACHE_DIR/sdp/``.
    """
    @functools.wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        folder = _folder()
        try:
            key = call_key(fn, args, kwargs, source_hash(fn)) if folder is not None else None
        except Unencodable:
            key = None
        if folder is None or key is None:
            return fn(*args, **kwargs)
        path = folder / f"{key}.json"
        stored = _read(path, key)
        if stored is not None:
            try:
                return decode(stored)
            except (ValueError, KeyError, TypeError):
                pass  # damaged: recompute and overwrite
        out = fn(*args, **kwargs)
        try:
            data = encode(out)
        except Unencodable:
            return out
        _write(path, key, data)
        return out

    return wrapper  # type: ignore[return-value]
