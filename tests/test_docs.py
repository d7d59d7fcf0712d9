"""README.md and docs/*.md render as intended (CommonMark) and their relative links resolve."""

from __future__ import annotations

import re

import pytest

from tests.conftest import ROOT
from tests.unit.report.commonmark import problems

PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _further(readme: str) -> set[str]:
    """Pages the README's "Further documentation" list names (written by other branches)."""
    part = readme.split("### Further documentation", 1)[1].split("\n## ", 1)[0]
    return set(re.findall(r"\]\(([^)#]+)\)", part))


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_page_renders_and_links_resolve(page):
    text = page.read_text()
    assert problems(text) == []
    assert "seed 00" not in text.lower()
    pending = _further((ROOT / "README.md").read_text())
    for link in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
        if re.match(r"[a-z]+:", link):
            continue
        rel = (page.parent / link).resolve().relative_to(ROOT).as_posix()
        assert (ROOT / rel).exists() or rel in pending, f"{page.name}: {link}"


def test_readme_is_short_and_links_every_reference_page():
    text = (ROOT / "README.md").read_text()
    assert len(text.encode()) < 10_000
    for page in ("spec", "checks", "certificates", "simulation", "misprints", "benchmarks",
                 "bibliography", "python-api"):
        assert f"(docs/{page}.md)" in text, page
    assert "Benemérita Universidad Autónoma de Puebla" in text  # the bibliography
    assert "Instituto Tecnológico de La Laguna" in text
