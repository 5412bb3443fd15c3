"""Dimensionless film databases (seed 000, Eqs. 9-22): build with the solver, store, load, interpolate.

Decomposition (seed 000): the pressure of a plain film in the line-of-centres frame is taken as

    p = (mu |omega_e| / psi^2) P_T  +  (mu |eps_dot| / psi^2) P_R(sign eps_dot)  +  p_s P_C,   psi = c/R,

each part solved on its own with the Reynolds condition P >= 0: P_T for rotation (Eq. 10,
omega_e = w_in + w_out - 2 psi_dot), P_R for radial squeeze (Eq. 11; separate tables for eps_dot > 0
and < 0, the two are not mirror images) and P_C for the supply pressure (Eq. 12).  With
B = L the film length, the tables over relative eccentricity eps and B/D are

    PHI1*, PHI2* = int int P cos(phi), P sin(phi) dphi dZ     (force components along e_r, e_t, Eq. 15-16)
    LAM*         = max P                                       (Eq. 17)
    PSI_U        = int int g / H dphi dZ,  PSI_P = int int H dP_T/dphi dphi dZ     (Eq. 20)
    GAM*         = 2 int H^3 |dP/dZ| dphi at the ends          (Eq. 22)
    ANG_T, Z_T   = location of max P_T (angle from h_max, Z),  CAV_T = cavitated fraction of P_T

phi measured from h_max, Z = 2z/B in [-1, 1], g the fill ratio of the P_T solution (Reynolds
streamers).  Dimensional values (Eqs. 13-14, 17, 19, 21), forces on the inner member:

    F_r, F_t = (DB/4) [ (mu/psi^2) (omega_e PHI1T, omega_e PHI2T) + (mu |eps_dot|/psi^2) (PHI1R, 0) + p_s (PHI1C, PHI2C) ]
               (PHI1T and the e_t parts mirror for omega_e < 0: PHI2T changes sign)
    T_shear,in = mu (w_out - w_in) D^3 B / (16 c) PSI_U,  pressure part -(e/2) F_t on each member
               (the exact identity behind PSI_P = eps PHI2T, valid for all three parts together; the
               PSI_P table is kept as seed 000 defines it and checks that identity)
    Q_side     = |omega_e| c D^3/(48 B) GAM_T + |eps_dot| c D^3/(48 B) GAM_R + p_s D c^3 / (12 mu B) GAM_C

The supply part exists when the database is built with a central circumferential groove (the only
supply feature that keeps the tables a function of eps and B/D alone); plain films have P_C = 0.
The superposition is exact without cavitation only; its error under cavitation is measured in the
tests and reported (see ``superposition_error``).

Storage and cache: ``dbstore`` (``.npz`` with grids, tables, JSON header and content hash; cache in
``$TURBOBEARING_CACHE``, ``$XDG_CACHE_HOME/turbobearing`` or ``~/.cache/turbobearing``).
``get_database(...)`` builds once and reuses the file.  ``database_combined`` holds the exact
alternative for combined rotation and squeeze.

Kernel (same signature as every film kernel)::

    database_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out)

``prm = pack_database(db, ld)`` holds the tables interpolated to that B/D (cubic spline) and, per
table, cubic-spline coefficients in eps of a smooth scaled quantity q (1 - eps^2)^a / eps^k (the
short-bearing asymptotics taken out), so the look-up is one interval search and a few Horner steps.
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError, check_range
from turbobearing.film import outputs as o
from turbobearing.film.contact import C_KE, C_MU, C_SIGMA, N_CONTACT, asperity_torque, circle_contact_force, pack_contact
from turbobearing.film.dbstore import cache_dir, cached_or_build, load_database, save_database  # noqa: F401
from turbobearing.film.direct import pack_reynolds, reynolds_film
from turbobearing.film.geometry import CircumferentialGroove, FilmGeometry, Grid
from turbobearing.film.kinematics import line_of_centres, rt_to_xy
from turbobearing.film.lumped_outputs import write_lumped_outputs

KIND = "split"
FORMAT_VERSION = 1
TABLES = ("PHI1T", "PHI2T", "PHI1RP", "PHI1RN", "PHI1C", "PHI2C", "LAMT", "LAMRP", "LAMRN", "LAMC",
          "PSIP", "PSIU", "GAMT", "GAMRP", "GAMRN", "GAMC", "ANGT", "ZT", "CAVT")
(T_PHI1T, T_PHI2T, T_PHI1RP, T_PHI1RN, T_PHI1C, T_PHI2C, T_LAMT, T_LAMRP, T_LAMRN, T_LAMC,
 T_PSIP, T_PSIU, T_GAMT, T_GAMRP, T_GAMRN, T_GAMC, T_ANGT, T_ZT, T_CAVT) = range(len(TABLES))
N_TABLES = len(TABLES)
# interpolated quantity s = q (1 - eps^2)^a / eps^k: the short-bearing asymptotics divided out
_SCALE_A = np.array([2.0, 1.5, 2.5, 0.0, 0.0, 0.0, 2.0, 3.0, 0.0, 0.0, 1.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
_SCALE_K = np.array([2.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])

DEFAULT_LD = (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2)
DEFAULT_GRID = Grid(241, 21)


def default_eps(n=41, eps_min=0.01, eps_max=0.99):
    """Eccentricities dense towards 1: uniform in log(1 - eps) from eps_min to eps_max."""
    u = np.linspace(math.log(1 - eps_min), math.log(1 - eps_max), n)
    return 1.0 - np.exp(u)


# ------------------------------------------------------------------------------------------------
# building

def _unit_film(ld, grid, groove_width, tol):
    """Unit bearing for the builder: called with R = 1, c = 1, mu = 1, so pressures come out as P and
    forces as (DB/4) PHI = (B/D) PHI.  Packed with a realistic c/R = 1e-3 for the geometry checks;
    features are stored relative to L, and the kernel is scale-free."""
    cg = () if groove_width == 0.0 else (CircumferentialGroove(z=0.0, width=groove_width * 2e3 * ld),)
    geo = FilmGeometry(D=2.0e3, L=2.0e3 * ld, c=1.0, circumferential_grooves=cg)
    return pack_reynolds(geo, grid, tol=tol, max_iter=200000)


def _solve_row(ld, eps_values, grid, groove_width, tol):
    """All tables for one B/D, marching up in eps so that every solve starts from its neighbour."""
    v = ld
    L = 2.0 * v
    rows = np.zeros((N_TABLES, len(eps_values)))
    out = np.zeros(o.N_OUT)
    works = {k: _unit_film(ld, grid, groove_width, tol) for k in ("T", "RP", "RN", "C")}
    for i, e in enumerate(eps_values):
        # rotation: omega_e = 1 (journal spin 1, bush at rest), centre at (-eps, 0): h_max at theta = 0
        prm, ws = works["T"]
        reynolds_film(-e, 0.0, 0.0, 0.0, 1.0, 0.0, 2.0, L, 1.0, 1.0, 0.0, prm, ws, out)
        _check(out, tol, "rotation", ld, e)
        rows[T_PHI1T, i] = -out[o.FX] / v
        rows[T_PHI2T, i] = -out[o.FY] / v
        rows[T_LAMT, i] = out[o.P_MAX]
        rows[T_PSIU, i] = (out[o.T_OUTER] - out[o.T_INNER]) / (2 * v)
        rows[T_PSIP, i] = -(out[o.T_INNER] + out[o.T_OUTER]) / v
        rows[T_GAMT, i] = 12 * v * out[o.Q_SIDE]
        rows[T_ANGT, i] = out[o.PHI_PMAX]
        rows[T_ZT, i] = abs(out[o.Z_PMAX]) / (0.5 * L)
        rows[T_CAVT, i] = out[o.CAV_FRAC]
        # squeeze towards h_min (eps_dot = +1: velocity along e_r = (-1, 0)) and away from it
        for key, vx, t_phi, t_lam, t_gam in (("RP", -1.0, T_PHI1RP, T_LAMRP, T_GAMRP), ("RN", 1.0, T_PHI1RN, T_LAMRN, T_GAMRN)):
            prm, ws = works[key]
            reynolds_film(-e, 0.0, vx, 0.0, 0.0, 0.0, 2.0, L, 1.0, 1.0, 0.0, prm, ws, out)
            _check(out, tol, "squeeze", ld, e)
            rows[t_phi, i] = -out[o.FX] / v
            rows[t_lam, i] = out[o.P_MAX]
            rows[t_gam, i] = 12 * v * out[o.Q_SIDE]
        if groove_width > 0.0:
            prm, ws = works["C"]
            reynolds_film(-e, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, L, 1.0, 1.0, 1.0, prm, ws, out)
            _check(out, tol, "supply", ld, e)
            rows[T_PHI1C, i] = -out[o.FX] / v
            rows[T_PHI2C, i] = -out[o.FY] / v
            rows[T_LAMC, i] = out[o.P_MAX]
            rows[T_GAMC, i] = 12 * v * out[o.Q_SIDE]
    return rows


def _check(out, tol, what, ld, e):
    if not out[o.RESIDUAL] <= tol:
        raise ParameterError(f"database build: {what} solve did not converge at B/D = {ld:g}, eps = {e:g}")


def build_database(ld_values=DEFAULT_LD, eps_values=None, grid=DEFAULT_GRID, groove_width=0.0, tol=1e-8, workers=2):
    """Build the tables; returns a dict ``{"eps", "ld", "tables", "meta"}`` (see ``save_database``).

    groove_width: width of a central circumferential supply groove as a fraction of B (0 = none).
    workers: threads (the kernel releases the GIL, so B/D rows are solved in parallel).
    """
    eps_values = default_eps() if eps_values is None else np.asarray(eps_values, dtype=float)
    ld_values = np.asarray(ld_values, dtype=float)
    if eps_values.ndim != 1 or eps_values.size < 4 or np.any(np.diff(eps_values) <= 0):
        raise ParameterError("eps_values must be at least 4 increasing eccentricities")
    for e in (eps_values[0], eps_values[-1]):
        check_range("eps_values", e, 0.0, 1.0, lo_inclusive=False, hi_inclusive=False)
    if ld_values.ndim != 1 or ld_values.size < 1 or np.any(np.diff(ld_values) <= 0):
        raise ParameterError("ld_values (B/D) must be increasing")
    for v in ld_values:
        check_range("B/D", v, 0.05, 5.0)
    check_range("groove_width (fraction of B)", groove_width, 0.0, 0.5, hi_inclusive=False)
    workers = int(check_range("workers", workers, 1, 64))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        rows = list(pool.map(lambda v: _solve_row(float(v), eps_values, grid, groove_width, tol), ld_values))
    tables = np.stack(rows, axis=1)  # (N_TABLES, n_ld, n_eps)
    meta = {"kind": KIND, "format": FORMAT_VERSION, "grid": [grid.n_phi, grid.n_z], "tol": tol,
            "cavitation": "reynolds", "groove_width": groove_width, "tables": list(TABLES)}
    return {"eps": eps_values, "ld": ld_values, "tables": tables, "meta": meta}


def get_database(ld_values=DEFAULT_LD, eps_values=None, grid=DEFAULT_GRID, groove_width=0.0, tol=1e-8, workers=2):
    """The split database for these settings from the cache, built and stored on first use."""
    eps_values = default_eps() if eps_values is None else np.asarray(eps_values, dtype=float)
    settings = {"kind": KIND, "format": FORMAT_VERSION, "ld": [float(v) for v in ld_values],
                "eps": [float(e) for e in eps_values], "grid": [grid.n_phi, grid.n_z],
                "groove_width": float(groove_width), "tol": tol}
    return cached_or_build(settings, lambda: build_database(ld_values, eps_values, grid, groove_width, tol, workers),
                           KIND, FORMAT_VERSION, TABLES)


# ------------------------------------------------------------------------------------------------
# packing: interpolate to one B/D, spline in eps

# packed layout: [header | knots (n) | coefficients (N_TABLES, n-1, 4)]
P_N, P_LD, P_EPS_CLAMP, P_FULL_SHEAR, P_HAS_SUPPLY, P_CONTACT = 0, 1, 2, 3, 4, 5
P_HEADER = P_CONTACT + N_CONTACT


def pack_database(db, ld, eps_clamp=0.999, full_film_shear=False, contact=None):
    """Packed float64 array for ``database_film`` at length/diameter ratio ``ld``."""
    from scipy.interpolate import CubicSpline

    lds = np.asarray(db["ld"], dtype=float)
    ld = check_range("B/D (L/D)", ld, float(lds[0]), float(lds[-1]))
    eps = np.asarray(db["eps"], dtype=float)
    tab = np.asarray(db["tables"], dtype=float)
    scale = (1.0 - eps**2)[None, :] ** _SCALE_A[:, None] / eps[None, :] ** _SCALE_K[:, None]
    s = tab * scale[:, None, :]  # (N_TABLES, n_ld, n_eps)
    if lds.size == 1:
        at = s[:, 0, :]
    elif lds.size < 4:
        at = np.array([[np.interp(ld, lds, s[t, :, i]) for i in range(eps.size)] for t in range(N_TABLES)])
    else:
        at = CubicSpline(lds, s, axis=1)(ld)
    n = eps.size
    coef = np.zeros((N_TABLES, n - 1, 4))
    for t in range(N_TABLES):
        cs = CubicSpline(eps, at[t])
        coef[t] = cs.c.T[:, ::-1]  # per interval: c0 + c1 x + c2 x^2 + c3 x^3, x = eps - eps_i
    hdr = np.zeros(P_HEADER)
    hdr[P_N] = n
    hdr[P_LD] = ld
    hdr[P_EPS_CLAMP] = check_range("eps_clamp", eps_clamp, float(eps[-1]), 1.0, hi_inclusive=False)
    hdr[P_FULL_SHEAR] = 1.0 if full_film_shear else 0.0
    hdr[P_HAS_SUPPLY] = 1.0 if db["meta"].get("groove_width", 0.0) > 0 else 0.0
    hdr[P_CONTACT:] = pack_contact() if contact is None else contact
    return np.concatenate([hdr, eps, coef.ravel()])


@njit(cache=True, nogil=True)
def locate(prm, k0, n, x):
    """Interval index and local offset of x in the knots prm[k0:k0+n] (clamped to the ends)."""
    if x <= prm[k0]:
        return 0, 0.0
    if x >= prm[k0 + n - 1]:
        return n - 2, prm[k0 + n - 1] - prm[k0 + n - 2]
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if prm[k0 + mid] <= x:
            lo = mid
        else:
            hi = mid
    return lo, x - prm[k0 + lo]


@njit(cache=True, nogil=True)
def lookup(prm, eps, t):
    """Scaled quantity s_t(eps) (held constant outside the tabulated eps range)."""
    n = int(prm[P_N])
    k0 = P_HEADER
    i, x = locate(prm, k0, n, eps)
    b = k0 + n + (t * (n - 1) + i) * 4
    return prm[b] + x * (prm[b + 1] + x * (prm[b + 2] + x * prm[b + 3]))


@njit(cache=True, nogil=True)
def table_value(prm, eps, t, sa, sk):
    """Unscaled table value q_t(eps) = s_t / ((1 - eps^2)^a / eps^k)."""
    return lookup(prm, eps, t) * eps**sk / (1.0 - eps * eps) ** sa


@njit(cache=True, nogil=True)
def database_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out):
    """Film from the dimensionless tables; see the module docstring."""
    R = 0.5 * D
    eps_true, cp, sp, eps_dot, eps_psi_dot = line_of_centres(ex, ey, vex, vey, c)
    eps = min(eps_true, prm[P_EPS_CLAMP])
    q = 1.0 - eps * eps
    we_eps = (w_in + w_out) * eps - 2.0 * eps_psi_dot  # omega_e * eps, finite at the centre
    sgn = 1.0 if we_eps >= 0.0 else -1.0
    # scaled look-ups (s = q (1-eps^2)^a / eps^k): multiply back with the right kinematic factor
    s1t = lookup(prm, eps, 0)
    s2t = lookup(prm, eps, 1)
    kf = mu / (c / R) ** 2 * D * L / 4.0
    # rotation: omega_e PHI1T = (omega_e eps) eps s / q^2 ; omega_e PHI2T = (omega_e eps) s / q^1.5
    fr = kf * abs(we_eps) * eps * s1t / (q * q)
    ft = kf * we_eps * s2t / q**1.5
    if eps_dot >= 0.0:
        fr += kf * eps_dot * lookup(prm, eps, 2) / q**2.5
        lam_r = lookup(prm, eps, 7) / q**3
        gam_r = lookup(prm, eps, 13)
        ang_r = math.pi
    else:
        fr += kf * (-eps_dot) * lookup(prm, eps, 3)
        lam_r = lookup(prm, eps, 8)
        gam_r = lookup(prm, eps, 14)
        ang_r = 0.0
    has_supply = prm[P_HAS_SUPPLY] > 0.0
    if has_supply:
        fr += p_s * D * L / 4.0 * lookup(prm, eps, 4)
        ft += p_s * D * L / 4.0 * lookup(prm, eps, 5)
    fc = circle_contact_force(eps_true, c, R, L, prm[P_CONTACT + C_SIGMA], prm[P_CONTACT + C_KE])
    fr -= fc
    fx, fy = rt_to_xy(fr, ft, cp, sp)
    # friction: Couette shear with the fill of the rotation solution (or full film), pressure part
    if prm[P_FULL_SHEAR] > 0.0:
        psi_u = 4.0 * math.pi / math.sqrt(q)
    else:
        psi_u = lookup(prm, eps, 11) / math.sqrt(q)
    t_shear = mu * (w_out - w_in) * D**3 * L / (16.0 * c) * psi_u
    t_press = -0.5 * c * eps * ft  # contact acts along e_r only, ft is all hydrodynamic
    t_asp = asperity_torque(prm[P_CONTACT + C_MU], fc, R, w_in, w_out)
    p_rot = mu / (c / R) ** 2 * abs(we_eps) * lookup(prm, eps, 6) / (q * q)
    p_sq = mu / (c / R) ** 2 * abs(eps_dot) * lam_r
    qk = c * D**3 / (48.0 * L)
    q_side = qk * abs(we_eps) * lookup(prm, eps, 12) + qk * abs(eps_dot) * gam_r
    pmax = p_rot + p_sq
    if has_supply:
        q_side += p_s * D * c**3 / (12.0 * mu * L) * lookup(prm, eps, 15)
        pmax += p_s * lookup(prm, eps, 9)
    if p_rot >= p_sq:
        ang = lookup(prm, eps, 16)
        if sgn < 0.0:
            ang = 2.0 * math.pi - ang
        zpk = lookup(prm, eps, 17) * 0.5 * L
    else:
        ang = ang_r
        zpk = 0.0
    write_lumped_outputs(out, fx, fy, t_shear, t_press, t_asp, q_side, pmax, ang, zpk, c, eps_true,
                         math.atan2(sp, cp), w_in, w_out, vex, vey, lookup(prm, eps, 18),
                         1.0 if (eps_true > prm[P_EPS_CLAMP] or fc > 0.0) else 0.0, fc,
                         we_eps / eps if eps > 1e-12 else w_in + w_out)
