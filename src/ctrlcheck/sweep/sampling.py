"""What a sweep draws: parameter distributions, initial-state ranges, per-sample random streams.

Sample ``i`` of a sweep with seed ``s`` draws its uniforms from
``numpy.random.default_rng(SeedSequence(s, spawn_key=(i,)))``, which is exactly the
``i``-th child of ``SeedSequence(s).spawn(N)`` (numpy builds children that way), without
materializing N children. Each sample therefore gets the same values whichever chunk,
worker or scheduler computes it. The uniforms are mapped to each distribution by its
inverse CDF (one uniform per parameter, then one per initial-state coordinate), so a
truncated normal costs no rejection loop and stays reproducible.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.errors import SweepError
from ctrlcheck.spec import Spec, dot
from ctrlcheck.spec.schema import Distribution, UncertainParameter

Array = NDArray[np.float64]


@dataclass(frozen=True)
class Draw:
    """One sampled quantity: a base parameter or an initial coordinate (or velocity).

    ``kind`` is ``uniform`` over [lo, hi], ``normal`` (a = mean, b = std) or
    ``lognormal`` (ln x normal with a = mu, b = sigma), the last two truncated to [lo, hi].
    """

    name: str
    kind: str
    lo: float
    hi: float
    a: float = math.nan
    b: float = math.nan

    def transform(self, u: Array) -> Array:
        """Inverse CDF of the (truncated) distribution at the uniforms ``u`` in [0, 1)."""
        if self.kind == "uniform" or self.lo == self.hi:
            return self.lo + (self.hi - self.lo) * u
        from scipy.stats import truncnorm  # 1.5 s of imports: only when a sweep samples

        if self.kind == "normal":
            lo, hi, m, s = self.lo, self.hi, self.a, self.b
            x = np.asarray(truncnorm.ppf(u, (lo - m) / s, (hi - m) / s, loc=m, scale=s), float)
            out: Array = np.clip(x, lo, hi)
            return out
        if self.kind == "lognormal":
            llo, lhi, m, s = math.log(self.lo), math.log(self.hi), self.a, self.b
            x = np.exp(np.asarray(truncnorm.ppf(u, (llo - m) / s, (lhi - m) / s, loc=m,
                                                scale=s), float))
            # a new name, not `out` again: mypy >= 2 gives a re-assigned name the new value's
            # type (Any from np.clip), whatever the first annotation said
            clipped: Array = np.clip(x, self.lo, self.hi)
            return clipped
        raise ValueError(f"unknown distribution {self.kind!r}")

    def describe(self) -> dict[str, object]:
        """JSON form."""
        d: dict[str, object] = {"name": self.name, "distribution": self.kind,
                                "range": [self.lo, self.hi]}
        if self.kind == "normal":
            d["normal"] = [self.a, self.b]
        elif self.kind == "lognormal":
            d["lognormal"] = [self.a, self.b]
        return d


def parameter_draws(spec: Spec, base: tuple[str, ...], *,
                    ranges: Mapping[str, tuple[float, float]] | None = None
                    ) -> tuple[Draw, ...]:
    """Return the ranged base parameters in spec order, with their ``distribution:`` if any.

    Parameters
    ----------
    spec
        The spec (its ``parameters:``).
    base
        The plant's base parameter names.
    ranges
        Replaces the spec's ranges (parameters not in it are not sampled); a
        parameter's ``distribution:`` is kept and truncated to the new range.

    Returns
    -------
    tuple of Draw
    """
    rng_map = dict(ranges) if ranges is not None else dict(spec.ranges)
    unknown = set(rng_map) - set(base)
    if unknown:
        raise SweepError(f"{spec.path}: not base parameters of the plant: {sorted(unknown)}")
    order = [k for k in spec.model.parameters if k in rng_map] + sorted(
        set(rng_map) - set(spec.model.parameters))
    out = []
    for name in order:
        lo, hi = (float(v) for v in rng_map[name])
        if not lo <= hi:
            raise SweepError(f"range of {name}: expected lo <= hi; found [{lo:g}, {hi:g}]")
        raw = spec.model.parameters.get(name)
        dist = raw.distribution if isinstance(raw, UncertainParameter) else None
        if isinstance(dist, Distribution):
            kind = "normal" if dist.normal is not None else "lognormal"
            pair = dist.normal if dist.normal is not None else dist.lognormal
            assert pair is not None
            path = ("parameters", name, "distribution", kind)
            a, b = (spec.value(path + (k,), v) for k, v in enumerate(pair))
            if kind == "lognormal" and not lo > 0:
                raise SweepError(f"{name}: a lognormal parameter needs a positive range")
            out.append(Draw(name, kind, lo, hi, a, b))
        else:
            out.append(Draw(name, "uniform", lo, hi))
    return tuple(out)


def initial_draws(spec: Spec, coordinates: tuple[str, ...]) -> tuple[Draw, ...]:
    """Uniform draws of the task's ``initial_range:`` (coordinates, then ``_dot`` velocities)."""
    task = spec.model.task
    if task is None or not task.initial_range:
        return ()
    out = []
    for c, pair in task.initial_range.items():
        path = ("task", "initial_range", c)
        lo, hi = (spec.value(path + (k,), v) for k, v in enumerate(pair))
        if c not in coordinates and c not in {dot(q) for q in coordinates}:
            raise spec.error(path, f"{c!r} is not an independent coordinate or its velocity")
        out.append(Draw(c, "uniform", lo, hi))
    return tuple(out)


def uniforms(seed: int, start: int, stop: int, width: int) -> Array:
    """(stop − start) × width uniforms; row i from sample (start + i)'s own stream."""
    out = np.empty((stop - start, width))
    for r, i in enumerate(range(start, stop)):
        out[r] = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(i,))).random(width)
    return out


def draw(draws: tuple[Draw, ...], seed: int, start: int, stop: int) -> Array:
    """Return the values of samples ``start .. stop − 1`` (rows) of every draw (columns).

    Parameters
    ----------
    draws
        What is sampled, in column order (each column consumes one uniform per sample).
    seed
        The sweep's seed.
    start, stop
        Sample indices.

    Returns
    -------
    numpy.ndarray
        (stop − start) × len(draws) values.
    """
    u = uniforms(seed, start, stop, len(draws))
    if not draws:
        return u
    return np.column_stack([d.transform(u[:, j]) for j, d in enumerate(draws)])


__all__ = ["Draw", "draw", "initial_draws", "parameter_draws", "uniforms"]
