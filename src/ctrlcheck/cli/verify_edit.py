"""Narrow a spec's ``verify:`` expectations after new gains are written (``tune --write``).

A spec documents the failures of its current gains with ``expect: fail`` entries, often
as globs over every controller (``simulate.*.settling_time.*``). New gains that no
longer fail those checks would turn them into XPASS (a documented failure that now
passes: exit 1). `stale_expectations` runs the check families those entries name on the
edited spec text and lists, per entry, the check ids it still covers that fail;
`narrow_expectations` rewrites each entry that covers a passing check into entries for
the controllers (or single checks) that still fail, or removes it when none does. Only
the lines of those entries change; the rest of the file stays byte for byte.
"""

from __future__ import annotations

import fnmatch
import os
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import yaml as pyyaml

from ctrlcheck.pipeline import RunOptions, run
from ctrlcheck.spec import Spec, load_spec_text
from ctrlcheck.verify.result import Verdict


@dataclass(frozen=True)
class StaleEntry:
    """A ``verify:`` entry with ``expect: fail`` that covers checks which now pass.

    Parameters
    ----------
    key
        The entry's key (a check id or glob) as written in the spec.
    passing
        Check ids it covers that pass with the new gains (would be XPASS).
    replacement
        Keys that cover exactly the checks that still fail (empty: remove the entry).
    """

    key: str
    passing: tuple[str, ...]
    replacement: tuple[str, ...]


def matches(check_id: str, pattern: str) -> bool:
    """Whether a ``verify:`` key covers a check id (the rule of `ctrlcheck.verify.outcome`).

    Parameters
    ----------
    check_id
        Dotted check id.
    pattern
        A ``verify:`` key: an id, a glob, or a prefix of ids.

    Returns
    -------
    bool
        True when the entry applies to the check.
    """
    return fnmatch.fnmatchcase(check_id, pattern) or check_id == pattern or \
        check_id.startswith(pattern.rstrip("*").rstrip(".") + ".")


def _families_of(keys: Sequence[str]) -> tuple[str, ...]:
    """``--only`` globs for the families the keys name (their first component)."""
    out = []
    for k in keys:
        head = k.split(".", 1)[0]
        out.append("*" if any(ch in head for ch in "*?[") else f"{head}.*")
    return tuple(dict.fromkeys(out))


def _verdicts(text: str, path: Path, only: tuple[str, ...]) -> dict[str, Verdict]:
    """Verdicts (before expectations) of the checks matching ``only`` on spec ``text``."""
    try:  # next to the spec, so that files it names by relative path resolve
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".yaml", dir=path.parent)
    except OSError:  # a read-only folder (--dry-run): the system's temporary folder
        fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".yaml")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        rec = run(tmp, RunOptions(only=only, command="ctrlcheck tune --write (expectations)"))
    finally:
        os.unlink(tmp)
    return {o.result.check_id: o.result.verdict for o in rec.outcomes}


def _replacement(key: str, failing: Sequence[str], covered: Sequence[str]) -> tuple[str, ...]:
    """Keys covering exactly ``failing`` among ``covered``: per controller where possible."""
    parts = key.split(".")
    if len(parts) < 2 or not any(ch in parts[1] for ch in "*?["):
        return tuple(sorted(failing))
    out: list[str] = []
    by_ctrl: dict[str, list[str]] = {}
    for cid in covered:
        by_ctrl.setdefault(cid.split(".")[1], []).append(cid)
    for ctrl, ids in sorted(by_ctrl.items()):
        bad = [c for c in ids if c in failing]
        if bad and len(bad) == len(ids):
            out.append(".".join([parts[0], ctrl, *parts[2:]]))
        else:
            out.extend(sorted(bad))
    return tuple(out)


def stale_expectations(spec: Spec, text: str) -> list[StaleEntry]:
    """Find the ``expect: fail`` entries of ``text`` that cover checks which pass.

    Parameters
    ----------
    spec
        The spec as loaded (its path locates files the spec refers to).
    text
        The new spec text (e.g. with the tuned gains written).

    Returns
    -------
    list of StaleEntry
        One per entry to change, in the spec's order.
    """
    new = load_spec_text(text, path=spec.path)
    keys = [k for k, e in new.model.verify.items() if e.expect == "fail"]
    if not keys:
        return []
    verdicts = _verdicts(text, Path(spec.path), _families_of(keys))
    out = []
    for k in keys:
        covered = [c for c in verdicts if matches(c, k)]
        passing = tuple(c for c in covered if verdicts[c] is Verdict.PASS)
        if passing:
            failing = [c for c in covered if verdicts[c] is not Verdict.PASS]
            out.append(StaleEntry(k, passing, _replacement(k, failing, covered)))
    return out


def _entry_lines(text: str) -> dict[str, tuple[int, int, int, int]]:
    """Per ``verify:`` key: (first line, end line, key column start, key column end)."""
    root = pyyaml.compose(text, Loader=pyyaml.SafeLoader)
    out: dict[str, tuple[int, int, int, int]] = {}
    if not isinstance(root, pyyaml.MappingNode):
        return out
    lines = text.splitlines()
    for k, v in root.value:
        if k.value != "verify" or not isinstance(v, pyyaml.MappingNode):
            continue
        starts = [ck.start_mark.line for ck, _ in v.value]
        last = v.end_mark.line + (1 if v.end_mark.column > 0 else 0)
        for i, (ck, _cv) in enumerate(v.value):
            end = starts[i + 1] if i + 1 < len(starts) else min(last, len(lines))
            if ck.start_mark.line != ck.end_mark.line:
                continue  # a multi-line key: leave it alone
            out[str(ck.value)] = (ck.start_mark.line, end, ck.start_mark.column,
                                  ck.end_mark.column)
    return out


def narrow_expectations(text: str, stale: Sequence[StaleEntry]) -> str:
    """``text`` with each stale entry replaced by its `StaleEntry.replacement` keys.

    Parameters
    ----------
    text
        Spec text.
    stale
        Output of `stale_expectations` for this text.

    Returns
    -------
    str
        The edited text: an entry is copied once per replacement key (same value and
        note), or removed when it has none; comments and other lines are kept.
    """
    lines = text.splitlines(keepends=True)
    spans = _entry_lines(text)
    todo: Mapping[str, StaleEntry] = {s.key: s for s in stale}
    for key, (a, b, c0, c1) in sorted(spans.items(), key=lambda kv: -kv[1][0]):
        s = todo.get(key)
        if s is None:
            continue
        while b > a + 1 and (not lines[b - 1].strip()
                             or lines[b - 1].strip().startswith("#")):
            b -= 1  # comment and blank lines after the entry belong to what follows
        block = lines[a:b]
        first = block[0]
        new: list[str] = []
        for rk in s.replacement:
            new.append(first[:c0] + f'"{rk}"' + first[c1:])
            new.extend(block[1:])
        lines[a:b] = new
    return "".join(lines)


__all__ = ["StaleEntry", "matches", "narrow_expectations", "stale_expectations"]
