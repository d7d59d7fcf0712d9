"""The kernel's integer codes (`ctrlcheck.simulate.codes`) and the errors of the simulate stage."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pytest

from ctrlcheck.errors import PkgError, SimulationError, UsageError
from ctrlcheck.model import derive_plant
from ctrlcheck.simulate import codes, simulate
from ctrlcheck.spec import load_spec

ROOT = Path(__file__).parents[3]


def test_generated_constants_are_the_enum_values() -> None:
    # the kernel module is generated with these lines; each must equal its enum member
    namespace: dict[str, int] = {}
    for line in codes.kernel_constants().splitlines():
        if line and not line.startswith("#"):
            name, value = line.split(" = ")
            namespace[name] = int(value)  # a plain int literal: what numba freezes
    expected = {"LAW_PID_TANH": 4, "AW_BACK_CALCULATION": 2, "VEL_FILTERED": 2,
                "FRICTION_VISCOUS": 1, "STATUS_DIVERGED": 2, "ST_STOP_CONTACTS": 5,
                "N_STATS": 6}
    for name, value in expected.items():
        assert namespace[name] == value
    for prefix, enum in (("LAW_", codes.LawId), ("AW_", codes.AntiWindup),
                         ("VEL_", codes.VelocityMode), ("STATUS_", codes.KernelStatus),
                         ("ST_", codes.Stat)):
        for member in enum:
            assert namespace[prefix + member.name] == int(member)
    assert set(codes.LAW_IDS) == {"open_loop", "state_feedback", "pd", "pid", "pid_tanh"}


def test_a_bad_task_raises_a_simulation_error_not_a_usage_error() -> None:
    os.environ.setdefault("CTRLCHECK_SIM_CACHE_DIR", str(
        Path(tempfile.gettempdir()) / f"ctrlcheck-sim-test-{os.getuid()}"))
    spec = load_spec(ROOT / "specs" / "pendulum-1dof.yaml")
    plant = derive_plant(spec)
    with pytest.raises(SimulationError, match=r"^the duration must be > 0; found -1.0$") as exc:
        simulate(plant, spec, "pd", duration=-1.0)
    assert isinstance(exc.value, PkgError) and not isinstance(exc.value, UsageError)
    assert exc.value.exit_code == 2
