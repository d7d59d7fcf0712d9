"""``ctrlcheck tune --method pid --objective ...`` on the Pelican arm, checked independently.

The tuned gains are simulated again here, without ctrlcheck's model or simulator:
the Pelican's M(q), C(q, q̇), g(q) in closed form (Kelly, Santibáñez & Loría 2005,
eqs. (5.3)-(5.5), numbers of Table 5.1), the sampled PID law of Pérez Méndez 2022,
eq. (3.43) with gravity compensation, zero-order hold at h = 2.5 ms, saturation at the
effort limits, viscous friction plus Coulomb friction regularized as f_c tanh(q̇/ε)
(a smooth stand-in for the spec's stick-slip model), each sample interval integrated
by scipy's solve_ivp. The transient (settling time, overshoot, peak command) must be the
one the tuner reports; the final error near zero velocity depends on how friction is
modelled there (stick-slip holds, tanh creeps), so integral action is checked on the
viscous-only loop, where a stable PID must drive q̃ to 0. Then ``--write`` followed by
``verify`` must pass.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from typer.testing import CliRunner

from ctrlcheck.cli.app import app
from ctrlcheck.spec import load_spec

ROOT = Path(__file__).parents[2]
ARM = ROOT / "specs" / "planar-2dof-arm.yaml"

# Kelly, Santibáñez & Loría (2005), Table 5.1
L1, LC1, LC2, M1, M2, I1, I2, G0 = 0.26, 0.0983, 0.0229, 6.5225, 2.0458, 0.1213, 0.0116, 9.81
B = np.array([2.288, 0.175])
FC = np.array([7.17, 1.734])
LIMIT = np.array([150.0, 15.0])
H, T = 0.0025, 10.0
Q0, QD = np.zeros(2), np.radians([45.0, 90.0])


def pelican_M(q: np.ndarray) -> np.ndarray:
    c2 = math.cos(q[1])
    m11 = M1 * LC1**2 + M2 * (L1**2 + LC2**2 + 2 * L1 * LC2 * c2) + I1 + I2
    m12 = M2 * (LC2**2 + L1 * LC2 * c2) + I2
    return np.array([[m11, m12], [m12, M2 * LC2**2 + I2]])


def pelican_C(q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    s = -M2 * L1 * LC2 * math.sin(q[1])
    return np.array([[s * qd[1], s * (qd[0] + qd[1])], [-s * qd[0], 0.0]])


def pelican_g(q: np.ndarray) -> np.ndarray:
    s12 = math.sin(q[0] + q[1])
    return G0 * np.array([(M1 * LC1 + M2 * L1) * math.sin(q[0]) + M2 * LC2 * s12, M2 * LC2 * s12])


def simulate_pid(kp: np.ndarray, kv: np.ndarray, ki: np.ndarray, *, eps: float = 1e-3,
                 coulomb: bool = True) -> dict[str, np.ndarray]:
    """Sampled PID + g(q), ZOH, saturation; friction B q̇ + f_c tanh(q̇/ε); solve_ivp."""
    n = round(T / H)
    q, qd, z = Q0.copy(), np.zeros(2), np.zeros(2)
    qs, cmds = [q.copy()], []

    def rhs(_t: float, x: np.ndarray, tau: np.ndarray) -> np.ndarray:
        p, v = x[:2], x[2:]
        f = B * v + (FC * np.tanh(v / eps) if coulomb else 0.0)
        acc = np.linalg.solve(pelican_M(p), tau - pelican_C(p, v) @ v - pelican_g(p) - f)
        return np.concatenate([v, acc])

    for _ in range(n):
        e = QD - q
        cmd = kp * e + ki * z - kv * qd + pelican_g(q)
        cmds.append(cmd)
        tau = np.clip(cmd, -LIMIT, LIMIT)
        z = z + H * e
        sol = solve_ivp(rhs, (0.0, H), np.concatenate([q, qd]), args=(tau,), method="LSODA",
                        rtol=1e-8, atol=1e-10)
        q, qd = sol.y[:2, -1], sol.y[2:, -1]
        qs.append(q.copy())
    return {"t": np.arange(n + 1) * H, "q": np.array(qs), "cmd": np.array(cmds)}


def settling_time(t: np.ndarray, q: np.ndarray, i: int) -> float:
    """Last instant |q̃_i| leaves the 2 % band of the step (sample resolution)."""
    e = np.abs(QD[i] - q[:, i])
    out = np.nonzero(e > 0.02 * abs(QD[i] - Q0[i]))[0]
    return 0.0 if out.size == 0 else float(t[min(out[-1] + 1, len(t) - 1)])


@pytest.mark.slow
def test_tuned_pid_meets_the_response_and_verify_passes(tmp_path: Path) -> None:
    spec = tmp_path / ARM.name
    shutil.copy(ARM, spec)
    # --constraints local leaves the certified PID conditions out, and verify of the written
    # spec fails some of them: tune = verify refuses to write such gains unless --force
    r = CliRunner().invoke(app, ["tune", str(spec), "--method", "pid", "--objective",
                                 "settling+0.2*overshoot+1000*sse", "--constraints", "local",
                                 "--json", "--write", "--force"])
    assert r.exit_code == 0, (r.stdout, r.stderr, r.exception)
    data = json.loads(r.stdout)
    assert data["verify"]["failing"] and all(c.startswith("pid.pid.")
                                             for c in data["verify"]["failing"])
    tuned = data["tuned"]
    c = load_spec(spec).model.controllers["pid"]
    assert c.design is not None and c.design.method == "performance"
    assert c.design.objective == "settling+0.2*overshoot+1000*sse"
    assert (c.design.constraints, c.design.seed) == ("local", 0)
    kp, kv, ki = (np.array(getattr(c, k), float) for k in ("Kp", "Kv", "Ki"))
    np.testing.assert_allclose(kp, tuned["gains"]["Kp"])
    assert np.all(kp > 0) and np.all(kv > 0) and np.all(ki > 0)

    sim = simulate_pid(kp, kv, ki)
    t, q = sim["t"], sim["q"]
    # the command never exceeds the limits in the independent simulation either
    assert np.all(np.abs(sim["cmd"]).max(axis=0) <= LIMIT * (1 + 1e-3))
    for i in range(2):
        # the tuner reports the worst of the nominal friction and 75 % of it; this is the
        # nominal one with smooth friction: the same transient (a slowly settling loop
        # ends by creeping, where the friction models differ: 5 % + 0.05 s)
        ts = settling_time(t, q, i)
        assert ts <= 1.05 * tuned["per_coordinate"]["settling"][i] + 0.05, (i, ts)
        step = QD[i] - Q0[i]
        overshoot = max(0.0, float(np.max((q[:, i] - QD[i]) * np.sign(step)))) / abs(step) * 100
        assert overshoot <= tuned["per_coordinate"]["overshoot"][i] + 2.0
    # integral action: without Coulomb friction the error vanishes
    v = simulate_pid(kp, kv, ki, coulomb=False)
    assert np.all(np.abs(QD - v["q"][-1]) <= math.radians(0.05))

    # --constraints local does not ask for the certified conditions, and the spec's
    # `verify:` documents that its own PID does not settle (an expected failure the tuned
    # one now passes): verify what the tuning guaranteed
    v = CliRunner().invoke(app, ["verify", str(spec), "--only", "pid.pid.local_linearization",
                                 "--only", "pid.pid.gains_positive_definite", "--only",
                                 "simulate.pid.peak_command.*"])
    assert v.exit_code == 0, (v.stdout, v.stderr)
    assert "FAIL" not in v.stdout


@pytest.mark.slow
def test_robust_certified_write_then_verify_passes(tmp_path: Path) -> None:
    """Pendulum with parameter ranges: worst case over the 16 vertices, certified conditions."""
    spec = tmp_path / "pendulum-1dof.yaml"
    shutil.copy(ROOT / "specs" / "pendulum-1dof.yaml", spec)
    before = spec.read_text()
    r = CliRunner().invoke(app, ["tune", str(spec), "--method", "pid", "--robust",
                                 "--objective", "settling+0.1*effort", "--maxiter", "3",
                                 "--popsize", "4", "--json", "--write"])
    assert r.exit_code == 0, (r.stdout, r.stderr, r.exception)
    data = json.loads(r.stdout)
    assert len(data["vertices"]) == 16
    assert data["tuned"]["feasible"]
    after = spec.read_text()
    changed = [(a, b) for a, b in zip(before.splitlines(), after.splitlines(), strict=True)
               if a != b]
    assert len(changed) == 1 and changed[0][0].lstrip().startswith("pid:")  # one entry
    c = load_spec(spec).model.controllers["pid"]
    assert c.design is not None and c.design.robust and c.design.constraints == "certified"
    v = CliRunner().invoke(app, ["verify", str(spec)])
    assert v.exit_code == 0, (v.stdout, v.stderr)


@pytest.mark.slow
def test_certified_write_narrows_the_documented_failures_and_verify_passes(
        tmp_path: Path) -> None:
    """The issue's workflow: ``tune --method pid --write`` then ``verify`` exits 0.

    The spec documents its old PID's failures with ``simulate.*.settling_time.*`` and
    ``simulate.*.steady_state_error.*`` (``expect: fail``, all controllers); the tuned
    PID settles, so the write replaces them by entries for the PD and hyperbolic PID,
    which still fail them.
    """
    spec = tmp_path / ARM.name
    shutil.copy(ARM, spec)
    dry = CliRunner().invoke(app, ["tune", str(spec), "--method", "pid", "--dry-run", "--json"])
    assert dry.exit_code == 0, (dry.stdout, dry.stderr, dry.exception)
    assert spec.read_text() == ARM.read_text()  # --dry-run writes nothing
    r = CliRunner().invoke(app, ["tune", str(spec), "--method", "pid", "--write", "--json"])
    assert r.exit_code == 0, (r.stdout, r.stderr, r.exception)
    data, plan = json.loads(r.stdout), json.loads(dry.stdout)
    assert data["tuned"]["feasible"]
    assert plan["expectations"] == data["expectations"]
    assert '+  "simulate.pd.settling_time.*":' in plan["diff"]
    keys = list(load_spec(spec).model.verify)
    assert "simulate.*.settling_time.*" not in keys
    assert {"simulate.pd.settling_time.*", "simulate.pid_tanh.settling_time.*",
            "simulate.pd.steady_state_error.*", "simulate.pid_tanh.steady_state_error.*"} <= \
        set(keys)
    # the transient the tuner reports, in the independent simulation
    c = load_spec(spec).model.controllers["pid"]
    kp, kv, ki = (np.array(getattr(c, k), float) for k in ("Kp", "Kv", "Ki"))
    sim = simulate_pid(kp, kv, ki)
    assert np.all(np.abs(sim["cmd"]).max(axis=0) <= LIMIT * (1 + 1e-3))
    for i in range(2):
        ts = settling_time(sim["t"], sim["q"], i)
        assert ts <= 1.05 * data["tuned"]["per_coordinate"]["settling"][i] + 0.05, (i, ts)
    v = CliRunner().invoke(app, ["verify", str(spec)])
    assert v.exit_code == 0, (v.stdout, v.stderr)
