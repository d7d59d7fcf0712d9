"""Performance indices of a sampled trajectory (a template compiled by numba, see `codegen`).

All indices are computed from the values at the sample instants t_k = k h,
k = 0..K (T = K h), with the error q̃ = q_d − q (Pérez Méndez 2022, sec. 4.1 convention):

* L2 index, Pérez Méndez 2022, eq. (4.2): L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃(σ)‖² dσ), the integral by the
  trapezoidal rule over the samples. (Pérez Méndez 2022 numbers two different equations
  (4.2): the gain condition on Kp in sec. 4.1 and this index in sec. 4.5; this is
  the second one.)
* 2 % settling time of coordinate i: the instant after which |q̃_i| stays within
  2 % of its initial value |q̃_i(0)|, interpolated linearly between the last
  sample outside the band and the next one; NaN when the coordinate has no step
  (q̃_i(0) = 0) or is still outside the band at T.
* Overshoot of coordinate i, in percent of the step: max(0, max_t −q̃_i(t) sgn q̃_i(0))
  / |q̃_i(0)| · 100 (how far q_i goes past q_d,i).
* Steady-state error: q̃_i(T), signed.
* Peak and RMS effort of input j over [0, T): max |u_j| and √((1/T) Σ u_j,k² h)
  (exact for a zero-order-held input).
* Time in saturation of input j: Σ h over the samples whose command exceeds the
  limit, |u_cmd,j,k| > u_max,j.
* Peak and final tilt: max_t max_i |q̃_i| and max_i |q̃_i(T)| over the coordinates
  marked as unactuated (the pendulum's angles).
"""
# The prelude block must stay first (codegen replaces it), so imports are not sorted:
# ruff: noqa: I001

# --- prelude ---
from ctrlcheck.simulate._stub import njit
# --- end prelude ---
import math


SETTLING_BAND = 0.02


@njit
def indices(h, e, u, ucmd, lim, unact, nrec, out_l2, out_ts, out_os, out_sse, out_peak,
            out_rms, out_sat, out_tilt):
    """Fill the index arrays from the first ``nrec`` rows of e (q̃), u and u_cmd."""
    n = e.shape[1]
    m = u.shape[1]
    T = (nrec - 1) * h
    acc = 0.0
    for k in range(nrec - 1):
        a = 0.0
        b = 0.0
        for i in range(n):
            a += e[k, i] * e[k, i]
            b += e[k + 1, i] * e[k + 1, i]
        acc += 0.5 * h * (a + b)
    out_l2[0] = math.sqrt(acc / T) if T > 0.0 else math.nan
    peak_tilt = 0.0
    final_tilt = 0.0
    for i in range(n):
        d0 = e[0, i]
        band = SETTLING_BAND * abs(d0)
        out_sse[i] = e[nrec - 1, i]
        if unact[i]:
            for k in range(nrec):
                if abs(e[k, i]) > peak_tilt:
                    peak_tilt = abs(e[k, i])
            if abs(e[nrec - 1, i]) > final_tilt:
                final_tilt = abs(e[nrec - 1, i])
        if d0 == 0.0:
            out_ts[i] = math.nan
            out_os[i] = math.nan
            continue
        last = -1
        for k in range(nrec - 1, -1, -1):
            if abs(e[k, i]) > band:
                last = k
                break
        if last == -1:
            out_ts[i] = 0.0
        elif last == nrec - 1:
            out_ts[i] = math.nan
        else:
            a = abs(e[last, i])
            b = abs(e[last + 1, i])
            frac = (a - band) / (a - b) if a != b else 1.0
            out_ts[i] = (last + frac) * h
        sgn = 1.0 if d0 > 0.0 else -1.0
        worst = 0.0
        for k in range(nrec):
            v = -e[k, i] * sgn
            if v > worst:
                worst = v
        out_os[i] = 100.0 * worst / abs(d0)
    out_tilt[0] = peak_tilt
    out_tilt[1] = final_tilt
    K = max(nrec - 1, 1)
    for j in range(m):
        pk = 0.0
        sq = 0.0
        sat = 0.0
        for k in range(K):
            v = abs(u[k, j])
            if v > pk:
                pk = v
            sq += u[k, j] * u[k, j] * h
            if lim[j] == lim[j] and abs(ucmd[k, j]) > lim[j]:
                sat += h
        out_peak[j] = pk
        out_rms[j] = math.sqrt(sq / (K * h))
        out_sat[j] = sat


@njit
def errors(q, qref, nrec, e):
    """q̃ = q_d − q on the first nrec rows."""
    for k in range(nrec):
        for i in range(q.shape[1]):
            e[k, i] = qref[k, i] - q[k, i]
