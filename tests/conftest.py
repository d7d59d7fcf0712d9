"""Shared fixtures: caches of the test run (fresh per test unless asked for) and the CLI runner.

Cache layout of a test session (docs/cache.md, docs/testing.md):

- **Each test gets a fresh cache of its own**: an empty ``CTRLCHECK_CACHE_DIR`` (derived
  models, SDP answers), so no test sees what another one stored. A test that wants the warm
  cache of the session (derived models shared between tests) asks for `shared_cache`.
- **Compiled simulators are shared**: ``CTRLCHECK_SIM_CACHE_DIR`` is one folder per user in
  the system's temporary directory, kept between sessions (numba compiles a plant once per
  machine, not once per test: several seconds per plant), authenticated under a test-only
  cache key kept beside it (``CTRLCHECK_CACHE_KEY_FILE``, never the user's own key). The
  generated modules are named by the hash of the generator's source and signed, so a stale or
  planted module is never run. A test that needs an empty compiled-code cache and a key of
  its own asks for `fresh_sim_cache`.

Fixtures of a wider scope (module, session) run before the per-test ones, so they see the
session's caches: ``CTRLCHECK_CACHE_DIR`` of the session and the shared compiled code.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest
from typer.testing import CliRunner

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "specs"
DATA = ROOT / "tests" / "data"


def _private_dir(path: Path) -> Path:
    path.mkdir(mode=0o700, parents=True, exist_ok=True)
    if path.stat().st_uid == os.getuid():
        path.chmod(0o700)
    return path


def sim_test_dir() -> Path:
    """Folder of the test suite's compiled simulators (kept between sessions)."""
    return Path(tempfile.gettempdir()) / f"ctrlcheck-sim-test-{os.getuid()}"


def key_test_file() -> Path:
    """The test suite's cache key (outside every cache folder; kept between sessions)."""
    folder = _private_dir(Path(tempfile.gettempdir()) / f"ctrlcheck-test-key-{os.getuid()}")
    return folder / "cache.key"


@pytest.fixture(scope="session", autouse=True)
def _session_caches(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """Caches of the test run, never the user's: the session's model cache and the shared
    compiled code under the test key (assigned, not `setdefault`: an outer value is ignored)."""
    saved = {k: os.environ.get(k) for k in ("CTRLCHECK_CACHE_DIR", "CTRLCHECK_SIM_CACHE_DIR",
                                            "CTRLCHECK_CACHE_KEY_FILE")}
    shared = tmp_path_factory.mktemp("shared-cache")
    os.environ["CTRLCHECK_CACHE_DIR"] = str(shared)
    os.environ["CTRLCHECK_SIM_CACHE_DIR"] = str(sim_test_dir())
    os.environ["CTRLCHECK_CACHE_KEY_FILE"] = str(key_test_file())
    yield shared
    for k, v in saved.items():
        if v is None:
            os.environ.pop(k, None)
        else:
            os.environ[k] = v


@pytest.fixture(autouse=True)
def _fresh_cache(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory,
                 monkeypatch: pytest.MonkeyPatch) -> None:
    """An empty model and SDP cache for each test (`shared_cache` opts out)."""
    if "shared_cache" in request.fixturenames:
        return
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path_factory.mktemp("cache")))


@pytest.fixture
def shared_cache(_session_caches: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The session's warm model cache (derived models shared between the tests that ask)."""
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(_session_caches))
    return _session_caches


@pytest.fixture
def fresh_sim_cache(tmp_path_factory: pytest.TempPathFactory,
                    monkeypatch: pytest.MonkeyPatch) -> Path:
    """An empty compiled-code cache and a cache key of this test's own (returns the folder).

    Also forgets the modules this process imported already, so they are generated again.
    """
    from ctrlcheck.simulate import codegen

    root = tmp_path_factory.mktemp("sim")
    keys = _private_dir(tmp_path_factory.mktemp("key") / "k")
    monkeypatch.setenv("CTRLCHECK_SIM_CACHE_DIR", str(root / "sim"))
    monkeypatch.setenv("CTRLCHECK_CACHE_KEY_FILE", str(keys / "cache.key"))
    monkeypatch.setattr(codegen, "_MODULES", {})
    monkeypatch.setattr(codegen, "_SIMS", {})
    return root / "sim"


@pytest.fixture
def runner() -> CliRunner:
    """typer's CliRunner (stdout and stderr are separate)."""
    return CliRunner()
