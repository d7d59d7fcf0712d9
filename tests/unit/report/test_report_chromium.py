"""Every inline figure of a report with simulations is laid out by a real browser.

Headless Chromium (Debian's `chromium`) opens the pendulum's report (three trajectory
figures, model, linearization and simulation checks) with a probe script that records the
size of every ``<svg>`` and of its text; each figure must get a non-empty box no wider than
the page and show its axis labels. Skipped when Chromium is not installed.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from ctrlcheck.cli.commands.report import write_reports
from ctrlcheck.pipeline import RunOptions, run
from tests.conftest import ROOT

BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
PROBE = """<script>
window.addEventListener('load', () => {
  const figs = [...document.querySelectorAll('svg')].map(s => {
    const b = s.getBoundingClientRect();
    return {w: b.width, h: b.height, text: [...s.querySelectorAll('text')].map(t => t.textContent)};
  });
  const pre = document.createElement('pre'); pre.id = 'probe';
  pre.textContent = JSON.stringify({page: document.documentElement.scrollWidth, figs});
  document.body.appendChild(pre);
});
</script>"""

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(BROWSER is None, reason="chromium not installed")]


def test_every_inline_figure_is_laid_out(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    assert BROWSER is not None
    monkeypatch.setenv("CTRLCHECK_SIM_CACHE_DIR", os.environ.get(
        "CTRLCHECK_SIM_CACHE_DIR",
        str(Path(tempfile.gettempdir()) / f"ctrlcheck-sim-test-{os.getuid()}")))
    rec = run(ROOT / "specs" / "pendulum-1dof.yaml",
              RunOptions(only=("model.*", "linear.*", "simulate.*")))
    out = tmp_path / "reports"
    write_reports(rec, out, formats=("html",))
    html = (out / "pendulum-1dof.html").read_text(encoding="utf-8")
    n_svg = len(re.findall(r"<svg\b", html))
    assert n_svg >= 3
    probe = out / "probe.html"
    probe.write_text(html.replace("</body>", PROBE + "</body>"), encoding="utf-8")
    p = subprocess.run([BROWSER, *FLAGS, f"--user-data-dir={tmp_path / 'ud'}",
                        "--window-size=1280,900", "--virtual-time-budget=5000", "--dump-dom",
                        probe.as_uri()], capture_output=True, text=True, timeout=180,
                       check=False)
    m = re.search(r'<pre id="probe">(.*?)</pre>', p.stdout, flags=re.S)
    assert m, p.stderr[-2000:]
    data = json.loads(m.group(1).replace("&amp;", "&").replace("&lt;", "<")
                      .replace("&gt;", ">").replace("&quot;", '"'))
    assert len(data["figs"]) == n_svg
    assert data["page"] <= 1280  # no horizontal scrolling
    for fig in data["figs"]:
        assert fig["w"] > 100 and fig["h"] > 100, fig
        assert fig["w"] <= 1280
    texts = [t for fig in data["figs"] for t in fig["text"]]
    for label in ("t (s)", "position (rad)", "velocity (rad/s)", "input (N m)"):
        assert texts.count(label) == 3, label  # once per simulated controller
