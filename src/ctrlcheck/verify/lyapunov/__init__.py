"""Lyapunov certificates of closed loops, re-checked independently in float64 numpy.

Modules: `recheck` (the numpy re-checks), `certificates` (what each certificate
asserts, on matrices), `loops` (the closed loops of a spec), `family` (the
registered ``lyapunov`` check family).

What each certificate asserts (how candidates are found is `ctrlcheck.verify._lmi`):

``lyapunov.<c>.decay``
    P ≻ 0 and A_clᵀP + PA_cl + 2σP ≺ 0, so V = xᵀPx decays like e^{−2σt} and
    ‖x(t)‖ ≤ √κ e^{−σt} ‖x(0)‖ ([1]_ Thm 4.6 applied to A_cl + σI). Candidate
    from the Lyapunov equation of the shifted loop (exact route).
``lyapunov.<c>.decay_sdp``
    The same inequality with P from the SDP (cvxpy + Clarabel) maximizing σ with
    I ⪯ P ⪯ κI ([2]_ sec. 5.1.1); cross-checked against the exact supremum
    σ* = −max Re λ(A_cl) and the scipy Lyapunov equation.
``lyapunov.<c>.discrete``
    A_dᵀPA_d − P ⪯ −εP with A_d = Φ − Γ K, the zero-order hold at the
    controller's sample time ([2]_ sec. 2.2.2, discrete-time Lyapunov inequality).
``lyapunov.<c>.robust``
    One P for the closed loops at every vertex of the parameter box of the
    spec's ``range:`` parameters (quadratic stability, [2]_ sec. 5.1.2). Since
    the parameters enter nonlinearly, the box is also sampled: the same P is
    re-checked at the samples and the worst sampled spectral abscissa is
    reported.
``lyapunov.<c>.saturated``
    The largest ellipsoid {xᵀPx ≤ 1} along the chosen directions (default: the
    unactuated coordinates, i.e. the pendulum tilts) in which the linearized
    loop with saturated input u = sat(−Kx) has V̇ ≤ −2σV: the generalized
    sector condition of [3]_ Lemma 1.6 and Prop. 3.1. The certified tilt is
    reported in degrees. For PD/PID/pid_tanh loops of manipulators with effort
    limits (``family._saturated_pid``): u = g(q*) + v, v = −Kx in x = (∫q̃, q̃, q̇), v
    saturated at the symmetric (smaller, hence sound) level τmaxᵢ − |gᵢ(q*)|;
    the directions are the q̃ᵢ and ``details.certified_error_deg`` gives the
    largest certified |q̃ᵢ| [deg] along each.
``lyapunov.<c>.saturated_simulation``
    Simulations of the *nonlinear* saturated closed loop from points on that
    ellipsoid's boundary: pass when all converge, fail when one diverges. Run by
    the simulate stage (`ctrlcheck.simulate.ellipsoid_checks`) from the
    certificate this package leaves in the run's context (`saturated_certificate`).
``lyapunov.<c>.pid_bound``
    Removed: an alias of ``pid.<c>.bound_matrix``, the one check of Pérez Méndez
    2022, eq. (3.27) (`pid_bound_matrix`, evaluated by `ctrlcheck.verify.pid_conditions`).

Verdicts never follow a solver's status. Every candidate P is re-checked with
``numpy.linalg.eigvalsh``, in states scaled exactly by powers of two
(`pow2_scaling`): PASS needs λmin(P) ≥ τ_n‖P‖_F and λmax(LMI) ≤ −τ_n·s with the
relative margin τ_n = 100·(n + 2)·ε (`recheck_tol`; s bounds the rounding error
of forming the LMI, see `RECHECK_FACTOR`). An infeasible or failed solve, or a
candidate that does not survive the re-check, is INCONCLUSIVE (an infeasible LMI does not prove
instability). FAIL comes only from a direct test: an eigenvalue with
Re λ ≥ 0 (|λ| ≥ 1 discrete), a diverging simulation, or a fixed matrix that is
not positive definite.

Every result's ``details`` carry what a third party needs to re-check the
claim with nothing but numpy: ``P``, ``A_cl``, ``decay_rate``, ``states``,
``solver``, ``status``, ``solve_time`` and ``recheck``.

References
----------
.. [1] H. K. Khalil, Nonlinear Systems, 3rd ed., Prentice Hall, 2002.
.. [2] S. Boyd, L. El Ghaoui, E. Feron, V. Balakrishnan, Linear Matrix
   Inequalities in System and Control Theory, SIAM, 1994.
.. [3] S. Tarbouriech, G. Garcia, J. M. Gomes da Silva Jr., I. Queinnec,
   Stability and Stabilization of Linear Systems with Saturating Actuators,
   Springer, 2011.
.. [4] R. Kelly, V. Santibáñez, A. Loría, Control of Robot Manipulators in
   Joint Space, Springer, 2005 (PID: ch. 9).
.. [5] R. A. Horn, C. R. Johnson, Matrix Analysis, 2nd ed., Cambridge
   University Press, 2013, Thm 4.3.1 (Weyl's inequalities).
"""

from ctrlcheck.verify.lyapunov.certificates import (
    CLAIM_BACKOFFS,
    DECAY_TOL,
    EQ_DECAY,
    EQ_DECAY_SDP,
    EQ_DIRECT,
    EQ_DIRECT_DISCRETE,
    EQ_DISCRETE,
    EQ_ROBUST,
    EQ_SATURATED,
    certify_decay,
    certify_decay_sdp,
    certify_discrete,
    certify_robust,
    certify_saturated,
    pid_bound_matrix,
)
from ctrlcheck.verify.lyapunov.family import (
    MAX_RANGED,
    OPTIONS,
    SATURATED_MAX_STATES,
    SDP_MAX_STATES,
    SaturatedCertificate,
    check_lyapunov,
    has_closed_loop,
    lyapunov_controllers,
    lyapunov_family,
    lyapunov_options,
    saturated_certificate,
    with_details,
)
from ctrlcheck.verify.lyapunov.loops import ClosedLoop, closed_loop, pid_discrete
from ctrlcheck.verify.lyapunov.recheck import (
    EPS,
    RECHECK_FACTOR,
    RECHECK_TOL,
    pow2_scaling,
    recheck_decay,
    recheck_discrete,
    recheck_ellipsoid,
    recheck_tol,
)

__all__ = [
    "CLAIM_BACKOFFS", "DECAY_TOL", "EPS", "EQ_DECAY", "EQ_DECAY_SDP", "EQ_DIRECT",
    "EQ_DIRECT_DISCRETE", "EQ_DISCRETE", "EQ_ROBUST", "EQ_SATURATED", "MAX_RANGED", "OPTIONS",
    "RECHECK_FACTOR", "RECHECK_TOL", "SATURATED_MAX_STATES", "SDP_MAX_STATES", "ClosedLoop",
    "SaturatedCertificate", "certify_decay", "certify_decay_sdp", "certify_discrete",
    "certify_robust", "certify_saturated", "check_lyapunov", "closed_loop", "has_closed_loop",
    "lyapunov_controllers", "lyapunov_family", "lyapunov_options", "pid_bound_matrix",
    "pid_discrete", "pow2_scaling", "recheck_decay", "recheck_discrete", "recheck_ellipsoid",
    "recheck_tol", "saturated_certificate", "with_details",
]
