"""The report shows the figures the montecarlo family leaves in the run's artifacts."""

from __future__ import annotations

import pytest

from tests.conftest import SPECS


@pytest.mark.slow
def test_report_includes_the_sweep_figures(tmp_path):
    from ctrlcheck.pipeline import RunOptions, run
    from ctrlcheck.report.render import render_html, render_markdown

    text = (SPECS / "cart-pole.yaml").read_text().replace(
        "samples: 2000", "samples: 40").replace("  duration: 5\n", "  duration: 1\n")
    text = text.replace("simulate.lqr.steady_state_error.theta: {max: 0.00873",
                        "simulate.lqr.steady_state_error.theta: {max: 1")
    p = tmp_path / "cart-pole.yaml"
    p.write_text(text)
    rec = run(p, RunOptions(only=("montecarlo.*",)))
    (o,) = rec.outcomes
    assert o.result.check_id == "montecarlo.lqr.success_rate"
    md = render_markdown(rec)
    assert "cart-pole-montecarlo-lqr-histograms.svg" in md.files
    assert "cart-pole-montecarlo-lqr-scatter.svg" in md.files
    assert "(cart-pole-montecarlo-lqr-scatter.svg)" in md.text
    assert md.files["cart-pole-montecarlo-lqr-scatter.svg"].startswith("<svg")
    html = render_html(rec).text
    assert "Monte Carlo: lqr, most influential parameters" in html
    assert "40 samples" in html
