<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="ctrlcheck" tests="854" failures="0" errors="0" skipped="0">
  <testsuite name="acrobot" tests="11" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/acrobot.yaml" />
      <property name="sha256" value="bec667a3691563901707e80f31dd74d2dd34a707dc219ba243714491cb5a39fb" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="acrobot" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="acrobot" name="model.M_positive_definite" time="0">
      <system-out>0.131918801 &gt;= 0 (limit), margin 0.131918801 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="acrobot" name="model.skew_symmetry" time="0">
      <system-out>4.4408921e-16 &lt;= 1e-09 (limit), margin 9.9999955591079e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="acrobot" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="acrobot" name="linear.controllable" time="0">
      <system-out>0.00175841857 &gt;= 1e-09 (limit), margin 0.00175841757 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="acrobot" name="linear.stabilizable" time="0">
      <system-out>0.00175841857 &gt;= 1e-09 (limit), margin 0.00175841757 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="acrobot" name="closed_loop.lqr.stable" time="0">
      <system-out>-2.19639433 &lt;= 0 (limit), margin 2.19639433 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="acrobot" name="lyapunov.lqr.decay" time="0">
      <system-out>2.19419794 &gt;= 0 (limit), margin 2.19419794 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="acrobot" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>1.3 &gt;= 0 (limit), margin 1.3 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="acrobot" name="lyapunov.lqr.saturated" time="0">
      <system-out>2 &gt;= 0 (limit), margin 2 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="acrobot" name="lyapunov.lqr.saturated_simulation" time="0">
      <system-out>fails: 131 &gt; 0.5 (limit) [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)] (expected fail: the ellipsoid is certified for the linearized loop; on the nonlinear plant ~19 % of its boundary diverges (130 of 688 seeded starts; worst start in details.worst_start))</system-out>
    </testcase>
  </testsuite>
  <testsuite name="anthropomorphic-3dof" tests="115" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/anthropomorphic-3dof.yaml" />
      <property name="sha256" value="75c4db7e54c4f4ae86e35cc5f2a51634818b022a8024bd26d12e2649588d7533" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="anthropomorphic-3dof" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="model.M_positive_definite" time="0">
      <system-out>0.022756546 &gt;= 0 (limit), margin 0.022756546 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="model.skew_symmetry" time="0">
      <system-out>1.11022303e-15 &lt;= 1e-09 (limit), margin 9.9999888977697e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="linear.controllable" time="0">
      <system-out>0.0058164266 &gt;= 1e-09 (limit), margin 0.0058164256 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="linear.stabilizable" time="0">
      <system-out>0.0058164266 &gt;= 1e-09 (limit), margin 0.0058164256 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.gains_positive_definite" time="0">
      <system-out>1.24 &gt;= 0 (limit), margin 1.24 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.kp_condition" time="0">
      <system-out>4 &gt;= 0 (limit), margin 4 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.kv_condition" time="0">
      <system-out>1.24 &gt;= 0 (limit), margin 1.24 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.task_in_region" time="0">
      <system-out>24.9824362 &lt;= inf (limit), margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.initial_torque" time="0">
      <system-out>fails: 1.57079632 &gt; 1 (limit) [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)] (expected fail: at t = 0 the elbow is asked kp3 * 90 deg = 4 * pi/2 = 6.28 N m, above its 4 N m limit (Tabla 4.1): the linear PD starts saturated)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.local_linearization" time="0">
      <system-out>-1.4337243 &lt;= 0 (limit), margin 1.4337243 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.gains_positive_definite" time="0">
      <system-out>0.0248 &gt;= 0 (limit), margin 0.0248 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.kp_condition" time="0">
      <system-out>4 &gt;= 0 (limit), margin 4 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.kv_condition" time="0">
      <system-out>fails: 1.24 &lt; 4.9101806 (limit) [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)] (expected fail: (4.3) with its inequality corrected needs λmin{Kv} &gt; λmax{Ki}/λmin{Kp} · λ²max{M}/λmin{M} = 0.4/4 · 1.056²/0.0227 = 4.9; Tabla 4.2 gives λmin{Kv} = 0.31 * 4 = 1.24)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.alpha_interval" time="0">
      <system-out>fails: 0.0252536536 &lt; 0.1 (limit) [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty] (expected fail: (3.21) is empty (equivalent to (3.30) = the corrected (4.3)))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.alpha_choice" time="0">
      <system-out>fails: -0.68809967 &lt; 0 (limit) [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))] (expected fail: no α lies in the empty interval (3.21))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.bound_matrix" time="0">
      <system-out>fails: -0.281172189 &lt; 0 (limit) [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)] (expected fail: the lower-bound matrix (3.27) is indefinite for every α outside (3.21))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.region_radius" time="0">
      <system-out>24.3330476 &gt;= 0 (limit), margin 24.3330476 [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.task_in_region" time="0">
      <system-out>26.1153427 &lt;= 1120.19484 (limit), margin 1094.0794973 [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.initial_torque" time="0">
      <system-out>fails: 1.57079632 &gt; 1 (limit) [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)] (expected fail: same 6.28 N m &gt; 4 N m at the elbow (the integral term starts at 0))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.local_linearization" time="0">
      <system-out>-0.0062119605 &lt;= 0 (limit), margin 0.0062119605 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.gains_positive_definite" time="0">
      <system-out>0.0248 &gt;= 0 (limit), margin 0.0248 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.hyperbolic_alpha" time="0">
      <system-out>3.29867228 &gt;= 0 (limit), margin 3.29867228 [Pérez Méndez 2022, sec. 4.1: α of (3.57) a positive constant]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.kp_condition" time="0">
      <system-out>undecided: Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated [Pérez Méndez 2022, eq. (3.41)/(4.2) analogue for (3.57)] (expected inconclusive: Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.kv_condition" time="0">
      <system-out>undecided: Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated [Pérez Méndez 2022, eq. (3.42)/(4.3) analogue for (3.57)] (expected inconclusive: Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.lyapunov_decrease" time="0">
      <system-out>undecided: Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated [Pérez Méndez 2022, eq. (3.66): Θ positive definite] (expected inconclusive: Θ of (3.66) has state-dependent entries and undefined symbols)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.task_in_region" time="0">
      <system-out>undecided: Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated [Pérez Méndez 2022, §3.5.2 (region of attraction)] (expected inconclusive: no region of attraction follows from Pérez Méndez 2022, §3.5.2)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.initial_torque" time="0">
      <system-out>0.98882414 &lt;= 1 (limit), margin 0.01117586 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.local_linearization" time="0">
      <system-out>-0.0062119613 &lt;= 0 (limit), margin 0.0062119613 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.decay" time="0">
      <system-out>1.43267658 &gt;= 0 (limit), margin 1.43267658 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>1.4 &gt;= 0 (limit), margin 1.4 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.discrete" time="0">
      <system-out>0.0071365332 &gt;= 0 (limit), margin 0.0071365332 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.saturated" time="0">
      <system-out>100 &gt;= 0 (limit), margin 100 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.decay" time="0">
      <system-out>0.0062113853 &gt;= 0 (limit), margin 0.0062113853 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.decay_sdp" time="0">
      <system-out>0.0062 &gt;= 0 (limit), margin 0.0062 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.discrete" time="0">
      <system-out>3.10566464e-05 &gt;= 0 (limit), margin 3.10566464e-05 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.saturated" time="0">
      <system-out>100 &gt;= 0 (limit), margin 100 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.decay" time="0">
      <system-out>0.0062113863 &gt;= 0 (limit), margin 0.0062113863 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.decay_sdp" time="0">
      <system-out>0.0062 &gt;= 0 (limit), margin 0.0062 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.discrete" time="0">
      <system-out>3.10566674e-05 &gt;= 0 (limit), margin 3.10566674e-05 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.saturated" time="0">
      <system-out>100 &gt;= 0 (limit), margin 100 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.integration_error" time="0">
      <system-out>1.67611e-12 &lt;= 1e-06 (limit), margin 9.9999832389e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.l2_deg" time="0">
      <system-out>16.7112 &lt;= 110.227038 (limit), margin 93.515838 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.settling_time.q1" time="0">
      <system-out>2.81608 &lt;= 10 (limit), margin 7.18392 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.overshoot.q1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.steady_state_error.q1" time="0">
      <system-out>5.2941e-07 &lt;= 0.0157079633 (limit), margin 0.01570743389 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.settling_time.q2" time="0">
      <system-out>1.41497 &lt;= 10 (limit), margin 8.58503 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.overshoot.q2" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.steady_state_error.q2" time="0">
      <system-out>5.8132e-13 &lt;= 0.0157079633 (limit), margin 0.0157079632994187 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.settling_time.q3" time="0">
      <system-out>1.11286 &lt;= 10 (limit), margin 8.88714 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.overshoot.q3" time="0">
      <system-out>0.00011609 &lt;= 50 (limit), margin 49.99988391 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.steady_state_error.q3" time="0">
      <system-out>1.41443e-13 &lt;= 0.0314159265 (limit), margin 0.0314159264998586 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_effort.tau_q1" time="0">
      <system-out>11.781 &lt;= 15 (limit), margin 3.219 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_command.tau_q1" time="0">
      <system-out>11.781 &lt;= 15 (limit), margin 3.219 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.time_in_saturation.tau_q1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_effort.tau_q2" time="0">
      <system-out>39.27 &lt;= 50 (limit), margin 10.73 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_command.tau_q2" time="0">
      <system-out>39.27 &lt;= 50 (limit), margin 10.73 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.time_in_saturation.tau_q2" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_effort.tau_q3" time="0">
      <system-out>4 &lt;= 4 (limit), margin 0 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_command.tau_q3" time="0">
      <system-out>fails: 6.2831 &gt; 4 (limit) [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)] (expected fail: the largest elbow command is the one at t = 0, 4 * pi/2 = 6.28 N m &gt; 4 N m (Tabla 4.1))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.time_in_saturation.tau_q3" time="0">
      <system-out>0.035 &lt;= 10 (limit), margin 9.965 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.integration_error" time="0">
      <system-out>1.67888e-12 &lt;= 1e-06 (limit), margin 9.9999832112e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.l2_deg" time="0">
      <system-out>16.6839 &lt;= 110.227038 (limit), margin 93.543138 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.settling_time.q1" time="0">
      <system-out>2.53594 &lt;= 10 (limit), margin 7.46406 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.overshoot.q1" time="0">
      <system-out>1.07078 &lt;= 50 (limit), margin 48.92922 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.steady_state_error.q1" time="0">
      <system-out>0.0080538 &lt;= 0.0157079633 (limit), margin 0.0076541633 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.settling_time.q2" time="0">
      <system-out>1.36809 &lt;= 10 (limit), margin 8.63191 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.overshoot.q2" time="0">
      <system-out>0.309801 &lt;= 50 (limit), margin 49.690199 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.steady_state_error.q2" time="0">
      <system-out>0.0023287 &lt;= 0.0157079633 (limit), margin 0.0133792633 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.settling_time.q3" time="0">
      <system-out>1.08994 &lt;= 10 (limit), margin 8.91006 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.overshoot.q3" time="0">
      <system-out>0.200756 &lt;= 50 (limit), margin 49.799244 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.steady_state_error.q3" time="0">
      <system-out>0.00302431 &lt;= 0.0314159265 (limit), margin 0.0283916165 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_effort.tau_q1" time="0">
      <system-out>11.781 &lt;= 15 (limit), margin 3.219 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_command.tau_q1" time="0">
      <system-out>11.781 &lt;= 15 (limit), margin 3.219 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.time_in_saturation.tau_q1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_effort.tau_q2" time="0">
      <system-out>39.27 &lt;= 50 (limit), margin 10.73 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_command.tau_q2" time="0">
      <system-out>39.27 &lt;= 50 (limit), margin 10.73 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.time_in_saturation.tau_q2" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_effort.tau_q3" time="0">
      <system-out>4 &lt;= 4 (limit), margin 0 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_command.tau_q3" time="0">
      <system-out>fails: 6.2831 &gt; 4 (limit) [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)] (expected fail: 6.28 N m at t = 0, as for the PD)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.time_in_saturation.tau_q3" time="0">
      <system-out>0.035 &lt;= 10 (limit), margin 9.965 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.integration_error" time="0">
      <system-out>2.76064e-11 &lt;= 1e-06 (limit), margin 9.999723936e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.l2_deg" time="0">
      <system-out>16.0477 &lt;= 110.227038 (limit), margin 94.179338 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.settling_time.q1" time="0">
      <system-out>2.45822 &lt;= 10 (limit), margin 7.54178 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.overshoot.q1" time="0">
      <system-out>0.80497 &lt;= 50 (limit), margin 49.19503 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.steady_state_error.q1" time="0">
      <system-out>0.0060737 &lt;= 0.0157079633 (limit), margin 0.0096342633 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.settling_time.q2" time="0">
      <system-out>1.34338 &lt;= 10 (limit), margin 8.65662 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.overshoot.q2" time="0">
      <system-out>27.0929 &lt;= 50 (limit), margin 22.9071 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.steady_state_error.q2" time="0">
      <system-out>5.1757e-05 &lt;= 0.0157079633 (limit), margin 0.0156562063 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.settling_time.q3" time="0">
      <system-out>1.16754 &lt;= 10 (limit), margin 8.83246 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.overshoot.q3" time="0">
      <system-out>42.7335 &lt;= 50 (limit), margin 7.2665 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.steady_state_error.q3" time="0">
      <system-out>0.00081075 &lt;= 0.0314159265 (limit), margin 0.0306051765 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_effort.tau_q1" time="0">
      <system-out>12.908 &lt;= 15 (limit), margin 2.092 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_command.tau_q1" time="0">
      <system-out>12.908 &lt;= 15 (limit), margin 2.092 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.time_in_saturation.tau_q1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_effort.tau_q2" time="0">
      <system-out>43.0266 &lt;= 50 (limit), margin 6.9734 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_command.tau_q2" time="0">
      <system-out>43.0266 &lt;= 50 (limit), margin 6.9734 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.time_in_saturation.tau_q2" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_effort.tau_q3" time="0">
      <system-out>4 &lt;= 4 (limit), margin 0 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_command.tau_q3" time="0">
      <system-out>fails: 4.50099 &gt; 4 (limit) [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)] (expected fail: |kp3 s(alpha q~3)| &lt; kp3 = 4 N m, but the damping term Kv s(alpha q_dot) (up to kv3 = 1.24 N m) and the integral add to it during the transient)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.time_in_saturation.tau_q3" time="0">
      <system-out>0.0425 &lt;= 10 (limit), margin 9.9575 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="cart-pole" tests="25" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/cart-pole.yaml" />
      <property name="sha256" value="f70c18b6cb0dea403ec447da0d6bdb2b3edf52162aaab89ed55f3f9e13801eac" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="cart-pole" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="model.M_positive_definite" time="0">
      <system-out>0.0309953225 &gt;= 0 (limit), margin 0.0309953225 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="model.skew_symmetry" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="linear.controllable" time="0">
      <system-out>0.063323608 &gt;= 1e-09 (limit), margin 0.063323607 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="linear.stabilizable" time="0">
      <system-out>0.063323608 &gt;= 1e-09 (limit), margin 0.063323607 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="closed_loop.lqr.stable" time="0">
      <system-out>-0.81058955 &lt;= 0 (limit), margin 0.81058955 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.decay" time="0">
      <system-out>0.80978032 &gt;= 0 (limit), margin 0.80978032 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>0.8 &gt;= 0 (limit), margin 0.8 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.robust" time="0">
      <system-out>0.6 &gt;= 0 (limit), margin 0.6 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.saturated" time="0">
      <system-out>30 &gt;= 0 (limit), margin 30 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.saturated_simulation" time="0">
      <system-out>fails: 29 &gt; 0.5 (limit) [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)] (expected fail: the ellipsoid is certified for the linearized loop; on the nonlinear plant ~4 % of its boundary diverges (28 of 688 seeded starts; worst start in details.worst_start))</system-out>
    </testcase>
    <testcase classname="cart-pole" name="roa.lqr.certified" time="0">
      <system-out>1.01702957 &gt;= 1 (limit), margin 0.01702957 [V̇ = ∇V·f &lt; 0 on {0 &lt; V ≤ ρ}, V = (x − x*)ᵀP(x − x*): Ω_ρ lies in the region of attraction (Khalil, Nonlinear Systems, 3rd ed., 2002, Thm 4.1, sec. 8.2)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.integration_error" time="0">
      <system-out>6.8901e-13 &lt;= 1e-06 (limit), margin 9.9999931099e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.l2_deg" time="0">
      <system-out>9.5399 &lt;= 15 (limit), margin 5.4601 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees (threshold from spec)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.settling_time.theta" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: enters the 2 % band of the 5° step at 5.5 s, after the 5 s task)</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.overshoot.theta" time="0">
      <system-out>33.1433 &lt;= 50 (limit), margin 16.8567 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.steady_state_error.theta" time="0">
      <system-out>0.00244412 &lt;= 0.00873 (limit), margin 0.00628588 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8) (threshold from spec)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.peak_effort.F" time="0">
      <system-out>2.78102 &lt;= 10 (limit), margin 7.21898 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.peak_command.F" time="0">
      <system-out>2.78102 &lt;= 10 (limit), margin 7.21898 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.time_in_saturation.F" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.peak_tilt" time="0">
      <system-out>5 &lt;= 10 (limit), margin 5 [max over t of the unactuated coordinates' |q̃| in degrees (the pendulum stayed up while below 90°) (threshold from spec)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="roa.lqr.simulated" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [every simulated start inside the certified Ω_ρ = {V ≤ ρ} of roa.&lt;c&gt;.certified converges to x* (the certificate's prediction)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="montecarlo.lqr.success_rate" time="0">
      <system-out>0.99808295 &gt;= 0.99 (limit), margin 0.00808295 [Wilson (1927) 95 % score interval of the fraction of sampled plants meeting every requirement; measured = its lower bound (threshold from spec)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="cartesian-3dof" tests="79" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/cartesian-3dof.yaml" />
      <property name="sha256" value="f64b6fab65b420b32713fe312b09c40bd4d49406510e43df700abd0e2d386502" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="cartesian-3dof" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="model.M_positive_definite" time="0">
      <system-out>1 &gt;= 0 (limit), margin 1 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="model.skew_symmetry" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="linear.controllable" time="0">
      <system-out>0.11591658 &gt;= 1e-09 (limit), margin 0.115916579 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="linear.stabilizable" time="0">
      <system-out>0.11591658 &gt;= 1e-09 (limit), margin 0.115916579 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.gains_positive_definite" time="0">
      <system-out>40 &gt;= 0 (limit), margin 40 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.kp_condition" time="0">
      <system-out>150 &gt;= 0 (limit), margin 150 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.kv_condition" time="0">
      <system-out>45 &gt;= 0 (limit), margin 45 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.task_in_region" time="0">
      <system-out>11 &lt;= inf (limit), margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.initial_torque" time="0">
      <system-out>0.8886 &lt;= 1 (limit), margin 0.1114 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.local_linearization" time="0">
      <system-out>-3.33333333 &lt;= 0 (limit), margin 3.33333333 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.gains_positive_definite" time="0">
      <system-out>20 &gt;= 0 (limit), margin 20 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.kp_condition" time="0">
      <system-out>150 &gt;= 0 (limit), margin 150 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.kv_condition" time="0">
      <system-out>45 &gt;= 12 (limit), margin 33 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.alpha_interval" time="0">
      <system-out>1.24999999 &gt;= 0.333333333 (limit), margin 0.916666657 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.alpha_choice" time="0">
      <system-out>0.66087791 &gt;= 0 (limit), margin 0.66087791 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.bound_matrix" time="0">
      <system-out>0.73589329 &gt;= 0 (limit), margin 0.73589329 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.task_in_region" time="0">
      <system-out>12.1817738 &lt;= inf (limit), margin inf [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.initial_torque" time="0">
      <system-out>0.8886 &lt;= 1 (limit), margin 0.1114 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.local_linearization" time="0">
      <system-out>-0.10235171 &lt;= 0 (limit), margin 0.10235171 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.decay" time="0">
      <system-out>3.33008032 &gt;= 0 (limit), margin 3.33008032 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>3.3 &gt;= 0 (limit), margin 3.3 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.discrete" time="0">
      <system-out>0.0164721305 &gt;= 0 (limit), margin 0.0164721305 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.saturated" time="0">
      <system-out>200 &gt;= 0 (limit), margin 200 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.decay" time="0">
      <system-out>0.102340989 &gt;= 0 (limit), margin 0.102340989 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.decay_sdp" time="0">
      <system-out>0.1 &gt;= 0 (limit), margin 0.1 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.discrete" time="0">
      <system-out>0.00051164087 &gt;= 0 (limit), margin 0.00051164087 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.saturated" time="0">
      <system-out>200 &gt;= 0 (limit), margin 200 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.integration_error" time="0">
      <system-out>2.98539e-13 &lt;= 1e-06 (limit), margin 9.99999701461e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.l2_rad" time="0">
      <system-out>0.0476952 &lt;= 0.346410162 (limit), margin 0.298714962 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (SI units)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.settling_time.d1" time="0">
      <system-out>1.34873 &lt;= 10 (limit), margin 8.65127 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.overshoot.d1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.steady_state_error.d1" time="0">
      <system-out>8.0492e-15 &lt;= 0.004 (limit), margin 0.00399999999999195 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.settling_time.d2" time="0">
      <system-out>1.11481 &lt;= 10 (limit), margin 8.88519 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.overshoot.d2" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.steady_state_error.d2" time="0">
      <system-out>7.7161e-15 &lt;= 0.004 (limit), margin 0.00399999999999228 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.settling_time.d3" time="0">
      <system-out>0.80769 &lt;= 10 (limit), margin 9.19231 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.overshoot.d3" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.steady_state_error.d3" time="0">
      <system-out>5.9953e-15 &lt;= 0.004 (limit), margin 0.003999999999994 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_effort.tau_d1" time="0">
      <system-out>88.86 &lt;= 100 (limit), margin 11.14 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_command.tau_d1" time="0">
      <system-out>88.86 &lt;= 100 (limit), margin 11.14 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.time_in_saturation.tau_d1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_effort.tau_d2" time="0">
      <system-out>40 &lt;= 50 (limit), margin 10 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_command.tau_d2" time="0">
      <system-out>40 &lt;= 50 (limit), margin 10 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.time_in_saturation.tau_d2" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_effort.tau_d3" time="0">
      <system-out>40 &lt;= 50 (limit), margin 10 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_command.tau_d3" time="0">
      <system-out>40 &lt;= 50 (limit), margin 10 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.time_in_saturation.tau_d3" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.integration_error" time="0">
      <system-out>2.99303e-13 &lt;= 1e-06 (limit), margin 9.99999700697e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.l2_rad" time="0">
      <system-out>0.0480818 &lt;= 0.346410162 (limit), margin 0.298328362 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (SI units)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.settling_time.d1" time="0">
      <system-out>6.2939 &lt;= 10 (limit), margin 3.7061 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.overshoot.d1" time="0">
      <system-out>10.626 &lt;= 50 (limit), margin 39.374 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.steady_state_error.d1" time="0">
      <system-out>0.00090696 &lt;= 0.004 (limit), margin 0.00309304 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.settling_time.d2" time="0">
      <system-out>6.5998 &lt;= 10 (limit), margin 3.4002 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.overshoot.d2" time="0">
      <system-out>4.04174 &lt;= 50 (limit), margin 45.95826 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.steady_state_error.d2" time="0">
      <system-out>0.0023367 &lt;= 0.004 (limit), margin 0.0016633 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.settling_time.d3" time="0">
      <system-out>0.67705 &lt;= 10 (limit), margin 9.32295 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.overshoot.d3" time="0">
      <system-out>1.99796 &lt;= 50 (limit), margin 48.00204 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.steady_state_error.d3" time="0">
      <system-out>0.00173067 &lt;= 0.004 (limit), margin 0.00226933 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_effort.tau_d1" time="0">
      <system-out>88.86 &lt;= 100 (limit), margin 11.14 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_command.tau_d1" time="0">
      <system-out>88.86 &lt;= 100 (limit), margin 11.14 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.time_in_saturation.tau_d1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_effort.tau_d2" time="0">
      <system-out>40 &lt;= 50 (limit), margin 10 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_command.tau_d2" time="0">
      <system-out>40 &lt;= 50 (limit), margin 10 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.time_in_saturation.tau_d2" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_effort.tau_d3" time="0">
      <system-out>40 &lt;= 50 (limit), margin 10 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_command.tau_d3" time="0">
      <system-out>40 &lt;= 50 (limit), margin 10 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.time_in_saturation.tau_d3" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="furuta-pendulum" tests="11" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/furuta-pendulum.yaml" />
      <property name="sha256" value="89841c89a6a7c2a2b0dd6b7c39a8d16cc94461cb242ed25db699ed0c1df7fdcd" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="furuta-pendulum" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="model.M_positive_definite" time="0">
      <system-out>8.0144508e-05 &gt;= 0 (limit), margin 8.0144508e-05 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="model.skew_symmetry" time="0">
      <system-out>2.16840435e-19 &lt;= 1e-09 (limit), margin 9.9999999978316e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="linear.controllable" time="0">
      <system-out>0.0056744595 &gt;= 1e-09 (limit), margin 0.0056744585 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="linear.stabilizable" time="0">
      <system-out>0.0056744595 &gt;= 1e-09 (limit), margin 0.0056744585 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="closed_loop.lqr.stable" time="0">
      <system-out>-0.99999629 &lt;= 0 (limit), margin 0.99999629 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="lyapunov.lqr.decay" time="0">
      <system-out>0.99904226 &gt;= 0 (limit), margin 0.99904226 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>0.9 &gt;= 0 (limit), margin 0.9 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="lyapunov.lqr.saturated" time="0">
      <system-out>7 &gt;= 0 (limit), margin 7 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="lyapunov.lqr.saturated_simulation" time="0">
      <system-out>fails: 98 &gt; 0.5 (limit) [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)] (expected fail: the ellipsoid is certified for the linearized loop; on the nonlinear plant ~14 % of its boundary diverges (99 of 688 seeded starts; worst start in details.worst_start))</system-out>
    </testcase>
  </testsuite>
  <testsuite name="inertia-wheel-pendulum" tests="10" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/inertia-wheel-pendulum.yaml" />
      <property name="sha256" value="480df21547ebd6111972e6370a6c0d8fd257f7989837cc0c5c5fbb6f90ce9f18" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="inertia-wheel-pendulum" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="model.M_positive_definite" time="0">
      <system-out>7.5603307e-06 &gt;= 0 (limit), margin 7.5603307e-06 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="model.skew_symmetry" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="linear.controllable" time="0">
      <system-out>5.9294104e-05 &gt;= 1e-09 (limit), margin 5.9293104e-05 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="linear.stabilizable" time="0">
      <system-out>5.9294104e-05 &gt;= 1e-09 (limit), margin 5.9293104e-05 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="closed_loop.lqr.stable" time="0">
      <system-out>-0.99999714 &lt;= 0 (limit), margin 0.99999714 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="lyapunov.lqr.decay" time="0">
      <system-out>undecided: cond(P) = 2.9e+11 &gt; 1e+09 at fraction 0.5 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh] (expected inconclusive: cond(P) ~ 3e11: the numpy re-check cannot certify a P this ill-conditioned)</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>0.9 &gt;= 0 (limit), margin 0.9 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="lyapunov.lqr.saturated" time="0">
      <system-out>undecided: the ellipsoid did not pass the numpy re-check (7 against &gt;= 0 (limit)) [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the invariant-ellipsoid SDP is as ill-conditioned as the decay certificate)</system-out>
    </testcase>
  </testsuite>
  <testsuite name="pendubot" tests="9" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/pendubot.yaml" />
      <property name="sha256" value="773e89a8e0bcab1765acd2fdea66cf1b61d5458786d7af65edc05aa927b97021" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="pendubot" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="pendubot" name="model.M_positive_definite" time="0">
      <system-out>0.00435441193 &gt;= 0 (limit), margin 0.00435441193 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="pendubot" name="model.skew_symmetry" time="0">
      <system-out>6.938894e-18 &lt;= 1e-09 (limit), margin 9.99999993061106e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="pendubot" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="pendubot" name="linear.controllable" time="0">
      <system-out>0.0022785322 &gt;= 1e-09 (limit), margin 0.0022785312 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="pendubot" name="linear.stabilizable" time="0">
      <system-out>0.0022785322 &gt;= 1e-09 (limit), margin 0.0022785312 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="pendubot" name="closed_loop.lqr.stable" time="0">
      <system-out>-1.76021852 &lt;= 0 (limit), margin 1.76021852 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="pendubot" name="lyapunov.lqr.decay" time="0">
      <system-out>1.75845868 &gt;= 0 (limit), margin 1.75845868 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendubot" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>1.7 &gt;= 0 (limit), margin 1.7 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="pendulum-1dof" tests="83" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/pendulum-1dof.yaml" />
      <property name="sha256" value="c924b401b62150eac6888cc9c8a9f0ef1b76839a26b617e7f2dba6514322cda8" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="pendulum-1dof" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="model.M_positive_definite" time="0">
      <system-out>0.06 &gt;= 0 (limit), margin 0.06 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="model.skew_symmetry" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="linear.controllable" time="0">
      <system-out>0.113204831 &gt;= 1e-09 (limit), margin 0.11320483 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.gains_positive_definite" time="0">
      <system-out>1.5 &gt;= 0 (limit), margin 1.5 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.kp_condition" time="0">
      <system-out>9 &gt;= 0 (limit), margin 9 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.kv_condition" time="0">
      <system-out>1.55 &gt;= 0 (limit), margin 1.55 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.task_in_region" time="0">
      <system-out>11.103305 &lt;= inf (limit), margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.initial_torque" time="0">
      <system-out>0.9424778 &lt;= 1 (limit), margin 0.0575222 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.local_linearization" time="0">
      <system-out>-8.8129759 &lt;= 0 (limit), margin 8.8129759 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.gains_positive_definite" time="0">
      <system-out>1.5 &gt;= 0 (limit), margin 1.5 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.kp_condition" time="0">
      <system-out>9 &gt;= 0 (limit), margin 9 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.kv_condition" time="0">
      <system-out>1.55 &gt;= 0.0133333333 (limit), margin 1.5366666667 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.alpha_interval" time="0">
      <system-out>25.8333333 &gt;= 0.222222222 (limit), margin 25.611111078 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.alpha_choice" time="0">
      <system-out>2.37787152 &gt;= 0 (limit), margin 2.37787152 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.bound_matrix" time="0">
      <system-out>0.022684823 &gt;= 0 (limit), margin 0.022684823 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.task_in_region" time="0">
      <system-out>11.5366798 &lt;= inf (limit), margin inf [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.initial_torque" time="0">
      <system-out>0.9424778 &lt;= 1 (limit), margin 0.0575222 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.local_linearization" time="0">
      <system-out>-0.23135813 &lt;= 0 (limit), margin 0.23135813 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.gains_positive_definite" time="0">
      <system-out>1.5 &gt;= 0 (limit), margin 1.5 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.kp_condition" time="0">
      <system-out>9 &gt;= 2.35581817 (limit), margin 6.64418183 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.kv_condition" time="0">
      <system-out>1.55 &gt;= 0.0180609145 (limit), margin 1.5319390855 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.alpha_interval" time="0">
      <system-out>25.8333333 &gt;= 0.301015242 (limit), margin 25.532318058 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.alpha_choice" time="0">
      <system-out>2.22613001 &gt;= 0 (limit), margin 2.22613001 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.bound_matrix" time="0">
      <system-out>0.0191646028 &gt;= 0 (limit), margin 0.0191646028 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.task_in_region" time="0">
      <system-out>9.7600976 &lt;= inf (limit), margin inf [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.initial_torque" time="0">
      <system-out>0.9424778 &lt;= 1 (limit), margin 0.0575222 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.local_linearization" time="0">
      <system-out>-0.23135813 &lt;= 0 (limit), margin 0.23135813 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.decay" time="0">
      <system-out>8.8041801 &gt;= 0 (limit), margin 8.8041801 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>8 &gt;= 0 (limit), margin 8 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.discrete" time="0">
      <system-out>0.0426386674 &gt;= 0 (limit), margin 0.0426386674 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.robust" time="0">
      <system-out>6 &gt;= 0 (limit), margin 6 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.saturated" time="0">
      <system-out>500 &gt;= 0 (limit), margin 500 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.decay" time="0">
      <system-out>0.231321856 &gt;= 0 (limit), margin 0.231321856 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.decay_sdp" time="0">
      <system-out>0.23 &gt;= 0 (limit), margin 0.23 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.discrete" time="0">
      <system-out>0.00115628859 &gt;= 0 (limit), margin 0.00115628859 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.robust" time="0">
      <system-out>0.22 &gt;= 0 (limit), margin 0.22 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.saturated" time="0">
      <system-out>600 &gt;= 0 (limit), margin 600 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.decay" time="0">
      <system-out>0.231321856 &gt;= 0 (limit), margin 0.231321856 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.decay_sdp" time="0">
      <system-out>0.23 &gt;= 0 (limit), margin 0.23 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.discrete" time="0">
      <system-out>0.00115628859 &gt;= 0 (limit), margin 0.00115628859 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.robust" time="0">
      <system-out>0.22 &gt;= 0 (limit), margin 0.22 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.saturated" time="0">
      <system-out>600 &gt;= 0 (limit), margin 600 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.integration_error" time="0">
      <system-out>5.1661e-12 &lt;= 1e-06 (limit), margin 9.999948339e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.l2_deg" time="0">
      <system-out>9.1995 &lt;= 90 (limit), margin 80.8005 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.settling_time.q1" time="0">
      <system-out>0.52614 &lt;= 10 (limit), margin 9.47386 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.overshoot.q1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.steady_state_error.q1" time="0">
      <system-out>1.19905e-14 &lt;= 0.0314159265 (limit), margin 0.031415926499988 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.peak_effort.tau1" time="0">
      <system-out>14.1372 &lt;= 15 (limit), margin 0.8628 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.peak_command.tau1" time="0">
      <system-out>14.1372 &lt;= 15 (limit), margin 0.8628 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.time_in_saturation.tau1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.integration_error" time="0">
      <system-out>5.2414e-12 &lt;= 1e-06 (limit), margin 9.999947586e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.l2_deg" time="0">
      <system-out>9.2392 &lt;= 90 (limit), margin 80.7608 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.settling_time.q1" time="0">
      <system-out>3.30002 &lt;= 10 (limit), margin 6.69998 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.overshoot.q1" time="0">
      <system-out>3.37344 &lt;= 50 (limit), margin 46.62656 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.steady_state_error.q1" time="0">
      <system-out>0.0066643 &lt;= 0.0314159265 (limit), margin 0.0247516265 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.peak_effort.tau1" time="0">
      <system-out>14.1372 &lt;= 15 (limit), margin 0.8628 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.peak_command.tau1" time="0">
      <system-out>14.1372 &lt;= 15 (limit), margin 0.8628 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.time_in_saturation.tau1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.integration_error" time="0">
      <system-out>4.69492e-12 &lt;= 1e-06 (limit), margin 9.9999530508e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.l2_deg" time="0">
      <system-out>10.9521 &lt;= 90 (limit), margin 79.0479 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.settling_time.q1" time="0">
      <system-out>8.5874 &lt;= 10 (limit), margin 1.4126 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.overshoot.q1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.steady_state_error.q1" time="0">
      <system-out>0.0227137 &lt;= 0.0314159265 (limit), margin 0.0087022265 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.peak_effort.tau1" time="0">
      <system-out>14.1372 &lt;= 15 (limit), margin 0.8628 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.peak_command.tau1" time="0">
      <system-out>14.1372 &lt;= 15 (limit), margin 0.8628 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.time_in_saturation.tau1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="planar-2dof-arm-printed" tests="8" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/planar-2dof-arm-printed.yaml" />
      <property name="sha256" value="a609976f3196448b87e523929489675fe33a8d0d30894e8b32b8b67bb34eec8e" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="planar-2dof-arm-printed" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.M_positive_definite" time="0">
      <system-out>0.0109018956 &gt;= 0 (limit), margin 0.0109018956 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.skew_symmetry" time="0">
      <system-out>fails: 0.293810051 &gt; 1e-09 (limit) [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)] (expected fail: Pérez Méndez 2022, eq. (2.128): printed C makes Ṁ − 2C non-skew (diagonal −6 h q̇2))</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.christoffel" time="0">
      <system-out>fails: 0.087412391 &gt; 1e-09 (limit) [C from Christoffel symbols of the printed M (Pérez Méndez 2022, eq. (2.17))] (expected fail: printed C differs from the Christoffel matrix of the printed M)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.coriolis_vector" time="0">
      <system-out>fails: 0.112138987 &gt; 1e-09 (limit) [C(q, q̇) q̇ equals the Christoffel C q̇ (Pérez Méndez 2022, eq. (2.16))] (expected fail: printed C q̇ has +2h q̇1q̇2 where eq. (2.125) has −2h q̇1q̇2)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="linear.controllable" time="0">
      <system-out>0.0051803728 &gt;= 1e-09 (limit), margin 0.0051803718 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="linear.stabilizable" time="0">
      <system-out>0.0051803728 &gt;= 1e-09 (limit), margin 0.0051803718 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="planar-2dof-arm" tests="96" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/planar-2dof-arm.yaml" />
      <property name="sha256" value="0aa35ec7a13e61345da0c072bb3196cd29742333f967a846a8a08bdb5fd2a676" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="planar-2dof-arm" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="model.M_positive_definite" time="0">
      <system-out>0.0109018956 &gt;= 0 (limit), margin 0.0109018956 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="model.skew_symmetry" time="0">
      <system-out>1.38777879e-17 &lt;= 1e-09 (limit), margin 9.99999986122212e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="linear.controllable" time="0">
      <system-out>0.0052115869 &gt;= 1e-09 (limit), margin 0.0052115859 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.gains_positive_definite" time="0">
      <system-out>1.5 &gt;= 0 (limit), margin 1.5 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.kp_condition" time="0">
      <system-out>8 &gt;= 0 (limit), margin 8 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.kv_condition" time="0">
      <system-out>1.675 &gt;= 0 (limit), margin 1.675 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.task_in_region" time="0">
      <system-out>19.1223586 &lt;= inf (limit), margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.initial_torque" time="0">
      <system-out>0.83775805 &lt;= 1 (limit), margin 0.16224195 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.friction_model" time="0">
      <system-out>undecided: the spec has Coulomb/static friction (up to 8); the Lyapunov analysis covers viscous friction only, so with it the conclusions about the step (convergence to q_d) are not proved (8 against &lt;= 0 (limit)) [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: Table 5.1 has Coulomb friction (7.17 and 1.734 N m); Pérez Méndez 2022, §3.4 analyses viscous friction only, so convergence of the step is not proved with it)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.local_linearization" time="0">
      <system-out>-3.73067009 &lt;= 0 (limit), margin 3.73067009 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.gains_positive_definite" time="0">
      <system-out>0.4 &gt;= 0 (limit), margin 0.4 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.kp_condition" time="0">
      <system-out>8 &gt;= 0 (limit), margin 8 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.kv_condition" time="0">
      <system-out>1.675 &gt;= 1.19972481 (limit), margin 0.47527519 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.alpha_interval" time="0">
      <system-out>0.13961535 &gt;= 0.1 (limit), margin 0.03961535 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.alpha_choice" time="0">
      <system-out>0.166860479 &gt;= 0 (limit), margin 0.166860479 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.bound_matrix" time="0">
      <system-out>0.0135316279 &gt;= 0 (limit), margin 0.0135316279 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.region_radius" time="0">
      <system-out>817.66953 &gt;= 0 (limit), margin 817.66953 [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.task_in_region" time="0">
      <system-out>19.6233472 &lt;= 1368752.9 (limit), margin 1368733.2766528 [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.initial_torque" time="0">
      <system-out>0.83775805 &lt;= 1 (limit), margin 0.16224195 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.friction_model" time="0">
      <system-out>undecided: the spec has Coulomb/static friction (up to 8); the Lyapunov analysis covers viscous friction only, so with it the conclusions about the step (convergence to q_d) are not proved (8 against &lt;= 0 (limit)) [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: Table 5.1 has Coulomb friction (7.17 and 1.734 N m); Pérez Méndez 2022, §3.4 analyses viscous friction only, so convergence of the step is not proved with it)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.local_linearization" time="0">
      <system-out>-0.0268903177 &lt;= 0 (limit), margin 0.0268903177 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.gains_positive_definite" time="0">
      <system-out>0.4 &gt;= 0 (limit), margin 0.4 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.hyperbolic_alpha" time="0">
      <system-out>3.29867228 &gt;= 0 (limit), margin 3.29867228 [Pérez Méndez 2022, sec. 4.1: α of (3.57) a positive constant]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.kp_condition" time="0">
      <system-out>undecided: Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated [Pérez Méndez 2022, eq. (3.41)/(4.2) analogue for (3.57)] (expected inconclusive: Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.kv_condition" time="0">
      <system-out>undecided: Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated [Pérez Méndez 2022, eq. (3.42)/(4.3) analogue for (3.57)] (expected inconclusive: Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.lyapunov_decrease" time="0">
      <system-out>undecided: Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated [Pérez Méndez 2022, eq. (3.66): Θ positive definite] (expected inconclusive: Θ of (3.66) has state-dependent entries and undefined symbols)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.task_in_region" time="0">
      <system-out>undecided: Pérez Méndez 2022, §3.5.2 proves no checkable condition for the hyperbolic PID: the Lyapunov function (3.61) misprints the proportional potential (the 1/α of (2/α) ln cosh(αq̃/2) is missing) and contains terms that cancel pairwise, (3.62)-(3.63) use ρ̇ = q̃ where (3.60) has ρ̇ = s(αq̃), and the matrix Θ of (3.66) has state-dependent entries with undefined symbols (γ1, K_c, λ_Ko) and ε0 intervals that are never stated [Pérez Méndez 2022, §3.5.2 (region of attraction)] (expected inconclusive: no region of attraction follows from Pérez Méndez 2022, §3.5.2)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.initial_torque" time="0">
      <system-out>0.79105931 &lt;= 1 (limit), margin 0.20894069 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.friction_model" time="0">
      <system-out>undecided: the spec has Coulomb/static friction (up to 8); the Lyapunov analysis covers viscous friction only, so with it the conclusions about the step (convergence to q_d) are not proved (8 against &lt;= 0 (limit)) [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: Table 5.1 has Coulomb friction (7.17 and 1.734 N m); Pérez Méndez 2022, §3.4 analyses viscous friction only, so convergence of the step is not proved with it)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.local_linearization" time="0">
      <system-out>-0.0268683623 &lt;= 0 (limit), margin 0.0268683623 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.decay" time="0">
      <system-out>3.7271136 &gt;= 0 (limit), margin 3.7271136 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>3.7 &gt;= 0 (limit), margin 3.7 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.discrete" time="0">
      <system-out>0.0184497111 &gt;= 0 (limit), margin 0.0184497111 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.saturated" time="0">
      <system-out>700 &gt;= 0 (limit), margin 700 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.decay" time="0">
      <system-out>0.0268874776 &gt;= 0 (limit), margin 0.0268874776 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.decay_sdp" time="0">
      <system-out>0.026 &gt;= 0 (limit), margin 0.026 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.discrete" time="0">
      <system-out>0.000134434059 &gt;= 0 (limit), margin 0.000134434059 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.saturated" time="0">
      <system-out>400 &gt;= 0 (limit), margin 400 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.decay" time="0">
      <system-out>0.0268659687 &gt;= 0 (limit), margin 0.0268659687 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.decay_sdp" time="0">
      <system-out>0.026 &gt;= 0 (limit), margin 0.026 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.discrete" time="0">
      <system-out>0.000134326058 &gt;= 0 (limit), margin 0.000134326058 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.saturated" time="0">
      <system-out>300 &gt;= 0 (limit), margin 300 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.integration_error" time="0">
      <system-out>4.14475e-10 &lt;= 1e-06 (limit), margin 9.99585525e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.l2_deg" time="0">
      <system-out>22.1779 &lt;= 100.623059 (limit), margin 78.445159 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.settling_time.q1" time="0">
      <system-out>fails: 10.0025 &gt; 10 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.overshoot.q1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.steady_state_error.q1" time="0">
      <system-out>fails: 0.239 &gt; 0.0157079633 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.settling_time.q2" time="0">
      <system-out>fails: 10.0025 &gt; 10 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.overshoot.q2" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.steady_state_error.q2" time="0">
      <system-out>fails: 0.216749 &gt; 0.0314159265 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.peak_effort.tau_q1" time="0">
      <system-out>23.5632 &lt;= 150 (limit), margin 126.4368 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.peak_command.tau_q1" time="0">
      <system-out>23.5632 &lt;= 150 (limit), margin 126.4368 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.time_in_saturation.tau_q1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.peak_effort.tau_q2" time="0">
      <system-out>12.5664 &lt;= 15 (limit), margin 2.4336 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.peak_command.tau_q2" time="0">
      <system-out>12.5664 &lt;= 15 (limit), margin 2.4336 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.time_in_saturation.tau_q2" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.integration_error" time="0">
      <system-out>4.89874e-11 &lt;= 1e-06 (limit), margin 9.999510126e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.l2_deg" time="0">
      <system-out>19.4522 &lt;= 100.623059 (limit), margin 81.170859 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.settling_time.q1" time="0">
      <system-out>fails: 10.0025 &gt; 10 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.overshoot.q1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.steady_state_error.q1" time="0">
      <system-out>fails: 0.180661 &gt; 0.0157079633 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.settling_time.q2" time="0">
      <system-out>fails: 10.0025 &gt; 10 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.overshoot.q2" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.steady_state_error.q2" time="0">
      <system-out>fails: 0.123293 &gt; 0.0314159265 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.peak_effort.tau_q1" time="0">
      <system-out>23.5648 &lt;= 150 (limit), margin 126.4352 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.peak_command.tau_q1" time="0">
      <system-out>23.5648 &lt;= 150 (limit), margin 126.4352 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.time_in_saturation.tau_q1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.peak_effort.tau_q2" time="0">
      <system-out>12.5664 &lt;= 15 (limit), margin 2.4336 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.peak_command.tau_q2" time="0">
      <system-out>12.5664 &lt;= 15 (limit), margin 2.4336 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.time_in_saturation.tau_q2" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.integration_error" time="0">
      <system-out>7.6311e-07 &lt;= 1e-06 (limit), margin 2.3689e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.l2_deg" time="0">
      <system-out>11.7815 &lt;= 100.623059 (limit), margin 88.841559 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.settling_time.q1" time="0">
      <system-out>fails: 10.0025 &gt; 10 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.overshoot.q1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.steady_state_error.q1" time="0">
      <system-out>fails: 0.110621 &gt; 0.0157079633 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.settling_time.q2" time="0">
      <system-out>fails: 10.0025 &gt; 10 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.overshoot.q2" time="0">
      <system-out>17.953 &lt;= 50 (limit), margin 32.047 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.steady_state_error.q2" time="0">
      <system-out>fails: 0.06355 &gt; 0.0314159265 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.peak_effort.tau_q1" time="0">
      <system-out>25.8188 &lt;= 150 (limit), margin 124.1812 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.peak_command.tau_q1" time="0">
      <system-out>25.8188 &lt;= 150 (limit), margin 124.1812 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.time_in_saturation.tau_q1" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.peak_effort.tau_q2" time="0">
      <system-out>11.8659 &lt;= 15 (limit), margin 3.1341 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.peak_command.tau_q2" time="0">
      <system-out>11.8659 &lt;= 15 (limit), margin 3.1341 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.time_in_saturation.tau_q2" time="0">
      <system-out>0 &lt;= 10 (limit), margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="panda" tests="125" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/robots/panda.yaml" />
      <property name="sha256" value="9a02706fda68f5caa322cc92e0d2d9960f7f202d3cd33cd101a7ed7c6a3439eb" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="panda" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="panda" name="model.M_positive_definite" time="0">
      <system-out>0.00456603834 &gt;= 0 (limit), margin 0.00456603834 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="panda" name="model.skew_symmetry" time="0">
      <system-out>4.51080022e-15 &lt;= 1e-09 (limit), margin 9.9999548919978e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="panda" name="model.gravity_gradient" time="0">
      <system-out>6.7654028e-16 &lt;= 1e-09 (limit), margin 9.9999932345972e-10 [g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="panda" name="linear.controllable" time="0">
      <system-out>0.00140181827 &gt;= 1e-09 (limit), margin 0.00140181727 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="panda" name="linear.stabilizable" time="0">
      <system-out>0.00140181827 &gt;= 1e-09 (limit), margin 0.00140181727 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.gains_positive_definite" time="0">
      <system-out>0.248515 &gt;= 0 (limit), margin 0.248515 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.kp_condition" time="0">
      <system-out>2.11164 &gt;= 0 (limit), margin 2.11164 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.kv_condition" time="0">
      <system-out>0.251515 &gt;= 0 (limit), margin 0.251515 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.task_in_region" time="0">
      <system-out>31.3198091 &lt;= inf (limit), margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.initial_torque" time="0">
      <system-out>0.9 &lt;= 1 (limit), margin 0.1 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.local_linearization" time="0">
      <system-out>-1.88853294 &lt;= 0 (limit), margin 1.88853294 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.gains_positive_definite" time="0">
      <system-out>0.211164 &gt;= 0 (limit), margin 0.211164 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.kp_condition" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -2498.26 after 999 boxes (widest box half-width left 1.45), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.kv_condition" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -2498.26 after 999 boxes (widest box half-width left 1.45), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.alpha_interval" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -2498.26 after 999 boxes (widest box half-width left 1.45), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.alpha_choice" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -2498.26 after 999 boxes (widest box half-width left 1.45), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.bound_matrix" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -2498.26 after 999 boxes (widest box half-width left 1.45), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.region_radius" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -2498.26 after 999 boxes (widest box half-width left 1.45), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.task_in_region" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -2498.26 after 999 boxes (widest box half-width left 1.45), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.initial_torque" time="0">
      <system-out>0.9 &lt;= 1 (limit), margin 0.1 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.local_linearization" time="0">
      <system-out>-0.101172745 &lt;= 0 (limit), margin 0.101172745 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.decay" time="0">
      <system-out>1.88673647 &gt;= 0 (limit), margin 1.88673647 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>1.8 &gt;= 0 (limit), margin 1.8 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.discrete" time="0">
      <system-out>0.00374985471 &gt;= 0 (limit), margin 0.00374985471 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.saturated" time="0">
      <system-out>80 &gt;= 0 (limit), margin 80 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pid.decay" time="0">
      <system-out>0.101167406 &gt;= 0 (limit), margin 0.101167406 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pid.discrete" time="0">
      <system-out>0.000202299731 &gt;= 0 (limit), margin 0.000202299731 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pid.saturated" time="0">
      <system-out>undecided: not attempted: the loop has 21 states, more than the 14 the saturated-ellipsoid SDP is run for (raise it with the verify option saturated_max_states) [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the 21-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for (its cost grows like n^6; at 18-21 states it took 50-100 s per solve here and its candidate failed the numpy re-check); nothing is claimed, the exact and discrete certificates decide stability)</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.integration_error" time="0">
      <system-out>1.95706e-11 &lt;= 1e-06 (limit), margin 9.999804294e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.l2_deg" time="0">
      <system-out>5.2704 &lt;= 40.9825861 (limit), margin 35.7121861 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint1" time="0">
      <system-out>0.311403 &lt;= 5 (limit), margin 4.688597 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint1" time="0">
      <system-out>0.96747 &lt;= 50 (limit), margin 49.03253 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint1" time="0">
      <system-out>7.39e-08 &lt;= 0.006 (limit), margin 0.0059999261 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint2" time="0">
      <system-out>1.17019 &lt;= 5 (limit), margin 3.82981 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint2" time="0">
      <system-out>7.6562 &lt;= 50 (limit), margin 42.3438 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint2" time="0">
      <system-out>1.68226e-06 &lt;= 0.0057 (limit), margin 0.00569831774 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint3" time="0">
      <system-out>0.54517 &lt;= 5 (limit), margin 4.45483 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint3" time="0">
      <system-out>5.9605 &lt;= 50 (limit), margin 44.0395 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint3" time="0">
      <system-out>5.2645e-08 &lt;= 0.004 (limit), margin 0.003999947355 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint4" time="0">
      <system-out>0.50488 &lt;= 5 (limit), margin 4.49512 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint4" time="0">
      <system-out>0.52721 &lt;= 50 (limit), margin 49.47279 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint4" time="0">
      <system-out>4.40067e-07 &lt;= 0.00712 (limit), margin 0.007119559933 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint5" time="0">
      <system-out>0.33198 &lt;= 5 (limit), margin 4.66802 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint5" time="0">
      <system-out>0.1134 &lt;= 50 (limit), margin 49.8866 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint5" time="0">
      <system-out>5.2568e-08 &lt;= 0.004 (limit), margin 0.003999947432 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint6" time="0">
      <system-out>0.237911 &lt;= 5 (limit), margin 4.762089 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint6" time="0">
      <system-out>0.386718 &lt;= 50 (limit), margin 49.613282 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint6" time="0">
      <system-out>2.01694e-07 &lt;= 0.00458 (limit), margin 0.004579798306 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint7" time="0">
      <system-out>0.53401 &lt;= 5 (limit), margin 4.46599 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint7" time="0">
      <system-out>7.7726 &lt;= 50 (limit), margin 42.2274 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint7" time="0">
      <system-out>8.6501e-08 &lt;= 0.0057 (limit), margin 0.005699913499 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint1" time="0">
      <system-out>78.3 &lt;= 87 (limit), margin 8.7 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint1" time="0">
      <system-out>78.3 &lt;= 87 (limit), margin 8.7 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint1" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint2" time="0">
      <system-out>17.7202 &lt;= 87 (limit), margin 69.2798 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint2" time="0">
      <system-out>17.7202 &lt;= 87 (limit), margin 69.2798 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint2" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint3" time="0">
      <system-out>50.616 &lt;= 87 (limit), margin 36.384 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint3" time="0">
      <system-out>50.616 &lt;= 87 (limit), margin 36.384 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint3" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint4" time="0">
      <system-out>77.409 &lt;= 87 (limit), margin 9.591 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint4" time="0">
      <system-out>77.409 &lt;= 87 (limit), margin 9.591 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint4" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint5" time="0">
      <system-out>8.9419 &lt;= 12 (limit), margin 3.0581 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint5" time="0">
      <system-out>8.9419 &lt;= 12 (limit), margin 3.0581 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint5" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint6" time="0">
      <system-out>11.2035 &lt;= 12 (limit), margin 0.7965 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint6" time="0">
      <system-out>11.2035 &lt;= 12 (limit), margin 0.7965 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint6" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint7" time="0">
      <system-out>0.673 &lt;= 12 (limit), margin 11.327 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint7" time="0">
      <system-out>0.673 &lt;= 12 (limit), margin 11.327 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint7" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.integration_error" time="0">
      <system-out>1.96952e-11 &lt;= 1e-06 (limit), margin 9.999803048e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.l2_deg" time="0">
      <system-out>5.2761 &lt;= 40.9825861 (limit), margin 35.7064861 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint1" time="0">
      <system-out>0.473274 &lt;= 5 (limit), margin 4.526726 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint1" time="0">
      <system-out>2.13517 &lt;= 50 (limit), margin 47.86483 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint1" time="0">
      <system-out>0.00219899 &lt;= 0.006 (limit), margin 0.00380101 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint2" time="0">
      <system-out>0.77334 &lt;= 5 (limit), margin 4.22666 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint2" time="0">
      <system-out>8.9266 &lt;= 50 (limit), margin 41.0734 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint2" time="0">
      <system-out>0.00178299 &lt;= 0.0057 (limit), margin 0.00391701 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint3" time="0">
      <system-out>0.60279 &lt;= 5 (limit), margin 4.39721 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint3" time="0">
      <system-out>7.2784 &lt;= 50 (limit), margin 42.7216 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint3" time="0">
      <system-out>0.00151163 &lt;= 0.004 (limit), margin 0.00248837 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint4" time="0">
      <system-out>0.338969 &lt;= 5 (limit), margin 4.661031 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint4" time="0">
      <system-out>1.66595 &lt;= 50 (limit), margin 48.33405 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint4" time="0">
      <system-out>0.00262894 &lt;= 0.00712 (limit), margin 0.00449106 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint5" time="0">
      <system-out>0.312197 &lt;= 5 (limit), margin 4.687803 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint5" time="0">
      <system-out>1.32555 &lt;= 50 (limit), margin 48.67445 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint5" time="0">
      <system-out>0.00161726 &lt;= 0.004 (limit), margin 0.00238274 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint6" time="0">
      <system-out>0.228346 &lt;= 5 (limit), margin 4.771654 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint6" time="0">
      <system-out>1.47934 &lt;= 50 (limit), margin 48.52066 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint6" time="0">
      <system-out>0.00162929 &lt;= 0.00458 (limit), margin 0.00295071 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint7" time="0">
      <system-out>0.59095 &lt;= 5 (limit), margin 4.40905 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint7" time="0">
      <system-out>9.0341 &lt;= 50 (limit), margin 40.9659 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint7" time="0">
      <system-out>0.00201975 &lt;= 0.0057 (limit), margin 0.00368025 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint1" time="0">
      <system-out>78.3 &lt;= 87 (limit), margin 8.7 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint1" time="0">
      <system-out>78.3 &lt;= 87 (limit), margin 8.7 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint1" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint2" time="0">
      <system-out>17.7202 &lt;= 87 (limit), margin 69.2798 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint2" time="0">
      <system-out>17.7202 &lt;= 87 (limit), margin 69.2798 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint2" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint3" time="0">
      <system-out>50.641 &lt;= 87 (limit), margin 36.359 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint3" time="0">
      <system-out>50.641 &lt;= 87 (limit), margin 36.359 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint3" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint4" time="0">
      <system-out>77.409 &lt;= 87 (limit), margin 9.591 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint4" time="0">
      <system-out>77.409 &lt;= 87 (limit), margin 9.591 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint4" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint5" time="0">
      <system-out>8.9443 &lt;= 12 (limit), margin 3.0557 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint5" time="0">
      <system-out>8.9443 &lt;= 12 (limit), margin 3.0557 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint5" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint6" time="0">
      <system-out>11.2086 &lt;= 12 (limit), margin 0.7914 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint6" time="0">
      <system-out>11.2086 &lt;= 12 (limit), margin 0.7914 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint6" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint7" time="0">
      <system-out>0.67352 &lt;= 12 (limit), margin 11.32648 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint7" time="0">
      <system-out>0.67352 &lt;= 12 (limit), margin 11.32648 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint7" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="puma560" tests="113" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/robots/puma560.yaml" />
      <property name="sha256" value="df5a0c69b44fa2322aa0bb645d858404bc4f2de73e48621040811338d0bdc8d2" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="puma560" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="puma560" name="model.M_positive_definite" time="0">
      <system-out>0.171344284 &gt;= 0 (limit), margin 0.171344284 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="puma560" name="model.skew_symmetry" time="0">
      <system-out>2.84642156e-15 &lt;= 1e-09 (limit), margin 9.9999715357844e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="puma560" name="model.gravity_gradient" time="0">
      <system-out>2.29076207e-15 &lt;= 1e-09 (limit), margin 9.9999770923793e-10 [g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="puma560" name="linear.controllable" time="0">
      <system-out>0.008977856 &gt;= 1e-09 (limit), margin 0.008977855 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="puma560" name="linear.stabilizable" time="0">
      <system-out>0.008977856 &gt;= 1e-09 (limit), margin 0.008977855 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.gains_positive_definite" time="0">
      <system-out>6.97596 &gt;= 0 (limit), margin 6.97596 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.kp_condition" time="0">
      <system-out>63.3747 &gt;= 0 (limit), margin 63.3747 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.kv_condition" time="0">
      <system-out>7.403243 &gt;= 0 (limit), margin 7.403243 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.task_in_region" time="0">
      <system-out>39.7707124 &lt;= inf (limit), margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.initial_torque" time="0">
      <system-out>0.9 &lt;= 1 (limit), margin 0.1 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.friction_model" time="0">
      <system-out>undecided: the spec has Coulomb/static friction (up to 25.9836); the Lyapunov analysis covers viscous friction only, so with it the conclusions about the step (convergence to q_d) are not proved (25.9836065 against &lt;= 0 (limit)) [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) is outside Pérez Méndez 2022, §3.4, which analyses viscous friction only)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.local_linearization" time="0">
      <system-out>-5.1561334 &lt;= 0 (limit), margin 5.1561334 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.gains_positive_definite" time="0">
      <system-out>0.150824 &gt;= 0 (limit), margin 0.150824 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.kp_condition" time="0">
      <system-out>63.3747 &gt;= 0 (limit), margin 63.3747 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.kv_condition" time="0">
      <system-out>undecided: fails with the guaranteed bounds of the model constants but holds with the best values found by search; the true constants lie between (refine with a smaller --gap) (7.7570633 against &gt;= 16.9529442 (limit)) [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)] (expected inconclusive: fails with the certified k_C1 &lt;= 112, passes with the searched 1.49)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.alpha_interval" time="0">
      <system-out>undecided: fails with the guaranteed bounds of the model constants but holds with the best values found by search; the true constants lie between (refine with a smaller --gap) (0.00108895421 against &gt;= 0.00237989292 (limit)) [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty] (expected inconclusive: the interval (3.21) is empty with the certified constants, not with the searched ones)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.alpha_choice" time="0">
      <system-out>fails: -0.390918851 &lt; 0 (limit) [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))] (expected fail: no α lies in the interval (3.21) computed with the certified (conservative) constants: it is empty)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.bound_matrix" time="0">
      <system-out>undecided: fails with the guaranteed bounds of the model constants but holds with the best values found by search; the true constants lie between (refine with a smaller --gap) (-3.35845344 against &gt;= 0 (limit)) [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)] (expected inconclusive: fails with the certified constants, passes with the searched ones)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.region_radius" time="0">
      <system-out>28.8487255 &gt;= 0 (limit), margin 28.8487255 [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.task_in_region" time="0">
      <system-out>10.9013636 &lt;= 3869.72226 (limit), margin 3858.8208964 [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.initial_torque" time="0">
      <system-out>0.89719089 &lt;= 1 (limit), margin 0.10280911 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.friction_model" time="0">
      <system-out>undecided: the spec has Coulomb/static friction (up to 25.9836); the Lyapunov analysis covers viscous friction only, so with it the conclusions about the step (convergence to q_d) are not proved (25.9836065 against &lt;= 0 (limit)) [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) is outside Pérez Méndez 2022, §3.4, which analyses viscous friction only)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.local_linearization" time="0">
      <system-out>-0.00238057902 &lt;= 0 (limit), margin 0.00238057902 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.decay" time="0">
      <system-out>5.1510564 &gt;= 0 (limit), margin 5.1510564 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>5.1 &gt;= 0 (limit), margin 5.1 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.discrete" time="0">
      <system-out>0.0102543882 &gt;= 0 (limit), margin 0.0102543882 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.saturated" time="0">
      <system-out>100 &gt;= 0 (limit), margin 100 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pid.decay" time="0">
      <system-out>0.00238054009 &gt;= 0 (limit), margin 0.00238054009 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pid.discrete" time="0">
      <system-out>4.76060317e-06 &gt;= 0 (limit), margin 4.76060317e-06 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pid.saturated" time="0">
      <system-out>undecided: not attempted: the loop has 18 states, more than the 14 the saturated-ellipsoid SDP is run for (raise it with the verify option saturated_max_states) [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the 18-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for (its cost grows like n^6); nothing is claimed, the exact and discrete certificates decide stability)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.integration_error" time="0">
      <system-out>2.15882e-08 &lt;= 1e-06 (limit), margin 9.784118e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.l2_deg" time="0">
      <system-out>6.1044 &lt;= 33.5960759 (limit), margin 27.4916759 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q1" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q1" time="0">
      <system-out>fails: 0.064151 &gt; 0.006 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q2" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q2" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q2" time="0">
      <system-out>fails: 0.0093002 &gt; 0.0037 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q3" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q3" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q3" time="0">
      <system-out>fails: 0.0214489 &gt; 0.004832 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q4" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q4" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q4" time="0">
      <system-out>fails: 0.0098226 &gt; 0.004 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q5" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q5" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q5" time="0">
      <system-out>fails: 0.0134824 &gt; 0.0057 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q6" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q6" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q6" time="0">
      <system-out>fails: 0.0057844 &gt; 0.004 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q1" time="0">
      <system-out>87.84 &lt;= 97.6 (limit), margin 9.76 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q1" time="0">
      <system-out>87.84 &lt;= 97.6 (limit), margin 9.76 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q1" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q2" time="0">
      <system-out>90.18 &lt;= 186.4 (limit), margin 96.22 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q2" time="0">
      <system-out>90.18 &lt;= 186.4 (limit), margin 96.22 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q2" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q3" time="0">
      <system-out>65.654 &lt;= 89.4 (limit), margin 23.746 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q3" time="0">
      <system-out>65.654 &lt;= 89.4 (limit), margin 23.746 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q3" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q4" time="0">
      <system-out>21.752 &lt;= 24.2 (limit), margin 2.448 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q4" time="0">
      <system-out>21.752 &lt;= 24.2 (limit), margin 2.448 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q4" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q5" time="0">
      <system-out>18.0336 &lt;= 20.1 (limit), margin 2.0664 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q5" time="0">
      <system-out>18.0336 &lt;= 20.1 (limit), margin 2.0664 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q5" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q6" time="0">
      <system-out>19.17 &lt;= 21.3 (limit), margin 2.13 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q6" time="0">
      <system-out>19.17 &lt;= 21.3 (limit), margin 2.13 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q6" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.integration_error" time="0">
      <system-out>1.74325e-07 &lt;= 1e-06 (limit), margin 8.25675e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.l2_deg" time="0">
      <system-out>20.7233 &lt;= 33.5960759 (limit), margin 12.8727759 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q1" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q1" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q1" time="0">
      <system-out>fails: 0.3 &gt; 0.006 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q2" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q2" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q2" time="0">
      <system-out>fails: 0.161628 &gt; 0.0037 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q3" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q3" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q3" time="0">
      <system-out>fails: 0.096183 &gt; 0.004832 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q4" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q4" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q4" time="0">
      <system-out>fails: 0.0166084 &gt; 0.004 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q5" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q5" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q5" time="0">
      <system-out>fails: 0.0132465 &gt; 0.0057 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q6" time="0">
      <system-out>fails: 5.001 &gt; 5 (limit) [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q6" time="0">
      <system-out>0 &lt;= 50 (limit), margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q6" time="0">
      <system-out>fails: 0.0085924 &gt; 0.004 (limit) [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q1" time="0">
      <system-out>19.2387 &lt;= 97.6 (limit), margin 78.3613 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q1" time="0">
      <system-out>19.2387 &lt;= 97.6 (limit), margin 78.3613 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q1" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q2" time="0">
      <system-out>20.8895 &lt;= 186.4 (limit), margin 165.5105 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q2" time="0">
      <system-out>20.8895 &lt;= 186.4 (limit), margin 165.5105 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q2" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q3" time="0">
      <system-out>9.2787 &lt;= 89.4 (limit), margin 80.1213 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q3" time="0">
      <system-out>9.2787 &lt;= 89.4 (limit), margin 80.1213 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q3" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q4" time="0">
      <system-out>12.675 &lt;= 24.2 (limit), margin 11.525 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q4" time="0">
      <system-out>12.675 &lt;= 24.2 (limit), margin 11.525 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q4" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q5" time="0">
      <system-out>18.0336 &lt;= 20.1 (limit), margin 2.0664 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q5" time="0">
      <system-out>18.0336 &lt;= 20.1 (limit), margin 2.0664 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q5" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q6" time="0">
      <system-out>12.675 &lt;= 21.3 (limit), margin 8.625 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q6" time="0">
      <system-out>12.675 &lt;= 21.3 (limit), margin 8.625 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q6" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="ur5" tests="113" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/robots/ur5.yaml" />
      <property name="sha256" value="791f17afcc0505b5d83b7d45a98e20da4c01f8aa080458e575ebed7f3198cf66" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="ur5" name="model.M_symmetric" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="ur5" name="model.M_positive_definite" time="0">
      <system-out>0.0158288537 &gt;= 0 (limit), margin 0.0158288537 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="ur5" name="model.skew_symmetry" time="0">
      <system-out>1.55431224e-15 &lt;= 1e-09 (limit), margin 9.9999844568776e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="ur5" name="model.gravity_gradient" time="0">
      <system-out>7.2392831e-16 &lt;= 1e-09 (limit), margin 9.9999927607169e-10 [g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="ur5" name="linear.controllable" time="0">
      <system-out>0.00360377622 &gt;= 1e-09 (limit), margin 0.00360377522 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="ur5" name="linear.stabilizable" time="0">
      <system-out>0.00360377622 &gt;= 1e-09 (limit), margin 0.00360377522 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.gains_positive_definite" time="0">
      <system-out>0.714754 &gt;= 0 (limit), margin 0.714754 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.kp_condition" time="0">
      <system-out>6.70097 &gt;= 0 (limit), margin 6.70097 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.kv_condition" time="0">
      <system-out>0.714754 &gt;= 0 (limit), margin 0.714754 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.region_radius" time="0">
      <system-out>inf &gt;= 0 (limit), margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.task_in_region" time="0">
      <system-out>44.8905594 &lt;= inf (limit), margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.initial_torque" time="0">
      <system-out>0.9 &lt;= 1 (limit), margin 0.1 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.local_linearization" time="0">
      <system-out>-5.7482132 &lt;= 0 (limit), margin 5.7482132 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.gains_symmetric" time="0">
      <system-out>0 &lt;= 1e-12 (limit), margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.gains_positive_definite" time="0">
      <system-out>0.266717 &gt;= 0 (limit), margin 0.266717 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.kp_condition" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -859.305 after 999 boxes (widest box half-width left 1.57), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.kv_condition" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -859.305 after 999 boxes (widest box half-width left 1.57), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.alpha_interval" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -859.305 after 999 boxes (widest box half-width left 1.57), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.alpha_choice" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -859.305 after 999 boxes (widest box half-width left 1.57), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.bound_matrix" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -859.305 after 999 boxes (widest box half-width left 1.57), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.region_radius" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -859.305 after 999 boxes (widest box half-width left 1.57), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.task_in_region" time="0">
      <system-out>undecided: the model constants are not available: no guaranteed bound: this plant is evaluated numerically (Pinocchio) and has no symbolic model for the interval branch and bound; the value is the extreme found over 400 random configurations in the joint ranges (seed 0); the arb branch and bound over q (chain_lambda_min) reached only -859.305 after 999 boxes (widest box half-width left 1.57), not a positive bound [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.initial_torque" time="0">
      <system-out>0.89500934 &lt;= 1 (limit), margin 0.10499066 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.friction_model" time="0">
      <system-out>0 &lt;= 0 (limit), margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.local_linearization" time="0">
      <system-out>-0.00213203746 &lt;= 0 (limit), margin 0.00213203746 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.decay" time="0">
      <system-out>5.7425133 &gt;= 0 (limit), margin 5.7425133 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>5 &gt;= 0 (limit), margin 5 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.discrete" time="0">
      <system-out>0.011427455 &gt;= 0 (limit), margin 0.011427455 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.saturated" time="0">
      <system-out>60 &gt;= 0 (limit), margin 60 [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>0 &lt;= 0.5 (limit), margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the ellipsoid certified for the linearized loop: seeded samples (N = ⌈ln p / ln(1 − s)⌉, s = 1 %, p = 10⁻³: 688) and a pattern search for the worst start (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pid.decay" time="0">
      <system-out>0.00213179761 &gt;= 0 (limit), margin 0.00213179761 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pid.discrete" time="0">
      <system-out>4.26358984e-06 &gt;= 0 (limit), margin 4.26358984e-06 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pid.saturated" time="0">
      <system-out>undecided: not attempted: the loop has 18 states, more than the 14 the saturated-ellipsoid SDP is run for (raise it with the verify option saturated_max_states) [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the 18-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for (its cost grows like n^6; at 18-21 states it took 50-100 s per solve here and its candidate failed the numpy re-check); nothing is claimed, the exact and discrete certificates decide stability)</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.integration_error" time="0">
      <system-out>5.909e-12 &lt;= 1e-06 (limit), margin 9.99994091e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.l2_deg" time="0">
      <system-out>3.59617 &lt;= 30.8547215 (limit), margin 27.2585515 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.shoulder_pan_joint" time="0">
      <system-out>0.265904 &lt;= 5 (limit), margin 4.734096 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.shoulder_pan_joint" time="0">
      <system-out>0.94158 &lt;= 50 (limit), margin 49.05842 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.shoulder_pan_joint" time="0">
      <system-out>6.9945e-15 &lt;= 0.006 (limit), margin 0.00599999999999301 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.shoulder_lift_joint" time="0">
      <system-out>0.54887 &lt;= 5 (limit), margin 4.45113 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.shoulder_lift_joint" time="0">
      <system-out>13.8741 &lt;= 50 (limit), margin 36.1259 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.shoulder_lift_joint" time="0">
      <system-out>3.61933e-14 &lt;= 0.004 (limit), margin 0.00399999999996381 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.elbow_joint" time="0">
      <system-out>0.290779 &lt;= 5 (limit), margin 4.709221 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.elbow_joint" time="0">
      <system-out>1.45978 &lt;= 50 (limit), margin 48.54022 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.elbow_joint" time="0">
      <system-out>8.4377e-15 &lt;= 0.004 (limit), margin 0.00399999999999156 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.wrist_1_joint" time="0">
      <system-out>0.51771 &lt;= 5 (limit), margin 4.48229 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.wrist_1_joint" time="0">
      <system-out>0.450296 &lt;= 50 (limit), margin 49.549704 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.wrist_1_joint" time="0">
      <system-out>1.19072e-14 &lt;= 0.004 (limit), margin 0.00399999999998809 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.wrist_2_joint" time="0">
      <system-out>0.460058 &lt;= 5 (limit), margin 4.539942 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.wrist_2_joint" time="0">
      <system-out>0.0066773 &lt;= 50 (limit), margin 49.9933227 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.wrist_2_joint" time="0">
      <system-out>2.08167e-15 &lt;= 0.004 (limit), margin 0.00399999999999792 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.wrist_3_joint" time="0">
      <system-out>0.51328 &lt;= 5 (limit), margin 4.48672 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.wrist_3_joint" time="0">
      <system-out>6.3882 &lt;= 50 (limit), margin 43.6118 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.wrist_3_joint" time="0">
      <system-out>2.09833e-14 &lt;= 0.004 (limit), margin 0.00399999999997902 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_shoulder_pan_joint" time="0">
      <system-out>135 &lt;= 150 (limit), margin 15 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_shoulder_pan_joint" time="0">
      <system-out>135 &lt;= 150 (limit), margin 15 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_shoulder_pan_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_shoulder_lift_joint" time="0">
      <system-out>62.026 &lt;= 150 (limit), margin 87.974 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_shoulder_lift_joint" time="0">
      <system-out>62.026 &lt;= 150 (limit), margin 87.974 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_shoulder_lift_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_elbow_joint" time="0">
      <system-out>103.742 &lt;= 150 (limit), margin 46.258 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_elbow_joint" time="0">
      <system-out>103.742 &lt;= 150 (limit), margin 46.258 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_elbow_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_wrist_1_joint" time="0">
      <system-out>25.0603 &lt;= 28 (limit), margin 2.9397 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_wrist_1_joint" time="0">
      <system-out>25.0603 &lt;= 28 (limit), margin 2.9397 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_wrist_1_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_wrist_2_joint" time="0">
      <system-out>25.2 &lt;= 28 (limit), margin 2.8 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_wrist_2_joint" time="0">
      <system-out>25.2 &lt;= 28 (limit), margin 2.8 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_wrist_2_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_wrist_3_joint" time="0">
      <system-out>1.3402 &lt;= 28 (limit), margin 26.6598 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_wrist_3_joint" time="0">
      <system-out>1.3402 &lt;= 28 (limit), margin 26.6598 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_wrist_3_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.completed" time="0">
      <system-out>1 &gt;= 1 (limit), margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.integration_error" time="0">
      <system-out>5.6244e-12 &lt;= 1e-06 (limit), margin 9.999943756e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.l2_deg" time="0">
      <system-out>4.34091 &lt;= 30.8547215 (limit), margin 26.5138115 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.shoulder_pan_joint" time="0">
      <system-out>1.43691 &lt;= 5 (limit), margin 3.56309 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.shoulder_pan_joint" time="0">
      <system-out>19.9021 &lt;= 50 (limit), margin 30.0979 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.shoulder_pan_joint" time="0">
      <system-out>6.2901e-05 &lt;= 0.006 (limit), margin 0.005937099 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.shoulder_lift_joint" time="0">
      <system-out>1.8622 &lt;= 5 (limit), margin 3.1378 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.shoulder_lift_joint" time="0">
      <system-out>39.6044 &lt;= 50 (limit), margin 10.3956 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.shoulder_lift_joint" time="0">
      <system-out>5.1066e-05 &lt;= 0.004 (limit), margin 0.003948934 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.elbow_joint" time="0">
      <system-out>1.30458 &lt;= 5 (limit), margin 3.69542 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.elbow_joint" time="0">
      <system-out>17.1011 &lt;= 50 (limit), margin 32.8989 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.elbow_joint" time="0">
      <system-out>5.4643e-05 &lt;= 0.004 (limit), margin 0.003945357 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.wrist_1_joint" time="0">
      <system-out>0.73024 &lt;= 5 (limit), margin 4.26976 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.wrist_1_joint" time="0">
      <system-out>1.40129 &lt;= 50 (limit), margin 48.59871 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.wrist_1_joint" time="0">
      <system-out>4.33164e-05 &lt;= 0.004 (limit), margin 0.0039566836 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.wrist_2_joint" time="0">
      <system-out>0.62169 &lt;= 5 (limit), margin 4.37831 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.wrist_2_joint" time="0">
      <system-out>1.13328 &lt;= 50 (limit), margin 48.86672 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.wrist_2_joint" time="0">
      <system-out>4.53385e-05 &lt;= 0.004 (limit), margin 0.0039546615 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.wrist_3_joint" time="0">
      <system-out>0.403416 &lt;= 5 (limit), margin 4.596584 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.wrist_3_joint" time="0">
      <system-out>0.063904 &lt;= 50 (limit), margin 49.936096 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.wrist_3_joint" time="0">
      <system-out>4.51121e-05 &lt;= 0.004 (limit), margin 0.0039548879 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_shoulder_pan_joint" time="0">
      <system-out>37.5384 &lt;= 150 (limit), margin 112.4616 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_shoulder_pan_joint" time="0">
      <system-out>37.5384 &lt;= 150 (limit), margin 112.4616 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_shoulder_pan_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_shoulder_lift_joint" time="0">
      <system-out>53.145 &lt;= 150 (limit), margin 96.855 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_shoulder_lift_joint" time="0">
      <system-out>53.145 &lt;= 150 (limit), margin 96.855 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_shoulder_lift_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_elbow_joint" time="0">
      <system-out>20.6965 &lt;= 150 (limit), margin 129.3035 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_elbow_joint" time="0">
      <system-out>20.6965 &lt;= 150 (limit), margin 129.3035 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_elbow_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_wrist_1_joint" time="0">
      <system-out>25.0603 &lt;= 28 (limit), margin 2.9397 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_wrist_1_joint" time="0">
      <system-out>25.0603 &lt;= 28 (limit), margin 2.9397 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_wrist_1_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_wrist_2_joint" time="0">
      <system-out>25.0256 &lt;= 28 (limit), margin 2.9744 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_wrist_2_joint" time="0">
      <system-out>25.0256 &lt;= 28 (limit), margin 2.9744 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_wrist_2_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_wrist_3_joint" time="0">
      <system-out>25.0256 &lt;= 28 (limit), margin 2.9744 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_wrist_3_joint" time="0">
      <system-out>25.0256 &lt;= 28 (limit), margin 2.9744 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_wrist_3_joint" time="0">
      <system-out>0 &lt;= 5 (limit), margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="spherical-pendulum-paper-linear" tests="12" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/spherical-pendulum-paper-linear.yaml" />
      <property name="sha256" value="7879e006519ab576689301130f64b6c673fa276c9991b7a3ed72b9b4cd60a1b5" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="spherical-pendulum-paper-linear" name="linear.controllable" time="0">
      <system-out>fails: 5.7586311e-18 &lt; 1e-09 (limit) [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ] (expected fail: sec. IV-B misprint (b, c in the eps_dot column) makes the printed y-plane uncontrollable (rank 7/8))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="linear.stabilizable" time="0">
      <system-out>fails: 5.7586311e-18 &lt; 1e-09 (limit) [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0] (expected fail: the uncontrollable printed y-plane mode at lambda = 0 ... and c &gt; 0 is unstable)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="closed_loop.paper_pd.stable" time="0">
      <system-out>fails: 33.1185046 &gt; 0 (limit) [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)] (expected fail: sec. V gains on the printed model as the paper pairs them (max Re 33.1))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="closed_loop.paper_pd.discrete_stable" time="0">
      <system-out>fails: 1.03391834 &gt; 1 (limit) [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time] (expected fail: sec. V gains on the printed model as the paper pairs them (max Re 33.1))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="closed_loop.paper_pd_swapped.stable" time="0">
      <system-out>fails: 76.166565 &gt; 0 (limit) [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)] (expected fail: sec. V gains paired as sec. IV-C suggests (max Re 76.2))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="closed_loop.paper_pd_swapped.discrete_stable" time="0">
      <system-out>fails: 1.07801688 &gt; 1 (limit) [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time] (expected fail: sec. V gains paired as sec. IV-C suggests (max Re 76.2))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd.decay" time="0">
      <system-out>fails: 33.1185046 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd.decay_sdp" time="0">
      <system-out>fails: 33.1185046 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd.discrete" time="0">
      <system-out>fails: 1.03391834 &gt; 1 (limit) [spectral radius ρ(A_d) &lt; 1 is necessary (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd_swapped.decay" time="0">
      <system-out>fails: 76.166565 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd_swapped.decay_sdp" time="0">
      <system-out>fails: 76.166565 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd_swapped.discrete" time="0">
      <system-out>fails: 1.07801688 &gt; 1 (limit) [spectral radius ρ(A_d) &lt; 1 is necessary (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
  </testsuite>
  <testsuite name="spherical-pendulum" tests="44" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/spherical-pendulum.yaml" />
      <property name="sha256" value="a4e3ce2005eaa91472db68452989df798e45871e149cbbf514da20199c7f84c0" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.4" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="spherical-pendulum" name="model.M_symmetric" time="0">
      <system-out>1.73472348e-18 &lt;= 1e-09 (limit), margin 9.99999998265277e-10 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="model.M_positive_definite" time="0">
      <system-out>0.00189329801 &gt;= 0 (limit), margin 0.00189329801 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="model.skew_symmetry" time="0">
      <system-out>6.2073254e-17 &lt;= 1e-09 (limit), margin 9.99999937926746e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="model.gravity_gradient" time="0">
      <system-out>0 &lt;= 1e-09 (limit), margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="linear.controllable" time="0">
      <system-out>0.0310649305 &gt;= 1e-09 (limit), margin 0.0310649295 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="linear.stabilizable" time="0">
      <system-out>0.0310649305 &gt;= 1e-09 (limit), margin 0.0310649295 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="linear.observable" time="0">
      <system-out>1 &gt;= 1e-09 (limit), margin 0.999999999 [PBH: rank [A − λI; C] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.lqr.stable" time="0">
      <system-out>-0.063379256 &lt;= 0 (limit), margin 0.063379256 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.lqr.discrete_stable" time="0">
      <system-out>0.99993663 &lt;= 1 (limit), margin 6.337e-05 [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.paper_pd.stable" time="0">
      <system-out>fails: 5.6737323 &gt; 0 (limit) [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)] (expected fail: Alvarado, Campa &amp; Ollervides, sec. V gains as the paper pairs them: unstable on the derived model (see above))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.paper_pd.discrete_stable" time="0">
      <system-out>fails: 1.00568985 &gt; 1 (limit) [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time] (expected fail: Alvarado, Campa &amp; Ollervides, sec. V gains as the paper pairs them: unstable on the derived model (see above))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.paper_pd_swapped.stable" time="0">
      <system-out>fails: 5.7092509 &gt; 0 (limit) [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)] (expected fail: sec. V gains paired as the coupling of sec. IV-C says: unstable on the derived model)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.paper_pd_swapped.discrete_stable" time="0">
      <system-out>fails: 1.00572547 &gt; 1 (limit) [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time] (expected fail: sec. V gains paired as the coupling of sec. IV-C says: unstable on the derived model)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="design.lqr.gain_current" time="0">
      <system-out>4.54689191e-07 &lt;= 0.0001 (limit), margin 9.9545310809e-05 [max |K − K_design| / max |K_design| &lt;= 1e-4: the gain is the one its `design:` produces (6 significant digits written)]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.decay" time="0">
      <system-out>0.057041336 &gt;= 0 (limit), margin 0.057041336 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>0.063 &gt;= 0 (limit), margin 0.063 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.discrete" time="0">
      <system-out>0.000125478894 &gt;= 0 (limit), margin 0.000125478894 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.robust" time="0">
      <system-out>0.06 &gt;= 0 (limit), margin 0.06 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.saturated" time="0">
      <system-out>undecided: the ellipsoid did not pass the numpy re-check (0.1 against &gt;= 0 (limit)) [invariant ellipsoid {xᵀPx ≤ 1} of the linearized loop ẋ = Ax + B sat(−Kx) (the nonlinear loop: saturated_simulation): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the sector SDP ends optimal_inaccurate and its P fails the numpy re-check of the sector LMI (by 1e-6, scaled): no certified ellipsoid for the linearized saturated loop)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.saturated_simulation" time="0">
      <system-out>undecided: not run: lyapunov.lqr.saturated certified no ellipsoid to simulate from [simulations of the nonlinear loop from the boundary of the certified ellipsoid] (expected inconclusive: no certified ellipsoid to simulate from (see lyapunov.lqr.saturated); an earlier, kernel-dependent 0.145 deg ellipsoid was refuted on the nonlinear plant (6 of 8 boundary runs diverged))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.decay" time="0">
      <system-out>fails: 5.6737323 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.decay_sdp" time="0">
      <system-out>fails: 5.6737323 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.discrete" time="0">
      <system-out>fails: 1.00568985 &gt; 1 (limit) [spectral radius ρ(A_d) &lt; 1 is necessary (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.robust" time="0">
      <system-out>fails: 5.8167611 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.saturated" time="0">
      <system-out>fails: 5.6737323 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.decay" time="0">
      <system-out>fails: 5.7092509 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.decay_sdp" time="0">
      <system-out>fails: 5.7092509 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.discrete" time="0">
      <system-out>fails: 1.00572547 &gt; 1 (limit) [spectral radius ρ(A_d) &lt; 1 is necessary (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.robust" time="0">
      <system-out>fails: 5.8533368 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.saturated" time="0">
      <system-out>fails: 5.7092509 &gt; 0 (limit) [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.x.x_dot" time="0">
      <system-out>0 &lt;= 0.01 (limit), margin 0.01 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 1]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.delta.delta_dot" time="0">
      <system-out>0 &lt;= 0.01 (limit), margin 0.01 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 1]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.x_dot.delta" time="0">
      <system-out>fails: 0.99958894 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry b] (expected fail: b of eq. (12) = -g mp/M assumes a force-driven platform; with the motors of eq. (10) the platform is almost position-driven and the tilt barely pushes it back)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.delta_dot.delta" time="0">
      <system-out>fails: 0.297301629 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry c] (expected fail: c of eq. (12) = g (M + mp)/(M lp); the coupled plant gives about g/lp (platform held by the reflected motor inertia))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.y.y_dot" time="0">
      <system-out>0 &lt;= 0.01 (limit), margin 0.01 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 1]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.eps.eps_dot" time="0">
      <system-out>0 &lt;= 0.01 (limit), margin 0.01 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 1]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.y_dot.eps" time="0">
      <system-out>fails: 1 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 0] (expected fail: sec. IV-B prints b in the eps_dot column (misprint) and the value differs as for x)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.y_dot.eps_dot" time="0">
      <system-out>fails: 1 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry b] (expected fail: sec. IV-B prints b in the eps_dot column (misprint) and the value differs as for x)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.eps_dot.eps" time="0">
      <system-out>fails: 1 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 0] (expected fail: sec. IV-B prints c in the eps_dot column (misprint) and the value differs as for x)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.eps_dot.eps_dot" time="0">
      <system-out>fails: 1 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry c] (expected fail: sec. IV-B prints c in the eps_dot column (misprint) and the value differs as for x)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.B.x_dot.v2" time="0">
      <system-out>fails: 0.99939512 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry -d*kF] (expected fail: a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.B.delta_dot.v2" time="0">
      <system-out>fails: 0.99939512 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry -e*kF] (expected fail: a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.B.y_dot.v1" time="0">
      <system-out>fails: 0.99939512 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry d*kF] (expected fail: a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.B.eps_dot.v1" time="0">
      <system-out>fails: 0.99939512 &gt; 0.01 (limit) [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry e*kF] (expected fail: a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large)</system-out>
    </testcase>
  </testsuite>
</testsuites>
