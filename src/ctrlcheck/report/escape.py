"""Escaping of user text for Markdown (CommonMark + GFM tables), as jinja2 escapes it for HTML.

Every string a spec, a URDF or a command line provides (title, source, references, names,
notes, labels, units, paths) goes through one of these filters in ``report.md.j2`` and
``index.md.j2``, so that it renders as the text it is and never as markup: no heading,
block quote, list, HTML comment, raw HTML, link, image, code span, entity or table cell of
its own. The rules follow the CommonMark spec (0.31), §2.4 "Backslash escapes": any ASCII
punctuation character may be backslash-escaped, and an escaped character is literal text.
"""

from __future__ import annotations

import re
from typing import Any
from urllib.parse import quote

#: characters that open inline markup anywhere in a line: escapes, code spans, emphasis,
#: links and images, raw HTML and autolinks, GFM tables and strikethrough, ATX headings
_INLINE = re.compile(r"([\\`*\[\]<|~#])")
#: ``_`` opens or closes emphasis only next to a non-alphanumeric (CommonMark §6.2)
_UNDERSCORE = re.compile(r"(?<![A-Za-z0-9])_|_(?![A-Za-z0-9])")
#: ``&`` starts an entity or numeric character reference only before ``name;`` or ``#``
_ENTITY = re.compile(r"&(?=#|[A-Za-z0-9]+;)")
#: a line start that opens a block: block quote, bullet list item, thematic break,
#: setext underline, ordered list item (CommonMark §4.1, §4.3, §5.1, §5.2, §5.3)
_BLOCK = re.compile(r"^(>|[-+*](?=\s|$)|(?:-\s*){3,}$|=+$)")
_ORDERED = re.compile(r"^(\d{1,9})([.)])(?=\s|$)")
_SPACE = re.compile(r"\s+")


def md_cell(value: Any) -> str:
    """Return ``value`` as inert inline text for a GFM table cell (no block can start there).

    Whitespace runs (newlines included) collapse to one space; punctuation that opens
    inline markup is backslash-escaped (``|`` too, which would end the cell).
    """
    s = _SPACE.sub(" ", str(value)).strip()
    s = _INLINE.sub(r"\\\1", s)
    s = _UNDERSCORE.sub(r"\\_", s)
    return _ENTITY.sub(r"\\&", s)


def md_text(value: Any) -> str:
    """Return ``value`` as inert inline Markdown text that may begin a line.

    As `md_cell`, and a leading block marker (``>``, a list bullet or number, a
    thematic break, a setext underline) is escaped too, so that the value never opens
    a block of its own (e.g. after ``1. `` in a list item, or as a paragraph).
    """
    s = md_cell(value)
    s = _BLOCK.sub(lambda m: "\\" + m.group(0), s)
    return _ORDERED.sub(r"\1\\\2", s)


def md_code(value: Any, *, cell: bool = False) -> str:
    """Return ``value`` as one inline code span whose delimiters no backtick in it can close.

    CommonMark §6.1: a code span ends at a backtick string of the same length as its
    opener, so the fence is one backtick longer than the longest run inside; one space of
    padding keeps a leading or trailing backtick off the fence. With ``cell=True`` ``|`` is
    escaped for a GFM table cell (GFM spec, example 200: the pipe is escaped even inside a
    code span there).
    """
    s = _SPACE.sub(" ", str(value)).strip()
    if cell:
        s = s.replace("|", "\\|")
    longest = max((len(m) for m in re.findall(r"`+", s)), default=0)
    fence = "`" * (longest + 1)
    pad = " " if s.startswith("`") or s.endswith("`") or not s else ""
    return f"{fence}{pad}{s}{pad}{fence}"


def md_url(value: Any) -> str:
    """Return a relative link target percent-encoded (no space, parenthesis or bracket left)."""
    return quote(str(value), safe="/-_.~")
