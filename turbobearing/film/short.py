"""Short-bearing (Ocvirk) film in closed form with the pi-film (Guembel) cavitation condition or a full film.

For L/D -> 0 the axial pressure flow dominates and the Reynolds equation in the line-of-centres
frame integrates in z:

    p(phi, z) = (6 mu / h^3) (L^2/4 - z^2) c (a sin phi - b cos phi),
    a = eps (w_in + w_out - 2 psi_dot) / 2,   b = eps_dot,   h = c (1 + eps cos phi).

Guembel's condition keeps only p > 0, i.e. the half film phi in (phi0, phi0 + pi) with
phi0 = atan2(b, a).  Forces, side flow and the pressure part of the friction torque follow from
integrals of sin/cos over (1 + eps cos phi)^3 across that half film; their antiderivatives are used
in closed form (Sommerfeld substitution), with a Gauss–Legendre rule for eps < 0.02 where the closed
forms lose digits to cancellation.  The classical Ocvirk results (steady load, pi-film) are
recovered exactly: F_r = -mu R w L^3 eps^2 / (c^2 (1-eps^2)^2), F_t = pi mu R w L^3 eps /
(4 c^2 (1-eps^2)^1.5).

``full_film=True`` keeps the whole pressure field, negative part included (the 2pi film of a squeeze
film damper whose supply pressure or end seals keep the oil from cavitating): the integrals run over
(0, 2 pi), where sin cos / w^3 integrates to 0, sin^2 / w^3 to pi / (1-eps^2)^1.5 and cos^2 / w^3 to
pi (1 + 2 eps^2) / (1-eps^2)^2.5. Q_SIDE is then the outflow of the positive half (the negative half
draws as much oil in through the ends) and CAV_FRAC is 0.

Friction: Couette shear mu (U_out - U_in)/h over the full film and ``cav_shear`` times it over the
cavitated half (1 = clearance still full of oil, the classical assumption; 0 = no shear in the
cavitated half), plus the pressure part -(e/2) F_t acting on each member (seed 000 Eq. 18).
Supply: with ``feed=True`` the oil is fed by a mid-plane line at p_s; its axial Poiseuille flow is
added to Q_SIDE/Q_IN (it carries no net force).  Otherwise p_s is ignored.

Kernel (same signature as every film kernel, see ``turbobearing.film``)::

    short_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out)

``prm = pack_short(...)``; ``ws`` is unused (pass ``np.empty(0)``).
"""

import math

import numpy as np
from numba import njit

from turbobearing.errors import check_range
from turbobearing.film import outputs as o
from turbobearing.film.contact import C_KE, C_MU, C_SIGMA, N_CONTACT, asperity_torque, circle_contact_force, pack_contact
from turbobearing.film.kinematics import TWO_PI, line_of_centres, rt_to_xy
from turbobearing.film.lumped_outputs import write_lumped_outputs

# Packed parameters of the short-bearing kernel.
S_EPS_MAX, S_CAV_SHEAR, S_FEED, S_CONTACT = 0, 1, 2, 3
S_FULL = S_CONTACT + N_CONTACT  # 1: full (2 pi) film, 0: pi-film
N_SHORT = S_FULL + 1

EPS_CLOSED_FORM = 0.02  # below: Gauss–Legendre (cancellation of the closed forms ~ 1e-16 / eps^2)
_GL_X, _GL_W = np.polynomial.legendre.leggauss(20)


def pack_short(eps_max=0.999, cav_shear=1.0, feed=False, contact=None, full_film=False):
    """Packed parameter array for ``short_film``.

    eps_max: hydrodynamics is evaluated at min(eps, eps_max) (the CONTACT flag is raised above);
    cav_shear: fraction of full-film shear carried by the cavitated half film, in [0, 1];
    feed: mid-plane supply line at p_s (adds its Poiseuille flow); contact: ``pack_contact(...)``;
    full_film: keep the negative pressures (2 pi film) instead of the pi-film.
    """
    prm = np.zeros(N_SHORT)
    prm[S_EPS_MAX] = check_range("eps_max", eps_max, 0.0, 1.0, lo_inclusive=False, hi_inclusive=False)
    prm[S_CAV_SHEAR] = check_range("cav_shear", cav_shear, 0.0, 1.0)
    prm[S_FEED] = 1.0 if feed else 0.0
    prm[S_CONTACT:S_FULL] = pack_contact() if contact is None else contact
    prm[S_FULL] = 1.0 if full_film else 0.0
    return prm


@njit(cache=True)
def _antiderivatives(eps, phi):
    """Antiderivatives at phi of sin cos / w^3, cos^2 / w^3, sin^2 / w^3 and 1 / w, w = 1 + eps cos."""
    s = math.sin(phi)
    cph = math.cos(phi)
    w = 1.0 + eps * cph
    q = 1.0 - eps * eps
    beta = eps / (1.0 + math.sqrt(q))
    chi = phi - 2.0 * math.atan(beta * s / (1.0 + beta * cph))  # continuous Sommerfeld angle
    j1 = chi / math.sqrt(q)
    j2 = (j1 - eps * s / w) / q
    j3 = (-j1 + 3.0 * j2 - eps * s / (w * w)) / (2.0 * q)
    i_sc = -cph * cph / (2.0 * w * w)
    i_cc = (j1 - 2.0 * j2 + j3) / (eps * eps)
    i_ss = j3 - i_cc
    return i_sc, i_cc, i_ss, j1


@njit(cache=True)
def half_film_integrals(eps, a):
    """Integrals over (a, a + pi) of sin cos / w^3, cos^2 / w^3, sin^2 / w^3 and 1 / w."""
    if eps >= EPS_CLOSED_FORM:
        s1, c1, q1, j1 = _antiderivatives(eps, a + math.pi)
        s0, c0, q0, j0 = _antiderivatives(eps, a)
        return s1 - s0, c1 - c0, q1 - q0, j1 - j0
    i_sc = 0.0
    i_cc = 0.0
    i_ss = 0.0
    j = 0.0
    for k in range(_GL_X.size):
        phi = a + 0.5 * math.pi * (_GL_X[k] + 1.0)
        s = math.sin(phi)
        cph = math.cos(phi)
        w = 1.0 + eps * cph
        g = 0.5 * math.pi * _GL_W[k] / (w * w * w)
        i_sc += g * s * cph
        i_cc += g * cph * cph
        i_ss += g * s * s
        j += 0.5 * math.pi * _GL_W[k] / w
    return i_sc, i_cc, i_ss, j


@njit(cache=True)
def _peak_angle(eps, phi0):
    """Angle in (phi0, phi0 + pi) maximising sin(phi - phi0) / (1 + eps cos phi)^3.

    Root of d/dphi ln(...) = cot(phi - phi0) + 3 eps sin(phi) / (1 + eps cos phi), which falls from
    +inf to -inf across the interval with a single root: Newton safeguarded by bisection.
    """
    lo = phi0
    hi = phi0 + math.pi
    x = phi0 + 0.5 * math.pi
    for _ in range(80):
        d = x - phi0
        sd = math.sin(d)
        s = math.sin(x)
        cx = math.cos(x)
        w = 1.0 + eps * cx
        f = math.cos(d) / sd + 3.0 * eps * s / w
        if f > 0.0:
            lo = x
        else:
            hi = x
        fp = -1.0 / (sd * sd) + 3.0 * eps * (cx + eps) / (w * w)
        xn = x - f / fp
        if abs(xn - x) < 1e-13:
            return xn
        if not (lo < xn < hi):
            xn = 0.5 * (lo + hi)
        x = xn
    return x


@njit(cache=True, nogil=True)
def feed_line_flow(R, L, c, mu, p_s, eps):
    """Axial Poiseuille flow (m³/s) out of both ends of a film fed at p_s along its mid-plane:
    ∮ h³ p_s / (6 μ L/2) R dθ with h = c (1 + ε cos θ), i.e. 2π R c³ p_s (1 + 1.5 ε²) / (3 μ L)."""
    return R * c**3 * p_s / (3.0 * mu * L) * TWO_PI * (1.0 + 1.5 * eps * eps)


@njit(cache=True, nogil=True)
def short_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out):
    """Ocvirk short-bearing film; see the module docstring.  Writes ``out[0:N_OUT]``."""
    R = 0.5 * D
    eps_true, cp, sp, eps_dot, eps_psi_dot = line_of_centres(ex, ey, vex, vey, c)
    eps = min(eps_true, prm[S_EPS_MAX])
    clamped = eps_true > prm[S_EPS_MAX]
    a = 0.5 * (w_in + w_out) * eps - eps_psi_dot  # eps * omega_e / 2
    b = eps_dot
    amp = math.hypot(a, b)
    kf = mu * R * L**3 / (c * c)
    full = prm[S_FULL] > 0.0
    if amp > 0.0:
        phi0 = math.atan2(b, a)
        j_total = TWO_PI / math.sqrt(1.0 - eps * eps)
        if full:
            q = 1.0 - eps * eps
            i_sc = 0.0
            i_ss = math.pi / (q * math.sqrt(q))
            i_cc = math.pi * (1.0 + 2.0 * eps * eps) / (q * q * math.sqrt(q))
            j_shear = j_total
        else:
            i_sc, i_cc, i_ss, j_full = half_film_integrals(eps, phi0)
            j_shear = j_full + prm[S_CAV_SHEAR] * (j_total - j_full)
        fr = kf * (a * i_sc - b * i_cc)
        ft = kf * (a * i_ss - b * i_sc)
        phi_pk = _peak_angle(eps, phi0)
        wpk = 1.0 + eps * math.cos(phi_pk)
        pmax = 1.5 * mu * L * L / (c * c) * amp * math.sin(phi_pk - phi0) / (wpk * wpk * wpk)
        q_side = 2.0 * L * R * c * amp
        cav = 0.0 if full else 0.5
    else:
        fr = 0.0
        ft = 0.0
        j_shear = TWO_PI / math.sqrt(1.0 - eps * eps)
        phi_pk = 0.0
        pmax = 0.0
        q_side = 0.0
        cav = 0.0
    if prm[S_FEED] > 0.0 and p_s > 0.0:
        q_side += feed_line_flow(R, L, c, mu, p_s, eps)
        pmax += p_s
    # Asperity contact acts along the line of centres, away from h_min, with the actual eps.
    fc = circle_contact_force(eps_true, c, R, L, prm[S_CONTACT + C_SIGMA], prm[S_CONTACT + C_KE])
    fr -= fc
    fx, fy = rt_to_xy(fr, ft, cp, sp)
    t_shear = mu * R**3 * L * (w_out - w_in) / c * j_shear
    t_press = -0.5 * c * eps * ft
    t_asp = asperity_torque(prm[S_CONTACT + C_MU], fc, R, w_in, w_out)
    write_lumped_outputs(out, fx, fy, t_shear, t_press, t_asp, q_side, pmax, phi_pk, 0.0, c, eps_true,
                         math.atan2(sp, cp), w_in, w_out, vex, vey, cav, 1.0 if (clamped or fc > 0.0) else 0.0, fc,
                         2.0 * a / eps if eps > 1e-12 else w_in + w_out)
