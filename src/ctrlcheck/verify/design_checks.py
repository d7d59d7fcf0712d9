"""``design.<controller>.gain_current``: a state-feedback K still equals what its ``design:`` gives.

A gain written by ``ctrlcheck tune --write`` and then edited by hand, or a
``design:`` whose weights were changed without re-running ``tune``, leaves a spec
that says one thing and does another. The check re-runs the design (LQR, discrete
LQR, pole placement; Bryson's rule; poles from damping and bandwidth) on the
linearization and compares the gains over the same state basis.
"""

from __future__ import annotations

import numpy as np

from ctrlcheck.errors import PkgError
from ctrlcheck.spec import Spec
from ctrlcheck.spec.schema import StateFeedback
from ctrlcheck.verify.registry import CheckContext, register
from ctrlcheck.verify.result import CheckResult

#: the written K has 6 significant digits (``tune --write``): relative rounding <= 5e-6
GAIN_RTOL = 1e-4
_EQ = ("max |K − K_design| / max |K_design| <= 1e-4: the gain is the one its `design:` "
       "produces (6 significant digits written)")


def _applies(spec: object) -> bool:
    assert isinstance(spec, Spec)
    return any(isinstance(c, StateFeedback) and c.K is not None and c.design is not None
               for c in spec.model.controllers.values())


@register("design", applies=_applies, order=35)
def design_family(ctx: CheckContext) -> list[CheckResult]:
    """Each state-feedback K that has a ``design:`` equals what that design produces.

    Parameters
    ----------
    ctx
        The run's context (its spec).

    Returns
    -------
    list of CheckResult
        ``design.<controller>.gain_current`` per state-feedback controller with a
        ``design:``: max |K − K_design| / max |K_design| <= 1e-4.
    """
    from ctrlcheck.linearize import controller_gain
    from ctrlcheck.synthesize.spec_design import design_from_spec

    spec = ctx.spec
    out: list[CheckResult] = []
    model = ctx.model
    lim_all = dict(zip(model.inputs, np.asarray(getattr(model, "input_limits",
                                                           np.full(len(model.inputs), np.nan)),
                                                   float), strict=True))
    for name, c in spec.model.controllers.items():
        if not isinstance(c, StateFeedback) or c.K is None or c.design is None:
            continue
        cid = f"design.{name}.gain_current"
        ss = ctx.linearization(c.point or "home", "q")
        try:
            K, h = controller_gain(spec, ss, name)
            lim = np.array([lim_all.get(u, np.nan) for u in ss.inputs], float)
            d = design_from_spec(spec, name, ss, sample_time=h, input_limits=lim)
            Kd = ss.gain_in_states(d.K, d.states) if tuple(d.states) != ss.states else d.K
        except PkgError as exc:
            out.append(CheckResult.inconclusive(cid, reason=f"the design could not be re-run: "
                                                f"{exc}", equation=_EQ))
            continue
        scale = max(float(np.abs(Kd).max()), 1e-300)
        diff = np.abs(np.asarray(K, float) - Kd)
        i, j = np.unravel_index(int(np.argmax(diff)), diff.shape)
        out.append(CheckResult.from_bound(
            cid, measured=float(diff.max() / scale), bound=GAIN_RTOL, sense="<=", equation=_EQ,
            details={"max_abs_difference": float(diff.max()), "at_input": ss.inputs[i],
                     "at_state": ss.states[j], "K_spec": float(K[i, j]),
                     "K_design": float(Kd[i, j]), "method": d.method}))
    return out
