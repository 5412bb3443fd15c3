"""Thrust pad films: finite-difference Reynolds for fixed pads, and the table a thrust bearing kernel reads.

Geometries (all with the runner moving along +s, the pad at rest, pressure held at the pad edges)

* plane slider, Cartesian: pad length L along the motion, width B across it, h = h_min (a − (a − 1) X),
  X = x / L from the leading (inlet) edge, a = h_max / h_min the taper ratio; ambient on all four edges.
* sector pad, polar (r, θ): inner and outer radius r_i, r_o, pad angle β; a taper of depth δ over the
  leading fraction f of the pad, then a flat land (f = 1: a plane inclined sector, f < 1: tapered land):
  h = h_min + δ max(0, 1 − θ / (f β)). Radial grooves between the pads feed oil at the supply pressure
  p_s on both θ edges (falling to ambient over the groove's run-out at both radii, ``groove_pressure``);
  the inner and outer radius are at ambient.

Reynolds equation (incompressible, isoviscous, rigid surfaces), in the conservative form solved here::

    Cartesian  ∂X(H³ ∂X P) + (L/B)² ∂Y(H³ ∂Y P) = 6 ∂X H              H = h / h_min, P = p h_min² / (μ U L)
    polar      ∂θ(H³/ρ ∂θ P) + ∂ρ(ρ H³ ∂ρ P) = 6 ρ ∂θ H + 12 ρ ∂H/∂t   H = h / δ, ρ = r / r_o

Node-centred finite volumes on a uniform grid, face conductances from the film thickness evaluated AT the
face (so a step or the taper's end is represented exactly), solved by one banded Cholesky factorisation
(scipy.linalg.solveh_banded) per film thickness: the linear problem is solved exactly, no iteration.

Superposition. Without cavitation the equation is linear in its three sources, so for the sector pad ::

    p = μ ω r_o² / h_min² G_w(H) + μ ḣ r_o² / h_min³ G_sq(H) + p_s G_s(H),     H = h_min / δ

(wedge, squeeze and supply fields, each normalised so that it stays O(1) as H → 0 and H → ∞). All three
are non-negative in an approaching or steady film (maximum principle: their sources are ≤ 0, their edge
values ≥ 0), so there the superposition is exact and speed enters only through the factor μ ω. In a
separating film (ḣ > 0) the kernel truncates the summed field at ambient (Swift–Stieber/half-Sommerfeld
form of the cavitation condition), exact in the limit of the truncation and cheap.

The table (``sector_table``) holds the three fields and the torque weights on a log-spaced grid of H
(linear interpolation in ln H of the normalised fields), built at construction in well under a second.
``thrust_face`` is the compiled look-up: force, friction torque, power, oil flow, h_min, p_max and the
Greenwood–Tripp asperity contact (``film.contact``) of one collar face with all its pads.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError, check_range
from turbobearing.film.contact import asperity_pressure

# ------------------------------------------------------------------------------------------------
# the finite-volume solver (Python + scipy: used to build tables and for the dimensionless pads)


@dataclass(frozen=True)
class _Grid:
    """Uniform node grid: s along the motion (n_s nodes, edges included), c across (n_c nodes)."""

    s: np.ndarray
    c: np.ndarray
    polar: bool
    lam2: float = 1.0  # (L/B)² of the Cartesian pad; 0 with n_c = 1 is the infinitely wide pad

    @property
    def wide(self) -> bool:
        return self.c.size == 1

    def metric(self, c):
        """(a_s, a_c, b): coefficients of ∂s(a_s H³ ∂s P) + ∂c(a_c H³ ∂c P) = 6 b ∂s H + 12 b ∂H/∂t."""
        if self.polar:
            return 1.0 / c, c, c
        one = np.ones_like(c)
        return one, self.lam2 * one, one


def _solve_fields(grid: _Grid, thickness, supply_edges: bool):
    """Wedge, squeeze and (optionally) supply pressure fields, each of shape (n_c, n_s).

    ``thickness(s, c)`` is H anywhere (vectorised). Wedge and squeeze have ambient (0) on every edge; the
    supply field has ``groove_pressure(c)`` on both s edges (the grooves) and 0 on the c edges. The
    discrete operator is
    symmetric negative definite; with the unknowns numbered across-fastest its band is the number of
    interior nodes across, so one banded Cholesky factorisation (``_band_cholesky_solve``) solves all
    sources.
    """
    s, c = grid.s, grid.c
    ds = s[1] - s[0]
    wide = grid.wide
    ci = c if wide else c[1:-1]
    si = s[1:-1]
    nc, ni = ci.size, si.size
    C, S = np.meshgrid(ci, si)  # (n_s interior, n_c interior): unknown k = i * nc + j
    a_s, a_c, b = (np.broadcast_to(v, S.shape) for v in grid.metric(C))
    h_e = thickness(S + 0.5 * ds, C)
    h_w = thickness(S - 0.5 * ds, C)
    g_e = a_s * h_e**3 / ds**2
    g_w = a_s * h_w**3 / ds**2
    diag = g_e + g_w
    g_n = np.zeros(S.shape)
    if not wide:
        dc = c[1] - c[0]
        g_n = grid.metric(C + 0.5 * dc)[1] * thickness(S, C + 0.5 * dc) ** 3 / dc**2
        g_s = grid.metric(C - 0.5 * dc)[1] * thickness(S, C - 0.5 * dc) ** 3 / dc**2
        diag = diag + g_n + g_s
    # lower banded storage of −A (positive definite): band[k, d] = (−A)[k, k − d]
    band = np.zeros((ni * nc, nc + 1))
    band[:, 0] = diag.ravel()
    if nc > 1:
        band[1:, 1] = -_shift_across(g_n)
    band[nc:, nc] = -g_e.ravel()[:-nc]
    rhs = [-(6.0 * b * (h_e - h_w) / ds), -(12.0 * b)]
    if supply_edges:
        edge = groove_pressure(ci, c[0], c[-1])
        b_supply = np.zeros(S.shape)
        b_supply[0, :] += g_w[0, :] * edge  # leading edge
        b_supply[-1, :] += g_e[-1, :] * edge  # trailing edge
        rhs.append(b_supply)
    sol = np.stack([r.ravel() for r in rhs], axis=1)
    _band_cholesky_solve(band, sol)
    out = []
    for k in range(len(rhs)):
        P = np.zeros((c.size, s.size))
        inner = sol[:, k].reshape(ni, nc).T
        if wide:
            P[:, 1:-1] = inner
        else:
            P[1:-1, 1:-1] = inner
        if k == 2:
            P[:, 0] = P[:, -1] = groove_pressure(c, c[0], c[-1])
        out.append(P)
    return out


GROOVE_RUNOUT = 0.1  # share of the radial width at each end of a groove over which its pressure falls to ambient


def groove_pressure(c, c0, c1):
    """Groove pressure / p_s along the radius: 1, falling linearly to 0 over the last ``GROOVE_RUNOUT``
    of the width at both ends, where the groove opens to the ambient at the inner and outer radius.
    A groove held at p_s right up to an edge at ambient would put a pressure jump at the pad corners,
    whose inflow grows without bound (logarithmically) as the grid is refined."""
    x = (np.asarray(c, dtype=float) - c0) / (c1 - c0)
    return np.clip(np.minimum(x, 1.0 - x) / GROOVE_RUNOUT, 0.0, 1.0)


def _shift_across(g_n):
    """Coupling of unknown k with k − 1 (its neighbour across): g_n of k − 1, none across a column edge."""
    up = g_n.copy()
    up[:, -1] = 0.0
    return up.ravel()[:-1]


@njit(cache=True)
def _band_cholesky_solve(band, rhs):
    """Solve A x = rhs in place for a symmetric positive definite A in lower band storage
    (band[k, d] = A[k, k − d], d ≤ u), overwriting ``band`` with its Cholesky factor. Cost N u² / 2:
    deterministic and single-threaded (a threaded LAPACK band solver was 100× slower on a loaded machine)."""
    n, w = band.shape
    u = w - 1
    for i in range(n):
        for d in range(min(i, u), 0, -1):
            j = i - d
            acc = band[i, d]
            # Σ_k L[i, k] L[j, k] over k < j inside both bands: k = i − e = j − (e − d)
            for e in range(d + 1, min(i, u) + 1):
                if e - d > u:
                    break
                acc -= band[i, e] * band[j, e - d]
            band[i, d] = acc / band[j, 0]
        acc = band[i, 0]
        for e in range(1, min(i, u) + 1):
            acc -= band[i, e] * band[i, e]
        band[i, 0] = math.sqrt(acc)
    m = rhs.shape[1]
    for c in range(m):
        for i in range(n):
            acc = rhs[i, c]
            for d in range(1, min(i, u) + 1):
                acc -= band[i, d] * rhs[i - d, c]
            rhs[i, c] = acc / band[i, 0]
        for i in range(n - 1, -1, -1):
            acc = rhs[i, c]
            for d in range(1, min(n - 1 - i, u) + 1):
                acc -= band[i + d, d] * rhs[i + d, c]
            rhs[i, c] = acc / band[i, 0]


def _trapezoid(x):
    w = np.full(x.size, x[1] - x[0] if x.size > 1 else 1.0)
    if x.size > 1:
        w[0] = w[-1] = 0.5 * w[1]
    return w


# ------------------------------------------------------------------------------------------------
# plane inclined slider (dimensionless; the reference case of the solver)


@dataclass(frozen=True)
class SliderPad:
    """Dimensionless performance of a plane inclined slider (one fixed pad, the runner moving at U).

    ``load = W h_min² / (μ U L² B)``; ``friction = F h_min / (μ U L B)``, the drag on the moving runner;
    ``x_cp`` the centre of pressure / L from the leading (inlet, h_max) edge; ``flow = Q / (U h_min B)``
    entering at the leading edge; ``p_max = p_max h_min² / (μ U L)``.
    """

    taper_ratio: float
    width_over_length: float
    load: float
    friction: float
    x_cp: float
    flow: float
    p_max: float

    @property
    def friction_coefficient_ratio(self) -> float:
        """μ_f L / h_min = F / W · L / h_min."""
        return self.friction / self.load


def slider_pad(taper_ratio: float, width_over_length: float = math.inf, n_along: int = 201,
               n_across: int = 101) -> SliderPad:
    """Plane inclined slider of taper ratio h_max / h_min (> 1) and width B / L (``inf``: infinitely wide)."""
    a = check_range("taper_ratio", taper_ratio, 1.0, lo_inclusive=False)
    try:
        bl = float(width_over_length)
    except (TypeError, ValueError):
        raise ParameterError(f"width_over_length must be a number, got {width_over_length!r}") from None
    if not bl > 0.0:
        raise ParameterError(f"width_over_length = {width_over_length!r} is outside the allowed range > 0 (inf: infinitely wide)")
    n_along = int(check_range("n_along", n_along, 5, 20001))
    n_across = int(check_range("n_across", n_across, 3, 20001))
    wide = math.isinf(bl)
    grid = _Grid(np.linspace(0.0, 1.0, n_along), np.array([0.5]) if wide else np.linspace(0.0, 1.0, n_across),
                 polar=False, lam2=0.0 if wide else 1.0 / bl**2)

    def thickness(s, c):
        return a - (a - 1.0) * s + 0.0 * c

    P = _solve_fields(grid, thickness, supply_edges=False)[0]
    ws = _trapezoid(grid.s)
    wc = np.ones(1) if wide else _trapezoid(grid.c)
    wa = wc[:, None] * ws[None, :]
    H = thickness(grid.s[None, :], grid.c[:, None])
    dP = np.gradient(P, grid.s, axis=1, edge_order=2)
    load = float(np.sum(wa * P))
    friction = float(np.sum(wa * (1.0 / H + 0.5 * H * dP)))
    x_cp = float(np.sum(wa * P * grid.s[None, :]) / load)
    flow = float(np.sum(wc * (0.5 * H[:, 0] - H[:, 0] ** 3 / 12.0 * dP[:, 0])))
    return SliderPad(a, bl, load, friction, x_cp, flow, float(P.max()))


# ------------------------------------------------------------------------------------------------
# sector pads and their table


@dataclass(frozen=True)
class SectorPads:
    """Fixed-geometry pads of one collar face (SI). ``taper_fraction`` f: share of the pad angle that is
    tapered, from the leading edge (1: plane inclined, < 1: tapered land with a flat land after it)."""

    inner_radius: float  # m
    outer_radius: float  # m
    n_pads: int
    groove_angle: float  # rad, each radial groove between two pads
    taper_depth: float  # m, δ at the leading edge
    taper_fraction: float = 0.8

    @property
    def pad_angle(self) -> float:
        return 2.0 * math.pi / self.n_pads - self.groove_angle

    def check(self, where: str = "axial_bearing") -> None:
        """ParameterError naming the model-file key for a geometry that cannot be built."""
        check_range(f"{where}.inner_diameter_mm", 2e3 * self.inner_radius, 0.0, lo_inclusive=False, unit=" mm")
        if not self.outer_radius > self.inner_radius:
            raise ParameterError(f"{where}.outer_diameter_mm = {2e3 * self.outer_radius:g} mm must be above "
                                 f"inner_diameter_mm = {2e3 * self.inner_radius:g} mm")
        n = check_range(f"{where}.pads", self.n_pads, 1, 64)
        if n != int(n):
            raise ParameterError(f"{where}.pads = {self.n_pads!r} must be a whole number of pads in [1, 64]")
        gap = 360.0 / n
        check_range(f"{where}.groove_angle_deg", math.degrees(self.groove_angle), 0.0, 0.8 * gap, unit="°")
        check_range(f"{where}.taper_depth_um", self.taper_depth * 1e6, 0.0, 1000.0, lo_inclusive=False, unit=" µm")
        check_range(f"{where}.taper_fraction", self.taper_fraction, 0.0, 1.0, lo_inclusive=False)


def _sector_grid(pads: SectorPads, n_theta: int, n_r: int) -> _Grid:
    rho_i = pads.inner_radius / pads.outer_radius
    return _Grid(np.linspace(0.0, pads.pad_angle, n_theta), np.linspace(rho_i, 1.0, n_r), polar=True)


def _taper_shape(pads: SectorPads):
    """(θ, ρ) -> the taper's share of H: max(0, 1 − θ / (f β))."""
    end = pads.taper_fraction * pads.pad_angle

    def shape(theta, rho):
        return np.maximum(0.0, 1.0 - theta / end) + 0.0 * rho

    return shape


TABLE_H_MIN, TABLE_H_MAX, TABLE_N = 0.01, 100.0, 41

# Each tabulated quantity q(H) is stored as q · norm(H) with a norm that makes it O(1) at both ends of the
# range (H → 0: the flat land dominates; H → ∞: a nearly parallel film), so that linear interpolation in
# ln H is accurate; the kernel divides by the norm at the actual H.  Index: NORM_* below.
NORM_WEDGE, NORM_SQUEEZE, NORM_COUETTE, NORM_Q_C, NORM_Q_W, NORM_Q_SQ, NORM_Q_S = range(7)


@njit(cache=True)
def table_norm(kind, H):
    """The normalisation factor of tabulated quantity ``kind`` (NORM_*) at H = h_min / δ."""
    if kind == NORM_WEDGE:
        return H * H * (1.0 + H)
    if kind == NORM_SQUEEZE:
        return H * H * H
    if kind == NORM_COUETTE:
        return H
    if kind == NORM_Q_C:
        return 1.0 / (1.0 + H)
    if kind == NORM_Q_W:
        return (H / (1.0 + H)) ** 2
    if kind == NORM_Q_SQ:
        return (H / (1.0 + H)) ** 3
    return 1.0 / (1.0 + H) ** 3  # NORM_Q_S


@dataclass(frozen=True)
class SectorTable:
    """Dimensionless quantities of one pad over H = h_min / δ (log-spaced ``H``), nodes (n_r, n_theta),
    each stored times ``table_norm`` (see there).

    Unnormalised meaning, all with H = h / δ, ρ = r / r_o, p = μ ω r_o²/δ² P_w + μ ḣ r_o²/δ³ P_sq + p_s P_s:
    ``wedge`` P_w, ``squeeze`` P_sq, ``supply`` P_s; ``torque_weights`` T (independent of H) and
    ``torque_edge`` e with the pressure-flow share of the drag torque = r_o² δ (Σ T p + e p_s): by parts,
    ∫∫ (H/2) ρ ∂θp dρ dθ = −∫∫ (ρ/2) ∂θH p dρ dθ + [∫ (H/2) ρ p dρ] over θ = 0 … β, the edges at the
    groove pressure (``groove_pressure``) and H dropping by the taper's 1 from the leading edge to the
    trailing one; ``couette_torque`` ∫ ρ³ / H dρ dθ (drag torque μ ω r_o⁴ / δ times
    it); ``inflow_*`` the leading-edge inflow, Couette and of each pressure share, in units of ω r_o² δ,
    ω r_o² δ, ḣ r_o², δ³ p_s / μ; ``area`` the node weights of ∫ ρ dρ dθ (area / r_o²); ``shape`` the
    taper's share of H at each node.
    """

    pads: SectorPads
    H: np.ndarray
    rho: np.ndarray
    theta: np.ndarray
    shape: np.ndarray
    area: np.ndarray
    wedge: np.ndarray
    squeeze: np.ndarray
    supply: np.ndarray
    torque_weights: np.ndarray
    torque_edge: float
    couette_torque: np.ndarray
    inflow_couette: np.ndarray
    inflow_wedge: np.ndarray
    inflow_squeeze: np.ndarray
    inflow_supply: np.ndarray


def _theta_derivative_matrix(theta):
    """The (n, n) matrix D with P @ D = np.gradient(P, theta, axis=1, edge_order=2)."""
    return np.gradient(np.eye(theta.size), theta, axis=1, edge_order=2)


def sector_fields(pads: SectorPads, H_min: float, n_theta: int = 31, n_r: int = 15):
    """Unnormalised (P_w, P_sq, P_s) of one pad at H = h_min / δ, with the grid θ, ρ: for tests and plots."""
    grid = _sector_grid(pads, n_theta, n_r)
    shape = _taper_shape(pads)
    return _solve_fields(grid, lambda t, r: H_min + shape(t, r), supply_edges=True), grid.s, grid.c


REFINE = 3  # the table's fields are solved on a grid REFINE times finer than the kernel's nodes


def sector_table(pads: SectorPads, n_theta: int = 31, n_r: int = 15, where: str = "axial_bearing") -> SectorTable:
    """The table of one pad (both faces of a bearing share it when their pads are alike), built once per
    geometry (about 1 s) and kept in the user cache (``dbstore.cached_arrays``, keyed by the geometry, the
    grid and this file's source): it was 1.7 s of every ``turbobearing runup tc-ffrb`` on the loaded machine.

    The fields are solved on a grid ``REFINE`` times finer and sampled at the kernel's (n_r, n_theta)
    nodes; every integral (loads, torques, flows) comes from the fine grid, and each sampled field is
    scaled so that the kernel's node quadrature gives the fine-grid load exactly: the kernel's coarse
    nodes then cost nothing in accuracy while the film is full, and only shape the truncated field of a
    separating film.
    """
    pads.check(where)
    n_theta = int(check_range(f"{where}.grid[0]", n_theta, 5, 201))
    n_r = int(check_range(f"{where}.grid[1]", n_r, 3, 201))
    return _cached_table(pads, n_theta, n_r)


@functools.lru_cache(maxsize=16)
def _cached_table(pads: SectorPads, n_theta: int, n_r: int) -> SectorTable:
    from turbobearing.film.dbstore import cached_arrays

    names = [f.name for f in dataclasses.fields(SectorTable) if f.name != "pads"]
    settings = {"pads": dataclasses.asdict(pads), "grid": [n_theta, n_r], "source": _SOURCE_HASH}

    def build():
        t = _build_table(pads, n_theta, n_r)
        return {n: getattr(t, n) for n in names}

    arrays = cached_arrays("thrust-sector", settings, build)
    return SectorTable(pads, **{n: float(arrays[n]) if arrays[n].ndim == 0 else arrays[n] for n in names})


_SOURCE_HASH = hashlib.sha1(Path(__file__).read_bytes()).hexdigest()[:16]


def _build_table(pads: SectorPads, n_theta: int, n_r: int) -> SectorTable:
    fine = _sector_grid(pads, REFINE * (n_theta - 1) + 1, REFINE * (n_r - 1) + 1)
    theta, rho = fine.s, fine.c
    shape_fn = _taper_shape(pads)
    shape = shape_fn(theta[None, :], rho[:, None])
    wr = _trapezoid(rho)
    w2 = wr[:, None] * _trapezoid(theta)[None, :]
    D = _theta_derivative_matrix(theta)
    # the kernel's nodes and their quadrature weights
    pick = (slice(None, None, REFINE), slice(None, None, REFINE))
    rho_c, theta_c = rho[::REFINE], theta[::REFINE]
    area_c = (_trapezoid(rho_c) * rho_c)[:, None] * _trapezoid(theta_c)[None, :]
    Hs = np.geomspace(TABLE_H_MIN, TABLE_H_MAX, TABLE_N)
    fields = np.empty((3, Hs.size, n_r, n_theta))
    scalars = np.empty((5, Hs.size))
    norms = (NORM_WEDGE, NORM_SQUEEZE, None)
    for k, Hm in enumerate(Hs):
        P = np.stack(_solve_fields(fine, lambda t, r: Hm + shape_fn(t, r), supply_edges=True))
        H = Hm + shape
        scalars[0, k] = np.sum(w2 * rho[:, None] ** 3 / H) * table_norm(NORM_COUETTE, Hm)
        lead = np.einsum("mrj,j->mr", P, D[:, 0])  # ∂θP at the leading edge
        h0 = H[:, 0]
        scalars[1, k] = np.sum(wr * 0.5 * rho * h0) * table_norm(NORM_Q_C, Hm)
        for m, kind in enumerate((NORM_Q_W, NORM_Q_SQ, NORM_Q_S)):
            scalars[2 + m, k] = -np.sum(wr * h0**3 / (12.0 * rho) * lead[m]) * table_norm(kind, Hm)
        for m in range(3):
            coarse = P[m][pick]
            exact = np.sum(w2 * rho[:, None] * P[m])
            quad = np.sum(area_c * coarse)
            fields[m, k] = coarse * (exact / quad if quad != 0.0 else 1.0)
            if norms[m] is not None:
                fields[m, k] *= table_norm(norms[m], Hm)
    # −(ρ/2) ∂θH dρ dθ on the kernel's nodes: ∂θH dθ over each node's cell is the drop of the taper across
    # it (exact where the taper ends inside a cell)
    edges = np.concatenate([[0.0], 0.5 * (theta_c[1:] + theta_c[:-1]), [theta_c[-1]]])
    torque_weights = -0.5 * (rho_c * _trapezoid(rho_c))[:, None] * np.diff(shape_fn(edges, 0.0))[None, :]
    torque_edge = -0.5 * float(np.sum(wr * rho * groove_pressure(rho, rho[0], rho[-1])))
    return SectorTable(pads, Hs, rho_c, theta_c, shape[pick], area_c, fields[0], fields[1], fields[2],
                       torque_weights, torque_edge, *scalars)


# ------------------------------------------------------------------------------------------------
# packed table and the compiled face kernel

# header of the packed table
(T_NR, T_NT, T_NH, T_LNH0, T_DLNH, T_RO, T_DELTA, T_NPADS, T_R_MEAN, T_SIGMA, T_KE, T_MU_C,
 T_TORQUE_EDGE, T_OFF_SHAPE, T_OFF_AREA, T_OFF_W, T_OFF_SQ, T_OFF_S, T_OFF_TW, T_OFF_TC, T_OFF_QC, T_OFF_QW,
 T_OFF_QSQ, T_OFF_QS, N_T_HEAD) = range(25)

# outputs of one face
(F_FORCE, F_TORQUE, F_POWER, F_FLOW, F_HMIN, F_PMAX, F_CONTACT_FORCE, F_CONTACT, F_CAV, N_FACE_OUT) = range(10)
FACE_OUT_NAMES = ("force", "friction_torque", "power_loss", "oil_flow", "h_min", "p_max", "contact_force",
                  "contact", "cavitated_fraction")
FACE_OUT_UNITS = ("N", "N*m", "W", "m^3/s", "m", "Pa", "N", "-", "-")
assert len(FACE_OUT_NAMES) == N_FACE_OUT


def pack_table(table: SectorTable, contact=None) -> np.ndarray:
    """Flat float64 parameter block of ``thrust_face``; ``contact``: the Greenwood–Tripp block of
    ``film.contact.pack_contact`` ([sigma, K E', mu_c]; None or sigma = 0: no asperity contact)."""
    pads = table.pads
    n_h, n_r, n_t = table.wedge.shape
    blocks = [table.shape, table.area, table.wedge, table.squeeze, table.supply, table.torque_weights,
              table.couette_torque, table.inflow_couette, table.inflow_wedge, table.inflow_squeeze,
              table.inflow_supply]
    offs = np.cumsum([N_T_HEAD] + [b.size for b in blocks])[:-1]
    head = np.zeros(N_T_HEAD)
    head[T_NR], head[T_NT], head[T_NH] = n_r, n_t, n_h
    head[T_LNH0] = math.log(table.H[0])
    head[T_DLNH] = math.log(table.H[1] / table.H[0])
    head[T_RO] = pads.outer_radius
    head[T_DELTA] = pads.taper_depth
    head[T_NPADS] = pads.n_pads
    head[T_R_MEAN] = 0.5 * (pads.inner_radius + pads.outer_radius)
    head[T_TORQUE_EDGE] = table.torque_edge
    if contact is not None:
        head[T_SIGMA], head[T_KE], head[T_MU_C] = contact
    head[T_OFF_SHAPE:T_OFF_QS + 1] = offs
    return np.concatenate([head] + [b.ravel() for b in blocks])


@njit(cache=True)
def _lerp(prm, off, k, f):
    return (1.0 - f) * prm[off + k] + f * prm[off + k + 1]


@njit(cache=True)
def thrust_face(prm, h_min, h_dot, omega, mu, p_s, out):
    """One collar face with all its pads: fills ``out[0:N_FACE_OUT]`` (F_* layout).

    h_min: land film thickness (m; may be ≤ 0 when the surfaces overlap), h_dot its rate (m/s; > 0
    opening), omega the runner speed relative to the pads (rad/s; a negative speed meets the taper from
    its far end, a diverging film that cavitates), mu the viscosity (Pa s), p_s the supply pressure in the
    grooves (Pa, gauge). ``F_FORCE`` ≥ 0 pushes the runner away from the pads; ``F_TORQUE`` is the torque
    on the runner about its axis (opposing ω); ``F_POWER`` = −torque ω ≥ 0.
    """
    n_r = int(prm[T_NR])
    n_t = int(prm[T_NT])
    n_h = int(prm[T_NH])
    nn = n_r * n_t
    ro = prm[T_RO]
    delta = prm[T_DELTA]
    n_pads = prm[T_NPADS]
    lnh0 = prm[T_LNH0]
    dln = prm[T_DLNH]
    # hydrodynamics at h clamped into the table (below it the asperities carry the load)
    h_lo = math.exp(lnh0) * delta
    h_hi = math.exp(lnh0 + (n_h - 1) * dln) * delta
    h = min(max(h_min, h_lo), h_hi)
    H = h / delta
    x = (math.log(H) - lnh0) / dln
    k = min(max(int(x), 0), n_h - 2)
    f = x - k
    cw = mu * omega * ro * ro / (delta * delta) / table_norm(NORM_WEDGE, H)
    csq = mu * h_dot * ro * ro / (delta * delta * delta) / table_norm(NORM_SQUEEZE, H)
    o_w = int(prm[T_OFF_W]) + k * nn
    o_sq = int(prm[T_OFF_SQ]) + k * nn
    o_s = int(prm[T_OFF_S]) + k * nn
    o_tw = int(prm[T_OFF_TW])
    o_a = int(prm[T_OFF_AREA])
    o_sh = int(prm[T_OFF_SHAPE])
    sigma = prm[T_SIGMA]
    ke = prm[T_KE]
    contact_on = sigma > 0.0 and h_min < 6.0 * sigma
    g = 1.0 - f
    force = 0.0
    tq = 0.0
    pmax = 0.0
    cav = 0.0
    total_area = 0.0
    fc = 0.0
    for i in range(nn):
        p = (g * (cw * prm[o_w + i] + csq * prm[o_sq + i] + p_s * prm[o_s + i])
             + f * (cw * prm[o_w + nn + i] + csq * prm[o_sq + nn + i] + p_s * prm[o_s + nn + i]))
        area = prm[o_a + i]
        total_area += area
        if p > 0.0:
            force += area * p
            tq += prm[o_tw + i] * p
            if p > pmax:
                pmax = p
        elif p < 0.0:
            cav += area
        if contact_on:
            fc += area * asperity_pressure(h_min + delta * prm[o_sh + i], sigma, ke)
    # drag on the runner: Couette shear and pressure flow over the pads (seed-000 style film friction),
    # plus the boundary friction of the asperities at the mean radius
    tc = _lerp(prm, int(prm[T_OFF_TC]), k, f) / table_norm(NORM_COUETTE, H)
    drag = (mu * omega * ro**4 / delta * tc + ro * ro * delta * (tq + prm[T_TORQUE_EDGE] * p_s)) * n_pads
    f_cont = fc * ro * ro * n_pads
    sgn = 1.0 if omega > 0.0 else (-1.0 if omega < 0.0 else 0.0)
    drag += prm[T_MU_C] * f_cont * prm[T_R_MEAN] * sgn
    qc = _lerp(prm, int(prm[T_OFF_QC]), k, f) / table_norm(NORM_Q_C, H)
    qw = _lerp(prm, int(prm[T_OFF_QW]), k, f) / table_norm(NORM_Q_W, H)
    qsq = _lerp(prm, int(prm[T_OFF_QSQ]), k, f) / table_norm(NORM_Q_SQ, H)
    qs = _lerp(prm, int(prm[T_OFF_QS]), k, f) / table_norm(NORM_Q_S, H)
    flow = omega * ro * ro * delta * (qc + qw) + h_dot * ro * ro * qsq + delta**3 * p_s / mu * qs
    out[F_FORCE] = force * ro * ro * n_pads + f_cont
    out[F_TORQUE] = -drag
    out[F_POWER] = drag * omega
    out[F_FLOW] = max(flow, 0.0) * n_pads
    out[F_HMIN] = h_min
    out[F_PMAX] = pmax
    out[F_CONTACT_FORCE] = f_cont
    out[F_CONTACT] = 1.0 if (f_cont > 0.0 or h_min < h_lo) else 0.0
    out[F_CAV] = cav / total_area if total_area > 0.0 else 0.0
