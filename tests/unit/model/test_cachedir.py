"""Atomic writes, stale temporary files, per-key locks and the kill test of the spec writer."""

from __future__ import annotations

import os
import random
import signal
import stat
import time
from pathlib import Path

import pytest

from ctrlcheck.model import cachedir


def test_atomic_write_keeps_mode_and_follows_symlinks(tmp_path):
    target = tmp_path / "real.yaml"
    target.write_text("old\n")
    target.chmod(0o640)
    link = tmp_path / "link.yaml"
    link.symlink_to(target)
    written = cachedir.atomic_write(link, "new\n")
    assert written == target
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert target.read_text() == "new\n"
    assert stat.S_IMODE(target.stat().st_mode) == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.yaml", "real.yaml"]


def test_new_file_gets_umask_mode(tmp_path):
    old = os.umask(0o027)
    try:
        cachedir.atomic_write(tmp_path / "a.txt", b"x")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == 0o640


def _dead_pid() -> int:
    pid = os.fork()
    if pid == 0:
        os._exit(0)
    os.waitpid(pid, 0)
    return pid


def test_temporary_files_of_dead_writers_are_removed_by_the_next_write(tmp_path):
    stale = tmp_path / f".out.json.{_dead_pid()}.abcd1234.tmp"
    stale.write_text("half")
    live = tmp_path / f".out.json.{os.getpid()}.deadbeef.tmp"  # a write in progress
    live.write_text("writing")
    other = tmp_path / f".other.json.{_dead_pid()}.abcd1234.tmp"  # another file's
    other.write_text("x")
    cachedir.atomic_write(tmp_path / "out.json", "{}")
    assert not stale.exists()
    assert live.exists() and other.exists()


def test_lock_excludes_a_second_holder(tmp_path):
    lock = tmp_path / "k.lock"
    with cachedir.key_lock(lock) as held:
        assert held
        pid = os.fork()
        if pid == 0:  # child: must not get the lock while the parent holds it
            with cachedir.key_lock(lock, timeout=0.2) as held2:
                os._exit(0 if not held2 else 1)
        _, status = os.waitpid(pid, 0)
        assert os.WEXITSTATUS(status) == 0
    with cachedir.key_lock(lock, timeout=0.2) as held3:
        assert held3


SPEC_A = """name: kill-test
parameters: {m: 1.0, l: 0.5}
plant:
  kind: lagrangian
  coordinates: [th]
  kinetic: m*l**2*th_dot**2/2
  inputs: {th: tau}
controllers:
  pd: {kind: pd, Kp: [1.0], Kv: [0.5], gravity_compensation: false}
"""


@pytest.mark.slow
def test_sigkill_during_spec_writes_never_leaves_a_corrupt_spec(tmp_path):
    """50 seeded rounds: a forked writer replaces the spec again and again with `tune
    --write`'s write function (validate, atomic write); it is SIGKILLed at a random moment.
    The spec is always exactly the old or a new text, and it loads; temporary files of the
    killed writers are gone after the next write."""
    from ctrlcheck.cli.spec_edit import write_spec_text
    from ctrlcheck.spec import load_spec, load_spec_text

    spec_path = tmp_path / "kill-test.yaml"
    spec_path.write_text(SPEC_A)
    spec_path.chmod(0o600)
    texts = {SPEC_A} | {SPEC_A.replace("Kp: [1.0]", f"Kp: [{k}.5]") for k in range(4)}
    rng = random.Random(11)
    for _ in range(50):
        r, w = os.pipe()
        pid = os.fork()
        if pid == 0:  # the writer
            os.close(r)
            spec = load_spec(spec_path)
            os.write(w, b"x")
            k = 0
            while True:
                write_spec_text(spec, SPEC_A.replace("Kp: [1.0]", f"Kp: [{k % 4}.5]"))
                k += 1
        os.close(w)
        os.read(r, 1)  # the writer is running
        os.close(r)
        time.sleep(rng.uniform(0.0, 0.05))
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        text = spec_path.read_text()
        assert text in texts
        load_spec_text(text, path=spec_path)
        assert stat.S_IMODE(spec_path.stat().st_mode) == 0o600
    write_spec_text(load_spec(spec_path), SPEC_A)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["kill-test.yaml"]


@pytest.mark.parametrize("mode", [0o775, 0o757])
def test_code_dir_refuses_group_or_world_writable(tmp_path, mode, monkeypatch):
    d = tmp_path / "sim"
    d.mkdir()
    d.chmod(mode)
    cachedir._WARNED.clear()
    assert cachedir.code_dir(d) is None
    d.chmod(0o755)
    assert cachedir.code_dir(d) == d
    assert stat.S_IMODE(d.stat().st_mode) == 0o700  # tightened: it holds code
    bad = tmp_path / "numba"
    bad.mkdir()
    bad.chmod(0o777)
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(bad))
    assert cachedir.code_dir(d) is None  # numba's pickled index must be private too


def test_code_dir_refuses_a_folder_of_another_user(tmp_path):
    if os.getuid() != 0:
        pytest.skip("changing a folder's owner needs root")
    d = tmp_path / "sim"
    d.mkdir(mode=0o700)
    os.chown(d, 65534, 65534)
    cachedir._WARNED.clear()
    assert cachedir.code_dir(d) is None
    assert not Path(d).is_symlink()
