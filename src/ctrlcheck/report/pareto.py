"""The settling-time / peak-effort trade-off of ``ctrlcheck tune --pareto N`` as a report page.

`pareto_svg` draws the front in the style of `ctrlcheck.report.plots` (same width,
Okabe–Ito palette, fixed SVG hash salt, no date: the same front gives the same bytes);
`pareto_page` writes it with the table of the front's points as Markdown (SVG linked)
and standalone HTML (SVG inlined, its element ids scoped with `plots.scoped` so that
the page never repeats an id). `saved_figures` finds the fronts written into a report
folder, so that the spec's own report shows them under "Figures".
"""

from __future__ import annotations

import html
import io
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ctrlcheck.report import plots
from ctrlcheck.spec import Spec
from ctrlcheck.tune.pareto import ParetoFront
from ctrlcheck.tune.results import Evaluation, gains_fields

X_LABEL = "largest 2 % settling time (s)"
Y_LABEL = "peak command / effort limit"


def pareto_svg(front: ParetoFront, *, tuned: Evaluation | None = None,
               baseline: Evaluation | None = None, title: str = "") -> str:
    """Draw the front as SVG text.

    Parameters
    ----------
    front
        Output of `ctrlcheck.tune.pareto.pareto_front`.
    tuned, baseline
        The tuned gains and the spec's gains, drawn as single markers (the tuned one
        only when feasible).
    title
        Figure title (shortened to the report's width).

    Returns
    -------
    str
        ``<svg ...>`` text, byte-identical for the same input.
    """
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(plots.WIDTH, 3.6))
    if front.cloud:
        c = np.array(front.cloud)
        ax.plot(c[:, 0], c[:, 1], ".", color="0.65", ms=4,
                label="non-dominated points evaluated")
    if front.points:
        p = np.array([[q[front.x], q[front.y]] for q in front.points])
        ax.plot(p[:, 0], p[:, 1], "o-", color=plots.PALETTE[0], ms=5,
                label="ε-constraint optima (front)")
    if tuned is not None and tuned.feasible:
        ax.plot([tuned.indices[front.x]], [tuned.indices[front.y]], "*",
                color=plots.PALETTE[1], ms=11, label="tuned")
    if baseline is not None:
        ax.plot([baseline.indices[front.x]], [baseline.indices[front.y]], "s",
                color=plots.PALETTE[2], ms=6, label="spec's gains")
    ax.set_xlabel(X_LABEL)
    ax.set_ylabel(Y_LABEL)
    ax.set_xscale("log")
    ax.grid(True, which="both", lw=0.4, color="0.9")
    if title:
        ax.set_title(title if len(title) <= plots.TITLE_MAX
                     else title[:plots.TITLE_MAX - 1].rstrip() + "…")
    ax.legend(loc="best")
    buf = io.StringIO()
    fig.savefig(buf, format="svg", bbox_inches="tight", metadata={"Date": None})
    plt.close(fig)
    text = buf.getvalue()
    start = text.find("<svg")
    return text[start:] if start >= 0 else text


@dataclass(frozen=True)
class ParetoPage:
    """The report page of one Pareto run: Markdown (links the SVG) and HTML (inlines it).

    Attributes
    ----------
    markdown, html
        The two documents.
    svg
        The figure, to be written as the file the Markdown links.
    """

    markdown: str
    html: str
    svg: str


def _rows(front: ParetoFront) -> list[list[str]]:
    out = []
    for p in front.points:
        g = p["gains"]
        out.append([f"{p['epsilon']:.3g}", f"{p[front.x]:.4g}", f"{p[front.y]:.4g}",
                    ", ".join(f"{v:g}" for v in g["Kp"]), ", ".join(f"{v:g}" for v in g["Kv"]),
                    ", ".join(f"{v:g}" for v in g.get("Ki", [])) or "—"])
    return out


HEAD = ["ε (cap on peak/limit)", "settling (s)", "peak/limit", "Kp", "Kv", "Ki"]


def pareto_page(front: ParetoFront, *, title: str, command: str, svg_name: str,
                tuned: Evaluation | None = None, baseline: Evaluation | None = None,
                scope: str = "fig-pareto") -> ParetoPage:
    """Markdown and HTML of the trade-off: the command, the figure, the front's points.

    Parameters
    ----------
    front
        Output of `ctrlcheck.tune.pareto.pareto_front`.
    title
        Page and figure title (e.g. ``"<spec>: pid"``).
    command
        The command line that produced it (shown verbatim, escaped in HTML).
    svg_name
        File name the Markdown links the SVG as (written next to the page).
    tuned, baseline
        The tuned gains and the spec's gains.
    scope
        Prefix of the SVG's element ids in the HTML page.

    Returns
    -------
    ParetoPage
        The two documents and the SVG file's text.
    """
    svg = pareto_svg(front, tuned=tuned, baseline=baseline, title=title)
    rows = _rows(front)
    extra: list[tuple[str, Mapping[str, Any]]] = []
    for label, e in (("tuned", tuned), ("spec's gains", baseline)):
        if e is not None:
            extra.append((label, {"settling": e.indices[front.x], "effort": e.indices[front.y],
                                  **gains_fields(e.gains)}))
    md = [f"# {title}: settling time vs peak effort", "", f"`{command}`", "",
          f"![Pareto front]({svg_name})", "",
          "| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)]
    md += ["| " + " | ".join(r) + " |" for r in rows]
    for label, v in extra:
        md.append(f"| {label} | {v['settling']:.4g} | {v['effort']:.4g} | "
                  + " | ".join(", ".join(f"{x:g}" for x in v.get(k, [])) or "—"
                               for k in ("Kp", "Kv", "Ki")) + " |")
    md += ["", _caption(front), ""]
    h = html.escape
    body = [f"<h1>{h(title)}: settling time vs peak effort</h1>",
            f"<p><code>{h(command)}</code></p>",
            f"<figure>{plots.scoped(svg, scope)}<figcaption>{h(_caption(front))}</figcaption>"
            "</figure>", "<table><thead><tr>" + "".join(f"<th>{h(c)}</th>" for c in HEAD)
            + "</tr></thead><tbody>"]
    body += ["<tr>" + "".join(f"<td>{h(c)}</td>" for c in r) + "</tr>" for r in rows]
    body.append("</tbody></table>")
    page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>{h(title)}</title></head><body>\n" + "\n".join(body) + "\n</body></html>\n")
    return ParetoPage("\n".join(md), page, svg)


def _caption(front: ParetoFront) -> str:
    levels = ", ".join(f"{v:.3g}" for v in front.levels)
    return (f"Each front point minimizes the settling time with the peak command at most ε "
            f"times the effort limit (ε = {levels}) under the same constraints as the tuning "
            f"run; grey: the non-dominated points of every evaluation (feasible ones).")


def points_table(front: ParetoFront) -> Sequence[Sequence[str]]:
    """Return the front's rows as printed in the page (for the command's text output).

    Parameters
    ----------
    front
        Output of `ctrlcheck.tune.pareto.pareto_front`.

    Returns
    -------
    sequence of sequence of str
        One row per front point, columns as `HEAD`.
    """
    return _rows(front)


def saved_figures(spec: Spec, folder: Path) -> list[dict[str, str]]:
    """Find the fronts ``tune --pareto`` wrote for this spec's controllers into a report folder.

    Parameters
    ----------
    spec
        The spec being reported.
    folder
        The report folder (``verify --report DIR`` / ``report --out DIR``).

    Returns
    -------
    list of dict
        One figure per ``<stem>-<controller>-pareto.svg`` found for a controller of the
        spec, in the form check families use for ``artifacts["figures"]`` (key, title,
        caption, svg), by controller name.
    """
    stem = Path(str(spec.path)).stem
    out = []
    for name in sorted(spec.model.controllers):
        path = folder / f"{stem}-{name}-pareto.svg"
        if not path.is_file():
            continue
        svg = path.read_text(encoding="utf-8")
        start = svg.find("<svg")
        if start < 0:
            continue
        out.append({"key": f"pareto-{name}", "svg": svg[start:],
                    "title": f"{name}: settling time vs peak effort (ctrlcheck tune --pareto)",
                    "caption": f"The front {path.name} holds, written by ctrlcheck tune "
                               f"--pareto; its table is in {path.with_suffix('.md').name}."})
    return out


__all__ = ["HEAD", "ParetoPage", "pareto_page", "pareto_svg", "points_table", "saved_figures"]
