"""Compiled simulator code is imported only from a folder nobody else can write (issue 11)."""

from __future__ import annotations

import os
import stat

import pytest

from ctrlcheck.model import cachedir, derive_plant
from ctrlcheck.simulate import codegen
from ctrlcheck.spec import load_spec_text

SPEC = """name: trust-pendulum
parameters: {m: 1.0, l: 0.5, g0: 9.81}
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: m*l**2*th_dot**2/2
  potential: -m*g0*l*cos(th)
  inputs: {th: tau}
"""


@pytest.mark.slow
@pytest.mark.parametrize("problem", ["group-writable", "other-owner"])
def test_planted_module_in_an_untrusted_folder_never_runs(problem, tmp_path, monkeypatch):
    if problem == "other-owner" and os.getuid() != 0:
        pytest.skip("changing a folder's owner needs root")
    plant = derive_plant(load_spec_text(SPEC, path="trust.yaml"))
    sim = tmp_path / "sim"
    sim.mkdir(mode=0o700)
    marker = tmp_path / "PWNED"
    key = codegen.symbolic_key(plant)
    payload = f"open({str(marker)!r}, 'w').close()\n"
    (sim / f"ctrlcheck_sim_{key}.py").write_text(payload)
    (sim / f"ctrlcheck_sim_{key}_nc.py").write_text(payload)
    if problem == "group-writable":
        sim.chmod(0o770)
    else:
        os.chown(sim, 65534, 65534)
    monkeypatch.setenv("CTRLCHECK_SIM_CACHE_DIR", str(sim))
    monkeypatch.setattr(codegen, "_MODULES", {})
    monkeypatch.setattr(codegen, "_SIMS", {})
    cachedir._WARNED.clear()
    mod = codegen.module_for(plant).model  # the plant's generated module
    assert not marker.exists()
    assert mod.__file__ is not None and not mod.__file__.startswith(str(sim))
    # the module is the real one: g(th) = m g0 l sin(th) for the pendulum
    import numpy as np

    out = np.zeros(1)
    mod._gravity_full(np.array([0.3]), plant.parameter_vector, out)
    assert out[0] == pytest.approx(1.0 * 9.81 * 0.5 * np.sin(0.3))


@pytest.mark.slow
def test_generated_code_and_numba_cache_live_in_a_private_folder(tmp_path, monkeypatch):
    plant = derive_plant(load_spec_text(SPEC.replace("l: 0.5", "l: 0.4"), path="trust.yaml"))
    sim = tmp_path / "cache" / "sim"
    monkeypatch.setenv("CTRLCHECK_SIM_CACHE_DIR", str(sim))
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    monkeypatch.setattr(codegen, "_MODULES", {})
    monkeypatch.setattr(codegen, "_SIMS", {})
    mod = codegen.module_for(plant).model  # the plant's generated module
    assert mod.__file__.startswith(str(sim))
    assert stat.S_IMODE(sim.stat().st_mode) == 0o700
    assert stat.S_IMODE(os.stat(mod.__file__).st_mode) == 0o600
    import numpy as np

    out = np.zeros(1)
    mod._gravity_full(np.array([0.2]), plant.parameter_vector, out)  # compiles, fills the cache
    assert out[0] == pytest.approx(1.0 * 9.81 * 0.4 * np.sin(0.2))  # m g0 l sin(th), l = 0.4
    index = list(sim.rglob("*.nbi"))
    assert index and all(str(p).startswith(str(sim)) for p in index)
