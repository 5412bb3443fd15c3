"""The Jacobian ∂f/∂y of the compiled right-hand side (``system.rhs``), built from its structure.

Why not finite differences of the whole right-hand side: the run-up needs a fresh Jacobian every few
steps (the film stiffness turns with the whirl), and differencing all ~30 coupled columns through the
full right-hand side was two thirds of all right-hand-side evaluations. Here

* the rotor block is exact: at a given speed Ω and acceleration Ω̇ the rotor is linear,
  ∂q̈/∂q = −(M⁻¹K + Ω² M⁻¹K_spin + Ω̇ M⁻¹G), ∂q̈/∂q̇ = −(M⁻¹C + Ω M⁻¹G), ∂q̇/∂q̇ = I;
* each bearing's part is its kind's own partial derivatives where it has them (``dispatch.bearing_partials``:
  the ball bearing's contacts, analytic), else forward differences of its kernel alone, perturbing its
  journal (x, y, vx, vy of a radial bearing, z, vz of an axial one) and its own states (one kernel call
  each instead of a whole right-hand side), with the journal force entering through M⁻¹ and, for a
  controller drive, the friction torque through Ω̇;
* the two drive columns (φ, Ω: unbalance, gyroscopics, film speeds) are differences of the whole
  right-hand side under a controller drive, zero under a prescribed one.

The first n rows are exactly [0 I 0] (q̇ = v), which ``system.linalg`` uses to halve the rotor's share of
the linear systems. Perturbations are scaled by each state's typical size (atol / rtol), as before.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from turbobearing.bearings.dispatch import bearing_kernel, bearing_partials
from turbobearing.bearings.interface import (
    KIN_JVX, KIN_JVY, KIN_JVZ, KIN_JX, KIN_JY, KIN_JZ, N_FORCE, N_KIN, OUT_FX, OUT_FY, OUT_FZ, OUT_MX, OUT_MY, OUT_TZ,
)
from turbobearing.system.rhs import (
    BDOF_RX, BDOF_RY, BDOF_X, BDOF_Y, BDOF_Z, DRIVE_CONTROLLER, SC_DRIVE, SC_IP, SC_N, SC_NB, bearing_kinematics, rhs,
)


@njit(cache=True)
def _fd_step(y, j, atol, rtol):
    return 1e-7 * max(abs(y[j]), atol[j] / rtol)


@njit(cache=True)
def jacobian(t, y, f0, S, atol, rtol, bout, jac):
    """Fill jac (N×N) with ∂f/∂y at (t, y); f0 = f(t, y). Returns the number of kernel calls made."""
    A, Minv, V, bdof, bkind, P, poff, WS, wsoff, soff, ooff, R, scal, ext, vq = S
    n = int(scal[SC_N])
    nb = int(scal[SC_NB])
    N = y.size
    jac[:, :] = 0.0

    # drive columns through the whole right-hand side (a prescribed drive's are zero: the right-hand side
    # takes angle and speed from the programme, not from y)
    controller = scal[SC_DRIVE] == DRIVE_CONTROLLER
    if controller:
        yp = y.copy()
        fp = np.empty(N)
        for j in (2 * n, 2 * n + 1):
            d = _fd_step(y, j, atol, rtol)
            yp[j] = y[j] + d
            rhs(t, yp, S, fp, bout)
            for i in range(N):
                jac[i, j] = (fp[i] - f0[i]) / d
            yp[j] = y[j]

    # rotor block, exact; speed and acceleration as the right-hand side had them (dφ/dt, dΩ/dt)
    om = f0[2 * n]
    omd = f0[2 * n + 1]
    AK = A[0]
    AC = A[1]
    AG = A[2]
    AS = A[3]
    om2 = om * om
    for i in range(n):
        jac[i, n + i] = 1.0
        for j in range(n):
            jac[n + i, j] = -(AK[i, j] + om2 * AS[i, j] + omd * AG[i, j])
            jac[n + i, n + j] = -(AC[i, j] + om * AG[i, j])

    # how q̈ changes with Ω̇ (unbalance and the Ω̇ G q term), for the friction torque of a controller drive
    ip = scal[SC_IP]
    g_omd = np.zeros(n)
    if controller and n > 0:
        phi = y[2 * n]
        sp = math.sin(phi)
        cp = math.cos(phi)
        for i in range(n):
            s = sp * V[1, i] - cp * V[2, i]
            for j in range(n):
                s -= AG[i, j] * y[j]
            g_omd[i] = s

    kin = np.zeros(N_KIN)
    kp = np.zeros(N_KIN)
    kvars = np.zeros((6, 2), dtype=np.int64)
    part = np.empty((0, 0))
    calls = 0
    for b in range(nb):
        s0 = soff[b]
        s1 = soff[b + 1]
        ns = s1 - s0
        no = ooff[b + 1] - ooff[b]
        p = P[poff[b]:poff[b + 1]]
        ws = WS[wsoff[b]:wsoff[b + 1]]
        st = y[s0:s1].copy()
        ds0 = np.empty(ns)
        out0 = np.empty(no)
        ds = np.empty(ns)
        out = np.empty(no)
        gds = np.empty(ns)  # ∂(dstate)/∂(one variable) and ∂(forces)/∂(it)
        gf = np.empty(N_FORCE)
        bearing_kinematics(b, t, y, om, n, bdof, ext, kin)
        if part.shape != (ns + N_FORCE, N_KIN + ns):
            part = np.empty((ns + N_FORCE, N_KIN + ns))
        analytic = bearing_partials(bkind[b], p, ws, st, kin, ds0, out0, part)
        if not analytic:
            bearing_kernel(bkind[b], p, ws, st, kin, ds0, out0)
        calls += 1
        ix = bdof[b, BDOF_X]
        iy = bdof[b, BDOF_Y]
        irx = bdof[b, BDOF_RX]
        iry = bdof[b, BDOF_RY]
        iz = bdof[b, BDOF_Z]
        # perturbed variables: the journal coordinates the bearing acts on (when the rotor carries them),
        # as (KIN index, y column) pairs, then the bearing's own states
        nk = 0
        if n > 0 and ix >= 0:
            kvars[0, 0], kvars[0, 1] = KIN_JX, ix
            kvars[1, 0], kvars[1, 1] = KIN_JY, iy
            kvars[2, 0], kvars[2, 1] = KIN_JVX, n + ix
            kvars[3, 0], kvars[3, 1] = KIN_JVY, n + iy
            nk = 4
        if n > 0 and iz >= 0:
            kvars[nk, 0], kvars[nk, 1] = KIN_JZ, iz
            kvars[nk + 1, 0], kvars[nk + 1, 1] = KIN_JVZ, n + iz
            nk += 2
        for v in range(nk + ns):
            col = kvars[v, 1] if v < nk else s0 + v - nk
            if analytic:  # the kind's own partial derivatives
                pc = kvars[v, 0] if v < nk else N_KIN + v - nk
                for r in range(ns):
                    gds[r] = part[r, pc]
                for r in range(N_FORCE):
                    gf[r] = part[ns + r, pc]
            else:  # a forward difference of the kernel
                kp[:] = kin
                d = _fd_step(y, col, atol, rtol)
                if v < nk:
                    kp[kvars[v, 0]] = kin[kvars[v, 0]] + d
                    bearing_kernel(bkind[b], p, ws, st, kp, ds, out)
                else:
                    k = v - nk
                    st[k] = y[col] + d
                    bearing_kernel(bkind[b], p, ws, st, kin, ds, out)
                    st[k] = y[col]
                calls += 1
                for r in range(ns):
                    gds[r] = (ds[r] - ds0[r]) / d
                for r in range(N_FORCE):
                    gf[r] = (out[r] - out0[r]) / d
            for r in range(ns):
                jac[s0 + r, col] += gds[r]
            if n > 0:
                dw = gf[OUT_TZ] / ip if controller else 0.0
                if ix >= 0:
                    dfx = gf[OUT_FX]
                    dfy = gf[OUT_FY]
                    dmx = gf[OUT_MX] if irx >= 0 else 0.0
                    dmy = gf[OUT_MY] if irx >= 0 else 0.0
                    for i in range(n):
                        a = Minv[i, ix] * dfx + Minv[i, iy] * dfy
                        if irx >= 0:
                            a += Minv[i, irx] * dmx + Minv[i, iry] * dmy
                        jac[n + i, col] += a
                if iz >= 0:
                    dfz = gf[OUT_FZ]
                    for i in range(n):
                        jac[n + i, col] += Minv[i, iz] * dfz
                if controller:
                    for i in range(n):
                        jac[n + i, col] += g_omd[i] * dw
            if controller:
                jac[2 * n + 1, col] += gf[OUT_TZ] / ip
    return calls


FT_STEP = 1e-9  # s: the prescribed motions are linear in t; unbalance turns by Ω·1e-9 rad


@njit(cache=True)
def time_derivative(t, y, f0, S, bout, ft):
    """ft = ∂f/∂t at (t, y) by a forward difference: the non-autonomous term of the Rosenbrock stages.
    It matters where prescribed motion drives stiff states (a bearing FMU's journal moves the light ring
    through its squeeze films): without it the method loses its order there."""
    rhs(t + FT_STEP, y, S, ft, bout)
    inv = 1.0 / ((t + FT_STEP) - t)
    for i in range(y.size):
        ft[i] = (ft[i] - f0[i]) * inv
