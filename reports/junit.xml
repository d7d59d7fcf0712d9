<?xml version="1.0" encoding="UTF-8"?>
<testsuites name="ctrlcheck" tests="854" failures="0" errors="0" skipped="0">
  <testsuite name="acrobot" tests="11" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/acrobot.yaml" />
      <property name="sha256" value="81c304149391a655ae4a91c2de094c8e553b73ea0daad8fb8c638daf3b406e66" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="acrobot" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="acrobot" name="model.M_positive_definite" time="0">
      <system-out>measured 0.131919 &gt;= bound 0, margin 0.131919 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="acrobot" name="model.skew_symmetry" time="0">
      <system-out>measured 4.44089e-16 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="acrobot" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="acrobot" name="linear.controllable" time="0">
      <system-out>measured 0.00175842 &gt;= bound 1e-09, margin 0.00175842 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="acrobot" name="linear.stabilizable" time="0">
      <system-out>measured 0.00175842 &gt;= bound 1e-09, margin 0.00175842 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="acrobot" name="closed_loop.lqr.stable" time="0">
      <system-out>measured -2.19639 &lt;= bound 0, margin 2.19639 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="acrobot" name="lyapunov.lqr.decay" time="0">
      <system-out>measured 2.1942 &gt;= bound 0, margin 2.1942 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="acrobot" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>measured 1.30224 &gt;= bound 0, margin 1.30224 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="acrobot" name="lyapunov.lqr.saturated" time="0">
      <system-out>measured 2.79205 &gt;= bound 0, margin 2.79205 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="acrobot" name="lyapunov.lqr.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="anthropomorphic-3dof" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="model.M_positive_definite" time="0">
      <system-out>measured 0.0227565 &gt;= bound 0, margin 0.0227565 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="model.skew_symmetry" time="0">
      <system-out>measured 1.11022e-15 &lt;= bound 1e-09, margin 9.99999e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="linear.controllable" time="0">
      <system-out>measured 0.00581643 &gt;= bound 1e-09, margin 0.00581643 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="linear.stabilizable" time="0">
      <system-out>measured 0.00581643 &gt;= bound 1e-09, margin 0.00581643 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.gains_positive_definite" time="0">
      <system-out>measured 1.24 &gt;= bound 0, margin 1.24 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.kp_condition" time="0">
      <system-out>measured 4 &gt;= bound 0, margin 4 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.kv_condition" time="0">
      <system-out>measured 1.24 &gt;= bound 0, margin 1.24 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.task_in_region" time="0">
      <system-out>measured 24.9824 &lt;= bound inf, margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.initial_torque" time="0">
      <system-out>measured 1.5708 &lt;= bound 1, margin -0.570796 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)] (expected fail: at t = 0 the elbow is asked kp3 * 90 deg = 4 * pi/2 = 6.28 N m, above its 4 N m limit (Tabla 4.1): the linear PD starts saturated)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pd.local_linearization" time="0">
      <system-out>measured -1.43372 &lt;= bound 0, margin 1.43372 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.gains_positive_definite" time="0">
      <system-out>measured 0.0248 &gt;= bound 0, margin 0.0248 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.kp_condition" time="0">
      <system-out>measured 4 &gt;= bound 0, margin 4 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.kv_condition" time="0">
      <system-out>measured 1.24 &gt;= bound 4.91018, margin -3.67018 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)] (expected fail: (4.3) with its inequality corrected needs λmin{Kv} &gt; λmax{Ki}/λmin{Kp} · λ²max{M}/λmin{M} = 0.4/4 · 1.056²/0.0227 = 4.9; Tabla 4.2 gives λmin{Kv} = 0.31 * 4 = 1.24)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.alpha_interval" time="0">
      <system-out>measured 0.0252537 &gt;= bound 0.1, margin -0.0747463 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty] (expected fail: (3.21) is empty (equivalent to (3.30) = the corrected (4.3)))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.alpha_choice" time="0">
      <system-out>measured -0.6881 &gt;= bound 0, margin -0.6881 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))] (expected fail: no α lies in the empty interval (3.21))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.bound_matrix" time="0">
      <system-out>measured -0.281172 &gt;= bound 0, margin -0.281172 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)] (expected fail: the lower-bound matrix (3.27) is indefinite for every α outside (3.21))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.region_radius" time="0">
      <system-out>measured 24.333 &gt;= bound 0, margin 24.333 [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.task_in_region" time="0">
      <system-out>measured 26.1153 &lt;= bound 1120.19, margin 1094.08 [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.initial_torque" time="0">
      <system-out>measured 1.5708 &lt;= bound 1, margin -0.570796 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)] (expected fail: same 6.28 N m &gt; 4 N m at the elbow (the integral term starts at 0))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid.local_linearization" time="0">
      <system-out>measured -0.00621196 &lt;= bound 0, margin 0.00621196 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.gains_positive_definite" time="0">
      <system-out>measured 0.0248 &gt;= bound 0, margin 0.0248 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.hyperbolic_alpha" time="0">
      <system-out>measured 3.29867 &gt;= bound 0, margin 3.29867 [Pérez Méndez 2022, sec. 4.1: α of (3.57) a positive constant]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.kp_condition" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, eq. (3.41)/(4.2) analogue for (3.57)] (expected inconclusive: Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.kv_condition" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, eq. (3.42)/(4.3) analogue for (3.57)] (expected inconclusive: Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.lyapunov_decrease" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, eq. (3.66): Θ positive definite] (expected inconclusive: Θ of (3.66) has state-dependent entries and undefined symbols)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.task_in_region" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.5.2 (region of attraction)] (expected inconclusive: no region of attraction follows from Pérez Méndez 2022, §3.5.2)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.initial_torque" time="0">
      <system-out>measured 0.988824 &lt;= bound 1, margin 0.0111759 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="pid.pid_tanh.local_linearization" time="0">
      <system-out>measured -0.00621196 &lt;= bound 0, margin 0.00621196 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.decay" time="0">
      <system-out>measured 1.43268 &gt;= bound 0, margin 1.43268 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>measured 1.43162 &gt;= bound 0, margin 1.43162 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.discrete" time="0">
      <system-out>measured 0.00713653 &gt;= bound 0, margin 0.00713653 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.saturated" time="0">
      <system-out>measured 190.683 &gt;= bound 0, margin 190.683 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.decay" time="0">
      <system-out>measured 0.00621139 &gt;= bound 0, margin 0.00621139 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.decay_sdp" time="0">
      <system-out>measured 0.00621183 &gt;= bound 0, margin 0.00621183 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.discrete" time="0">
      <system-out>measured 3.10566e-05 &gt;= bound 0, margin 3.10566e-05 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.saturated" time="0">
      <system-out>measured 167.809 &gt;= bound 0, margin 167.809 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.decay" time="0">
      <system-out>measured 0.00621139 &gt;= bound 0, margin 0.00621139 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.decay_sdp" time="0">
      <system-out>measured 0.00621181 &gt;= bound 0, margin 0.00621181 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.discrete" time="0">
      <system-out>measured 3.10567e-05 &gt;= bound 0, margin 3.10567e-05 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.saturated" time="0">
      <system-out>measured 155.842 &gt;= bound 0, margin 155.842 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="lyapunov.pid_tanh.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.integration_error" time="0">
      <system-out>measured 1.6761e-12 &lt;= bound 1e-06, margin 9.99998e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.l2_deg" time="0">
      <system-out>measured 16.7111 &lt;= bound 110.227, margin 93.5159 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.settling_time.q1" time="0">
      <system-out>measured 2.81607 &lt;= bound 10, margin 7.18393 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.overshoot.q1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.steady_state_error.q1" time="0">
      <system-out>measured 5.29408e-07 &lt;= bound 0.015708, margin 0.0157074 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.settling_time.q2" time="0">
      <system-out>measured 1.41497 &lt;= bound 10, margin 8.58503 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.overshoot.q2" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.steady_state_error.q2" time="0">
      <system-out>measured 5.81313e-13 &lt;= bound 0.015708, margin 0.015708 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.settling_time.q3" time="0">
      <system-out>measured 1.11285 &lt;= bound 10, margin 8.88715 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.overshoot.q3" time="0">
      <system-out>measured 0.000116089 &lt;= bound 50, margin 49.9999 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.steady_state_error.q3" time="0">
      <system-out>measured 1.41442e-13 &lt;= bound 0.0314159, margin 0.0314159 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_effort.tau_q1" time="0">
      <system-out>measured 11.781 &lt;= bound 15, margin 3.21903 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_command.tau_q1" time="0">
      <system-out>measured 11.781 &lt;= bound 15, margin 3.21903 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.time_in_saturation.tau_q1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_effort.tau_q2" time="0">
      <system-out>measured 39.2699 &lt;= bound 50, margin 10.7301 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_command.tau_q2" time="0">
      <system-out>measured 39.2699 &lt;= bound 50, margin 10.7301 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.time_in_saturation.tau_q2" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_effort.tau_q3" time="0">
      <system-out>measured 4 &lt;= bound 4, margin 0 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.peak_command.tau_q3" time="0">
      <system-out>measured 6.28319 &lt;= bound 4, margin -2.28319 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)] (expected fail: the largest elbow command is the one at t = 0, 4 * pi/2 = 6.28 N m &gt; 4 N m (Tabla 4.1))</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pd.time_in_saturation.tau_q3" time="0">
      <system-out>measured 0.035 &lt;= bound 10, margin 9.965 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.integration_error" time="0">
      <system-out>measured 1.67888e-12 &lt;= bound 1e-06, margin 9.99998e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.l2_deg" time="0">
      <system-out>measured 16.6838 &lt;= bound 110.227, margin 93.5432 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.settling_time.q1" time="0">
      <system-out>measured 2.53594 &lt;= bound 10, margin 7.46406 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.overshoot.q1" time="0">
      <system-out>measured 1.07077 &lt;= bound 50, margin 48.9292 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.steady_state_error.q1" time="0">
      <system-out>measured 0.00805371 &lt;= bound 0.015708, margin 0.00765425 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.settling_time.q2" time="0">
      <system-out>measured 1.36809 &lt;= bound 10, margin 8.63191 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.overshoot.q2" time="0">
      <system-out>measured 0.3098 &lt;= bound 50, margin 49.6902 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.steady_state_error.q2" time="0">
      <system-out>measured 0.0023287 &lt;= bound 0.015708, margin 0.0133793 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.settling_time.q3" time="0">
      <system-out>measured 1.08994 &lt;= bound 10, margin 8.91006 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.overshoot.q3" time="0">
      <system-out>measured 0.200755 &lt;= bound 50, margin 49.7992 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.steady_state_error.q3" time="0">
      <system-out>measured 0.0030243 &lt;= bound 0.0314159, margin 0.0283916 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_effort.tau_q1" time="0">
      <system-out>measured 11.781 &lt;= bound 15, margin 3.21903 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_command.tau_q1" time="0">
      <system-out>measured 11.781 &lt;= bound 15, margin 3.21903 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.time_in_saturation.tau_q1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_effort.tau_q2" time="0">
      <system-out>measured 39.2699 &lt;= bound 50, margin 10.7301 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_command.tau_q2" time="0">
      <system-out>measured 39.2699 &lt;= bound 50, margin 10.7301 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.time_in_saturation.tau_q2" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_effort.tau_q3" time="0">
      <system-out>measured 4 &lt;= bound 4, margin 0 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.peak_command.tau_q3" time="0">
      <system-out>measured 6.28319 &lt;= bound 4, margin -2.28319 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)] (expected fail: 6.28 N m at t = 0, as for the PD)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid.time_in_saturation.tau_q3" time="0">
      <system-out>measured 0.035 &lt;= bound 10, margin 9.965 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.integration_error" time="0">
      <system-out>measured 2.76064e-11 &lt;= bound 1e-06, margin 9.99972e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.l2_deg" time="0">
      <system-out>measured 16.0477 &lt;= bound 110.227, margin 94.1793 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.settling_time.q1" time="0">
      <system-out>measured 2.45822 &lt;= bound 10, margin 7.54178 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.overshoot.q1" time="0">
      <system-out>measured 0.80496 &lt;= bound 50, margin 49.195 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.steady_state_error.q1" time="0">
      <system-out>measured 0.00607365 &lt;= bound 0.015708, margin 0.00963432 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.settling_time.q2" time="0">
      <system-out>measured 1.34338 &lt;= bound 10, margin 8.65662 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.overshoot.q2" time="0">
      <system-out>measured 27.0928 &lt;= bound 50, margin 22.9072 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.steady_state_error.q2" time="0">
      <system-out>measured 5.17564e-05 &lt;= bound 0.015708, margin 0.0156562 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.settling_time.q3" time="0">
      <system-out>measured 1.16754 &lt;= bound 10, margin 8.83246 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.overshoot.q3" time="0">
      <system-out>measured 42.7334 &lt;= bound 50, margin 7.26655 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.steady_state_error.q3" time="0">
      <system-out>measured 0.000810746 &lt;= bound 0.0314159, margin 0.0306052 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_effort.tau_q1" time="0">
      <system-out>measured 12.908 &lt;= bound 15, margin 2.09204 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_command.tau_q1" time="0">
      <system-out>measured 12.908 &lt;= bound 15, margin 2.09204 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.time_in_saturation.tau_q1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_effort.tau_q2" time="0">
      <system-out>measured 43.0265 &lt;= bound 50, margin 6.97347 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_command.tau_q2" time="0">
      <system-out>measured 43.0265 &lt;= bound 50, margin 6.97347 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.time_in_saturation.tau_q2" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_effort.tau_q3" time="0">
      <system-out>measured 4 &lt;= bound 4, margin 0 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.peak_command.tau_q3" time="0">
      <system-out>measured 4.50099 &lt;= bound 4, margin -0.500993 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)] (expected fail: |kp3 s(alpha q~3)| &lt; kp3 = 4 N m, but the damping term Kv s(alpha q_dot) (up to kv3 = 1.24 N m) and the integral add to it during the transient)</system-out>
    </testcase>
    <testcase classname="anthropomorphic-3dof" name="simulate.pid_tanh.time_in_saturation.tau_q3" time="0">
      <system-out>measured 0.0425 &lt;= bound 10, margin 9.9575 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="cart-pole" tests="25" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/cart-pole.yaml" />
      <property name="sha256" value="1d4cc2919f064a2bcf6f2fde0d898c3f99bf6934de30fcf69b7d08329a179b02" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="cart-pole" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="model.M_positive_definite" time="0">
      <system-out>measured 0.0309953 &gt;= bound 0, margin 0.0309953 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="model.skew_symmetry" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="linear.controllable" time="0">
      <system-out>measured 0.0633236 &gt;= bound 1e-09, margin 0.0633236 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="linear.stabilizable" time="0">
      <system-out>measured 0.0633236 &gt;= bound 1e-09, margin 0.0633236 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="closed_loop.lqr.stable" time="0">
      <system-out>measured -0.81059 &lt;= bound 0, margin 0.81059 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.decay" time="0">
      <system-out>measured 0.80978 &gt;= bound 0, margin 0.80978 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>measured 0.807551 &gt;= bound 0, margin 0.807551 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.robust" time="0">
      <system-out>measured 0.677546 &gt;= bound 0, margin 0.677546 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.saturated" time="0">
      <system-out>measured 39.0192 &gt;= bound 0, margin 39.0192 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="lyapunov.lqr.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="roa.lqr.certified" time="0">
      <system-out>measured 1.01876 &gt;= bound 1, margin 0.0187603 [V̇ = ∇V·f &lt; 0 on {0 &lt; V ≤ ρ}, V = (x − x*)ᵀP(x − x*): Ω_ρ lies in the region of attraction (Khalil, Nonlinear Systems, 3rd ed., 2002, Thm 4.1, sec. 8.2)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.integration_error" time="0">
      <system-out>measured 6.89004e-13 &lt;= bound 1e-06, margin 9.99999e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.l2_deg" time="0">
      <system-out>measured 9.53989 &lt;= bound 15, margin 5.46011 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees (threshold from spec)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.settling_time.theta" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: enters the 2 % band of the 5° step at 5.5 s, after the 5 s task)</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.overshoot.theta" time="0">
      <system-out>measured 33.1432 &lt;= bound 50, margin 16.8568 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.steady_state_error.theta" time="0">
      <system-out>measured 0.00244412 &lt;= bound 0.00873, margin 0.00628588 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8) (threshold from spec)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.peak_effort.F" time="0">
      <system-out>measured 2.78102 &lt;= bound 10, margin 7.21898 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.peak_command.F" time="0">
      <system-out>measured 2.78102 &lt;= bound 10, margin 7.21898 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.time_in_saturation.F" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="simulate.lqr.peak_tilt" time="0">
      <system-out>measured 5 &lt;= bound 10, margin 5 [max over t of the unactuated coordinates' |q̃| in degrees (the pendulum stayed up while below 90°) (threshold from spec)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="roa.lqr.simulated" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [every simulated start inside the certified Ω_ρ = {V ≤ ρ} of roa.&lt;c&gt;.certified converges to x* (the certificate's prediction)]</system-out>
    </testcase>
    <testcase classname="cart-pole" name="montecarlo.lqr.success_rate" time="0">
      <system-out>measured 0.998083 &gt;= bound 0.99, margin 0.00808295 [Wilson (1927) 95 % score interval of the fraction of sampled plants meeting every requirement; measured = its lower bound (threshold from spec)]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="cartesian-3dof" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="model.M_positive_definite" time="0">
      <system-out>measured 1 &gt;= bound 0, margin 1 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="model.skew_symmetry" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="linear.controllable" time="0">
      <system-out>measured 0.115917 &gt;= bound 1e-09, margin 0.115917 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="linear.stabilizable" time="0">
      <system-out>measured 0.115917 &gt;= bound 1e-09, margin 0.115917 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.gains_positive_definite" time="0">
      <system-out>measured 40 &gt;= bound 0, margin 40 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.kp_condition" time="0">
      <system-out>measured 150 &gt;= bound 0, margin 150 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.kv_condition" time="0">
      <system-out>measured 45 &gt;= bound 0, margin 45 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.task_in_region" time="0">
      <system-out>measured 11 &lt;= bound inf, margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.initial_torque" time="0">
      <system-out>measured 0.8886 &lt;= bound 1, margin 0.1114 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pd.local_linearization" time="0">
      <system-out>measured -3.33333 &lt;= bound 0, margin 3.33333 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.gains_positive_definite" time="0">
      <system-out>measured 20 &gt;= bound 0, margin 20 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.kp_condition" time="0">
      <system-out>measured 150 &gt;= bound 0, margin 150 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.kv_condition" time="0">
      <system-out>measured 45 &gt;= bound 12, margin 33 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.alpha_interval" time="0">
      <system-out>measured 1.25 &gt;= bound 0.333333, margin 0.916667 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.alpha_choice" time="0">
      <system-out>measured 0.660878 &gt;= bound 0, margin 0.660878 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.bound_matrix" time="0">
      <system-out>measured 0.735893 &gt;= bound 0, margin 0.735893 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.task_in_region" time="0">
      <system-out>measured 12.1818 &lt;= bound inf, margin inf [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.initial_torque" time="0">
      <system-out>measured 0.8886 &lt;= bound 1, margin 0.1114 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="pid.pid.local_linearization" time="0">
      <system-out>measured -0.102352 &lt;= bound 0, margin 0.102352 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.decay" time="0">
      <system-out>measured 3.33008 &gt;= bound 0, margin 3.33008 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>measured 3.32677 &gt;= bound 0, margin 3.32677 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.discrete" time="0">
      <system-out>measured 0.0164721 &gt;= bound 0, margin 0.0164721 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.saturated" time="0">
      <system-out>measured 263.605 &gt;= bound 0, margin 263.605 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.decay" time="0">
      <system-out>measured 0.102341 &gt;= bound 0, margin 0.102341 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.decay_sdp" time="0">
      <system-out>measured 0.101738 &gt;= bound 0, margin 0.101738 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.discrete" time="0">
      <system-out>measured 0.000511641 &gt;= bound 0, margin 0.000511641 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.saturated" time="0">
      <system-out>measured 232.661 &gt;= bound 0, margin 232.661 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="lyapunov.pid.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.integration_error" time="0">
      <system-out>measured 2.98539e-13 &lt;= bound 1e-06, margin 1e-06 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.l2_rad" time="0">
      <system-out>measured 0.0476952 &lt;= bound 0.34641, margin 0.298715 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (SI units)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.settling_time.d1" time="0">
      <system-out>measured 1.34872 &lt;= bound 10, margin 8.65128 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.overshoot.d1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.steady_state_error.d1" time="0">
      <system-out>measured 8.04912e-15 &lt;= bound 0.004, margin 0.004 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.settling_time.d2" time="0">
      <system-out>measured 1.1148 &lt;= bound 10, margin 8.8852 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.overshoot.d2" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.steady_state_error.d2" time="0">
      <system-out>measured 7.71605e-15 &lt;= bound 0.004, margin 0.004 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.settling_time.d3" time="0">
      <system-out>measured 0.807686 &lt;= bound 10, margin 9.19231 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.overshoot.d3" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.steady_state_error.d3" time="0">
      <system-out>measured 5.9952e-15 &lt;= bound 0.004, margin 0.004 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_effort.tau_d1" time="0">
      <system-out>measured 88.86 &lt;= bound 100, margin 11.14 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_command.tau_d1" time="0">
      <system-out>measured 88.86 &lt;= bound 100, margin 11.14 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.time_in_saturation.tau_d1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_effort.tau_d2" time="0">
      <system-out>measured 40 &lt;= bound 50, margin 10 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_command.tau_d2" time="0">
      <system-out>measured 40 &lt;= bound 50, margin 10 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.time_in_saturation.tau_d2" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_effort.tau_d3" time="0">
      <system-out>measured 40 &lt;= bound 50, margin 10 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.peak_command.tau_d3" time="0">
      <system-out>measured 40 &lt;= bound 50, margin 10 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pd.time_in_saturation.tau_d3" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.integration_error" time="0">
      <system-out>measured 2.99302e-13 &lt;= bound 1e-06, margin 1e-06 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.l2_rad" time="0">
      <system-out>measured 0.0480818 &lt;= bound 0.34641, margin 0.298328 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (SI units)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.settling_time.d1" time="0">
      <system-out>measured 6.29385 &lt;= bound 10, margin 3.70615 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.overshoot.d1" time="0">
      <system-out>measured 10.626 &lt;= bound 50, margin 39.374 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.steady_state_error.d1" time="0">
      <system-out>measured 0.000906955 &lt;= bound 0.004, margin 0.00309305 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.settling_time.d2" time="0">
      <system-out>measured 6.59974 &lt;= bound 10, margin 3.40026 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.overshoot.d2" time="0">
      <system-out>measured 4.04173 &lt;= bound 50, margin 45.9583 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.steady_state_error.d2" time="0">
      <system-out>measured 0.00233669 &lt;= bound 0.004, margin 0.00166331 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.settling_time.d3" time="0">
      <system-out>measured 0.677048 &lt;= bound 10, margin 9.32295 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.overshoot.d3" time="0">
      <system-out>measured 1.99796 &lt;= bound 50, margin 48.002 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.steady_state_error.d3" time="0">
      <system-out>measured 0.00173067 &lt;= bound 0.004, margin 0.00226933 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_effort.tau_d1" time="0">
      <system-out>measured 88.86 &lt;= bound 100, margin 11.14 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_command.tau_d1" time="0">
      <system-out>measured 88.86 &lt;= bound 100, margin 11.14 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.time_in_saturation.tau_d1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_effort.tau_d2" time="0">
      <system-out>measured 40 &lt;= bound 50, margin 10 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_command.tau_d2" time="0">
      <system-out>measured 40 &lt;= bound 50, margin 10 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.time_in_saturation.tau_d2" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_effort.tau_d3" time="0">
      <system-out>measured 40 &lt;= bound 50, margin 10 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.peak_command.tau_d3" time="0">
      <system-out>measured 40 &lt;= bound 50, margin 10 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="cartesian-3dof" name="simulate.pid.time_in_saturation.tau_d3" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
  </testsuite>
  <testsuite name="furuta-pendulum" tests="11" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/furuta-pendulum.yaml" />
      <property name="sha256" value="8773d7def5b633184bb09e8a10f7576afedd3918698eed0bf7f54d2b841284af" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="furuta-pendulum" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="model.M_positive_definite" time="0">
      <system-out>measured 8.01445e-05 &gt;= bound 0, margin 8.01445e-05 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="model.skew_symmetry" time="0">
      <system-out>measured 2.1684e-19 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="linear.controllable" time="0">
      <system-out>measured 0.00567446 &gt;= bound 1e-09, margin 0.00567446 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="linear.stabilizable" time="0">
      <system-out>measured 0.00567446 &gt;= bound 1e-09, margin 0.00567446 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="closed_loop.lqr.stable" time="0">
      <system-out>measured -0.999996 &lt;= bound 0, margin 0.999996 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="lyapunov.lqr.decay" time="0">
      <system-out>measured 0.999042 &gt;= bound 0, margin 0.999042 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>measured 0.9955 &gt;= bound 0, margin 0.9955 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="lyapunov.lqr.saturated" time="0">
      <system-out>measured 7.34596 &gt;= bound 0, margin 7.34596 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="furuta-pendulum" name="lyapunov.lqr.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="inertia-wheel-pendulum" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="model.M_positive_definite" time="0">
      <system-out>measured 7.56033e-06 &gt;= bound 0, margin 7.56033e-06 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="model.skew_symmetry" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="linear.controllable" time="0">
      <system-out>measured 5.92941e-05 &gt;= bound 1e-09, margin 5.92931e-05 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="linear.stabilizable" time="0">
      <system-out>measured 5.92941e-05 &gt;= bound 1e-09, margin 5.92931e-05 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="closed_loop.lqr.stable" time="0">
      <system-out>measured -0.999997 &lt;= bound 0, margin 0.999997 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="lyapunov.lqr.decay" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh] (expected inconclusive: cond(P) ~ 3e11: the numpy re-check cannot certify a P this ill-conditioned)</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>measured 0.981238 &gt;= bound 0, margin 0.981238 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="inertia-wheel-pendulum" name="lyapunov.lqr.saturated" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the invariant-ellipsoid SDP is as ill-conditioned as the decay certificate)</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="pendubot" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="pendubot" name="model.M_positive_definite" time="0">
      <system-out>measured 0.00435441 &gt;= bound 0, margin 0.00435441 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="pendubot" name="model.skew_symmetry" time="0">
      <system-out>measured 6.93889e-18 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="pendubot" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="pendubot" name="linear.controllable" time="0">
      <system-out>measured 0.00227853 &gt;= bound 1e-09, margin 0.00227853 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="pendubot" name="linear.stabilizable" time="0">
      <system-out>measured 0.00227853 &gt;= bound 1e-09, margin 0.00227853 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="pendubot" name="closed_loop.lqr.stable" time="0">
      <system-out>measured -1.76022 &lt;= bound 0, margin 1.76022 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="pendubot" name="lyapunov.lqr.decay" time="0">
      <system-out>measured 1.75846 &gt;= bound 0, margin 1.75846 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendubot" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>measured 1.73824 &gt;= bound 0, margin 1.73824 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="pendulum-1dof" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="model.M_positive_definite" time="0">
      <system-out>measured 0.06 &gt;= bound 0, margin 0.06 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="model.skew_symmetry" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="linear.controllable" time="0">
      <system-out>measured 0.113205 &gt;= bound 1e-09, margin 0.113205 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.gains_positive_definite" time="0">
      <system-out>measured 1.5 &gt;= bound 0, margin 1.5 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.kp_condition" time="0">
      <system-out>measured 9 &gt;= bound 0, margin 9 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.kv_condition" time="0">
      <system-out>measured 1.55 &gt;= bound 0, margin 1.55 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.task_in_region" time="0">
      <system-out>measured 11.1033 &lt;= bound inf, margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.initial_torque" time="0">
      <system-out>measured 0.942478 &lt;= bound 1, margin 0.0575222 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pd.local_linearization" time="0">
      <system-out>measured -8.81298 &lt;= bound 0, margin 8.81298 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.gains_positive_definite" time="0">
      <system-out>measured 1.5 &gt;= bound 0, margin 1.5 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.kp_condition" time="0">
      <system-out>measured 9 &gt;= bound 0, margin 9 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.kv_condition" time="0">
      <system-out>measured 1.55 &gt;= bound 0.0133333, margin 1.53667 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.alpha_interval" time="0">
      <system-out>measured 25.8333 &gt;= bound 0.222222, margin 25.6111 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.alpha_choice" time="0">
      <system-out>measured 2.37787 &gt;= bound 0, margin 2.37787 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.bound_matrix" time="0">
      <system-out>measured 0.0226848 &gt;= bound 0, margin 0.0226848 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.task_in_region" time="0">
      <system-out>measured 11.5367 &lt;= bound inf, margin inf [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.initial_torque" time="0">
      <system-out>measured 0.942478 &lt;= bound 1, margin 0.0575222 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid.local_linearization" time="0">
      <system-out>measured -0.231358 &lt;= bound 0, margin 0.231358 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.gains_positive_definite" time="0">
      <system-out>measured 1.5 &gt;= bound 0, margin 1.5 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.kp_condition" time="0">
      <system-out>measured 9 &gt;= bound 2.35582, margin 6.64418 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.kv_condition" time="0">
      <system-out>measured 1.55 &gt;= bound 0.0180609, margin 1.53194 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.alpha_interval" time="0">
      <system-out>measured 25.8333 &gt;= bound 0.301015, margin 25.5323 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.alpha_choice" time="0">
      <system-out>measured 2.22613 &gt;= bound 0, margin 2.22613 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.bound_matrix" time="0">
      <system-out>measured 0.0191646 &gt;= bound 0, margin 0.0191646 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.task_in_region" time="0">
      <system-out>measured 9.7601 &lt;= bound inf, margin inf [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.initial_torque" time="0">
      <system-out>measured 0.942478 &lt;= bound 1, margin 0.0575222 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="pid.pid_no_gravity.local_linearization" time="0">
      <system-out>measured -0.231358 &lt;= bound 0, margin 0.231358 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.decay" time="0">
      <system-out>measured 8.80418 &gt;= bound 0, margin 8.80418 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>measured 8.79135 &gt;= bound 0, margin 8.79135 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.discrete" time="0">
      <system-out>measured 0.0426387 &gt;= bound 0, margin 0.0426387 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.robust" time="0">
      <system-out>measured 6.70209 &gt;= bound 0, margin 6.70209 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.saturated" time="0">
      <system-out>measured 501.603 &gt;= bound 0, margin 501.603 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.decay" time="0">
      <system-out>measured 0.231322 &gt;= bound 0, margin 0.231322 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.decay_sdp" time="0">
      <system-out>measured 0.231183 &gt;= bound 0, margin 0.231183 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.discrete" time="0">
      <system-out>measured 0.00115629 &gt;= bound 0, margin 0.00115629 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.robust" time="0">
      <system-out>measured 0.226585 &gt;= bound 0, margin 0.226585 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.saturated" time="0">
      <system-out>measured 579.061 &gt;= bound 0, margin 579.061 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.decay" time="0">
      <system-out>measured 0.231322 &gt;= bound 0, margin 0.231322 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.decay_sdp" time="0">
      <system-out>measured 0.231183 &gt;= bound 0, margin 0.231183 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.discrete" time="0">
      <system-out>measured 0.00115629 &gt;= bound 0, margin 0.00115629 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.robust" time="0">
      <system-out>measured 0.226585 &gt;= bound 0, margin 0.226585 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.saturated" time="0">
      <system-out>measured 579.061 &gt;= bound 0, margin 579.061 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="lyapunov.pid_no_gravity.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.integration_error" time="0">
      <system-out>measured 5.16609e-12 &lt;= bound 1e-06, margin 9.99995e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.l2_deg" time="0">
      <system-out>measured 9.19943 &lt;= bound 90, margin 80.8006 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.settling_time.q1" time="0">
      <system-out>measured 0.526136 &lt;= bound 10, margin 9.47386 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.overshoot.q1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.steady_state_error.q1" time="0">
      <system-out>measured 1.19904e-14 &lt;= bound 0.0314159, margin 0.0314159 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.peak_effort.tau1" time="0">
      <system-out>measured 14.1372 &lt;= bound 15, margin 0.862833 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.peak_command.tau1" time="0">
      <system-out>measured 14.1372 &lt;= bound 15, margin 0.862833 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pd.time_in_saturation.tau1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.integration_error" time="0">
      <system-out>measured 5.24136e-12 &lt;= bound 1e-06, margin 9.99995e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.l2_deg" time="0">
      <system-out>measured 9.23916 &lt;= bound 90, margin 80.7608 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.settling_time.q1" time="0">
      <system-out>measured 3.30001 &lt;= bound 10, margin 6.69999 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.overshoot.q1" time="0">
      <system-out>measured 3.37343 &lt;= bound 50, margin 46.6266 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.steady_state_error.q1" time="0">
      <system-out>measured 0.00666424 &lt;= bound 0.0314159, margin 0.0247517 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.peak_effort.tau1" time="0">
      <system-out>measured 14.1372 &lt;= bound 15, margin 0.862833 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.peak_command.tau1" time="0">
      <system-out>measured 14.1372 &lt;= bound 15, margin 0.862833 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid.time_in_saturation.tau1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.integration_error" time="0">
      <system-out>measured 4.69491e-12 &lt;= bound 1e-06, margin 9.99995e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.l2_deg" time="0">
      <system-out>measured 10.952 &lt;= bound 90, margin 79.048 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.settling_time.q1" time="0">
      <system-out>measured 8.58737 &lt;= bound 10, margin 1.41263 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.overshoot.q1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.steady_state_error.q1" time="0">
      <system-out>measured 0.0227137 &lt;= bound 0.0314159, margin 0.00870224 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.peak_effort.tau1" time="0">
      <system-out>measured 14.1372 &lt;= bound 15, margin 0.862833 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.peak_command.tau1" time="0">
      <system-out>measured 14.1372 &lt;= bound 15, margin 0.862833 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="pendulum-1dof" name="simulate.pid_no_gravity.time_in_saturation.tau1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="planar-2dof-arm-printed" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.M_positive_definite" time="0">
      <system-out>measured 0.0109019 &gt;= bound 0, margin 0.0109019 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.skew_symmetry" time="0">
      <system-out>measured 0.29381 &lt;= bound 1e-09, margin -0.29381 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)] (expected fail: Pérez Méndez 2022, eq. (2.128): printed C makes Ṁ − 2C non-skew (diagonal −6 h q̇2))</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.christoffel" time="0">
      <system-out>measured 0.0874124 &lt;= bound 1e-09, margin -0.0874124 [C from Christoffel symbols of the printed M (Pérez Méndez 2022, eq. (2.17))] (expected fail: printed C differs from the Christoffel matrix of the printed M)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="model.coriolis_vector" time="0">
      <system-out>measured 0.112139 &lt;= bound 1e-09, margin -0.112139 [C(q, q̇) q̇ equals the Christoffel C q̇ (Pérez Méndez 2022, eq. (2.16))] (expected fail: printed C q̇ has +2h q̇1q̇2 where eq. (2.125) has −2h q̇1q̇2)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="linear.controllable" time="0">
      <system-out>measured 0.00518037 &gt;= bound 1e-09, margin 0.00518037 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm-printed" name="linear.stabilizable" time="0">
      <system-out>measured 0.00518037 &gt;= bound 1e-09, margin 0.00518037 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="planar-2dof-arm" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="model.M_positive_definite" time="0">
      <system-out>measured 0.0109019 &gt;= bound 0, margin 0.0109019 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="model.skew_symmetry" time="0">
      <system-out>measured 1.38778e-17 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="linear.controllable" time="0">
      <system-out>measured 0.00521159 &gt;= bound 1e-09, margin 0.00521159 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.gains_positive_definite" time="0">
      <system-out>measured 1.5 &gt;= bound 0, margin 1.5 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.kp_condition" time="0">
      <system-out>measured 8 &gt;= bound 0, margin 8 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.kv_condition" time="0">
      <system-out>measured 1.675 &gt;= bound 0, margin 1.675 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.task_in_region" time="0">
      <system-out>measured 19.1224 &lt;= bound inf, margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.initial_torque" time="0">
      <system-out>measured 0.837758 &lt;= bound 1, margin 0.162242 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.friction_model" time="0">
      <system-out>measured 8 &lt;= bound 0, margin -8 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: Table 5.1 has Coulomb friction (7.17 and 1.734 N m); Pérez Méndez 2022, §3.4 analyses viscous friction only, so convergence of the step is not proved with it)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pd.local_linearization" time="0">
      <system-out>measured -3.73067 &lt;= bound 0, margin 3.73067 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.gains_positive_definite" time="0">
      <system-out>measured 0.4 &gt;= bound 0, margin 0.4 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.kp_condition" time="0">
      <system-out>measured 8 &gt;= bound 0, margin 8 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.kv_condition" time="0">
      <system-out>measured 1.675 &gt;= bound 1.19972, margin 0.475275 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.alpha_interval" time="0">
      <system-out>measured 0.139615 &gt;= bound 0.1, margin 0.0396154 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.alpha_choice" time="0">
      <system-out>measured 0.16686 &gt;= bound 0, margin 0.16686 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.bound_matrix" time="0">
      <system-out>measured 0.0135316 &gt;= bound 0, margin 0.0135316 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.region_radius" time="0">
      <system-out>measured 817.67 &gt;= bound 0, margin 817.67 [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.task_in_region" time="0">
      <system-out>measured 19.6233 &lt;= bound 1.36875e+06, margin 1.36873e+06 [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.initial_torque" time="0">
      <system-out>measured 0.837758 &lt;= bound 1, margin 0.162242 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.friction_model" time="0">
      <system-out>measured 8 &lt;= bound 0, margin -8 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: Table 5.1 has Coulomb friction (7.17 and 1.734 N m); Pérez Méndez 2022, §3.4 analyses viscous friction only, so convergence of the step is not proved with it)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid.local_linearization" time="0">
      <system-out>measured -0.0268903 &lt;= bound 0, margin 0.0268903 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.gains_positive_definite" time="0">
      <system-out>measured 0.4 &gt;= bound 0, margin 0.4 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.hyperbolic_alpha" time="0">
      <system-out>measured 3.29867 &gt;= bound 0, margin 3.29867 [Pérez Méndez 2022, sec. 4.1: α of (3.57) a positive constant]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.kp_condition" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, eq. (3.41)/(4.2) analogue for (3.57)] (expected inconclusive: Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.kv_condition" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, eq. (3.42)/(4.3) analogue for (3.57)] (expected inconclusive: Pérez Méndez 2022, §3.5.2 proves no condition for the hyperbolic PID)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.lyapunov_decrease" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, eq. (3.66): Θ positive definite] (expected inconclusive: Θ of (3.66) has state-dependent entries and undefined symbols)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.task_in_region" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.5.2 (region of attraction)] (expected inconclusive: no region of attraction follows from Pérez Méndez 2022, §3.5.2)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.initial_torque" time="0">
      <system-out>measured 0.791059 &lt;= bound 1, margin 0.208941 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.friction_model" time="0">
      <system-out>measured 8 &lt;= bound 0, margin -8 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: Table 5.1 has Coulomb friction (7.17 and 1.734 N m); Pérez Méndez 2022, §3.4 analyses viscous friction only, so convergence of the step is not proved with it)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="pid.pid_tanh.local_linearization" time="0">
      <system-out>measured -0.0268684 &lt;= bound 0, margin 0.0268684 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.decay" time="0">
      <system-out>measured 3.72711 &gt;= bound 0, margin 3.72711 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>measured 3.7029 &gt;= bound 0, margin 3.7029 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.discrete" time="0">
      <system-out>measured 0.0184497 &gt;= bound 0, margin 0.0184497 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.saturated" time="0">
      <system-out>measured 722.465 &gt;= bound 0, margin 722.465 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.decay" time="0">
      <system-out>measured 0.0268875 &gt;= bound 0, margin 0.0268875 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.decay_sdp" time="0">
      <system-out>measured 0.0268845 &gt;= bound 0, margin 0.0268845 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.discrete" time="0">
      <system-out>measured 0.000134434 &gt;= bound 0, margin 0.000134434 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.saturated" time="0">
      <system-out>measured 425.106 &gt;= bound 0, margin 425.106 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.decay" time="0">
      <system-out>measured 0.026866 &gt;= bound 0, margin 0.026866 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.decay_sdp" time="0">
      <system-out>measured 0.0268624 &gt;= bound 0, margin 0.0268624 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.discrete" time="0">
      <system-out>measured 0.000134326 &gt;= bound 0, margin 0.000134326 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.saturated" time="0">
      <system-out>measured 359.065 &gt;= bound 0, margin 359.065 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="lyapunov.pid_tanh.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.integration_error" time="0">
      <system-out>measured 4.14474e-10 &lt;= bound 1e-06, margin 9.99586e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.l2_deg" time="0">
      <system-out>measured 22.1778 &lt;= bound 100.623, margin 78.4453 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.settling_time.q1" time="0">
      <system-out>measured 10.0025 &lt;= bound 10, margin -0.0025 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.overshoot.q1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.steady_state_error.q1" time="0">
      <system-out>measured 0.239 &lt;= bound 0.015708, margin -0.223292 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.settling_time.q2" time="0">
      <system-out>measured 10.0025 &lt;= bound 10, margin -0.0025 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.overshoot.q2" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.steady_state_error.q2" time="0">
      <system-out>measured 0.21675 &lt;= bound 0.0314159, margin -0.185334 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.peak_effort.tau_q1" time="0">
      <system-out>measured 23.5632 &lt;= bound 150, margin 126.437 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.peak_command.tau_q1" time="0">
      <system-out>measured 23.5632 &lt;= bound 150, margin 126.437 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.time_in_saturation.tau_q1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.peak_effort.tau_q2" time="0">
      <system-out>measured 12.5664 &lt;= bound 15, margin 2.43363 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.peak_command.tau_q2" time="0">
      <system-out>measured 12.5664 &lt;= bound 15, margin 2.43363 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pd.time_in_saturation.tau_q2" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.integration_error" time="0">
      <system-out>measured 4.89873e-11 &lt;= bound 1e-06, margin 9.99951e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.l2_deg" time="0">
      <system-out>measured 19.4521 &lt;= bound 100.623, margin 81.171 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.settling_time.q1" time="0">
      <system-out>measured 10.0025 &lt;= bound 10, margin -0.0025 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.overshoot.q1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.steady_state_error.q1" time="0">
      <system-out>measured 0.180662 &lt;= bound 0.015708, margin -0.164954 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.settling_time.q2" time="0">
      <system-out>measured 10.0025 &lt;= bound 10, margin -0.0025 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.overshoot.q2" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.steady_state_error.q2" time="0">
      <system-out>measured 0.123294 &lt;= bound 0.0314159, margin -0.091878 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.peak_effort.tau_q1" time="0">
      <system-out>measured 23.5647 &lt;= bound 150, margin 126.435 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.peak_command.tau_q1" time="0">
      <system-out>measured 23.5647 &lt;= bound 150, margin 126.435 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.time_in_saturation.tau_q1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.peak_effort.tau_q2" time="0">
      <system-out>measured 12.5664 &lt;= bound 15, margin 2.43363 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.peak_command.tau_q2" time="0">
      <system-out>measured 12.5664 &lt;= bound 15, margin 2.43363 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid.time_in_saturation.tau_q2" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.integration_error" time="0">
      <system-out>measured 7.63104e-07 &lt;= bound 1e-06, margin 2.36896e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.l2_deg" time="0">
      <system-out>measured 11.7814 &lt;= bound 100.623, margin 88.8416 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.settling_time.q1" time="0">
      <system-out>measured 10.0025 &lt;= bound 10, margin -0.0025 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.overshoot.q1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.steady_state_error.q1" time="0">
      <system-out>measured 0.110621 &lt;= bound 0.015708, margin -0.0949135 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.settling_time.q2" time="0">
      <system-out>measured 10.0025 &lt;= bound 10, margin -0.0025 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: Coulomb/static friction of Table 5.1 (up to 8 N m) is outside Pérez Méndez 2022, §3.4; the step does not settle within 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.overshoot.q2" time="0">
      <system-out>measured 17.9529 &lt;= bound 50, margin 32.0471 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.steady_state_error.q2" time="0">
      <system-out>measured 0.06355 &lt;= bound 0.0314159, margin -0.0321341 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: PD: |q~_ss| = f_c/kp (0.239 and 0.217 rad); PID and hyperbolic PID: the integral (Ki &lt;= ~1 by the corrected (4.3)) is still building up at t = 10 s)</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.peak_effort.tau_q1" time="0">
      <system-out>measured 25.8188 &lt;= bound 150, margin 124.181 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.peak_command.tau_q1" time="0">
      <system-out>measured 25.8188 &lt;= bound 150, margin 124.181 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.time_in_saturation.tau_q1" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.peak_effort.tau_q2" time="0">
      <system-out>measured 11.8659 &lt;= bound 15, margin 3.13411 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.peak_command.tau_q2" time="0">
      <system-out>measured 11.8659 &lt;= bound 15, margin 3.13411 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="planar-2dof-arm" name="simulate.pid_tanh.time_in_saturation.tau_q2" time="0">
      <system-out>measured 0 &lt;= bound 10, margin 10 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="panda" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="panda" name="model.M_positive_definite" time="0">
      <system-out>measured 0.00456604 &gt;= bound 0, margin 0.00456604 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="panda" name="model.skew_symmetry" time="0">
      <system-out>measured 4.5108e-15 &lt;= bound 1e-09, margin 9.99995e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="panda" name="model.gravity_gradient" time="0">
      <system-out>measured 6.7654e-16 &lt;= bound 1e-09, margin 9.99999e-10 [g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="panda" name="linear.controllable" time="0">
      <system-out>measured 0.00140182 &gt;= bound 1e-09, margin 0.00140182 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="panda" name="linear.stabilizable" time="0">
      <system-out>measured 0.00140182 &gt;= bound 1e-09, margin 0.00140182 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.gains_positive_definite" time="0">
      <system-out>measured 0.248515 &gt;= bound 0, margin 0.248515 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.kp_condition" time="0">
      <system-out>measured 2.11164 &gt;= bound 0, margin 2.11164 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.kv_condition" time="0">
      <system-out>measured 0.251515 &gt;= bound 0, margin 0.251515 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.task_in_region" time="0">
      <system-out>measured 31.3198 &lt;= bound inf, margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.initial_torque" time="0">
      <system-out>measured 0.9 &lt;= bound 1, margin 0.1 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pd.local_linearization" time="0">
      <system-out>measured -1.88853 &lt;= bound 0, margin 1.88853 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.gains_positive_definite" time="0">
      <system-out>measured 0.211164 &gt;= bound 0, margin 0.211164 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.kp_condition" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.kv_condition" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.alpha_interval" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.alpha_choice" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.bound_matrix" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.region_radius" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.task_in_region" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.initial_torque" time="0">
      <system-out>measured 0.9 &lt;= bound 1, margin 0.1 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="panda" name="pid.pid.local_linearization" time="0">
      <system-out>measured -0.101173 &lt;= bound 0, margin 0.101173 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.decay" time="0">
      <system-out>measured 1.88674 &gt;= bound 0, margin 1.88674 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>measured 1.8728 &gt;= bound 0, margin 1.8728 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.discrete" time="0">
      <system-out>measured 0.00374985 &gt;= bound 0, margin 0.00374985 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.saturated" time="0">
      <system-out>measured 83.7822 &gt;= bound 0, margin 83.7822 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pid.decay" time="0">
      <system-out>measured 0.101167 &gt;= bound 0, margin 0.101167 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pid.discrete" time="0">
      <system-out>measured 0.0002023 &gt;= bound 0, margin 0.0002023 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="panda" name="lyapunov.pid.saturated" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the 21-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for (its cost grows like n^6; at 18-21 states it took 50-100 s per solve here and its candidate failed the numpy re-check); nothing is claimed, the exact and discrete certificates decide stability)</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.integration_error" time="0">
      <system-out>measured 1.95706e-11 &lt;= bound 1e-06, margin 9.9998e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.l2_deg" time="0">
      <system-out>measured 5.27035 &lt;= bound 40.9826, margin 35.7122 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint1" time="0">
      <system-out>measured 0.311402 &lt;= bound 5, margin 4.6886 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint1" time="0">
      <system-out>measured 0.967469 &lt;= bound 50, margin 49.0325 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint1" time="0">
      <system-out>measured 7.38997e-08 &lt;= bound 0.006, margin 0.00599993 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint2" time="0">
      <system-out>measured 1.17019 &lt;= bound 5, margin 3.82981 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint2" time="0">
      <system-out>measured 7.65619 &lt;= bound 50, margin 42.3438 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint2" time="0">
      <system-out>measured 1.68226e-06 &lt;= bound 0.0057, margin 0.00569832 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint3" time="0">
      <system-out>measured 0.545166 &lt;= bound 5, margin 4.45483 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint3" time="0">
      <system-out>measured 5.96047 &lt;= bound 50, margin 44.0395 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint3" time="0">
      <system-out>measured 5.26448e-08 &lt;= bound 0.004, margin 0.00399995 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint4" time="0">
      <system-out>measured 0.504873 &lt;= bound 5, margin 4.49513 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint4" time="0">
      <system-out>measured 0.527207 &lt;= bound 50, margin 49.4728 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint4" time="0">
      <system-out>measured 4.40067e-07 &lt;= bound 0.00712, margin 0.00711956 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint5" time="0">
      <system-out>measured 0.33198 &lt;= bound 5, margin 4.66802 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint5" time="0">
      <system-out>measured 0.1134 &lt;= bound 50, margin 49.8866 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint5" time="0">
      <system-out>measured 5.2567e-08 &lt;= bound 0.004, margin 0.00399995 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint6" time="0">
      <system-out>measured 0.237911 &lt;= bound 5, margin 4.76209 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint6" time="0">
      <system-out>measured 0.386717 &lt;= bound 50, margin 49.6133 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint6" time="0">
      <system-out>measured 2.01693e-07 &lt;= bound 0.00458, margin 0.0045798 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.settling_time.panda_joint7" time="0">
      <system-out>measured 0.534009 &lt;= bound 5, margin 4.46599 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.overshoot.panda_joint7" time="0">
      <system-out>measured 7.77252 &lt;= bound 50, margin 42.2275 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.steady_state_error.panda_joint7" time="0">
      <system-out>measured 8.65004e-08 &lt;= bound 0.0057, margin 0.00569991 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint1" time="0">
      <system-out>measured 78.3 &lt;= bound 87, margin 8.7 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint1" time="0">
      <system-out>measured 78.3 &lt;= bound 87, margin 8.7 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint1" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint2" time="0">
      <system-out>measured 17.7201 &lt;= bound 87, margin 69.2799 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint2" time="0">
      <system-out>measured 17.7201 &lt;= bound 87, margin 69.2799 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint2" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint3" time="0">
      <system-out>measured 50.6156 &lt;= bound 87, margin 36.3844 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint3" time="0">
      <system-out>measured 50.6156 &lt;= bound 87, margin 36.3844 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint3" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint4" time="0">
      <system-out>measured 77.4083 &lt;= bound 87, margin 9.59171 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint4" time="0">
      <system-out>measured 77.4083 &lt;= bound 87, margin 9.59171 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint4" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint5" time="0">
      <system-out>measured 8.94185 &lt;= bound 12, margin 3.05815 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint5" time="0">
      <system-out>measured 8.94185 &lt;= bound 12, margin 3.05815 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint5" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint6" time="0">
      <system-out>measured 11.2034 &lt;= bound 12, margin 0.796587 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint6" time="0">
      <system-out>measured 11.2034 &lt;= bound 12, margin 0.796587 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint6" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_effort.tau_panda_joint7" time="0">
      <system-out>measured 0.672999 &lt;= bound 12, margin 11.327 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.peak_command.tau_panda_joint7" time="0">
      <system-out>measured 0.672999 &lt;= bound 12, margin 11.327 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pd.time_in_saturation.tau_panda_joint7" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.integration_error" time="0">
      <system-out>measured 1.96951e-11 &lt;= bound 1e-06, margin 9.9998e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.l2_deg" time="0">
      <system-out>measured 5.27609 &lt;= bound 40.9826, margin 35.7065 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint1" time="0">
      <system-out>measured 0.473274 &lt;= bound 5, margin 4.52673 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint1" time="0">
      <system-out>measured 2.13517 &lt;= bound 50, margin 47.8648 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint1" time="0">
      <system-out>measured 0.00219899 &lt;= bound 0.006, margin 0.00380101 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint2" time="0">
      <system-out>measured 0.773335 &lt;= bound 5, margin 4.22666 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint2" time="0">
      <system-out>measured 8.92652 &lt;= bound 50, margin 41.0735 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint2" time="0">
      <system-out>measured 0.00178299 &lt;= bound 0.0057, margin 0.00391701 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint3" time="0">
      <system-out>measured 0.602789 &lt;= bound 5, margin 4.39721 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint3" time="0">
      <system-out>measured 7.27835 &lt;= bound 50, margin 42.7216 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint3" time="0">
      <system-out>measured 0.00151162 &lt;= bound 0.004, margin 0.00248838 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint4" time="0">
      <system-out>measured 0.338969 &lt;= bound 5, margin 4.66103 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint4" time="0">
      <system-out>measured 1.66594 &lt;= bound 50, margin 48.3341 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint4" time="0">
      <system-out>measured 0.00262893 &lt;= bound 0.00712, margin 0.00449107 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint5" time="0">
      <system-out>measured 0.312197 &lt;= bound 5, margin 4.6878 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint5" time="0">
      <system-out>measured 1.32554 &lt;= bound 50, margin 48.6745 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint5" time="0">
      <system-out>measured 0.00161726 &lt;= bound 0.004, margin 0.00238274 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint6" time="0">
      <system-out>measured 0.228346 &lt;= bound 5, margin 4.77165 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint6" time="0">
      <system-out>measured 1.47933 &lt;= bound 50, margin 48.5207 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint6" time="0">
      <system-out>measured 0.00162929 &lt;= bound 0.00458, margin 0.00295071 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.settling_time.panda_joint7" time="0">
      <system-out>measured 0.590948 &lt;= bound 5, margin 4.40905 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.overshoot.panda_joint7" time="0">
      <system-out>measured 9.03402 &lt;= bound 50, margin 40.966 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.steady_state_error.panda_joint7" time="0">
      <system-out>measured 0.00201975 &lt;= bound 0.0057, margin 0.00368025 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint1" time="0">
      <system-out>measured 78.3 &lt;= bound 87, margin 8.7 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint1" time="0">
      <system-out>measured 78.3 &lt;= bound 87, margin 8.7 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint1" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint2" time="0">
      <system-out>measured 17.7201 &lt;= bound 87, margin 69.2799 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint2" time="0">
      <system-out>measured 17.7201 &lt;= bound 87, margin 69.2799 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint2" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint3" time="0">
      <system-out>measured 50.6407 &lt;= bound 87, margin 36.3593 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint3" time="0">
      <system-out>measured 50.6407 &lt;= bound 87, margin 36.3593 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint3" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint4" time="0">
      <system-out>measured 77.4083 &lt;= bound 87, margin 9.59171 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint4" time="0">
      <system-out>measured 77.4083 &lt;= bound 87, margin 9.59171 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint4" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint5" time="0">
      <system-out>measured 8.94427 &lt;= bound 12, margin 3.05573 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint5" time="0">
      <system-out>measured 8.94427 &lt;= bound 12, margin 3.05573 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint5" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint6" time="0">
      <system-out>measured 11.2085 &lt;= bound 12, margin 0.791452 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint6" time="0">
      <system-out>measured 11.2085 &lt;= bound 12, margin 0.791452 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint6" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_effort.tau_panda_joint7" time="0">
      <system-out>measured 0.673516 &lt;= bound 12, margin 11.3265 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.peak_command.tau_panda_joint7" time="0">
      <system-out>measured 0.673516 &lt;= bound 12, margin 11.3265 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="panda" name="simulate.pid.time_in_saturation.tau_panda_joint7" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="puma560" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="puma560" name="model.M_positive_definite" time="0">
      <system-out>measured 0.171344 &gt;= bound 0, margin 0.171344 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="puma560" name="model.skew_symmetry" time="0">
      <system-out>measured 2.84642e-15 &lt;= bound 1e-09, margin 9.99997e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="puma560" name="model.gravity_gradient" time="0">
      <system-out>measured 2.29076e-15 &lt;= bound 1e-09, margin 9.99998e-10 [g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="puma560" name="linear.controllable" time="0">
      <system-out>measured 0.00897786 &gt;= bound 1e-09, margin 0.00897786 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="puma560" name="linear.stabilizable" time="0">
      <system-out>measured 0.00897786 &gt;= bound 1e-09, margin 0.00897786 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.gains_positive_definite" time="0">
      <system-out>measured 6.97596 &gt;= bound 0, margin 6.97596 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.kp_condition" time="0">
      <system-out>measured 63.3747 &gt;= bound 0, margin 63.3747 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.kv_condition" time="0">
      <system-out>measured 7.40324 &gt;= bound 0, margin 7.40324 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.task_in_region" time="0">
      <system-out>measured 39.7707 &lt;= bound inf, margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.initial_torque" time="0">
      <system-out>measured 0.9 &lt;= bound 1, margin 0.1 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.friction_model" time="0">
      <system-out>measured 25.9836 &lt;= bound 0, margin -25.9836 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) is outside Pérez Méndez 2022, §3.4, which analyses viscous friction only)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pd.local_linearization" time="0">
      <system-out>measured -5.15613 &lt;= bound 0, margin 5.15613 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.gains_positive_definite" time="0">
      <system-out>measured 0.150824 &gt;= bound 0, margin 0.150824 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.kp_condition" time="0">
      <system-out>measured 63.3747 &gt;= bound 0, margin 63.3747 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.kv_condition" time="0">
      <system-out>measured 7.75706 &gt;= bound 16.9529, margin -9.19588 [λmin{Kv + B} &gt; λmax{Ki}/(λmin{Kp} − k_g) · λ²max{M}/λmin{M}, Pérez Méndez 2022, eq. (4.3) (= (3.42)) with the inequality reversed, equivalent to (3.30)] (expected inconclusive: fails with the certified k_C1 &lt;= 112, passes with the searched 1.49)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.alpha_interval" time="0">
      <system-out>measured 0.00108895 &gt;= bound 0.00237989, margin -0.00129094 [λmin{M}λmin{Kv + B}/λ²max{M} &gt; α &gt; λmax{Ki}/(λmin{Kp} − k_g), Pérez Méndez 2022, eq. (3.21): the interval is nonempty] (expected inconclusive: the interval (3.21) is empty with the certified constants, not with the searched ones)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.alpha_choice" time="0">
      <system-out>measured -0.390919 &gt;= bound 0, margin -0.390919 [α of (3.20) inside the interval (3.21) (measured: min(ln(α/α_low), ln(α_high/α)))] (expected fail: no α lies in the interval (3.21) computed with the certified (conservative) constants: it is empty)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.bound_matrix" time="0">
      <system-out>measured -3.35845 &gt;= bound 0, margin -3.35845 [[[λmin{Ki}/α², 0, 0], [0, λmin{Kv + B}, −λmax{M}], [0, −λmax{M}, λmin{M}/α]] positive definite, Pérez Méndez 2022, eq. (3.27)] (expected inconclusive: fails with the certified constants, passes with the searched ones)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.region_radius" time="0">
      <system-out>measured 28.8487 &gt;= bound 0, margin 28.8487 [η = (λmin{Kv + B}(λmin{Kp} − k_g)/λmax{Ki} − λmax{M})/k_C1 &gt; 0, Pérez Méndez 2022, eqs. (3.31)-(3.32) (strict): V̇ &lt;= 0 for ‖q̃‖ &lt; η_α, η_α → η as α → λmax{Ki}/(λmin{Kp} − k_g)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.task_in_region" time="0">
      <system-out>measured 10.9014 &lt;= bound 3869.72, margin 3858.82 [V(x0) &lt; ½ η_α² [α(λmin{Kv + B} − αλmax{M}) + λmin{Kp − Ki/α} − k_g] &lt;= min_{‖q̃‖=η_α} V, λmax{Ki}/(λmin{Kp} − k_g) &lt; α &lt; λmin{Kv + B}/λmax{M}: the sublevel set lies in the region (LaSalle, Pérez Méndez 2022, §3.4.3)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.initial_torque" time="0">
      <system-out>measured 0.897191 &lt;= bound 1, margin 0.102809 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.friction_model" time="0">
      <system-out>measured 25.9836 &lt;= bound 0, margin -25.9836 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)] (expected inconclusive: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) is outside Pérez Méndez 2022, §3.4, which analyses viscous friction only)</system-out>
    </testcase>
    <testcase classname="puma560" name="pid.pid.local_linearization" time="0">
      <system-out>measured -0.00238058 &lt;= bound 0, margin 0.00238058 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.decay" time="0">
      <system-out>measured 5.15106 &gt;= bound 0, margin 5.15106 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>measured 5.15481 &gt;= bound 0, margin 5.15481 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.discrete" time="0">
      <system-out>measured 0.0102544 &gt;= bound 0, margin 0.0102544 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.saturated" time="0">
      <system-out>measured 132.812 &gt;= bound 0, margin 132.812 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pid.decay" time="0">
      <system-out>measured 0.00238054 &gt;= bound 0, margin 0.00238054 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pid.discrete" time="0">
      <system-out>measured 4.7606e-06 &gt;= bound 0, margin 4.7606e-06 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="puma560" name="lyapunov.pid.saturated" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the 18-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for (its cost grows like n^6); nothing is claimed, the exact and discrete certificates decide stability)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.integration_error" time="0">
      <system-out>measured 2.15881e-08 &lt;= bound 1e-06, margin 9.78412e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.l2_deg" time="0">
      <system-out>measured 6.10436 &lt;= bound 33.5961, margin 27.4917 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q1" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q1" time="0">
      <system-out>measured 0.0641512 &lt;= bound 0.006, margin -0.0581512 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q2" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q2" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q2" time="0">
      <system-out>measured 0.00930026 &lt;= bound 0.0037, margin -0.00560026 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q3" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q3" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q3" time="0">
      <system-out>measured 0.021449 &lt;= bound 0.004832, margin -0.016617 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q4" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q4" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q4" time="0">
      <system-out>measured 0.00982269 &lt;= bound 0.004, margin -0.00582269 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q5" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q5" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q5" time="0">
      <system-out>measured 0.0134825 &lt;= bound 0.0057, margin -0.00778248 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.settling_time.q6" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.overshoot.q6" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.steady_state_error.q6" time="0">
      <system-out>measured 0.00578449 &lt;= bound 0.004, margin -0.00178449 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q1" time="0">
      <system-out>measured 87.84 &lt;= bound 97.6, margin 9.76 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q1" time="0">
      <system-out>measured 87.84 &lt;= bound 97.6, margin 9.76 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q1" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q2" time="0">
      <system-out>measured 90.1791 &lt;= bound 186.4, margin 96.2209 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q2" time="0">
      <system-out>measured 90.1791 &lt;= bound 186.4, margin 96.2209 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q2" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q3" time="0">
      <system-out>measured 65.6535 &lt;= bound 89.4, margin 23.7465 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q3" time="0">
      <system-out>measured 65.6535 &lt;= bound 89.4, margin 23.7465 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q3" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q4" time="0">
      <system-out>measured 21.752 &lt;= bound 24.2, margin 2.448 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q4" time="0">
      <system-out>measured 21.752 &lt;= bound 24.2, margin 2.448 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q4" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q5" time="0">
      <system-out>measured 18.0335 &lt;= bound 20.1, margin 2.06646 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q5" time="0">
      <system-out>measured 18.0335 &lt;= bound 20.1, margin 2.06646 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q5" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_effort.tau_q6" time="0">
      <system-out>measured 19.17 &lt;= bound 21.3, margin 2.13 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.peak_command.tau_q6" time="0">
      <system-out>measured 19.17 &lt;= bound 21.3, margin 2.13 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pd.time_in_saturation.tau_q6" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.integration_error" time="0">
      <system-out>measured 1.74324e-07 &lt;= bound 1e-06, margin 8.25676e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.l2_deg" time="0">
      <system-out>measured 20.7233 &lt;= bound 33.5961, margin 12.8728 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q1" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q1" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q1" time="0">
      <system-out>measured 0.3 &lt;= bound 0.006, margin -0.294 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q2" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q2" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q2" time="0">
      <system-out>measured 0.161628 &lt;= bound 0.0037, margin -0.157928 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q3" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q3" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q3" time="0">
      <system-out>measured 0.0961839 &lt;= bound 0.004832, margin -0.0913519 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q4" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q4" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q4" time="0">
      <system-out>measured 0.0166084 &lt;= bound 0.004, margin -0.0126084 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q5" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q5" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q5" time="0">
      <system-out>measured 0.0132465 &lt;= bound 0.0057, margin -0.00754654 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.settling_time.q6" time="0">
      <system-out>measured 5.001 &lt;= bound 5, margin -0.001 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)] (expected fail: the reflected motor Coulomb friction |G| Tc (up to 26 N m on joint 1) stalls every joint of the PD outside the 2 % band (|q̃| ≈ |G| Tc / Kp); the PID's Ki (0.15, from the conditions tuner, which maximizes the margins of Pérez Méndez 2022, §3.4 and knows nothing of Coulomb friction) is too small to remove that error within 5 s)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.overshoot.q6" time="0">
      <system-out>measured 0 &lt;= bound 50, margin 50 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.steady_state_error.q6" time="0">
      <system-out>measured 0.00859248 &lt;= bound 0.004, margin -0.00459248 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)] (expected fail: as above: stick-slip friction holds the joints outside the 2 % band at the end of the run)</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q1" time="0">
      <system-out>measured 19.2387 &lt;= bound 97.6, margin 78.3613 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q1" time="0">
      <system-out>measured 19.2387 &lt;= bound 97.6, margin 78.3613 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q1" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q2" time="0">
      <system-out>measured 20.8894 &lt;= bound 186.4, margin 165.511 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q2" time="0">
      <system-out>measured 20.8894 &lt;= bound 186.4, margin 165.511 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q2" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q3" time="0">
      <system-out>measured 9.27868 &lt;= bound 89.4, margin 80.1213 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q3" time="0">
      <system-out>measured 9.27868 &lt;= bound 89.4, margin 80.1213 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q3" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q4" time="0">
      <system-out>measured 12.675 &lt;= bound 24.2, margin 11.525 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q4" time="0">
      <system-out>measured 12.675 &lt;= bound 24.2, margin 11.525 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q4" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q5" time="0">
      <system-out>measured 18.0335 &lt;= bound 20.1, margin 2.06646 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q5" time="0">
      <system-out>measured 18.0335 &lt;= bound 20.1, margin 2.06646 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q5" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_effort.tau_q6" time="0">
      <system-out>measured 12.675 &lt;= bound 21.3, margin 8.62502 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.peak_command.tau_q6" time="0">
      <system-out>measured 12.675 &lt;= bound 21.3, margin 8.62502 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="puma560" name="simulate.pid.time_in_saturation.tau_q6" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="ur5" name="model.M_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="ur5" name="model.M_positive_definite" time="0">
      <system-out>measured 0.0158289 &gt;= bound 0, margin 0.0158289 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="ur5" name="model.skew_symmetry" time="0">
      <system-out>measured 1.55431e-15 &lt;= bound 1e-09, margin 9.99998e-10 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="ur5" name="model.gravity_gradient" time="0">
      <system-out>measured 7.23928e-16 &lt;= bound 1e-09, margin 9.99999e-10 [g = ∂U/∂q for some U ⇔ ∂g/∂q symmetric (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="ur5" name="linear.controllable" time="0">
      <system-out>measured 0.00360378 &gt;= bound 1e-09, margin 0.00360378 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="ur5" name="linear.stabilizable" time="0">
      <system-out>measured 0.00360378 &gt;= bound 1e-09, margin 0.00360378 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.gains_positive_definite" time="0">
      <system-out>measured 0.714754 &gt;= bound 0, margin 0.714754 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.kp_condition" time="0">
      <system-out>measured 6.70097 &gt;= bound 0, margin 6.70097 [λmin{Kp} &gt; k_g, Pérez Méndez 2022, eq. (4.2) (and (3.41)) with the inequality reversed; k_g = 0 with gravity compensation]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.kv_condition" time="0">
      <system-out>measured 0.714754 &gt;= bound 0, margin 0.714754 [λmin{Kv + B} &gt; 0 (Kelly et al. 2005, ch. 7 (PD + g) / ch. 6 (PD))]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.region_radius" time="0">
      <system-out>measured inf &gt;= bound 0, margin inf [V = ½ q̇ᵀMq̇ + ½ q̃ᵀKp q̃ (+ U terms), V̇ = −q̇ᵀ(Kv + B)q̇ &lt;= 0 everywhere (Kelly et al. 2005, ch. 6-7): global]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.task_in_region" time="0">
      <system-out>measured 44.8906 &lt;= bound inf, margin inf [PD + gravity compensation is globally asymptotically stable (Takegaki &amp; Arimoto 1981; Kelly et al. 2005, Thm. 7.1)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.initial_torque" time="0">
      <system-out>measured 0.9 &lt;= bound 1, margin 0.1 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pd.local_linearization" time="0">
      <system-out>measured -5.74821 &lt;= bound 0, margin 5.74821 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.gains_symmetric" time="0">
      <system-out>measured 0 &lt;= bound 1e-12, margin 1e-12 [Pérez Méndez 2022 eq. (3.15): Kp, Kv, Ki symmetric]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.gains_positive_definite" time="0">
      <system-out>measured 0.266717 &gt;= bound 0, margin 0.266717 [Pérez Méndez 2022, eq. (3.15) and (4.1): Kp, Kv, Ki positive definite ((3.40) prints λmin{Ki} &lt; 0)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.kp_condition" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.kv_condition" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.alpha_interval" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.alpha_choice" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.bound_matrix" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.region_radius" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.task_in_region" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [Pérez Méndez 2022, §3.4] (expected inconclusive: needs certified λmin/λmax of M, k_C1, k_g; only searched values exist for a Pinocchio plant)</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.initial_torque" time="0">
      <system-out>measured 0.895009 &lt;= bound 1, margin 0.104991 [|τ_i(0)| &lt;= τ_max,i: the commanded torque at the start of the step (Pérez Méndez 2022, Tabla 4.1 limits)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.friction_model" time="0">
      <system-out>measured 0 &lt;= bound 0, margin 0 [Pérez Méndez 2022, §3.4 analyses (2.16) with B q̇ only (f_f of (2.127) left out)]</system-out>
    </testcase>
    <testcase classname="ur5" name="pid.pid.local_linearization" time="0">
      <system-out>measured -0.00213204 &lt;= bound 0, margin 0.00213204 [max Re λ(A) &lt; 0 of the closed loop linearized at q_d: locally exponentially stable (Khalil 2002, Thm. 4.7); not from Pérez Méndez 2022]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.decay" time="0">
      <system-out>measured 5.74251 &gt;= bound 0, margin 5.74251 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.decay_sdp" time="0">
      <system-out>measured 5.72691 &gt;= bound 0, margin 5.72691 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.discrete" time="0">
      <system-out>measured 0.0114275 &gt;= bound 0, margin 0.0114275 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.saturated" time="0">
      <system-out>measured 70.6996 &gt;= bound 0, margin 70.6996 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pd.saturated_simulation" time="0">
      <system-out>measured 0 &lt;= bound 0.5, margin 0.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pid.decay" time="0">
      <system-out>measured 0.0021318 &gt;= bound 0, margin 0.0021318 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pid.discrete" time="0">
      <system-out>measured 4.26359e-06 &gt;= bound 0, margin 4.26359e-06 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="ur5" name="lyapunov.pid.saturated" time="0">
      <system-out>measured nan &lt;= bound nan, margin nan [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh] (expected inconclusive: the 18-state PID loop is larger than the 14 states the saturated-ellipsoid SDP is run for (its cost grows like n^6; at 18-21 states it took 50-100 s per solve here and its candidate failed the numpy re-check); nothing is claimed, the exact and discrete certificates decide stability)</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.integration_error" time="0">
      <system-out>measured 5.90898e-12 &lt;= bound 1e-06, margin 9.99994e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.l2_deg" time="0">
      <system-out>measured 3.59617 &lt;= bound 30.8547, margin 27.2586 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.shoulder_pan_joint" time="0">
      <system-out>measured 0.265904 &lt;= bound 5, margin 4.7341 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.shoulder_pan_joint" time="0">
      <system-out>measured 0.941579 &lt;= bound 50, margin 49.0584 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.shoulder_pan_joint" time="0">
      <system-out>measured 6.99441e-15 &lt;= bound 0.006, margin 0.006 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.shoulder_lift_joint" time="0">
      <system-out>measured 0.548863 &lt;= bound 5, margin 4.45114 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.shoulder_lift_joint" time="0">
      <system-out>measured 13.8741 &lt;= bound 50, margin 36.1259 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.shoulder_lift_joint" time="0">
      <system-out>measured 3.61933e-14 &lt;= bound 0.004, margin 0.004 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.elbow_joint" time="0">
      <system-out>measured 0.290779 &lt;= bound 5, margin 4.70922 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.elbow_joint" time="0">
      <system-out>measured 1.45977 &lt;= bound 50, margin 48.5402 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.elbow_joint" time="0">
      <system-out>measured 8.43769e-15 &lt;= bound 0.004, margin 0.004 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.wrist_1_joint" time="0">
      <system-out>measured 0.517705 &lt;= bound 5, margin 4.4823 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.wrist_1_joint" time="0">
      <system-out>measured 0.450295 &lt;= bound 50, margin 49.5497 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.wrist_1_joint" time="0">
      <system-out>measured 1.19071e-14 &lt;= bound 0.004, margin 0.004 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.wrist_2_joint" time="0">
      <system-out>measured 0.460058 &lt;= bound 5, margin 4.53994 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.wrist_2_joint" time="0">
      <system-out>measured 0.00667721 &lt;= bound 50, margin 49.9933 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.wrist_2_joint" time="0">
      <system-out>measured 2.08167e-15 &lt;= bound 0.004, margin 0.004 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.settling_time.wrist_3_joint" time="0">
      <system-out>measured 0.513273 &lt;= bound 5, margin 4.48673 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.overshoot.wrist_3_joint" time="0">
      <system-out>measured 6.38813 &lt;= bound 50, margin 43.6119 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.steady_state_error.wrist_3_joint" time="0">
      <system-out>measured 2.09832e-14 &lt;= bound 0.004, margin 0.004 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_shoulder_pan_joint" time="0">
      <system-out>measured 135 &lt;= bound 150, margin 15 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_shoulder_pan_joint" time="0">
      <system-out>measured 135 &lt;= bound 150, margin 15 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_shoulder_pan_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_shoulder_lift_joint" time="0">
      <system-out>measured 62.0256 &lt;= bound 150, margin 87.9744 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_shoulder_lift_joint" time="0">
      <system-out>measured 62.0256 &lt;= bound 150, margin 87.9744 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_shoulder_lift_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_elbow_joint" time="0">
      <system-out>measured 103.742 &lt;= bound 150, margin 46.2581 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_elbow_joint" time="0">
      <system-out>measured 103.742 &lt;= bound 150, margin 46.2581 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_elbow_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_wrist_1_joint" time="0">
      <system-out>measured 25.0603 &lt;= bound 28, margin 2.93974 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_wrist_1_joint" time="0">
      <system-out>measured 25.0603 &lt;= bound 28, margin 2.93974 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_wrist_1_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_wrist_2_joint" time="0">
      <system-out>measured 25.2 &lt;= bound 28, margin 2.8 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_wrist_2_joint" time="0">
      <system-out>measured 25.2 &lt;= bound 28, margin 2.8 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_wrist_2_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_effort.tau_wrist_3_joint" time="0">
      <system-out>measured 1.34019 &lt;= bound 28, margin 26.6598 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.peak_command.tau_wrist_3_joint" time="0">
      <system-out>measured 1.34019 &lt;= bound 28, margin 26.6598 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pd.time_in_saturation.tau_wrist_3_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.completed" time="0">
      <system-out>measured 1 &gt;= bound 1, margin 0 [the closed loop ran to the end of the task without diverging or reaching a singular configuration]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.integration_error" time="0">
      <system-out>measured 5.62439e-12 &lt;= bound 1e-06, margin 9.99994e-07 [max |q(k substeps) − q(2k substeps)| over all samples (RK4 step halving)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.l2_deg" time="0">
      <system-out>measured 4.3409 &lt;= bound 30.8547, margin 26.5138 [L2[q̃] = √((1/T) ∫₀ᵀ ‖q̃‖² dσ), Pérez Méndez 2022, eq. (4.2) (sec. 4.5), in degrees]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.shoulder_pan_joint" time="0">
      <system-out>measured 1.43691 &lt;= bound 5, margin 3.56309 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.shoulder_pan_joint" time="0">
      <system-out>measured 19.902 &lt;= bound 50, margin 30.098 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.shoulder_pan_joint" time="0">
      <system-out>measured 6.29009e-05 &lt;= bound 0.006, margin 0.0059371 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.shoulder_lift_joint" time="0">
      <system-out>measured 1.8622 &lt;= bound 5, margin 3.1378 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.shoulder_lift_joint" time="0">
      <system-out>measured 39.6044 &lt;= bound 50, margin 10.3956 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.shoulder_lift_joint" time="0">
      <system-out>measured 5.10655e-05 &lt;= bound 0.004, margin 0.00394893 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.elbow_joint" time="0">
      <system-out>measured 1.30457 &lt;= bound 5, margin 3.69543 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.elbow_joint" time="0">
      <system-out>measured 17.1011 &lt;= bound 50, margin 32.8989 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.elbow_joint" time="0">
      <system-out>measured 5.46427e-05 &lt;= bound 0.004, margin 0.00394536 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.wrist_1_joint" time="0">
      <system-out>measured 0.730237 &lt;= bound 5, margin 4.26976 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.wrist_1_joint" time="0">
      <system-out>measured 1.40128 &lt;= bound 50, margin 48.5987 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.wrist_1_joint" time="0">
      <system-out>measured 4.33163e-05 &lt;= bound 0.004, margin 0.00395668 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.wrist_2_joint" time="0">
      <system-out>measured 0.621686 &lt;= bound 5, margin 4.37831 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.wrist_2_joint" time="0">
      <system-out>measured 1.13327 &lt;= bound 50, margin 48.8667 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.wrist_2_joint" time="0">
      <system-out>measured 4.53384e-05 &lt;= bound 0.004, margin 0.00395466 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.settling_time.wrist_3_joint" time="0">
      <system-out>measured 0.403416 &lt;= bound 5, margin 4.59658 [2 % settling time of the simulated step (Pérez Méndez 2022, sec. 4.2, Tabla 4.2)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.overshoot.wrist_3_joint" time="0">
      <system-out>measured 0.0639038 &lt;= bound 50, margin 49.9361 [percent of the step by which q passes q_d (Pérez Méndez 2022, Tabla 4.6)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.steady_state_error.wrist_3_joint" time="0">
      <system-out>measured 4.51121e-05 &lt;= bound 0.004, margin 0.00395489 [|q̃(T)| within the 2 % settling band (Pérez Méndez 2022, Tablas 4.3, 4.5, 4.8)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_shoulder_pan_joint" time="0">
      <system-out>measured 37.5384 &lt;= bound 150, margin 112.462 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_shoulder_pan_joint" time="0">
      <system-out>measured 37.5384 &lt;= bound 150, margin 112.462 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_shoulder_pan_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_shoulder_lift_joint" time="0">
      <system-out>measured 53.1445 &lt;= bound 150, margin 96.8555 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_shoulder_lift_joint" time="0">
      <system-out>measured 53.1445 &lt;= bound 150, margin 96.8555 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_shoulder_lift_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_elbow_joint" time="0">
      <system-out>measured 20.6964 &lt;= bound 150, margin 129.304 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_elbow_joint" time="0">
      <system-out>measured 20.6964 &lt;= bound 150, margin 129.304 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_elbow_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_wrist_1_joint" time="0">
      <system-out>measured 25.0603 &lt;= bound 28, margin 2.93974 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_wrist_1_joint" time="0">
      <system-out>measured 25.0603 &lt;= bound 28, margin 2.93974 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_wrist_1_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_wrist_2_joint" time="0">
      <system-out>measured 25.0256 &lt;= bound 28, margin 2.9744 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_wrist_2_joint" time="0">
      <system-out>measured 25.0256 &lt;= bound 28, margin 2.9744 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_wrist_2_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_effort.tau_wrist_3_joint" time="0">
      <system-out>measured 25.0256 &lt;= bound 28, margin 2.9744 [max |u| applied (after saturation)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.peak_command.tau_wrist_3_joint" time="0">
      <system-out>measured 25.0256 &lt;= bound 28, margin 2.9744 [max |u_cmd| the law asks before saturation (the actuator limit is never reached when it passes)]</system-out>
    </testcase>
    <testcase classname="ur5" name="simulate.pid.time_in_saturation.tau_wrist_3_joint" time="0">
      <system-out>measured 0 &lt;= bound 5, margin 5 [Σ h over the samples with |u_cmd| &gt; u_max (informative unless the spec sets a max)]</system-out>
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
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="spherical-pendulum-paper-linear" name="linear.controllable" time="0">
      <system-out>measured 5.75863e-18 &gt;= bound 1e-09, margin -1e-09 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ] (expected fail: sec. IV-B misprint (b, c in the eps_dot column) makes the printed y-plane uncontrollable (rank 7/8))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="linear.stabilizable" time="0">
      <system-out>measured 5.75863e-18 &gt;= bound 1e-09, margin -1e-09 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0] (expected fail: the uncontrollable printed y-plane mode at lambda = 0 ... and c &gt; 0 is unstable)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="closed_loop.paper_pd.stable" time="0">
      <system-out>measured 33.1185 &lt;= bound 0, margin -33.1185 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)] (expected fail: sec. V gains on the printed model as the paper pairs them (max Re 33.1))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="closed_loop.paper_pd.discrete_stable" time="0">
      <system-out>measured 1.03392 &lt;= bound 1, margin -0.0339183 [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time] (expected fail: sec. V gains on the printed model as the paper pairs them (max Re 33.1))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="closed_loop.paper_pd_swapped.stable" time="0">
      <system-out>measured 76.1666 &lt;= bound 0, margin -76.1666 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)] (expected fail: sec. V gains paired as sec. IV-C suggests (max Re 76.2))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="closed_loop.paper_pd_swapped.discrete_stable" time="0">
      <system-out>measured 1.07802 &lt;= bound 1, margin -0.0780169 [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time] (expected fail: sec. V gains paired as sec. IV-C suggests (max Re 76.2))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd.decay" time="0">
      <system-out>measured 33.1185 &lt;= bound 0, margin -33.1185 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd.decay_sdp" time="0">
      <system-out>measured 33.1185 &lt;= bound 0, margin -33.1185 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd.discrete" time="0">
      <system-out>measured 1.03392 &lt;= bound 1, margin -0.0339183 [spectral radius ρ(A_d) &lt; 1 is necessary (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd_swapped.decay" time="0">
      <system-out>measured 76.1666 &lt;= bound 0, margin -76.1666 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd_swapped.decay_sdp" time="0">
      <system-out>measured 76.1666 &lt;= bound 0, margin -76.1666 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum-paper-linear" name="lyapunov.paper_pd_swapped.discrete" time="0">
      <system-out>measured 1.07802 &lt;= bound 1, margin -0.0780169 [spectral radius ρ(A_d) &lt; 1 is necessary (direct test)] (expected fail: unstable closed loops have no Lyapunov certificate (direct eigenvalue test))</system-out>
    </testcase>
  </testsuite>
  <testsuite name="spherical-pendulum" tests="44" failures="0" errors="0" skipped="0">
    <properties>
      <property name="file" value="specs/spherical-pendulum.yaml" />
      <property name="sha256" value="099b1b01a10559f7bd1fa865cfc9598df12acfb1e163c1b95993110c0376739b" />
      <property name="version.ctrlcheck" value="0.1.0" />
      <property name="version.python" value="3.11.7" />
      <property name="version.numpy" value="2.4.6" />
      <property name="version.scipy" value="1.17.1" />
      <property name="version.sympy" value="1.14.0" />
      <property name="version.control" value="0.10.2" />
      <property name="version.cvxpy" value="1.9.3" />
      <property name="version.clarabel" value="0.11.1" />
      <property name="version.numba" value="0.68.1" />
    </properties>
    <testcase classname="spherical-pendulum" name="model.M_symmetric" time="0">
      <system-out>measured 1.73472e-18 &lt;= bound 1e-09, margin 1e-09 [M(q) = M(q)ᵀ (Pérez Méndez 2022 property 2.1)]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="model.M_positive_definite" time="0">
      <system-out>measured 0.0018933 &gt;= bound 0, margin 0.0018933 [λmin{M(q)} &gt; 0 (Pérez Méndez 2022, eq. (2.19))]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="model.skew_symmetry" time="0">
      <system-out>measured 6.20733e-17 &lt;= bound 1e-09, margin 1e-09 [Ṁ − 2C skew-symmetric (Pérez Méndez 2022 property 2.7)]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="model.gravity_gradient" time="0">
      <system-out>measured 0 &lt;= bound 1e-09, margin 1e-09 [g(q) = ∂U(q)/∂q (Pérez Méndez 2022, eq. (2.16))]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="linear.controllable" time="0">
      <system-out>measured 0.0310649 &gt;= bound 1e-09, margin 0.0310649 [Kalman rank [B AB … Aⁿ⁻¹B] = n ⇔ PBH: rank [A − λI, B] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="linear.stabilizable" time="0">
      <system-out>measured 0.0310649 &gt;= bound 1e-09, margin 0.0310649 [PBH: rank [A − λI, B] = n for every λ with Re λ ≥ 0]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="linear.observable" time="0">
      <system-out>measured 1 &gt;= bound 1e-09, margin 1 [PBH: rank [A − λI; C] = n ∀λ]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.lqr.stable" time="0">
      <system-out>measured -0.0633793 &lt;= bound 0, margin 0.0633793 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.lqr.discrete_stable" time="0">
      <system-out>measured 0.999937 &lt;= bound 1, margin 6.33752e-05 [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.paper_pd.stable" time="0">
      <system-out>measured 5.67373 &lt;= bound 0, margin -5.67373 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)] (expected fail: Alvarado, Campa &amp; Ollervides, sec. V gains as the paper pairs them: unstable on the derived model (see above))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.paper_pd.discrete_stable" time="0">
      <system-out>measured 1.00569 &lt;= bound 1, margin -0.00568986 [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time] (expected fail: Alvarado, Campa &amp; Ollervides, sec. V gains as the paper pairs them: unstable on the derived model (see above))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.paper_pd_swapped.stable" time="0">
      <system-out>measured 5.70925 &lt;= bound 0, margin -5.70925 [max Re λ(A − B K) &lt; 0 (Lyapunov's indirect method)] (expected fail: sec. V gains paired as the coupling of sec. IV-C says: unstable on the derived model)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="closed_loop.paper_pd_swapped.discrete_stable" time="0">
      <system-out>measured 1.00573 &lt;= bound 1, margin -0.00572548 [spectral radius of Ad − Bd K &lt; 1, zero-order hold at the sample time] (expected fail: sec. V gains paired as the coupling of sec. IV-C says: unstable on the derived model)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="design.lqr.gain_current" time="0">
      <system-out>measured 4.54704e-07 &lt;= bound 0.0001, margin 9.95453e-05 [max |K − K_design| / max |K_design| &lt;= 1e-4: the gain is the one its `design:` produces (6 significant digits written)]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.decay" time="0">
      <system-out>measured 0.0570413 &gt;= bound 0, margin 0.0570413 [Lyapunov inequality A_clᵀP + PA_cl + 2σP ≺ 0, P ≻ 0 (Khalil 2002, Thm 4.6 for A_cl + σI); P from the Lyapunov equation of A_cl + σI, re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.decay_sdp" time="0">
      <system-out>measured 0.063266 &gt;= bound 0, margin 0.063266 [max σ: P ⪰ I, A_clᵀP + PA_cl + 2σP ⪯ 0 (Boyd et al. 1994, sec. 5.1.1; cvxpy bisection), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.discrete" time="0">
      <system-out>measured 0.000125479 &gt;= bound 0, margin 0.000125479 [discrete Lyapunov inequality A_dᵀPA_d − P ⪯ −εP, A_d = Φ − ΓK at the sample time (zero-order hold; Boyd et al. 1994, sec. 2.2.2), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.robust" time="0">
      <system-out>measured 0.0622101 &gt;= bound 0, margin 0.0622101 [quadratic stability: one P with A_vᵀP + PA_v + 2σP ≺ 0 at every vertex v of the parameter box (Boyd et al. 1994, sec. 5.1.2), re-checked with eigvalsh at the vertices and the sampled interior]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.saturated" time="0">
      <system-out>measured 0.145361 &gt;= bound 0, margin 0.145361 [invariant ellipsoid {xᵀPx ≤ 1} of ẋ = Ax + B sat(−Kx): generalized sector condition (Tarbouriech et al. 2011, Lemma 1.6, Prop. 3.1), re-checked with eigvalsh]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.lqr.saturated_simulation" time="0">
      <system-out>measured 6 &lt;= bound 0.5, margin -5.5 [simulations of the nonlinear saturated closed loop from the boundary of the certified ellipsoid (direct test: a diverging run fails)] (expected fail: the certified ellipsoid (0.145 deg of tilt) stretches to radians along q1, q2, where the five-bar reaches singular configurations; the linear sector certificate says nothing there)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.decay" time="0">
      <system-out>measured 5.67373 &lt;= bound 0, margin -5.67373 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.decay_sdp" time="0">
      <system-out>measured 5.67373 &lt;= bound 0, margin -5.67373 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.discrete" time="0">
      <system-out>measured 1.00569 &lt;= bound 1, margin -0.00568986 [spectral radius ρ(A_d) &lt; 1 is necessary (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.robust" time="0">
      <system-out>measured 5.81676 &lt;= bound 0, margin -5.81676 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd.saturated" time="0">
      <system-out>measured 5.67373 &lt;= bound 0, margin -5.67373 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.decay" time="0">
      <system-out>measured 5.70925 &lt;= bound 0, margin -5.70925 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.decay_sdp" time="0">
      <system-out>measured 5.70925 &lt;= bound 0, margin -5.70925 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.discrete" time="0">
      <system-out>measured 1.00573 &lt;= bound 1, margin -0.00572548 [spectral radius ρ(A_d) &lt; 1 is necessary (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.robust" time="0">
      <system-out>measured 5.85334 &lt;= bound 0, margin -5.85334 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="lyapunov.paper_pd_swapped.saturated" time="0">
      <system-out>measured 5.70925 &lt;= bound 0, margin -5.70925 [max Re λ(A_cl) &lt; 0 is necessary for every Lyapunov certificate (direct test)] (expected fail: no Lyapunov certificate can exist: the closed loop has an unstable eigenvalue (direct test))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.x.x_dot" time="0">
      <system-out>measured 0 &lt;= bound 0.01, margin 0.01 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 1]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.delta.delta_dot" time="0">
      <system-out>measured 0 &lt;= bound 0.01, margin 0.01 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 1]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.x_dot.delta" time="0">
      <system-out>measured 0.999589 &lt;= bound 0.01, margin -0.989589 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry b] (expected fail: b of eq. (12) = -g mp/M assumes a force-driven platform; with the motors of eq. (10) the platform is almost position-driven and the tilt barely pushes it back)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.delta_dot.delta" time="0">
      <system-out>measured 0.297302 &lt;= bound 0.01, margin -0.287302 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry c] (expected fail: c of eq. (12) = g (M + mp)/(M lp); the coupled plant gives about g/lp (platform held by the reflected motor inertia))</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.y.y_dot" time="0">
      <system-out>measured 0 &lt;= bound 0.01, margin 0.01 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 1]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.eps.eps_dot" time="0">
      <system-out>measured 0 &lt;= bound 0.01, margin 0.01 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 1]</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.y_dot.eps" time="0">
      <system-out>measured 1 &lt;= bound 0.01, margin -0.99 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 0] (expected fail: sec. IV-B prints b in the eps_dot column (misprint) and the value differs as for x)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.y_dot.eps_dot" time="0">
      <system-out>measured 1 &lt;= bound 0.01, margin -0.99 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry b] (expected fail: sec. IV-B prints b in the eps_dot column (misprint) and the value differs as for x)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.eps_dot.eps" time="0">
      <system-out>measured 1 &lt;= bound 0.01, margin -0.99 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry 0] (expected fail: sec. IV-B prints c in the eps_dot column (misprint) and the value differs as for x)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.A.eps_dot.eps_dot" time="0">
      <system-out>measured 1 &lt;= bound 0.01, margin -0.99 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry c] (expected fail: sec. IV-B prints c in the eps_dot column (misprint) and the value differs as for x)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.B.x_dot.v2" time="0">
      <system-out>measured 0.999395 &lt;= bound 0.01, margin -0.989395 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry -d*kF] (expected fail: a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.B.delta_dot.v2" time="0">
      <system-out>measured 0.999395 &lt;= bound 0.01, margin -0.989395 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry -e*kF] (expected fail: a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.B.y_dot.v1" time="0">
      <system-out>measured 0.999395 &lt;= bound 0.01, margin -0.989395 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry d*kF] (expected fail: a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large)</system-out>
    </testcase>
    <testcase classname="spherical-pendulum" name="audit.B.eps_dot.v1" time="0">
      <system-out>measured 0.999395 &lt;= bound 0.01, margin -0.989395 [Alvarado, Campa &amp; Ollervides: Table I, sec. III-C, eqs. (11), (12), sec. IV-B (y-subsystem), sec. IV-C: printed entry e*kF] (expected fail: a of eq. (11) omits the motor inertia r^2 Jm of eq. (10): the printed input gains are about 1160 times too large)</system-out>
    </testcase>
  </testsuite>
</testsuites>
