"""The toolchain is locked: constraints.txt pins every package of the venv, the Makefile uses it.

Oracle: the installed distributions as `importlib.metadata` reports them (not the lock's own
writer), the text of the Makefile, and pyproject.toml's ranges.
"""

from __future__ import annotations

import importlib.metadata as md
import re
import sys
import tomllib

import pytest

from tests.conftest import ROOT

CONSTRAINTS = ROOT / "constraints.txt"
MAKEFILE = ROOT / "Makefile"
_PIN = re.compile(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;#]+)$")


def _canonical(name: str) -> str:
    """PEP 503 normalized name (``ruamel.yaml`` == ``ruamel-yaml``, ``PyYAML`` == ``pyyaml``)."""
    return re.sub(r"[-_.]+", "-", name).lower()


def _pins() -> dict[str, str]:
    pins: dict[str, str] = {}
    for n, line in enumerate(CONSTRAINTS.read_text().splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        m = _PIN.match(line)
        assert m, f"constraints.txt:{n}: not an exact pin name==version: {line!r}"
        name = _canonical(m.group(1))
        assert name not in pins, f"constraints.txt:{n}: {name} pinned twice"
        pins[name] = m.group(2)
    return pins


def _in_venv() -> bool:
    return sys.prefix != sys.base_prefix


def test_constraints_pin_every_installed_distribution():
    if not _in_venv():
        pytest.skip("not running in a virtual environment (make venv builds .venv from the lock)")
    pins = _pins()
    installed = {_canonical(d.metadata["Name"]): d.version for d in md.distributions()
                 if d.metadata["Name"]}
    installed.pop("ctrlcheck", None)  # the package itself: an editable install of this tree
    unpinned = sorted(set(installed) - set(pins))
    wrong = sorted(f"{k} {installed[k]} (lock {pins[k]})" for k in installed
                   if k in pins and installed[k] != pins[k])
    missing = sorted(set(pins) - set(installed))
    assert not (unpinned or wrong or missing), (
        f"the venv and constraints.txt disagree: unpinned {unpinned}, other version {wrong}, "
        f"pinned but not installed {missing}; run `make lock` (new dependency) or remove .venv "
        "and run `make venv` (stale venv)")


def test_constraints_cover_pyproject_dependencies_and_ranges_stay_open():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(project["dependencies"]) + list(project["optional-dependencies"]["test"])
    pins = _pins()
    for req in reqs:
        name = _canonical(re.split(r"[\s<>=!~\[;]", req, maxsplit=1)[0])
        assert name in pins, f"{name} (pyproject.toml) is not in constraints.txt: run make lock"
        assert "==" not in req, f"pyproject.toml pins {req!r}: users get open ranges"


def test_makefile_installs_from_the_constraints_and_make_lock_refreshes_them():
    text = MAKEFILE.read_text()
    rule = re.search(r"^\$\(STAMP\):(.*)\n((?:\t.*\n)+)", text, re.M)
    assert rule, "no $(STAMP) rule in the Makefile"
    assert "$(CONSTRAINTS)" in rule.group(1).split(), "the stamp must depend on the lock"
    assert re.search(r"^CONSTRAINTS := constraints\.txt$", text, re.M)
    installs = [ln for ln in rule.group(2).splitlines() if "pip install" in ln]
    assert installs and all("-c $(CONSTRAINTS)" in ln for ln in installs), installs
    assert any("-e '.[test]'" in ln for ln in installs)
    lock = re.search(r"^lock:.*\n((?:\t.*\n)+)", text, re.M)
    assert lock, "no `make lock` target"
    body = lock.group(1)
    assert "venv $(LOCK_VENV)" in body and "--upgrade -e '.[test]'" in body
    # atomic: written to a temporary file, then moved over constraints.txt
    assert "> $(CONSTRAINTS).tmp" in body and "mv $(CONSTRAINTS).tmp $(CONSTRAINTS)" in body
    assert "lock" in re.search(r"^\.PHONY:(.*)$", text, re.M).group(1).split()
