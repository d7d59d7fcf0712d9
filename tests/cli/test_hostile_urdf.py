"""Hostile URDF files (issue 29 item 1): exit 2 with the file (and line), bounded time and memory.

One child process, its address space capped at 2 GB, runs ``ctrlcheck check-spec`` on a spec
per input, each under a 60 s alarm: a FIFO, a symlink to /dev/zero, /dev/urandom, a
directory, an 11 MB file, a 5,000-joint chain (Pinocchio's parser overflows its stack on
it), 60,000 fixed joints (minutes in Pinocchio) and a "billion laughs" entity bomb. The
lines expected are found here by searching the generated text; the limits are the named
ones of `ctrlcheck.spec.limits`.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
from pathlib import Path

from ctrlcheck.spec import limits

ROOT = Path(__file__).parents[2]
MEMORY = 2 << 30
ALARM = 60

_DRIVER = r"""
import json, signal, sys, time, traceback
from typer.testing import CliRunner
from ctrlcheck.cli.app import app

def alarm(*_):
    raise TimeoutError()

signal.signal(signal.SIGALRM, alarm)
out = {}
for path in sys.argv[2:]:
    t0 = time.perf_counter()
    signal.alarm(int(sys.argv[1]))
    try:
        r = CliRunner().invoke(app, ["check-spec", path])
        code, err = r.exit_code, r.stderr
        if r.exc_info and not isinstance(r.exc_info[1], SystemExit):
            err += "Traceback\n" + "".join(traceback.format_exception(*r.exc_info))
    except TimeoutError:
        code, err = "timeout", ""
    finally:
        signal.alarm(0)
    out[path] = {"code": code, "stderr": err, "seconds": time.perf_counter() - t0}
print(json.dumps(out))
"""

LINK = ('<link name="l{i}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" '
        'iyy="0.01" iyz="0" izz="0.01"/></inertial></link>')
LIMIT = '<limit lower="-1" upper="1" effort="1" velocity="1"/>'


def _chain(n: int) -> str:
    parts = ['<robot name="chain">', '<link name="l0"/>']
    for i in range(1, n + 1):
        parts += [LINK.format(i=i),
                  f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/>'
                  f'<child link="l{i}"/><axis xyz="0 0 1"/>{LIMIT}</joint>']
    return "\n".join([*parts, "</robot>"])


def _fixed_star(n: int) -> str:
    parts = ['<robot name="star">', '<link name="base"/>', LINK.format(i=0),
             f'<joint name="j0" type="revolute"><parent link="base"/><child link="l0"/>{LIMIT}'
             '</joint>']
    for i in range(1, n + 1):
        parts.append(f'<link name="f{i}"/><joint name="fj{i}" type="fixed"><parent link="l0"/>'
                     f'<child link="f{i}"/></joint>')
    return "\n".join([*parts, "</robot>"])


LAUGHS = """<?xml version="1.0"?>
<!DOCTYPE robot [
  <!ENTITY a "aaaaaaaaaa">
  <!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
  <!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">
  <!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">
  <!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;">
  <!ENTITY f "&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;">
  <!ENTITY g "&f;&f;&f;&f;&f;&f;&f;&f;&f;&f;">
  <!ENTITY h "&g;&g;&g;&g;&g;&g;&g;&g;&g;&g;">
  <!ENTITY i "&h;&h;&h;&h;&h;&h;&h;&h;&h;&h;">
]>
<robot name="&i;"><link name="base"/></robot>
"""


def _nth_line(text: str, tag: str, n: int) -> int:
    """Line of the n-th (1-based) occurrence of ``tag`` in ``text``."""
    pos = -1
    for _ in range(n):
        pos = text.index(tag, pos + 1)
    return text.count("\n", 0, pos) + 1


def _inputs(tmp: Path) -> dict[str, tuple[str, list[str]]]:
    """{name: (the spec's `file:`, texts expected in the error)}."""
    fifo = tmp / "fifo.urdf"
    os.mkfifo(fifo)
    (tmp / "zero.urdf").symlink_to("/dev/zero")
    (tmp / "folder.urdf").mkdir()
    with (tmp / "huge.urdf").open("wb") as fh:  # sparse, starts like a URDF
        fh.write(b'<robot name="huge">')
        fh.truncate(limits.MAX_URDF_BYTES + 1_000_000)
    chain, star = _chain(5_000), _fixed_star(60_000)
    (tmp / "chain.urdf").write_text(chain)
    (tmp / "star.urdf").write_text(star)
    (tmp / "laughs.urdf").write_text(LAUGHS)
    # 100,001 elements in one link; 1,001 joints between two links (counted as they come)
    many = ('<robot name="many">\n<link name="a">\n'
            + "<visual/>\n" * limits.MAX_URDF_ELEMENTS + "</link>\n</robot>\n")
    (tmp / "elements.urdf").write_text(many)
    joints = ('<robot name="joints">\n<link name="a"/>\n<link name="b"/>\n'
              + "".join(f'<joint name="j{i}" type="fixed"><parent link="a"/><child link="b"/>'
                        "</joint>\n" for i in range(limits.MAX_URDF_JOINTS + 1))
              + "</robot>\n")
    (tmp / "joints.urdf").write_text(joints)
    over = limits.MAX_URDF_LINKS + 1
    # element MAX + 1 is the (MAX - 1)-th <visual/> (after <robot> and <link>)
    elem_line = _nth_line(many, "<visual/>", limits.MAX_URDF_ELEMENTS - 1)
    star_line = min(_nth_line(star, "<link ", over),
                    _nth_line(star, "<joint ", limits.MAX_URDF_JOINTS + 1))
    return {
        "fifo": (str(fifo), ["fifo.urdf", "not a regular file", "FIFO"]),
        "zero": (str(tmp / "zero.urdf"), ["zero.urdf", "character device", "/dev/zero"]),
        "urandom": ("/dev/urandom", ["/dev/urandom", "character device"]),
        "folder": (str(tmp / "folder.urdf"), ["folder.urdf", "a directory"]),
        "huge": (str(tmp / "huge.urdf"), ["huge.urdf", "MAX_URDF_BYTES"]),
        "chain": (str(tmp / "chain.urdf"),
                  [f"chain.urdf:{_nth_line(chain, '<link ', over)}:", "MAX_URDF_LINKS"]),
        "star": (str(tmp / "star.urdf"), [f"star.urdf:{star_line}:", "MAX_URDF_"]),
        "laughs": (str(tmp / "laughs.urdf"), ["laughs.urdf:2:", "<!DOCTYPE>"]),
        "elements": (str(tmp / "elements.urdf"),
                     [f"elements.urdf:{elem_line}:", "MAX_URDF_ELEMENTS"]),
        "joints": (str(tmp / "joints.urdf"),
                   [f"joints.urdf:{_nth_line(joints, '<joint ', limits.MAX_URDF_JOINTS + 1)}:",
                    "MAX_URDF_JOINTS"]),
    }


def _limit_child() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def test_hostile_urdf_files_exit_2_in_bounded_time_and_memory(tmp_path):
    inputs = _inputs(tmp_path)
    specs = {}
    for name, (file, _) in inputs.items():
        spec = tmp_path / f"{name}.yaml"
        spec.write_text(f"name: {name}\nplant:\n  kind: urdf\n  file: {file}\n")
        specs[name] = str(spec)
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"),
               CTRLCHECK_CACHE_DIR=str(tmp_path / "cache"))
    proc = subprocess.run([sys.executable, "-c", _DRIVER, str(ALARM), *specs.values()],
                          env=env, capture_output=True, text=True, timeout=ALARM * 10,
                          preexec_fn=_limit_child, check=False)
    assert proc.returncode == 0, proc.stderr[-3000:]
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    for name, (_, expected) in inputs.items():
        r = res[specs[name]]
        assert r["code"] == 2, (name, r)
        assert "Traceback" not in r["stderr"], (name, r["stderr"][-2000:])
        assert f"{name}.yaml:4:" in r["stderr"], (name, r["stderr"])  # the spec's `file:` line
        for text in expected:
            assert text in r["stderr"], (name, text, r["stderr"])
        assert r["seconds"] < 10, (name, r["seconds"])  # the pre-pass refuses them at once
