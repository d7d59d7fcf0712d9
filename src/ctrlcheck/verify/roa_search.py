"""The branch and bound of the region-of-attraction certificate (`ctrlcheck.verify.roa`).

A level ρ is *closed* when boxes (in z, e = T z) covering the cube around
{V ≤ ρ} are each proved either outside the sublevel set (V > ρ on the box) or
to have V̇ < 0 on it (`ctrlcheck.verify.roa_enclosures`). The search runs in
`ctrlcheck.verify.rounded.RoundedBoxes` (numpy, outward rounded): a closed level
is a proof, not a candidate for one. `prove` re-checks leaves one by one in arb
(an independent second arithmetic, used by the tests and on request).

Nothing here decides a verdict, and nothing here depends on time: every budget
counts boxes (`search`'s ``max_boxes``, the share of each level, `prove`'s
``max_boxes``), so the same input gives the same result on any machine and under
any load. Wall times are measured for the ``time_s`` / ``s`` report fields only; an
optional `ctrlcheck.verify.wallclock.WallClock` can stop a run (an error, never a
different result).
"""

from __future__ import annotations

import itertools
import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ctrlcheck.verify._intervals import arb_negative_definite
from ctrlcheck.verify.roa_arith import ArbOps, VectorOps, matvec
from ctrlcheck.verify.roa_enclosures import (
    Enclosures,
    Frame,
    ZBox,
    f_values,
    v_lower,
    vdot_upper,
)
from ctrlcheck.verify.roa_meanvalue import linear_form, remainder_form
from ctrlcheck.verify.wallclock import WallClock

Array = NDArray[np.float64]
Leaf = tuple[Array, Array, int]

#: proof tags: how a box was closed
OUTSIDE, NATURAL, CENTRED, LINEAR, REMAINDER = 1, 2, 3, 4, 5
TAG_NAMES = {OUTSIDE: "outside", NATURAL: "natural", CENTRED: "centred", LINEAR: "linearization",
             REMAINDER: "quadratic+remainder"}
#: A box side this many times wider than the side chosen for the split is split instead.
SLIVER = 4.0


@dataclass
class SearchResult:
    """Outcome of the search: the highest closed (proved) level and the bracket.

    Parameters
    ----------
    level_lower
        Largest level closed (proved in rounded arithmetic).
    level_upper
        Lowest V of a point found with V̇ >= 0 (inf if none).
    counterexample
        That point (e coordinates), or None.
    closed
        The bracket reached the gap (else the budget ran out).
    stopped
        Why the search stopped: ``"gap"`` (the bracket closed or the whole search box
        is certified), ``"goal"`` (a level >= the goal closed) or ``"budget"`` (the
        boxes of ``max_boxes`` were spent).
    """

    level_lower: float
    level_upper: float
    counterexample: Array | None
    closed: bool
    leaves: list[Leaf] = field(default_factory=list)
    boxes: int = 0
    time_s: float = 0.0
    restarts: int = 0
    cube: float = 0.0
    by_tag: dict[str, int] = field(default_factory=dict)
    levels_tried: list[dict[str, Any]] = field(default_factory=list)
    stopped: str = "budget"


def cube_half(frame: Frame, rho: float) -> float:
    """Half-width of a z-cube containing {zᵀMz z <= ρ} (λmin(Mz) ≈ 1, with margin).

    Parameters
    ----------
    frame
        The coordinates.
    rho
        The level.

    Returns
    -------
    float
        The half-width (checked in arb by `covered_cube_ok`).
    """
    lam = float(np.linalg.eigvalsh(0.5 * (frame.Mz + frame.Mz.T))[0])
    return math.sqrt(rho / (lam * (1 - 1e-6)))


@dataclass
class _Batch:
    """The tags of one batch of boxes, V's lower ends and where to split the rest."""

    tags: Array
    vlo: Array
    width: Array


def _classify(enc: Enclosures, frame: Frame, lo: Array, hi: Array, rho: float,
              wstar: Array) -> _Batch:
    """Tag each box: outside, closed by a form (tag), or 0 (to split)."""
    k, nx = lo.shape
    tags = np.zeros(k, dtype=int)
    width = np.full((k, nx), np.inf)
    with np.errstate(all="ignore"):
        vlo = np.asarray(v_lower(frame, ZBox(frame, lo, hi, VectorOps(k))), float)
        tags[vlo > rho] = OUTSIDE
        idx = np.nonzero(tags == 0)[0]
        if len(idx):
            zs = ZBox(frame, lo[idx], hi[idx], VectorOps(len(idx)))
            nat, cen = vdot_upper(enc, frame, zs)
            assert zs.width is not None
            width[idx] = np.where(np.isfinite(zs.width), zs.width, np.inf)
            tags[idx[nat < 0]] = NATURAL
            tags[idx[(nat >= 0) & (cen < 0)]] = CENTRED
        # the mean-value matrix form last, on every box the others left open (it is the
        # one that closes boxes where the input saturates: `linear_form`)
        for tag, form in ((REMAINDER, remainder_form), (LINEAR, linear_form)):
            idx = np.nonzero(tags == 0)[0]
            if len(idx):
                zs = ZBox(frame, lo[idx], hi[idx], VectorOps(len(idx)))
                r = form(enc, frame, zs, wstar)
                ok = r if tag == LINEAR else (r < 0)
                tags[idx[np.asarray(ok, bool)]] = tag
    return _Batch(tags, vlo, width)


def _refute(enc: Enclosures, frame: Frame, lo: Array, hi: Array, rho: float
            ) -> tuple[float, Array] | None:
    """Return a box centre with V <= ρ and V̇ >= 0 (floats), the one with the lowest V."""
    ce = (0.5 * (lo + hi)) @ frame.T.T
    fc = enc.f_points(ce)
    vd = 2 * np.einsum("bi,bi->b", ce @ frame.P, fc)
    V = np.einsum("bi,bi->b", ce @ frame.P, ce)
    bad = (vd >= 0) & (V > 0) & (V <= rho)
    if not np.any(bad):
        return None
    j = int(np.argmin(np.where(bad, V, np.inf)))
    return float(V[j]), ce[j].copy()


def _split(lo: Array, hi: Array, width: Array) -> tuple[Array, Array]:
    """Halve each box where the centred form loses most (|∂V̇/∂z_k| r_k).

    Unless a side is much wider than the others: that one is halved (keeps boxes
    from degenerating into slivers).
    """
    ext = hi - lo
    dim = np.argmax(np.where(np.isfinite(width), width, -1.0), axis=1)
    rows = np.arange(len(lo))
    wide = ext.max(axis=1) > SLIVER * ext[rows, dim]
    dim = np.where(wide | ~np.isfinite(width).all(axis=1), np.argmax(ext, axis=1), dim)
    mid = 0.5 * (lo[rows, dim] + hi[rows, dim])
    h1, l2 = hi.copy(), lo.copy()
    h1[rows, dim] = mid
    l2[rows, dim] = mid
    return np.concatenate([lo, l2]), np.concatenate([h1, hi])


@dataclass
class Attempt:
    """Outcome of one level: ``closed``, ``refuted`` or ``budget``."""

    status: str
    boxes: int
    v_bad: float = math.inf
    cex: Array | None = None


class Tree:
    """The boxes of the branch and bound, kept across levels.

    A box on which V̇ < 0 is proved stays closed at every level; a box with V > ρ
    (its lower end of V is kept) is reopened when a higher level is tried, and the
    boxes still to split are tested again at the next level. So raising or lowering
    ρ never repeats the work done; the cube |z_k| <= h (doubled when a level needs
    more, `grow`) is partitioned by the closed, outside and pending boxes at all
    times.

    Parameters
    ----------
    nx
        Dimension.
    h
        Initial half-width of the cube.
    """

    def __init__(self, nx: int, h: float):
        self.h = h
        e = np.zeros((0, nx))
        self.closed: list[Leaf] = []
        self.out_lo, self.out_hi, self.out_v = e, e, np.zeros(0)
        self.pend_lo, self.pend_hi = np.full((1, nx), -h), np.full((1, nx), h)

    def grow(self, h: float) -> None:
        """Double the cube until its half-width reaches ``h``.

        The cube [−2h₀, 2h₀]ⁿ is the old one plus the 3ⁿ − 1 cells of the grid
        {[−2h₀, −h₀], [−h₀, h₀], [h₀, 2h₀]}ⁿ other than the centre, which become
        pending: the boxes still partition the cube.

        Parameters
        ----------
        h
            The half-width needed.
        """
        nx = self.pend_lo.shape[1]
        while self.h < h:
            h0 = self.h
            cells = np.array(list(itertools.product((0, 1, 2), repeat=nx)))
            cells = cells[np.any(cells != 1, axis=1)]
            edges_lo = np.array([-2 * h0, -h0, h0])
            edges_hi = np.array([-h0, h0, 2 * h0])
            self.pend_lo = np.concatenate([self.pend_lo, edges_lo[cells]])
            self.pend_hi = np.concatenate([self.pend_hi, edges_hi[cells]])
            self.h = 2 * h0

    def leaves(self) -> list[Leaf]:
        """Return the closed and outside boxes (a cover of the cube once nothing is pending).

        Returns
        -------
        list
            (lo, hi, tag) per box.
        """
        return self.closed + [(self.out_lo[i], self.out_hi[i], OUTSIDE)
                              for i in range(len(self.out_v))]

    def reopen(self, rho: float) -> None:
        """Move the outside boxes with V's lower end <= ρ back to the pending ones."""
        back = self.out_v <= rho
        if np.any(back):
            self.pend_lo = np.concatenate([self.out_lo[back], self.pend_lo])
            self.pend_hi = np.concatenate([self.out_hi[back], self.pend_hi])
            keep = ~back
            self.out_lo, self.out_hi, self.out_v = (self.out_lo[keep], self.out_hi[keep],
                                                    self.out_v[keep])

    def store(self, lo: Array, hi: Array, b: _Batch) -> None:
        """Keep the tagged boxes of a batch."""
        out = b.tags == OUTSIDE
        self.out_lo = np.concatenate([self.out_lo, lo[out]])
        self.out_hi = np.concatenate([self.out_hi, hi[out]])
        self.out_v = np.concatenate([self.out_v, b.vlo[out]])
        self.closed.extend((lo[i], hi[i], int(b.tags[i]))
                           for i in np.nonzero(b.tags > OUTSIDE)[0])


def attempt(enc: Enclosures, frame: Frame, tree: Tree, rho: float, *, max_boxes: int,
            wstar: Array, batch: int = 2048, clock: WallClock | None = None,
            done: int = 0) -> Attempt:
    """Try to close level ρ by branch and bound over the tree's boxes (rigorous arithmetic).

    Parameters
    ----------
    enc, frame
        Programs and coordinates.
    tree
        The boxes (updated in place).
    rho
        The level.
    max_boxes
        Budget of boxes (work: the outcome does not depend on the machine's speed).
    wstar
        w(0).
    batch
        Boxes evaluated at once.
    clock, done
        Optional wall-clock limit, checked between batches (reaching it raises
        `ctrlcheck.errors.WallClockLimit`), and the boxes evaluated before this level
        (for its message).

    Returns
    -------
    Attempt
        ``closed`` (the tree's leaves prove the level, given `covered_cube_ok`),
        ``refuted`` with a float counterexample, or ``budget``.
    """
    tree.grow(cube_half(frame, rho))
    tree.reopen(rho)
    boxes = 0
    while len(tree.pend_lo):
        if boxes >= max_boxes:
            return Attempt("budget", boxes)
        if clock is not None:
            clock.check(f"{done + boxes} boxes")
        k = min(len(tree.pend_lo), batch)
        lo, hi = tree.pend_lo[:k], tree.pend_hi[:k]
        tree.pend_lo, tree.pend_hi = tree.pend_lo[k:], tree.pend_hi[k:]
        b = _classify(enc, frame, lo, hi, rho, wstar)
        boxes += k
        tree.store(lo, hi, b)
        rest = np.nonzero(b.tags == 0)[0]
        if not len(rest):
            continue
        bad = _refute(enc, frame, lo[rest], hi[rest], rho)
        nlo, nhi = _split(lo[rest], hi[rest], b.width[rest])
        # depth first (new boxes in front): the queue stays short
        tree.pend_lo = np.concatenate([nlo, tree.pend_lo])
        tree.pend_hi = np.concatenate([nhi, tree.pend_hi])
        if bad is not None:
            return Attempt("refuted", boxes, bad[0], bad[1])
    return Attempt("closed", boxes)


@dataclass
class _Bracket:
    """Closed level, refuted level and the lowest undecided level of the bisection."""

    lo: float = 0.0
    hi: float = math.inf  # lowest refuted or undecided level
    refuted: float = math.inf
    cex: Array | None = None
    leaves: list[Leaf] | None = None
    cube: float = 0.0
    undecided_levels: list[float] = field(default_factory=list)

    @property
    def undecided(self) -> float:
        return min(self.undecided_levels, default=math.inf)

    def update(self, rho: float, a: Attempt, tree: Tree) -> None:
        if a.status == "closed":
            self.lo, self.leaves, self.cube = rho, tree.leaves(), tree.h
            self.undecided_levels = [v for v in self.undecided_levels if v > rho]
            self.hi = min(self.refuted, self.undecided)
        elif a.status == "refuted":
            self.hi = min(self.hi, a.v_bad)
            if a.v_bad < self.refuted:
                self.refuted, self.cex = a.v_bad, a.cex
        else:
            self.hi = min(self.hi, rho)
            self.undecided_levels.append(rho)

    def done(self, gap: float, rho_max: float) -> bool:
        """Tell whether the closed level is within the gap of a refuted one, or the largest."""
        return self.lo >= rho_max or self.lo >= self.refuted * (1 - gap)

    def next_level(self, rho: float, status: str, rho_max: float, gap: float) -> float:
        if self.leaves is None:
            return self.hi * (1 - gap / 2) if status == "refuted" else rho / 8
        if self.lo >= self.hi * (1 - gap) and math.isfinite(self.undecided):
            return self.undecided  # the bracket closed on an undecided level: resume it
        if self.hi >= rho_max and status == "closed":
            return min(rho_max, GROWTH * rho)  # grow geometrically until a level fails
        return math.sqrt(self.lo * self.hi) if self.hi > 1.2 * self.lo else \
            0.5 * (self.lo + self.hi)


#: Factor by which the level grows while levels close.
GROWTH = 2.0


def search(enc: Enclosures, frame: Frame, rho_max: float, *, gap: float, max_boxes: int,
           wstar: Array, batch: int = 2048, goal: float = math.inf,
           clock: WallClock | None = None) -> SearchResult:
    """Bisection on ρ, each level tried by `attempt` on one `Tree`.

    A level is *refuted* by a box centre with V <= ρ and V̇ >= 0 (the next upper
    end of the bracket is its V), *closed* when no box is left (proved), and
    *undecided* when its share of the budget runs out (the bisection goes down,
    but the level is not refuted). Stops when the bracket [closed, refuted or
    undecided] is within the relative ``gap``, when a level >= ``goal`` is closed,
    or when the budget of ``max_boxes`` boxes (all levels together) is spent.

    Each level may evaluate max(20 000, half the boxes evaluated so far) boxes (an
    undecided level is resumed later with the work kept). Every budget counts boxes,
    so the sequence of levels and the result are the same on any machine and under
    any load; ``clock`` can only stop the search with an error.

    Parameters
    ----------
    enc, frame
        Programs and coordinates.
    rho_max
        The largest level inside the search box.
    gap, max_boxes
        Stopping rule and budget (boxes evaluated, all levels together).
    goal
        Stop once a level this high is closed.
    wstar
        w(0).
    batch
        Boxes evaluated at once.
    clock
        Optional wall-clock limit (raises `ctrlcheck.errors.WallClockLimit`).

    Returns
    -------
    SearchResult
        The highest closed level with its leaves, and the bracket.
    """
    t0 = time.monotonic()  # for the time_s report only
    br = _Bracket(hi=rho_max)
    boxes, tries, rho = 0, 0, rho_max * 1e-4
    tree = Tree(enc.nx, cube_half(frame, rho))
    tried: list[dict[str, Any]] = []
    stopped = "budget"
    while True:
        tries += 1
        now = time.monotonic()
        share = min(max(20_000, boxes // 2), max_boxes - boxes)
        a = attempt(enc, frame, tree, rho, max_boxes=share, wstar=wstar, batch=batch,
                    clock=clock, done=boxes)
        boxes += a.boxes
        tried.append({"level": rho, "status": a.status, "boxes": a.boxes,
                      "s": round(time.monotonic() - now, 3)})
        br.update(rho, a, tree)
        if br.done(gap, rho_max) or br.lo >= goal:
            stopped = "gap" if br.done(gap, rho_max) else "goal"
            break
        if boxes >= max_boxes:
            stopped = "budget"
            break
        rho = br.next_level(rho, a.status, rho_max, gap)
    done = br.leaves is not None and br.done(gap, rho_max)
    leaves = br.leaves or []
    by = {v: 0 for v in TAG_NAMES.values()}
    for _, _, t in leaves:
        by[TAG_NAMES[t]] += 1
    return SearchResult(br.lo, br.refuted, br.cex, done, leaves, boxes,
                        time.monotonic() - t0, tries, br.cube, by, tried, stopped)


# ==== the arb re-proof ====================================================================

#: Default budget of `prove` (boxes evaluated in arb, ~1 ms each).
PROVE_MAX_BOXES = 200_000


@dataclass
class ProofResult:
    """Outcome of the arb pass at one level.

    Parameters
    ----------
    proved
        Every leaf closed.
    boxes
        Boxes evaluated (leaves and their splits).
    by_tag
        Leaves by method.
    failed_at
        A box centre (e coordinates) that did not close, or None.
    time_s
        Seconds.
    """

    proved: bool
    boxes: int
    by_tag: dict[str, int]
    failed_at: Array | None
    time_s: float


def _arb_closes(enc: Enclosures, frame: Frame, zb: ZBox, tag: int, wstar: Array
                ) -> str | None:
    """Return the name of the form that closes the box in arb, or None."""
    order = [tag, REMAINDER if tag == LINEAR else LINEAR, NATURAL] \
        if tag in (LINEAR, REMAINDER) else [NATURAL, REMAINDER, LINEAR]
    for t in order:
        if t == LINEAR and bool(linear_form(enc, frame, zb, wstar)):
            return "linearization"
        if t == REMAINDER and remainder_form(enc, frame, zb, wstar) < 0:
            return "quadratic+remainder"
        if t == NATURAL:
            nat, cen = vdot_upper(enc, frame, zb)
            if nat < 0 or cen < 0:
                return "natural" if nat <= cen else "centred"
    return None


def prove(enc: Enclosures, frame: Frame, leaves: list[Leaf], level: float, *, wstar: Array,
          max_boxes: int = PROVE_MAX_BOXES, max_splits: int = 6) -> ProofResult:
    """Re-prove every leaf in arb, splitting a leaf that does not close (``max_splits``).

    Parameters
    ----------
    enc, frame
        Programs and coordinates.
    leaves
        z-boxes with their tags; they must cover the z-cube of `cube_half` at
        ``level`` (`covered_cube_ok` checks that {V <= level} lies in it).
    level
        The level.
    wstar
        w(0).
    max_boxes, max_splits
        Budget: boxes evaluated in arb (leaves and their splits), splits per leaf.

    Returns
    -------
    ProofResult
        Whether every leaf closed in arb.
    """
    t0 = time.monotonic()
    ops = ArbOps()
    by = {v: 0 for v in TAG_NAMES.values()}
    stack = [(np.asarray(lo, float), np.asarray(hi, float), tag, 0) for lo, hi, tag in leaves]
    boxes = 0
    while stack:
        if boxes >= max_boxes:
            return ProofResult(False, boxes, by, None, time.monotonic() - t0)
        lo, hi, tag, depth = stack.pop()
        boxes += 1
        zb = ZBox(frame, lo, hi, ops)
        name = "outside" if v_lower(frame, zb) > level else \
            _arb_closes(enc, frame, zb, tag, wstar)
        if name is not None:
            by[name] += 1
            continue
        if depth >= max_splits:
            return ProofResult(False, boxes, by, zb.zc @ frame.T.T, time.monotonic() - t0)
        d = int(np.argmax(hi - lo))
        mid = 0.5 * (lo[d] + hi[d])
        h1, l2 = hi.copy(), lo.copy()
        h1[d] = mid
        l2[d] = mid
        stack += [(lo, h1, tag, depth + 1), (l2, hi, tag, depth + 1)]
    return ProofResult(True, boxes, by, None, time.monotonic() - t0)


def covered_cube_ok(frame: Frame, level: float, h: float) -> bool:
    """Proof (arb) that {z: zᵀMz z <= level} lies in the cube |z_k| <= h.

    Mz − (level / h²) I positive definite (arb LDLᵀ) gives zᵀMz z >= (level/h²)|z|²,
    so zᵀMz z <= level implies |z_k|² <= |z|² <= h².

    Parameters
    ----------
    frame
        The coordinates.
    level, h
        Level and cube half-width.

    Returns
    -------
    bool
        True when proved.
    """
    from flint import arb

    Mz = frame.arb_matrices()["Mz"]
    n = len(Mz)
    c = arb(level) / (arb(h) ** 2)
    neg = [[-(Mz[i][j] - (c if i == j else 0)) for j in range(n)] for i in range(n)]
    return arb_negative_definite(neg)


def confirm_counterexample(enc: Enclosures, P: Array, e: Array) -> tuple[bool, float, float]:
    """Whether V̇(e) >= 0 is proved in arb at the point e.

    Parameters
    ----------
    enc
        Programs.
    P
        The candidate.
    e
        The state (e coordinates).

    Returns
    -------
    tuple
        (V̇(e) >= 0 proved, upper end of V(e), lower end of V̇(e)).
    """
    ops = ArbOps()
    ev = ops.points(np.asarray(e, float))
    F, _, _ = f_values(enc, ops, ev)
    Pe = matvec(np.asarray(P, float), ev, ops)
    vd = ops.point(0.0)
    V = ops.point(0.0)
    for i in range(enc.nx):
        vd = vd + Pe[i] * F[i]
        V = V + Pe[i] * ev[i]
    vd = vd * 2.0
    return bool(vd >= 0), ops.hi(V), ops.lo(vd)
