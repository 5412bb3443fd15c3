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

Cavitation onset at creeping speeds: Gümbel's condition makes the force a non-smooth function of (a, b)
at a = b = 0 (full squeeze damping approaching, almost none separating: 16 times less at ε = 0.5, 38 000
at 0.97). A whirling film passes through that point; a film whose surfaces creep sits on it, the wedge
too weak to move it off, and a W-method's steps collapse to nanoseconds there (issue 13). Where the
surfaces creep the π-film therefore keeps the negative half of the full-film pressure with the weight

    w = exp(−x²),   x² = [ (a² + b²)/ε² + (w_in² + w_out²)/2 ] / ω_c²,

p = p⁺ − w p⁻: forces, shear and cavitated fraction are the blend (1 − w) π-film + w 2π-film (the positive
half, hence p_max and Q_SIDE, is unchanged). Slowly driven between slowly turning surfaces the oil holds
tension; it cavitates once the film is driven (ω_e/2 for the wedge, ε̇/ε for the squeeze) or its surfaces
turn faster than ω_c. The blend is smooth (C² at a = b = 0, C^∞ elsewhere) and w = 1 at rest, where it
removes the kink. ``cavitation_onset`` = ω_c (1/s, default ``CAVITATION_ONSET``); w < 4e-18 (0 in the
code: the sharp Gümbel π-film bit for bit) wherever x² > 40, e.g. for ω_c = 10 1/s wherever the surfaces
turn at an rms speed above 600 rpm, so at every speed of a turbocharger's operation and of its whirls;
``cavitation_onset = 0`` is the sharp condition at every speed.

``full_film=True`` keeps the whole pressure field, negative part included (the 2pi film of a squeeze
film damper whose supply pressure or end seals keep the oil from cavitating): the integrals run over
(0, 2 pi), where sin cos / w^3 integrates to 0, sin^2 / w^3 to pi / (1-eps^2)^1.5 and cos^2 / w^3 to
pi (1 + 2 eps^2) / (1-eps^2)^2.5. Q_SIDE is then the outflow of the positive half (the negative half
draws as much oil in through the ends) and CAV_FRAC is 0.

Friction: Couette shear mu (U_out - U_in)/h over the full film and ``cav_shear`` times it over the
cavitated half (1 = clearance still full of oil, the classical assumption; 0 = no shear in the
cavitated half), plus the pressure part -(e/2) F_t acting on each member (seed 000 Eq. 18).
Supply: with ``feed=True`` the oil is fed by a mid-plane line at p_s; its axial Poiseuille flow is
added to Q_SIDE/Q_IN (it carries no net force).  With ``edge_feed=True`` the film is one land of a
grooved film (``film.lands``), held at p_s along one edge: the supply field p_s (1 − ζ) (ζ = 0 at the
groove, 1 at the film end) is superposed on the short-bearing field K ζ (1 − ζ) before the Gümbel
truncation, p = max(0, (1 − ζ)(K ζ + p_s)), so the supply keeps part of the diverging film full
(a well-fed land carries up to twice the π-film force).  Its axial integral has a closed form in each
direction φ; the circumferential integral is a midpoint rule of ``N_FED`` points.  Otherwise p_s is
ignored.

Kernel (same signature as every film kernel, see ``turbobearing.film``)::

    short_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out)

``prm = pack_short(...)``; ``ws`` is unused (pass ``np.empty(0)``).
"""

import math

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError, check_range
from turbobearing.film import outputs as o
from turbobearing.film.contact import C_KE, C_MU, C_SIGMA, N_CONTACT, asperity_torque, circle_contact_force, pack_contact
from turbobearing.film.kinematics import TWO_PI, line_of_centres, rt_to_xy
from turbobearing.film.lumped_outputs import write_lumped_outputs

# Packed parameters of the short-bearing kernel.
S_EPS_MAX, S_CAV_SHEAR, S_FEED, S_EDGE_FEED, S_CONTACT = 0, 1, 2, 3, 4
S_FULL = S_CONTACT + N_CONTACT  # 1: full (2 pi) film, 0: pi-film
S_CAV_ONSET = S_FULL + 1  # omega_c (1/s) of the cavitation onset (module docstring)
N_SHORT = S_CAV_ONSET + 1
N_FED = 192  # midpoint nodes around a fed land (force error ~1e-5, measured against 4x the nodes)

CAVITATION_ONSET = 10.0  # 1/s: omega_c of the cavitation onset (module docstring)
_ONSET_X2_MAX = 40.0  # exp(-40) = 4e-18: beyond, the pi-film to rounding
EPS_CLOSED_FORM = 0.02  # below: Gauss–Legendre (cancellation of the closed forms ~ 1e-16 / eps^2)
_GL_X, _GL_W = np.polynomial.legendre.leggauss(20)


def pack_short(eps_max=0.999, cav_shear=1.0, feed=False, edge_feed=False, contact=None, full_film=False,
               cavitation_onset=CAVITATION_ONSET):
    """Packed parameter array for ``short_film``.

    eps_max: hydrodynamics is evaluated at min(eps, eps_max) (the CONTACT flag is raised above);
    cav_shear: fraction of full-film shear carried by the cavitated half film, in [0, 1];
    feed: mid-plane supply line at p_s (adds its Poiseuille flow); edge_feed: the film is a land held at
    p_s along one edge (superposed before the cavitation condition); contact: ``pack_contact(...)``;
    full_film: keep the negative pressures (2 pi film) instead of the pi-film; cavitation_onset: omega_c
    (1/s): a pi-film driven and turning slower holds tension (module docstring; 0: the sharp Guembel
    condition at every speed).
    """
    if feed and edge_feed:
        raise ParameterError("pack_short: feed (mid-plane line) and edge_feed (a land's groove edge) exclude each other")
    prm = np.zeros(N_SHORT)
    prm[S_EPS_MAX] = check_range("eps_max", eps_max, 0.0, 1.0, lo_inclusive=False, hi_inclusive=False)
    prm[S_CAV_SHEAR] = check_range("cav_shear", cav_shear, 0.0, 1.0)
    prm[S_FEED] = 1.0 if feed else 0.0
    prm[S_EDGE_FEED] = 1.0 if edge_feed else 0.0
    prm[S_CONTACT:S_FULL] = pack_contact() if contact is None else contact
    prm[S_FULL] = 1.0 if full_film else 0.0
    prm[S_CAV_ONSET] = check_range("cavitation_onset", cavitation_onset, 0.0, 1.0e4, unit=" 1/s")
    return prm


@njit(cache=True, nogil=True)
def tension_weight(amp, eps, w_in, w_out, onset):
    """Weight w = exp(-x^2) of the full film's negative half kept by the pi-film at creeping speeds,
    x^2 = ((amp / eps)^2 + (w_in^2 + w_out^2) / 2) / onset^2 (module docstring); 0 beyond exp(-40)."""
    lim = _ONSET_X2_MAX * onset * onset
    spin2 = 0.5 * (w_in * w_in + w_out * w_out)
    if spin2 >= lim or amp * amp >= lim * eps * eps:
        return 0.0
    x2 = ((amp / eps) ** 2 + spin2) / (onset * onset)
    return math.exp(-x2) if x2 < _ONSET_X2_MAX else 0.0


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
def fed_land(eps, a, b, L, c, mu, p_s):
    """(∫ p cos φ, ∫ p sin φ) dφ dz per unit radius, p_max, its angle φ and the cavitated area fraction of
    a land of length L held at p_s along one edge; φ from h_max, p as in the module docstring."""
    k0 = 6.0 * mu * L * L / (c * c)
    fr = 0.0
    ft = 0.0
    pmax = p_s
    phi_pk = 0.0
    cav = 0.0
    dphi = TWO_PI / N_FED
    for k in range(N_FED):
        phi = (k + 0.5) * dphi
        s = math.sin(phi)
        cph = math.cos(phi)
        w = 1.0 + eps * cph
        kk = k0 * (a * s - b * cph) / (w * w * w)
        if kk >= -p_s:  # full film across the land
            i_z = kk / 6.0 + 0.5 * p_s
            if kk > p_s:  # interior peak of (1 - z)(K z + p_s)
                pk = (kk + p_s) ** 2 / (4.0 * kk)
                if pk > pmax:
                    pmax = pk
                    phi_pk = phi
        else:  # cavitated beyond z_c = p_s / |K|
            zc = p_s / -kk
            i_z = p_s * zc - 0.5 * (p_s - kk) * zc * zc - kk * zc * zc * zc / 3.0
            cav += 1.0 - zc
        fr += i_z * cph
        ft += i_z * s
    return fr * L * dphi, ft * L * dphi, pmax, phi_pk, cav / N_FED


@njit(cache=True, nogil=True)
def supply_effect(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, eps_max):
    """Change of the force (fx, fy; N) and of the tangential force (N) of a short land when it is held at
    p_s along one edge instead of at 0 (``fed_land`` minus the π-film), with p_max and the cavitated
    fraction of the fed land: the supply's effect on the cavitated film, for films that carry none."""
    R = 0.5 * D
    eps_true, cp, sp, eps_dot, eps_psi_dot = line_of_centres(ex, ey, vex, vey, c)
    eps = min(eps_true, eps_max)
    a = 0.5 * (w_in + w_out) * eps - eps_psi_dot
    b = eps_dot
    fr1, ft1, pmax, _, cav = fed_land(eps, a, b, L, c, mu, p_s)
    fr0 = 0.0
    ft0 = 0.0
    if math.hypot(a, b) > 0.0:
        i_sc, i_cc, i_ss, _ = half_film_integrals(eps, math.atan2(b, a))
        kf = mu * R * L**3 / (c * c)
        fr0 = kf * (a * i_sc - b * i_cc)
        ft0 = kf * (a * i_ss - b * i_sc)
    dfr = R * fr1 - fr0
    dft = R * ft1 - ft0
    dfx, dfy = rt_to_xy(dfr, dft, cp, sp)
    return dfx, dfy, dft, pmax, cav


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
    fed = prm[S_EDGE_FEED] > 0.0 and p_s > 0.0 and not full  # a full film carries no net supply force
    if fed:
        fr, ft, pmax, phi_pk, cav = fed_land(eps, a, b, L, c, mu, p_s)
        fr *= R
        ft *= R
        q_side = 2.0 * L * R * c * amp
        # shear: the full film where the land stays full, the classical half film otherwise
        j_total = TWO_PI / math.sqrt(1.0 - eps * eps)
        j_shear = j_total * (1.0 - cav * (1.0 - prm[S_CAV_SHEAR]))
    elif amp > 0.0:
        phi0 = math.atan2(b, a)
        j_total = TWO_PI / math.sqrt(1.0 - eps * eps)
        w_t = 1.0 if full else tension_weight(amp, eps, w_in, w_out, prm[S_CAV_ONSET])
        i_sc = 0.0
        i_cc = 0.0
        i_ss = 0.0
        j_shear = 0.0
        if w_t > 0.0:  # the full film's integrals
            q = 1.0 - eps * eps
            i_ss = w_t * math.pi / (q * math.sqrt(q))
            i_cc = w_t * math.pi * (1.0 + 2.0 * eps * eps) / (q * q * math.sqrt(q))
            j_shear = w_t * j_total
        if w_t < 1.0:  # the pi-film's
            h_sc, h_cc, h_ss, j_full = half_film_integrals(eps, phi0)
            i_sc += (1.0 - w_t) * h_sc
            i_cc += (1.0 - w_t) * h_cc
            i_ss += (1.0 - w_t) * h_ss
            j_shear += (1.0 - w_t) * (j_full + prm[S_CAV_SHEAR] * (j_total - j_full))
        fr = kf * (a * i_sc - b * i_cc)
        ft = kf * (a * i_ss - b * i_sc)
        phi_pk = _peak_angle(eps, phi0)
        wpk = 1.0 + eps * math.cos(phi_pk)
        pmax = 1.5 * mu * L * L / (c * c) * amp * math.sin(phi_pk - phi0) / (wpk * wpk * wpk)
        q_side = 2.0 * L * R * c * amp
        cav = 0.5 * (1.0 - w_t)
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
