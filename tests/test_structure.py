"""Structure rules of issue 12 measured on ``src/`` with `ast` (same logic as the baseline tool).

- no module over 700 lines;
- no function over 80 lines (``end_lineno - lineno + 1``, decorators excluded) except
  those in `ALLOWED_LONG`, each with its reason;
- no private name crosses a module boundary: neither ``from a.b import _x`` nor
  ``mod._x`` on an imported module ``mod`` (importing a private *module* inside its
  package is allowed);
- every module that registers a check family (``@register(...)``) is listed in
  `ctrlcheck.pipeline.FAMILY_MODULES`, which is how the pipeline finds families.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"
MAX_MODULE_LINES = 700
MAX_FUNCTION_LINES = 80

#: functions allowed over 80 lines: {qualified name: reason}
ALLOWED_LONG: dict[str, str] = {
    "ctrlcheck.simulate._control.run": (
        "numba kernel of the sampled loop: per-sample helper calls cost a reference-count "
        "update per array argument per call, measured 4.4x slower when split"),
}

@dataclass(frozen=True)
class Finding:
    """One violation: the file (relative to src), a short description."""

    path: str
    text: str


def _modname(p: Path) -> str:
    parts = list(p.relative_to(SRC).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _qualnames(tree: ast.Module) -> list[tuple[str, ast.FunctionDef | ast.AsyncFunctionDef]]:
    out: list[tuple[str, ast.FunctionDef | ast.AsyncFunctionDef]] = []

    def walk(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef):
                out.append((prefix + child.name, child))
                walk(child, prefix + child.name + ".")
            elif isinstance(child, ast.ClassDef):
                walk(child, prefix + child.name + ".")
            else:
                walk(child, prefix)

    walk(tree, "")
    return out


def _scan() -> list[Finding]:
    files = sorted(SRC.rglob("*.py"))
    mods = {_modname(p): p for p in files}
    found: list[Finding] = []
    for p in files:
        rel = str(p.relative_to(SRC))
        text = p.read_text(encoding="utf-8")
        tree = ast.parse(text)
        n = len(text.splitlines())
        if n > MAX_MODULE_LINES:
            found.append(Finding(rel, f"module: {n} lines"))
        me = _modname(p)
        for qual, node in _qualnames(tree):
            length = (node.end_lineno or node.lineno) - node.lineno + 1
            full = f"{me}.{qual}"
            if length > MAX_FUNCTION_LINES and full not in ALLOWED_LONG:
                found.append(Finding(rel, f"function {full}: {length} lines"))
        found += _private_uses(p, rel, me, tree, mods)
    return found


def _private_uses(p: Path, rel: str, me: str, tree: ast.Module,
                  mods: dict[str, Path]) -> list[Finding]:
    pkg = me if p.name == "__init__.py" else me.rsplit(".", 1)[0]
    imported: dict[str, str] = {}
    out: list[Finding] = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = pkg.split(".")[: len(pkg.split(".")) - (node.level - 1)]
                base = ".".join(up + ([node.module] if node.module else []))
            for a in node.names:
                full = f"{base}.{a.name}"
                if full in mods:
                    imported[a.asname or a.name] = full
                elif a.name.startswith("_") and not a.name.startswith("__") and base != me:
                    out.append(Finding(rel, f"line {node.lineno}: from {base} import {a.name}"))
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name in mods and a.asname:
                    imported[a.asname] = a.name
    for node in ast.walk(tree):
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                and node.value.id in imported and node.attr.startswith("_")
                and not node.attr.startswith("__")):
            out.append(Finding(rel, f"line {node.lineno}: {node.value.id}.{node.attr}"))
    return out


FINDINGS = _scan()


def _mine(kind: str) -> list[str]:
    return [f"{f.path}: {f.text}" for f in FINDINGS
            if f.text.startswith(kind)]


def test_no_module_over_700_lines() -> None:
    assert _mine("module") == []


def test_no_function_over_80_lines_outside_the_allow_list() -> None:
    assert _mine("function") == []


def test_no_private_name_crosses_a_module_boundary() -> None:
    assert _mine("line") == []


def test_allow_list_names_existing_long_functions() -> None:
    """Every allow-list entry is a function that exists and is still over the limit."""
    lengths: dict[str, int] = {}
    for p in SRC.rglob("*.py"):
        for qual, node in _qualnames(ast.parse(p.read_text(encoding="utf-8"))):
            lengths[f"{_modname(p)}.{qual}"] = (node.end_lineno or node.lineno) - node.lineno + 1
    stale = {k: lengths.get(k) for k in ALLOWED_LONG
             if lengths.get(k, 0) <= MAX_FUNCTION_LINES}
    assert stale == {}
    assert all(reason.strip() for reason in ALLOWED_LONG.values())


def _registering_modules() -> set[str]:
    out = set()
    for p in SRC.rglob("*.py"):
        tree = ast.parse(p.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                for d in node.decorator_list:
                    f = d.func if isinstance(d, ast.Call) else d
                    if (isinstance(f, ast.Name) and f.id == "register") or \
                            (isinstance(f, ast.Attribute) and f.attr == "register"):
                        out.add(_modname(p))
    return out


def test_every_module_that_registers_a_family_is_listed() -> None:
    from ctrlcheck.pipeline import FAMILY_MODULES

    # the CLI's own typer ``register(app)`` functions are not decorators, so not counted
    assert _registering_modules() == set(FAMILY_MODULES)
    assert len(FAMILY_MODULES) == len(set(FAMILY_MODULES))


def test_listed_modules_register_every_family_the_pipeline_runs() -> None:
    """Importing the listed modules registers families from each, and nothing else is needed."""
    from ctrlcheck.pipeline import FAMILY_MODULES, discover

    fams = discover()
    modules = {f.fn.__module__ for f in fams}
    assert modules == set(FAMILY_MODULES)
    assert [f.order for f in fams] == sorted(f.order for f in fams)
