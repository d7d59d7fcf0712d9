"""The model cache: a second derivation is not repeated; entries are authenticated data (never
pickles) read through a whitelist; damaged, foreign and untrusted entries are ignored."""

from __future__ import annotations

import hashlib
import json
import logging
import math
import os
import pickle
from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import ctrlcheck.model as model_mod
from ctrlcheck.model import cache, cachedir, derive_plant, exprjson
from ctrlcheck.model.derive import derive_symbolic
from ctrlcheck.spec import load_spec, load_spec_text
from tests.conftest import DATA, SPECS

SPEC = """
name: cached-pendulum
parameters: {m: 1.0, l: 0.5, g0: 9.81}
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: 0.5*m*l**2*th_dot**2
  potential: -m*g0*l*cos(th)
  inputs: {th: tau}
"""


@pytest.mark.slow
def test_second_derivation_comes_from_the_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    spec = load_spec_text(SPEC, path="cached-pendulum.yaml")
    first = derive_plant(spec)
    assert list((tmp_path / "models").glob("*.json"))

    def boom(_spec):  # pragma: no cover - must not be called
        raise AssertionError("derived again although the cache holds the model")

    monkeypatch.setattr(model_mod, "derive_symbolic", boom)
    second = derive_plant(spec)
    # pendulum hanging at th = 0: g(th) = m g0 l sin(th), M = m l^2
    assert second.M([0.3])[0, 0] == pytest.approx(1.0 * 0.5**2)
    assert second.g([0.3])[0] == pytest.approx(9.81 * 0.5 * 0.29552020666133955)
    assert first.M([0.3])[0, 0] == second.M([0.3])[0, 0]


def test_changed_spec_is_derived_again(tmp_path, monkeypatch):
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    derive_plant(load_spec_text(SPEC, path="a.yaml"))
    other = load_spec_text(SPEC.replace("l: 0.5", "l: 0.25"), path="a.yaml")
    assert derive_plant(other).M([0.0])[0, 0] == pytest.approx(0.25**2)
    assert len(list((tmp_path / "models").glob("*.json"))) == 2


# ----- data-only cache (issue 11) ---------------------------------------------------------

BUNDLED = sorted(SPECS.glob("*.yaml")) + sorted((DATA / "specs" / "good").glob("*.yaml"))


def _same(a, b) -> bool:
    """Structural equality of two derived models: every field's srepr (exact trees)."""
    for f in fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if sp.srepr(x) != sp.srepr(y):
            return False
    return True


@pytest.fixture(autouse=True)
def _fresh_warnings():
    cachedir._WARNED.clear()
    yield
    cachedir._WARNED.clear()


@pytest.mark.slow
@pytest.mark.parametrize("path", BUNDLED, ids=[p.name for p in BUNDLED])
def test_every_bundled_model_round_trips_exactly(path):
    """Stored and read back, each bundled spec's model has the same trees (equal srepr)."""
    spec = load_spec(path)
    sym = derive_symbolic(spec)
    key = cache.cache_key(spec.text)
    back = cache._parse(cache.serialize(key, sym), key)
    assert type(back) is type(sym)
    assert _same(sym, back)


def test_round_trip_keeps_assumptions_and_shared_nodes():
    x = sp.Symbol("x", real=True)
    y = sp.Symbol("y", positive=True)
    e = sp.sin(x) ** 2 + sp.Rational(-3, 7) * sp.atan2(y, x) + sp.Float(0.1) * sp.exp(x) * sp.pi
    enc = exprjson._Encoder()
    i = enc.expr(e + e * x)
    dec = exprjson._Decoder(json.loads(json.dumps(enc.nodes)))
    back = dec.expr(i)
    assert sp.srepr(back) == sp.srepr(e + e * x)
    assert back.free_symbols == {x, y}  # same assumptions, so the same symbols
    # the subtree e is stored once although it occurs twice
    assert sum(1 for n in enc.nodes if n[0] == "atan2") == 1


@pytest.mark.parametrize("node", [
    ["__import__", 0], ["Symbol", "x", {"__class__": True}], ["Integer", "1" * 5000],
    ["Integer", "0x10"], ["Float", "nan"], ["Add", 0, 5], ["Pow", 0], ["Function", "os"],
    ["Symbol", "x", {"real": "yes"}], "Integer",
])
def test_decoder_refuses_anything_outside_the_table(node):
    with pytest.raises(exprjson.Invalid):
        exprjson._Decoder([["Integer", "1"], node])


def test_entry_is_data_with_an_hmac(tmp_path, monkeypatch):
    import hmac

    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    derive_plant(load_spec_text(SPEC, path="a.yaml"))
    (entry,) = (tmp_path / "models").glob("*.json")
    raw = entry.read_bytes()
    head, _, body = raw.partition(b"\n")
    secret = Path(os.environ["CTRLCHECK_CACHE_KEY_FILE"]).read_bytes()
    msg = b"model-entry\0" + b"".join(len(p).to_bytes(8, "big") + p
                                       for p in (entry.stem.encode(), body))
    assert head == cache.MAGIC + hmac.new(secret, msg, "sha256").hexdigest().encode()
    doc = json.loads(body)
    assert doc["document"]["format"] == "ctrlcheck-model" and doc["document"]["version"] == 1
    assert not raw.startswith(b"\x80")  # not a pickle
    assert oct(entry.stat().st_mode & 0o777) == "0o600"
    assert oct((tmp_path / "models").stat().st_mode & 0o777) == "0o700"


def _damage(kind: str, raw: bytes, key: str) -> bytes:
    _head, _, body = raw.partition(b"\n")
    if kind == "truncated":
        return raw[: len(raw) // 2]
    if kind == "flipped":
        return raw[:-10] + bytes([raw[-10] ^ 0x01]) + raw[-9:]
    if kind == "empty":
        return b""
    if kind == "binary":
        return os.urandom(300)
    if kind == "pickle":
        return pickle.dumps({"a": 1})
    if kind == "invalid-utf8":
        body = b'{"key": "' + key.encode() + b'", "document": "\xff\xfe"}'
    elif kind == "foreign":
        body = body.replace(key.encode(), b"0" * len(key))
    elif kind == "not-whitelisted":
        doc = json.loads(body)
        doc["document"]["nodes"][0] = ["eval", 0]
        body = json.dumps(doc).encode()
    return cache.MAGIC + hashlib.sha256(body).hexdigest().encode() + b"\n" + body


@pytest.mark.parametrize("kind", ["truncated", "flipped", "empty", "binary", "pickle",
                                  "invalid-utf8", "foreign", "not-whitelisted"])
def test_damaged_entry_is_ignored_with_one_warning_and_rederived(kind, tmp_path, monkeypatch,
                                                                  caplog):
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    spec = load_spec_text(SPEC, path="a.yaml")
    derive_plant(spec)
    (entry,) = (tmp_path / "models").glob("*.json")
    key = entry.stem
    entry.write_bytes(_damage(kind, entry.read_bytes(), key))
    calls = []
    real = model_mod.derive_symbolic
    monkeypatch.setattr(model_mod, "derive_symbolic", lambda s: calls.append(1) or real(s))
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        plant = derive_plant(spec)
        derive_plant(spec)  # the rewritten entry now loads
    assert plant.M([0.0])[0, 0] == pytest.approx(0.25)  # m l^2, closed form
    assert calls == [1]
    warnings = [r for r in caplog.records if r.name == "ctrlcheck.cache"]
    assert len(warnings) == 1 and "\n" not in warnings[0].getMessage()
    assert cache.load(key) is not None


def test_planted_pickle_payload_never_runs(tmp_path, monkeypatch):
    """A pickle that would create a marker file, planted under every name the cache could
    read (the old ``.pkl`` and the current ``.json``), is never executed."""
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    spec = load_spec_text(SPEC, path="a.yaml")
    key = cache.cache_key(spec.text)
    marker = tmp_path / "PWNED"

    class Payload:
        def __reduce__(self):
            return (os.system, (f"touch {marker}",))

    models = tmp_path / "models"
    models.mkdir(mode=0o700)
    blob = pickle.dumps(Payload())
    (models / f"{key}.pkl").write_bytes(blob)
    (models / f"{key}.json").write_bytes(blob)
    plant = derive_plant(spec)
    assert not marker.exists()
    assert plant.M([0.0])[0, 0] == pytest.approx(0.25)


def test_readonly_cache_folder_means_no_caching(tmp_path, monkeypatch, caplog):
    root = tmp_path / "ro"
    root.mkdir()
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(root / "sub"))
    root.chmod(0o500)
    try:
        with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
            plant = derive_plant(load_spec_text(SPEC, path="a.yaml"))
    finally:
        root.chmod(0o700)
    assert plant.M([0.0])[0, 0] == pytest.approx(0.25)
    if os.getuid() != 0:  # root writes anywhere, so the folder is then simply used
        assert not (root / "sub").exists()
        assert not caplog.records


@pytest.mark.parametrize("problem", ["group-writable", "world-writable", "other-owner"])
def test_untrusted_cache_folder_is_refused_with_one_warning(problem, tmp_path, monkeypatch,
                                                            caplog):
    root = tmp_path / "shared"
    root.mkdir(mode=0o700)
    if problem == "group-writable":
        root.chmod(0o770)
    elif problem == "world-writable":
        root.chmod(0o777)
    else:
        if os.getuid() != 0:
            pytest.skip("changing a folder's owner needs root")
        os.chown(root, 65534, 65534)
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(root))
    spec = load_spec_text(SPEC, path="a.yaml")
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        derive_plant(spec)
        derive_plant(spec)
    assert not (root / "models").exists()
    msgs = [r.getMessage() for r in caplog.records if r.name == "ctrlcheck.cache"]
    assert len(msgs) == 1 and "not using the cache folder" in msgs[0]


def test_model_cache_inside_a_world_writable_parent_is_refused(tmp_path, monkeypatch):
    parent = tmp_path / "open"
    parent.mkdir()
    parent.chmod(0o777)  # no sticky bit: anyone could rename our folder away
    assert cachedir.trusted_dir(parent / "cache") is None
    parent.chmod(0o1777)  # like /tmp
    assert cachedir.trusted_dir(parent / "cache2") == parent / "cache2"


_WORKER = r"""
import sys, os, json, fcntl
import ctrlcheck.model as m
from ctrlcheck.spec import load_spec
log = sys.argv[2]
real = m.derive_symbolic
def counted(spec):
    with open(log, "a") as fh:
        fh.write(f"{os.getpid()}\n")
    return real(spec)
m.derive_symbolic = counted
plant = m.derive_plant(load_spec(sys.argv[1]))
print(json.dumps(plant.M([0.3, -0.2]).tolist()))
"""


@pytest.mark.slow
def test_four_processes_derive_once_and_agree(tmp_path):
    """Four processes on an empty cache: one derivation (the others wait on the key's lock
    and read its entry), identical models, one consistent entry, no temporary files."""
    import subprocess
    import sys

    env = dict(os.environ, CTRLCHECK_CACHE_DIR=str(tmp_path / "cache"),
               PYTHONPATH=str(Path(__file__).resolve().parents[3] / "src"))
    env.pop("CTRLCHECK_NO_CACHE", None)
    log = tmp_path / "derivations.log"
    spec = SPECS / "planar-2dof-arm.yaml"
    procs = [subprocess.Popen([sys.executable, "-c", _WORKER, str(spec), str(log)], env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(4)]
    outs = [p.communicate(timeout=600) for p in procs]
    assert all(p.returncode == 0 for p in procs), [o[1] for o in outs]
    assert len({o[0] for o in outs}) == 1
    assert len(log.read_text().split()) == 1
    models = tmp_path / "cache" / "models"
    entries = list(models.glob("*.json"))
    assert len(entries) == 1
    assert not list(models.glob(".*.tmp"))
    key = entries[0].stem
    assert cache.load(key, models) is not None
    # M of the Pelican arm at q = (0.3, -0.2), Pérez Méndez 2022, eq. (2.125), in closed form
    q2 = -0.2
    m1, m2, l1, lc1, lc2, I1, I2 = 6.5225, 2.0458, 0.26, 0.0983, 0.0229, 0.1213, 0.0116
    M11 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * math.cos(q2)) + I1 + I2
    M12 = m2 * (lc2**2 + l1 * lc2 * math.cos(q2)) + I2
    M22 = m2 * lc2**2 + I2
    got = json.loads(outs[0][0])
    np.testing.assert_allclose(got, [[M11, M12], [M12, M22]], rtol=1e-9)


def test_unreadable_entry_is_ignored_with_one_warning(tmp_path, monkeypatch, caplog):
    """Another user's entry we may not read (simulated: root reads every file)."""
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    spec = load_spec_text(SPEC, path="a.yaml")
    derive_plant(spec)
    (entry,) = (tmp_path / "models").glob("*.json")
    real_open = Path.open

    def deny(self, *a, **k):
        if self == entry:
            raise PermissionError(13, "Permission denied", str(self))
        return real_open(self, *a, **k)

    monkeypatch.setattr(Path, "open", deny)
    with caplog.at_level(logging.WARNING, logger="ctrlcheck.cache"):
        plant = derive_plant(spec)
    assert plant.M([0.0])[0, 0] == pytest.approx(0.25)
    msgs = [r.getMessage() for r in caplog.records if r.name == "ctrlcheck.cache"]
    assert len(msgs) == 1 and "cannot read" in msgs[0]


def test_legacy_pickles_are_removed_not_read(tmp_path, monkeypatch):
    monkeypatch.setenv("CTRLCHECK_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(cache, "_CLEANED", set())
    models = tmp_path / "models"
    models.mkdir(mode=0o700)
    (models / "0123.pkl").write_bytes(pickle.dumps(1))
    derive_plant(load_spec_text(SPEC, path="a.yaml"))
    assert not (models / "0123.pkl").exists()


_VOLATILE = {"command", "timing", "duration_s", "elapsed", "simulate_s", "solve_time", "total_time",
             "construction_time", "linearization_time"}


def _strip(x):
    """A verify JSON record without wall-clock times and the command line."""
    if isinstance(x, dict):
        return {k: _strip(v) for k, v in x.items() if k not in _VOLATILE}
    if isinstance(x, list):
        return [_strip(v) for v in x]
    return x


@pytest.mark.slow
def test_four_verify_processes_on_an_empty_cache_agree(tmp_path):
    """Four `ctrlcheck verify --json` at once on one empty cache: identical results (all but
    wall-clock times), one model entry, one compiled module, no temporary files left."""
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[3]
    env = dict(os.environ, CTRLCHECK_CACHE_DIR=str(tmp_path / "cache"),
               PYTHONPATH=str(root / "src"))
    env.pop("CTRLCHECK_NO_CACHE", None)
    env.pop("CTRLCHECK_SIM_CACHE_DIR", None)
    spec = SPECS / "pendulum-1dof.yaml"
    code = "from ctrlcheck.cli.app import main; main()"
    procs = [subprocess.Popen([sys.executable, "-c", code, "verify", str(spec), "--json",
                               str(tmp_path / f"out{i}.json")], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
             for i in range(4)]
    errs = [p.communicate(timeout=1200)[1] for p in procs]
    assert all(p.returncode == 0 for p in procs), errs
    assert all("warning" not in e for e in errs), errs
    outs = [_strip(json.loads((tmp_path / f"out{i}.json").read_text())) for i in range(4)]
    assert all(o == outs[0] for o in outs[1:])
    cache_root = tmp_path / "cache"
    assert len(list((cache_root / "models").glob("*.json"))) == 1
    assert len(list((cache_root / "sim").rglob("ctrlcheck_sim_*.py"))) == 1
    assert not list(cache_root.rglob("*.tmp"))
    entry = next((cache_root / "models").glob("*.json"))
    assert cache.load(entry.stem, cache_root / "models") is not None
