"""Every bundled spec's report renders as intended: CommonMark structure, banner first.

Two sources: each bundled spec rendered now with a small budget (model, linearization and
closed-loop checks; the certified-constants search stubbed out), and the committed
`reports/` that `make demo` writes with the full budget.
"""

from __future__ import annotations

import re

import pytest

import ctrlcheck.report.render as render
from ctrlcheck.pipeline import RunOptions, run
from tests.conftest import ROOT, SPECS
from tests.unit.report.commonmark import problems

BUNDLED = sorted(SPECS.glob("*.yaml"))
# numpy / Python reprs ("[[ 0.00000000e+00 ...", "None", "array("); an equation's [[a, b]] is fine
_REPR = re.compile(r"\[\[\s*-?\d[\d.]*(e[+-]\d\d)?[\s,]|\bNone\b|array\(|\d\.\d{7,}e[+-]\d\d")


def _text(html: str) -> str:
    html = re.sub(r"<(svg|style)\b.*?</\1>", "", html, flags=re.S)
    return re.sub(r"<[^>]+>", " ", html)


def _assert_structure(md: str, html: str, name: str) -> None:
    assert problems(md) == [], name
    body = html.split("<body>", 1)[1]
    assert body.index('id="banner"') < body.index("<h2"), name
    assert not _REPR.search(_text(html)), (name, _REPR.search(_text(html)))
    assert not _REPR.search(re.sub(r"`[^`]*`", "", md)), name


@pytest.mark.slow
@pytest.mark.parametrize("spec", BUNDLED, ids=lambda p: p.stem)
def test_bundled_spec_renders(spec, monkeypatch):
    monkeypatch.setattr(render, "_constants", lambda ctx, model: [])
    rec = run(spec, RunOptions(only=("model.M_symmetric", "linear.*", "closed_loop.*")))
    view = render.build_view(rec)
    _assert_structure(render.render_markdown(rec, view).text,
                      render.render_html(rec, view).text, spec.name)


@pytest.mark.parametrize("spec", BUNDLED, ids=lambda p: p.stem)
def test_committed_report_is_current(spec):
    md, html = (ROOT / "reports" / f"{spec.stem}.md", ROOT / "reports" / f"{spec.stem}.html")
    assert md.is_file() and html.is_file(), "run `make demo`"
    text = html.read_text()
    assert 'id="banner"' in text, "reports/ predate the current templates: run `make demo`"
    _assert_structure(md.read_text(), text, spec.name)


def test_committed_index_lists_every_spec():
    index = (ROOT / "reports" / "index.html")
    assert index.is_file(), "run `make demo`"
    text = index.read_text()
    for spec in BUNDLED:
        assert f'href="{spec.stem}.html"' in text, spec.stem
