"""Reports a reviewer reads at a glance: verdict first, failures on top, labelled matrices,
CommonMark-correct Markdown, deterministic output, and the run index.

The failing plant is the bundled cart-pole with the sign of its LQR gain flipped: u = +K x
instead of −K x makes A − B K unstable (an eigenvalue near +14.2 1/s), so the closed-loop
check and every Lyapunov certificate must fail, and exactly those must be listed first.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

import numpy as np
import pytest

from ctrlcheck.pipeline import run
from ctrlcheck.report import plots
from ctrlcheck.report.render import build_view, render_html, render_index, render_markdown
from ctrlcheck.verify.outcome import Status
from tests.conftest import SPECS
from tests.unit.report.commonmark import problems, render

GOOD_K = "      - [-1.0, -31.8681, -2.30297, -8.17507]"
BAD_K = "      - [1.0, 31.8681, 2.30297, 8.17507]"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("specs")
    text = (SPECS / "cart-pole.yaml").read_text()
    assert GOOD_K in text
    bad = d / "cart-pole-bad-gain.yaml"
    bad.write_text(text.replace(GOOD_K, BAD_K).replace("name: cart-pole", "name: flipped"))
    return {"bad": run(bad), "good": run(SPECS / "cart-pole.yaml")}


class _Ids(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids: list[str] = []
        self.hrefs: list[str] = []
        self.badges: list[str] = []
        self._badge = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.append(a["id"])
        if tag == "a" and a.get("href", "").startswith("#"):
            self.hrefs.append(a["href"][1:])
        self._badge = "badge" in (a.get("class") or "").split()

    def handle_data(self, data):
        if self._badge:
            self.badges.append(data)
            self._badge = False


def _visible(html: str) -> str:
    """The HTML without inline SVG and styles (what a reader sees as text)."""
    html = re.sub(r"<svg.*?</svg>", "", html, flags=re.S)
    return re.sub(r"<style>.*?</style>", "", html, flags=re.S)


@pytest.mark.slow
def test_banner_first_then_failures_then_contents(runs):
    rec = runs["bad"]
    html = render_html(rec).text
    body = html.split("<body>", 1)[1]
    order = [body.index(f'id="{k}"') for k in ("banner", "attention", "toc", "verification")]
    assert order == sorted(order)
    assert "<h2" not in body[:order[0]]  # only the title comes before the banner
    banner = body[order[0]:body.index("</div>", order[0])]
    assert "FAIL" in banner and "exit code <b>1</b>" in banner
    failed = [o.result.check_id for o in rec.outcomes if o.status is Status.FAILED]
    assert "closed_loop.lqr.stable" in failed  # the flipped gain: a direct test fails
    attention = body[order[1]:order[2]]
    listed = re.findall(r'<a href="#check-[^"]+"><code>([^<]+)</code>', attention)
    # failures first, then the inconclusive (roa.lqr.simulated: the flipped loop has no
    # certified region to simulate)
    inconclusive = [o.result.check_id for o in rec.outcomes if o.status is Status.INCONCLUSIVE]
    assert listed == failed + inconclusive
    p = _Ids()
    p.feed(html)
    assert set(p.hrefs) <= set(p.ids)  # every link in the page lands somewhere
    assert len(p.ids) == len(set(p.ids))
    # colour is never the only cue: every badge says its verdict in words
    assert p.badges and all(re.search(r"pass|fail|inconclusive|error|uncontrollable|weak", b, re.I)
                            for b in p.badges)


@pytest.mark.slow
def test_matrices_are_labelled_and_no_python_reprs(runs):
    html = _visible(render_html(runs["good"]).text)
    # cart position x in metres, pole angle theta in radians, force F in newtons
    for label in ("<th>x (m)</th>", "<th>theta (rad)</th>", "<th>x_dot (m/s)</th>",
                  "<th>theta_dot (rad/s)</th>", "<th>F (N)</th>"):
        assert label in html, label
    text = re.sub(r"<[^>]+>", " ", html)
    assert not re.search(r"\[\[\s*-?\d", text)  # a nested list printed as a Python repr
    assert "None" not in text and "array(" not in text
    assert not re.search(r"\d\.\d{7,}e[+-]\d\d", text)  # numpy's default float repr
    assert "<details>" in html  # raw solver data folded away
    # certificates state what they prove, and for which loop
    assert re.search(r"Proven( for the linearized loop)?:", html)


@pytest.mark.slow
def test_markdown_renders_as_intended(runs):
    for rec in runs.values():
        md = render_markdown(rec).text
        assert problems(md) == [], rec.spec_name
        html = render(md)
        assert html.count("<h2>") >= 9 and "<table>" in html
        assert "{%" not in md and "{{" not in md
    md = render_markdown(runs["bad"]).text
    head = md[:md.index("## Verification")]
    assert "**FAIL**" in head and "`closed_loop.lqr.stable`" in head


@pytest.mark.slow
def test_reports_are_deterministic_and_cite_in_full(runs):
    rec = runs["good"]
    a, b = render_html(rec).text, render_html(rec, build_view(rec)).text
    assert a == b
    ma, mb = render_markdown(rec), render_markdown(rec)
    assert ma.text == mb.text and ma.files == mb.files
    assert not re.search(r"20\d\d-\d\d-\d\d", _visible(a))  # no dates
    assert "Benemérita Universidad Autónoma de Puebla" in a  # Pérez Méndez 2022, in full
    assert "Neuronlike adaptive elements" in a  # the spec's own references


@pytest.mark.slow
def test_index_has_one_row_per_spec(runs):
    html, md = render_index([runs["bad"], runs["good"]])
    assert html.count('<tr class="') == 2
    assert 'href="cart-pole-bad-gain.html"' in html and 'href="cart-pole.html"' in html
    assert "FAIL" in html[:html.index('id="specs"')]
    assert problems(md) == []
    assert "| [Cart-pole" in md and "(cart-pole.md)" in md


@pytest.mark.slow
def test_trajectory_plot_has_units_limits_and_targets():
    t = np.linspace(0, 1, 11)
    q = np.column_stack([t, 2 * t])
    svg = plots.trajectory(t, coordinates=("x", "theta"), units=("m", "rad"), q=q, qd=q,
                           q_ref=np.ones_like(q), inputs=("F",), input_units=("N",),
                           u=np.sin(t)[:, None], limits=[10.0], title="lqr " * 40)
    for label in ("position (m, rad)", "velocity (m/s, rad/s)", "input (N)", "t (s)",
                  "x (m)", "theta target", "F limit ±10 N", "F (N)"):
        assert label in svg, label
    assert plots.PALETTE[0].lower() in svg.lower()  # Okabe–Ito blue
    texts = re.findall(r"<text[^>]*>([^<]*)</text>", svg)
    assert any(x.startswith("lqr lqr") for x in texts)
    assert max(len(x) for x in texts) <= plots.TITLE_MAX  # short titles
    again = plots.trajectory(t, coordinates=("x", "theta"), units=("m", "rad"), q=q, qd=q,
                             q_ref=np.ones_like(q), inputs=("F",), input_units=("N",),
                             u=np.sin(t)[:, None], limits=[10.0], title="lqr")
    assert again == plots.trajectory(t, coordinates=("x", "theta"), units=("m", "rad"), q=q,
                                     qd=q, q_ref=np.ones_like(q), inputs=("F",),
                                     input_units=("N",), u=np.sin(t)[:, None], limits=[10.0],
                                     title="lqr")  # fixed hash salt, no date
    assert "<dc:date>" not in again
