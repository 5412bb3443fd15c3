"""Integrated results of a Reynolds solution: forces, moments, friction torques, flows, extremes.

Forces (seed 000 Eqs. 13-16 before non-dimensionalisation): F = -int p n dA on the inner member,
n = (cos theta, sin theta).  Friction (seed 000 Eq. 18, seed 003 Eq. 7): the wall shear of the
Couette-Poiseuille profile,

    inner wall:  tau = g mu (U_out - U_in) / h - (h/2) dp/dx
    outer wall:  tau = g mu (U_in - U_out) / h - (h/2) dp/dx,

times R integrated over the film, g the fill ratio (cavitated zones carry only their oil streamers;
``full_film_shear`` treats the clearance as filled, the convention of Raimondi & Boyd). A circumferential
supply groove is deep (a supply groove is cut tenths of a millimetre to millimetres deep, its depth is not
a model-file key; shear ~ c / depth of the land's): its Couette shear is left out, each row's shear weighted
by the part of its axial cell outside the grooves, so the grid need not resolve the groove's edges and the
film's friction is that of its lands (``film.lands``, which leaves the groove out likewise).  Flows are
the discrete face fluxes of the finite-volume scheme, so they balance exactly with the solution:
side leakage out of the film ends (face flux plus the balance of the end half cells), supply inflow
out of the supply nodes.  The film volume of free and end cells therefore changes exactly by
Q_IN - Q_SIDE (transient mass-conserving model).
"""

import math

import numpy as np
from numba import njit

from turbobearing.film import outputs as o
from turbobearing.film.contact import LAMBDA_CONTACT, asperity_pressure, asperity_torque
from turbobearing.film.geometry import CG_W, CG_Z
from turbobearing.film.kinematics import TWO_PI, wrap_angle
from turbobearing.film.thickness import END, FREE, SUPPLY


@njit(cache=True, fastmath={"nsz", "arcp", "contract", "afn", "reassoc"})
def _row_sums(p, g, h, cos_t, sin_t, psc, p_cav, c, h_cut, full_film_shear):
    """Sums over one circumferential row: p cos, p sin (Pa), g / h (1/m), H (P_e - P_w)."""
    n = p.size
    sx = 0.0
    sy = 0.0
    sg = 0.0
    for i in range(n):
        pi = psc * p[i] + p_cav
        sx += pi * cos_t[i]
        sy += pi * sin_t[i]
        hh = c * h[i]
        hh = h_cut if hh < h_cut else hh
        sg += (1.0 if full_film_shear else g[i]) / hh
    sp = h[0] * (p[1] - p[n - 1]) + h[n - 1] * (p[0] - p[n - 2]) if n > 2 else 0.0
    for i in range(1, n - 1):
        sp += h[i] * (p[i + 1] - p[i - 1])
    return sx, sy, sg, sp


@njit(cache=True)
def _row_free(p, m):
    """(free nodes, cavitated free nodes) of one row."""
    nf = 0.0
    nc = 0.0
    for i in range(p.size):
        if m[i] == FREE:
            nf += 1.0
            if p[i] <= 0.0:
                nc += 1.0
    return nf, nc


@njit(cache=True)
def land_fraction(cg, lo, hi):
    """Part of the axial span [lo, hi] (fractions of L from the mid-plane) outside the circumferential
    grooves of the packed table ``cg``."""
    covered = 0.0
    for k in range(cg.shape[0]):
        ov = min(hi, cg[k, CG_Z] + 0.5 * cg[k, CG_W]) - max(lo, cg[k, CG_Z] - 0.5 * cg[k, CG_W])
        if ov > 0.0:
            covered += ov
    return max(0.0, 1.0 - covered / (hi - lo))


@njit(cache=True)
def integrate(P, G, H, mask, AE, AN, CE, TA, TB, cos_t, sin_t, zeta, cg, R, L, c, mu, p_cav, w_in, w_out,
              h_floor, full_film_shear, c_sigma, c_ke, c_mu, out):
    """Write FX, FY, MX, MY, T_INNER, T_OUTER, Q_SIDE, Q_IN, P_MAX(+location), H_MIN(+location),
    CAV_FRAC, CONTACT, F_CONTACT into ``out``; P is (p - p_cav) / (mu (R/c)^2); ``cg`` the packed
    circumferential grooves (no Couette shear in them)."""
    n_z, n = P.shape
    dphi = TWO_PI / n
    psc = mu * (R / c) ** 2
    long_b = n_z == 1
    dz = 0.0 if long_b else 2.0 / (n_z - 1)
    fx = 0.0
    fy = 0.0
    mx = 0.0
    my = 0.0
    shear = 0.0  # int g / h dA  (m)
    press = 0.0  # int h dp/dtheta dtheta dz  (N)
    a_free = 0.0
    a_cav = 0.0
    h_cut = h_floor * c
    for j in range(n_z):
        wz = L if long_b else 0.5 * L * dz * (0.5 if (j == 0 or j == n_z - 1) else 1.0)
        z = 0.5 * L * zeta[j]
        da = R * dphi * wz
        sx, sy, sg, sp = _row_sums(P[j], G[j], H[j], cos_t, sin_t, psc, p_cav, c, h_cut, full_film_shear)
        fx -= sx * da
        fy -= sy * da
        mx += z * sy * da
        my -= z * sx * da
        if cg.shape[0] > 0:  # the row's axial cell, clipped to the film
            half = 0.5 if long_b else 0.25 * dz
            sg *= land_fraction(cg, max(0.5 * zeta[j] - half, -0.5), min(0.5 * zeta[j] + half, 0.5))
        shear += sg * da
        press += psc * c * sp * 0.5 * wz
        nf, nc = _row_free(P[j], mask[j])
        a_free += nf * da
        a_cav += nc * da
    # extremes
    pmax = -1e300
    ipm = 0
    jpm = 0
    hmin = 1e300
    ihm = 0
    for j in range(n_z):
        for i in range(n):
            if P[j, i] > pmax:
                pmax = P[j, i]
                ipm = i
                jpm = j
            if H[j, i] < hmin:
                hmin = H[j, i]
                ihm = i
    pmax = psc * pmax + p_cav
    hmin *= c
    # asperity contact only where h < LAMBDA_CONTACT sigma (none in a working film)
    fcx = 0.0
    fcy = 0.0
    fcn = 0.0
    if c_sigma > 0.0 and hmin < LAMBDA_CONTACT * c_sigma:
        for j in range(n_z):
            wz = L if long_b else 0.5 * L * dz * (0.5 if (j == 0 or j == n_z - 1) else 1.0)
            z = 0.5 * L * zeta[j]
            da = R * dphi * wz
            for i in range(n):
                pa = asperity_pressure(c * H[j, i], c_sigma, c_ke)
                if pa > 0.0:
                    dfx = -pa * cos_t[i] * da
                    dfy = -pa * sin_t[i] * da
                    fcx += dfx
                    fcy += dfy
                    fcn += pa * da
                    fx += dfx
                    fy += dfy
                    mx -= z * dfy
                    my += z * dfx
    # fluxes (m^3/s): q = (c R / 12) dphi * width * [CE g_up - AE dP]  (theta faces),
    #                 q = (c R / 12) dphi * (L/2) dz * [-AN dP]           (Z faces)
    k = c * R * dphi / 12.0  # P carries the pressure scale mu (R/c)^2, so fluxes need only c R
    q_side = 0.0
    q_in = 0.0
    # only faces at a supply feature carry supply flow: rows without one need only their end faces
    sup = np.zeros(n_z + 1, dtype=np.bool_)
    for j in range(n_z):
        for i in range(n):
            if mask[j, i] == SUPPLY:
                sup[j] = True
                break
    for j in range(n_z):
        wz = L if long_b else 0.5 * L * dz * (0.5 if (j == 0 or j == n_z - 1) else 1.0)
        z_faces = not long_b and j < n_z - 1 and (j == 0 or j + 1 == n_z - 1 or sup[j] or sup[j + 1])
        if not (sup[j] or z_faces):
            continue
        for i in range(n):
            ie = i + 1 if i < n - 1 else 0
            me = mask[j, i]
            mn = mask[j, ie]
            if sup[j] and (me == SUPPLY) != (mn == SUPPLY) and me != END and mn != END:
                ce = CE[j, i]
                gup = G[j, i] if ce > 0.0 else G[j, ie]
                q = k * wz * (ce * gup - AE[j, i] * (P[j, ie] - P[j, i]))  # flux towards +theta
                q_in += q if me == SUPPLY else -q
            if z_faces:
                ms = mask[j + 1, i]
                if (j == 0 and ms == SUPPLY) or (j + 1 == n_z - 1 and me == SUPPLY):
                    continue  # supply feature reaching the film end: inside the supply
                q = k * 0.5 * L * dz * (-AN[j, i] * (P[j + 1, i] - P[j, i]))  # towards +Z
                if j == 0:
                    q_side -= q
                elif j + 1 == n_z - 1:
                    q_side += q
                elif (me == SUPPLY) != (ms == SUPPLY):
                    q_in += q if me == SUPPLY else -q
    # The end nodes sit at ambient pressure but their half cells are film too: what leaves through
    # the film end is the face flux plus the Couette flux gathered in the end strip minus its
    # storage.  The strip's fill ratio is that of the adjacent row (set by the caller), so a strip
    # in a cavitated zone carries streamers and neither gains nor loses oil there; a strip cell next
    # to a supply node belongs to that supply (its balance is supply inflow).  This makes the leakage
    # second-order accurate and keeps the discrete mass balance exact.
    if not long_b:
        ws_ = k * 0.5 * L * 0.5 * dz
        for j in (0, n_z - 1):
            jn = 1 if j == 0 else n_z - 2
            for i in range(n):
                ie = i + 1 if i < n - 1 else 0
                iw = i - 1 if i > 0 else n - 1
                cw = CE[j, iw]
                ce = CE[j, i]
                f_in = cw * (G[j, iw] if cw > 0.0 else G[j, i])
                f_out = ce * (G[j, i] if ce > 0.0 else G[j, ie])
                bal = ws_ * (f_in - f_out - (TA[j, i] * G[j, i] + TB[j, i]))
                if mask[jn, i] == SUPPLY:
                    q_in -= bal
                else:
                    q_side += bal
    t_shear = mu * R * R * (w_out - w_in) * shear  # R * mu * (U_out - U_in) * int g/h dA
    t_press = -0.5 * R * press
    t_asp = asperity_torque(c_mu, fcn, R, w_in, w_out)
    out[o.FX] = fx
    out[o.FY] = fy
    out[o.MX] = mx
    out[o.MY] = my
    out[o.T_INNER] = t_shear + t_press + t_asp
    out[o.T_OUTER] = -t_shear + t_press - t_asp
    out[o.Q_SIDE] = q_side
    out[o.Q_IN] = q_in
    out[o.P_MAX] = pmax
    out[o.PHI_PMAX] = wrap_angle(ipm * dphi)
    out[o.Z_PMAX] = 0.5 * L * zeta[jpm]
    out[o.H_MIN] = hmin
    out[o.PHI_HMIN] = wrap_angle(ihm * dphi)
    out[o.CAV_FRAC] = a_cav / a_free if a_free > 0.0 else 0.0
    out[o.F_CONTACT] = math.hypot(fcx, fcy)
    out[o.CONTACT] = 1.0 if (fcn > 0.0 or hmin <= h_floor * c) else 0.0
