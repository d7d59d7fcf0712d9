"""The ``montecarlo`` check family: a sweep's success rate as a CI check.

A ``verify:`` entry ``montecarlo.<c>.success_rate: {min: 0.99, samples: 2000, seed: 0}``
runs a sweep of controller ``<c>`` (threads in this process) and reports

    montecarlo.<c>.success_rate    Wilson 95 % lower bound of the success rate    >= min

The measured value is the *lower* end of the Wilson (1927) interval, not the observed
rate, so a pass says "with 95 % confidence (97.5 % one-sided) at least ``min`` of the
sampled plants meet every requirement": 2000 passes out of 2000 measure 0.99808. The
verdict is FAIL only when the whole interval lies below ``min`` (the rate is below it
with that confidence), and INCONCLUSIVE when the interval straddles ``min`` (more
samples would decide). Without ``samples`` the sweep draws 1000.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

from ctrlcheck.errors import SimulationError, SweepError
from ctrlcheck.spec import Spec
from ctrlcheck.verify.registry import CheckContext, register
from ctrlcheck.verify.result import CheckResult, Verdict

DEFAULT_SAMPLES = 1000
#: the bound when the entry gives no ``min``
DEFAULT_MIN = 0.95
EQUATION = ("Wilson (1927) 95 % score interval of the fraction of sampled plants meeting "
            "every requirement; measured = its lower bound")


def _applies(spec: Spec) -> bool:
    return spec.model.task is not None and spec.model.plant.kind != "linear"


def _controllers(ctx: CheckContext, key: str) -> list[str]:
    import fnmatch

    parts = key.split(".")
    names = list(ctx.spec.model.controllers)
    if len(parts) < 2 or parts[1] in ("*", ""):
        return names
    hit = [n for n in names if fnmatch.fnmatchcase(n, parts[1])]
    if not hit:
        raise ctx.spec.error(("verify", key), f"no controller matches {parts[1]!r}; the spec "
                             f"has {names}")
    return hit


@register("montecarlo", default=False, applies=_applies, order=90)
def montecarlo_family(ctx: CheckContext) -> Iterator[CheckResult]:
    """Monte Carlo success rate of a controller over the spec's uncertainty (Wilson bound).

    Yields each controller's result as soon as its sweep is done, so that a numerical
    warning of a sweep is recorded on that controller's check (`ctrlcheck.pipeline`).
    """
    from ctrlcheck.sweep import run_sweep

    seen: set[str] = set()
    for e in ctx.entries:
        key = e.get("key", "")
        samples = e.get("samples") or DEFAULT_SAMPLES
        seed = e.get("seed") or 0
        if samples < 1:
            raise ctx.spec.error(("verify", key, "samples"), f"samples must be >= 1; found "
                                 f"{samples}")
        bound = None
        if e.get("min") is not None:
            bound = ctx.spec.value(("verify", key, "min"), e["min"])
        for name in _controllers(ctx, key):
            cid = f"montecarlo.{name}.success_rate"
            if cid in seen:
                continue
            seen.add(cid)
            try:
                res = run_sweep(ctx.spec, ctx.model, name, samples=int(samples),
                                seed=int(seed), scheduler="threads")
            except (SweepError, SimulationError) as exc:
                yield CheckResult.inconclusive(cid, reason=str(exc), equation=EQUATION)
                continue
            ctx.artifacts.setdefault("figures", []).extend(_figures(res, name))
            yield _result(cid, res.summary(), bound)


def _result(cid: str, s: dict[str, Any], bound: float | None) -> CheckResult:
    lo, hi = s["ci95"]
    details = {"samples": s["samples"], "seed": s["seed"], "passed": s["passed"],
               "success_rate": s["success_rate"], "ci95_low": lo, "ci95_high": hi,
               "requirements": ", ".join(s["requirements"]),
               "worst_sample": s["worst"][0]["sample"] if s["worst"] else -1,
               "worst_check": s["worst"][0]["check_id"] if s["worst"] else "",
               # the measured value is a confidence bound: missing the threshold with it
               # does not show the true rate misses it (see outcome.apply_entries)
               "recheck": "FAIL only if the whole Wilson interval lies below the bound"}
    b = DEFAULT_MIN if bound is None else bound
    r = CheckResult.from_bound(cid, measured=lo, bound=b, sense=">=", equation=EQUATION,
                               details=details)
    if r.verdict is Verdict.FAIL and hi >= b:
        r = CheckResult.inconclusive(cid, reason=f"the Wilson interval [{lo:.4g}, {hi:.4g}] "
                                     f"contains the bound {b:g}; more samples would decide",
                                     equation=EQUATION, measured=lo, bound=b, sense=">=",
                                     details=details)
    return r


def _figures(res: Any, name: str) -> list[dict[str, str]]:
    from ctrlcheck.sweep.plots import histograms, scatter

    rate, (lo, hi) = res.success_rate()
    cap = (f"{res.count} samples, {int(res.all_passed.sum())} meet every requirement "
           f"(Wilson 95 %: [{lo:.4g}, {hi:.4g}])")
    if not math.isfinite(rate):
        cap = ""
    return [{"key": f"montecarlo-{name}-histograms", "title": f"Monte Carlo: {name}, "
             "measured indices", "caption": cap, "svg": histograms(res)},
            {"key": f"montecarlo-{name}-scatter", "title": f"Monte Carlo: {name}, most "
             "influential parameters", "caption": cap, "svg": scatter(res)}]


__all__ = ["montecarlo_family"]
