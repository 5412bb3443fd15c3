"""Steadily loaded plain journal bearing in the Raimondi & Boyd (1958) setting.

Full 360 deg bearing, journal spinning, bush at rest, oil supplied at ambient pressure along the line
of maximum film thickness, film ends at ambient, Reynolds cavitation at ambient pressure (or the
mass-conserving model, which gives the same answer here because the film re-forms only at the
supply line).  Results are the design-chart variables of Raimondi & Boyd:

* ``sommerfeld``        S = (r/c)^2 mu N / P, N in rev/s, P = W / (L D)
* ``attitude_deg``      angle between the load line and the line of centres
* ``friction_variable`` (r/c) f, f = T_journal / (r W), shear taken over the whole clearance as in
                        Raimondi & Boyd; ``friction_variable_fill`` uses the fill ratio instead
* ``flow_variable``     Q / (r c N L), Q the flow entering the converging film at the supply line
* ``side_flow_ratio``   Q_s / Q, Q_s the side leakage
* ``pmax_ratio``        P / p_max

All quantities are computed from one direct Reynolds solution (``direct.reynolds_film``) of a
dimensional model bearing; they are independent of its size, speed and viscosity.
"""

import math

import numpy as np

from turbobearing.errors import ParameterError, check_range
from turbobearing.film import outputs as o
from turbobearing.film.contact import C_KE, C_MU, C_SIGMA
from turbobearing.film.direct import (
    F_CONTACT, F_H_FLOOR, F_P_CAV, W_AE, W_AN, W_CE, W_G, W_H, W_MASK, W_P, W_TA, W_TB, pack_reynolds, reynolds_film,
)
from turbobearing.film.geometry import AxialGroove, FilmGeometry, Grid
from turbobearing.film.loads import integrate
from turbobearing.film.thickness import SUPPLY

_D, _C, _MU, _W = 0.05, 25e-6, 0.02, 200.0  # model bearing; results are dimensionless


def plain_journal(ld, eps, cavitation="reynolds", grid=None, tol=1e-7):
    """Raimondi–Boyd variables for length/diameter ``ld`` (float or ``math.inf``) at eccentricity ``eps``."""
    long_b = ld == math.inf
    if not long_b:
        ld = check_range("L/D", ld, 0.0, 20.0, lo_inclusive=False)
    eps = check_range("eps (relative eccentricity)", eps, 0.0, 1.0, hi_inclusive=False)
    if grid is None:
        grid = Grid(121, 1 if long_b else 21)
    if long_b and grid.n_z != 1:
        grid = Grid(grid.n_phi, 1)
    L = _D if long_b else ld * _D
    feed = AxialGroove(angle=0.0, arc=1e-9, depth=1e-3, fed=True)  # one column of nodes at h_max
    geo = FilmGeometry(D=_D, L=L, c=_C, axial_grooves=(feed,))
    prm, ws = pack_reynolds(geo, grid, cavitation=cavitation, tol=tol, full_film_shear=True, long_bearing=long_b)
    out = np.zeros(o.N_OUT)
    # journal centre towards -x: h_max at theta = 0 where the supply line is
    reynolds_film(-eps * _C, 0.0, 0.0, 0.0, _W, 0.0, _D, L, _C, _MU, 0.0, prm, ws, out)
    if out[o.RESIDUAL] > tol:
        raise ParameterError(f"Reynolds solver did not converge for L/D = {ld}, eps = {eps} (grid {grid})")
    r = 0.5 * _D
    fr, ft = -out[o.FX], -out[o.FY]  # line of centres e_r = (-1, 0), e_t = (0, -1)
    w = math.hypot(fr, ft)
    if w == 0.0:
        raise ParameterError("eps = 0 carries no load: the Raimondi–Boyd variables are undefined there")
    n_rps = _W / (2 * math.pi)
    p_unit = w / (L * _D)
    # flow entering the converging film: flux from the supply column (i = 0) into column 1
    P, G, mask, AE, CE = ws[W_P], ws[W_G], ws[W_MASK], ws[W_AE], ws[W_CE]
    n_z, n = P.shape
    if long_b:
        widths = np.array([L])
    else:
        dz = 2.0 / (n_z - 1)
        widths = np.full(n_z, 0.5 * L * dz)
        widths[[0, -1]] *= 0.5  # trapezoid: the end strips carry Couette flow at ambient pressure
    col = (mask[:, 0] == SUPPLY) | (np.arange(n_z) == 0) | (np.arange(n_z) == n_z - 1)
    k = _C * r * (2 * math.pi / n) / 12.0
    q = float(np.sum(k * widths[col] * (CE[col, 0] * 1.0 - AE[col, 0] * (P[col, 1] - P[col, 0]))))
    t_journal = -out[o.T_INNER]
    fill = np.zeros(o.N_OUT)
    fp = prm[0]
    integrate(P, G, ws[W_H], mask, AE, ws[W_AN], CE, ws[W_TA], ws[W_TB], prm[1], prm[2], prm[3], prm[5], r, L, _C, _MU, fp[F_P_CAV], _W, 0.0,
              fp[F_H_FLOOR], False, fp[F_CONTACT + C_SIGMA], fp[F_CONTACT + C_KE], fp[F_CONTACT + C_MU], fill)
    return {
        "sommerfeld": (r / _C) ** 2 * _MU * n_rps / p_unit,
        "attitude_deg": math.degrees(math.atan2(ft, -fr)),
        "friction_variable": (r / _C) * t_journal / (r * w),
        "flow_variable": q / (r * _C * n_rps * L),
        "side_flow_ratio": out[o.Q_SIDE] / q,
        "pmax_ratio": p_unit / out[o.P_MAX],
        "friction_variable_fill": (r / _C) * (-fill[o.T_INNER]) / (r * w),
        "eps": eps,
        "ld": ld,
        "cavitation": cavitation,
        "grid": f"{grid.n_phi}x{grid.n_z}",
        "iterations": int(out[o.N_ITER]),
        "residual": float(out[o.RESIDUAL]),
    }
