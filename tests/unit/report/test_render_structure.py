"""Reports rendered to disk and read back without a browser: structure, ids, labels, links.

Four runs, written with the CLI's own writer (`write_reports`, `write_index`) into a
temporary folder, as ``ctrlcheck report`` does:

* ``specs/acrobot.yaml`` (LQR, all checks pass; pole map and invariant-ellipsoid slice),
* ``specs/spherical-pendulum-paper-linear.yaml`` (linear plant; every check a documented
  failure, so the banner says PASS with 12 documented failures),
* ``specs/pendulum-1dof.yaml`` restricted to the model, linearization and simulation checks
  (three simulated closed loops, one trajectory figure each),
* a double integrator x'' = u with u = −K x, K = [−1, 2]: A − B K = [[0, 1], [1, −2]] has
  the eigenvalue −1 + √2 > 0, so ``closed_loop.k.stable`` must fail (exit code 1).

Oracles: the HTML's tags balance (void elements excepted) and every SVG parses as XML;
axis units follow from the specs (a revolute coordinate is in rad, its effort in N m, the
limit is the spec's 15 N m); banner counts are recounted from the JSON document's
results; the failing check follows from the closed form above; a second run from scratch
must write the same bytes.
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from pathlib import Path

import pytest

from ctrlcheck.cli.commands.report import write_index, write_reports
from ctrlcheck.pipeline import RunOptions, run
from ctrlcheck.report.documents import json_document
from tests.conftest import ROOT

SVG = "{http://www.w3.org/2000/svg}"
VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
        "track", "wbr"}
FAILING = """\
name: failing-double-integrator
plant:
  kind: linear
  states: [x, v]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  k: {kind: state_feedback, K: [[-1, 2]]}
"""
RUNS = {  # stem -> (spec path relative to the working folder, checks run)
    "acrobot": ("specs/acrobot.yaml", ()),
    "spherical-pendulum-paper-linear": ("specs/spherical-pendulum-paper-linear.yaml", ()),
    "pendulum-1dof": ("specs/pendulum-1dof.yaml", ("model.*", "linear.*", "simulate.*")),
    "failing": ("failing.yaml", ()),
}
#: ISO dates / clock times: a report carries neither (no field of it is a timestamp)
_STAMP = re.compile(r"\b(19|20)\d\d-[01]\d-[0-3]\d\b|\b[0-2]\d:[0-5]\d:[0-5]\d\b")
_ABS = re.compile(r"(?<![\w.~-])(/(tmp|home|work|usr|root|var|Users|private)/|[A-Za-z]:\\)")


def _render_all(work: Path, out: Path, runs: dict[str, tuple[str, tuple[str, ...]]] = RUNS
                ) -> dict[str, object]:
    """Run every spec of ``runs`` from ``work`` and write the reports and the index to ``out``."""
    (work / "failing.yaml").write_text(FAILING)
    (work / "specs").mkdir(exist_ok=True)
    for rel, _ in runs.values():
        if rel.startswith("specs/"):
            (work / rel).write_bytes((ROOT / rel).read_bytes())
    cwd = Path.cwd()
    os.chdir(work)
    try:
        records = {}
        for stem, (rel, only) in runs.items():
            rec = run(Path(rel), RunOptions(only=only, command=f"ctrlcheck report {rel}"))
            write_reports(rec, out, formats=("html", "md"))
            records[stem] = rec
        write_index(list(records.values()), out)
    finally:
        os.chdir(cwd)
    return records


#: four runs, each twice, about 5 s of CPU: the tests using it are marked slow, and
#: `test_small_report_structure` (below) keeps a one-spec version in `make test-fast`
@pytest.fixture(scope="module")
def rendered(tmp_path_factory: pytest.TempPathFactory):
    """(records, output folder, folder of a second run from scratch)."""
    sim = str(Path(tempfile.gettempdir()) / f"ctrlcheck-sim-test-{os.getuid()}")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CTRLCHECK_SIM_CACHE_DIR", os.environ.get("CTRLCHECK_SIM_CACHE_DIR", sim))
        work = tmp_path_factory.mktemp("work")
        out = tmp_path_factory.mktemp("reports")
        records = _render_all(work, out)
        work2 = tmp_path_factory.mktemp("work-again")
        out2 = tmp_path_factory.mktemp("reports-again")
        _render_all(work2, out2)
    return records, out, out2


class _Balance(HTMLParser):
    """Every non-void element closed, in order; every id, internal href and url(#) recorded."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.errors: list[str] = []
        self.ids: list[str] = []
        self.refs: list[str] = []
        self.links: list[str] = []

    def _attrs(self, attrs: list[tuple[str, str | None]]) -> None:
        for k, v in attrs:
            if v is None:
                continue
            if k == "id":
                self.ids.append(v)
            if k in ("href", "xlink:href", "src"):
                (self.refs if v.startswith("#") else self.links).append(v)
            self.refs += ["#" + m for m in re.findall(r"url\(#([^)]+)\)", v)]

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self._attrs(attrs)
        if tag not in VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self._attrs(attrs)

    def handle_endtag(self, tag: str) -> None:
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes <{self.stack[-1] if self.stack else None}> "
                               f"at line {self.getpos()[0]}")
            if tag in self.stack:
                while self.stack.pop() != tag:
                    pass
        else:
            self.stack.pop()


def _parse_html(text: str) -> _Balance:
    p = _Balance()
    p.feed(text)
    p.close()
    return p


def _svg_texts(svg: str) -> list[str]:
    root = ET.fromstring(svg)
    assert root.tag == SVG + "svg"
    return [t.text or "" for t in root.iter(SVG + "text")]


def _inline_svgs(html: str) -> list[str]:
    return re.findall(r"<svg\b.*?</svg>", html, flags=re.S)


def _files(out: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(out.iterdir())}


@pytest.mark.slow
def test_every_report_and_figure_file_is_written(rendered) -> None:
    records, out, _ = rendered
    names = set(_files(out))
    assert {"index.html", "index.md"} <= names
    for stem in RUNS:
        assert {f"{stem}.html", f"{stem}.md"} <= names
    assert {"acrobot-poles.svg", "acrobot-ellipsoid.svg", "failing-poles.svg"} <= names
    # one trajectory figure per controller of the pendulum (pd, pid, pid_no_gravity)
    assert {f"pendulum-1dof-sim{k}.svg" for k in (1, 2, 3)} <= names
    assert records["failing"].exit_code == 1


@pytest.mark.slow
@pytest.mark.parametrize("stem", list(RUNS))
def test_html_is_well_formed_and_ids_are_unique(rendered, stem: str) -> None:
    _, out, _ = rendered
    html = (out / f"{stem}.html").read_text(encoding="utf-8")
    assert html.startswith("<!DOCTYPE html>")
    p = _parse_html(html)
    assert p.errors == [] and p.stack == [], (p.errors, p.stack)
    dup = sorted({i for i in p.ids if p.ids.count(i) > 1})
    assert dup == [], dup  # ids unique across the page, the inline figures' included
    missing = sorted({r for r in p.refs if r[1:] not in set(p.ids)})
    assert missing == [], missing  # every #anchor and url(#...) points at an element
    svgs = _inline_svgs(html)
    assert svgs, "no inline figure"
    for svg in svgs:
        _svg_texts(svg)  # each inline figure is well-formed XML
    assert "<script" not in html and "http://" not in html.split("<body>", 1)[0]


@pytest.mark.slow
def test_standalone_svg_files_are_well_formed(rendered) -> None:
    _, out, _ = rendered
    svgs = sorted(out.glob("*.svg"))
    assert len(svgs) >= 6
    for f in svgs:
        texts = _svg_texts(f.read_text(encoding="utf-8"))
        assert texts, f.name  # text kept as text (svg.fonttype none): labels are searchable


@pytest.mark.slow
def test_axis_labels_carry_the_units_of_the_spec(rendered) -> None:
    _, out, _ = rendered
    poles = _svg_texts((out / "acrobot-poles.svg").read_text(encoding="utf-8"))
    assert "Re λ (1/s)" in poles and "Im λ (rad/s)" in poles
    for k in (1, 2, 3):
        texts = _svg_texts((out / f"pendulum-1dof-sim{k}.svg").read_text(encoding="utf-8"))
        # the pendulum's one coordinate is an angle, its input a torque limited to 15 N m
        for label in ("t (s)", "position (rad)", "velocity (rad/s)", "input (N m)",
                      "q1 (rad)", "tau1 (N m)", "tau1 limit ±15 N m"):
            assert label in texts, (k, label)
    ell = _svg_texts((out / "acrobot-ellipsoid.svg").read_text(encoding="utf-8"))
    labelled = [t for t in ell if re.fullmatch(r"\S+ \((rad|rad/s|m|m/s)\)", t)]
    assert len(labelled) >= 2, ell  # both axes of the slice name a state and its unit


@pytest.mark.slow
def test_inline_figures_are_the_markdown_figures(rendered) -> None:
    """The HTML inlines the same figures the Markdown links, ids prefixed per figure."""
    _, out, _ = rendered
    html = (out / "acrobot.html").read_text(encoding="utf-8")
    inline = sorted(sorted(_svg_texts(s)) for s in _inline_svgs(html))
    files = sorted(sorted(_svg_texts(f.read_text(encoding="utf-8")))
                   for f in out.glob("acrobot-*.svg"))
    assert inline == files


def _banner_counts(html: str) -> dict[str, int]:
    m = re.search(r'<div class="banner (\w+)" id="banner"[^>]*>(.*?)</div>\s*</div>', html,
                  flags=re.S)
    assert m, "no banner"
    text = re.sub(r"<[^>]+>", "", m.group(2)).splitlines()[-1]  # the counts come last
    words = {"passed": "passed", "failed": "failed", "documented failures": "xfail",
             "documented failures now passing": "xpass", "inconclusive": "inconclusive",
             "inconclusive as documented": "xinconclusive"}
    return {key: int(re.search(rf"(\d+) {w}(,|$)", text).group(1))  # type: ignore[union-attr]
            for w, key in words.items()}


def _recount(results: list[dict]) -> dict[str, int]:
    """Counts from the JSON results: status, and the verdict for an ``ok`` inconclusive."""
    out = dict.fromkeys(("passed", "failed", "xfail", "xpass", "inconclusive",
                         "xinconclusive"), 0)
    for r in results:
        st = r["status"]
        out[st if st != "ok" else "xinconclusive" if r["verdict"] == "inconclusive"
            else "passed"] += 1
    return out


@pytest.mark.slow
@pytest.mark.parametrize("stem", list(RUNS))
def test_banner_counts_equal_the_json_counts(rendered, stem: str) -> None:
    records, out, _ = rendered
    doc = json.loads(json.dumps(json_document([records[stem]], command="test")))
    results = doc["specs"][0]["results"]
    recount = _recount(results)
    html = (out / f"{stem}.html").read_text(encoding="utf-8")
    assert _banner_counts(html) == recount
    assert f"exit code <b>{doc['exit_code']}</b>" in html
    md = (out / f"{stem}.md").read_text(encoding="utf-8")
    assert f"exit code **{doc['exit_code']}**" in md
    assert (f"({recount['passed']} passed, {recount['failed']} failed, {recount['xfail']} "
            f"documented failures, {recount['xpass']} documented failures now passing, "
            f"{recount['inconclusive']} inconclusive, {recount['xinconclusive']} inconclusive as "
            "documented)") in md


@pytest.mark.slow
def test_the_failing_loop_is_flagged_first(rendered) -> None:
    """max Re eig(A − B K) = √2 − 1 > 0: the direct test fails and so must every Lyapunov
    decay certificate (none exists for an unstable loop); [B, AB] has rank 2, so the
    controllability checks pass. The failures, and only they, are listed under the banner."""
    records, out, _ = rendered
    outcomes = records["failing"].outcomes
    status = {o.result.check_id: o.status.value for o in outcomes}
    stable = next(o.result for o in outcomes if o.result.check_id == "closed_loop.k.stable")
    assert stable.measured == pytest.approx(math.sqrt(2) - 1, rel=1e-9)
    assert status["closed_loop.k.stable"] == "failed"
    lyap = [i for i in status if i.startswith("lyapunov.k.")]
    assert lyap and all(status[i] == "failed" for i in lyap)
    assert status["linear.controllable"] == "ok"
    failed = [i for i, s in status.items() if s == "failed"]
    html = (out / "failing.html").read_text(encoding="utf-8")
    assert _banner_counts(html)["failed"] == len(failed) == 1 + len(lyap)
    body = html.split("<body>", 1)[1]
    banner, attention = body.index('id="banner"'), body.index('id="attention"')
    assert banner < attention < body.index('id="verification"')
    assert 'class="banner fail"' in html and '<span class="word">FAIL</span>' in html
    table = body[attention:body.index("</table>", attention)]
    assert re.findall(r'<a href="#check-[^"]+"><code>([^<]+)</code>', table) == failed
    assert f"{math.sqrt(2) - 1:.6f}" in table  # the measured abscissa, 6 digits


@pytest.mark.slow
def test_links_resolve_to_files_that_exist(rendered) -> None:
    _, out, _ = rendered
    for f in sorted(out.glob("*.md")):
        text = f.read_text(encoding="utf-8")
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if target.startswith(("#", "http://", "https://")):
                continue
            assert (out / target).is_file(), (f.name, target)
    for f in sorted(out.glob("*.html")):
        for target in _parse_html(f.read_text(encoding="utf-8")).links:
            if target.startswith(("http://", "https://", "mailto:")):
                continue
            assert (out / target.split("#", 1)[0]).is_file(), (f.name, target)
    index = _parse_html((out / "index.html").read_text(encoding="utf-8")).links
    assert {f"{s}.html" for s in RUNS} <= {t.split("#", 1)[0] for t in index}


@pytest.mark.slow
def test_no_absolute_path_and_no_timestamp(rendered) -> None:
    _, out, _ = rendered
    for name, data in _files(out).items():
        text = data.decode("utf-8")
        assert str(out) not in text and str(ROOT) not in text, name
        assert not _ABS.search(text), (name, _ABS.search(text))
        assert "file:" not in text, name
        assert not _STAMP.search(text), (name, _STAMP.search(text))


@pytest.mark.slow
def test_a_second_run_writes_the_same_bytes(rendered) -> None:
    _, out, out2 = rendered
    first, second = _files(out), _files(out2)
    assert sorted(first) == sorted(second)
    differ = [n for n in first if first[n] != second[n]]
    assert differ == []


def test_small_report_structure(tmp_path: Path) -> None:
    """The failing double integrator alone (linear and closed-loop checks, one pole map),
    rendered twice: the structural checks above on a run cheap enough for make test-fast."""
    small = {"failing": ("failing.yaml", ("linear.*", "closed_loop.*"))}
    (tmp_path / "w1").mkdir()
    (tmp_path / "w2").mkdir()
    records = _render_all(tmp_path / "w1", tmp_path / "o1", small)
    _render_all(tmp_path / "w2", tmp_path / "o2", small)
    out = tmp_path / "o1"
    first, second = _files(out), _files(tmp_path / "o2")
    assert sorted(first) == ["failing-poles.svg", "failing.html", "failing.md", "index.html",
                             "index.md"]
    assert first == second  # a second run writes the same bytes
    html = first["failing.html"].decode("utf-8")
    p = _parse_html(html)
    assert p.errors == [] and p.stack == [], (p.errors, p.stack)
    assert len(p.ids) == len(set(p.ids))
    assert {r[1:] for r in p.refs} <= set(p.ids)
    (svg,) = _inline_svgs(html)
    assert {"Re λ (1/s)", "Im λ (rad/s)"} <= set(_svg_texts(svg))
    assert sorted(_svg_texts(svg)) == sorted(_svg_texts(first["failing-poles.svg"].decode()))
    doc = json_document([records["failing"]], command="test")
    recount = _recount(doc["specs"][0]["results"])
    assert _banner_counts(html) == recount and recount["failed"] == 1
    assert "closed_loop.k.stable" in html and f"{math.sqrt(2) - 1:.6f}" in html
    for name, data in first.items():
        text = data.decode("utf-8")
        assert str(tmp_path) not in text and not _ABS.search(text), name
        assert not _STAMP.search(text), name
    md = first["failing.md"].decode("utf-8")
    for target in re.findall(r"\]\(([^)\s#]+)\)", md):
        assert (out / target).is_file(), target
