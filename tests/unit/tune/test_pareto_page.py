"""The Pareto report page: ids unique and scoped, the SVG linked, one row per front point."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

from ctrlcheck.report.pareto import HEAD, pareto_page
from ctrlcheck.tune.pareto import ParetoFront

FRONT = ParetoFront("settling", "effort",
                    [{"epsilon": 0.3, "settling": 1.5, "effort": 0.3,
                      "gains": {"Kp": [10.0, 2.0], "Kv": [1.0, 0.5], "Ki": [0.1, 0.2]}},
                     {"epsilon": 1.0, "settling": 0.4, "effort": 0.99,
                      "gains": {"Kp": [40.0, 9.0], "Kv": [3.0, 1.0], "Ki": [1.0, 2.0]}}],
                    [0.3, 1.0], [(1.6, 0.28), (0.5, 0.9)])


def test_page() -> None:
    page = pareto_page(FRONT, title="arm: pid", command="ctrlcheck tune a.yaml --pareto 2",
                       svg_name="arm-pid-pareto.svg")
    ET.fromstring(page.svg)  # well-formed
    assert "largest 2 % settling time (s)" in page.svg and "peak command / effort limit" in page.svg
    ids = re.findall(r'\bid="([^"]+)"', page.html)
    assert ids and len(ids) == len(set(ids)) and all(i.startswith("fig-pareto-") for i in ids)
    assert "![Pareto front](arm-pid-pareto.svg)" in page.markdown
    rows = [ln for ln in page.markdown.splitlines() if ln.startswith("| ")]
    assert len(rows) == 1 + len(FRONT.points)  # header + points
    assert rows[0] == "| " + " | ".join(HEAD) + " |"
    assert "| 1 | 0.4 | 0.99 | 40, 9 | 3, 1 | 1, 2 |" in page.markdown
    assert page == pareto_page(FRONT, title="arm: pid", command="ctrlcheck tune a.yaml --pareto 2",
                               svg_name="arm-pid-pareto.svg")


def test_saved_fronts_are_figures_of_the_spec_report(tmp_path) -> None:
    from ctrlcheck.report.pareto import saved_figures
    from ctrlcheck.spec import load_spec
    from tests.conftest import ROOT

    spec = load_spec(ROOT / "specs" / "pendulum-1dof.yaml")
    page = pareto_page(FRONT, title="t", command="c", svg_name="x.svg")
    (tmp_path / "pendulum-1dof-pid-pareto.svg").write_text(page.svg)
    # not a controller of this spec (another spec's file with a longer name)
    (tmp_path / "pendulum-1dof-printed-pid-pareto.svg").write_text(page.svg)
    figs = saved_figures(spec, tmp_path)
    assert [f["key"] for f in figs] == ["pareto-pid"]
    assert figs[0]["svg"] == page.svg and "pendulum-1dof-pid-pareto.md" in figs[0]["caption"]
    assert saved_figures(spec, tmp_path / "missing") == []
