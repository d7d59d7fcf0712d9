"""Edit one entry of a spec's ``controllers:`` without touching the rest of the file.

The entry is changed with a ruamel.yaml round trip (which keeps its comments), and
only the lines of that entry are spliced back into the original text, so every
other line of the file (comments, alignment, quoting, flow-style spacing) stays
byte-for-byte as the user wrote it. The result is validated by the spec loader
before it is written, atomically.

YAML anchors and aliases: an alias elsewhere in the file that refers to an anchor inside
the entry (``backup: *base``, ``K: *kk``), and an alias inside the entry that refers to an
anchor elsewhere, are first replaced by a one-line flow copy of the value they stand for
(`_materialize`), so the edit changes that entry only and every alias elsewhere keeps its
old value. The result is then checked against the original (`_check_only_entry_changed`,
both parsed with PyYAML's safe loader): every node outside the entry must load to its old
value and the entry to the requested one, else nothing is written and the error names the
alias lines involved.
"""

from __future__ import annotations

import io
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml as pyyaml

from ctrlcheck.cli.common import atomic_write
from ctrlcheck.errors import SpecError, UsageError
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

    text, aliases = _materialize(spec.text, name)
    y = _round_trip_yaml(text)
    doc = y.load(text)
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
    out = _splice(text, buf.getvalue(), name, created_section=created_section)
    _check_only_entry_changed(spec, out, name, fields, aliases)
    return out


# ------------------------------------------------------------------ anchors and aliases
@dataclass(frozen=True)
class _Alias:
    """One ``*name`` in the text: where it is and the anchored node it stands for."""

    name: str
    start: int
    end: int
    line: int
    column: int
    target: Any  # the anchored yaml.Node


def _aliases(text: str) -> tuple[list[_Alias], pyyaml.Node | None, pyyaml.SafeLoader]:
    """Every alias of ``text`` with the node of its anchor (PyYAML events and nodes)."""
    loader = pyyaml.SafeLoader(text)
    root = loader.get_single_node()
    starts: dict[int, pyyaml.Node] = {}
    stack, seen = [root] if root is not None else [], set()
    while stack:  # nodes by start offset (an anchored node starts at its anchor)
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        starts.setdefault(node.start_mark.index, node)
        if isinstance(node, pyyaml.SequenceNode):
            stack += node.value
        elif isinstance(node, pyyaml.MappingNode):
            stack += [x for kv in node.value for x in kv]
    anchors: dict[str, pyyaml.Node] = {}
    out = []
    for ev in pyyaml.parse(text, Loader=pyyaml.SafeLoader):
        if isinstance(ev, pyyaml.AliasEvent):
            out.append(_Alias(str(ev.anchor), ev.start_mark.index, ev.end_mark.index,
                              ev.start_mark.line, ev.start_mark.column, anchors[ev.anchor]))
        elif getattr(ev, "anchor", None) and ev.start_mark.index in starts:
            anchors[str(ev.anchor)] = starts[ev.start_mark.index]
    return out, root, loader


def _flow(value: Any) -> str:
    """One-line YAML flow text of a plain value (what PyYAML's safe dumper writes)."""
    text = str(pyyaml.safe_dump([value], default_flow_style=True, width=10**9,
                                allow_unicode=True, sort_keys=False)).strip()
    return text[1:-1]


def _materialize(text: str, name: str) -> tuple[str, list[_Alias]]:
    """Replace the aliases that tie ``controllers.<name>`` to the rest of the file by copies.

    Those are the aliases outside the entry whose anchor lies inside it, and those inside
    it whose anchor lies outside. Each becomes a one-line flow copy of its value, so line
    numbers do not change. Returns the new text and the aliases replaced.
    """
    if "*" not in text:
        return text, []
    block = _block(text, "controllers", name)
    if block is None:
        return text, []
    aliases, _root, loader = _aliases(text)
    try:
        def inside(line: int) -> bool:
            return block[0] <= line < block[1]

        tied = [a for a in aliases
                if inside(a.line) != inside(a.target.start_mark.line)]
        out = text
        for a in sorted(tied, key=lambda a: -a.start):
            value = loader.construct_object(a.target, deep=True)
            out = out[:a.start] + _flow(value) + out[a.end:]
    finally:
        loader.dispose()
    return out, tied


def _expected_entry(old: Any, fields: Mapping[str, Any]) -> dict[str, Any]:
    """Return the entry `_set_field` is asked to produce, as PyYAML would load it."""
    entry = dict(old) if isinstance(old, dict) else {}
    for key, value in fields.items():
        if isinstance(value, Mapping):
            sub = dict(entry[key]) if isinstance(entry.get(key), dict) else {}
            for k, v in value.items():
                if v is None:
                    sub.pop(k, None)
                else:
                    sub[k] = v
            entry[key] = sub
        elif value is None:
            entry.pop(key, None)
        else:
            entry[key] = value
    return entry


def _check_only_entry_changed(spec: Spec, text: str, name: str, fields: Mapping[str, Any],
                              aliases: list[_Alias]) -> None:
    """Refuse an edit that would change anything but ``controllers.<name>`` (or not it).

    Raises
    ------
    UsageError
        Naming the file, the entry and the alias lines involved.
    """
    def split(t: str) -> tuple[Any, Any]:
        doc = pyyaml.safe_load(t)
        ctrls = doc.get("controllers") if isinstance(doc, dict) else None
        entry = ctrls.pop(name, None) if isinstance(ctrls, dict) else None
        if isinstance(doc, dict) and not ctrls:  # the entry alone in its (new) section
            doc.pop("controllers", None)
        return doc, entry

    try:
        old_rest, old_entry = split(spec.text)
        new_rest, new_entry = split(text)
        same = (old_rest == new_rest
                and _plain(new_entry) == _plain(_expected_entry(old_entry, fields)))
    except pyyaml.YAMLError:
        same = False
    if same:
        return
    where = "; ".join(f"line {a.line + 1}: *{a.name}" for a in aliases)
    hint = (f" (aliases copied: {where})" if where else
            " (YAML anchors, aliases or merge keys tie it to other entries)")
    raise UsageError(f"{spec.path}: cannot write controllers.{name} without changing other "
                     f"parts of the file{hint}; nothing was written. Edit the entry by hand, or "
                     "replace the aliases that refer into it by copies first")


def _plain(value: Any) -> Any:
    """JSON-like comparison form (lists of tuples and numpy numbers as lists and floats)."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, bool) or value is None:
        return value
    try:
        # ruamel writes 1e-05 (YAML 1.2), which PyYAML (YAML 1.1) loads as the string
        # '1e-05'; the spec loader reads it as the number, and so does this comparison
        return float(value)
    except (TypeError, ValueError):
        return value


def _flow_seq(values: Any) -> Any:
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
                sub[k] = _flow_seq(v)
            else:
                sub[k] = v
    elif value is None:
        entry.pop(key, None)
    elif isinstance(value, list) and value and isinstance(value[0], list):
        seq = CommentedSeq()
        for row in value:
            seq.append(_flow_seq(row))
        entry[key] = seq
    elif isinstance(value, list):
        entry[key] = _flow_seq(value)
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

    try:
        load_spec_text(text, path=spec.path)  # never write a spec that would not load
    except SpecError as exc:
        # the problems are in the edited text, not in the file on disk: say so, with the
        # edited text's lines, instead of pointing at spec.path:line
        lines = "\n".join(f"  edited text, line {i.line}: "
                           f"{'.'.join(map(str, i.path)) or '<root>'}: {i.message}"
                           for i in exc.issues)
        raise UsageError(f"{spec.path} was not changed: the edited spec would not load "
                         f"({len(exc.issues)} problem(s)):\n{lines}") from None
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
