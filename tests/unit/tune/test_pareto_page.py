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
