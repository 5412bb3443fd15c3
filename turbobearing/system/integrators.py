"""Compiled time integrators for the monolithic system (``system.rhs.rhs``), with output sampling.

Why our own: the right-hand side costs ~1 µs compiled; scipy's integrators would add 20–50 µs of Python
per evaluation and a run-up takes 10⁵–10⁶ steps. scipy's solve_ivp (Radau, BDF, LSODA) stays available
as the reference integrator (``simulate(..., integrator="radau")``) and the tests check these against it.

* ``rosw`` – ROS34PW2 (Rang & Angermann 2005): a 4-stage, order-3 L-stable Rosenbrock–W method with an
  order-2 embedded solution. W-methods keep their order with an approximate Jacobian, so the Jacobian
  (``system.jacobian``: exact rotor block, bearing kernels differenced) is reused over many steps and
  refreshed after a rejection or every ``JAC_AGE`` steps; the LU factors (``system.linalg``, with the
  q̇ = v rows eliminated) are renewed when h changes. Its error norm is the larger of the embedded
  estimate's and the step end's defect on the stiff slaved components (``_defect``, ``force_tolerances``),
  which the filtered estimate cannot see; a step limited by the defect renews the Jacobian. The films' squeeze
  damping on the light floating rings makes the system stiff (eigenvalues −10⁶…−10⁷ 1/s against
  ~10⁴ rad/s of the motion of interest), which is why this is the default.
* ``dopri5`` – Dormand–Prince 5(4), explicit adaptive: cheap per step, for non-stiff systems (rotors in
  linear bearings), limited by stability otherwise.
* ``rk4`` – classical Runge–Kutta with a fixed step, the reference for co-simulation comparisons.

All three sample the solution at fixed output times from an interpolant of each accepted step, so
recording never shortens the steps: dopri5 and rk4 by cubic Hermite interpolation (values and derivatives
at both ends), rosw by its own dense output from the stage vectors (see ``_ros34pw2_dense``). Every
recorded channel, velocity-dependent diagnostics included, is evaluated at the interpolated state.

Signature (all integrators)::

    integrate(y, t, t_end, h, S, atol, rtol, hmax, rec_dt, t_rec, rec_t, rec, bout, stats) -> (t, h, n_rec, status)

They advance y in place until t_end or until the record buffer (rec_t, rec) is full; ``t_rec[0]`` holds
the next sampling time and is updated. The returned h is the controller's proposal for the next call (a
last step cut short to land on t_end does not shrink it). ``stats`` accumulates (STAT_* indices). ``status``: 0 reached
t_end, 1 buffer full, 2 step size underflow (h < 1e-14 s), 3 non-finite state, 4 work limit: ``stats[STAT_BUDGET]``
is the number of internal steps (accepted or rejected) the calls may still take, counted down (``new_stats``:
unlimited); at 0 the integrator stops where it is (the co-simulation components bound a communication step's
cost with it).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from turbobearing.system.jacobian import jacobian, time_derivative
from turbobearing.system.linalg import w_factor, w_solve
from turbobearing.system.rhs import S_SCAL, S_VQ, SC_N, rhs, sample

STAT_STEPS, STAT_REJECTED, STAT_NFEV, STAT_NJAC, STAT_NLU, STAT_HMIN, STAT_HMAX, STAT_HSUM, STAT_BUDGET = range(9)
N_STAT = 9
STATUS_DONE, STATUS_FULL, STATUS_UNDERFLOW, STATUS_NONFINITE, STATUS_BUDGET = 0, 1, 2, 3, 4
H_MIN = 1e-14
# A stale Jacobian costs more than it saves here: the films' stiffness and squeeze damping on the journals
# and rings turn with the whirl, and a W-method's error estimate grows with the Jacobian's error. On the
# tc-ffrb run-up (database films) ages 25 / 3 / 1 gave 200 k / 174 k / 151 k steps with 27 % / 18 % / 1 %
# rejected; a Jacobian costs about two steps, so 3 is the cheapest.
JAC_AGE = 3
# The step end's defect counts on components the step relaxes more than this many times (hγ|J_ii|, see
# ``_defect``): jeffcott-heavy from rest (hγ|J_ii| ~ 10⁶–10⁷ on journals and rings) takes 113 steps for
# 50 ms with every journal force within 0.07 % of Radau at 1e-4, at thresholds 0 to 1000 alike, while the
# whirling tc-ffrb at 55 krpm (rings ~10–15, estimated from c/m ~ 10⁶ 1/s at 30 µs steps, not measured)
# took 324 steps for 10 ms without the defect, 326 with this threshold, 427 with 10 and 493 with 0
# (measured in a Python copy of the loop).
SLAVED = 100.0


def new_stats():
    st = np.zeros(N_STAT)
    st[STAT_HMIN] = np.inf
    st[STAT_BUDGET] = np.inf
    return st


@njit(cache=True)
def _err_norm(err, y0, y1, atol, rtol):
    s = 0.0
    for i in range(err.size):
        sc = atol[i] + rtol * max(abs(y0[i]), abs(y1[i]))
        r = err[i] / sc
        s += r * r
    return math.sqrt(s / err.size)


@njit(cache=True)
def _emit(t, y, S, rec_t, rec, n_rec, bout, tmp_f):
    sample(t, y, S, tmp_f, bout, rec[n_rec])
    rec_t[n_rec] = t


@njit(cache=True)
def _record(t0, y0, f0, t1, y1, f1, S, rec_dt, t_rec, rec_t, rec, n_rec, bout, tmp_y, tmp_f):
    """Sample every output time in (t0, t1] by cubic Hermite interpolation (values and derivatives at
    both ends: right for the explicit methods, whose h·f stays bounded); returns the new n_rec."""
    h = t1 - t0
    while t_rec[0] <= t1 + 1e-15 * abs(t1) and n_rec < rec_t.size:
        s = (t_rec[0] - t0) / h
        h00 = (1.0 + 2.0 * s) * (1.0 - s) ** 2
        h10 = s * (1.0 - s) ** 2
        h01 = s * s * (3.0 - 2.0 * s)
        h11 = s * s * (s - 1.0)
        for i in range(y0.size):
            tmp_y[i] = h00 * y0[i] + h10 * h * f0[i] + h01 * y1[i] + h11 * h * f1[i]
        _emit(t_rec[0], tmp_y, S, rec_t, rec, n_rec, bout, tmp_f)
        n_rec += 1
        t_rec[0] += rec_dt
    return n_rec


@njit(cache=True)
def _step_stats(stats, h):
    stats[STAT_STEPS] += 1
    stats[STAT_HSUM] += h
    stats[STAT_HMIN] = min(stats[STAT_HMIN], h)
    stats[STAT_HMAX] = max(stats[STAT_HMAX], h)


@njit(cache=True)
def _finite(y):
    for v in y:
        if not math.isfinite(v):
            return False
    return True


@njit(cache=True)
def _clip_step(t, t_end, h, hmax):
    """The step to try from t: h capped by hmax and cut to land on t_end. Returns (h, truncated, status),
    status −1 to go on, STATUS_DONE if rounding left an empty interval, STATUS_UNDERFLOW if h < H_MIN."""
    h = min(h, hmax)
    truncated = False
    if t_end - t <= h:
        h = t_end - t
        truncated = True
        if h <= 1e-12 * max(abs(t_end), 1e-6):
            return h, truncated, STATUS_DONE
    if h < H_MIN:
        return h, truncated, STATUS_UNDERFLOW
    return h, truncated, -1


# ------------------------------------------------------------------------------------------------
# Dormand–Prince 5(4)
_C = np.array([0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0])
_A = np.array([
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [1 / 5, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3 / 40, 9 / 40, 0.0, 0.0, 0.0, 0.0],
    [44 / 45, -56 / 15, 32 / 9, 0.0, 0.0, 0.0],
    [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729, 0.0, 0.0],
    [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656, 0.0],
    [35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84],
])
_B = np.array([35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0.0])
_BH = np.array([5179 / 57600, 0.0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40])
_E = _B - _BH


@njit(cache=True)
def dopri5(y, t, t_end, h, S, atol, rtol, hmax, rec_dt, t_rec, rec_t, rec, bout, stats):
    n = y.size
    k = np.zeros((7, n))
    ys = np.empty(n)
    y1 = np.empty(n)
    err = np.empty(n)
    tmp_y = np.empty(n)
    tmp_f = np.empty(n)
    n_rec = 0
    rhs(t, y, S, k[0], bout)
    stats[STAT_NFEV] += 1
    while t < t_end:
        if n_rec >= rec_t.size:
            return t, h, n_rec, STATUS_FULL
        h_prop = h  # the controller's step; the last one may be cut to reach t_end
        h, truncated, stop = _clip_step(t, t_end, h, hmax)
        if stop == STATUS_DONE:
            return t_end, h_prop, n_rec, STATUS_DONE
        if stop == STATUS_UNDERFLOW:
            return t, h, n_rec, STATUS_UNDERFLOW
        if stats[STAT_BUDGET] <= 0.0:
            return t, h_prop, n_rec, STATUS_BUDGET
        stats[STAT_BUDGET] -= 1.0
        accepted = False
        for s in range(1, 7):
            for i in range(n):
                acc = y[i]
                for j in range(s):
                    acc += h * _A[s, j] * k[j, i]
                ys[i] = acc
            rhs(t + _C[s] * h, ys, S, k[s], bout)
        stats[STAT_NFEV] += 6
        for i in range(n):
            y1[i] = ys[i]  # stage 7 is the 5th-order solution (FSAL)
            e = 0.0
            for s in range(7):
                e += _E[s] * k[s, i]
            err[i] = h * e
        en = _err_norm(err, y, y1, atol, rtol) if _finite(y1) else np.inf
        if en <= 1.0:
            t_new = t + h
            n_rec = _record(t, y, k[0], t_new, y1, k[6], S, rec_dt, t_rec, rec_t, rec, n_rec, bout, tmp_y, tmp_f)
            _step_stats(stats, h)
            t = t_new
            y[:] = y1
            k[0, :] = k[6]
            accepted = True
            fac = 5.0 if en == 0.0 else min(5.0, 0.9 * en ** -0.2)
        else:
            stats[STAT_REJECTED] += 1
            fac = max(0.2, 0.9 * en ** -0.2) if math.isfinite(en) else 0.2
        h = h_prop if (accepted and truncated) else h * fac
    return t, h, n_rec, STATUS_DONE


# ------------------------------------------------------------------------------------------------
# classical RK4, fixed step
@njit(cache=True)
def rk4(y, t, t_end, h, S, atol, rtol, hmax, rec_dt, t_rec, rec_t, rec, bout, stats):
    n = y.size
    k1 = np.empty(n)
    k2 = np.empty(n)
    k3 = np.empty(n)
    k4 = np.empty(n)
    ys = np.empty(n)
    y1 = np.empty(n)
    f1 = np.empty(n)
    tmp_y = np.empty(n)
    tmp_f = np.empty(n)
    n_rec = 0
    rhs(t, y, S, k1, bout)
    stats[STAT_NFEV] += 1
    while t < t_end - 1e-12 * h:
        if n_rec >= rec_t.size:
            return t, h, n_rec, STATUS_FULL
        if stats[STAT_BUDGET] <= 0.0:
            return t, h, n_rec, STATUS_BUDGET
        stats[STAT_BUDGET] -= 1.0
        hs = min(h, t_end - t)
        for i in range(n):
            ys[i] = y[i] + 0.5 * hs * k1[i]
        rhs(t + 0.5 * hs, ys, S, k2, bout)
        for i in range(n):
            ys[i] = y[i] + 0.5 * hs * k2[i]
        rhs(t + 0.5 * hs, ys, S, k3, bout)
        for i in range(n):
            ys[i] = y[i] + hs * k3[i]
        rhs(t + hs, ys, S, k4, bout)
        for i in range(n):
            y1[i] = y[i] + hs / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        if not _finite(y1):
            return t, h, n_rec, STATUS_NONFINITE
        rhs(t + hs, y1, S, f1, bout)
        stats[STAT_NFEV] += 4
        n_rec = _record(t, y, k1, t + hs, y1, f1, S, rec_dt, t_rec, rec_t, rec, n_rec, bout, tmp_y, tmp_f)
        _step_stats(stats, hs)
        t += hs
        y[:] = y1
        k1[:] = f1
    return t, h, n_rec, STATUS_DONE


# ------------------------------------------------------------------------------------------------
# ROS34PW2 Rosenbrock–W, in the transformed form that needs no Jacobian-vector products:
#   (I/(hγ) − J) u_i = f(t + α_i h, y + Σ_j ã_ij u_j) + Σ_j (c_ij / h) u_j,   y1 = y + Σ m_j u_j
# with ã = A Γ⁻¹, c = diag(1/γ) − Γ⁻¹, m = b Γ⁻¹ (Hairer & Wanner, Solving ODEs II, IV.7).
def _ros34pw2_coefficients():
    """γ, A, Γ, b, b̂ of ROS34PW2 (Rang & Angermann 2005) in the stage form."""
    g = 4.3586652150845900e-01
    A = np.zeros((4, 4))
    A[1, 0] = 8.7173304301691801e-01
    A[2, 0], A[2, 1] = 8.4457060015369423e-01, -1.1299064236484185e-01
    A[3, 2] = 1.0
    G = np.diag([g] * 4)
    G[1, 0] = -8.7173304301691801e-01
    G[2, 0], G[2, 1] = -9.0338057013044082e-01, 5.4180672388095326e-02
    G[3, 0], G[3, 1], G[3, 2] = 2.4212380706095346e-01, -1.2232505839045147e00, 5.4526025533510214e-01
    b = np.array([2.4212380706095346e-01, -1.2232505839045147e00, 1.5452602553351020e00, 4.3586652150845900e-01])
    bh = np.array([3.7810903145819369e-01, -9.6042292212423178e-02, 0.5, 2.1793326075422950e-01])
    return g, A, G, b, bh


def _ros34pw2_tableau():
    g, A, G, b, bh = _ros34pw2_coefficients()
    Gi = np.linalg.inv(G)
    return g, A @ Gi, np.diag(np.diag(Gi)) - Gi, b @ Gi, (b - bh) @ Gi, A.sum(axis=1), G.sum(axis=1)


_RG, _RA, _RC, _RM, _RE, _RALPHA, _RGAMMA = _ros34pw2_tableau()


def _ros34pw2_dense():
    """Dense output of ROS34PW2: y(t + θh) = y + Σ_k θ^(k+1) Σ_j D[k, j] u_j (transformed stages u_j).

    Why not Hermite interpolation: its h·f(y1) term multiplies the stiff components' residual at the step
    end by hλ (10³–10⁴ on a ring's squeeze film at millisecond steps), which made the recorded ring and
    journal velocities, and with them the squeeze forces and p_max, wrong by orders of magnitude between
    correct step ends. The stage vectors are bounded in the stiff limit (they pass through
    (I − hγJ)⁻¹), so this interpolant is too. Weights b_i(θ) cubic in θ with b_i(1) = b_i, satisfying
    the W-method's order conditions up to order 2 for every θ (Σ b_i(θ) = θ, Σ b_i(θ) α_i = θ²/2,
    Σ b_i(θ) γ_i = 0 with α_i, γ_i the row sums of A and Γ; Hairer & Wanner II, IV.7 with θ-scaled right
    sides); the two free parameters minimise the order-3 residuals. Local error O(h³), that of the
    embedded solution that controls the step."""
    _, A, G, b, _ = _ros34pw2_coefficients()
    al, gs = A.sum(axis=1), G.sum(axis=1)

    def row(vec, k):  # coefficient of θ^(k+1) in Σ_i vec_i b_i(θ); unknowns B[i, k] flattened
        r = np.zeros(12)
        r[np.arange(4) * 3 + k] = vec
        return r

    E, e = [], []
    for i in range(4):
        r = np.zeros(12)
        r[3 * i:3 * i + 3] = 1.0
        E.append(r)
        e.append(b[i])
    for k in range(3):
        for vec, rhs_k in ((np.ones(4), (1.0, 0.0, 0.0)), (al, (0.0, 0.5, 0.0)), (gs, (0.0, 0.0, 0.0))):
            E.append(row(vec, k))
            e.append(rhs_k[k])
    L, l3 = [], []
    for k in range(3):
        for vec, rhs_k in ((al**2, 1.0 / 3.0), (A @ al, 1.0 / 6.0), (G @ al, 0.0), (A @ gs, 0.0), (G @ gs, 0.0)):
            L.append(row(vec, k))
            l3.append(rhs_k if k == 2 else 0.0)
    E, e, L, l3 = map(np.array, (E, e, L, l3))
    x0 = np.linalg.lstsq(E, e, rcond=None)[0]
    _, sv, vt = np.linalg.svd(E)
    null = vt[int((sv > 1e-10).sum()):].T
    x = x0 + null @ np.linalg.lstsq(L @ null, l3 - L @ x0, rcond=None)[0]
    B = x.reshape(4, 3)
    return np.ascontiguousarray((B.T @ np.linalg.inv(G)))  # (power, stage): weights of the u_j


_RD = _ros34pw2_dense()
_RDP = np.array([sum((k + 1) * _RD[k, j] for k in range(3)) for j in range(4)])  # h p'(1) = Σ_j _RDP[j] u_j


@njit(cache=True)
def _record_dense(t0, y0, u, h, S, rec_dt, t_rec, rec_t, rec, n_rec, bout, tmp_y, tmp_f):
    """Sample every output time in (t0, t0 + h] from the ROS34PW2 dense output; returns the new n_rec."""
    t1 = t0 + h
    while t_rec[0] <= t1 + 1e-15 * abs(t1) and n_rec < rec_t.size:
        th = (t_rec[0] - t0) / h
        w0 = th * (_RD[0, 0] + th * (_RD[1, 0] + th * _RD[2, 0]))
        w1 = th * (_RD[0, 1] + th * (_RD[1, 1] + th * _RD[2, 1]))
        w2 = th * (_RD[0, 2] + th * (_RD[1, 2] + th * _RD[2, 2]))
        w3 = th * (_RD[0, 3] + th * (_RD[1, 3] + th * _RD[2, 3]))
        for i in range(y0.size):
            tmp_y[i] = y0[i] + w0 * u[0, i] + w1 * u[1, i] + w2 * u[2, i] + w3 * u[3, i]
        _emit(t_rec[0], tmp_y, S, rec_t, rec, n_rec, bout, tmp_f)
        n_rec += 1
        t_rec[0] += rec_dt
    return n_rec


@njit(cache=True)
def _rosw_stages(t, y, h, S, f0, ft, jac, lu, piv, nq, u, ys, fs, y1, err, wrk, bout, stats):
    """One ROS34PW2 step from (t, y) with f0 = f(t, y), ft ≈ ∂f/∂t and W factored for this h: y1 and the error
    estimate err, filtered through (I − hγJ)⁻¹ (as Radau5 does: the stiff, slaved components – ring
    velocities – would otherwise dominate it although their error is damped away; ``_defect`` checks where
    those components end)."""
    n = y.size
    d = 1.0 / (h * _RG)
    for s in range(4):
        if s == 0:
            fs[:] = f0
        else:
            for i in range(n):
                acc = y[i]
                for j in range(s):
                    acc += _RA[s, j] * u[j, i]
                ys[i] = acc
            rhs(t + _RALPHA[s] * h, ys, S, fs, bout)
            stats[STAT_NFEV] += 1
        gh = _RGAMMA[s] * h
        for i in range(n):
            acc = fs[i] + gh * ft[i]
            for j in range(s):
                acc += _RC[s, j] / h * u[j, i]
            u[s, i] = acc
        w_solve(jac, d, nq, lu, piv, u[s], wrk)
    for i in range(n):
        a1 = y[i]
        e = 0.0
        for s in range(4):
            a1 += _RM[s] * u[s, i]
            e += _RE[s] * u[s, i]
        y1[i] = a1
        err[i] = e
    w_solve(jac, d, nq, lu, piv, err, wrk)
    for i in range(n):
        err[i] /= h * _RG

@njit(cache=True)
def _defect(t, y1, h, S, u, jac, lu, piv, nq, f1, d, wrk, bout, stats):
    """f1 = f(t + h, y1) and the step end's defect d = (I − hγJ)⁻¹ h (f1 − p'(1)), p the dense output, on the
    components the step relaxes more than SLAVED-fold (hγ|J_ii| > SLAVED; zero elsewhere).

    Why: the embedded estimate, filtered through (I − hγJ)⁻¹, cannot see where a stiff slaved component
    (a light journal's or ring's velocity held by its squeeze film, −c/m ~ 10⁸–10¹⁰ 1/s) ends: off its slow
    manifold by δv it is damped away within nanoseconds, but the squeeze force c·δv it carries is what the
    step end and the recorded outputs hold (a 5 g journal at ε 0.97: c ~ 4.6·10⁷ N s/m, 2 N for
    δv = 5·10⁻⁸ m/s). There f1 − p'(1) ≈ −(c/m) δv and d ≈ δv/γ. Below SLAVED the filter reduces a
    component's estimate by less than that factor and the embedded estimate still sees it."""
    n = y1.size
    rhs(t + h, y1, S, f1, bout)
    stats[STAT_NFEV] += 1
    for i in range(n):
        d[i] = h * f1[i] - (_RDP[0] * u[0, i] + _RDP[1] * u[1, i] + _RDP[2] * u[2, i] + _RDP[3] * u[3, i])
    dd = 1.0 / (h * _RG)
    w_solve(jac, dd, nq, lu, piv, d, wrk)
    for i in range(n):
        d[i] = d[i] * dd if abs(jac[i, i]) > SLAVED * dd else 0.0


@njit(cache=True)
def force_tolerances(jac, atol, vq, tol):
    """The absolute tolerances of the step end's defect (``_defect``): atol, but a velocity v_i (vq[i] = q ≥ 0)
    whose damping force would exceed its coordinate's stiffness force is held to the velocity error whose
    damping force equals the stiffness force of its coordinate's tolerance: tol_i = min(atol_i, atol_q k/c),
    k = |∂v̇_i/∂q|, c = |∂v̇_i/∂v_i| (per unit mass, from the Jacobian). That is the velocity of the coordinate
    creeping at its own slow rate k/c; it tightens only velocities damped beyond k/c = atol_i/atol_q (2 kHz
    by the state scales), i.e. those slaved by squeeze films, where force errors c·δv are what is recorded.
    (On the embedded estimate too it cost the whirling tc-ffrb 12 % more steps without changing the slaved
    velocities' control, which the filter leaves to the defect.)"""
    for i in range(atol.size):
        tol[i] = atol[i]
        q = vq[i]
        if q >= 0:
            k = abs(jac[i, q])
            c = abs(jac[i, i])
            if k > 0.0 and c > 0.0:
                tol[i] = min(atol[i], atol[q] * k / c)


W_AGE, W_H_LU = 0, 1

def new_rosw_work(n):
    """Jacobian, LU factors, pivots, bookkeeping and ∂f/∂t that ``rosw_work`` keeps between calls."""
    return np.zeros((n, n)), np.zeros((n, n)), np.zeros(n, dtype=np.int64), np.array([float(JAC_AGE), -1.0]), np.zeros(n)


@njit(cache=True)
def rosw(y, t, t_end, h, S, atol, rtol, hmax, rec_dt, t_rec, rec_t, rec, bout, stats):
    """ROS34PW2 from a fresh Jacobian (see ``rosw_work`` to keep it between calls)."""
    n = y.size
    wst = np.array([float(JAC_AGE), -1.0])
    return rosw_work(y, t, t_end, h, S, atol, rtol, hmax, rec_dt, t_rec, rec_t, rec, bout, stats,
                     np.zeros((n, n)), np.zeros((n, n)), np.zeros(n, dtype=np.int64), wst, np.zeros(n))


@njit(cache=True)
def rosw_work(y, t, t_end, h, S, atol, rtol, hmax, rec_dt, t_rec, rec_t, rec, bout, stats, jac, lu, piv, wst, ft):
    """ROS34PW2 keeping its Jacobian, LU factors and ∂f/∂t in (jac, lu, piv, wst, ft) across calls: a co-simulation
    component advancing one communication step per call then costs a step, not a Jacobian. (A W-method
    keeps its order with any Jacobian approximation, so one from an earlier call is as good as a
    reused one within a call.)"""
    n = y.size
    u = np.zeros((4, n))
    ys = np.empty(n)
    fs = np.empty(n)
    f0 = np.empty(n)
    y1 = np.empty(n)
    f1 = np.empty(n)
    err = np.empty(n)
    d = np.empty(n)
    tol = np.empty(n)
    tmp_y = np.empty(n)
    tmp_f = np.empty(n)
    vq = S[S_VQ]
    force_tolerances(jac, atol, vq, tol)  # from a kept Jacobian (a fresh one is all zero: tol = atol)
    slaved = np.any(vq >= 0)  # the step end's defect is checked where S names rates (pack_system(..., rates=True))
    n_rec = 0
    rhs(t, y, S, f0, bout)
    # ∂f/∂t afresh at every call: a component's prescribed inputs change between calls
    time_derivative(t, y, f0, S, bout, ft)
    stats[STAT_NFEV] += 2
    jac_age = int(wst[W_AGE])  # JAC_AGE or more forces a Jacobian
    h_lu = wst[W_H_LU]
    nq = int(S[S_SCAL][SC_N])  # rotor coordinates: their rows of J are [0 I 0] (see system.linalg)
    wrk = np.empty(n - nq)
    just_rejected = False
    status = STATUS_DONE
    while t < t_end:
        if n_rec >= rec_t.size:
            status = STATUS_FULL
            break
        h_prop = h  # the controller's step; the last one may be cut to reach t_end
        h, truncated, stop = _clip_step(t, t_end, h, hmax)
        if stop == STATUS_DONE:
            t, h = t_end, h_prop
            break
        if stop == STATUS_UNDERFLOW:
            status = STATUS_UNDERFLOW
            break
        if stats[STAT_BUDGET] <= 0.0:
            status = STATUS_BUDGET
            h = h_prop
            break
        stats[STAT_BUDGET] -= 1.0
        accepted = False
        if jac_age >= JAC_AGE:
            jacobian(t, y, f0, S, atol, rtol, bout, jac)
            time_derivative(t, y, f0, S, bout, ft)
            force_tolerances(jac, atol, vq, tol)
            stats[STAT_NFEV] += 3
            stats[STAT_NJAC] += 1
            jac_age = 0
            h_lu = -1.0
        if h != h_lu:
            if not w_factor(jac, 1.0 / (h * _RG), nq, lu, piv):
                status = STATUS_NONFINITE
                break
            stats[STAT_NLU] += 1
            h_lu = h
        _rosw_stages(t, y, h, S, f0, ft, jac, lu, piv, nq, u, ys, fs, y1, err, wrk, bout, stats)
        en = np.inf
        en_d = 0.0
        if _finite(y1):
            en = _err_norm(err, y, y1, atol, rtol)
            if slaved:
                _defect(t, y1, h, S, u, jac, lu, piv, nq, f1, d, wrk, bout, stats)
                en_d = _err_norm(d, y, y1, tol, rtol)
                en = max(en, en_d)
        if en <= 1.0:
            if not slaved:
                rhs(t + h, y1, S, f1, bout)
                stats[STAT_NFEV] += 1
            n_rec = _record_dense(t, y, u, h, S, rec_dt, t_rec, rec_t, rec, n_rec, bout, tmp_y, tmp_f)
            _step_stats(stats, h)
            t += h
            y[:] = y1
            f0[:] = f1
            jac_age += 1
            if en_d == en and en_d > 0.1:
                jac_age = JAC_AGE  # the slaved components limit the step: their end follows the Jacobian's age
            accepted = True
            fac = 2.0 if en == 0.0 else min(2.0, 0.9 * en ** (-1.0 / 3.0))
            if just_rejected:
                fac = min(fac, 1.0)  # no growth right after a rejection
            if 1.0 <= fac < 1.2:
                fac = 1.0  # keep h (and the LU factors) unless growing is worth a refactorisation
            just_rejected = False
        else:
            stats[STAT_REJECTED] += 1
            fac = max(0.2, 0.9 * en ** (-1.0 / 3.0)) if math.isfinite(en) else 0.2
            just_rejected = True
            if jac_age > 0:
                jac_age = JAC_AGE  # retry with a fresh Jacobian unless it is fresh already
        h = h_prop if (accepted and truncated) else h * fac
    wst[W_AGE], wst[W_H_LU] = jac_age, h_lu
    return t, h, n_rec, status


INTEGRATORS = {"rosw": rosw, "dopri5": dopri5, "rk4": rk4}
