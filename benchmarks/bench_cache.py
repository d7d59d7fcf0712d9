"""Model cache: reading a stored model (checksum + JSON + whitelisting builder) vs deriving it.

For every bundled spec: the time of `derive_symbolic` (the symbolic derivation the cache
saves), the time of `cache.load` of its entry from disk (read, SHA-256, JSON parse, rebuild
of every node with ``evaluate=False``), their ratio, and the entry's size. Best of three
repeats each, in the same run (sympy's caches warm for both), then the first derivation and
the first read in fresh processes (caches cold); nothing here asserts a time.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


def _best(fn: Any, repeats: int = 3) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def rows() -> list[dict[str, Any]]:
    """One row per bundled spec."""
    from ctrlcheck.model import cache
    from ctrlcheck.model.derive import derive_symbolic
    from ctrlcheck.spec import load_spec

    out = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        folder.chmod(0o700)
        for path in sorted((ROOT / "specs").glob("*.yaml")):
            spec = load_spec(path)
            key = cache.cache_key(spec.text)
            sym = derive_symbolic(spec)
            t_derive = _best(lambda spec=spec: derive_symbolic(spec))
            cache.store(key, sym, folder)
            t_load = _best(lambda key=key: cache.load(key, folder))
            size = (folder / f"{key}.json").stat().st_size
            out.append({"spec": path.name, "derive": t_derive, "load": t_load,
                        "ratio": t_derive / t_load, "bytes": size})
    return out


_COLD = r"""
import sys, time
from ctrlcheck.model import cache
from ctrlcheck.model.derive import derive_symbolic
from ctrlcheck.spec import load_spec
spec = load_spec(sys.argv[1])
key = cache.cache_key(spec.text)
t0 = time.perf_counter()
sym = cache.load(key, cache.models_dir()) if sys.argv[2] == "load" else derive_symbolic(spec)
assert sym is not None
print(time.perf_counter() - t0)
"""


def cold_rows(names: tuple[str, ...] = ("anthropomorphic-3dof.yaml", "spherical-pendulum.yaml",
                                        "planar-2dof-arm.yaml")) -> list[dict[str, Any]]:
    """First derivation vs first cache read, each in a fresh process (sympy's caches cold)."""
    import os
    import subprocess
    import sys

    from ctrlcheck.model import cache
    from ctrlcheck.model.derive import derive_symbolic
    from ctrlcheck.spec import load_spec

    out = []
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, CTRLCHECK_CACHE_DIR=tmp)
        env.pop("CTRLCHECK_NO_CACHE", None)
        os.environ["CTRLCHECK_CACHE_DIR"] = tmp
        for name in names:
            spec = load_spec(ROOT / "specs" / name)
            folder = cache.models_dir()
            assert folder is not None
            cache.store(cache.cache_key(spec.text), derive_symbolic(spec), folder)
            t = {}
            for mode in ("derive", "load"):
                r = subprocess.run([sys.executable, "-c", _COLD, str(ROOT / "specs" / name),
                                    mode], env=env, capture_output=True, text=True, check=True)
                t[mode] = float(r.stdout.strip())
            out.append({"spec": name, "derive": t["derive"], "load": t["load"],
                        "ratio": t["derive"] / t["load"]})
    return out


def main(argv: list[str] | None = None) -> list[dict[str, Any]]:
    """Print the table (Markdown) and return its rows."""
    rs = rows()
    print("| spec | derive [ms] | load from cache [ms] | derive / load | entry [bytes] |")
    print("|---|---|---|---|---|")
    for r in rs:
        print(f"| {r['spec']} | {r['derive'] * 1e3:.1f} | {r['load'] * 1e3:.2f} | "
              f"{r['ratio']:.0f} | {r['bytes']} |")
    cold = cold_rows()
    print()
    print("| spec (fresh process) | first derivation [ms] | first cache read [ms] | ratio |")
    print("|---|---|---|---|")
    for r in cold:
        print(f"| {r['spec']} | {r['derive'] * 1e3:.0f} | {r['load'] * 1e3:.1f} | "
              f"{r['ratio']:.0f} |")
    return rs + cold


if __name__ == "__main__":
    main()
