"""Simulation stage: nonlinear plant + sampled controller -> `Trajectory` (+ indices).

``simulate(plant, spec, "pid")`` integrates the derived model (not its
linearization) with the controller as the hardware runs it: sampled with a
zero-order hold, saturated, optionally delayed, with quantized encoders and
filtered velocity, and with stick-slip joint friction. The plant's equations
are generated as code and compiled with numba together with the integrator
and the control law (`codegen`), so a 10 s run at 1 kHz takes milliseconds
and `simulate_batch` runs a thousand parameter samples in a second or two.
"""

from ctrlcheck.simulate.batch import BatchResult, GainBatchResult, simulate_batch, simulate_gains
from ctrlcheck.simulate.core import Setup, prepare, simulate
from ctrlcheck.simulate.metrics import Metrics, compute_metrics
from ctrlcheck.simulate.trajectory import Measurement, Status, Trajectory

__all__ = ["BatchResult", "GainBatchResult", "Measurement", "Metrics", "Setup", "Status",
           "Trajectory", "compute_metrics", "prepare", "simulate", "simulate_batch",
           "simulate_gains"]
