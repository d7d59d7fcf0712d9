"""tune = verify: the checks ``verify`` will run on the spec ``tune --write`` is about to write.

`verify_candidate` loads the new spec text (nothing is written), runs the pipeline on it
restricted to the tuned controller's default check families (``closed_loop``,
``lyapunov``, ``pid``, ``simulate``: the peak command against the effort limits
included) and returns the outcomes with the spec's ``verify:`` expectations applied,
exactly as ``verify`` will judge them. ``tune --write`` refuses gains with a failing
check (exit 1, nothing written) unless ``--force``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from rich.table import Table

from ctrlcheck.cli import console
from ctrlcheck.linearize import StateSpace
from ctrlcheck.model import derive_plant
from ctrlcheck.spec import Spec
from ctrlcheck.spec.load import load_spec_text
from ctrlcheck.spec.schema import StateFeedback
from ctrlcheck.synthesize.state_feedback import StateFeedbackDesign
from ctrlcheck.verify.outcome import Outcome, Status
from ctrlcheck.verify.result import CheckResult

#: the default families whose check ids read ``<family>.<controller>.<check>``
FAMILIES = ("closed_loop", "lyapunov", "pid", "simulate")


def verify_candidate(spec: Spec, name: str, text: str) -> list[Outcome]:
    """Run ``verify``'s default checks of controller ``name`` on the spec text ``text``.

    Parameters
    ----------
    spec
        The spec as it is on disk (its path resolves relative files).
    name
        The tuned controller.
    text
        The spec text ``--write`` would write.

    Returns
    -------
    list of Outcome
        The controller's outcomes, as ``verify`` of the written spec reports them.
    """
    from ctrlcheck.pipeline import RunOptions, run

    candidate = load_spec_text(text, path=spec.path)
    rec = run(spec.path, RunOptions(only=tuple(f"{f}.{name}.*" for f in FAMILIES),
                                    command="tune (verify of the gains to write)"),
              spec=candidate)
    return list(rec.outcomes)


def failing(outcomes: Sequence[Outcome]) -> list[Outcome]:
    """Return the checks the gains fail (``verify`` exit 1), those ``--write`` refuses."""
    return [o for o in outcomes if o.status is Status.FAILED]


def now_passing(outcomes: Sequence[Outcome]) -> list[Outcome]:
    """Return the documented failures (``expect: fail``) the new gains pass (XPASS).

    ``verify`` reports them (exit 1) until the spec's entry is updated; the gains fail
    nothing, so ``--write`` is not refused for them.
    """
    return [o for o in outcomes if o.status is Status.XPASS]


def fails_text(r: CheckResult) -> str:
    """Say how a result fails, e.g. ``fails: 1.664 > 1 (limit)``.

    Parameters
    ----------
    r
        A failing result.

    Returns
    -------
    str
        The measured value, the violated relation and the check's limit.
    """
    from ctrlcheck.report.summary import number, result_text

    return result_text(r, lambda x: number(x, 4))  # the reports' wording, 4 digits


def peak_commands(outcomes: Sequence[Outcome]) -> dict[str, float]:
    """Input name → the peak command ``verify`` measures (``simulate.<c>.peak_command.<u>``)."""
    out = {}
    for o in outcomes:
        head, sep, u = o.result.check_id.rpartition(".peak_command.")
        if sep and head.startswith("simulate."):
            out[u] = float(o.result.measured)
    return out


def simulate_design(spec: Spec, name: str, d: StateFeedbackDesign, ss: StateSpace,
                     entry: Any) -> dict[str, Any] | None:
    """Simulate the spec's task on the nonlinear plant with the new gain (None without task)."""
    from ctrlcheck.simulate import simulate

    if spec.model.task is None:
        return None
    plant = derive_plant(spec)
    h = d.sample_time
    if h is None and isinstance(entry, StateFeedback) and entry.sample_time is not None:
        h = spec.value(("controllers", name, "sample_time"), entry.sample_time)
    ctrl = StateFeedback(kind="state_feedback", K=[[float(v) for v in row] for row in d.K],
                         states=list(d.states), sample_time=h,
                         point=None if ss.point == "home" else ss.point)
    tr = simulate(plant, spec, ctrl)
    return {"status": str(tr.status), "metrics": tr.metrics.to_dict(),
            "sample_time": tr.sample_time, "coordinates": list(tr.coordinates),
            "inputs": list(tr.inputs)}


def print_simulation(sim: dict[str, Any]) -> None:
    """Print the task's simulation with the new gain (peak command as verify measures it)."""
    m = sim["metrics"]
    t = Table(title=f"nonlinear simulation of the task with the new gain ({sim['status']}, "
                    f"h = {sim['sample_time']:g} s)")
    for col in ("coordinate", "settling 2 % (s)", "overshoot (%)", "q̃(T)"):
        t.add_column(col, justify="right" if col != "coordinate" else "left")
    for i, c in enumerate(sim["coordinates"]):
        def at(key: str, i: int = i) -> str:
            v = m.get(key)
            return console.fmt(v[i], 4) if isinstance(v, list | tuple) and i < len(v) \
                and v[i] is not None else "—"
        t.add_row(c, at("settling_time"), at("overshoot"), at("steady_state_error"))
    console.out.print(t)
    # the peak command u_cmd (before saturation) is what verify's peak_command measures
    pk = dict(zip(sim["inputs"], m.get("peak_effort") or [], strict=False))
    pk.update(sim.get("peak_command") or {})
    console.out.print("peak input (command before saturation): " + ", ".join(
        f"{u} {console.fmt(v, 4)}" for u, v in pk.items()))


def print_failures(bad: Sequence[Outcome], *, refused: bool,
                   passing: Sequence[Outcome] = ()) -> None:
    """Print each check verify will fail (``fails: 1.664 > 1 (limit)``) and why nothing is written.

    Parameters
    ----------
    bad
        The failing outcomes (`failing`).
    refused
        ``--write`` was asked and refused.
    passing
        Documented failures the gains now pass (`now_passing`).
    """
    for o in passing:
        console.out.print(f"verify will report {o.result.check_id} passing although the spec "
                          "documents it as `expect: fail`: update that verify: entry")
    for o in bad:
        console.out.print(f"verify will fail {o.result.check_id}: {fails_text(o.result)}")
    if refused:
        console.err.print(f"not written: {len(bad)} check(s) verify runs on the written spec "
                          "fail (see above); --force writes anyway")
