"""Greenwood–Tripp asperity contact for small h/sigma (seed 001, section 4).

The nominal asperity pressure of two rough surfaces with Gaussian heights at mean separation h is

    p_a(h) = K E' F_5/2(h / sigma),   K = (16 sqrt(2) pi / 15) (eta beta sigma)^2 sqrt(sigma / beta)

with sigma the composite rms roughness sqrt(sigma_1^2 + sigma_2^2), eta the asperity density,
beta the asperity tip radius and E' the composite modulus 1/E' = (1-nu1^2)/E1 + (1-nu2^2)/E2.
F_5/2 is the Gaussian integral (1/sqrt(2 pi)) int_l^inf (s - l)^(5/2) exp(-s^2/2) ds.  The popular
power-law fit 4.4086e-5 (4 - l)^6.804 is off by a factor 4 at l = 3 and 10 % at l = 0, so the kernels
interpolate ln F_5/2 tabulated at import (spacing 0.01 on [-4, 6]; beyond 6 the load is < 1e-9
of its value at contact and is dropped; below -4 the asymptote F ~ |l|^(5/2) (1 + 15/(8 l^2)) continues it).  A film
pushed beyond the clearance thus meets a steep but finite resistance instead of a singularity:
eps -> 1 gives a contact force and the CONTACT flag, not a failure.

The table comes from the closed form through the parabolic cylinder function (substitute t = s - l
in D_{-nu-1}(z) = exp(-z^2/4) / Gamma(nu+1) int_0^inf t^nu exp(-t^2/2 - z t) dt with nu = 5/2):

    F_5/2(l) = Gamma(7/2) / sqrt(2 pi) exp(-l^2/4) D_{-7/2}(l)

(scipy.special.pbdv: 1 ms for the table, where a trapezoid quadrature per node took 7-14 s of every
process start; both agree to 3e-9).

Packed contact parameters (appended to each film model's parameter array, see ``pack_contact``):
``[sigma, K*E', mu_c]``; sigma = 0 switches contact off.
"""

import math

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError, check_range

N_CONTACT = 3  # length of the packed block
C_SIGMA, C_KE, C_MU = 0, 1, 2

LAMBDA_MIN, LAMBDA_MAX, _DLAM = -4.0, 6.0, 0.01
LAMBDA_CONTACT = LAMBDA_MAX  # h / sigma above which no asperity carries load


def f52_closed_form(lam):
    """F_5/2 at the points lam (array) from the parabolic cylinder function D_{-7/2}."""
    from scipy.special import pbdv

    lam = np.asarray(lam, dtype=np.float64)
    d, _ = pbdv(-3.5, lam)
    return math.gamma(3.5) / math.sqrt(2.0 * math.pi) * np.exp(-0.25 * lam * lam) * d


def _f52_table():
    """ln F_5/2 on the uniform lambda grid."""
    lam = np.linspace(LAMBDA_MIN, LAMBDA_MAX, int(round((LAMBDA_MAX - LAMBDA_MIN) / _DLAM)) + 1)
    return np.log(f52_closed_form(lam))


_LNF52 = _f52_table()

# Gauss–Legendre rule for integrating the contact pressure over the narrow zone near h_min.
_GL_X, _GL_W = np.polynomial.legendre.leggauss(24)


def gt_constant(eta_beta_sigma, sigma_over_beta):
    """K of the Greenwood–Tripp model (dimensionless)."""
    return 16.0 * math.sqrt(2.0) * math.pi / 15.0 * eta_beta_sigma**2 * math.sqrt(sigma_over_beta)


def pack_contact(sigma=0.0, e_composite=2.2e11, eta_beta_sigma=0.04, sigma_over_beta=0.001, mu_c=0.1):
    """Validated packed block ``[sigma, K E', mu_c]``.

    sigma: composite rms roughness (m); 0 disables asperity contact.  e_composite: E' (Pa).
    eta_beta_sigma, sigma_over_beta: Greenwood–Tripp roughness parameters (typical 0.03–0.07 and
    1e-4–1e-2).  mu_c: boundary friction coefficient of the asperity contacts.
    """
    sigma = check_range("sigma (composite roughness)", sigma, 0.0, 1e-4, unit=" m")
    if sigma == 0.0:
        return np.zeros(N_CONTACT)
    e_composite = check_range("e_composite", e_composite, 0.0, None, lo_inclusive=False, unit=" Pa")
    ebs = check_range("eta_beta_sigma", eta_beta_sigma, 0.0, 1.0, lo_inclusive=False)
    sob = check_range("sigma_over_beta", sigma_over_beta, 0.0, 1.0, lo_inclusive=False)
    mu_c = check_range("mu_c", mu_c, 0.0, 1.0)
    return np.array([sigma, gt_constant(ebs, sob) * e_composite, mu_c])


@njit(cache=True)
def f52(lam):
    """Greenwood–Tripp integral F_5/2(lambda) from the tabulated logarithm."""
    if lam >= LAMBDA_MAX:
        return 0.0
    if lam <= LAMBDA_MIN:
        # asymptote F ~ |l|^2.5 (1 + 15 / (8 l^2)) for l -> -inf, matched at LAMBDA_MIN
        g = (-lam) ** 2.5 * (1.0 + 1.875 / (lam * lam))
        g0 = (-LAMBDA_MIN) ** 2.5 * (1.0 + 1.875 / (LAMBDA_MIN * LAMBDA_MIN))
        return math.exp(_LNF52[0]) * g / g0
    x = (lam - LAMBDA_MIN) / _DLAM
    i = min(int(x), _LNF52.size - 2)
    f = x - i
    return math.exp((1.0 - f) * _LNF52[i] + f * _LNF52[i + 1])


def f52_exact(lam):
    """The Gaussian integral F_5/2 by direct quadrature (scipy quad; for checking, not for kernels)."""
    from scipy.integrate import quad

    val, _ = quad(lambda s: (s - lam) ** 2.5 * math.exp(-0.5 * s * s), lam, lam + 40.0, limit=200,
                  epsabs=0.0, epsrel=1e-12)
    return val / math.sqrt(2.0 * math.pi)


@njit(cache=True)
def asperity_pressure(h, sigma, ke):
    """Nominal asperity contact pressure (Pa) at mean gap h (m); 0 when contact is off."""
    if sigma <= 0.0:
        return 0.0
    return ke * f52(h / sigma)


@njit(cache=True)
def circle_contact_force(eps, c, R, L, sigma, ke):
    """Asperity force (N, >= 0, pushing the inner member away from h_min) of rigid cylinders.

    h = c (1 - eps cos u) around the thinnest point u = 0; only |u| < u_c where h < 4 sigma loads.
    """
    if sigma <= 0.0 or eps <= 0.0:
        return 0.0
    k = (1.0 - LAMBDA_CONTACT * sigma / c) / eps
    if k >= 1.0:
        return 0.0
    if k < -1.0:
        k = -1.0
    uc = math.acos(k)
    s = 0.0
    for q in range(_GL_X.size):
        u = uc * _GL_X[q]
        s += _GL_W[q] * asperity_pressure(c * (1.0 - eps * math.cos(u)), sigma, ke) * math.cos(u)
    return s * uc * R * L


# Relative surface speed (m/s) below which boundary friction is regularised. Coulomb friction switches
# sign at zero slip: a ring at rest or sticking on a shaft that starts from rest then flips its torque at
# every step (the integrator crawled at steps of nanoseconds, a 1 rpm start took 38 s for 10 ms). Below
# 1 mm/s of slip (a journal of 8.5 mm at ~2 rpm) the friction falls off smoothly to zero, like a creep law.
SLIP_SPEED = 1e-3


@njit(cache=True)
def asperity_torque(mu_c, fc, R, w_in, w_out):
    """Boundary friction torque (N m) of the asperity force fc (N) at radius R on the inner member,
    mu_c fc R tanh(R (w_out - w_in) / SLIP_SPEED): Coulomb's law regularised at creep speeds."""
    if fc <= 0.0 or mu_c <= 0.0:
        return 0.0
    return mu_c * fc * R * math.tanh(R * (w_out - w_in) / SLIP_SPEED)


def check_contact_block(block):
    block = np.asarray(block, dtype=np.float64)
    if block.shape != (N_CONTACT,):
        raise ParameterError(f"contact block must have {N_CONTACT} entries (use pack_contact)")
    return block
