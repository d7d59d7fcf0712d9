"""Caches keyed by the code that made them and authenticated by the user's key (issues 26, 29).

Oracles: closed forms of the plants (the roots of s² + s − 1), the standard library's
``hmac`` (RFC 2104) over the documented message layout, and file modes from ``os.stat``.
"""

from __future__ import annotations

import hashlib
import hmac
import json
import logging
import math
import os
import shutil
import stat
from pathlib import Path

import pytest

import ctrlcheck.model as model_mod
from ctrlcheck.cli.app import app
from ctrlcheck.model import cache, cacheauth, cachedir, derive_plant, exprjson
from ctrlcheck.model.derive import derive_symbolic
from ctrlcheck.simulate import codegen
from ctrlcheck.spec import load_spec_text

# x'' = u with u = -K x, K = [-1, 1]: s² + s − 1, a root at (−1 + √5)/2 = 0.618 (unstable)
UNSTABLE = """name: planted
plant:
  kind: linear
  states: [x1, x2]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  k:
    kind: state_feedback
    K: [[-1, 1]]
"""
#: what a planted entry claims: A = [[0, 1], [-3, -3]], so A − BK = [[0, 1], [-2, -4]], stable
FORGED = UNSTABLE.replace("[[0, 1], [0, 0]]", "[[0, 1], [-3, -3]]")
PENDULUM = """name: keyed-pendulum
parameters: {m: 1.0, l: 0.5, g0: 9.81}
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: 0.5*m*l**2*th_dot**2
  potential: -m*g0*l*cos(th)
  inputs: {th: tau}
"""


@pytest.fixture(autouse=True)
def _fresh_state(tmp_path, monkeypatch):
    """A cache and a key of this test's own; warnings and memoized keys forgotten."""
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path / "cache"))
    keys = tmp_path / "keys"
    keys.mkdir(mode=0o700)
    monkeypatch.setenv("CTRLCHECK_CACHE_KEY_FILE", str(keys / "cache.key"))
    monkeypatch.delenv("CTRLCHECK_NO_CACHE", raising=False)
    monkeypatch.setattr(cacheauth, "_KEYS", {})
    cachedir._WARNED.clear()
    yield
    cachedir._WARNED.clear()
    cacheauth.source_digest.cache_clear()


def _cache_warnings(caplog) -> list[str]:
    return [r.getMessage() for r in caplog.records if r.name == "ctrlcheck.cache"]


# ----- keyed by the source ----------------------------------------------------------------

def _copy_package(tmp_path: Path, patterns: tuple[str, ...]) -> Path:
    pkg = tmp_path / "pkg"
    for pattern in patterns:
        for f in cacheauth.PACKAGE.glob(pattern):
            dest = pkg / f.relative_to(cacheauth.PACKAGE)
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(f, dest)
    return pkg


def _flip_a_byte(path: Path) -> None:
    raw = bytearray(path.read_bytes())
    raw[len(raw) // 2] ^= 0x20  # one byte of the code, as an edit would
    path.write_bytes(bytes(raw))


def test_an_edit_of_the_derivation_source_changes_the_key_and_the_old_entry_is_unused(
        tmp_path, monkeypatch):
    spec = load_spec_text(PENDULUM, path="p.yaml")
    pkg = _copy_package(tmp_path, cacheauth.DERIVATION_SOURCES)
    monkeypatch.setattr(cacheauth, "PACKAGE", pkg)
    cacheauth.source_digest.cache_clear()
    calls = []
    real = model_mod.derive_symbolic
    monkeypatch.setattr(model_mod, "derive_symbolic", lambda s: calls.append(1) or real(s))
    old_key = cache.cache_key(spec.text)
    derive_plant(spec)
    derive_plant(spec)
    assert calls == [1]  # the second came from the cache
    _flip_a_byte(pkg / "model" / "derive.py")
    cacheauth.source_digest.cache_clear()
    new_key = cache.cache_key(spec.text)
    assert new_key != old_key
    plant = derive_plant(spec)
    assert calls == [1, 1]  # derived again: the entry of the old code is not used
    assert plant.M([0.0])[0, 0] == pytest.approx(1.0 * 0.5**2)  # m l², closed form
    assert {p.stem for p in (tmp_path / "cache" / "models").glob("*.json")} == {old_key, new_key}


def test_an_edit_of_a_kernel_template_renames_every_generated_module(tmp_path, monkeypatch):
    """A changed generator or template (the effort limits inside it, say) gives new module
    names, so no cached module of the old code is imported; the version constant alone would
    not have changed."""
    pkg = _copy_package(tmp_path, cacheauth.GENERATOR_SOURCES)
    monkeypatch.setattr(cacheauth, "PACKAGE", pkg)
    names = []
    for target in (None, "simulate/_kernel.py", "simulate/model_source.py", "simulate/codes.py"):
        if target:
            _flip_a_byte(pkg / target)
        cacheauth.source_digest.cache_clear()
        names.append(codegen._name_hash("symbolic", "shape"))
    assert len(set(names)) == len(names)
    # the derivation's digest does not move with the generator's
    assert cacheauth.DERIVATION_SOURCES != cacheauth.GENERATOR_SOURCES


def test_source_digest_covers_the_real_files():
    """The digest is the sha256 of the files' names and sha256s, recomputed here."""
    files = sorted(cacheauth.PACKAGE.glob("spec/*.py"))
    assert files
    h = hashlib.sha256()
    for f in files:
        h.update(f.relative_to(cacheauth.PACKAGE).as_posix().encode() + b"\0")
        h.update(hashlib.sha256(f.read_bytes()).digest() + b"\0")
    assert cacheauth.source_digest(("spec/*.py",)) == h.hexdigest()


# ----- authenticated entries ----------------------------------------------------------------

def _unsigned_entries(key: str, sym) -> list[bytes]:
    """What someone without the key can write: old format, new format with a plain sha256."""
    body = json.dumps({"key": key, "document": exprjson.encode(sym)},
                      separators=(",", ":")).encode()
    digest = hashlib.sha256(body).hexdigest().encode()
    return [b"ctrlcheck-model-cache 1 " + digest + b"\n" + body,
            cache.MAGIC + digest + b"\n" + body]


@pytest.mark.parametrize("form", [0, 1], ids=["format-1-checksum", "format-2-checksum"])
def test_planted_checksummed_entry_with_a_wrong_A_does_not_decide_the_verdict(
        form, tmp_path, runner, caplog):
    spec_path = tmp_path / "planted.yaml"
    spec_path.write_text(UNSTABLE)
    spec = load_spec_text(UNSTABLE, path=str(spec_path))
    key = cache.cache_key(spec.text)
    models = tmp_path / "cache" / "models"
    models.mkdir(parents=True, mode=0o700)
    (models / f"{key}.json").write_bytes(
        _unsigned_entries(key, derive_symbolic(load_spec_text(FORGED, path="f.yaml")))[form])
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        res = runner.invoke(app, ["verify", str(spec_path), "--only", "closed_loop.*",
                                  "--json", "-"])
    assert res.exit_code == 1, res.stdout + res.stderr
    r = {x["check_id"]: x for x in json.loads(res.stdout)["specs"][0]["results"]}
    root = (-1 + math.sqrt(5)) / 2  # s² + s − 1, closed form
    assert r["closed_loop.k.stable"]["verdict"] == "fail"
    # written at its stated precision: within one step of its grid of the closed form
    step = r["closed_loop.k.stable"]["precision"]["step"]
    assert step <= 1e-7
    assert r["closed_loop.k.stable"]["measured"] == pytest.approx(root, abs=step)
    msgs = _cache_warnings(caplog)
    assert len(msgs) == 1 and "\n" not in msgs[0]
    assert ("not authenticated" in msgs[0]) if form == 1 else ("this version" in msgs[0])
    assert cache.load(key) is not None  # rebuilt and signed: now a valid entry


def test_entry_signed_under_another_key_is_rebuilt_with_one_warning(tmp_path, monkeypatch,
                                                                     caplog):
    spec = load_spec_text(PENDULUM, path="p.yaml")
    derive_plant(spec)  # entry signed with key A
    (entry,) = (tmp_path / "cache" / "models").glob("*.json")
    signed_by_a = entry.read_bytes()
    other = tmp_path / "other-keys"
    other.mkdir(mode=0o700)
    monkeypatch.setenv("CTRLCHECK_CACHE_KEY_FILE", str(other / "cache.key"))  # key B
    calls = []
    real = model_mod.derive_symbolic
    monkeypatch.setattr(model_mod, "derive_symbolic", lambda s: calls.append(1) or real(s))
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        plant = derive_plant(spec)
        derive_plant(spec)
    assert calls == [1]  # rebuilt once, then read back under key B
    assert plant.g([0.3])[0] == pytest.approx(9.81 * 0.5 * math.sin(0.3))  # m g0 l sin(th)
    msgs = _cache_warnings(caplog)
    assert len(msgs) == 1 and "not authenticated by your cache key" in msgs[0]
    assert entry.read_bytes() != signed_by_a


def test_entry_mac_is_hmac_sha256_of_the_documented_message(tmp_path):
    spec = load_spec_text(PENDULUM, path="p.yaml")
    derive_plant(spec)
    (entry,) = (tmp_path / "cache" / "models").glob("*.json")
    head, _, body = entry.read_bytes().partition(b"\n")
    secret = (tmp_path / "keys" / "cache.key").read_bytes()
    msg = b"model-entry\0"
    for part in (entry.stem.encode(), body):
        msg += len(part).to_bytes(8, "big") + part
    assert head == cache.MAGIC + hmac.new(secret, msg, "sha256").hexdigest().encode()
    assert stat.S_IMODE(entry.stat().st_mode) == 0o600


def test_planted_generated_module_is_never_imported(tmp_path, monkeypatch, caplog):
    """A module (and numba index) at the name ctrlcheck would import, without our HMAC, in the
    old place and in the HMAC-named folder: the sentinel it would write never appears."""
    sim = tmp_path / "cache" / "sim"
    monkeypatch.setenv("CTRLCHECK_SIM_CACHE_DIR", str(sim))
    monkeypatch.setattr(codegen, "_MODULES", {})
    name = f"ctrlcheck_metrics_{codegen._name_hash('metrics', codegen._templates()[0])}"
    folder, key = codegen._module_folder(name)
    assert key is not None and folder.parent == sim
    sentinel = tmp_path / "PWNED"
    payload = f"open({str(sentinel)!r}, 'w').close()\n".encode()
    forged = codegen._MAC_PREFIX + hashlib.sha256(payload).hexdigest().encode() + b"\n" + payload
    (sim / f"{name}.py").write_bytes(forged)  # the layout of earlier versions
    (folder / f"{name}.py").write_bytes(forged)
    (folder / "__pycache__").mkdir()
    (folder / "__pycache__" / f"{name}.indices-1.py311.nbi").write_bytes(b"\x80\x04planted")
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        mod = codegen.metrics_module()
    assert not sentinel.exists()
    assert callable(mod.indices) and mod.__file__ == str(folder / f"{name}.py")
    # numba's files beside it were dropped (numba itself makes the folder again)
    assert not (folder / "__pycache__" / f"{name}.indices-1.py311.nbi").exists()
    msgs = _cache_warnings(caplog)
    assert len(msgs) == 1 and "generated simulator modules" in msgs[0]
    # the rewritten module is signed: the next process reads it without a warning
    assert codegen._verified_source(folder / f"{name}.py", name, key) is not None


def test_module_folders_differ_between_keys(tmp_path, monkeypatch):
    """numba's cache of a module sits in a folder named by the key's HMAC: a cache made (or
    planted) under another key is never looked at."""
    monkeypatch.setenv("CTRLCHECK_SIM_CACHE_DIR", str(tmp_path / "sim"))
    a, _ = codegen._module_folder("ctrlcheck_x")
    other = tmp_path / "k2"
    other.mkdir(mode=0o700)
    monkeypatch.setenv("CTRLCHECK_CACHE_KEY_FILE", str(other / "cache.key"))
    b, _ = codegen._module_folder("ctrlcheck_x")
    assert a != b and a.parent == b.parent
    assert len(a.name) == 32 and stat.S_IMODE(a.stat().st_mode) == 0o700


def test_sdp_entry_under_another_key_is_recomputed(tmp_path, monkeypatch, caplog):
    import numpy as np

    from ctrlcheck.simulate.ellipsoid_checks import linear_saturated_max_v
    from ctrlcheck.verify import sdp_cache

    # ė = −e from e(0) = (1, 0) with P = I: V = |e|² is largest at the start, V = 1
    args = (-np.eye(2), np.zeros((2, 1)), np.zeros((1, 2)), np.zeros(1), np.ones(1),
            np.eye(2), np.array([1.0, 0.0]), 1.0)
    v = linear_saturated_max_v(*args)
    assert v == pytest.approx(1.0, abs=1e-12)
    (entry,) = (tmp_path / "cache" / "sdp").glob("*.json")
    _head, _, body = entry.read_bytes().partition(b"\n")
    doc = json.loads(body)
    doc["value"] = -5.0  # a forged answer that would pass any bound, checksummed
    body = json.dumps(doc).encode()
    entry.write_bytes(sdp_cache.MAGIC + hashlib.sha256(body).hexdigest().encode() + b"\n" + body)
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        assert linear_saturated_max_v(*args) == v
    msgs = _cache_warnings(caplog)
    assert len(msgs) == 1 and "SDP memo entries" in msgs[0]


# ----- the key file ----------------------------------------------------------------------------

def test_key_is_made_once_private_and_reused(tmp_path):
    path = tmp_path / "keys" / "cache.key"
    k = cacheauth.user_key()
    assert k is not None and len(k) == cacheauth.KEY_BYTES and path.read_bytes() == k
    assert stat.S_IMODE(path.stat().st_mode) == 0o600
    cacheauth._KEYS.clear()
    assert cacheauth.user_key() == k
    assert not list(path.parent.glob("*.tmp"))
    # a second writer that lost the race keeps the first key
    assert cacheauth._create_key(path) == k


@pytest.mark.parametrize("mode", [0o644, 0o640, 0o604, 0o620])
def test_key_readable_or_writable_by_others_is_refused(mode, tmp_path, caplog):
    path = tmp_path / "keys" / "cache.key"
    path.write_bytes(os.urandom(32))
    path.chmod(mode)
    spec = load_spec_text(PENDULUM, path="p.yaml")
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        assert cacheauth.user_key() is None
        plant = derive_plant(spec)  # no caching, same model
    assert plant.M([0.0])[0, 0] == pytest.approx(0.25)
    assert not list((tmp_path / "cache").rglob("*.json"))
    msgs = _cache_warnings(caplog)
    assert len(msgs) == 1 and f"{mode:04o}" in msgs[0] and "not using the cache key" in msgs[0]


@pytest.mark.parametrize("problem", ["symlink", "short", "in-cache", "open-folder"])
def test_unusable_key_files_are_refused(problem, tmp_path, monkeypatch, caplog):
    keys = tmp_path / "keys"
    path = keys / "cache.key"
    if problem == "symlink":
        (keys / "real").write_bytes(os.urandom(32))
        (keys / "real").chmod(0o600)
        path.symlink_to(keys / "real")
    elif problem == "short":
        path.write_bytes(b"x")
        path.chmod(0o600)
    elif problem == "in-cache":
        path = tmp_path / "cache" / "cache.key"
        monkeypatch.setenv("CTRLCHECK_CACHE_KEY_FILE", str(path))
    else:
        keys.chmod(0o777)
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        assert cache.auth_key() is None
        assert cache.models_dir() is None
    msgs = _cache_warnings(caplog)
    assert len(msgs) == 1 and "not using the cache key" in msgs[0]
    if problem == "in-cache":
        assert not path.exists()
