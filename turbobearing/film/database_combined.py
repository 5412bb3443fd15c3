"""Exact alternative to the split database: tables of the combined rotation + squeeze solution.

The split of seed 000 adds separately cavitated rotation and squeeze pressures.  Under cavitation
that is far off when the two act together (a journal leaving the wall at high eccentricity loses
most of its wedge pressure, which the split cannot see; measured in the tests: errors of tens to
thousands of percent for eps_dot < 0).  Without supply pressure the Reynolds problem with cavitation
is homogeneous of degree one in its two driving terms,

    6 (omega_e dH/dphi) + 12 eps_dot cos(phi) = 6 s [ -cos(beta) sin(phi) + sin(beta) cos(phi) ],
    s = hypot(omega_e eps, 2 eps_dot),  beta = atan2(2 eps_dot, omega_e eps),

so P = p psi^2 / (mu s) depends on (eps, beta, B/D) only.  ``omega_e eps`` stays finite at the centre.
Mirror symmetry (omega_e -> -omega_e flips the film about the line of centres) leaves
beta in [-pi/2, pi/2].  Tables per (B/D, eps, beta): PHI1, PHI2, LAM, GAM, PSIU, CAV, ANG, ZPK (as in
``database``), plus the supply part PHI1C, PHI2C, LAMC, GAMC of a central circumferential groove,
which is still superposed (it does not depend on beta; its cavitation interplay is not covered).

    F_r, F_t = (mu s / psi^2)(DB/4) (PHI1, sign(omega_e) PHI2) + p_s (DB/4) (PHI1C, PHI2C)
    p_max    = (mu s / psi^2) LAM + p_s LAMC,   Q_side = s c D^3/(48 B) GAM + p_s D c^3/(12 mu B) GAMC
    T_shear,in = mu (w_out - w_in) D^3 B/(16 c) PSIU (fill ratio of the combined solution)

Interpolation: cubic spline in B/D at packing, then bicubic Hermite patches in (eps, beta) whose
corner derivatives come from cubic splines along each axis; quantities are scaled by (1 - eps^2)^a
as in ``database``.  Kernel::

    combined_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out)
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError, check_range
from turbobearing.film import outputs as o
from turbobearing.film.contact import C_KE, C_MU, C_SIGMA, N_CONTACT, asperity_torque, circle_contact_force, pack_contact
from turbobearing.film.database import DEFAULT_LD, _check, _unit_film, default_eps, locate
from turbobearing.film.dbstore import cached_or_build
from turbobearing.film.direct import reynolds_film
from turbobearing.film.geometry import Grid
from turbobearing.film.kinematics import line_of_centres, rt_to_xy
from turbobearing.film.lumped_outputs import write_lumped_outputs

KIND = "combined"
FORMAT_VERSION = 2  # 2: PSIU normalised by the sliding speed (version 1 carried a factor cos(beta)/eps)
TABLES = ("PHI1", "PHI2", "LAM", "GAM", "PSIU", "CAV", "ANG", "ZPK", "PHI1C", "PHI2C", "LAMC", "GAMC")
(C_PHI1, C_PHI2, C_LAM, C_GAM, C_PSIU, C_CAV, C_ANG, C_ZPK, C_PHI1C, C_PHI2C, C_LAMC, C_GAMC) = range(len(TABLES))
N_TABLES = len(TABLES)
_SCALE_A = np.array([2.5, 2.5, 3.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
DEFAULT_GRID = Grid(161, 21)


def default_beta(n=37):
    return np.linspace(-0.5 * math.pi, 0.5 * math.pi, n)


def _solve_row(ld, eps_values, beta_values, grid, groove_width, tol):
    v = ld
    L = 2.0 * v
    rows = np.zeros((N_TABLES, len(eps_values), len(beta_values)))
    out = np.zeros(o.N_OUT)
    prm, ws = _unit_film(ld, grid, groove_width, tol)
    for jb, b in enumerate(beta_values):
        # a = omega_e eps = cos(beta), 2 eps_dot = sin(beta); centre at (-eps, 0) so e_r = (-1, 0)
        for i, e in enumerate(eps_values):
            we = math.cos(b) / e
            if abs(we) < 1e-12:
                we = 0.0
            eps_dot = 0.5 * math.sin(b)
            reynolds_film(-e, 0.0, -eps_dot, 0.0, we, 0.0, 2.0, L, 1.0, 1.0, 0.0, prm, ws, out)
            _check(out, tol, "combined", ld, e)
            rows[C_PHI1, i, jb] = -out[o.FX] / v
            rows[C_PHI2, i, jb] = -out[o.FY] / v
            rows[C_LAM, i, jb] = out[o.P_MAX]
            rows[C_GAM, i, jb] = 12 * v * out[o.Q_SIDE]
            # the shear torque is proportional to the sliding speed w_in = we: normalise by it
            rows[C_PSIU, i, jb] = (out[o.T_OUTER] - out[o.T_INNER]) / (2 * v * we) if we != 0.0 else 0.0
            rows[C_CAV, i, jb] = out[o.CAV_FRAC]
            rows[C_ANG, i, jb] = out[o.PHI_PMAX]
            rows[C_ZPK, i, jb] = abs(out[o.Z_PMAX]) / (0.5 * L)
    # the shear integral int g/H needs a spinning surface; pure squeeze columns take their neighbour
    for jb, b in enumerate(beta_values):
        if abs(math.cos(b)) < 1e-12:
            nb = jb + 1 if jb + 1 < len(beta_values) else jb - 1
            rows[C_PSIU, :, jb] = rows[C_PSIU, :, nb]
    if groove_width > 0.0:
        prm, ws = _unit_film(ld, grid, groove_width, tol)
        for i, e in enumerate(eps_values):
            reynolds_film(-e, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, L, 1.0, 1.0, 1.0, prm, ws, out)
            _check(out, tol, "supply", ld, e)
            rows[C_PHI1C, i, :] = -out[o.FX] / v
            rows[C_PHI2C, i, :] = -out[o.FY] / v
            rows[C_LAMC, i, :] = out[o.P_MAX]
            rows[C_GAMC, i, :] = 12 * v * out[o.Q_SIDE]
    return rows


def build_combined(ld_values=DEFAULT_LD, eps_values=None, beta_values=None, grid=DEFAULT_GRID, groove_width=0.0,
                   tol=1e-8, workers=2):
    eps_values = default_eps() if eps_values is None else np.asarray(eps_values, dtype=float)
    beta_values = default_beta() if beta_values is None else np.asarray(beta_values, dtype=float)
    ld_values = np.asarray(ld_values, dtype=float)
    if eps_values.size < 4 or np.any(np.diff(eps_values) <= 0) or eps_values[0] <= 0 or eps_values[-1] >= 1:
        raise ParameterError("eps_values must be at least 4 increasing eccentricities in (0, 1)")
    if beta_values.size < 4 or np.any(np.diff(beta_values) <= 0) or beta_values[0] < -0.5 * math.pi - 1e-12 \
            or beta_values[-1] > 0.5 * math.pi + 1e-12:
        raise ParameterError("beta_values must be at least 4 increasing angles in [-pi/2, pi/2]")
    if ld_values.size < 1 or np.any(np.diff(ld_values) <= 0):
        raise ParameterError("ld_values (B/D) must be increasing")
    for v in ld_values:
        check_range("B/D", v, 0.05, 5.0)
    check_range("groove_width (fraction of B)", groove_width, 0.0, 0.5, hi_inclusive=False)
    with ThreadPoolExecutor(max_workers=int(check_range("workers", workers, 1, 64))) as pool:
        rows = list(pool.map(lambda v: _solve_row(float(v), eps_values, beta_values, grid, groove_width, tol),
                             ld_values))
    tables = np.stack(rows, axis=1)  # (N_TABLES, n_ld, n_eps, n_beta)
    meta = {"kind": KIND, "format": FORMAT_VERSION, "grid": [grid.n_phi, grid.n_z], "tol": tol,
            "cavitation": "reynolds", "groove_width": groove_width, "tables": list(TABLES)}
    return {"eps": eps_values, "ld": ld_values, "beta": beta_values, "tables": tables, "meta": meta}


def get_combined(ld_values=DEFAULT_LD, eps_values=None, beta_values=None, grid=DEFAULT_GRID, groove_width=0.0,
                 tol=1e-8, workers=2):
    """The combined database for these settings from the cache, built and stored on first use."""
    eps_values = default_eps() if eps_values is None else np.asarray(eps_values, dtype=float)
    beta_values = default_beta() if beta_values is None else np.asarray(beta_values, dtype=float)
    settings = {"kind": KIND, "format": FORMAT_VERSION, "ld": [float(v) for v in ld_values],
                "eps": [float(e) for e in eps_values], "beta": [float(b) for b in beta_values],
                "grid": [grid.n_phi, grid.n_z], "groove_width": float(groove_width), "tol": tol}
    return cached_or_build(settings, lambda: build_combined(ld_values, eps_values, beta_values, grid, groove_width,
                                                            tol, workers), KIND, FORMAT_VERSION, TABLES)


# packed: [header | eps knots (ne) | beta knots (nb) | coefficients (N_TABLES, ne-1, nb-1, 16)]
H_NE, H_NB, H_LD, H_EPS_CLAMP, H_FULL_SHEAR, H_HAS_SUPPLY, H_CONTACT = 0, 1, 2, 3, 4, 5, 6
H_LEN = H_CONTACT + N_CONTACT


def _bicubic_coefficients(x, y, f):
    """Per-cell coefficients a[p + 4 q] of sum a x^p y^q (local offsets) of a C1 bicubic Hermite surface
    through f with corner derivatives from cubic splines along each axis."""
    from scipy.interpolate import CubicSpline

    fx = CubicSpline(x, f, axis=0)(x, 1)
    fy = CubicSpline(y, f, axis=1)(y, 1)
    fxy = CubicSpline(y, fx, axis=1)(y, 1)
    nx, ny = x.size - 1, y.size - 1
    A = np.array([[1, 0, 0, 0], [0, 0, 1, 0], [-3, 3, -2, -1], [2, -2, 1, 1]], dtype=float)
    out = np.zeros((nx, ny, 16))
    for i in range(nx):
        hx = x[i + 1] - x[i]
        for j in range(ny):
            hy = y[j + 1] - y[j]
            F = np.array([
                [f[i, j], f[i, j + 1], fy[i, j] * hy, fy[i, j + 1] * hy],
                [f[i + 1, j], f[i + 1, j + 1], fy[i + 1, j] * hy, fy[i + 1, j + 1] * hy],
                [fx[i, j] * hx, fx[i, j + 1] * hx, fxy[i, j] * hx * hy, fxy[i, j + 1] * hx * hy],
                [fx[i + 1, j] * hx, fx[i + 1, j + 1] * hx, fxy[i + 1, j] * hx * hy, fxy[i + 1, j + 1] * hx * hy],
            ])
            a = A @ F @ A.T  # a[p, q] for u^p v^q, u = (x - x_i)/hx, v = (y - y_j)/hy
            a = a / (hx ** np.arange(4)[:, None] * hy ** np.arange(4)[None, :])
            out[i, j] = a.T.ravel()  # index p + 4 q
    return out


def pack_combined(db, ld, eps_clamp=0.999, full_film_shear=False, contact=None):
    """Packed float64 array for ``combined_film`` at length/diameter ratio ``ld``."""
    from scipy.interpolate import CubicSpline

    lds = np.asarray(db["ld"], dtype=float)
    ld = check_range("B/D (L/D)", ld, float(lds[0]), float(lds[-1]))
    eps = np.asarray(db["eps"], dtype=float)
    beta = np.asarray(db["beta"], dtype=float)
    tab = np.asarray(db["tables"], dtype=float)
    scale = (1.0 - eps**2)[None, :] ** _SCALE_A[:, None]
    s = tab * scale[:, None, :, None]
    if lds.size == 1:
        at = s[:, 0]
    elif lds.size < 4:
        at = np.apply_along_axis(lambda col: np.interp(ld, lds, col), 1, s)
    else:
        at = CubicSpline(lds, s, axis=1)(ld)
    coef = np.stack([_bicubic_coefficients(eps, beta, at[t]) for t in range(N_TABLES)])
    hdr = np.zeros(H_LEN)
    hdr[H_NE], hdr[H_NB], hdr[H_LD] = eps.size, beta.size, ld
    hdr[H_EPS_CLAMP] = check_range("eps_clamp", eps_clamp, float(eps[-1]), 1.0, hi_inclusive=False)
    hdr[H_FULL_SHEAR] = 1.0 if full_film_shear else 0.0
    hdr[H_HAS_SUPPLY] = 1.0 if db["meta"].get("groove_width", 0.0) > 0 else 0.0
    hdr[H_CONTACT:] = pack_contact() if contact is None else contact
    return np.concatenate([hdr, eps, beta, coef.ravel()])


@njit(cache=True, nogil=True)
def combined_lookup(prm, i, u, j, v, t):
    ne = int(prm[H_NE])
    nb = int(prm[H_NB])
    b = H_LEN + ne + nb + ((t * (ne - 1) + i) * (nb - 1) + j) * 16
    r = 0.0
    vq = 1.0
    for q in range(4):
        row = prm[b + 4 * q] + u * (prm[b + 4 * q + 1] + u * (prm[b + 4 * q + 2] + u * prm[b + 4 * q + 3]))
        r += row * vq
        vq *= v
    return r


@njit(cache=True, nogil=True)
def combined_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out):
    """Film from the combined tables; see the module docstring."""
    R = 0.5 * D
    eps_true, cp, sp, eps_dot, eps_psi_dot = line_of_centres(ex, ey, vex, vey, c)
    eps = min(eps_true, prm[H_EPS_CLAMP])
    q = 1.0 - eps * eps
    a = (w_in + w_out) * eps - 2.0 * eps_psi_dot  # omega_e eps
    b2 = 2.0 * eps_dot
    s = math.hypot(a, b2)
    sgn = 1.0 if a >= 0.0 else -1.0
    beta = math.atan2(b2, abs(a)) if s > 0.0 else 0.0
    ne = int(prm[H_NE])
    nb = int(prm[H_NB])
    i, u = locate(prm, H_LEN, ne, eps)
    j, v = locate(prm, H_LEN + ne, nb, beta)
    kf = mu / (c / R) ** 2 * D * L / 4.0
    q25 = q**2.5
    fr = kf * s * combined_lookup(prm, i, u, j, v, 0) / q25
    ft = kf * s * sgn * combined_lookup(prm, i, u, j, v, 1) / q25
    pmax = mu / (c / R) ** 2 * s * combined_lookup(prm, i, u, j, v, 2) / q**3
    q_side = s * c * D**3 / (48.0 * L) * combined_lookup(prm, i, u, j, v, 3)
    if prm[H_HAS_SUPPLY] > 0.0:
        fr += p_s * D * L / 4.0 * combined_lookup(prm, i, u, j, v, 8)
        ft += p_s * D * L / 4.0 * combined_lookup(prm, i, u, j, v, 9)
        pmax += p_s * combined_lookup(prm, i, u, j, v, 10)
        q_side += p_s * D * c**3 / (12.0 * mu * L) * combined_lookup(prm, i, u, j, v, 11)
    fc = circle_contact_force(eps_true, c, R, L, prm[H_CONTACT + C_SIGMA], prm[H_CONTACT + C_KE])
    fr -= fc
    fx, fy = rt_to_xy(fr, ft, cp, sp)
    if prm[H_FULL_SHEAR] > 0.0:
        psi_u = 4.0 * math.pi / math.sqrt(q)
    else:
        psi_u = combined_lookup(prm, i, u, j, v, 4) / math.sqrt(q)
    t_shear = mu * (w_out - w_in) * D**3 * L / (16.0 * c) * psi_u
    t_press = -0.5 * c * eps * ft
    t_asp = asperity_torque(prm[H_CONTACT + C_MU], fc, R, w_in, w_out)
    ang = combined_lookup(prm, i, u, j, v, 6)
    if sgn < 0.0:
        ang = 2.0 * math.pi - ang
    write_lumped_outputs(out, fx, fy, t_shear, t_press, t_asp, q_side, pmax, ang,
                         combined_lookup(prm, i, u, j, v, 7) * 0.5 * L, c, eps_true, math.atan2(sp, cp), w_in, w_out,
                         vex, vey, combined_lookup(prm, i, u, j, v, 5),
                         1.0 if (eps_true > prm[H_EPS_CLAMP] or fc > 0.0) else 0.0, fc,
                         a / eps if eps > 1e-12 else w_in + w_out)
