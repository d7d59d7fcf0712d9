"""An HTML report renders in headless Chromium: tables and plots present, no console errors.

Chromium is Debian's `chromium` package; `.ci/run` installs it when missing. Outside CI the
test is skipped if the browser is absent (in CI it fails instead).
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

from ctrlcheck.cli.app import app
from tests.conftest import SPECS

BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--enable-logging=stderr", "--v=0"]


def _chromium(args: list[str], user_dir: Path) -> subprocess.CompletedProcess[str]:
    assert BROWSER is not None
    return subprocess.run([BROWSER, *FLAGS, f"--user-data-dir={user_dir}", *args],
                          capture_output=True, text=True, timeout=120, check=False)


@pytest.mark.slow
@pytest.mark.skipif(BROWSER is None and not os.environ.get("CI"),
                    reason="chromium not installed (CI installs it)")
def test_html_report_renders_in_chromium(runner, tmp_path):
    assert BROWSER is not None, "CI must provide Debian's chromium (see .ci/run)"
    out = tmp_path / "reports"
    res = runner.invoke(app, ["report", str(SPECS / "cart-pole.yaml"),
                              "--format", "html", "--out", str(out)])
    assert res.exit_code == 0, res.stdout + res.stderr
    html = out / "cart-pole.html"
    assert html.is_file()
    text = html.read_text()
    assert "http://" not in text.split("<body>", 1)[0] and "<script" not in text  # standalone
    shot = tmp_path / "shot.png"
    p = _chromium(["--window-size=1280,2000", f"--screenshot={shot}", html.as_uri()],
                  tmp_path / "ud1")
    assert shot.is_file() and shot.stat().st_size > 20_000, p.stderr[-2000:]
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    console_errors = [ln for ln in p.stderr.splitlines()
                      if "CONSOLE" in ln and ("rror" in ln or "Failed" in ln)]
    assert not console_errors, console_errors
    dom = _chromium(["--dump-dom", html.as_uri()], tmp_path / "ud2").stdout
    assert dom.count("<table") >= 5
    assert 'id="results"' in dom and dom.count("<tr") > 10
    assert dom.count("<svg") >= 2  # inline pole map and the invariant-ellipsoid slice
    assert 'id="constants-table"' in dom  # certified model constants
    assert 'id="footer"' in dom and "sha256" in dom


_LAYOUT_JS = """<script>
window.addEventListener('load', () => {
  const box = s => { const e = document.querySelector(s); if (!e) return null;
                     const b = e.getBoundingClientRect();
                     return [b.top + scrollY, b.bottom + scrollY]; };
  const out = {viewport: innerHeight, height: document.documentElement.scrollHeight,
               width: document.documentElement.scrollWidth, banner: box('#banner'),
               first_failure: box('#attention-table tr.fail')};
  const pre = document.createElement('pre'); pre.id = 'layout';
  pre.textContent = JSON.stringify(out); document.body.appendChild(pre);
});
</script>"""


@pytest.mark.slow
@pytest.mark.skipif(BROWSER is None and not os.environ.get("CI"),
                    reason="chromium not installed (CI installs it)")
def test_verdict_and_first_failure_are_above_the_fold(runner, tmp_path):
    # the bundled cart-pole with its LQR gain's sign flipped: A − B K is unstable
    import json
    import re

    text = (SPECS / "cart-pole.yaml").read_text()
    good = "      - [-1.0, -31.8681, -2.30297, -8.17507]"
    assert good in text
    spec = tmp_path / "flipped.yaml"
    spec.write_text(text.replace(good, "      - [1.0, 31.8681, 2.30297, 8.17507]"))
    out = tmp_path / "reports"
    res = runner.invoke(app, ["report", str(spec), "--format", "html", "--out", str(out)])
    assert res.exit_code == 0, res.stdout + res.stderr
    probe = tmp_path / "probe.html"
    probe.write_text((out / "flipped.html").read_text().replace("</body>",
                                                                _LAYOUT_JS + "</body>"))
    dom = _chromium(["--window-size=1280,800", "--virtual-time-budget=5000", "--dump-dom",
                     probe.as_uri()], tmp_path / "ud3").stdout
    m = re.search(r'<pre id="layout">(.*?)</pre>', dom)
    assert m, dom[-2000:]
    lay = json.loads(m.group(1))
    assert lay["banner"] is not None and lay["first_failure"] is not None
    assert lay["banner"][1] <= lay["viewport"]
    assert lay["first_failure"][1] <= lay["viewport"]
    assert lay["width"] <= 1280  # no horizontal scrolling at a laptop's width
