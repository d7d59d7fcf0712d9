"""``ctrlcheck sweep``: the JSON contract, exit codes, files written, determinism."""

from __future__ import annotations

import json

import pytest

from ctrlcheck.cli.app import app
from tests.conftest import SPECS

KEYS = {"spec", "controller", "samples", "seed", "success_rate", "ci95", "requirements",
        "worst", "timing"}


@pytest.fixture(scope="module")
def spec_path(tmp_path_factory):
    text = (SPECS / "cart-pole.yaml").read_text()
    p = tmp_path_factory.mktemp("cli") / "cart-pole.yaml"
    p.write_text(text)
    return p


def _json(runner, *args):
    res = runner.invoke(app, ["sweep", *map(str, args), "--json"])
    assert res.exit_code in (0, 1), res.stdout + res.stderr
    return res, json.loads(res.stdout)


def _without_timing(text: str) -> str:
    doc = json.loads(text)
    doc.pop("timing")
    return json.dumps(doc, indent=2)


def test_json_contract(runner, spec_path):
    res, doc = _json(runner, spec_path, "--samples", 30, "--seed", 4)
    assert res.exit_code == 0  # every sample meets the spec's thresholds
    assert KEYS <= set(doc)
    assert doc["samples"] == 30 and doc["seed"] == 4 and doc["controller"] == "lqr"
    lo, hi = doc["ci95"]
    assert lo <= doc["success_rate"] <= hi
    for cid, r in doc["requirements"].items():
        assert cid.startswith(("simulate.lqr.", "closed_loop.lqr."))
        assert {"success_rate", "ci95"} <= set(r)
    for w in doc["worst"]:
        assert {"sample", "parameters", "check_id", "margin"} <= set(w)
        assert set(w["parameters"]) == {"mc", "mp", "l", "theta"}
    assert res.stderr == ""  # no progress bar when stderr is not a terminal


def test_same_output_for_any_chunking_and_worker_count(runner, spec_path):
    a, _ = _json(runner, spec_path, "--samples", 24, "--scheduler", "threads", "--chunk", 24,
                 "--workers", 1)
    b, _ = _json(runner, spec_path, "--samples", 24, "--scheduler", "threads", "--chunk", 5,
                 "--workers", 2)
    assert _without_timing(a.stdout) == _without_timing(b.stdout)


@pytest.mark.slow
def test_same_output_on_a_local_cluster(runner, spec_path):
    a, _ = _json(runner, spec_path, "--samples", 40, "--scheduler", "threads")
    b, doc = _json(runner, spec_path, "--samples", 40, "--scheduler", "processes",
                   "--workers", 2, "--chunk", 10)
    assert doc["timing"]["scheduler"] == "processes"
    assert _without_timing(a.stdout) == _without_timing(b.stdout)


@pytest.mark.slow
def test_failing_samples_exit_1_and_files_are_deterministic(runner, spec_path, tmp_path):
    text = spec_path.read_text().replace("simulate.lqr.peak_tilt: {max: 10",
                                         "simulate.lqr.peak_tilt: {max: 3")
    p = tmp_path / "tight.yaml"
    p.write_text(text)
    outs = []
    for k in (1, 2):
        out = tmp_path / f"out{k}"
        res = runner.invoke(app, ["sweep", str(p), "--samples", "30", "--out", str(out)])
        assert res.exit_code == 1, res.stdout + res.stderr
        assert "success rate" in res.stdout
        outs.append({f.name: f.read_bytes() for f in sorted(out.iterdir())})
    assert set(outs[0]) == {"cart-pole-lqr-sweep.csv", "cart-pole-lqr-sweep.json",
                            "cart-pole-lqr-sweep-histograms.svg",
                            "cart-pole-lqr-sweep-scatter.svg"}
    for name in outs[0]:
        if name.endswith(".json"):
            assert _without_timing(outs[0][name].decode()) == \
                _without_timing(outs[1][name].decode())
        else:
            assert outs[0][name] == outs[1][name], name
    svg = outs[0]["cart-pole-lqr-sweep-scatter.svg"].decode()
    assert "<dc:date>" not in svg
    csv = outs[0]["cart-pole-lqr-sweep.csv"].decode().splitlines()
    assert csv[0].startswith("sample,mc,mp,l,theta,simulate.lqr.completed,")
    assert len(csv) == 31
    doc = json.loads(outs[0]["cart-pole-lqr-sweep.json"])
    failed = [row for row in csv[1:] if row.endswith(",0")]
    assert len(failed) == doc["samples"] - doc["passed"] > 0


@pytest.mark.parametrize(("args", "message"), [
    (["--scheduler", "carrier-pigeon"], "--scheduler must be"),
    (["--samples", "0"], "--samples must be >= 1"),
    (["--controller", "nope"], "no controller 'nope'"),
    (["--spread", "lots"], "--spread"),
])
def test_usage_errors_exit_2(runner, spec_path, args, message):
    res = runner.invoke(app, ["sweep", str(spec_path), *args])
    assert res.exit_code == 2
    assert message in res.stderr


def test_spec_without_task_exits_2(runner, spec_path, tmp_path):
    text = spec_path.read_text()
    p = tmp_path / "no-task.yaml"
    p.write_text(text[:text.index("\ntask:")] + "\n")
    res = runner.invoke(app, ["sweep", str(p), "--samples", "5"])
    assert res.exit_code == 2, res.stdout + res.stderr
    assert "add `task:`" in res.stderr
