"""Integrated results of a Reynolds solution: forces, moments, friction torques, flows, extremes.

Forces (seed 000 Eqs. 13-16 before non-dimensionalisation): F = -int p n dA on the inner member,
n = (cos theta, sin theta).  Friction (seed 000 Eq. 18, seed 003 Eq. 7): the wall shear of the
Couette-Poiseuille profile,

    inner wall:  tau = g mu (U_out - U_in) / h - (h/2) dp/dx
    outer wall:  tau = g mu (U_in - U_out) / h - (h/2) dp/dx,

times R integrated over the film, g the fill ratio (cavitated zones carry only their oil streamers;
``full_film_shear`` treats the clearance as filled, the convention of Raimondi & Boyd).  Flows are
the discrete face fluxes of the finite-volume scheme, so they balance exactly with the solution:
side leakage out of the film ends (face flux plus the balance of the end half cells), supply inflow
out of the supply nodes.  The film volume of free and end cells therefore changes exactly by
Q_IN - Q_SIDE (transient mass-conserving model).
"""

import math

from numba import njit

from turbobearing.film import outputs as o
from turbobearing.film.contact import asperity_pressure, asperity_torque
from turbobearing.film.kinematics import TWO_PI, wrap_angle
from turbobearing.film.thickness import END, FREE, SUPPLY


@njit(cache=True)
def integrate(P, G, H, mask, AE, AN, CE, TA, TB, cos_t, sin_t, zeta, R, L, c, mu, p_cav, w_in, w_out,
              h_floor, full_film_shear, c_sigma, c_ke, c_mu, out):
    """Write FX, FY, MX, MY, T_INNER, T_OUTER, Q_SIDE, Q_IN, P_MAX(+location), H_MIN(+location),
    CAV_FRAC, CONTACT, F_CONTACT into ``out``; P is (p - p_cav) / (mu (R/c)^2)."""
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
    fcx = 0.0
    fcy = 0.0
    fcn = 0.0
    pmax = -1e300
    ipm = 0
    jpm = 0
    hmin = 1e300
    ihm = 0
    a_free = 0.0
    a_cav = 0.0
    for j in range(n_z):
        wz = L if long_b else 0.5 * L * dz * (0.5 if (j == 0 or j == n_z - 1) else 1.0)
        z = 0.5 * L * zeta[j]
        da = R * dphi * wz
        for i in range(n):
            p = psc * P[j, i] + p_cav
            h = c * H[j, i]
            dfx = -p * cos_t[i] * da
            dfy = -p * sin_t[i] * da
            pa = asperity_pressure(h, c_sigma, c_ke)
            if pa > 0.0:
                fcx -= pa * cos_t[i] * da
                fcy -= pa * sin_t[i] * da
                fcn += pa * da
                dfx -= pa * cos_t[i] * da
                dfy -= pa * sin_t[i] * da
            fx += dfx
            fy += dfy
            mx -= z * dfy
            my += z * dfx
            g = 1.0 if full_film_shear else G[j, i]
            shear += g / max(h, h_floor * c) * da
            ie = i + 1 if i < n - 1 else 0
            iw = i - 1 if i > 0 else n - 1
            press += h * psc * (P[j, ie] - P[j, iw]) / (2.0 * dphi) * dphi * wz
            if p > pmax:
                pmax = p
                ipm = i
                jpm = j
            if h < hmin:
                hmin = h
                ihm = i
            if mask[j, i] == FREE:
                a_free += da
                if P[j, i] <= 0.0:
                    a_cav += da
    # fluxes (m^3/s): q = (c R / 12) dphi * width * [CE g_up - AE dP]  (theta faces),
    #                 q = (c R / 12) dphi * (L/2) dz * [-AN dP]           (Z faces)
    k = c * R * dphi / 12.0  # P carries the pressure scale mu (R/c)^2, so fluxes need only c R
    q_side = 0.0
    q_in = 0.0
    for j in range(n_z):
        wz = L if long_b else 0.5 * L * dz * (0.5 if (j == 0 or j == n_z - 1) else 1.0)
        for i in range(n):
            ie = i + 1 if i < n - 1 else 0
            me = mask[j, i]
            mn = mask[j, ie]
            if (me == SUPPLY) != (mn == SUPPLY) and me != END and mn != END:
                ce = CE[j, i]
                gup = G[j, i] if ce > 0.0 else G[j, ie]
                q = k * wz * (ce * gup - AE[j, i] * (P[j, ie] - P[j, i]))  # flux towards +theta
                q_in += q if me == SUPPLY else -q
            if not long_b and j < n_z - 1:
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
