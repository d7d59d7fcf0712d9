"""The bundled CI examples run as written: the GitHub workflow's shell steps in a temporary
copy of the repository, and the pre-commit hook through ``pre-commit try-repo``."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import venv
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from tests.conftest import ROOT

WORKFLOW = ROOT / "examples" / "ci" / "github-actions.yml"
HOOKS = ROOT / ".pre-commit-hooks.yaml"
#: two quick specs keep the test short; the workflow itself verifies all of specs/
KEEP = ("pendubot.yaml", "planar-2dof-arm-printed.yaml")


def _copy_repo(dest: Path) -> None:
    """A temporary clone: the tracked (and new, unignored) files of the working tree."""
    out = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=ROOT,
                         capture_output=True, check=False)
    if out.returncode != 0:
        pytest.skip("not a git checkout")
    for name in out.stdout.decode().split("\0"):
        src = ROOT / name
        if not name or not src.is_file():
            continue
        target = dest / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, target)


def test_workflow_is_well_formed():
    wf = yaml.safe_load(WORKFLOW.read_text())
    steps = wf["jobs"]["verify"]["steps"]
    runs = [s["run"] for s in steps if "run" in s]
    assert any("pip install" in r and "CTRLCHECK_SOURCE" in r for r in runs)
    assert all("pip install ctrlcheck" not in r for r in runs)  # not on PyPI
    verify = next(r for r in runs if r.startswith("ctrlcheck verify"))
    assert "--format github" in verify and "--junit" in verify
    # nothing a CI provider's cache restores may decide a verdict or run code (docs/cache.md):
    # no cache step for ctrlcheck's folders or its key, only pip's downloads
    assert not [s for s in steps if str(s.get("uses", "")).startswith("actions/cache")]
    setup = next(s for s in steps if str(s.get("uses", "")).startswith("actions/setup-python"))
    assert setup["with"]["cache"] == "pip"
    upload = next(s for s in steps if str(s.get("uses", "")).startswith("actions/upload"))
    assert upload["if"] == "always()"


def test_hook_manifest():
    hooks = {h["id"]: h for h in yaml.safe_load(HOOKS.read_text())}
    h = hooks["ctrlcheck-check-spec"]
    assert h["language"] == "python" and h["entry"] == "ctrlcheck check-spec"


@pytest.mark.slow
def test_workflow_shell_steps_run_in_a_temporary_clone(tmp_path):
    repo = tmp_path / "repo"
    _copy_repo(repo)
    for spec in (repo / "specs").rglob("*.yaml"):
        if spec.name not in KEEP:
            spec.unlink()
    # a fresh virtualenv that sees the dependencies already installed for this test run, so
    # `pip install .` builds and installs only ctrlcheck (PyPI is needed only for hatchling)
    env_dir = tmp_path / "venv"
    venv.create(env_dir, with_pip=True)
    py = env_dir / "bin" / "python"
    # the build backend, so that `pip install .` needs no build isolation (below)
    subprocess.run([str(py), "-m", "pip", "install", "-q", "hatchling"], check=True,
                   capture_output=True, timeout=600)
    site = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()"
                           "['purelib'])"], capture_output=True, text=True, check=True)
    deps = [p for p in sys.path if p.endswith("site-packages")]
    # addsitedir also runs their .pth files (Pinocchio's cmeel prefix); the copy installed
    # below comes first on sys.path, before any editable install of the developer's tree
    (Path(site.stdout.strip()) / "ctrlcheck-test-deps.pth").write_text(
        "".join(f"import site; site.addsitedir({d!r})\n" for d in deps))
    wf = yaml.safe_load(WORKFLOW.read_text())
    job = wf["jobs"]["verify"]
    gh_out = tmp_path / "github_output"
    gh_out.touch()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env.update({str(k): str(v) for k, v in job.get("env", {}).items()})
    env.update({"PATH": f"{env_dir / 'bin'}{os.pathsep}{env['PATH']}",
                "GITHUB_OUTPUT": str(gh_out), "HOME": str(tmp_path / "home"),
                # only ctrlcheck is installed: its dependencies come from this test's environment
                # ("0" disables build isolation, pip's inverted spelling)
                "PIP_NO_DEPS": "1", "PIP_NO_BUILD_ISOLATION": "0",
                "PIP_DISABLE_PIP_VERSION_CHECK": "1"})
    for var in ("CTRLCHECK_CACHE_DIR", "CTRLCHECK_SIM_CACHE_DIR", "CTRLCHECK_CACHE_KEY_FILE",
                "XDG_CACHE_HOME", "XDG_CONFIG_HOME"):
        env.pop(var, None)  # the defaults under HOME, as on a CI runner
    for step in job["steps"]:
        if "run" not in step:
            continue  # `uses:` steps need GitHub
        res = subprocess.run(["bash", "-e", "-c", step["run"]], cwd=repo, env=env,
                             capture_output=True, text=True, timeout=900, check=False)
        assert res.returncode == 0, (step["run"], res.stdout[-3000:], res.stderr[-3000:])
    import ctrlcheck

    assert gh_out.read_text().strip() == f"version={ctrlcheck.__version__}"
    doc = json.loads((repo / "ctrlcheck.json").read_text())
    assert sorted(Path(s["spec"]).name for s in doc["specs"]) == sorted(KEEP)
    ET.parse(repo / "ctrlcheck-junit.xml")
    assert list((repo / "reports").glob("*.html"))
    assert (tmp_path / "home" / ".cache" / "ctrlcheck").is_dir()
    key = tmp_path / "home" / ".config" / "ctrlcheck" / "cache.key"  # made by the job, 0600
    assert key.stat().st_size == 32 and key.stat().st_mode & 0o777 == 0o600


@pytest.mark.slow
def test_pre_commit_try_repo_runs_the_hook(tmp_path):
    """Installs ctrlcheck and its dependencies from PyPI into pre-commit's environment
    (several minutes the first time; needs PyPI)."""
    pre_commit = shutil.which("pre-commit") or str(Path(sys.executable).parent / "pre-commit")
    if not Path(pre_commit).exists():
        pytest.skip("pre-commit is not installed")
    user = tmp_path / "user"
    (user / "specs").mkdir(parents=True)
    shutil.copy(ROOT / "specs" / "pendubot.yaml", user / "specs")
    bad = user / "specs" / "bad.yaml"
    bad.touch()
    git = ["git", "-c", "user.email=t@example.com", "-c", "user.name=t"]
    subprocess.run([*git, "init", "-q"], cwd=user, check=True)
    subprocess.run([*git, "add", "-A"], cwd=user, check=True)
    subprocess.run([*git, "commit", "-qm", "specs"], cwd=user, check=True)
    env = dict(os.environ, PRE_COMMIT_HOME=str(tmp_path / "pc"),
               CTRLCHECK_CACHE_DIR=str(tmp_path / "cache"))
    env.pop("PYTHONPATH", None)
    # one try-repo call (each builds its own environment): a good and a bad spec
    bad.write_text("name: bad\nplant:\n  kind: linear\n  states: [x]\n  inputs: [u]\n"
                   "  A: [[0]]\n  B: [[1]]\n  colour: red\n")
    res = subprocess.run([pre_commit, "try-repo", str(ROOT), "ctrlcheck-check-spec",
                          "--files", "specs/pendubot.yaml", "specs/bad.yaml"], cwd=user,
                         env=env, capture_output=True, text=True, timeout=1200, check=False)
    out = res.stdout + res.stderr
    assert res.returncode == 1, out[-3000:]
    assert "ctrlcheck check-spec" in out and "Failed" in out
    assert "specs/bad.yaml:8:3: plant.colour" in out
    assert "specs/pendubot.yaml: " in out and "valid" in out  # the good spec's table
    assert "error: specs/pendubot.yaml" not in out
