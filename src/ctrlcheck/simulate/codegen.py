"""Code generation: a plant -> its compiled simulation (kernel module + model functions).

Two routes, one kernel (`_kernel.py`, with the indices of `_metrics.py`):

* **Symbolic plants** (sympy models). The derived M(ρ) (plus the reflected motor inertia
  r²Jm), C(ρ, ρ̇) ρ̇ + g(ρ), the input map E, friction and limits, and for constrained
  plants γ(ρ), ∂γ/∂ρ and ρ̇ᵀ ∂²γ ρ̇ are printed as straight-line Python (sympy
  common-subexpression elimination, then `sympy.printing.pycode`), with the base parameters
  as an array argument so that one compiled module serves every parameter value
  (robustness sweeps, `Plant.with_params`). These functions, and the kernel's RK4 step with
  the plant's stage function inlined, form the plant's small *model module*, compiled as
  numba C callbacks (``cfunc``). The kernel itself is compiled once per *shape* (numbers of
  coordinates, inputs, constraints and outputs) in a *kernel module* that calls the model's
  callbacks through their addresses (an int64 array ``F``; `_CCALL`). A new model therefore
  compiles only its model module (about a second for a 2–3-joint arm) when a plant of its
  shape has been simulated before on the machine; the RK4 step costs one indirect call.
* **Rigid-body trees** (a plant whose ``chain`` is a `ChainData`): one module per number of
  joints and inputs holds the rigid-body algorithms (`_rigid.py`: CRBA, RNEA, ABA), the
  plant functions over the packed chain (`_chain_model.py`) and the kernel, with direct
  calls; the robot's numbers travel in the parameter array (`rigidbody.pack`), so every
  robot with n joints and m inputs shares the module.

Module files live in ``<ctrlcheck cache>/sim/`` under names that hash what they depend on
(the symbolic model, the shape, this generator's version and the template texts), so the
sympy step and numba's compilation happen once per machine; later processes import the
files and numba loads the machine code from its cache. With ``CTRLCHECK_NO_CACHE`` set,
modules go to a temporary directory and numba's cache is off; ``CTRLCHECK_SIM_CACHE_DIR``
moves the folder.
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

import numpy as np
import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from ctrlcheck.model import Plant, cachedir
from ctrlcheck.model import cache as model_cache
from ctrlcheck.simulate import codes
from ctrlcheck.spec.expr import as_expr

#: Bump when the generated code changes meaning.
CODEGEN_VERSION = "3"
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
    # the kernel's integer codes lead its text (so every hash of the template covers them),
    # the sampled controller and its loop over the samples (`_control.run`) follow it
    kernel = (codes.kernel_constants() + _template_body("_kernel.py")
              + "\n\n# ---- sampled controller (_control.py)" + _template_body("_control.py"))
    return _template_body("_metrics.py"), kernel


def _function(name: str, args: str, outputs: list[tuple[str, sp.Expr]],
              names: dict[sp.Symbol, str], *, pre: tuple[str, ...] = (),
              post: tuple[str, ...] = (), ret: str = "None", inline: bool = False,
              decorator: str | None = None) -> str:
    """``def name(args): out[...] = expr`` with common subexpressions hoisted.

    ``names`` maps model symbols to array elements (``r[0]``, ``p[3]``), read once
    into locals, or to a constant such as ``math.nan``.
    """
    lines = [decorator or ("@njit_inline" if inline else "@njit"), f"def {name}({args}):", *pre]
    exprs = [as_expr(e) for _, e in outputs]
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
        sorted(_MODEL_ARGS.items()),
    ]
    for part in parts:
        h.update(sp.srepr(part).encode() if isinstance(part, sp.Basic) else
                 repr(part).encode())
        h.update(b"\0")
    return h.hexdigest()[:24]


#: The model functions of a symbolic plant, in the order of the address array ``F`` the
#: kernel takes (``F[0]`` is unused).
MODEL_FUNCTIONS = ("mass_full", "bias_full", "stage_accel", "gravity_full", "inputmap_full",
                   "friction_all", "limits_all", "gamma", "jac", "quad", "outputs_full",
                   "outputs_jac_full", "rk4_step")
#: Their array arguments (name, shape) and scalar arguments; as C callbacks every array is
#: passed as a pointer to its first element (C-contiguous), and every function returns a
#: float64. ``N`` all coordinates, ``P`` parameters, ``U`` max(m, 1) inputs, ``K``
#: constraints, ``Z`` outputs, ``S`` the kernel's scratch (rows, n).
_MODEL_ARGS: dict[str, tuple[tuple[str, str], ...]] = {
    "mass_full": (("r", "N"), ("p", "P"), ("out", "N,N")),
    "bias_full": (("r", "N"), ("rd", "N"), ("p", "P"), ("out", "N")),
    "stage_accel": (("S", "S"), ("s", "int"), ("p", "P")),
    "gravity_full": (("r", "N"), ("p", "P"), ("out", "N")),
    "inputmap_full": (("p", "P"), ("out", "N,U")),
    "friction_all": (("p", "P"), ("visc", "N"), ("coul", "N"), ("stat", "N")),
    "limits_all": (("p", "P"), ("out", "U")),
    "gamma": (("r", "N"), ("p", "P"), ("out", "K")),
    "jac": (("r", "N"), ("p", "P"), ("out", "K,N")),
    "quad": (("r", "N"), ("rd", "N"), ("p", "P"), ("out", "K")),
    "outputs_full": (("r", "N"), ("p", "P"), ("out", "Z")),
    "outputs_jac_full": (("r", "N"), ("p", "P"), ("out", "Z,N")),
    "rk4_step": (("S", "S"), ("dt", "float"), ("p", "P")),
}


def _wrapper(name: str, dims: dict[str, int]) -> str:
    """The C callback ``c_name`` of the model module: pointers -> arrays, then the generated
    array function ``_name``."""
    params, conv, call = [], [], []
    sig = []
    for arg, shape in _MODEL_ARGS[name]:
        if shape == "int":
            params.append(arg)
            call.append(arg)
            sig.append("int64")
        elif shape == "float":
            params.append(arg)
            call.append(arg)
            sig.append("float64")
        else:
            params.append(f"{arg}_")
            dims_ = ((dims["S"], dims["n"]) if shape == "S"
                     else tuple(max(dims[d], 1) for d in shape.split(",")))
            conv.append(f"    {arg} = _numba.carray({arg}_, {dims_!r})")
            call.append(arg)
            sig.append("F8P")
    head = [f"@model_fn(float64({', '.join(sig)}))", f"def c_{name}({', '.join(params)}):",
            *conv]
    if name in ("stage_accel", "rk4_step"):
        return "\n".join(head + [f"    return _{name}({', '.join(call)})"]) + "\n\n\n"
    return "\n".join(head + [f"    _{name}({', '.join(call)})", "    return 0.0"]) + "\n\n\n"


def generate_source(plant: Plant, *, cache: bool = True) -> str:
    """Python source of the model module of a symbolic ``plant``: its M, C q̇ + g, input map,
    friction, limits, constraints and outputs as straight-line functions compiled one by
    one as numba ``cfunc`` s (C callbacks with fixed signatures), which the shared kernel
    module of the plant's shape (`shape_source`) receives as first-class functions."""
    sym = plant.symbolic
    rho, rhod = list(sym.q), list(sym.qd)
    N, m = len(rho), plant.m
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
        "from numba import types as _t",
        "",
        f"CACHE = {bool(cache)}",
        "F8P = _t.CPointer(_t.float64)",
        "float64 = _t.float64",
        "int64 = _t.int64",
        "",
        "",
        "def model_fn(sig):",
        "    return lambda fn: _numba.cfunc(sig, cache=CACHE, error_model='numpy')(fn)",
        "",
        "",
        "def njit(fn):",
        "    return _numba.njit(cache=CACHE, error_model='numpy')(fn)",
        "",
        "",
        "def njit_inline(fn):",
        "    return _numba.njit(cache=CACHE, error_model='numpy', inline='always')(fn)",
        "",
        "",
        f"N_Q = {plant.n}",
        f"N_ALL = {N}",
        f"IND = {ind!r}",
        f"DEP = {dep!r}",
        f"N_Z = {len(outs)}",
        *(f"{k} = {v}" for k, v in scratch_rows(plant.n).items()),
        f"COORDINATES = {tuple(sym.coordinates)!r}",
        f"PARAMETERS = {tuple(str(s) for s in sym.params)!r}",
        "",
        "",
    ]
    rows_ = scratch_rows(plant.n)
    dims = {"N": N, "P": len(sym.params), "U": max(m, 1), "K": len(dep), "Z": len(outs),
            "S": rows_["S_ROWS"], "n": plant.n}

    def fn(name: str, outputs: list[tuple[str, sp.Expr]], nm: dict[sp.Symbol, str],
           inline: bool = True, **kw: Any) -> str:
        if not outputs and name not in ("inputmap_full", "limits_all"):
            return ""  # nothing to compute: the kernel gets a shared no-op (`_noop_source`)
        args = ", ".join(a for a, _ in _MODEL_ARGS[name])
        return (_function(f"_{name}", args, outputs, nm, inline=inline, **kw)
                + _wrapper(name, dims))

    src = "\n".join(head)
    if dep:
        # only the kernel's constrained reduction needs M and C q̇ + g as separate functions;
        # an unconstrained plant has them inside its stage function below
        src += fn("mass_full", mass, names, post=mirror)
        src += fn("bias_full", bias, names)
    # (a constrained plant is integrated by the kernel's own `accel` and `rk4_direct`)
    if not dep:
        # the stage position and velocity are rows R_SQ and R_SV of S; q̈ goes to row s
        rows = scratch_rows(N)
        stage = dict(names)
        for i, sy in enumerate(rho):
            stage[sy] = f"S[{rows['R_SQ']}, {i}]"
        for i, sy in enumerate(rhod):
            stage[sy] = f"S[{rows['R_SV']}, {i}]"
        local = [(f"m_{i}_{j}", M[i, j]) for i in range(N) for j in range(i, N)]
        local += [(f"b_{i}", bias_vec[i]) for i in range(N)]
        # a leaf (no calls), compiled once and called by both callbacks below
        src += fn("stage_accel", local, stage, post=_ldl_lines(N), ret="0.0", inline=False)
        # the kernel's RK4 step with this stage function inlined: one call per step
        src += ("@njit_inline\ndef stage_accel(S, s, u, p, fr, W, WP, F):\n"
                "    return _stage_accel(S, s, p)\n\n\n" + _step_template()
                + "\n\n@njit_inline\ndef _rk4_step(S, dt, p):\n"
                "    return rk4_direct(S, dt, 0.0, p, 0.0, 0.0, 0, 0)\n\n\n"
                + _wrapper("rk4_step", dims))
    src += fn("gravity_full", grav, names)
    src += fn("inputmap_full", E, names, pre=zero_E)
    src += fn("friction_all", fr, names)
    src += fn("limits_all", lim, names)
    src += fn("gamma", [(f"out[{j}]", gam[j]) for j in range(gam.rows)], names)
    src += fn("jac", [(f"out[{j}, {a}]", D[j, a]) for j in range(D.rows) for a in range(N)],
              names)
    src += fn("quad", [(f"out[{j}]", quad_vec[j]) for j in range(quad_vec.rows)], names)
    src += fn("outputs_full", [(f"out[{k}]", e) for k, e in enumerate(outs)], names)
    src += fn("outputs_jac_full", [(f"out[{k}, {a}]", H[k, a]) for k in range(H.rows)
                                   for a in range(N)], names)
    return src


def _shape(plant: Plant) -> tuple[int, int, int, int, tuple[int, ...], tuple[int, ...]]:
    """(n, m, N, number of outputs, independent, dependent positions) of a symbolic plant."""
    sym = plant.symbolic
    idx = {c: i for i, c in enumerate(sym.coordinates)}
    ind = tuple(idx[c] for c in sym.independent)
    dep = tuple(i for i in range(len(sym.coordinates)) if i not in ind)
    return plant.n, plant.m, len(sym.coordinates), len(sym.outputs), ind, dep


def _header(title: str, n: int, m: int, n_all: int, n_z: int, ind: tuple[int, ...],
            dep: tuple[int, ...], cache: bool) -> list[str]:
    return [
        f'"""Generated by ctrlcheck.simulate.codegen {CODEGEN_VERSION}: {title}; do not '
        'edit."""',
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
        f"N_ALL = {n_all}",
        f"N_DEP = {len(dep)}",
        f"N_Z = {n_z}",
        f"IND = np.array({list(ind)!r}, dtype=np.int64)",
        f"DEP = np.array({list(dep)!r}, dtype=np.int64)",
        *(f"{k} = {v}" for k, v in scratch_rows(n).items()),
        "",
        "",
    ]


def shape_source(shape: tuple[int, int, int, int, tuple[int, ...], tuple[int, ...]], *,
                 cache: bool = True) -> str:
    """Source of the kernel module shared by every symbolic plant of one shape (sizes and
    dependent coordinates): the kernel and the indices, calling the model's functions
    through the tuple ``F`` of compiled callbacks it receives (`generate_source`)."""
    n, m, n_all, n_z, ind, dep = shape
    lines = _header(f"kernel for symbolic plants of shape {shape}", n, m, n_all, n_z, ind,
                    dep, cache)
    lines += ["W_EXTRA = 0", "", "", _CCALL, ""]
    for k, name in enumerate(MODEL_FUNCTIONS, start=1):
        args = [a for a, _ in _MODEL_ARGS[name]]
        ptrs = [a if shape in ("int", "float") else f"_ptr({a})"
                for a, shape in _MODEL_ARGS[name]]
        call = f"_ccall{len(args)}(F[{k}], {', '.join(ptrs)})"
        if name == "stage_accel":
            sig = "S, s, u, p, fr, W, WP, F"
            body = "accel(S, s, u, p, fr, W, WP, F)" if dep else call
            lines += ["@njit_inline", f"def stage_accel({sig}):", f"    return {body}", "", ""]
        elif name == "rk4_step":
            sig = "S, dt, u, p, fr, W, WP, F"
            body = "rk4_direct(S, dt, u, p, fr, W, WP, F)" if dep else call
            lines += ["@njit_inline", f"def rk4({sig}):", f"    return {body}", "", ""]
        elif name in ("friction_all", "limits_all"):
            lines += ["@njit", f"def {name}({', '.join(args)}, F):", f"    {call}", "", ""]
        else:
            lines += ["@njit_inline", f"def {name}({', '.join(args)}, F):", f"    {call}", "",
                      ""]
    metrics, kernel = _templates()
    return ("\n".join(lines) + "# ---- indices (_metrics.py)" + metrics
            + "\n\n# ---- kernel (_kernel.py)" + kernel)


#: Pointer and C-call intrinsics of the symbolic route's kernel module: the model's functions
#: are C callbacks (numba ``cfunc``) whose addresses arrive in the int64 array ``F``, so one
#: compiled kernel serves every model of a shape, and a call costs a few nanoseconds.
_CCALL = """
from llvmlite import ir as _ir
from numba import types as _t
from numba.core.errors import TypingError as _TypingError
from numba.core.extending import intrinsic as _intrinsic
from numba.np.arrayobj import make_array as _make_array


@_intrinsic
def _ptr(typingctx, arr):
    if not isinstance(arr, _t.Array) or arr.layout != "C":
        raise _TypingError(f"a C-contiguous array is needed here, found {arr}")

    def codegen(context, builder, signature, args):
        return _make_array(signature.args[0])(context, builder, args[0]).data

    return _t.CPointer(arr.dtype)(arr), codegen


def _lower_ccall(context, builder, signature, args):
    fnty = _ir.FunctionType(_ir.DoubleType(),
                            [context.get_value_type(a) for a in signature.args[1:]])
    return builder.call(builder.inttoptr(args[0], fnty.as_pointer()), args[1:])


@_intrinsic
def _ccall2(typingctx, addr, a, b):
    return _t.float64(addr, a, b), _lower_ccall


@_intrinsic
def _ccall3(typingctx, addr, a, b, c):
    return _t.float64(addr, a, b, c), _lower_ccall


@_intrinsic
def _ccall4(typingctx, addr, a, b, c, d):
    return _t.float64(addr, a, b, c, d), _lower_ccall

"""


@lru_cache(maxsize=1)
def _step_template() -> str:
    """The kernel's RK4 step (`_stage`, `rk4_direct`), pasted into symbolic model modules."""
    _, kernel = _templates()
    a = kernel.index("# --- step ---")
    b = kernel.index("# --- end step ---")
    return kernel[a:b]


@lru_cache(maxsize=1)
def _chain_templates() -> tuple[str, str]:
    return _template_body("_rigid.py"), _template_body("_chain_model.py")


def chain_source(n: int, m: int, *, cache: bool = True) -> str:
    """Source of the chain route's module for n-joint trees with m inputs: the rigid-body
    kernel (`_rigid`), the plant functions over the packed chain (`_chain_model`), the
    indices and the simulation kernel. No robot's numbers appear in it."""
    lines = _header(f"rigid-body trees of {n} joints and {m} inputs", n, m, n, 0,
                    tuple(range(n)), (), cache)
    rigid, model = _chain_templates()
    metrics, kernel = _templates()
    return ("\n".join(lines) + "# ---- rigid-body algorithms (_rigid.py)" + rigid
            + "\n\n# ---- plant functions (_chain_model.py)" + model
            + "\n\n# ---- indices (_metrics.py)" + metrics
            + "\n\n# ---- kernel (_kernel.py)" + kernel)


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


class SimModule:
    """A compiled simulation: the kernel module and the addresses ``F`` of the model functions
    it calls (the symbolic route's C callbacks; unused on the chain route, whose module has
    the plant functions built in). ``run``, ``friction_all`` and ``limits_all`` pass ``F``;
    ``errors`` and ``indices`` are the kernel module's."""

    def __init__(self, kernel: ModuleType, fns: Any, route: str,
                 model: ModuleType | None = None) -> None:
        self.kernel = kernel
        self.fns = fns
        self.route = route
        self.model = model
        self.errors = kernel.errors
        self.indices = kernel.indices

    def _call(self, name: str, *args: Any) -> Any:
        return getattr(self.kernel, name)(*args, self.fns)

    def run(self, *args: Any) -> Any:
        """`_kernel.run` with this plant's functions."""
        return self._call("run", *args)

    def friction_all(self, p: Any, visc: Any, coul: Any, stat: Any) -> None:
        """Viscous, Coulomb and static friction of every coordinate at parameters p."""
        self._call("friction_all", p, visc, coul, stat)

    def limits_all(self, p: Any, out: Any) -> None:
        """Effort limit per input at parameters p (NaN: none)."""
        self._call("limits_all", p, out)


_SIMS: dict[str, SimModule] = {}


def chain_module(n: int, m: int) -> ModuleType:
    """The compiled chain-route module for n-joint trees with m inputs (shared by every robot
    of that size; generated and cached on first use)."""
    rigid, model = _chain_templates()
    metrics, kernel = _templates()
    h = hashlib.sha256("\0".join((CODEGEN_VERSION, "chain", str(n), str(m), rigid, model,
                                   metrics, kernel)).encode()).hexdigest()[:16]
    suffix = "" if model_cache.enabled() else "_nc"
    return _load(f"ctrlcheck_simc_{n}_{m}_{h}{suffix}",
                 lambda cache: chain_source(n, m, cache=cache))


def rigid_module(n: int) -> ModuleType:
    """The rigid-body algorithms alone (`_rigid`) for n-joint trees: what
    `rigidbody.mass_matrix` and friends evaluate (much less to compile than the whole
    simulation module)."""
    rigid, _ = _chain_templates()
    h = hashlib.sha256("\0".join((CODEGEN_VERSION, "rigid", str(n), rigid)).encode()
                       ).hexdigest()[:16]
    suffix = "" if model_cache.enabled() else "_nc"
    return _load(f"ctrlcheck_simr_{n}_{h}{suffix}", lambda cache: "\n".join(
        _header(f"rigid-body algorithms for trees of {n} joints", n, n, n, 0, tuple(range(n)),
                (), cache)) + rigid)


def module_for(plant: Plant) -> SimModule:
    """The compiled simulation of ``plant`` (generated and cached on first use).

    A plant whose ``chain`` is a `ChainData` takes the chain route: the module of its
    numbers of joints and inputs, with the robot packed into the parameter array
    (`rigidbody.pack_plant`). A symbolic plant gets its model module (cfuncs) and the
    kernel module of its shape.
    """
    from ctrlcheck.simulate.rigidbody import plant_chain

    chain = plant_chain(plant)
    suffix = "" if model_cache.enabled() else "_nc"
    if chain is not None:
        key = f"chain-{chain.n}-{plant.m}{suffix}"
        if key not in _SIMS:
            _SIMS[key] = SimModule(chain_module(chain.n, plant.m), np.zeros(1, dtype=np.int64),
                                   "chain")
        return _SIMS[key]
    key = symbolic_key(plant)
    if key + suffix in _SIMS:
        return _SIMS[key + suffix]
    shape = _shape(plant)
    metrics, kernel = _templates()
    skey = hashlib.sha256("\0".join((CODEGEN_VERSION, "symbolic", repr(shape),
                                      repr(sorted(_MODEL_ARGS.items())), metrics,
                                      kernel)).encode()).hexdigest()[:16]
    model = _load(f"ctrlcheck_sim_{key}{suffix}",
                  lambda cache: generate_source(plant, cache=cache))
    kmod = _load(f"ctrlcheck_simk_{skey}{suffix}",
                 lambda cache: shape_source(shape, cache=cache))
    noop = noop_module()
    fns = np.array([0] + [(getattr(model, f"c_{name}", None)
                           or getattr(noop, _noop_name(name))).address
                          for name in MODEL_FUNCTIONS], dtype=np.int64)
    sim = SimModule(kmod, fns, "symbolic", model)
    _SIMS[key + suffix] = sim
    return sim


def _noop_name(name: str) -> str:
    kinds = [shape for _, shape in _MODEL_ARGS[name]]
    if kinds[1] in ("int", "float"):
        return f"noop_{kinds[1]}"
    return f"noop{len(kinds)}"


def _noop_source(*, cache: bool = True) -> str:
    """C callbacks that do nothing, for the model functions a plant does not have
    (constraints, outputs, the stage functions of a constrained plant); never called by
    the kernel, which checks N_DEP and N_Z first, but never a null pointer either."""
    return "\n".join([
        '"""Generated by ctrlcheck.simulate.codegen: no-op model callbacks."""',
        "import math", "", "import numba as _numba", "from numba import types as _t", "",
        f"CACHE = {bool(cache)}", "F8P = _t.CPointer(_t.float64)", "", "",
        "@_numba.cfunc(_t.float64(F8P, F8P), cache=CACHE)",
        "def noop2(a, b):", "    return math.nan", "", "",
        "@_numba.cfunc(_t.float64(F8P, F8P, F8P), cache=CACHE)",
        "def noop3(a, b, c):", "    return math.nan", "", "",
        "@_numba.cfunc(_t.float64(F8P, F8P, F8P, F8P), cache=CACHE)",
        "def noop4(a, b, c, d):", "    return math.nan", "", "",
        "@_numba.cfunc(_t.float64(F8P, _t.int64, F8P), cache=CACHE)",
        "def noop_int(a, b, c):", "    return math.nan", "", "",
        "@_numba.cfunc(_t.float64(F8P, _t.float64, F8P), cache=CACHE)",
        "def noop_float(a, b, c):", "    return math.nan", "",
    ])


def noop_module() -> ModuleType:
    """The compiled no-op callbacks (`_noop_source`)."""
    h = hashlib.sha256((CODEGEN_VERSION + _noop_source()).encode()).hexdigest()[:16]
    suffix = "" if model_cache.enabled() else "_nc"
    return _load(f"ctrlcheck_simnoop_{h}{suffix}", _noop_source)


def metrics_module() -> ModuleType:
    """The compiled indices (no plant)."""
    h = hashlib.sha256((CODEGEN_VERSION + _templates()[0]).encode()).hexdigest()[:16]
    suffix = "" if model_cache.enabled() else "_nc"
    return _load(f"ctrlcheck_metrics_{h}{suffix}", metrics_source)
