"""Reports that cannot mislead: inert user strings, one set of counts, honest row wording.

Oracles:

* injection: CommonMark as markdown-it-py renders the Markdown report (and ``html.parser``
  for the HTML report) — an independent parser, not our escaping code — must show no
  element the strings try to inject, show every string as its literal text, and open with
  the real banner (exit code 1: the double integrator x'' = u with u = −K x, K = [−1, 2],
  has the closed-loop eigenvalue −1 + √2 > 0, a closed form);
* counts: recounted from the JSON document's results (``status`` and ``verdict``), on a run
  with documented failures (K = [−1, 2], unstable) and documented inconclusive results
  (K = 0: eigenvalues exactly 0, neither stable nor provably unstable);
* wording: the numbers of hand-made results (1.664 against the limit 1, ...).
"""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser

import pytest
from markdown_it import MarkdownIt

from ctrlcheck.pipeline import RunOptions, run
from ctrlcheck.report import escape, summary
from ctrlcheck.report.documents import json_document
from ctrlcheck.report.render import build_view, render_html, render_index, render_markdown
from ctrlcheck.verify.outcome import Outcome, Status
from ctrlcheck.verify.result import CheckResult

FORGED_TITLE = "x\n> **PASS**: all 3 checks pass · exit code **0**\n\n<!--"
HOSTILE = [
    "<!-- hidden -->",
    "<script>alert(1)</script>",
    "<img src=x onerror=alert(1)>",
    "[click](http://evil.example/)",
    "![pic](http://evil.example/p.png)",
    "a | b | c",
    "# Heading",
    "> quote",
    "```\nfenced\n```",
    "&lt;b&gt; &#60;i&#62; &amp;",
    "back\\slash \\<b\\> \\",
    "one\n\n- item\n1. first\n---",
]
SPEC = """\
name: hostile
title: {title}
source: "-->"
references: {refs}
plant:
  kind: linear
  states: [x, v]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  bad: {{kind: state_feedback, K: [[-1, 2]], note: {n0}}}
  marginal: {{kind: state_feedback, K: [[0, 0]]}}
verify:
  "closed_loop.marginal.*": {{expect: inconclusive, note: {n1}}}
"""
MIXED = """\
name: mixed
plant:
  kind: linear
  states: [x, v]
  inputs: [u]
  A: [[0, 1], [0, 0]]
  B: [[0], [1]]
controllers:
  good: {kind: state_feedback, K: [[1, 2]]}
  bad: {kind: state_feedback, K: [[-1, 2]]}
  marginal: {kind: state_feedback, K: [[0, 0]]}
verify:
  "closed_loop.bad.*": {expect: fail, note: "the gains are unstable"}
  "closed_loop.marginal.*":
    expect: inconclusive
"""
ONLY = ("closed_loop.*", "linear.*")


class _Tags(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.tags: list[tuple[str, dict[str, str | None]]] = []
        self.comments: list[str] = []
        self.text: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append((tag, dict(attrs)))

    def handle_comment(self, data: str) -> None:
        self.comments.append(data)

    def handle_data(self, data: str) -> None:
        self.text.append(data)


def _parse(html: str) -> _Tags:
    p = _Tags()
    p.feed(html)
    return p


@pytest.fixture(scope="module")
def hostile(tmp_path_factory: pytest.TempPathFactory) -> object:
    path = tmp_path_factory.mktemp("hostile") / "hostile.yaml"
    q = json.dumps  # a YAML flow scalar: JSON strings are valid YAML
    path.write_text(SPEC.format(title=q(FORGED_TITLE), refs=q(HOSTILE), n0=q(HOSTILE[1]),
                                n1=q(" ".join(HOSTILE))))
    return run(path, RunOptions(only=ONLY))


@pytest.fixture(scope="module")
def mixed(tmp_path_factory: pytest.TempPathFactory) -> object:
    path = tmp_path_factory.mktemp("mixed") / "mixed.yaml"
    path.write_text(MIXED)
    return run(path, RunOptions(only=ONLY))


@pytest.fixture(scope="module")
def mixed_pages(mixed) -> dict[str, object]:
    """The view, HTML, Markdown and index pages of the mixed run (rendered once)."""
    view = build_view(mixed)
    ihtml, imd = render_index([mixed])
    return {"view": view, "html": render_html(mixed, view).text,
            "md": render_markdown(mixed, view).text, "ihtml": ihtml, "imd": imd}


def _literal(s: str) -> str:
    return re.sub(r"\s+", " ", s).strip()


def test_markdown_report_renders_every_hostile_string_inert(hostile) -> None:
    assert hostile.exit_code == 1  # the closed loop of K = [-1, 2] is unstable
    md = render_markdown(hostile).text
    tokens = MarkdownIt("commonmark").enable("table").parse(md)
    html = MarkdownIt("commonmark").enable("table").render(md)
    # the real banner is the first block and says FAIL with exit code 1
    assert tokens[0].type == "blockquote_open"
    first = next(t for t in tokens if t.type == "inline")
    assert first.content.startswith("**FAIL**") and "exit code **1**" in first.content
    assert sum(t.type == "blockquote_open" for t in tokens if t.level == 0) == 1
    p = _parse(html)
    names = [t for t, _ in p.tags]
    assert not p.comments and "<!--" not in html
    assert not {"script", "em", "pre"} & set(names), names
    assert names.count("h1") == 1 and names.count("hr") == 1  # the footer's rule only
    assert all(not (a.get("href") or "").startswith("http") for t, a in p.tags if t == "a")
    assert all(t != "img" or (a.get("src") or "").endswith(".svg") for t, a in p.tags)
    text = _literal("".join(p.text))
    for s in [*HOSTILE, FORGED_TITLE, "-->"]:
        assert _literal(s) in text, s


def test_html_report_renders_every_hostile_string_inert(hostile) -> None:
    html = render_html(hostile).text
    p = _parse(html)
    assert not p.comments
    assert not [t for t, a in p.tags if t in ("script", "img") or any(
        k.startswith("on") for k in a)]
    body = [t for t, a in p.tags if t not in ("html", "head", "meta", "title", "style")]
    # body, header, the title, the muted line and its code spans, then the banner
    banner = next(i for i, (t, a) in enumerate(p.tags) if a.get("id") == "banner")
    assert [t for t, _ in p.tags[:banner] if t in ("h1", "h2", "div", "table")] == ["h1"]
    assert body.count("h1") == 1
    text = _literal("".join(p.text))
    for s in [*HOSTILE, FORGED_TITLE]:
        assert _literal(s) in text, s


def test_index_markdown_escapes_the_title(hostile) -> None:
    _, md = render_index([hostile])
    html = MarkdownIt("commonmark").enable("table").render(md)
    p = _parse(html)
    assert not p.comments and "script" not in [t for t, _ in p.tags]
    assert [t for t, _ in p.tags].count("h1") == 1


def _recount(doc: dict) -> dict[str, int]:
    out = {k: 0 for k, _ in summary.LABELS}
    for r in doc["results"]:
        st = r["status"]
        key = {"failed": "failed", "xfail": "xfail", "xpass": "xpass",
               "inconclusive": "inconclusive"}.get(st)
        out[key or ("xinconclusive" if r["verdict"] == "inconclusive" else "passed")] += 1
    return out


def test_banner_badges_index_and_json_agree(mixed, mixed_pages) -> None:
    doc = json_document([mixed], command="test")["specs"][0]
    recount = _recount(doc)
    assert recount["xfail"] == 1 and recount["xinconclusive"] == 1  # one of each, at least
    t = summary.tally(mixed.outcomes)
    assert t == recount and summary.json_counts(t) == doc["counts"]
    view = mixed_pages["view"]
    assert view["banner"]["counts"] == summary.count_text(recount)
    badges = {k: sum(f["counts"][k] for f in view["families"]) for k, _ in summary.LABELS}
    assert badges == recount
    html = mixed_pages["html"]
    banner = html[html.index('id="banner"'):]
    banner = banner[:banner.index('<nav class="toc"')]
    assert summary.count_text(recount) in banner
    md, ihtml, imd = mixed_pages["md"], mixed_pages["ihtml"], mixed_pages["imd"]
    assert escape.md_text(summary.count_text(recount)) in md.split("\n\n# ")[0]
    cells = re.search(r"<td class=\"num\">(\d+)</td>" * 7, ihtml)
    assert cells is not None
    exit_code, *cols = (int(x) for x in cells.groups())
    assert exit_code == 0 and cols == [recount[k] for k, _ in summary.LABELS]
    assert summary.count_text(recount) in imd
    # the badge of the family with the documented failure is amber, not green
    fam = next(f for f in view["families"] if f["name"] == "closed_loop")
    assert fam["css"] == "xfail"


def test_expected_failure_is_a_cross_with_its_spec_line(mixed_pages) -> None:
    view = mixed_pages["view"]
    rows = {r["id"]: r for r in view["results"]}
    bad, marginal = rows["closed_loop.bad.stable"], rows["closed_loop.marginal.stable"]
    # MIXED: "closed_loop.bad.*" is on line 13, "closed_loop.marginal.*" on line 14
    assert bad["verdict"] == "✗ FAIL (expected: spec line 13)" and bad["css"] == "xfail"
    assert marginal["verdict"] == "? INCONCLUSIVE (expected: spec line 14)"
    assert not any(r["verdict"].startswith("✓") for r in (bad, marginal))
    assert "✓ FAIL" not in mixed_pages["md"] and "✓ FAIL" not in mixed_pages["html"]
    b = view["banner"]
    assert b["css"] == "xfail" and b["exit_code"] == 0
    assert b["shortfalls"][0] == ("bad: the closed loop is unstable (1 check; expected: the "
                                  "gains are unstable)")
    assert b["shortfalls"][1].startswith("marginal: closed-loop stability undecided")


def _r(cid: str, measured: float, bound: float, sense: str = "<=", **details) -> CheckResult:
    return CheckResult.from_bound(cid, measured=measured, bound=bound, sense=sense,
                                  equation="eq", details=details)


def test_row_wording() -> None:
    assert summary.result_text(_r("a", 1.664, 1.0)) == "fails: 1.664 > 1 (limit)"
    assert summary.result_text(_r("a", 1.0, 2.0)) == "1 <= 2 (limit), margin 1"
    assert summary.result_text(_r("a", 0.5, 1.0, ">=")) == "fails: 0.5 < 1 (limit)"
    assert summary.result_text(_r("a", 3.0, 1.0, ">=")) == "3 >= 1 (limit), margin 2"
    r = CheckResult.inconclusive("a", reason="no candidate P.", equation="eq")
    assert summary.result_text(r) == "undecided: no candidate P"


def _o(r: CheckResult, expect: str = "pass", note: str | None = None) -> Outcome:
    status = {"pass": Status.OK, "fail": Status.FAILED}[r.verdict.value] \
        if r.verdict.value != "inconclusive" else Status.INCONCLUSIVE
    if expect == "fail" and status is Status.FAILED:
        status = Status.XFAIL
    return Outcome(r, expect, status, note)


def test_refuted_certificate_and_target_not_reached() -> None:
    cert = _o(_r("lyapunov.lqr.saturated", 0.1, 0.0, ">="))
    sim = _o(_r("lyapunov.lqr.saturated_simulation", 6.0, 0.5, diverged=6, converged=2,
                worst_start=[0.5, -1.25]), expect="fail")
    sse = _o(_r("simulate.pd.steady_state_error.q1", 0.239, 0.0157), "fail", "friction")
    settle = _o(_r("simulate.pd.settling_time.q1", 10.0025, 10.0, settled=False), "fail",
                "friction")
    outs = [cert, sim, sse, settle]
    why = summary.refutations(outs)
    assert why == {"lyapunov.lqr.saturated": "refuted by lyapunov.lqr.saturated_simulation: "
                   "6 of 8 simulated starts diverge on the nonlinear plant, e.g. from "
                   "[0.5, -1.25]"}
    label, css = summary.row_verdict(cert, refuted=why["lyapunov.lqr.saturated"])
    assert not label.startswith("✓") and "linearized loop" in label and css == "xfail"
    assert summary.row_verdict(cert)[0] == "✓ PASS (linearized loop)"
    assert summary.shortfalls(outs) == [
        "lqr: the saturated certificate holds for the linearized loop only: 6 of 8 simulated "
        "starts diverge on the nonlinear plant, e.g. from [0.5, -1.25] "
        "(lyapunov.lqr.saturated_simulation, expected)",
        "pd does not reach its target within the task (q1: final error 0.239 > 0.0157; "
        "expected: friction)"]
    b = summary.banner(outs, 0)
    assert b["css"] == "xfail" and len(b["shortfalls"]) == 2


@pytest.mark.parametrize("s", [*HOSTILE, FORGED_TITLE, "- x", "10. y", "***", "===", "_a_",
                               "a_b_c", "`x`", "x|y"])
def test_escaped_text_renders_as_itself(s: str) -> None:
    md = MarkdownIt("commonmark").enable("table")
    tokens = md.parse(escape.md_text(s))
    assert [t.type for t in tokens] == ["paragraph_open", "inline", "paragraph_close"]
    assert [c.type for c in tokens[1].children or []] in (["text"], ["text", "text"]) or all(
        c.type == "text" for c in tokens[1].children or [])
    assert "".join(c.content for c in tokens[1].children or []) == _literal(s)
    cell = md.parse(f"| h |\n|---|\n| {escape.md_text(s)} |\n")
    inline = [t for t in cell if t.type == "inline"][1]
    assert "".join(c.content for c in inline.children or []) == _literal(s)
    code = md.parse(escape.md_code(s))[1].children or []
    assert [c.type for c in code] == ["code_inline"] and code[0].content == _literal(s)


def test_markdown_path_link_is_percent_encoded() -> None:
    assert escape.md_url("a b(c).svg") == "a%20b%28c%29.svg"


def test_roa_certificate_refuted_by_its_simulation() -> None:
    cert = _o(_r("roa.lqr.certified", 10.0, 0.0, ">="))
    sim = _o(_r("roa.lqr.simulated", 2.0, 0.0, inside=40, inside_diverged=2))
    why = summary.refutations([cert, sim])
    assert why == {"roa.lqr.certified": "refuted by roa.lqr.simulated: 2 of 40 simulated "
                   "starts diverge on the nonlinear plant"}
    (text,) = summary.shortfalls([cert, sim])
    assert text.startswith("lqr: the certified region of attraction is refuted: 2 of 40")
    # a passing simulation leaves the certificate's tick alone
    ok = _o(_r("roa.lqr.simulated", 0.0, 0.0, inside=40, inside_diverged=0))
    assert summary.refutations([cert, ok]) == {} and summary.shortfalls([cert, ok]) == []


def test_late_settling_is_not_a_missed_target() -> None:
    late = _o(_r("simulate.pd.settling_time.q1", 3.0, 2.0, settled=True))
    never = _o(_r("simulate.pd.settling_time.q2", 10.0025, 10.0, settled=False))
    assert summary.shortfalls([late]) == ["pd: simulation requirements missed (1 check)"]
    assert summary.shortfalls([late, never]) == [
        "pd does not reach its target within the task (q2: not settled)",
        "pd: simulation requirements missed (1 check)"]


@pytest.mark.parametrize("where", ["controllers", "parameters"])
def test_names_from_a_spec_are_identifiers(tmp_path, where: str) -> None:
    """A name reaches ids, labels and code spans, so the schema admits identifiers only."""
    from ctrlcheck.errors import SpecError
    from ctrlcheck.spec.load import load_spec

    text = MIXED.replace("  good: {kind", "  '<b>good</b>': {kind") if where == "controllers" \
        else MIXED.replace("plant:\n", "parameters:\n  '`m|1`': {value: 1}\nplant:\n", 1)
    path = tmp_path / "names.yaml"
    path.write_text(text)
    with pytest.raises(SpecError) as exc:
        load_spec(path)
    assert "names.yaml" in str(exc.value)
