"""The compiled right-hand side of the monolithic rotor–bearing system and its output sampling.

State vector y = [q (n), q̇ (n), φ, Ω, bearing states ...]; rotor coordinates q are those of the (reduced)
rotor model: M q̈ + (C + Ω G) q̇ + (K + Ω² K_spin + Ω̇ G) q = f_unb(φ, Ω, Ω̇) + f_grav + Σ f_bearing.

Everything the right-hand side needs travels in one tuple ``S`` built by ``assembly.AssembledSystem``:

    S = (A, Minv, V, bdof, bkind, P, poff, WS, wsoff, soff, ooff, R, scal, ext, vq)

``A``      (4, n, n)  M⁻¹K, M⁻¹C, M⁻¹G, M⁻¹K_spin
``Minv``   (n, n)     M⁻¹ (bearing forces enter through its columns)
``V``      (3, n)     M⁻¹ f_grav, M⁻¹ P, M⁻¹ Q (unbalance f = Re(z) P + Im(z) Q, z = (Ω² − iΩ̇) e^{iφ})
``bdof``   (nb, 5)    rotor DOF of each bearing's journal: x, y, rx, ry, z (``BDOF_*``; −1 if absent or not
                      acted on: a radial bearing has no z, an axial one only z)
``bkind``  (nb,)      bearing kind ids
``P, poff``           packed bearing parameters, bearing b in P[poff[b]:poff[b+1]]
``WS, wsoff``         bearing workspaces (warm starts), same scheme
``soff``   (nb+1,)    bearing b's states are y[soff[b]:soff[b+1]]
``ooff``   (nb+1,)    bearing b's outputs are bout[ooff[b]:ooff[b+1]]
``R``      (2 np, n)  rows giving (x, y) of each output point from q
``scal``              scalars, indices SC_* below
``ext``    (nb, 13)   prescribed kinematics, linear in time from t0 (``EXT_*``): journal x, y, vx, vy (used
                      when the system has no rotor, n = 0: a bearing on its own, as in a bearing FMU),
                      housing x, y, vx, vy (always; zero for a rigid housing), t0, then the axial
                      journal z, vz (n = 0) and housing z, vz
``vq``     (N,)       for each state that is the rate of another (a rotor velocity, a ring's or cartridge's
                      velocity), the index of that coordinate; −1 otherwise (the integrator's error norm
                      weighs such velocities in the force units they drive, ``system.integrators``)
"""

from __future__ import annotations

import numpy as np
from numba import njit

from turbobearing.bearings.dispatch import bearing_kernel
from turbobearing.bearings.interface import (
    KIN_HVX, KIN_HVY, KIN_HVZ, KIN_HX, KIN_HY, KIN_HZ, KIN_JVX, KIN_JVY, KIN_JVZ, KIN_JX, KIN_JY, KIN_JZ,
    FIRST_AXIAL, KIN_OMEGA, N_KIN, OUT_FX, OUT_FY, OUT_FZ, OUT_MX, OUT_MY, OUT_TZ,
)

# positions in S of the entries hosts write to (bearing FMUs, the rotor FMU)
S_P, S_WS, S_SCAL, S_EXT, S_VQ = 5, 7, 12, 13, 14

BDOF_X, BDOF_Y, BDOF_RX, BDOF_RY, BDOF_Z, N_BDOF = range(6)
(EXT_JX, EXT_JY, EXT_JVX, EXT_JVY, EXT_HX, EXT_HY, EXT_HVX, EXT_HVY, EXT_T0,
 EXT_JZ, EXT_JVZ, EXT_HZ, EXT_HVZ, N_EXT) = range(14)

SC_N, SC_DRIVE, SC_KR, SC_DR, SC_IP, SC_PROFILE, SC_W0, SC_W1, SC_T, SC_NB, SC_NP = range(11)
N_SCAL = 11
DRIVE_PRESCRIBED, DRIVE_CONTROLLER = 0, 1


@njit(cache=True)
def set_point(scal, t):
    """(angle, speed, acceleration) of the speed programme at time t (linear run-up, then held)."""
    w0 = scal[SC_W0]
    w1 = scal[SC_W1]
    dur = scal[SC_T]
    a = (w1 - w0) / dur
    if t <= 0.0:
        return w0 * t, w0, a if t == 0.0 else 0.0
    if t <= dur:
        return w0 * t + 0.5 * a * t * t, w0 + a * t, a
    return w0 * dur + 0.5 * a * dur * dur + w1 * (t - dur), w1, 0.0


@njit(cache=True)
def bearing_kinematics(b, t, y, om, n, bdof, ext, kin):
    """Fill bearing b's KIN vector: journal from the rotor state (or prescribed through ``ext`` when the
    system has no rotor), shaft speed om, housing from ``ext``; a coordinate the bearing does not act on
    is 0."""
    dt = t - ext[b, EXT_T0]
    if n > 0:
        ix = bdof[b, BDOF_X]
        iy = bdof[b, BDOF_Y]
        iz = bdof[b, BDOF_Z]
        kin[KIN_JX] = y[ix] if ix >= 0 else 0.0
        kin[KIN_JY] = y[iy] if iy >= 0 else 0.0
        kin[KIN_JVX] = y[n + ix] if ix >= 0 else 0.0
        kin[KIN_JVY] = y[n + iy] if iy >= 0 else 0.0
        kin[KIN_JZ] = y[iz] if iz >= 0 else 0.0
        kin[KIN_JVZ] = y[n + iz] if iz >= 0 else 0.0
    else:
        kin[KIN_JX] = ext[b, EXT_JX] + ext[b, EXT_JVX] * dt
        kin[KIN_JY] = ext[b, EXT_JY] + ext[b, EXT_JVY] * dt
        kin[KIN_JVX] = ext[b, EXT_JVX]
        kin[KIN_JVY] = ext[b, EXT_JVY]
        kin[KIN_JZ] = ext[b, EXT_JZ] + ext[b, EXT_JVZ] * dt
        kin[KIN_JVZ] = ext[b, EXT_JVZ]
    kin[KIN_OMEGA] = om
    kin[KIN_HX] = ext[b, EXT_HX] + ext[b, EXT_HVX] * dt
    kin[KIN_HY] = ext[b, EXT_HY] + ext[b, EXT_HVY] * dt
    kin[KIN_HVX] = ext[b, EXT_HVX]
    kin[KIN_HVY] = ext[b, EXT_HVY]
    kin[KIN_HZ] = ext[b, EXT_HZ] + ext[b, EXT_HVZ] * dt
    kin[KIN_HVZ] = ext[b, EXT_HVZ]


@njit(cache=True)
def rhs(t, y, S, dy, bout):
    A, Minv, V, bdof, bkind, P, poff, WS, wsoff, soff, ooff, R, scal, ext, vq = S
    n = int(scal[SC_N])
    nb = int(scal[SC_NB])
    phi_set, w_set, a_set = set_point(scal, t)
    if scal[SC_DRIVE] == DRIVE_PRESCRIBED:
        phi = phi_set
        om = w_set
    else:
        phi = y[2 * n]
        om = y[2 * n + 1]

    # bearing forces: accumulate M⁻¹ f_bearing directly (explicit loops: no temporaries in the hot path)
    acc = dy[n:2 * n]
    acc[:] = 0.0
    kin = np.zeros(N_KIN)
    torque = 0.0
    for b in range(nb):
        ix = bdof[b, BDOF_X]
        iy = bdof[b, BDOF_Y]
        iz = bdof[b, BDOF_Z]
        bearing_kinematics(b, t, y, om, n, bdof, ext, kin)
        s0 = soff[b]
        s1 = soff[b + 1]
        o0 = ooff[b]
        out = bout[o0:ooff[b + 1]]
        bearing_kernel(bkind[b], P[poff[b]:poff[b + 1]], WS[wsoff[b]:wsoff[b + 1]], y[s0:s1], kin, dy[s0:s1], out)
        torque += out[OUT_TZ]
        if n == 0:
            continue
        if ix >= 0:
            fx = out[OUT_FX]
            fy = out[OUT_FY]
            irx = bdof[b, BDOF_RX]
            iry = bdof[b, BDOF_RY]
            mx = out[OUT_MX] if irx >= 0 else 0.0
            my = out[OUT_MY] if irx >= 0 else 0.0
            for i in range(n):
                a = Minv[i, ix] * fx + Minv[i, iy] * fy
                if irx >= 0:
                    a += Minv[i, irx] * mx + Minv[i, iry] * my
                acc[i] += a
        if iz >= 0:
            fz = out[OUT_FZ]
            for i in range(n):
                acc[i] += Minv[i, iz] * fz

    if scal[SC_DRIVE] == DRIVE_PRESCRIBED:
        omd = a_set
        dy[2 * n] = w_set
        dy[2 * n + 1] = a_set
    else:
        omd = (scal[SC_KR] * (phi_set - phi) + scal[SC_DR] * (w_set - om) + torque) / scal[SC_IP]
        dy[2 * n] = om
        dy[2 * n + 1] = omd

    zr = om * om * np.cos(phi) + omd * np.sin(phi)
    zi = om * om * np.sin(phi) - omd * np.cos(phi)
    om2 = om * om
    AK = A[0]
    AC = A[1]
    AG = A[2]
    AS = A[3]
    for i in range(n):
        s = V[0, i] + zr * V[1, i] + zi * V[2, i]
        for j in range(n):
            qj = y[j]
            vj = y[n + j]
            s -= AK[i, j] * qj + AC[i, j] * vj + AG[i, j] * (om * vj + omd * qj) + om2 * AS[i, j] * qj
        acc[i] += s
    for i in range(n):
        dy[i] = y[n + i]


@njit(cache=True)
def sample(t, y, S, dy, bout, row):
    """Fill one results row: set speed, speed, angle; (x, y, vx, vy) of each output point; per bearing
    the journal (x, y, vx, vy) and all kernel outputs. Evaluates the right-hand side once."""
    A, Minv, V, bdof, bkind, P, poff, WS, wsoff, soff, ooff, R, scal, ext, vq = S
    n = int(scal[SC_N])
    nb = int(scal[SC_NB])
    npt = int(scal[SC_NP])
    rhs(t, y, S, dy, bout)
    phi_set, w_set, a_set = set_point(scal, t)
    k = 0
    row[k] = w_set
    if scal[SC_DRIVE] == DRIVE_PRESCRIBED:
        row[k + 1] = w_set
        row[k + 2] = phi_set
    else:
        row[k + 1] = y[2 * n + 1]
        row[k + 2] = y[2 * n]
    k = 3
    q = y[:n]
    qd = y[n:2 * n]
    for p in range(npt):
        row[k] = R[2 * p] @ q
        row[k + 1] = R[2 * p + 1] @ q
        row[k + 2] = R[2 * p] @ qd
        row[k + 3] = R[2 * p + 1] @ qd
        k += 4
    kin = np.zeros(N_KIN)
    for b in range(nb):
        bearing_kinematics(b, t, y, 0.0, n, bdof, ext, kin)
        if bkind[b] >= FIRST_AXIAL:
            row[k] = kin[KIN_JZ]
            row[k + 1] = kin[KIN_JVZ]
            row[k + 2] = kin[KIN_HZ]
            row[k + 3] = kin[KIN_HVZ]
        else:
            row[k] = kin[KIN_JX]
            row[k + 1] = kin[KIN_JY]
            row[k + 2] = kin[KIN_JVX]
            row[k + 3] = kin[KIN_JVY]
        k += 4
        m = ooff[b + 1] - ooff[b]
        row[k:k + m] = bout[ooff[b]:ooff[b + 1]]
        k += m
