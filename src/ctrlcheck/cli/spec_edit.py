"""Edit one entry of a spec's ``controllers:`` without touching the rest of the file.

The entry is changed with a ruamel.yaml round trip (which keeps its comments), and
only the lines of that entry are spliced back into the original text, so every
other line of the file (comments, alignment, quoting, flow-style spacing) stays
byte-for-byte as the user wrote it. The result is validated by the spec loader
before it is written, atomically.
"""

from __future__ import annotations

import io
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml as pyyaml

from ctrlcheck.cli.common import atomic_write
from ctrlcheck.errors import UsageError
from ctrlcheck.spec import Spec, load_spec_text


def _round_trip_yaml(text: str) -> Any:
    """Return a ruamel YAML whose indentation reproduces ``text`` (tries the usual styles)."""
    from ruamel.yaml import YAML

    best, best_score = None, -1
    for mapping, sequence, offset in ((2, 4, 2), (2, 2, 0), (4, 4, 2), (4, 6, 4), (2, 3, 1)):
        y = YAML()
        y.preserve_quotes = True
        y.width = 4096
        y.indent(mapping=mapping, sequence=sequence, offset=offset)
        buf = io.StringIO()
        y.dump(y.load(text), buf)
        if buf.getvalue() == text:
            return y
        same = len(set(buf.getvalue().splitlines()) & set(text.splitlines()))
        if same > best_score:
            best, best_score = y, same
    return best


def _block(text: str, section: str, name: str) -> tuple[int, int] | None:
    """Line range [start, end) of ``section.name`` (its key line up to the next sibling)."""
    root = pyyaml.compose(text, Loader=pyyaml.SafeLoader)
    if not isinstance(root, pyyaml.MappingNode):
        return None
    for k, v in root.value:
        if k.value != section or not isinstance(v, pyyaml.MappingNode):
            continue
        keys = v.value
        for i, (ck, _cv) in enumerate(keys):
            if ck.value == name:
                end = keys[i + 1][0].start_mark.line if i + 1 < len(keys) else v.end_mark.line
                if i + 1 >= len(keys) and v.end_mark.column > 0:
                    end += 1  # the mapping ends on a content line (end of file)
                return ck.start_mark.line, end
    return None


def _section_end(text: str, section: str) -> int | None:
    root = pyyaml.compose(text, Loader=pyyaml.SafeLoader)
    for k, v in root.value:
        if k.value == section:
            end = int(v.end_mark.line)
            return end + 1 if v.end_mark.column > 0 else end
    return None


def _is_filler(line: str) -> bool:
    """Tell whether a line is blank or comment-only."""
    t = line.strip()
    return not t or t.startswith("#")


def update_controller(spec: Spec, name: str, fields: Mapping[str, Any]) -> str:
    """Return new spec text with ``controllers.<name>`` updated by ``fields`` (created if absent).

    Lists of lists are written in flow style per row, flat lists in flow style. Only the
    lines of that entry change: the rest of the text (comments, layout) is kept.

    Parameters
    ----------
    spec
        The spec whose text is edited.
    name
        The controller's name.
    fields
        Keys to set; a None value removes the key, a mapping is merged into the existing one.

    Returns
    -------
    str
        The new spec text.
    """
    from ruamel.yaml.comments import CommentedMap

    y = _round_trip_yaml(spec.text)
    doc = y.load(spec.text)
    ctrls = doc.get("controllers")
    created_section = ctrls is None
    if ctrls is None:
        ctrls = CommentedMap()
        doc["controllers"] = ctrls
    entry = ctrls.get(name)
    if entry is None:
        entry = CommentedMap()
        ctrls[name] = entry
    for key, value in fields.items():
        _set_field(entry, key, value)
    buf = io.StringIO()
    y.dump(doc, buf)
    return _splice(spec.text, buf.getvalue(), name, created_section=created_section)


def _flow(values: Any) -> Any:
    from ruamel.yaml.comments import CommentedSeq

    seq = CommentedSeq(values)
    seq.fa.set_flow_style()
    return seq


def _set_field(entry: Any, key: str, value: Any) -> None:
    """Set one key of a controller entry (ruamel round-trip map) in the spec's style."""
    from ruamel.yaml.comments import CommentedMap, CommentedSeq

    if isinstance(value, Mapping):
        # a nested mapping (``design:``) is merged into the existing one so its
        # comments stay; a None value removes that key; new mappings are flow style
        sub = entry.get(key)
        if not isinstance(sub, CommentedMap):
            sub = CommentedMap()
            sub.fa.set_flow_style()
            entry[key] = sub
        for k, v in value.items():
            if v is None:
                sub.pop(k, None)
            elif isinstance(v, list):
                sub[k] = _flow(v)
            else:
                sub[k] = v
    elif value is None:
        entry.pop(key, None)
    elif isinstance(value, list) and value and isinstance(value[0], list):
        seq = CommentedSeq()
        for row in value:
            seq.append(_flow(row))
        entry[key] = seq
    elif isinstance(value, list):
        entry[key] = _flow(value)
    else:
        entry[key] = value


def _splice(old: str, new: str, name: str, *, created_section: bool) -> str:
    """``old`` with the lines of ``controllers.<name>`` replaced by those of ``new``."""
    old_lines = old.splitlines(keepends=True)
    new_lines = new.splitlines(keepends=True)
    nb = _block(new, "controllers", name)
    assert nb is not None
    if created_section:
        start = _block(new, "controllers", name)
        head = new_lines[start[0] - 1] if start else "controllers:\n"
        tail = "" if old.endswith("\n") or not old else "\n"
        out = old + tail + head + "".join(new_lines[nb[0]:nb[1]])
    else:
        ob = _block(old, "controllers", name)
        if ob is None:
            pos = _section_end(old, "controllers")
            assert pos is not None
            # blank and comment lines at the end of the section belong to what follows it
            # (ruamel moves them after the new entry): insert before them, copy them once
            while pos > 0 and _is_filler(old_lines[pos - 1]):
                pos -= 1
            end = nb[1]
            while end > nb[0] + 1 and _is_filler(new_lines[end - 1]):
                end -= 1
            out = "".join(old_lines[:pos] + new_lines[nb[0]:end] + old_lines[pos:])
        else:
            out = "".join(old_lines[:ob[0]] + new_lines[nb[0]:nb[1]] + old_lines[ob[1]:])
    if not out.endswith("\n"):
        out += "\n"
    return out


def spec_diff(spec: Spec, text: str) -> str:
    """Unified diff from the spec's current text to ``text`` (empty when they are equal)."""
    import difflib

    name = str(spec.path).lstrip("/")  # git's a/ b/ prefixes (apply with patch -p1)
    a, b = f"a/{name}", f"b/{name}"
    return "".join(difflib.unified_diff(spec.text.splitlines(keepends=True),
                                        text.splitlines(keepends=True), fromfile=a, tofile=b))


def controller_diff(spec: Spec, name: str, fields: Mapping[str, Any]) -> str:
    """Unified diff of the edit `write_controller` would make (validated, nothing written)."""
    return spec_diff(spec, write_controller(spec, name, fields, dry_run=True))


def write_spec_text(spec: Spec, text: str, *, dry_run: bool = False) -> str:
    """Validate new spec text and write it over the spec: the one place ``--write`` writes.

    The text must load (a spec that would not load is never written). The file must be
    writable: a read-only spec (no write permission bit for its owner, or not writable by this
    process) is refused with exit 2. The write is atomic (temporary file in the same folder,
    fsync, rename); it keeps the file's mode, and for a symlink it replaces the target and
    keeps the link. With ``dry_run`` nothing is written.

    Returns
    -------
    str
        ``text``.
    """
    import os
    import stat

    load_spec_text(text, path=spec.path)  # never write a spec that would not load
    if dry_run:
        return text
    target = Path(os.path.realpath(spec.path))
    try:
        st = target.stat()
    except OSError as exc:
        raise UsageError(f"cannot write {spec.path}: {exc.strerror or exc}") from None
    if not st.st_mode & stat.S_IWUSR or not os.access(target, os.W_OK):
        raise UsageError(f"{spec.path} is read-only (mode {stat.S_IMODE(st.st_mode):04o}); "
                         "make it writable (chmod u+w) or use --dry-run to see the change")
    atomic_write(target, text)
    return text


def write_controller(spec: Spec, name: str, fields: Mapping[str, Any], *,
                     dry_run: bool = False) -> str:
    """Update ``controllers.<name>``, validate the result, write it atomically; returns the text.

    With ``dry_run`` the file is left alone (show the change with `spec_diff`).
    """
    return write_spec_text(spec, update_controller(spec, name, fields), dry_run=dry_run)
