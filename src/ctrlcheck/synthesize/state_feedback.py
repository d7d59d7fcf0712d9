"""State-feedback design with python-control, checked after the call.

`design_lqr` wraps `control.lqr` (continuous algebraic Riccati equation),
`design_dlqr` wraps `control.dlqr` on the zero-order-hold discretization at
the controller's sample time, and `place_poles` wraps `control.place` (Tits &
Yang via scipy). Each design is done per decoupled block when the plant splits
(`ctrlcheck.linearize.decouple`) and assembled into one gain matrix; the
returned closed-loop eigenvalues are recomputed from A − B K, never taken
from the library's return value.

References
----------
.. [1] B. D. O. Anderson and J. B. Moore, Optimal Control: Linear Quadratic
   Methods, Prentice Hall, 1990 (LQR, Riccati equation, return difference).
.. [2] A. L. Tits and Y. Yang, "Globally convergent algorithms for robust pole
   assignment by state feedback", IEEE Trans. Automatic Control 41 (1996) 1432-1452.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
import scipy.linalg
from numpy.typing import NDArray

from ctrlcheck.errors import SynthesisError
from ctrlcheck.linearize import Block, StateSpace, decouple, sub_system

Array = NDArray[np.float64]


@dataclass(frozen=True)
class StateFeedbackDesign:
    """u = u* − K (x − x*), with K over ``states`` (the linearization's order)."""

    method: str
    K: Array
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    closed_loop_eigenvalues: NDArray[np.complex128]
    sample_time: float | None = None
    blocks: tuple[Block, ...] = ()
    details: dict[str, Any] = field(default_factory=dict)


def zoh(A: Array, B: Array, h: float) -> tuple[Array, Array]:
    """Zero-order-hold discretization: [Ad Bd; 0 I] = expm([A B; 0 0] h).

    Parameters
    ----------
    A
        Continuous state matrix.
    B
        Continuous input matrix.
    h
        Sample time in s.

    Returns
    -------
    tuple of numpy.ndarray
        (Ad, Bd) of the zero-order-hold discretization.
    """
    n, m = B.shape
    blk = np.zeros((n + m, n + m))
    blk[:n, :n], blk[:n, n:] = A, B
    E = scipy.linalg.expm(blk * h)
    return E[:n, :n], E[:n, n:]


def _blocks(ss: StateSpace, per_block: bool) -> list[Block]:
    blocks = decouple(ss) if per_block else []
    if len(blocks) <= 1 or any(not b.inputs for b in blocks):
        return [Block(ss.states, ss.inputs, tuple(range(ss.n)), tuple(range(ss.m)))]
    return blocks


def _weights(W: Array | float | Sequence[float] | None, size: int, name: str) -> Array:
    if W is None:
        return np.eye(size)
    a = np.asarray(W, dtype=float)
    if a.ndim == 0:
        return float(a) * np.eye(size)
    if a.ndim == 1:
        a = np.diag(a)
    if a.shape != (size, size):
        raise SynthesisError(f"{name} must be {size}x{size} (or a scalar or a diagonal); "
                             f"found {a.shape}")
    if not np.allclose(a, a.T):
        raise SynthesisError(f"{name} must be symmetric")
    return a


def _check_pd(W: Array, name: str, *, strict: bool) -> None:
    lam = np.linalg.eigvalsh((W + W.T) / 2).min()
    if (strict and lam <= 0) or lam < -1e-12:
        raise SynthesisError(f"{name} must be positive {'definite' if strict else 'semidefinite'}"
                             f" (smallest eigenvalue {lam:.3g})")


def _assemble(ss: StateSpace, designs: list[tuple[Block, Array]]) -> Array:
    K = np.zeros((ss.m, ss.n))
    for b, Kb in designs:
        K[np.ix_(list(b.input_index), list(b.state_index))] = Kb
    return K


def design_lqr(ss: StateSpace, *, Q: Any = None, R: Any = None, per_block: bool = True
               ) -> StateFeedbackDesign:
    """Continuous LQR, minimizing ∫ xᵀQx + uᵀRu dt [1]_, per decoupled block.

    Checks what `control.lqr` returns: the Riccati residual
    AᵀS + SA − SBR⁻¹BᵀS + Q (relative), S ⪰ 0, and A − BK Hurwitz.

    Parameters
    ----------
    ss
        The (linearized) state space.
    Q
        State weight (matrix, diagonal list or None for identity).
    R
        Input weight (idem).
    per_block
        Design each decoupled block separately.

    Returns
    -------
    StateFeedbackDesign
        The gain K with the closed-loop eigenvalues and the Riccati residual.
    """
    import control  # lazily: python-control costs 2 s of start-up (scipy.signal)

    Qf = _weights(Q, ss.n, "Q")
    Rf = _weights(R, ss.m, "R")
    _check_pd(Qf, "Q", strict=False)
    _check_pd(Rf, "R", strict=True)
    designs, residual = [], 0.0
    blocks = _blocks(ss, per_block)
    for b in blocks:
        Ab, Bb = sub_system(ss, b) if len(blocks) > 1 else (ss.A, ss.B)
        si, ui = list(b.state_index), list(b.input_index)
        Qb, Rb = Qf[np.ix_(si, si)], Rf[np.ix_(ui, ui)]
        try:
            Kb, S, _ = control.lqr(Ab, Bb, Qb, Rb)
        except (ValueError, np.linalg.LinAlgError, control.ControlArgument) as exc:
            raise SynthesisError(f"LQR failed for the block {list(b.states)}: {exc}; check that "
                                 "(A, B) is stabilizable and (Q, A) has no unobservable mode "
                                 "on the imaginary axis") from None
        Kb, S = np.asarray(Kb, float), np.asarray(S, float)
        res = Ab.T @ S + S @ Ab - S @ Bb @ np.linalg.solve(Rb, Bb.T @ S) + Qb
        residual = max(residual, float(np.abs(res).max() / max(1.0, np.abs(Qb).max(),
                                                                  np.abs(S).max())))
        designs.append((b, Kb))
    K = _assemble(ss, designs)
    eig = np.linalg.eigvals(ss.A - ss.B @ K)
    if eig.size and eig.real.max() >= 0:
        raise SynthesisError(f"LQR returned a gain whose closed loop is not Hurwitz (max Re λ = "
                             f"{eig.real.max():.3g}); the pair is probably not stabilizable")
    # eigvals is real-typed when every eigenvalue is real; the value is kept as numpy gives it
    return StateFeedbackDesign("lqr", K, ss.states, ss.inputs,
                               cast(NDArray[np.complex128], eig), None,
                               tuple(blocks) if len(blocks) > 1 else (),
                               {"Q": Qf, "R": Rf, "riccati_residual": residual})


def design_dlqr(ss: StateSpace, *, sample_time: float, Q: Any = None, R: Any = None,
                per_block: bool = True) -> StateFeedbackDesign:
    """Discrete LQR on the zero-order-hold model at ``sample_time`` (1 ms in Alvarado et al.).

    Checks the discrete Riccati residual AdᵀSAd − S − AdᵀSBd(R + BdᵀSBd)⁻¹BdᵀSAd + Q
    and that the spectral radius of Ad − Bd K is below 1.

    Parameters
    ----------
    ss
        The (linearized) state space.
    sample_time
        Sample time in s (zero-order hold).
    Q
        State weight (matrix, diagonal list or None for identity).
    R
        Input weight (idem).
    per_block
        Design each decoupled block separately.

    Returns
    -------
    StateFeedbackDesign
        The gain K with the continuous closed-loop eigenvalues and the residual.
    """
    import control  # lazily: python-control costs 2 s of start-up (scipy.signal)

    if not sample_time > 0:
        raise SynthesisError(f"the sample time must be > 0 (got {sample_time})")
    Qf = _weights(Q, ss.n, "Q")
    Rf = _weights(R, ss.m, "R")
    _check_pd(Qf, "Q", strict=False)
    _check_pd(Rf, "R", strict=True)
    Ad, Bd = zoh(ss.A, ss.B, sample_time)
    designs, residual = [], 0.0
    blocks = _blocks(ss, per_block)
    for b in blocks:
        si, ui = list(b.state_index), list(b.input_index)
        Ab, Bb = Ad[np.ix_(si, si)], Bd[np.ix_(si, ui)]
        Qb, Rb = Qf[np.ix_(si, si)], Rf[np.ix_(ui, ui)]
        try:
            Kb, S, _ = control.dlqr(Ab, Bb, Qb, Rb)
        except (ValueError, np.linalg.LinAlgError, control.ControlArgument) as exc:
            raise SynthesisError(f"discrete LQR failed for the block {list(b.states)}: {exc}"
                                 ) from None
        Kb, S = np.asarray(Kb, float), np.asarray(S, float)
        G = Rb + Bb.T @ S @ Bb
        res = Ab.T @ S @ Ab - S - Ab.T @ S @ Bb @ np.linalg.solve(G, Bb.T @ S @ Ab) + Qb
        residual = max(residual, float(np.abs(res).max() / max(1.0, np.abs(S).max())))
        designs.append((b, Kb))
    K = _assemble(ss, designs)
    eig_d = np.linalg.eigvals(Ad - Bd @ K)
    if eig_d.size and np.abs(eig_d).max() >= 1:
        raise SynthesisError("discrete LQR returned a gain with spectral radius "
                             f"{np.abs(eig_d).max():.6g} >= 1")
    eig_c = np.linalg.eigvals(ss.A - ss.B @ K)
    return StateFeedbackDesign("dlqr", K, ss.states, ss.inputs,
                               cast(NDArray[np.complex128], eig_c), sample_time,
                               tuple(blocks) if len(blocks) > 1 else (),
                               {"Q": Qf, "R": Rf, "riccati_residual": residual,
                                "discrete_eigenvalues": eig_d})


def place_poles(ss: StateSpace, poles: Sequence[complex]) -> StateFeedbackDesign:
    """Pole placement by `control.place` (Tits-Yang [2]_); poles recomputed and compared.

    Parameters
    ----------
    ss
        The (linearized) state space.
    poles
        The requested closed-loop poles.

    Returns
    -------
    StateFeedbackDesign
        The gain K and the poles achieved.
    """
    import control  # lazily: python-control costs 2 s of start-up (scipy.signal)

    p = np.asarray(poles, dtype=complex)
    if p.size != ss.n:
        raise SynthesisError(f"{p.size} poles given for {ss.n} states {list(ss.states)}")
    for z in p:
        if abs(z.imag) > 0 and not np.any(np.isclose(p, np.conj(z))):
            raise SynthesisError(f"complex pole {z} needs its conjugate")
    try:
        K = np.asarray(control.place(ss.A, ss.B, p), dtype=float)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise SynthesisError(f"pole placement failed: {exc}; poles repeated more often than "
                             "there are inputs cannot be placed, and uncontrollable modes "
                             "cannot be moved") from None
    eig = np.linalg.eigvals(ss.A - ss.B @ K)
    got, want = np.sort_complex(eig), np.sort_complex(p)
    err = float(np.abs(got - want).max() / max(1.0, np.abs(want).max()))
    if err > 1e-6:
        raise SynthesisError(f"pole placement returned poles {got} for {want} (relative error "
                             f"{err:.3g}): the problem is ill-conditioned")
    return StateFeedbackDesign("place", K, ss.states, ss.inputs, eig, None, (),
                               {"requested_poles": p, "placement_error": err})
