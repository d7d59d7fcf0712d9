"""Code generation: a plant's symbolic model -> one numba-compiled simulation module.

The derived M(ρ) (plus the reflected motor inertia r²Jm), C(ρ, ρ̇) ρ̇ + g(ρ), the
input map E, friction and limits, and for constrained plants γ(ρ), ∂γ/∂ρ and
ρ̇ᵀ ∂²γ ρ̇ are printed as straight-line Python (sympy common-subexpression
elimination, then `sympy.printing.pycode`), with the base parameters as an array
argument so that one compiled module serves every parameter value (robustness
sweeps, `Plant.with_params`). The kernel (`_kernel.py`) and the indices
(`_metrics.py`) are appended, and the module is compiled with
``numba.njit(cache=True)``.

The module file lives in ``<ctrlcheck cache>/sim/`` under a name that hashes
the symbolic model, this generator's version and the template texts, so the
sympy step and numba's compilation happen once per model and machine; later
processes import the file and numba loads the machine code from its cache.
With ``CTRLCHECK_NO_CACHE`` set, the module goes to a temporary directory and
numba's cache is off; ``CTRLCHECK_SIM_CACHE_DIR`` moves the folder.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import re
import sys
import tempfile
import threading
from functools import lru_cache
from pathlib import Path
from types import ModuleType
from typing import Any

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from ctrlcheck.model import Plant, cachedir
from ctrlcheck.model import cache as model_cache

#: Bump when the generated code changes meaning.
CODEGEN_VERSION = "1"
_PRELUDE_END = "# --- end prelude ---"
_LOCK = threading.Lock()
_MODULES: dict[str, ModuleType] = {}


class _Printer(PythonCodePrinter):
    """Python printer whose output numba compiles (math.* functions, float literals)."""

    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"({float(expr.p)!r}/{float(expr.q)!r})"


_PRINTER = _Printer({"fully_qualified_modules": True, "standard": "python3"})


def _template_body(name: str) -> str:
    text = (Path(__file__).parent / name).read_text(encoding="utf-8")
    _, sep, body = text.partition(_PRELUDE_END)
    if not sep or "ctrlcheck.simulate._stub" in body:  # pragma: no cover - template damaged
        raise RuntimeError(f"{name}: the placeholder import must sit between the prelude "
                           f"markers (before {_PRELUDE_END!r}), or it would replace the "
                           "generated code")
    return body


@lru_cache(maxsize=1)
def _templates() -> tuple[str, str]:
    return _template_body("_metrics.py"), _template_body("_kernel.py")


def _function(name: str, args: str, outputs: list[tuple[str, sp.Expr]],
              names: dict[sp.Symbol, str], *, pre: tuple[str, ...] = (),
              post: tuple[str, ...] = (), ret: str = "None", inline: bool = False) -> str:
    """``def name(args): out[...] = expr`` with common subexpressions hoisted.

    ``names`` maps model symbols to array elements (``r[0]``, ``p[3]``), read once
    into locals, or to a constant such as ``math.nan``.
    """
    lines = ["@njit_inline" if inline else "@njit", f"def {name}({args}):", *pre]
    exprs = [sp.sympify(e) for _, e in outputs]
    used: set[sp.Symbol] = set()
    for e in exprs:
        used |= e.free_symbols  # type: ignore[arg-type]
    subs: dict[sp.Symbol, sp.Symbol] = {}
    for s in sorted(used, key=lambda s: names.get(s, str(s))):
        if s not in names:
            raise ValueError(f"{name}: unexpected symbol {s} in the model")
        src = names[s]
        if "[" in src:
            var = re.sub(r"\W+", "_", src).strip("_")
            lines.append(f"    {var} = {src}")
            subs[s] = sp.Symbol(var)
        else:
            subs[s] = sp.Symbol(src)
    exprs = [e.xreplace(subs) for e in exprs]
    if exprs:
        repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("c_"),
                               optimizations="basic")
        for s, e in repl:
            lines.append(f"    {s} = {_PRINTER.doprint(e)}")
        for (target, _), e in zip(outputs, reduced, strict=True):
            lines.append(f"    {target} = {_PRINTER.doprint(e)}")
    lines.extend(post)
    lines.append(f"    return {ret}")
    return "\n".join(lines) + "\n\n\n"


def scratch_rows(n: int) -> dict[str, int]:
    """Row layout of the kernel's scratch array S (width n): stage accelerations and
    velocities, stage state, friction, held flags, M and its factor (see `_kernel`)."""
    rows = {"R_ACC": 0, "R_VEL": 4, "R_SQ": 8, "R_SV": 9, "R_DIR": 10, "R_HELD": 11,
            "R_VISC": 12, "R_COUL": 13, "R_FS": 14, "R_FU": 15, "R_F": 16, "R_QN": 17,
            "R_VN": 18, "R_QDD": 19, "R_CAP": 20, "R_Q": 21, "R_QD": 22, "R_M": 23}
    rows["R_L"] = rows["R_M"] + n
    rows["S_ROWS"] = rows["R_L"] + n
    return rows


def _ldl_lines(n: int) -> tuple[str, ...]:
    """Straight-line LDLᵀ solve of the held-masked inertia matrix (see `_kernel.accel`).

    Also stores M and the force minus the sliding friction
    (Mo, fo), which `_kernel.stick_update` needs for the force on the held joints.

    With g_i = 1 − held_i: a_ij = m_ij g_i g_j (i ≠ j), a_ii = m_ii g_i + held_i and
    r_i = f_i g_i, so a held coordinate gets q̈_i = 0 and drops out of the others' rows;
    the masked matrix is symmetric positive definite like M, so no pivoting is needed.
    """
    r = scratch_rows(n)
    L: list[str] = []
    for i in range(n):
        L.append(f"    g_{i} = 1.0 - S[{r['R_HELD']}, {i}]")
        L.append(f"    fo_{i} = (S[{r['R_FU']}, {i}] - b_{i} - S[{r['R_VISC']}, {i}] * "
                 f"S[{r['R_SV']}, {i}] - S[{r['R_COUL']}, {i}] * S[{r['R_DIR']}, {i}])")
        L.append(f"    S[{r['R_F']}, {i}] = fo_{i}")
        L.append(f"    f_{i} = fo_{i} * g_{i}")
        for j in range(n):
            a, b = min(i, j), max(i, j)
            L.append(f"    S[{r['R_M'] + i}, {j}] = m_{a}_{b}")
    for i in range(n):
        for j in range(i + 1):
            if i == j:
                L.append(f"    a_{i}_{i} = m_{i}_{i} * g_{i} + S[{r['R_HELD']}, {i}]")
            else:
                L.append(f"    a_{i}_{j} = m_{j}_{i} * g_{i} * g_{j}")
    for j in range(n):
        terms = "".join(f" - l_{j}_{k} * l_{j}_{k} * d_{k}" for k in range(j))
        L.append(f"    d_{j} = a_{j}_{j}{terms}")
        L.append(f"    if not d_{j} > 0.0:")
        L.append("        return math.nan")
        L.append(f"    e_{j} = 1.0 / d_{j}")
        for i in range(j + 1, n):
            terms = "".join(f" - l_{i}_{k} * l_{j}_{k} * d_{k}" for k in range(j))
            L.append(f"    l_{i}_{j} = (a_{i}_{j}{terms}) * e_{j}")
    for i in range(n):
        terms = "".join(f" - l_{i}_{k} * y_{k}" for k in range(i))
        L.append(f"    y_{i} = f_{i}{terms}")
    for i in range(n - 1, -1, -1):
        terms = "".join(f" - l_{k}_{i} * x_{k}" for k in range(i + 1, n))
        L.append(f"    x_{i} = y_{i} * e_{i}{terms}")
    for i in range(n):
        L.append(f"    S[s, {i}] = x_{i}")
    return tuple(L)


def symbolic_key(plant: Plant) -> str:
    """Hash of everything the generated code depends on."""
    sym = plant.symbolic
    h = hashlib.sha256()
    parts: list[Any] = [
        CODEGEN_VERSION, sym.kind, sym.coordinates, sym.independent, sym.q, sym.qd, sym.params,
        sym.M, sym.C, sym.g, sym.constraints,
        [(a.name, a.coordinate, a.gain, a.inertia, a.limit) for a in sym.actuators],
        sym.viscous, sym.coulomb, sym.static, sorted(sym.outputs.items()), sp.__version__,
        *_templates(),
    ]
    for part in parts:
        h.update(sp.srepr(part).encode() if isinstance(part, sp.Basic) else
                 repr(part).encode())
        h.update(b"\0")
    return h.hexdigest()[:24]


def generate_source(plant: Plant, *, cache: bool = True) -> str:
    """Python source of the simulation module of ``plant``."""
    sym = plant.symbolic
    rho, rhod = list(sym.q), list(sym.qd)
    N, n, m = len(rho), plant.n, plant.m
    names: dict[sp.Symbol, str] = {}
    for i, s in enumerate(rho):
        names[s] = f"r[{i}]"
    for i, s in enumerate(rhod):
        names[s] = f"rd[{i}]"
    for i, s in enumerate(sym.params):
        names[s] = f"p[{i}]"
    idx = {c: i for i, c in enumerate(sym.coordinates)}
    ind = [idx[c] for c in sym.independent]
    dep = [i for i in range(N) if i not in ind]
    nan = sp.Symbol("math.nan")
    names[nan] = "math.nan"

    M = sp.Matrix(sym.M)
    for a in sym.actuators:
        k = idx[a.coordinate]
        M[k, k] = M[k, k] + a.inertia
    mass = [(f"out[{i}, {j}]", M[i, j]) for i in range(N) for j in range(i, N)]
    mirror = tuple(f"    out[{j}, {i}] = out[{i}, {j}]" for i in range(N)
                   for j in range(i + 1, N))
    bias_vec = sym.C * sp.Matrix(rhod) + sym.g
    bias = [(f"out[{i}]", bias_vec[i]) for i in range(N)]
    grav = [(f"out[{i}]", sym.g[i]) for i in range(N)]
    E = [(f"out[{idx[a.coordinate]}, {j}]", a.gain) for j, a in enumerate(sym.actuators)]
    zero_E = (f"    for a_ in range({N}):", f"        for j_ in range({max(m, 1)}):",
              "            out[a_, j_] = 0.0")
    fr = ([(f"visc[{i}]", sym.viscous[i]) for i in range(N)]
          + [(f"coul[{i}]", sym.coulomb[i]) for i in range(N)]
          + [(f"stat[{i}]", sym.static[i] if sym.static[i] is not None else nan)
             for i in range(N)])
    lim = [(f"out[{j}]", a.limit if a.limit is not None else nan)
           for j, a in enumerate(sym.actuators)]
    gam = sp.Matrix(sym.constraints) if sym.constraints else sp.zeros(0, 1)
    D = gam.jacobian(sp.Matrix(rho)) if sym.constraints else sp.zeros(0, N)
    qd_vec = sp.Matrix(rhod)
    quad_vec = ((D * qd_vec).jacobian(sp.Matrix(rho)) * qd_vec) if sym.constraints \
        else sp.zeros(0, 1)
    outs = list(sym.outputs.values())
    H = sp.Matrix(outs).jacobian(sp.Matrix(rho)) if outs else sp.zeros(0, N)

    head = [
        f'"""Generated by ctrlcheck.simulate.codegen {CODEGEN_VERSION} for {plant.name!r}: '
        'do not edit."""',
        "import math",
        "",
        "import numba as _numba",
        "import numpy as np",
        "",
        f"CACHE = {bool(cache)}",
        "",
        "",
        "def njit(fn):",
        "    return _numba.njit(cache=CACHE, nogil=True, error_model='numpy')(fn)",
        "",
        "",
        "def njit_inline(fn):",
        "    return _numba.njit(cache=CACHE, nogil=True, error_model='numpy', inline='always')(fn)",
        "",
        "",
        f"N_Q = {n}",
        f"N_U = {m}",
        f"N_ALL = {N}",
        f"N_DEP = {len(dep)}",
        f"N_Z = {len(outs)}",
        f"IND = np.array({ind!r}, dtype=np.int64)",
        f"DEP = np.array({dep!r}, dtype=np.int64)",
        *(f"{k} = {v}" for k, v in scratch_rows(n).items()),
        f"COORDINATES = {tuple(sym.coordinates)!r}",
        f"PARAMETERS = {tuple(str(s) for s in sym.params)!r}",
        "",
        "",
    ]
    src = "\n".join(head)
    src += _function("mass_full", "r, p, out", mass, names, post=mirror)
    src += _function("bias_full", "r, rd, p, out", bias, names)
    if dep:
        src += ("@njit_inline\ndef stage_accel(S, s, u, p, fr, W, WP):\n"
                "    return accel(S, s, u, p, fr, W, WP)\n\n\n")
    else:
        # the stage position and velocity are rows R_SQ and R_SV of S; q̈ goes to row s
        rows = scratch_rows(N)
        stage = dict(names)
        for i, sy in enumerate(rho):
            stage[sy] = f"S[{rows['R_SQ']}, {i}]"
        for i, sy in enumerate(rhod):
            stage[sy] = f"S[{rows['R_SV']}, {i}]"
        local = [(f"m_{i}_{j}", M[i, j]) for i in range(N) for j in range(i, N)]
        local += [(f"b_{i}", bias_vec[i]) for i in range(N)]
        # a leaf (no calls): the unused arguments cost nothing
        src += _function("stage_accel", "S, s, u, p, fr, W, WP", local, stage,
                         post=_ldl_lines(N), ret="0.0")
    src += _function("gravity_full", "r, p, out", grav, names)
    src += _function("inputmap_full", "p, out", E, names, pre=zero_E)
    src += _function("friction_all", "p, visc, coul, stat", fr, names)
    src += _function("limits_all", "p, out", lim, names)
    src += _function("gamma", "r, p, out", [(f"out[{j}]", gam[j]) for j in range(gam.rows)],
                     names)
    src += _function("jac", "r, p, out", [(f"out[{j}, {a}]", D[j, a]) for j in range(D.rows)
                                          for a in range(N)], names)
    src += _function("quad", "r, rd, p, out", [(f"out[{j}]", quad_vec[j])
                                                for j in range(quad_vec.rows)], names)
    src += _function("outputs_full", "r, p, out", [(f"out[{k}]", e) for k, e in enumerate(outs)],
                     names)
    src += _function("outputs_jac_full", "r, p, out", [(f"out[{k}, {a}]", H[k, a])
                                                        for k in range(H.rows)
                                                        for a in range(N)], names)
    metrics, kernel = _templates()
    return src + "# ---- indices (_metrics.py)" + metrics + "\n\n# ---- kernel (_kernel.py)" \
        + kernel


def metrics_source(*, cache: bool = True) -> str:
    """Source of a module with only the indices (for trajectories computed elsewhere)."""
    metrics, _ = _templates()
    head = ['"""Generated by ctrlcheck.simulate.codegen: performance indices only."""',
            "import math", "", "import numba as _numba", "", f"CACHE = {bool(cache)}", "", "",
            "def njit(fn):",
            "    return _numba.njit(cache=CACHE, nogil=True, error_model='numpy')(fn)", "", ""]
    return "\n".join(head) + metrics


def sim_dir() -> Path:
    """Folder of the generated modules: ``$CTRLCHECK_SIM_CACHE_DIR``, else ``sim/`` in the
    ctrlcheck cache. The modules are named by content hashes, so a folder shared between
    runs (the test suite uses one) never serves stale code."""
    env = os.environ.get("CTRLCHECK_SIM_CACHE_DIR")
    if env:
        return Path(env)
    return model_cache.cache_dir() / "sim"


def _load(name: str, source_fn: Any) -> ModuleType:
    with _LOCK:
        if name in _MODULES:
            return _MODULES[name]
        # code is imported only from a folder nobody else can write (docs/cache.md)
        trusted = cachedir.code_dir(sim_dir()) if model_cache.enabled() else None
        use_cache = trusted is not None
        folder = trusted or Path(tempfile.mkdtemp(prefix="ctrlcheck-sim-"))
        path = folder / f"{name}.py"
        if not path.exists():
            cachedir.atomic_write(path, source_fn(cache=use_cache), mode=0o600)
        spec = importlib.util.spec_from_file_location(name, path)
        assert spec is not None and spec.loader is not None
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod  # numba's cache resolves functions through sys.modules
        spec.loader.exec_module(mod)
        _MODULES[name] = mod
        return mod


def module_for(plant: Plant) -> ModuleType:
    """The compiled simulation module of ``plant`` (generated and cached on first use)."""
    key = symbolic_key(plant)
    suffix = "" if model_cache.enabled() else "_nc"
    return _load(f"ctrlcheck_sim_{key}{suffix}",
                 lambda cache: generate_source(plant, cache=cache))


def metrics_module() -> ModuleType:
    """The compiled indices (no plant)."""
    h = hashlib.sha256((CODEGEN_VERSION + _templates()[0]).encode()).hexdigest()[:16]
    suffix = "" if model_cache.enabled() else "_nc"
    return _load(f"ctrlcheck_metrics_{h}{suffix}", metrics_source)
