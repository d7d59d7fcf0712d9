"""Report files are named after the spec file; clashing names are a usage error; the index."""

from __future__ import annotations

import textwrap

import pytest

from ctrlcheck.cli.app import app

SPEC = """
name: {name}
plant:
  kind: linear
  states: [x, v]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  pd: {{kind: state_feedback, K: [[{k}, 2]]}}
"""


def _spec(path, name, k=1):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(SPEC.format(name=name, k=k)))
    return path


def test_report_is_named_after_the_spec_file(runner, tmp_path):
    spec = _spec(tmp_path / "specs" / "arm.yaml", name="something-else")
    out = tmp_path / "reports"
    res = runner.invoke(app, ["report", str(spec), "--out", str(out)])
    assert res.exit_code == 0, res.stdout + res.stderr
    assert sorted(p.name for p in out.iterdir()) == ["arm-poles.svg", "arm.html", "arm.md"]


def test_two_specs_writing_the_same_report_are_exit_2(runner, tmp_path):
    a = _spec(tmp_path / "a" / "arm.yaml", name="arm-a")
    b = _spec(tmp_path / "b" / "arm.yaml", name="arm-b")
    out = tmp_path / "reports"
    for cmd in (["verify", str(a), str(b), "--report", str(out)],
                ["report", str(a), str(b), "--out", str(out)]):
        res = runner.invoke(app, cmd)
        assert res.exit_code == 2, res.stdout + res.stderr
        assert str(a) in res.stderr and str(b) in res.stderr
        assert "arm.html" in res.stderr
        assert not out.exists()  # refused before anything ran or was written


@pytest.mark.slow
def test_verify_report_writes_an_index(runner, tmp_path):
    good = _spec(tmp_path / "specs" / "good.yaml", name="good", k=1)
    bad = _spec(tmp_path / "specs" / "bad.yaml", name="bad", k=-1)  # A − B K unstable
    out = tmp_path / "reports"
    res = runner.invoke(app, ["verify", str(good), str(bad), "--report", str(out)])
    assert res.exit_code == 1, res.stdout + res.stderr
    index = (out / "index.html").read_text()
    assert index.count('<tr class="') == 2
    assert 'href="good.html"' in index and 'href="bad.html"' in index
    md = (out / "index.md").read_text()
    assert "**FAIL**" in md and "`closed_loop.pd.stable`" in md


TITLED = SPEC.replace("name: {name}\n", "name: {name}\ntitle: {title}\n")


@pytest.mark.slow
def test_index_shows_titles_and_is_the_same_with_one_or_two_jobs(runner, tmp_path):
    """Issue 10: with ``--jobs 2`` the records cross a process boundary without their spec;
    the index must still show each spec's ``title:`` (a spec without one shows its name),
    byte for byte what ``--jobs 1`` writes."""
    specs = tmp_path / "specs"
    specs.mkdir()
    (specs / "a.yaml").write_text(TITLED.format(name="plant-a", title="Plant A, titled", k=1))
    _spec(specs / "b.yaml", name="plant-b", k=-1)
    texts = {}
    for jobs in ("1", "2"):
        out = tmp_path / f"reports-{jobs}"
        res = runner.invoke(app, ["verify", str(specs / "a.yaml"), str(specs / "b.yaml"),
                                  "--report", str(out), "--jobs", jobs])
        assert res.exit_code == 1, res.stdout + res.stderr
        texts[jobs] = {f: (out / f).read_bytes() for f in ("index.html", "index.md")}
    assert texts["1"] == texts["2"]
    html = texts["2"]["index.html"].decode()
    md = texts["2"]["index.md"].decode()
    assert "Plant A, titled" in html and "Plant A, titled" in md
    assert "plant-b" in html and "plant-b" in md  # no title: the name
