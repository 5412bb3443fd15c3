"""A central circumferential supply groove in the fast films (short bearing, tables): two lands.

The groove holds the supply pressure all round, so the hydrodynamic pressure vanishes at both edges of
each land as at the film ends: a grooved film of length L and groove width w is two films of length
L_land = (L − w)/2 side by side, with the same kinematics (no tilt in these models). Forces, torques,
friction power, side flow and contact force add; pressures, eccentricity and thickness are each land's.
The groove edge holds the supply pressure: the short film superposes it before its cavitation condition
(``short.pack_short(edge_feed=True)``); the tables, solved without supply, get the same change from the
short-bearing solution of the land added (``short.supply_effect``; the lands of a grooved film are short,
L_land/D ≈ 0.26 in tc-ffrb, where the short solution is within a few per cent of the finite one). The
supply also fills the tables' cavitated zone, which carries less Couette shear: their shear deficit below
the full film is kept in the proportion of the fed land's cavitated fraction to the tables' own (none at
0.5 MPa in tc-ffrb's outer film). Power of the fed table lands against the 121×81 Reynolds film at
ε 0.05 / 0.23 / 0.46 / 0.7: 0.5 MPa −0.0 / −0.0 / −0.0 / −1.4 % (−2.2 / −8.7 / −14.7 / −18.3 % with the
unfed shear), 0.05 MPa −0.0 / −0.1 / −2.9 / −3.0 %.
Measured at the tc-ffrb outer film (ε 0.23, 0.5 MPa, 121×81 and 241×161 Reynolds grids converged to
0.1 %): the short fed lands carry 2.2 % more than the direct Reynolds film, the unfed ones 2.1 % more.
The supply's axial Poiseuille flow from the groove edge to the film end (no net force) is added by the
caller with the wetted length 2 L_land (``feed_length``). The direct Reynolds film solves the groove as a
pressure boundary itself and is called unchanged.
"""

import math

from numba import njit

from turbobearing.film import outputs as o
from turbobearing.film.contact import C_MU, asperity_torque
from turbobearing.film.database_combined import H_CONTACT, H_EPS_CLAMP, H_FULL_SHEAR
from turbobearing.film.dispatch import DATABASE, DIRECT, film_kernel
from turbobearing.film.kinematics import TWO_PI
from turbobearing.film.short import supply_effect

_EXTENSIVE = (o.FX, o.FY, o.T_INNER, o.T_OUTER, o.Q_SIDE, o.Q_IN, o.POWER, o.F_CONTACT, o.MX, o.MY)


@njit(cache=True)
def land_length(L, groove_fraction):
    """Length of one land of a film of length L with a central groove of width groove_fraction · L."""
    return 0.5 * L * (1.0 - groove_fraction)


@njit(cache=True)
def feed_length(L, groove_fraction):
    """Length the supply flow crosses in ``short.feed_line_flow`` (both halves): L − w (L without a groove)."""
    return L * (1.0 - groove_fraction)


@njit(cache=True)
def grooved_film(model, groove_fraction, ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out):
    """``film_kernel`` of ``model`` for a film whose central circumferential groove takes ``groove_fraction``
    of its length (0: no groove); see the module docstring."""
    if model == DIRECT or groove_fraction <= 0.0:
        film_kernel(model, ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out)
        return
    l_land = land_length(L, groove_fraction)
    film_kernel(model, ex, ey, vex, vey, w_in, w_out, D, l_land, c, mu, p_s, prm, ws, out)
    if model == DATABASE and p_s > 0.0:
        dfx, dfy, dft, pmax, cav = supply_effect(ex, ey, vex, vey, w_in, w_out, D, l_land, c, mu, p_s, 0.999)
        eps_true = out[o.EPS]  # the table's own line_of_centres at these kinematics
        eps = min(eps_true, 0.999)
        dt = -0.5 * c * eps * dft  # pressure torque on each member
        ds = 0.0  # shear torque on the inner member, the outer one takes -ds
        if prm[H_FULL_SHEAR] == 0.0 and out[o.CAV_FRAC] > 0.0:
            R = 0.5 * D
            e_tab = min(eps_true, prm[H_EPS_CLAMP])
            t_full = mu * (w_out - w_in) * R**3 * l_land / c * TWO_PI / math.sqrt(1.0 - e_tab * e_tab)
            t_tab = 0.5 * (out[o.T_INNER] - out[o.T_OUTER]) - asperity_torque(
                prm[H_CONTACT + C_MU], out[o.F_CONTACT], R, w_in, w_out)
            ds = (t_full - t_tab) * (1.0 - min(cav / out[o.CAV_FRAC], 1.0))  # a supply only fills
        out[o.FX] += dfx
        out[o.FY] += dfy
        out[o.T_INNER] += dt + ds
        out[o.T_OUTER] += dt - ds
        out[o.POWER] -= dt * (w_in + w_out) + ds * (w_in - w_out) + dfx * vex + dfy * vey
        out[o.P_MAX] = max(out[o.P_MAX], pmax)
        out[o.CAV_FRAC] = min(out[o.CAV_FRAC], cav)
    for k in _EXTENSIVE:
        out[k] *= 2.0
    # one of the two mirror-image peaks, measured from the film mid-plane
    out[o.Z_PMAX] = 0.5 * (groove_fraction * L + l_land) + out[o.Z_PMAX]
