"""Where each key of a spec is: ``{key path: (line, column)}`` maps built from ``yaml.compose``.

Also the checks made on the YAML node graph before anything else reads it (aliases,
huge integers, depth) and the translation of pydantic errors into spec messages.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import yaml

from ctrlcheck.errors import SpecError
from ctrlcheck.spec import limits

__all__ = ["Locations", "Path_", "check_yaml_graph", "clean_loc", "line_map", "locate",
           "nonfinite_values", "pydantic_message"]

Path_ = tuple[str | int, ...]
Locations = Mapping[Path_, tuple[int, int]]


def locate(locations: Locations, path: Path_) -> tuple[int | None, int | None]:
    """Return the (line, column) of ``path``, or of its nearest located ancestor.

    Parameters
    ----------
    locations
        The spec's line map (`line_map`).
    path
        A key path such as ``("plant", "params", "m")``.

    Returns
    -------
    tuple
        1-based (line, column), or (None, None) when nothing of the path is located.
    """
    p = tuple(path)
    while p:
        if p in locations:
            return locations[p]
        p = p[:-1]
    return locations.get((), (None, None))


def line_map(node: yaml.Node, path: Path_, out: dict[Path_, tuple[int, int]],
             issues: list[tuple[Path_, str, tuple[int, int]]]) -> None:
    """Record the (line, column) of every key path under ``node`` into ``out``.

    Parameters
    ----------
    node
        A node of ``yaml.compose``.
    path
        Its key path.
    out
        The map being built, ``{key path: (line, column)}`` (1-based).
    issues
        Receives ``(path, message, (line, column))`` for each duplicate key.
    """
    out[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
    if isinstance(node, yaml.MappingNode):
        seen: set[str] = set()
        for k, v in node.value:
            key = k.value if isinstance(k, yaml.ScalarNode) else str(k)
            if key in seen:
                issues.append((path + (key,), "duplicate key (YAML keeps only the last one)",
                               (k.start_mark.line + 1, k.start_mark.column + 1)))
            seen.add(key)
            out[path + (key,)] = (k.start_mark.line + 1, k.start_mark.column + 1)
            line_map(v, path + (key,), out, issues)
            # keep the key's own position (more useful than the value's) for the path
            out[path + (key,)] = (k.start_mark.line + 1, k.start_mark.column + 1)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            line_map(v, path + (i,), out, issues)


_INT_TAG = "tag:yaml.org,2002:int"


def check_yaml_graph(root: yaml.Node, fname: str) -> None:
    """Bound the document before anything walks it (iteratively, no recursion).

    No recursive alias, at most `limits.MAX_YAML_NODES` nodes once aliases are expanded, at
    most `limits.MAX_YAML_DEPTH` levels, integers of at most `limits.MAX_INT_DIGITS` digits.
    """

    def err(node: yaml.Node, message: str) -> SpecError:
        return SpecError.single(fname, (), message, line=node.start_mark.line + 1,
                                column=node.start_mark.column + 1)

    def children(node: yaml.Node) -> list[yaml.Node]:
        if isinstance(node, yaml.MappingNode):
            return [x for kv in node.value for x in kv]
        if isinstance(node, yaml.SequenceNode):
            return list(node.value)
        return []

    size: dict[int, int] = {}  # id(node) -> expanded size
    on_path: set[int] = set()
    stack: list[tuple[yaml.Node, int, bool]] = [(root, 1, False)]
    while stack:
        node, depth, done = stack.pop()
        key = id(node)
        if done:
            on_path.discard(key)
            total = 1 + sum(size[id(c)] for c in children(node))
            if total > limits.MAX_YAML_NODES:
                raise err(node, f"the YAML expands to more than {limits.MAX_YAML_NODES} nodes "
                          f"(aliases re-use what an anchor names; "
                          f"{limits.named('MAX_YAML_NODES')})")
            size[key] = total
            continue
        if key in on_path:
            raise err(node, "recursive YAML alias (an anchor used inside itself)")
        if key in size:
            continue
        if depth > limits.MAX_YAML_DEPTH:
            raise err(node, f"the YAML is nested more than {limits.MAX_YAML_DEPTH} levels "
                      f"deep ({limits.named('MAX_YAML_DEPTH')})")
        if isinstance(node, yaml.ScalarNode):
            if node.tag == _INT_TAG and len(node.value) > limits.MAX_INT_DIGITS:
                raise err(node, f"an integer with {len(node.value)} digits "
                          f"({limits.named('MAX_INT_DIGITS')})")
            size[key] = 1
            continue
        on_path.add(key)
        stack.append((node, depth, True))
        stack.extend((c, depth + 1, False) for c in children(node))


def nonfinite_values(data: Any) -> list[tuple[Path_, str]]:
    """Paths of non-finite floats (``.inf``, ``1e999``) anywhere in the document."""
    out: list[tuple[Path_, str]] = []
    stack: list[tuple[Any, Path_]] = [(data, ())]
    seen: set[int] = set()
    while stack:
        cur, path = stack.pop()
        if isinstance(cur, float) and not np.isfinite(cur):
            out.append((path, f"every number must be finite (found {cur})"))
        elif isinstance(cur, dict | list) and id(cur) not in seen:
            seen.add(id(cur))
            items = cur.items() if isinstance(cur, dict) else enumerate(cur)
            stack.extend((v, path + (k,)) for k, v in items if isinstance(k, str | int))
    return sorted(out)


def clean_loc(loc: tuple[Any, ...], data: Any) -> Path_:
    """Drop pydantic's union tags from an error location so it is a key path."""
    out: list[str | int] = []
    cur = data
    for part in loc:
        if isinstance(cur, Mapping) and part in cur:
            out.append(part)
            cur = cur[part]
        elif isinstance(cur, list) and isinstance(part, int) and part < len(cur):
            out.append(part)
            cur = cur[part]
        elif isinstance(cur, Mapping) and isinstance(part, str) and part not in cur and (
            part in {"serial_dh", "lagrangian", "matrices", "linear", "urdf", "torque", "dc_motor",
                     "state_feedback", "pd", "pid", "pid_tanh"}
            or part.startswith(("list[", "str", "int", "float", "function-", "UncertainParameter",
                                "literal[", "Distribution"))
        ):
            continue  # union member tag
        elif isinstance(part, str) and part.startswith(("list[", "str", "int", "float",
                                                         "UncertainParameter", "function-",
                                                         "literal[", "Distribution")):
            continue
        else:
            out.append(part)
            cur = None
    return tuple(out)


def pydantic_message(err: Mapping[str, Any]) -> str:
    """Return the spec message for one pydantic error (what was expected, what was found).

    Parameters
    ----------
    err
        One item of ``ValidationError.errors()``.

    Returns
    -------
    str
        The message, without location.
    """
    typ = err.get("type", "")
    if typ == "extra_forbidden":
        return "unknown key"
    if typ == "missing":
        return "required field is missing"
    if typ == "union_tag_invalid":
        ctx = err.get("ctx", {})
        return f"unknown kind {ctx.get('tag')!r}; expected one of {ctx.get('expected_tags')}"
    if typ == "literal_error":
        ctx = err.get("ctx", {})
        return f"expected one of {ctx.get('expected')}, found {err.get('input')!r}"
    if typ == "string_pattern_mismatch":
        return f"{err.get('input')!r} does not match the pattern {err['ctx']['pattern']}"
    return f"{err.get('msg', 'invalid')} (found {err.get('input')!r})"
