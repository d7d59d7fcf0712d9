"""Structure of a Markdown document as CommonMark (markdown-it-py, tables enabled) parses it."""

from __future__ import annotations

import re

from markdown_it import MarkdownIt


def problems(text: str) -> list[str]:
    """Ways the Markdown would render other than intended (empty when it renders right).

    - every ``#`` line is a top-level heading (not swallowed by a list or a paragraph);
    - every ``|`` line is a row of a table, and every line of a table is a ``|`` row
      (a sentence right after a table would become a row);
    - no heading, table or list sits inside a list item or a block quote by accident.
    """
    md = MarkdownIt("commonmark").enable("table")
    tokens = md.parse(text)
    lines = text.splitlines()
    out: list[str] = []
    fence = False
    heading_lines = {t.map[0] for t in tokens if t.type == "heading_open" and t.map}
    table_ranges = [t.map for t in tokens if t.type == "table_open" and t.map]
    html_ranges = [t.map for t in tokens if t.type == "html_block" and t.map]
    in_html = {i for a, b in html_ranges for i in range(a, b)}
    for i, line in enumerate(lines):
        if line.startswith("```"):
            fence = not fence
        if fence or i in in_html:
            continue
        if re.match(r"#{1,6} ", line) and i not in heading_lines:
            out.append(f"line {i + 1}: not rendered as a heading: {line[:60]!r}")
        if line.startswith("|") and not any(a <= i < b for a, b in table_ranges):
            out.append(f"line {i + 1}: table row outside a table: {line[:60]!r}")
    for a, b in table_ranges:
        for i in range(a, b):
            if not lines[i].startswith("|"):
                out.append(f"line {i + 1}: swallowed into a table: {lines[i][:60]!r}")
    for t in tokens:
        if t.type in ("heading_open", "table_open") and t.level != 0:
            out.append(f"line {t.map[0] + 1 if t.map else '?'}: {t.type} nested in a block")
    return out


def render(text: str) -> str:
    """The HTML CommonMark (with tables) makes of ``text``."""
    return MarkdownIt("commonmark").enable("table").render(text)
