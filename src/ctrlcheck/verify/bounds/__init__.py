"""Certified model constants of Pérez Méndez 2022, §2.6 (properties 2.1-2.13) by branch and bound.

Every constant is the smallest number satisfying its defining inequality over
the whole configuration space (revolute coordinates are periodic; prismatic
ones, and coordinates that enter non-periodically, need a declared position
range). For each constant two numbers are reported:

* a **search** value: the constant evaluated exactly at the best point found
  (for a supremum this is a lower bound on it, for an infimum an upper bound);
* a **guaranteed** bound on the other side, from a second-order Taylor model on
  each box of a branch-and-bound partition:

  - F(q) = F(c) + J(c) δ + R(δ) on the box c ± r, with every entry of R
    enclosed by ½ Σ_jk |∂²F/∂q_j∂q_k|(box) r_j r_k, the Hessian enclosed by
    interval arithmetic on the symbolic derivatives (`_IntervalProgram`);
  - the constants are Φ(F(q)) with Φ convex (λmax, −λmin, spectral norm,
    Euclidean norm, largest |entry|), so Φ of the affine part is convex in δ and
    its maximum over the box is attained at one of the 2^d vertices; Φ is
    1-Lipschitz in the matching norm, so Φ(F) <= max_vertices Φ(F(c) + J δ) + ‖R‖
    (for a symmetric perturbation E with |E| <= R entrywise,
    |λ(A + E) − λ(A)| <= ‖E‖₂ <= ‖R‖₂, Weyl and Perron-Frobenius).

  The overestimate shrinks like the square of the box size, so boxes are split
  (largest one first) until ``(upper − lower) <= gap · max(|upper|, |lower|)``.
  The search runs in floats; the guaranteed end is then re-proved in ``arb`` ball
  arithmetic (python-flint, outward rounding) on the boxes left at the end: F(c),
  ∂F(c) and the Hessian enclosure in balls, λmax bounded by an arb LDLᵀ of μI − A
  (`arb.arb_upper`). A box is dropped during the search only when its float bound is
  below the best value found by a relative 1e-9 (`DROP_MARGIN`), far beyond the
  rounding of the float evaluation. The proofs run on boxes widened by a few ulps
  (`search.covering_radius`), so the float splits leave no gap between boxes.
  ``k_C1``'s (q-box, z-cell) boxes are re-proved in outward-rounded float64
  interval arithmetic vectorized in numpy (`kc1_proof`, `ctrlcheck.verify.rounded`):
  end-point intervals enclose sin and products on wide boxes more tightly than
  arb's midpoint-radius balls, which loosened k_C1 by 0.6 %. Each result's
  ``details.arithmetic`` names the arithmetic that proved its guaranteed end (a
  float bound inflated by a relative 1e-9 only when more than 20,000 boxes are left).

``k_C1`` (2.24) also needs a supremum over unit vectors:
k_C1 = sup_q sup_{‖x‖=‖y‖=‖z‖=1} zᵀ C(q, x) y = sup_q sup_{‖z‖=1} ‖A(q, z)‖₂
with A(q, z)_ij = Σ_k z_k c_ijk(q) and c_ijk the Christoffel symbols of the
first kind (C(q, x)y)_k = Σ_ij c_ijk x_i y_j (C is always the Christoffel form
here, whatever a ``matrices`` spec prints). The unit sphere of z is split into
cube-face cells; on a cell with corner directions ĉ_i and centre direction d,
the radial projection onto the plane {p·d = 1} is the quadrilateral with
vertices ĉ_i/(ĉ_i·d), and because ‖A(q, ·)‖₂ is convex and homogeneous,
sup over the cell <= max_i ‖A(q, ĉ_i)‖₂ / (ĉ_i·d) (an O(cell²) overestimate).

Misprints in Pérez Méndez 2022, §2.6 met here (documented where they matter):

* (2.19) names the lower bound of M(q) ``α``, the same letter as the constant of
  the Lyapunov function (3.21) and the hyperbolic gain (3.57); here it is
  ``lambda_min_M``.
* (2.21) ``β ≥ n max |m_ij|`` is a bound *on* λmax{M} (and stated for revolute
  robots only); it is reported as ``beta`` next to the certified ``lambda_max_M``.
* (2.22) names the constant k'_M; since M(q) is symmetric positive definite,
  sup ‖M(q) y‖/‖y‖ = sup λmax{M(q)}, so ``k_M`` equals ``lambda_max_M``.
* (2.31) prints ``λMax{g(q)/∂q}`` and (2.32) ``|g_i(q)/∂q_j|`` without the ∂ of
  the numerator; the constant of (2.30)-(2.31) is the Lipschitz constant of g,
  sup ‖∂g/∂q‖₂ (``k_g``), and (2.32)'s n · max |∂g_i/∂q_j| (``k_g_elementwise``)
  is a cruder bound on it (‖A‖₂ <= n max |a_ij|).

References
----------
.. [1] G. Pérez Méndez, "Algoritmos de control PID no lineal", B.Eng. thesis,
   BUAP, 2022 (Pérez Méndez 2022), sec. 2.6, eqs. (2.19)-(2.33).
.. [2] R. Kelly, V. Santibáñez, A. Loría, "Control of Robot Manipulators in Joint
   Space", Springer, 2005, ch. 4 (properties of the dynamic model).
"""

from ctrlcheck.verify.bounds.constants import certified_bounds, domain_description, gravity_sup
from ctrlcheck.verify.bounds.results import CONSTANTS, ConstantBound, ModelBounds

__all__ = ["CONSTANTS", "ConstantBound", "ModelBounds", "certified_bounds",
           "domain_description", "gravity_sup"]
