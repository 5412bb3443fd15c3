"""Ball–raceway contact laws: Hertz point contact, EHL film, EHL stiffness and damping, flash temperature.

One implementation of each law, compiled (scalar ``@njit`` functions the ball-bearing kernel calls) with
validated Python wrappers for scripts, tests and the command line (``hertz_point_contact``,
``ehl_film_thickness``; re-exported by ``turbobearing.bearings.ball``).

Conventions. Principal radii of the two bodies in the rolling (x) and transverse (y) directions; a
negative radius is a concave surface (a raceway groove). 1/Rx = 1/rx1 + 1/rx2, 1/Ry = 1/ry1 + 1/ry2,
R = (1/Rx + 1/Ry)⁻¹. The modulus is Hamrock's effective modulus E' = 2 / ((1 − ν1²)/E1 + (1 − ν2²)/E2)
(twice Johnson's contact modulus E*), in the Hertz and the EHL formulas alike.

Hertz (Hamrock–Brewe 1983 approximations of the elliptic integrals, for Ry ≥ Rx):
    k = a/b = 1.0339 (Ry/Rx)^0.6360,  Ē = 1.0003 + 0.5968 Rx/Ry,  F̄ = 1.5277 + 0.6023 ln(Ry/Rx),
    a = (6 k² Ē Q R / (π E'))^⅓ (transverse),  b = (6 Ē Q R / (π k E'))^⅓ (rolling direction),
    δ = F̄ (9/(2 Ē R) (Q / (π k E'))²)^⅓,  p_max = 3Q / (2π a b),  so Q = K δ^1.5 with
    K = π k E' (2 Ē R / (9 F̄³))^½.
Ē and F̄ stand for the complete elliptic integrals E(e), K(e) of the contact eccentricity
e² = 1 − 1/k²; the tests check them against the exact solution (scipy ``ellipe``/``ellipk``).

EHL film (Hamrock–Dowson 1977, isothermal, fully flooded), with U = η0 u/(E' Rx), G = α E',
W = Q/(E' Rx²), u the entrainment (mean surface) speed:
    h_c / Rx   = 2.69 U^0.67 G^0.53 W^−0.067 (1 − 0.61 e^(−0.73 k))   (seed 004 Eq. 1),
    h_min / Rx = 3.63 U^0.68 G^0.49 W^−0.073 (1 − e^(−0.68 k)).
Seed 004 prints the central-film coefficients under the name h_min; both are given here. The fits hold
for k ≥ 1 (entrainment along the minor axis, as in ball bearings). Seed 004 limits them to loads above
1 mN, since W → 0 has no finite film: below ``FILM_LOAD_FLOOR`` the load is taken as the floor.

EHL stiffness and damping. The film thickness falls with load, h ∝ Q^−0.067, so the film is a stiff
spring k_f = −dQ/dh = Q / (0.067 h_c) in series with the Hertz spring k_H = dQ/dδ = 1.5 Q/δ, and it needs
the inlet transit time τ = b/u (Wijnant's time scale, the Hertzian half-width over the mean speed) to
follow a load change: a Kelvin–Voigt film k_f ∥ k_f τ in series with k_H. Its low-frequency equivalent
is the contact stiffness k = k_H k_f / (k_H + k_f) and a parallel dashpot
    c = τ k_f k_H² / (k_H + k_f)²,
of a few N s/m per loaded ball contact (structural damping of hardened steel is lower still).
Wijnant's published curve fits of these two coefficients were not available to us; this is the same
mechanism (film compliance from the load dependence of the central film, relaxation over the inlet
time) written with the Hamrock–Dowson film, and it gives his limits: the dry Hertz stiffness at high
load, a softer contact and small damping at light load.

Flash temperature (seed 004 Eq. 2, after Olver): the mean temperature rise of the oil in the contact
for a frictional heat flux μ p̄ u_s conducted into a surface passing at u_e and across the film,
    ΔT = μ p̄ u_s [ (b / (π K_s ρ_s C_s u_e))^½ + h_c / (8 K_o) ],
with b the semi-axis in the rolling direction and p̄ = Q / (π a b).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError, check_range

FILM_LOAD_FLOOR = 1e-3  # N: seed 004's lower limit of the film-thickness fits


# --------------------------------------------------------------------------------------------- Hertz
@njit(cache=True)
def effective_modulus(e1, nu1, e2, nu2):
    """Hamrock's E' = 2 / ((1 − ν1²)/E1 + (1 − ν2²)/E2) (Pa)."""
    return 2.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2)


@njit(cache=True)
def hertz_constants(rx, ry, e_eff):
    """(k, Ē, F̄, R, K) of an elliptical contact with relative radii Rx (rolling) and Ry (transverse):
    ellipticity k = a/b (a along the larger radius), the elliptic-integral approximations, the
    curvature radius R and the load–deflection constant K of Q = K δ^1.5 (Hamrock–Brewe)."""
    ratio = ry / rx if ry >= rx else rx / ry
    k = 1.0339 * ratio**0.6360
    e_bar = 1.0003 + 0.5968 / ratio
    f_bar = 1.5277 + 0.6023 * math.log(ratio)
    r = 1.0 / (1.0 / rx + 1.0 / ry)
    stiff = math.pi * k * e_eff * math.sqrt(2.0 * e_bar * r / (9.0 * f_bar**3))
    return k, e_bar, f_bar, r, stiff


@njit(cache=True)
def hertz_semi_axes(load, k, e_bar, r, e_eff):
    """(a, b, p_max) of the contact ellipse under ``load`` (a ≥ b; p_max = 3Q/(2π a b))."""
    if load <= 0.0:
        return 0.0, 0.0, 0.0
    b = np.cbrt(6.0 * e_bar * load * r / (math.pi * e_eff * k))
    a = k * b
    return a, b, 3.0 * load / (2.0 * math.pi * a * b)


# ----------------------------------------------------------------------------------------------- EHL
@njit(cache=True)
def film_ellipticity(rx, ry):
    """Ellipticity k = 1.0339 (Ry/Rx)^0.636 of the EHL fits (Rx in the entrainment direction)."""
    return 1.0339 * (ry / rx) ** 0.6360


@njit(cache=True)
def film_constants(rx, k, eta0, alpha, e_eff):
    """(C_c, C_min) of the Hamrock–Dowson fits with speed and load factored out:
    h_c = C_c u^0.67 Q^−0.067, h_min = C_min u^0.68 Q^−0.073."""
    g = alpha * e_eff
    w_scale = e_eff * rx * rx
    v = eta0 / (e_eff * rx)
    c_c = 2.69 * rx * v**0.67 * g**0.53 * w_scale**0.067 * (1.0 - 0.61 * math.exp(-0.73 * k))
    c_m = 3.63 * rx * v**0.68 * g**0.49 * w_scale**0.073 * (1.0 - math.exp(-0.68 * k))
    return c_c, c_m


@njit(cache=True)
def film_thickness(load, u, c_c, c_m):
    """(h_c, h_min) at ``load`` and entrainment speed ``u`` from ``film_constants`` (load floored at
    FILM_LOAD_FLOOR; no film at u <= 0)."""
    if u <= 0.0:
        return 0.0, 0.0
    lq = math.log(load if load > FILM_LOAD_FLOOR else FILM_LOAD_FLOOR)
    lu = math.log(u)
    return c_c * math.exp(0.67 * lu - 0.067 * lq), c_m * math.exp(0.68 * lu - 0.073 * lq)


@njit(cache=True)
def ehl_stiffness_damping(load, delta, h_c, b, u):
    """(k, c) of a lubricated contact: Hertz spring in series with the film's Kelvin–Voigt element
    (module docstring); the dry Hertz stiffness where there is no film."""
    if load <= 0.0 or delta <= 0.0:
        return 0.0, 0.0
    k_h = 1.5 * load / delta
    if h_c <= 0.0 or u <= 0.0:
        return k_h, 0.0
    q = load if load > FILM_LOAD_FLOOR else FILM_LOAD_FLOOR
    k_f = q / (0.067 * h_c)
    s = k_h + k_f
    tau = b / u
    return k_h * k_f / s, tau * k_f * k_h * k_h / (s * s)


@njit(cache=True)
def flash_temperature(friction, load, a, b, u_e, u_s, h_c, k_solid, rho_c_solid, k_oil):
    """Mean oil temperature rise ΔT (K) in a contact of semi-axes a, b (b in the rolling direction)
    carrying ``load`` with friction coefficient ``friction`` at sliding speed u_s (seed 004 Eq. 2)."""
    if load <= 0.0 or u_s == 0.0 or a <= 0.0:
        return 0.0
    q_heat = friction * load / (math.pi * a * b) * abs(u_s)
    solid = math.sqrt(b / (math.pi * k_solid * rho_c_solid * u_e)) if u_e > 0.0 else 0.0
    return q_heat * (solid + h_c / (8.0 * k_oil))


# ----------------------------------------------------------------------------- validated Python API
@dataclass(frozen=True)
class HertzContact:
    """A Hertz point contact (SI): semi-axes ``a`` ≥ ``b`` (a along the larger relative radius),
    ellipticity ``k`` = a/b, approach ``delta``, ``p_max``, relative radii, E' and the tangent
    stiffness dQ/dδ."""

    load: float
    a: float
    b: float
    k: float
    delta: float
    p_max: float
    rx: float
    ry: float
    e_reduced: float
    stiffness: float

    @property
    def p_mean(self) -> float:
        return self.load / (math.pi * self.a * self.b) if self.a > 0 else 0.0


@dataclass(frozen=True)
class EHLFilm:
    """Hamrock–Dowson film thicknesses (m) and the dimensionless groups they came from."""

    h_min: float
    h_central: float
    k: float
    speed_parameter: float
    material_parameter: float
    load_parameter: float


def _radius(name, r):
    v = check_range(name, r, unit=" m")
    if v == 0.0:
        raise ParameterError(f"{name} = 0 m: a radius must be non-zero (use a large value for a flat surface)")
    return v


def relative_radii(rx1, ry1, rx2, ry2) -> tuple[float, float]:
    """(Rx, Ry) of two bodies in contact; ParameterError unless the gap closes in both directions."""
    inv_x = 1.0 / _radius("rx1", rx1) + 1.0 / _radius("rx2", rx2)
    inv_y = 1.0 / _radius("ry1", ry1) + 1.0 / _radius("ry2", ry2)
    for name, inv in (("x", inv_x), ("y", inv_y)):
        if not inv > 0.0:
            raise ParameterError(f"the surfaces do not touch at a point: relative curvature in {name} is "
                                 f"{inv:g} 1/m (a concave radius must be larger than the convex one it holds)")
    return 1.0 / inv_x, 1.0 / inv_y


def _modulus(e1, nu1, e2, nu2) -> float:
    for name, e in (("e1", e1), ("e2", e2)):
        check_range(name, e, 0.0, lo_inclusive=False, scale=1e9, unit=" GPa")
    for name, nu in (("nu1", nu1), ("nu2", nu2)):
        check_range(name, nu, -1.0, 0.5, lo_inclusive=False, hi_inclusive=False)
    return effective_modulus(float(e1), float(nu1), float(e2), float(nu2))


def hertz_point_contact(load, rx1, ry1, rx2, ry2, e1, nu1, e2, nu2) -> HertzContact:
    """Hertz contact of two bodies pressed together by ``load`` (N): radii of body 1 and 2 in the
    rolling (x) and transverse (y) directions (m; negative = concave), moduli (Pa), Poisson ratios."""
    q = check_range("load", load, 0.0, unit=" N")
    rx, ry = relative_radii(rx1, ry1, rx2, ry2)
    e_eff = _modulus(e1, nu1, e2, nu2)
    k, e_bar, f_bar, r, stiff = hertz_constants(rx, ry, e_eff)
    a, b, p_max = hertz_semi_axes(q, k, e_bar, r, e_eff)
    delta = (q / stiff) ** (2.0 / 3.0)
    return HertzContact(q, a, b, k, delta, p_max, rx, ry, e_eff, 1.5 * stiff * math.sqrt(delta))


def ehl_film_thickness(load, rx, ry, u_entrainment, eta0, alpha_pv, e_reduced) -> EHLFilm:
    """Hamrock–Dowson central and minimum film thickness (m) of a lubricated point contact.

    ``load`` (N), relative radii ``rx`` (entrainment direction) and ``ry`` (m), mean surface speed
    ``u_entrainment`` (m/s), viscosity at ambient pressure ``eta0`` (Pa s), pressure–viscosity
    coefficient ``alpha_pv`` (1/Pa) and ``e_reduced`` = E' = 2 / ((1 − ν1²)/E1 + (1 − ν2²)/E2) (Pa),
    Hamrock's effective modulus (twice Johnson's E*). Loads below 1 mN count as 1 mN (seed 004).
    """
    q = check_range("load", load, 0.0, unit=" N")
    rx = check_range("rx", rx, 0.0, lo_inclusive=False, unit=" m")
    ry = check_range("ry", ry, 0.0, lo_inclusive=False, unit=" m")
    u = check_range("u_entrainment", u_entrainment, 0.0, unit=" m/s")
    eta0 = check_range("eta0", eta0, 0.0, lo_inclusive=False, unit=" Pa s")
    alpha = check_range("alpha_pv", alpha_pv, 0.0, lo_inclusive=False, scale=1e-9, unit=" 1/GPa")
    e_eff = check_range("e_reduced", e_reduced, 0.0, lo_inclusive=False, scale=1e9, unit=" GPa")
    k = film_ellipticity(rx, ry)
    c_c, c_m = film_constants(rx, k, eta0, alpha, e_eff)
    h_c, h_m = film_thickness(q, u, c_c, c_m)
    w = max(q, FILM_LOAD_FLOOR) / (e_eff * rx * rx)
    return EHLFilm(h_m, h_c, k, eta0 * u / (e_eff * rx), alpha * e_eff, w)
