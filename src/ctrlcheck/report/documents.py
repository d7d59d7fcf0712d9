"""Machine-readable renderings of runs: one JSON document and JUnit XML."""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from typing import Any

import ctrlcheck
from ctrlcheck.report.summary import result_text
from ctrlcheck.verify.outcome import RunRecord, Status, versions
from ctrlcheck.verify.precision import rounded_result, text


def json_document(records: Sequence[RunRecord], *, command: str,
                  errors: Sequence[dict[str, str]] = ()) -> dict[str, Any]:
    """One JSON document: tool and dependency versions, command, every spec and result."""
    return {
        "tool": {"name": "ctrlcheck", "version": ctrlcheck.__version__},
        "versions": versions(),
        "command": command,
        "specs": [r.to_dict() for r in records],
        "errors": list(errors),
        "exit_code": overall_exit_code(records, errors),
    }


def overall_exit_code(records: Sequence[RunRecord], errors: Sequence[Any] = ()) -> int:
    """4 internal error, else 2 bad spec, else 1 a check failed, else 3 inconclusive, else 0.

    An error is a dict with ``exit_code`` (default 2, a spec that could not be read).
    """
    codes = {int(e.get("exit_code", 2)) if isinstance(e, dict) else 2 for e in errors}
    codes |= {r.exit_code for r in records}
    for c in (4, 2, 1, 3):
        if c in codes:
            return c
    return 0


def _fmt(x: float) -> str:
    """Write an already rounded number (`ctrlcheck.verify.precision`) as its shortest text."""
    return "nan" if x is None or (isinstance(x, float) and math.isnan(x)) else text(x)


def junit_xml(records: Sequence[RunRecord], errors: Sequence[dict[str, str]] = ()) -> str:
    """JUnit XML: one testsuite per spec, one testcase per check.

    Failed checks (and documented failures that now pass) are ``<failure>``;
    inconclusive checks are ``<skipped>`` with the reason; documented failures
    (``expect: fail``) pass and say so in ``<system-out>``. A spec that could
    not be read is a testsuite with one ``<error>``.
    """
    root = ET.Element("testsuites", name="ctrlcheck")
    total = {"tests": 0, "failures": 0, "errors": 0, "skipped": 0}
    for rec in records:
        counts = {"tests": len(rec.outcomes), "failures": 0, "errors": 0, "skipped": 0}
        # no time attribute: the XML is byte-identical for the same spec and versions
        suite = ET.SubElement(root, "testsuite", name=rec.spec_name)
        props = ET.SubElement(suite, "properties")
        ET.SubElement(props, "property", name="file", value=rec.spec_path)
        ET.SubElement(props, "property", name="sha256", value=rec.spec_sha256)
        for k, v in rec.versions.items():
            ET.SubElement(props, "property", name=f"version.{k}", value=v)
        for o in rec.outcomes:
            r = rounded_result(o.result)  # the digits its computation guarantees
            case = ET.SubElement(suite, "testcase", classname=rec.spec_name, name=r.check_id,
                                 time="0")
            text = f"{result_text(r, _fmt)} [{r.equation}]"  # the words of the reports
            if o.status is Status.FAILED:
                counts["failures"] += 1
                f = ET.SubElement(case, "failure", message=f"{r.check_id}: {r.verdict.value}",
                                  type="CheckFailed")
                f.text = text
            elif o.status is Status.XPASS:
                counts["failures"] += 1
                f = ET.SubElement(case, "failure", type="UnexpectedPass",
                                  message=f"{r.check_id}: documented failure now passes; "
                                  "remove `expect: fail` from the spec")
                f.text = text
            elif o.status is Status.INCONCLUSIVE:
                counts["skipped"] += 1
                reason = str(r.details.get("reason", "inconclusive"))
                ET.SubElement(case, "skipped", message=f"inconclusive: {reason}")
            out = ET.SubElement(case, "system-out")
            out.text = text + (f" (expected {o.expect}: {o.note})" if o.expect != "pass" else "")
        for k in counts:
            suite.set(k, str(counts[k]))
            total[k] += counts[k]
    for e in errors:
        internal = e.get("kind") == "internal"
        suite = ET.SubElement(root, "testsuite", name=e["spec"], tests="1", failures="0",
                              errors="1", skipped="0", time="0")
        case = ET.SubElement(suite, "testcase", classname=e["spec"], name="load", time="0")
        err = ET.SubElement(case, "error", message="internal error" if internal else "bad spec",
                            type="InternalError" if internal else "SpecError")
        err.text = e["error"] + (f"\n{e['traceback']}" if e.get("traceback") else "")
        total["tests"] += 1
        total["errors"] += 1
    for k, n in total.items():
        root.set(k, str(n))
    _escape_control(root)
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") \
        + "\n"


_CONTROL = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f]")


def _escape_control(root: ET.Element) -> None:
    r"""Show control characters (not allowed in XML 1.0) as ``\x1b`` escapes, in place."""

    def esc(text: str) -> str:
        return _CONTROL.sub(lambda m: f"\\x{ord(m.group()):02x}", text)

    for el in root.iter():
        if el.text:
            el.text = esc(el.text)
        for k, v in el.attrib.items():
            el.set(k, esc(v))
