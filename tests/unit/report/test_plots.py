"""The figures of `ctrlcheck.report.plots` on synthetic data, read back as SVG (no browser).

Oracles: the SVG parses as XML; the text elements (fonts are kept as text) name every axis
with its unit and every legend entry; matplotlib draws one ``<use>`` per scatter point, so
the number of plotted starts must equal the number of runs the caller gave (boundary runs
left out); figures are byte-identical when drawn twice and carry no date; `scoped` makes
the ids of several figures unique on one page without breaking a reference.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from ctrlcheck.report import plots

SVG = "{http://www.w3.org/2000/svg}"
XLINK = "{http://www.w3.org/1999/xlink}href"


def _root(svg: str) -> ET.Element:
    root = ET.fromstring(svg)
    assert root.tag == SVG + "svg"
    return root


def _texts(svg: str) -> list[str]:
    return [t.text or "" for t in _root(svg).iter(SVG + "text")]


def _markers(svg: str, collection: int) -> int:
    """Number of points drawn by the ``collection``-th scatter (PathCollection_<k>)."""
    root = _root(svg)
    group = next(g for g in root.iter(SVG + "g") if g.get("id") == f"PathCollection_{collection}")
    return sum(1 for _ in group.iter(SVG + "use"))


def _ids_and_refs(svg: str) -> tuple[list[str], set[str]]:
    ids = re.findall(r'\bid="([^"]+)"', svg)
    refs = set(re.findall(r'href="#([^"]+)"', svg)) | set(re.findall(r"url\(#([^)]+)\)", svg))
    return ids, refs


def test_pole_map_labels_and_one_marker_per_pole() -> None:
    series = {"lqr": [[-1.0, 2.0], [-1.0, -2.0], [-3.0, 0.0]], "place": [[-0.5, 0.0]]}
    svg = plots.pole_map(series)
    texts = _texts(svg)
    assert {"Re λ (1/s)", "Im λ (rad/s)", "Closed-loop poles", "lqr", "place"} <= set(texts)
    assert _markers(svg, 1) == 3 and _markers(svg, 2) == 1


def test_pole_map_without_series_has_no_legend() -> None:
    texts = _texts(plots.pole_map({}, title="nothing"))
    assert "nothing" in texts and "Re λ (1/s)" in texts
    assert not [t for t in texts if t in ("lqr", "place")]


@pytest.mark.slow
def test_long_titles_are_cut_with_an_ellipsis() -> None:
    title = "x" * (plots.TITLE_MAX + 10)
    texts = _texts(plots.pole_map({"k": [[-1.0, 0.0]]}, title=title))
    cut = [t for t in texts if t.startswith("xxx")]
    assert cut == ["x" * (plots.TITLE_MAX - 1) + "…"]


def _trajectory(*, inputs: bool, limits: list[float]) -> str:
    t = np.linspace(0.0, 2.0, 41)
    q = np.column_stack([np.sin(t), 0.1 * t])
    return plots.trajectory(
        t, coordinates=["theta", "x"], units=["rad", "m"], q=q,
        qd=np.gradient(q, t, axis=0), q_ref=np.tile([1.0, 0.2], (len(t), 1)),
        inputs=["u1", "u2"] if inputs else [], input_units=["N m", "N"] if inputs else [],
        u=np.column_stack([np.cos(t), -np.cos(t)]) if inputs else np.zeros((len(t), 0)),
        limits=limits, title="pd: simulated closed loop")


def test_trajectory_names_every_axis_with_its_units() -> None:
    texts = _texts(_trajectory(inputs=True, limits=[2.5, float("nan")]))
    for label in ("t (s)", "position (m, rad)", "velocity (m/s, rad/s)", "input (N, N m)",
                  "theta (rad)", "x (m)", "theta_dot (rad/s)", "x_dot (m/s)", "theta target",
                  "u1 (N m)", "u2 (N)", "u1 limit ±2.5 N m", "pd: simulated closed loop"):
        assert label in texts, label
    assert not [t for t in texts if t.startswith("u2 limit")]  # NaN: no limit drawn


def test_trajectory_without_inputs_has_two_panels() -> None:
    texts = _texts(_trajectory(inputs=False, limits=[]))
    assert "position (m, rad)" in texts and "velocity (m/s, rad/s)" in texts
    assert not [t for t in texts if t.startswith("input")]
    assert texts.count("t (s)") == 1


def test_time_series_one_panel_per_signal_group() -> None:
    t = np.linspace(0.0, 1.0, 11)
    svg = plots.time_series(t, {"angle (deg)": np.column_stack([t, 2 * t]),
                                "rate (deg/s)": np.ones_like(t)}, ["a", "b"], title="sweep")
    texts = _texts(svg)
    assert {"angle (deg)", "rate (deg/s)", "t (s)", "sweep", "a", "b"} <= set(texts)


def test_ellipse_with_simulated_starts() -> None:
    pts = [[0.1, 0.0], [0.0, 0.2], [-0.1, -0.1]]
    svg = plots.ellipse([[4.0, 0.0], [0.0, 1.0]], labels=("theta (rad)", "theta_dot (rad/s)"),
                        title="slice", points=pts)
    texts = _texts(svg)
    assert {"theta (rad)", "theta_dot (rad/s)", "xᵀPx = 1", "simulated starts"} <= set(texts)
    assert _markers(svg, 1) == 3
    assert "simulated starts" not in _texts(plots.ellipse(
        [[4.0, 0.0], [0.0, 1.0]], labels=("a (m)", "b (m/s)"), title="slice"))


def test_roa_slice_plots_inner_runs_only() -> None:
    runs = ([{"start": [0.1 * k, 0.0, 0.05], "converged": True, "where": "inside"}
             for k in range(4)]
            + [{"start": [1.0, 1.0, 0.0], "converged": False, "where": "outside"},
               {"start": [0.5, 0.5, 0.0], "converged": True, "where": "boundary"}])
    sim = {"P_slice": [[2.0, 0.3], [0.3, 1.0]], "slice": ["e_q1", "q1_dot"],
           "x_star_slice": [0.0, 0.0], "states": ["e_q1", "z", "q1_dot"], "runs": runs}
    svg = plots.roa_slice(sim, title="pd: certified region of attraction (slice)")
    texts = _texts(svg)
    assert {"e_q1", "q1_dot", "certified (slice)", "converges", "diverges"} <= set(texts)
    assert _markers(svg, 1) == 4 and _markers(svg, 2) == 1  # the boundary run is left out
    only_good = plots.roa_slice({**sim, "runs": runs[:4]}, title="t")
    assert "diverges" not in _texts(only_good)


@pytest.mark.slow
def test_figures_are_deterministic_and_undated() -> None:
    a = _trajectory(inputs=True, limits=[1.0, 1.0])
    b = _trajectory(inputs=True, limits=[1.0, 1.0])
    assert a == b
    assert "<dc:date>" not in a and not re.search(r"\b20\d\d-[01]\d-[0-3]\d", a)
    assert a.startswith("<svg")  # no XML prolog: the figure is inlined as is


@pytest.mark.slow
@pytest.mark.parametrize("make", [
    lambda: plots.pole_map({"k": [[-1.0, 0.0]]}),
    lambda: _trajectory(inputs=True, limits=[1.0, 1.0]),
])
def test_scoped_ids_are_unique_across_figures(make) -> None:
    one, two = make(), make()
    ids, _ = _ids_and_refs(one + two)
    assert len(ids) > len(set(ids))  # matplotlib repeats its ids from figure to figure
    a, b = plots.scoped(one, "fig-a"), plots.scoped(two, "fig-b")
    ids, _ = _ids_and_refs(a + b)
    assert len(ids) == len(set(ids))
    for svg, prefix in ((a, "fig-a"), (b, "fig-b")):
        own, used = _ids_and_refs(svg)
        assert used <= set(own)  # every reference still resolves, inside its own figure
        assert all(i.startswith(prefix + "-") for i in own)
    _root(a)
    _root(b)


def test_scoped_leaves_a_figure_without_ids_alone() -> None:
    svg = '<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0 0"/></svg>'
    assert plots.scoped(svg, "fig-x") == svg
