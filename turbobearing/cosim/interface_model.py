"""Interface coupling: the journal as its bearing sees the rotor over one communication step.

Prescribing the journal motion to a bearing and handing its force back to the rotor (Jacobi,
Gauss–Seidel, the linearised implicit coupling) cuts the stiffest loop of the system: journal, oil film
and light ring. The journal velocity then jumps at every communication point, the bearing takes several
steps and rejections to follow, and the rotor sees a force that lags (Jacobi) or a ring held still
(implicit). The interface coupling instead integrates that loop inside the bearing, on a local model of
the journal the rotor supplies at each communication point t_k (station b, coordinates r = (x, y)):

    r̈ = a(t) − L_K r − L_C ṙ + G F(t),    a(t) = a_k + ȧ_k τ + ½ c τ²,  τ = t − t_k

* G = (M⁻¹)_bb, the rotor's inverse mass at the journal: the immediate response to the bearing force F;
* L_K, L_C: the journal's own rows of M⁻¹(K + Ω²K_spin + Ω̇G_yro) and M⁻¹(C + ΩG_yro) (the shaft's
  stiff restoring force on its own journal, which a prediction must not extrapolate: it is an 8–30 kHz
  constraint mode of the reduced rotor);
* a: everything else (the rest of the rotor, unbalance, gravity, the other bearings' forces as the
  rotor holds them), given as its value a_k and rate ȧ_k at t_k and its value a_H at t_k + H predicted by
  the rotor over its last step size H with the forces held (c from a_H; c = 0 before the first step).
  The prediction integrates the rotor's stiff modes rather than extrapolating them: a quadratic
  extrapolation from derivatives at t_k alone is unstable at 40 µs.

The bearing returns the mean of its force over the step (impulse / h), which the rotor then holds over
the same step (Gauss–Seidel, bearings first), so the momentum the journal exchanges is the same on both
sides. The bearing's journal is set back to the rotor's at every communication point.

This module holds both halves of that one model: ``JournalModel`` (the bearing's side: the compiled
system of the bearing on its journal) and ``interface_signals`` (the rotor's side: a, ȧ, G, L_K, L_C).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from turbobearing.bearings import interface as BI
from turbobearing.bearings.dispatch import bearing_kernel
from turbobearing.bearings.interface import OUT_FX, OUT_FY
from turbobearing.cosim.stepping import NO_RECORD, completed, finish_call
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system import integrators as I
from turbobearing.system import rhs as R
from turbobearing.system.assembly import pack_system, state_scales

# local coordinates: journal x, y; two clocks (q = τ with q̇ = 1, and q = τ²/2 with q̈ = 1) carrying
# ȧ_k and c through the stiffness matrix; the journal impulse ∫F dt (its q̇), so the step-mean force is
# exact to the integrator's accuracy
JX, JY, CLOCK, CLOCK2, IMPX, IMPY = range(6)
N_LOCAL = 6
# a bearing that carries axial load (``carries_axial``: ball bearings) also sees the journal's z, held
# on the rotor's line over the step (no mass: the axial coupling is the rotor's linearised one)
JZ = N_LOCAL

# names and units of the interface signals (rotor outputs "<station>.<name>", bearing inputs "<name>")
ACCEL = ("interface.acceleration.x", "interface.acceleration.y")
RATE = ("interface.acceleration_rate.x", "interface.acceleration_rate.y")
ACCEL_END = ("interface.acceleration_end.x", "interface.acceleration_end.y")
HORIZON = ("interface.horizon",)
_IJ = ("xx", "xy", "yx", "yy")
COMPLIANCE = tuple(f"interface.compliance.{ij}" for ij in _IJ)
SPRING = tuple(f"interface.spring.{ij}" for ij in _IJ)
DASHPOT = tuple(f"interface.dashpot.{ij}" for ij in _IJ)
NAMES = ACCEL + RATE + ACCEL_END + HORIZON + COMPLIANCE + SPRING + DASHPOT
UNITS = ("m/s2",) * 2 + ("m/s3",) * 2 + ("m/s2",) * 2 + ("s",) + ("1/kg",) * 4 + ("1/s2",) * 4 + ("1/s",) * 4
DESCRIPTIONS = (
    ("journal acceleration from all but this bearing's force and the journal's own spring and dashpot terms, x",
     "journal acceleration from all but this bearing's force and the journal's own spring and dashpot terms, y",
     "rate of interface.acceleration.x along the rotor's motion", "rate of interface.acceleration.y along the rotor's motion",
     "interface.acceleration.x predicted at interface.horizon ahead, forces held",
     "interface.acceleration.y predicted at interface.horizon ahead, forces held",
     "time ahead of the prediction (the rotor's last communication step; 0: none)")
    + tuple(f"rotor inverse mass at the journal, {ij} (journal acceleration per bearing force)" for ij in _IJ)
    + tuple(f"journal acceleration per journal displacement, {ij} (rotor stiffness, spin softening, speed change)" for ij in _IJ)
    + tuple(f"journal acceleration per journal velocity, {ij} (rotor damping and gyroscopics)" for ij in _IJ))
N_SIGNALS = len(NAMES)
I_ACC, I_RATE, I_END, I_HOR, I_G, I_LK, I_LC = 0, 2, 4, 6, 7, 11, 15


class _Journal:
    """The local model's 'rotor' for ``pack_system``: ``N_LOCAL`` coordinates (and ``JZ`` with
    ``axial``), matrices written every step."""

    def __init__(self, node, axial=False):
        self.node = node
        self.n_dof = N_LOCAL + int(axial)
        z = np.zeros((self.n_dof, self.n_dof))
        self.M, self.K, self.C, self.G, self.K_spin = np.eye(self.n_dof), z, z, z, z
        self.coords = {"x": JX, "y": JY, "z": JZ} if axial else {"x": JX, "y": JY}

    def unbalance_force(self, *args):
        return np.zeros(self.n_dof)

    def gravity_force(self, gravity):
        return np.zeros(self.n_dof)

    def dof(self, node, name):
        return self.coords.get(name, -1) if node == self.node else -1


class JournalModel:
    """A bearing on the local journal model; ``S`` is the compiled system, ``y`` its state
    [q (n), q̇ (n), φ, Ω, bearing states]; n = ``N_LOCAL``, plus ``JZ`` for a bearing that carries axial
    load."""

    def __init__(self, bearing, gravity):
        self.bearing = bearing
        journal = _Journal(bearing.node, getattr(bearing, "carries_axial", False))
        self.n = journal.n_dof
        self.S, soff, ooff = pack_system(journal, [bearing], [], SpeedProfile.constant(0.0, 1.0), 0.0, gravity)
        self.A, self.Minv, self.V = self.S[0], self.S[1], self.S[2]
        self.A[:] = 0.0
        self.Minv[:] = 0.0
        self.V[:] = 0.0
        self.Minv[IMPX, JX] = 1.0  # the impulse's rate is the force on the journal
        self.Minv[IMPY, JY] = 1.0
        self.scal = self.S[R.S_SCAL]
        self.ext = self.S[R.S_EXT]
        self.s0 = int(soff[0])
        self.kind = int(self.S[4][0])  # the bearing's kernel (dispatch.bearing_kernel)
        self.y = np.zeros(int(soff[-1]))
        self.bout = np.zeros(int(ooff[-1]))

    def state_scales(self) -> np.ndarray:
        """Journal as the rotor's (1 µm, 1 µm at 2 kHz); clock exact; impulse left to the force's accuracy."""
        n = self.n
        sc = np.ones(self.y.size)
        journal = [JX, JY] + ([JZ] if n > N_LOCAL else [])
        sc[journal] = 1e-6
        sc[[n + j for j in journal]] = 1e-6 * 2 * np.pi * 2000.0
        sc[[CLOCK, n + CLOCK, CLOCK2, n + CLOCK2]] = 1e6
        sc[[IMPX, IMPY, n + IMPX, n + IMPY]] = 1e6
        sc[self.s0:] = state_scales(self.bearing)
        return sc

    def step(self, t, h, h_int, signals, p, ws, yb, kin, dstate, out, limits, atol, rtol, stats, work, jac_clock,
             max_steps, mean):
        """One communication step of the bearing (``bearing_step``, compiled whole): ``p``, ``ws`` the
        bearing's parameters and workspace for the kernel at the start, ``yb`` the component's [φ, Ω,
        bearing states], ``kin`` its KIN vector at the step's start inputs (left at the end kinematics),
        ``out`` the kernel's outputs (left at the end), ``mean`` the step-mean force. Returns (code, t
        reached, the next call's first internal step)."""
        return bearing_step(self.kind, p, ws, yb, kin, dstate, out, limits, self.S, self.y, self.s0, t, h, h_int, signals,
                            atol, rtol, self.bout, stats, *work, jac_clock, max_steps, *NO_RECORD, mean)


RATE_STEP = 1e-9  # s: forward difference of a along the motion (unbalance turns by Ω·1e-9 rad)

# codes of ``bearing_step`` besides the integrator's STATUS_*: the kernel's outputs at the step's start
# inputs are not finite, or one of the ``limits`` outputs (eccentricity ratios) is not below 1 (nothing is
# integrated); the outputs at the end are not finite
BAD_START, GEOMETRY, BAD_END = -1, -2, -3


@njit(cache=True)
def bearing_step(kind, p, ws, yb, kin, dstate, out, limits, S, y, s0, t, h, h_int, sig, atol, rtol, bout, stats,
                 jac, lu, piv, wst, ft, jac_clock, max_steps, t_rec, rec_t, rec, mean):
    """A bearing's interface-coupling step compiled whole (one call instead of a kernel, the model's set-up,
    the integrator and the end's bookkeeping from Python): the kernel at the start inputs (checked), the
    local journal model of the step (``_start_step``), rosw with its Jacobian kept (``finish_call``), then
    the bearing states, the step-mean force, the end kinematics (journal of the local model, housing moved
    on by its velocity) and the kernel's outputs there (the integrator's last evaluation)."""
    states = yb[2:]
    bearing_kernel(kind, p, ws, states, kin, dstate, out)
    for i in range(out.size):
        if not math.isfinite(out[i]):
            return BAD_START, t, h_int
    for i in limits:
        if not out[i] < 1.0:
            return GEOMETRY, t, h_int
    _start_step(S, y, s0, t, kin, sig, states)
    steps0 = stats[I.STAT_STEPS]
    jacs0 = stats[I.STAT_NJAC]
    stats[I.STAT_BUDGET] = max_steps
    tt, _, _, status = I.rosw_work(y, t, t + h, min(h_int, h), S, atol, rtol, h, np.inf, t_rec, rec_t, rec, bout, stats,
                                   jac, lu, piv, wst, ft)
    stats[I.STAT_BUDGET] = np.inf
    if not (status == I.STATUS_DONE or (status == I.STATUS_UNDERFLOW and completed(t + h, tt))):
        return status, tt, h_int
    h_next = finish_call(stats, steps0, jacs0, h, jac_clock, wst, True)
    n = int(S[R.S_SCAL][R.SC_N])
    yb[1] = kin[BI.KIN_OMEGA]
    yb[2:] = y[s0:]
    mean[0] = y[n + IMPX] / h
    mean[1] = y[n + IMPY] / h
    kin[BI.KIN_JX], kin[BI.KIN_JY], kin[BI.KIN_JVX], kin[BI.KIN_JVY] = y[JX], y[JY], y[n + JX], y[n + JY]
    kin[BI.KIN_HX] += kin[BI.KIN_HVX] * h
    kin[BI.KIN_HY] += kin[BI.KIN_HVY] * h
    if n > N_LOCAL:  # the journal's z on its line, the housing's moved on
        kin[BI.KIN_JZ], kin[BI.KIN_JVZ] = y[JZ], y[n + JZ]
        kin[BI.KIN_HZ] += kin[BI.KIN_HVZ] * h
    for i in range(out.size):
        out[i] = bout[i]
        if not math.isfinite(out[i]):
            return BAD_END, tt, h_next
    return I.STATUS_DONE, tt, h_next


@njit(cache=True)
def _accel(y, S, b, o, dy, bout, lk, lc):
    """a of station b from the right-hand side's derivative dy and outputs bout at y, with lk, lc filled."""
    A, Minv, bdof = S[0], S[1], S[3]
    n = int(S[R.S_SCAL][R.SC_N])
    om = dy[2 * n]  # the angle's rate is the speed, prescribed or a state
    omd = dy[2 * n + 1]
    f = (bout[o + OUT_FX], bout[o + OUT_FY])
    a = np.zeros(2)
    for i in range(2):
        di = bdof[b, i]
        s = dy[n + di]
        for j in range(2):
            dj = bdof[b, j]
            lk[i, j] = A[0, di, dj] + om * om * A[3, di, dj] + omd * A[2, di, dj]
            lc[i, j] = A[1, di, dj] + om * A[2, di, dj]
            s += -Minv[di, dj] * f[j] + lk[i, j] * y[dj] + lc[i, j] * y[n + dj]
        a[i] = s
    return a


@njit(cache=True)
def _signals(t, y, S, ooff, dy, dy1, y1, bout, bout1, out, horizon, y_end):
    """Fill out[b] (``NAMES`` order) for every station b: one compiled call, three right-hand sides (at
    t, at t + RATE_STEP along the motion, at the prediction's end) for all stations."""
    Minv, bdof = S[1], S[3]
    nb = out.shape[0]
    lk = np.zeros((2, 2))
    lc = np.zeros((2, 2))
    sk = np.zeros((2, 2))  # lk, lc of the other points (not returned)
    sc = np.zeros((2, 2))
    R.rhs(t, y, S, dy, bout)
    for i in range(y.size):
        y1[i] = y[i] + RATE_STEP * dy[i]
    t1 = t + RATE_STEP
    R.rhs(t1, y1, S, dy1, bout1)
    for b in range(nb):
        o = ooff[b]
        a = _accel(y, S, b, o, dy, bout, lk, lc)
        a1 = _accel(y1, S, b, o, dy1, bout1, sk, sc)
        for i in range(2):
            out[b, I_ACC + i] = a[i]
            out[b, I_RATE + i] = (a1[i] - a[i]) / (t1 - t)
            out[b, I_END + i] = a[i]
            for j in range(2):
                out[b, I_G + 2 * i + j] = Minv[bdof[b, i], bdof[b, j]]
                out[b, I_LK + 2 * i + j] = lk[i, j]
                out[b, I_LC + 2 * i + j] = lc[i, j]
        out[b, I_HOR] = 0.0
    if horizon > 0.0:
        R.rhs(t + horizon, y_end, S, dy1, bout1)
        for b in range(nb):
            a_end = _accel(y_end, S, b, ooff[b], dy1, bout1, sk, sc)
            out[b, I_END] = a_end[0]
            out[b, I_END + 1] = a_end[1]
            out[b, I_HOR] = horizon


@njit(cache=True)
def _start_step(S, y, s0, t, kin, sig, states):
    A, Minv, V, scal, ext = S[0], S[1], S[2], S[R.S_SCAL], S[R.S_EXT]
    n = int(scal[R.SC_N])
    y[:] = 0.0
    y[JX], y[JY], y[n + JX], y[n + JY] = kin[0], kin[1], kin[2], kin[3]
    if n > N_LOCAL:
        y[JZ], y[n + JZ] = kin[BI.KIN_JZ], kin[BI.KIN_JVZ]
        ext[0, R.EXT_HZ] = kin[BI.KIN_HZ]
        ext[0, R.EXT_HVZ] = kin[BI.KIN_HVZ]
    y[n + CLOCK] = 1.0
    y[2 * n + 1] = kin[4]
    y[s0:] = states
    hor = sig[I_HOR]
    for i in range(2):
        a = sig[I_ACC + i]
        rate = sig[I_RATE + i]
        c = 2.0 * (sig[I_END + i] - a - rate * hor) / (hor * hor) if hor > 0.0 else 0.0
        for j in range(2):
            Minv[JX + i, JX + j] = sig[I_G + 2 * i + j]
            A[0, JX + i, JX + j] = sig[I_LK + 2 * i + j]
            A[1, JX + i, JX + j] = sig[I_LC + 2 * i + j]
        A[0, JX + i, CLOCK] = -rate  # − L q_clock = + ȧ τ
        A[0, JX + i, CLOCK2] = -c  # + c τ²/2
        V[0, JX + i] = a
    V[0, CLOCK2] = 1.0
    scal[R.SC_W0] = kin[4]
    scal[R.SC_W1] = kin[4]
    for i in range(4):
        ext[0, 4 + i] = kin[5 + i]
    ext[0, 8] = t


def interface_signals(system, t, y, bout, out, horizon=0.0, y_end=None) -> None:
    """Fill ``out`` (stations × ``NAMES``) for the rotor ``system`` (an ``AssembledSystem`` with external
    bearings, whose input-force bearings hold the forces of the step) at (t, y); ``y_end`` is the state
    predicted at t + ``horizon`` (None: no prediction). ȧ is the forward difference of a along the state
    derivative over ``RATE_STEP`` (the rotor is linear, so only rounding and the unbalance's turning
    limit it). ``bout`` is left holding the outputs at (t, y)."""
    has_end = y_end is not None and horizon > 0.0
    _signals(t, y, system.S, system.ooff, np.empty_like(y), np.empty_like(y), np.empty_like(y), bout,
             np.empty_like(bout), out, horizon if has_end else 0.0, y_end if has_end else y)
