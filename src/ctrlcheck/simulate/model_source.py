"""Source of the model module of a symbolic plant (the symbolic route of `codegen`).

The derived M(ρ) (plus the reflected motor inertia r²Jm), C(ρ, ρ̇) ρ̇ + g(ρ), the input map
E, friction and limits, and for constrained plants γ(ρ), ∂γ/∂ρ and ρ̇ᵀ ∂²γ ρ̇, printed as
straight-line Python (sympy common-subexpression elimination, then
`sympy.printing.pycode`) with the base parameters as an array argument, each wrapped as a
numba C callback (``cfunc``) of a fixed signature (`MODEL_ARGS`) that the kernel module of
the plant's shape calls through its address.
"""

from __future__ import annotations

import hashlib
import re
import weakref
from typing import Any

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

from ctrlcheck.model import Plant
from ctrlcheck.spec.expr import as_expr

#: Bump when the generated code changes meaning.
CODEGEN_VERSION = "4"


class _Printer(PythonCodePrinter):  # type: ignore[misc]  # sympy is untyped here
    """Python printer whose output numba compiles (math.* functions, float literals)."""

    def _print_Rational(self, expr: sp.Rational) -> str:
        return f"({float(expr.p)!r}/{float(expr.q)!r})"


_PRINTER = _Printer({"fully_qualified_modules": True, "standard": "python3"})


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
        used |= e.free_symbols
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
    """Row layout of the kernel's scratch array S (width n).

    Row layout of the kernel's scratch array S (width n): stage accelerations and velocities,
    stage state, friction, held flags, M and its factor (see `_kernel`).
    """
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


#: symbolic_key per SymbolicModel object (id -> (weak reference, key)): the model is frozen, so
#: its key is computed once per process instead of once per simulation (~0.6 s of srepr each)
_KEYS: dict[int, tuple[weakref.ref[Any], str]] = {}


def symbolic_key(plant: Plant) -> str:
    """Return the hash of everything the generated code of ``plant`` depends on.

    Parameters
    ----------
    plant
        A plant with a symbolic model.

    Returns
    -------
    str
        24 hex digits; computed once per (frozen) symbolic model object.
    """
    sym = plant.symbolic
    hit = _KEYS.get(id(sym))
    if hit is not None and hit[0]() is sym:
        return hit[1]
    key = _symbolic_key(sym)
    _KEYS[id(sym)] = (weakref.ref(sym), key)
    return key


def _symbolic_key(sym: Any) -> str:
    h = hashlib.sha256()
    parts: list[Any] = [
        CODEGEN_VERSION, sym.kind, sym.coordinates, sym.independent, sym.q, sym.qd, sym.params,
        sym.M, sym.C, sym.g, sym.constraints,
        [(a.name, a.coordinate, a.gain, a.inertia, a.limit) for a in sym.actuators],
        sym.viscous, sym.coulomb, sym.static, sorted(sym.outputs.items()), sp.__version__,
        sorted(MODEL_ARGS.items()),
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
                   "outputs_jac_full")
#: Their array arguments (name, shape) and scalar arguments; as C callbacks every array is
#: passed as a pointer to its first element (C-contiguous), and every function returns a
#: float64. ``N`` all coordinates, ``P`` parameters, ``U`` max(m, 1) inputs, ``K``
#: constraints, ``Z`` outputs, ``S`` the kernel's scratch (rows, n).
MODEL_ARGS: dict[str, tuple[tuple[str, str], ...]] = {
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
}


def _wrapper(name: str, dims: dict[str, int]) -> str:
    """Write the C callback ``c_name`` of the model module.

    The C callback ``c_name`` of the model module: pointers -> arrays, then the generated array
    function ``_name``.
    """
    params, conv, call = [], [], []
    sig = []
    for arg, shape in MODEL_ARGS[name]:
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
    if name == "stage_accel":
        return "\n".join(head + [f"    return _{name}({', '.join(call)})"]) + "\n\n\n"
    return "\n".join(head + [f"    _{name}({', '.join(call)})", "    return 0.0"]) + "\n\n\n"


def _model_names(plant: Plant) -> dict[sp.Symbol, str]:
    """Map model symbols to array elements of the generated functions.

    Model symbols -> array elements of the generated functions (``r[i]``, ``rd[i]``, ``p[k]``)
    and the NaN constant.
    """
    sym = plant.symbolic
    names: dict[sp.Symbol, str] = {}
    for i, s in enumerate(sym.q):
        names[s] = f"r[{i}]"
    for i, s in enumerate(sym.qd):
        names[s] = f"rd[{i}]"
    for i, s in enumerate(sym.params):
        names[s] = f"p[{i}]"
    names[sp.Symbol("math.nan")] = "math.nan"
    return names


def _model_outputs(plant: Plant) -> dict[str, Any]:
    """Return the expressions of the model functions, keyed by function name.

    The expressions of the model functions, keyed by function name (lists of ``(target,
    expression)``), plus ``"local"`` (M and C q̇ + g as the stage function's locals),
    ``"mirror"`` (M's lower triangle) and ``"zero_E"`` (E's initialization).
    """
    sym = plant.symbolic
    rho, rhod = list(sym.q), list(sym.qd)
    N, m = len(rho), plant.m
    idx = {c: i for i, c in enumerate(sym.coordinates)}
    nan = sp.Symbol("math.nan")
    M = sp.Matrix(sym.M)
    for a in sym.actuators:
        k = idx[a.coordinate]
        M[k, k] = M[k, k] + a.inertia
    bias_vec = sym.C * sp.Matrix(rhod) + sym.g
    gam = sp.Matrix(sym.constraints) if sym.constraints else sp.zeros(0, 1)
    D = gam.jacobian(sp.Matrix(rho)) if sym.constraints else sp.zeros(0, N)
    qd_vec = sp.Matrix(rhod)
    quad_vec = ((D * qd_vec).jacobian(sp.Matrix(rho)) * qd_vec) if sym.constraints \
        else sp.zeros(0, 1)
    outs = list(sym.outputs.values())
    H = sp.Matrix(outs).jacobian(sp.Matrix(rho)) if outs else sp.zeros(0, N)
    return {
        "mass_full": [(f"out[{i}, {j}]", M[i, j]) for i in range(N) for j in range(i, N)],
        "mirror": tuple(f"    out[{j}, {i}] = out[{i}, {j}]" for i in range(N)
                        for j in range(i + 1, N)),
        "bias_full": [(f"out[{i}]", bias_vec[i]) for i in range(N)],
        "local": ([(f"m_{i}_{j}", M[i, j]) for i in range(N) for j in range(i, N)]
                  + [(f"b_{i}", bias_vec[i]) for i in range(N)]),
        "gravity_full": [(f"out[{i}]", sym.g[i]) for i in range(N)],
        "inputmap_full": [(f"out[{idx[a.coordinate]}, {j}]", a.gain)
                          for j, a in enumerate(sym.actuators)],
        "zero_E": (f"    for a_ in range({N}):", f"        for j_ in range({max(m, 1)}):",
                   "            out[a_, j_] = 0.0"),
        "friction_all": ([(f"visc[{i}]", sym.viscous[i]) for i in range(N)]
                         + [(f"coul[{i}]", sym.coulomb[i]) for i in range(N)]
                         + [(f"stat[{i}]", sym.static[i] if sym.static[i] is not None
                             else nan) for i in range(N)]),
        "limits_all": [(f"out[{j}]", a.limit if a.limit is not None else nan)
                       for j, a in enumerate(sym.actuators)],
        "gamma": [(f"out[{j}]", gam[j]) for j in range(gam.rows)],
        "jac": [(f"out[{j}, {a}]", D[j, a]) for j in range(D.rows) for a in range(N)],
        "quad": [(f"out[{j}]", quad_vec[j]) for j in range(quad_vec.rows)],
        "outputs_full": [(f"out[{k}]", e) for k, e in enumerate(outs)],
        "outputs_jac_full": [(f"out[{k}, {a}]", H[k, a]) for k in range(H.rows)
                             for a in range(N)],
    }


def _model_head(plant: Plant, cache: bool) -> list[str]:
    """Return the model module's first lines: imports, decorators, sizes, scratch rows.

    The model module's first lines: imports, decorators, sizes, scratch rows.
    """
    sym = plant.symbolic
    _, _, N, n_z, ind, dep = model_shape(plant)
    return [
        f'"""Generated by ctrlcheck.simulate.codegen {CODEGEN_VERSION} for {plant.name!r}: '
        'do not edit."""',
        "import math", "", "import numba as _numba", "from numba import types as _t", "",
        f"CACHE = {bool(cache)}", "F8P = _t.CPointer(_t.float64)", "float64 = _t.float64",
        "int64 = _t.int64", "", "",
        "def model_fn(sig):",
        "    return lambda fn: _numba.cfunc(sig, cache=CACHE, error_model='numpy')(fn)", "", "",
        "def njit(fn):", "    return _numba.njit(cache=CACHE, error_model='numpy')(fn)", "", "",
        "def njit_inline(fn):",
        "    return _numba.njit(cache=CACHE, error_model='numpy', inline='always')(fn)", "", "",
        f"N_Q = {plant.n}", f"N_ALL = {N}", f"IND = {list(ind)!r}", f"DEP = {list(dep)!r}",
        f"N_Z = {n_z}", *(f"{k} = {v}" for k, v in scratch_rows(plant.n).items()),
        f"COORDINATES = {tuple(sym.coordinates)!r}",
        f"PARAMETERS = {tuple(str(s) for s in sym.params)!r}", "", "",
    ]


def generate_source(plant: Plant, *, cache: bool = True) -> str:
    """Python source of the model module of a symbolic ``plant``.

    Its M, C q̇ + g, input map, friction, limits, constraints and outputs as straight-line
    functions compiled one by one as numba ``cfunc`` s (C callbacks with fixed signatures),
    which the shared kernel module of the plant's shape (`shape_source`) receives as
    first-class functions.

    Parameters
    ----------
    plant
        A symbolic plant.
    cache
        Let numba cache the compiled callbacks.

    Returns
    -------
    str
        The module's source.
    """
    sym = plant.symbolic
    N = len(sym.q)
    names = _model_names(plant)
    out = _model_outputs(plant)
    rows_ = scratch_rows(plant.n)
    dep = model_shape(plant)[5]
    dims = {"N": N, "P": len(sym.params), "U": max(plant.m, 1), "K": len(dep),
            "Z": len(sym.outputs), "S": rows_["S_ROWS"], "n": plant.n}

    def fn(name: str, nm: dict[sp.Symbol, str], outputs: Any = None, **kw: Any) -> str:
        outputs = out[name] if outputs is None else outputs
        if not outputs and name not in ("inputmap_full", "limits_all"):
            return ""  # nothing to compute: the kernel gets a shared no-op (`_noop_source`)
        args = ", ".join(a for a, _ in MODEL_ARGS[name])
        return (_function(f"_{name}", args, outputs, nm, inline=kw.pop("inline", True), **kw)
                + _wrapper(name, dims))

    src = "\n".join(_model_head(plant, cache))
    if dep:
        # only the kernel's constrained reduction (its own `accel` and `rk4_direct`) needs M
        # and C q̇ + g as separate functions
        src += fn("mass_full", names, post=out["mirror"])
        src += fn("bias_full", names)
    else:
        # the stage position and velocity are rows R_SQ and R_SV of S; q̈ goes to row s
        stage = dict(names)
        for i, sy in enumerate(sym.q):
            stage[sy] = f"S[{rows_['R_SQ']}, {i}]"
        for i, sy in enumerate(sym.qd):
            stage[sy] = f"S[{rows_['R_SV']}, {i}]"
        # one C callback: the kernel's RK4 step calls it through its address at every stage
        # (a copy of the step compiled into this module would save three indirect calls
        # per step, a few nanoseconds, for about 0.5 s of compilation per new model)
        src += fn("stage_accel", stage, out["local"], post=_ldl_lines(N), ret="0.0",
                  inline=False)
    src += fn("gravity_full", names)
    src += fn("inputmap_full", names, pre=out["zero_E"])
    for name in ("friction_all", "limits_all", "gamma", "jac", "quad", "outputs_full",
                 "outputs_jac_full"):
        src += fn(name, names)
    return src


def model_shape(plant: Plant) -> tuple[int, int, int, int, tuple[int, ...], tuple[int, ...]]:
    """(n, m, N, number of outputs, independent, dependent positions) of a symbolic plant."""
    sym = plant.symbolic
    idx = {c: i for i, c in enumerate(sym.coordinates)}
    ind = tuple(idx[c] for c in sym.independent)
    dep = tuple(i for i in range(len(sym.coordinates)) if i not in ind)
    return plant.n, plant.m, len(sym.coordinates), len(sym.outputs), ind, dep
