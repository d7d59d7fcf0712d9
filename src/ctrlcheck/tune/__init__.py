"""Performance tuning: gains chosen on the nonlinear sampled simulation, conditions as constraints.

A layer between `ctrlcheck.report` and `ctrlcheck.simulate`: it needs the simulator
(to measure the objective) and the verifier (for the constraints), and a report may
show its results (the Pareto plot), so it sits above both and below the report.
"""

from ctrlcheck.tune.objective import INDICES, Objective, parse_objective
from ctrlcheck.tune.pid import PerformanceDesign, tune_performance

__all__ = ["INDICES", "Objective", "PerformanceDesign", "parse_objective", "tune_performance"]
