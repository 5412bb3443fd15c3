"""Full-floating ring bearing: journal | inner film | floating ring | outer film | housing.

The ring has its own states: position and velocity (x, y, vx, vy), spin ω_R, and the two film
temperatures (first-order thermal lags). Per evaluation:

* operating clearances from the thermal expansion of shaft, ring and housing (seed 003 Table 3 and its
  coefficients): the ring at its node temperature of the heat-path network (``ffrb_thermal``), the
  shaft and housing at their given temperatures (or, when not given, that of the adjacent film);
* viscosities from the oil's Walther law at the film temperatures, or held at a value the model file
  gives for the film (``viscosity_mPas``; the film temperature still follows the heat paths);
* inner film (journal in ring, surfaces spinning at Ω_J and ω_R) and outer film (ring in housing,
  ω_R and 0) from their film models; a central circumferential groove splits a short or table film
  into two lands (``film.lands``);
* oil reaches the inner film through the ring's feed holes; the centrifugal head of the spinning ring
  lowers the pressure at their inner end (seed 003 Eq. 10 for a ring spinning about its own axis):
  p_i = p_s − ρ ω_R² (r_o² − r_i²) / 2 (a negative value means the holes run dry: p_i = 0, flagged);
* ring translation m r̈ = −F_inner + F_outer − m g ŷ, ring spin I ω̇ = T_inner,ring + T_outer,ring;
* film temperatures: equilibrium of the heat-path network of ``ffrb_thermal`` (side-flow convection,
  journal, ring conduction between the films, housing), reached with the time constant τ
  (τ dT/dt = T_eq − T); a film temperature the model file prescribes (a number or a table over shaft
  speed) is used as given.
"""

from __future__ import annotations

import math
from contextlib import contextmanager

import numpy as np
from numba import njit

from turbobearing.bearings import ffrb_thermal as th_
from turbobearing.bearings.interface import (
    FLOATING_RING, KIN_HVX, KIN_HVY, KIN_HX, KIN_HY, KIN_JVX, KIN_JVY, KIN_JX, KIN_JY, KIN_OMEGA,
    OUT_FX, OUT_FY, OUT_FZ, OUT_HFX, OUT_HFY, OUT_HFZ, OUT_HTZ, OUT_TZ, N_FORCE, Bearing, SteadyState, kinematics,
)
from turbobearing.bearings.specs import FloatingRingSpec
from turbobearing.errors import ParameterError, TurbobearingError
from turbobearing.film import outputs as fo
from turbobearing.film.contact import pack_contact
from turbobearing.film.direct_flat import set_member_angles_flat
from turbobearing.film.dispatch import DIRECT, FILM_MODEL_IDS
from turbobearing.film.lands import feed_length, grooved_film
from turbobearing.film.short import feed_line_flow, pack_short
from turbobearing.lubricant import T_MAX_C, T_MIN_C, oil_density, oil_dynamic_viscosity, oil_heat_capacity
from turbobearing.units import ZERO_CELSIUS

# --- packed parameters ----------------------------------------------------------------------------
(P_MASS, P_IP, P_G, P_DI, P_LI, P_CI, P_DO, P_LO, P_CO, P_OIL_A, P_OIL_B, P_OIL_RHO, P_PS, P_TS,
 P_HOLES, P_SIGMA_I, P_SIGMA_O, P_MODEL_I, P_MODEL_O, P_GROOVE_I, P_GROOVE_O, P_OFF_I, P_LEN_I, P_OFF_O,
 P_LEN_O, P_WS_I, P_WSLEN_I, P_WS_O, P_WSLEN_O, P_OFF_TH, P_LEN_TH,
 P_MU_I, P_MU_O,  # fixed film viscosities (Pa s; NaN: the oil's Walther law at the film temperature)
 N_HEAD) = range(34)
_OIL_LO, _OIL_HI = T_MIN_C + ZERO_CELSIUS, T_MAX_C + ZERO_CELSIUS

# --- states ---------------------------------------------------------------------------------------
S_X, S_Y, S_VX, S_VY, S_W, S_TI, S_TO, S_ANG = range(8)
STATE_NAMES = ("ring.x", "ring.y", "ring.vx", "ring.vy", "ring.speed", "inner.temperature", "outer.temperature",
               "ring.angle")
STATE_UNITS = ("m", "m", "m/s", "m/s", "rad/s", "K", "K", "rad")

# --- diagnostics (after the N_FORCE force outputs) -----------------------------------------------
_DIAG = (
    ("ring.speed", "rad/s"), ("ring.speed_ratio", "-"), ("ring.x", "m"), ("ring.y", "m"),
    ("inner.eps", "-"), ("outer.eps", "-"), ("inner.h_min", "m"), ("outer.h_min", "m"),
    ("inner.h_min_sigma", "-"), ("outer.h_min_sigma", "-"), ("inner.p_max", "Pa"), ("outer.p_max", "Pa"),
    ("inner.temperature", "K"), ("outer.temperature", "K"), ("inner.viscosity", "Pa*s"), ("outer.viscosity", "Pa*s"),
    ("inner.power_loss", "W"), ("outer.power_loss", "W"), ("power_loss", "W"),
    ("inner.side_flow", "m^3/s"), ("outer.side_flow", "m^3/s"), ("oil_flow", "m^3/s"),
    ("inner.clearance", "m"), ("outer.clearance", "m"), ("inner.supply_pressure", "Pa"),
    ("inner.cavitated_fraction", "-"), ("outer.cavitated_fraction", "-"),
    ("inner.contact", "-"), ("outer.contact", "-"), ("feed_starved", "-"),
    # heat paths (ffrb_thermal): part temperatures, heat flows out of the films, inlet mixing
    ("ring.temperature", "K"), ("shaft.temperature", "K"), ("shaft.journal_temperature", "K"), ("housing.temperature", "K"),
    ("inner.heat_to_oil", "W"), ("outer.heat_to_oil", "W"), ("inner.heat_to_shaft", "W"),
    ("outer.heat_to_housing", "W"), ("ring.heat_conducted", "W"),
    ("inner.inlet_temperature", "K"), ("inner.outlet_temperature", "K"),
    ("outer.inlet_temperature", "K"), ("outer.outlet_temperature", "K"),
    ("oil_temperature_out_of_range", "-"),
)
DIAG_NAMES = tuple(n for n, _ in _DIAG)
DIAG_UNITS = tuple(u for _, u in _DIAG)
D = {name: N_FORCE + i for i, name in enumerate(DIAG_NAMES)}
(D_WR, D_RATIO, D_RX, D_RY, D_EPS_I, D_EPS_O, D_HMIN_I, D_HMIN_O, D_HS_I, D_HS_O, D_PMAX_I, D_PMAX_O,
 D_T_I, D_T_O, D_MU_I, D_MU_O, D_P_I, D_P_O, D_P, D_Q_I, D_Q_O, D_Q, D_C_I, D_C_O, D_PFEED, D_CAV_I,
 D_CAV_O, D_CONT_I, D_CONT_O, D_STARVED, D_T_RING, D_T_SHAFT, D_T_JOURNAL, D_T_HOUSING, D_HEAT_OIL_I, D_HEAT_OIL_O,
 D_HEAT_SHAFT, D_HEAT_HOUSING, D_HEAT_RING, D_TIN_I, D_TOUT_I, D_TIN_O, D_TOUT_O,
 D_OIL_RANGE) = [D[n] for n in DIAG_NAMES]
N_OUT = N_FORCE + len(DIAG_NAMES)

# Convergence tolerance of the direct Reynolds films (largest change per sweep relative to the pressure
# range). The film force must be a smooth function of the kinematics to well below what the callers'
# finite differences resolve: the time integrator's Jacobian perturbs a journal or ring position by
# 1e-7 of max(|x|, 1 µm), i.e. down to ~1e-8 of the clearance (a force change of ~1e-8 of the force),
# and the steady-state root finder by ~1e-8 of its unknowns. The solution left by the iteration is off by
# a few times the tolerance (SOR converges geometrically at ~0.85 per sweep), so 1e-11 keeps the
# solver's error two to three decades under those differences (measured: d F/d x at a 1e-13 m step
# within 0.1 %; at 1e-9 it was 8 % off and the steady-state solver failed to converge).
DIRECT_FILM_TOL = 1e-11
# That tolerance is needed only for the differences of the Jacobian's perturbed calls, which the film
# answers as near calls (``film.direct``, "Two tolerances"); every other call is solved to this one.
# Measured on tc-ffrb at 100 krpm, 360 revolutions (benchmarks/bench_reynolds_system.py): ring speed
# ratios, the 907 Hz sub-synchronous line and the nose peak-to-peak move by less than between
# DIRECT_FILM_TOL 1e-11 and 1e-12 (p2p 78.82 um against 78.86 / 78.74 um), at 1e-8 alike.
DIRECT_FILM_TOL_FAR = 1e-7


@njit(cache=True)
def thermal_block(p):
    return p[int(p[P_OFF_TH]):int(p[P_OFF_TH]) + int(p[P_LEN_TH])]


@njit(cache=True)
def film_temperatures(p, state, speed):
    """(T_i, T_o) the films run at: the prescribed temperatures where the model file gives them, else the states."""
    th = thermal_block(p)
    fix_i = th_.given_temperature(th, th_.TH_INNER, speed)
    fix_o = th_.given_temperature(th, th_.TH_OUTER, speed)
    return (state[S_TI] if fix_i != fix_i else fix_i), (state[S_TO] if fix_o != fix_o else fix_o)


@njit(cache=True)
def film_viscosity(p, slot, t):
    """Dynamic viscosity (Pa s) of a film at temperature t (K): the fixed value in ``p[slot]`` if given,
    else the oil's Walther law."""
    return p[slot] if p[slot] == p[slot] else oil_dynamic_viscosity(p[P_OIL_A:P_OIL_RHO + 1], t)


@njit(cache=True)
def operating_geometry(p, t_inner, t_outer, speed):
    """(D_i, c_i, D_o, c_o) at the film temperatures: thermal growth of shaft, ring (its node temperature
    between the films) and housing at their temperatures for shaft ``speed``."""
    th = thermal_block(p)
    t_shaft, t_ring, t_house = th_.part_temperatures(th, p[P_OIL_RHO], speed, t_inner, t_outer)
    grow_s = th[th_.TH_ALPHA_S] * (t_shaft - th[th_.TH_T_REF])
    grow_r = th[th_.TH_ALPHA_R] * (t_ring - th[th_.TH_T_REF])
    grow_h = th[th_.TH_ALPHA_H] * (t_house - th[th_.TH_T_REF])
    r_j = 0.5 * p[P_DI]
    r_ri = r_j + p[P_CI]  # ring bore
    r_ro = 0.5 * p[P_DO]  # ring outer surface
    r_h = r_ro + p[P_CO]  # housing bore
    c_i = r_ri * (1.0 + grow_r) - r_j * (1.0 + grow_s)
    c_o = r_h * (1.0 + grow_h) - r_ro * (1.0 + grow_r)
    return 2.0 * r_j * (1.0 + grow_s), c_i, 2.0 * r_ro * (1.0 + grow_r), c_o


@njit(cache=True)
def floating_ring_kernel(p, ws, state, kin, dstate, out):
    w_j = kin[KIN_OMEGA]
    t_i, t_o = film_temperatures(p, state, w_j)
    d_i, c_i, d_o, c_o = operating_geometry(p, t_i, t_o, w_j)
    mu_i = film_viscosity(p, P_MU_I, t_i)
    mu_o = film_viscosity(p, P_MU_O, t_o)
    w_r = state[S_W]

    # centrifugal head across the feed holes (hole ends at the ring bore and the ring outer surface)
    p_feed = 0.0
    starved = 0.0
    if p[P_HOLES] > 0.0:
        r_in = 0.5 * d_i + c_i
        r_out = 0.5 * d_o
        p_feed = p[P_PS] - 0.5 * oil_density(p[P_OIL_RHO], t_o) * w_r * w_r * (r_out * r_out - r_in * r_in)
        if p_feed < 0.0:
            p_feed = 0.0
            starved = 1.0

    fi = np.empty(fo.N_OUT)
    fo_ = np.empty(fo.N_OUT)
    oi, li, oo, lo = int(p[P_OFF_I]), int(p[P_LEN_I]), int(p[P_OFF_O]), int(p[P_LEN_O])
    wi, wli, wo, wlo = int(p[P_WS_I]), int(p[P_WSLEN_I]), int(p[P_WS_O]), int(p[P_WSLEN_O])
    model_i = int(p[P_MODEL_I])
    model_o = int(p[P_MODEL_O])
    # grooves and holes of the ring turn with it (the journal carries none)
    if model_i == DIRECT:
        set_member_angles_flat(p[oi:oi + li], ws[wi:wi + wli], 0.0, state[S_ANG])
    if model_o == DIRECT:
        set_member_angles_flat(p[oo:oo + lo], ws[wo:wo + wlo], state[S_ANG], 0.0)
    grooved_film(model_i, p[P_GROOVE_I],
                 kin[KIN_JX] - state[S_X], kin[KIN_JY] - state[S_Y],
                 kin[KIN_JVX] - state[S_VX], kin[KIN_JVY] - state[S_VY],
                 w_j, w_r, d_i, p[P_LI], c_i, mu_i, p_feed, p[oi:oi + li], ws[wi:wi + wli], fi)
    grooved_film(model_o, p[P_GROOVE_O],
                 state[S_X] - kin[KIN_HX], state[S_Y] - kin[KIN_HY],
                 state[S_VX] - kin[KIN_HVX], state[S_VY] - kin[KIN_HVY],
                 w_r, 0.0, d_o, p[P_LO], c_o, mu_o, p[P_PS], p[oo:oo + lo], ws[wo:wo + wlo], fo_)

    # oil supplied at the film mid-plane (feed holes or groove) leaves both ends as Poiseuille flow; on an
    # ungrooved fast film the supply pressure adds to the hydrodynamic peak (an upper bound of the
    # superposed field; grooved lands carry it in their field). The direct Reynolds films carry their
    # supply features themselves.
    if p_feed > 0.0 and model_i != DIRECT:
        fi[fo.Q_SIDE] += feed_line_flow(0.5 * d_i, feed_length(p[P_LI], p[P_GROOVE_I]), c_i, mu_i, p_feed, fi[fo.EPS])
        if p[P_GROOVE_I] == 0.0:
            fi[fo.P_MAX] += p_feed
    if p[P_PS] > 0.0 and model_o != DIRECT:
        fo_[fo.Q_SIDE] += feed_line_flow(0.5 * d_o, feed_length(p[P_LO], p[P_GROOVE_O]), c_o, mu_o, p[P_PS], fo_[fo.EPS])
        if p[P_GROOVE_O] == 0.0:
            fo_[fo.P_MAX] += p[P_PS]

    m = p[P_MASS]
    dstate[S_X] = state[S_VX]
    dstate[S_Y] = state[S_VY]
    dstate[S_VX] = (fo_[fo.FX] - fi[fo.FX]) / m
    dstate[S_VY] = (fo_[fo.FY] - fi[fo.FY]) / m - p[P_G]
    dstate[S_W] = (fi[fo.T_OUTER] + fo_[fo.T_INNER]) / p[P_IP]
    dstate[S_ANG] = w_r

    # heat paths (ffrb_thermal): the film temperatures relax to the network's equilibrium
    t_s = p[P_TS]
    rho = p[P_OIL_RHO]
    th = thermal_block(p)
    hb = np.empty(th_.N_HB)
    th_.heat_balance(th, rho, w_j, t_s, oil_density(rho, t_i) * oil_heat_capacity(rho, t_i) * fi[fo.Q_SIDE],
                     oil_density(rho, t_o) * oil_heat_capacity(rho, t_o) * fo_[fo.Q_SIDE], fi[fo.POWER], fo_[fo.POWER],
                     t_i, t_o, hb)
    dstate[S_TI] = (hb[th_.HB_TEQ_I] - state[S_TI]) / th[th_.TH_TAU]
    dstate[S_TO] = (hb[th_.HB_TEQ_O] - state[S_TO]) / th[th_.TH_TAU]

    out[OUT_FX] = fi[fo.FX]
    out[OUT_FY] = fi[fo.FY]
    out[2] = fi[fo.MX]
    out[3] = fi[fo.MY]
    out[OUT_TZ] = fi[fo.T_INNER]
    out[OUT_HFX] = -fo_[fo.FX]
    out[OUT_HFY] = -fo_[fo.FY]
    out[OUT_HTZ] = fo_[fo.T_OUTER]
    out[OUT_FZ] = 0.0
    out[OUT_HFZ] = 0.0
    out[D_WR] = w_r
    out[D_RATIO] = w_r / w_j if w_j != 0.0 else 0.0
    out[D_RX] = state[S_X]
    out[D_RY] = state[S_Y]
    out[D_EPS_I] = fi[fo.EPS]
    out[D_EPS_O] = fo_[fo.EPS]
    out[D_HMIN_I] = fi[fo.H_MIN]
    out[D_HMIN_O] = fo_[fo.H_MIN]
    out[D_HS_I] = fi[fo.H_MIN] / p[P_SIGMA_I] if p[P_SIGMA_I] > 0.0 else np.inf
    out[D_HS_O] = fo_[fo.H_MIN] / p[P_SIGMA_O] if p[P_SIGMA_O] > 0.0 else np.inf
    out[D_PMAX_I] = fi[fo.P_MAX]
    out[D_PMAX_O] = fo_[fo.P_MAX]
    out[D_T_I] = t_i
    out[D_T_O] = t_o
    out[D_MU_I] = mu_i
    out[D_MU_O] = mu_o
    out[D_P_I] = fi[fo.POWER]
    out[D_P_O] = fo_[fo.POWER]
    out[D_P] = fi[fo.POWER] + fo_[fo.POWER]
    out[D_Q_I] = fi[fo.Q_SIDE]
    out[D_Q_O] = fo_[fo.Q_SIDE]
    out[D_Q] = fi[fo.Q_SIDE] + fo_[fo.Q_SIDE]
    out[D_C_I] = c_i
    out[D_C_O] = c_o
    out[D_PFEED] = p_feed
    out[D_CAV_I] = fi[fo.CAV_FRAC]
    out[D_CAV_O] = fo_[fo.CAV_FRAC]
    out[D_CONT_I] = fi[fo.CONTACT]
    out[D_CONT_O] = fo_[fo.CONTACT]
    out[D_STARVED] = starved
    out[D_T_RING] = hb[th_.HB_T_RING]
    out[D_T_SHAFT] = hb[th_.HB_T_SHAFT]
    out[D_T_JOURNAL] = hb[th_.HB_T_JOURNAL]
    out[D_T_HOUSING] = hb[th_.HB_T_HOUSING]
    out[D_HEAT_OIL_I] = hb[th_.HB_CONV_I]
    out[D_HEAT_OIL_O] = hb[th_.HB_CONV_O]
    out[D_HEAT_SHAFT] = hb[th_.HB_TO_SHAFT]
    out[D_HEAT_HOUSING] = hb[th_.HB_TO_HOUSING]
    out[D_HEAT_RING] = hb[th_.HB_THROUGH_RING]
    # Couette flow carried round past the feed (lands only, for a grooved film)
    q_c_i = 0.25 * abs(w_j + w_r) * d_i * c_i * feed_length(p[P_LI], p[P_GROOVE_I])
    q_c_o = 0.25 * abs(w_r) * d_o * c_o * feed_length(p[P_LO], p[P_GROOVE_O])
    out[D_TIN_I], out[D_TOUT_I] = th_.inlet_outlet(t_i, t_s, fi[fo.Q_SIDE], q_c_i)
    out[D_TIN_O], out[D_TOUT_O] = th_.inlet_outlet(t_o, t_s, fo_[fo.Q_SIDE], q_c_o)
    hot = max(t_i, t_o, hb[th_.HB_TEQ_I], hb[th_.HB_TEQ_O])
    cold = min(t_i, t_o, hb[th_.HB_TEQ_I], hb[th_.HB_TEQ_O])
    out[D_OIL_RANGE] = 1.0 if (hot > _OIL_HI or cold < _OIL_LO) else 0.0


def _refuse_unrepresentable(film, model, where, feed_holes):
    """The short and table films represent a central supply groove (two lands) and a mid-plane feed line;
    anything else would be silently ignored: refuse it, naming the key."""
    fast = f"{where}.film = {model!r}"
    if film.axial_grooves:
        raise ParameterError(f"{fast} cannot represent axial grooves ({where}.axial_groove): use film = 'reynolds'")
    allowed = ("reynolds", "none") if model == "short" else ("reynolds",)
    if film.cavitation not in allowed:
        raise ParameterError(f"{fast} has the cavitation conditions {', '.join(repr(a) for a in allowed)} only; "
                             f"{where}.cavitation = {film.cavitation!r} needs film = 'reynolds'")
    if feed_holes is not None and feed_holes.axial_position != 0.0:
        raise ParameterError(f"{fast} feeds at the film mid-plane; feed_holes.axial_position_mm = "
                             f"{feed_holes.axial_position * 1e3:g} needs film = 'reynolds'")


def _pack_film(film, model, which, feed_holes, where=""):
    """(packed parameters, workspace) of one film for its model.

    Closed forms and tables get the supply as a mid-plane feed line added by the bearing kernel and a
    central circumferential groove as two lands (``film.lands``; the table is read at the land's L/D); the
    direct Reynolds film gets the real features: axial grooves of the ring bore, the feed holes (inner
    film: on the ring bore; outer film: on the ring surface) and a central circumferential groove.
    """
    sigma = 1.25 * math.hypot(film.roughness_inner, film.roughness_outer)  # Gaussian rms ≈ 1.25 Ra
    contact = pack_contact(sigma=sigma)
    if model in ("short", "database"):
        _refuse_unrepresentable(film, model, where or which, feed_holes)
    if model == "short":
        return pack_short(feed=False, edge_feed=film.circumferential_groove_width > 0, contact=contact,
                          full_film=film.cavitation == "none"), np.zeros(0)
    if model == "database":
        from turbobearing.film.database_combined import DEFAULT_LD, get_combined, pack_combined

        ld = (film.length - film.circumferential_groove_width) / (2.0 if film.circumferential_groove_width > 0 else 1.0) / film.diameter
        if not DEFAULT_LD[0] <= ld <= DEFAULT_LD[-1]:
            what = "land length / diameter" if film.circumferential_groove_width > 0 else "length / diameter"
            raise ParameterError(f"{where or which}: {what} = {ld:.3g} is outside the database's range "
                                 f"[{DEFAULT_LD[0]:g}, {DEFAULT_LD[-1]:g}]; use film = 'short' or 'reynolds'")
        return pack_combined(get_combined(), ld, contact=contact), np.zeros(0)
    from turbobearing.film import geometry as fg
    from turbobearing.film.direct_flat import pack_reynolds_flat

    ring_surface = "outer" if which == "inner" else "inner"
    grooves = tuple(fg.AxialGroove(g.position, g.arc, g.depth, surface="outer") for g in film.axial_grooves)
    holes = ()
    if feed_holes is not None:
        holes = tuple(fg.SupplyHole(feed_holes.angle + 2 * math.pi * k / feed_holes.count, feed_holes.axial_position,
                                    feed_holes.diameter, surface=ring_surface) for k in range(feed_holes.count))
    circ = (fg.CircumferentialGroove(0.0, film.circumferential_groove_width),) if film.circumferential_groove_width > 0 else ()
    geo = fg.FilmGeometry(D=film.diameter, L=film.length, c=film.clearance, axial_grooves=grooves,
                          circumferential_grooves=circ, holes=holes)
    return pack_reynolds_flat(geo, fg.Grid(*film.grid), cavitation=film.cavitation, tol=DIRECT_FILM_TOL,
                              tol_far=DIRECT_FILM_TOL_FAR, contact=contact)


class FloatingRingBearing(Bearing):
    """A floating-ring bearing built from a ``FloatingRingSpec``; thermal data in ``spec.thermal``."""

    kind_id = FLOATING_RING
    kernel = staticmethod(floating_ring_kernel)
    state_names = STATE_NAMES
    state_units = STATE_UNITS
    diag_names = DIAG_NAMES
    diag_units = DIAG_UNITS

    def __init__(self, spec: FloatingRingSpec, gravity=9.81):
        super().__init__(spec.name, spec.node)
        self.spec = spec
        where = f"bearing {spec.name!r}"
        prm_i, ws_i = _pack_film(spec.inner, spec.inner.model, "inner", spec.feed_holes, f"{where} inner")
        prm_o, ws_o = _pack_film(spec.outer, spec.outer.model, "outer", spec.feed_holes, f"{where} outer")
        prm_th = th_.pack_thermal(spec.thermal, spec.inner, spec.outer)
        head = np.zeros(N_HEAD)
        a, b = spec.oil.walther
        head[[P_MASS, P_IP, P_G]] = spec.ring_mass, spec.ring_polar_inertia, gravity
        head[[P_DI, P_LI, P_CI]] = spec.inner.diameter, spec.inner.length, spec.inner.clearance
        head[[P_DO, P_LO, P_CO]] = spec.outer.diameter, spec.outer.length, spec.outer.clearance
        head[[P_OIL_A, P_OIL_B, P_OIL_RHO]] = a, b, spec.oil.rho15
        head[[P_PS, P_TS]] = spec.supply_pressure, spec.supply_temperature
        head[P_HOLES] = 0 if spec.feed_holes is None else spec.feed_holes.count
        head[P_SIGMA_I] = math.hypot(spec.inner.roughness_inner, spec.inner.roughness_outer)
        head[P_SIGMA_O] = math.hypot(spec.outer.roughness_inner, spec.outer.roughness_outer)
        head[P_MODEL_I] = FILM_MODEL_IDS[spec.inner.model]
        head[P_MODEL_O] = FILM_MODEL_IDS[spec.outer.model]
        head[P_GROOVE_I] = spec.inner.circumferential_groove_width / spec.inner.length
        head[P_GROOVE_O] = spec.outer.circumferential_groove_width / spec.outer.length
        head[[P_OFF_I, P_LEN_I]] = N_HEAD, prm_i.size
        head[[P_OFF_O, P_LEN_O]] = N_HEAD + prm_i.size, prm_o.size
        head[[P_OFF_TH, P_LEN_TH]] = N_HEAD + prm_i.size + prm_o.size, prm_th.size
        self._ws0 = np.concatenate([ws_i, ws_o])  # film workspaces: warm starts of direct Reynolds films
        head[[P_WS_I, P_WSLEN_I, P_WS_O, P_WSLEN_O]] = 0, ws_i.size, ws_i.size, ws_o.size
        head[[P_MU_I, P_MU_O]] = [math.nan if f.viscosity is None else f.viscosity for f in (spec.inner, spec.outer)]
        self.params = np.concatenate([head, prm_i, prm_o, prm_th])

    def workspace(self):
        return self._ws0.copy()

    def initial_state(self, shaft_speed=0.0):
        """Ring centred, spinning at the Petroff speed ratio, films at their prescribed temperatures at this
        speed or at supply temperature."""
        s = self.spec
        _, _, fix_i, fix_o = s.thermal.at(shaft_speed)
        t_i = fix_i if fix_i is not None else s.supply_temperature
        t_o = fix_o if fix_o is not None else s.supply_temperature
        return np.array([0.0, 0.0, 0.0, 0.0, self.petroff_speed_ratio(t_i, t_o, shaft_speed) * shaft_speed, t_i, t_o, 0.0])

    def start_state(self, load, speed, housing=(0.0, 0.0)):
        """The steady operating point under ``load`` at ``speed`` (``steady_state``); at rest
        (``speed = 0``), or at a creeping speed without a steady point, journal and ring resting on their
        films' asperities (``rest_state``)."""
        if speed > 0.0:
            rest = rest_state(self, load, housing) if self._rough() else None
            if rest is None or not self._resting(rest, load, speed, housing):
                try:
                    ss = steady_state(self, load, speed, housing)
                    return ss.state, ss.journal
                except TurbobearingError:
                    # creeping shaft: where no steady point is found the bearing starts resting on its
                    # asperities, balanced with the films' wedge forces
                    if rest is None:
                        raise
            w = np.array([float(load[0]), float(load[1])])
            return _balanced_at_speed(self, *rest, w, speed, (float(housing[0]), float(housing[1])), self.workspace())
        return rest_state(self, load, housing)

    def _resting(self, rest, load, speed, housing, share=0.01):
        """True if at ``speed`` the films at the rest position add less than ``share`` of the load: the
        shaft creeps, the journal still rests on its asperities (the steady-state root finder has no
        hydrodynamic scale to work with there)."""
        st, jour = rest
        _, out = self.evaluate(st, kinematics((jour[0], jour[1], 0.0, 0.0), speed, (housing[0], housing[1], 0.0, 0.0)))
        return math.hypot(out[OUT_FX] + load[0], out[OUT_FY] + load[1]) < share * max(math.hypot(load[0], load[1]), 1e-9)

    def _rough(self) -> bool:
        s = self.spec
        return all(f.roughness_inner > 0.0 or f.roughness_outer > 0.0 for f in (s.inner, s.outer))

    def operating_geometry(self, t_inner, t_outer, speed=0.0):
        """(D_i, c_i, D_o, c_o) in m at the given film temperatures (K) and shaft speed (rad/s; it picks
        the shaft and housing temperatures of tables over speed)."""
        return operating_geometry(self.params, float(t_inner), float(t_outer), float(speed))

    def part_temperatures(self, t_inner, t_outer, speed=0.0):
        """(shaft, ring, housing) temperatures (K) with the films at t_inner, t_outer (K)."""
        return th_.part_temperatures(thermal_block(self.params), self.params[P_OIL_RHO], float(speed), float(t_inner),
                                     float(t_outer))

    def viscosities(self, t_inner, t_outer):
        """(mu_i, mu_o) in Pa s at the film temperatures (K): the fixed values where the model gives them."""
        return tuple(self.spec.oil.dynamic_viscosity(t) if f.viscosity is None else f.viscosity
                     for f, t in ((self.spec.inner, t_inner), (self.spec.outer, t_outer)))

    def petroff_speed_ratio(self, t_inner, t_outer, speed=0.0):
        """Ω_R/Ω_J of concentric films from the balance of their Couette torques:
        1 / (1 + (μ_o/μ_i)(c_i/c_o)(R_o/R_i)³(L_o/L_i)), L the sheared (land) lengths."""
        d_i, c_i, d_o, c_o = self.operating_geometry(t_inner, t_outer, speed)
        mu_i, mu_o = self.viscosities(t_inner, t_outer)
        l_i, l_o = (self._sheared_length(f) for f in (self.spec.inner, self.spec.outer))
        return 1.0 / (1.0 + (mu_o / mu_i) * (c_i / c_o) * (d_o / d_i) ** 3 * (l_o / l_i))

    @staticmethod
    def _sheared_length(film):
        """Length of the film that carries shear: the lands of a grooved film (the groove is deep)."""
        return film.length - film.circumferential_groove_width

    def film_coefficients(self, state, kin, ws=None):
        """Linearised stiffness and damping (2×2, N/m and N s/m) of each film at this state:
        ``{"inner": (K, C), "outer": (K, C)}``, K = −∂F/∂e, C = −∂F/∂ė of the force on the film's inner
        member (journal, ring) w.r.t. its motion relative to the outer one (ring, housing)."""
        from turbobearing.film.dyncoef import dynamic_coefficients

        p = self.params
        ws = self.workspace() if ws is None else ws
        state = np.asarray(state, dtype=float)
        kin = np.asarray(kin, dtype=float)
        out = self.evaluate(state, kin, ws)[1]
        d_i, c_i, d_o, c_o = self.operating_geometry(out[D_T_I], out[D_T_O], kin[KIN_OMEGA])
        films = {
            "inner": (P_MODEL_I, P_GROOVE_I, P_OFF_I, P_LEN_I, P_WS_I, P_WSLEN_I, kin[KIN_JX] - state[S_X], kin[KIN_JY] - state[S_Y],
                      kin[KIN_JVX] - state[S_VX], kin[KIN_JVY] - state[S_VY], kin[KIN_OMEGA], state[S_W], d_i, p[P_LI],
                      c_i, out[D_MU_I], out[D_PFEED]),
            "outer": (P_MODEL_O, P_GROOVE_O, P_OFF_O, P_LEN_O, P_WS_O, P_WSLEN_O, state[S_X] - kin[KIN_HX], state[S_Y] - kin[KIN_HY],
                      state[S_VX] - kin[KIN_HVX], state[S_VY] - kin[KIN_HVY], state[S_W], 0.0, d_o, p[P_LO], c_o,
                      out[D_MU_O], p[P_PS]),
        }
        result = {}
        for name, (im, ig, io, il, iw, iwl, ex, ey, vx, vy, w_in, w_out, D, L, c, mu, ps) in films.items():
            model = int(p[im])
            prm = p[int(p[io]):int(p[io]) + int(p[il])]
            fws = ws[int(p[iw]):int(p[iw]) + int(p[iwl])]

            def kernel(*a, model=model, groove=p[ig]):
                grooved_film(model, groove, *a)

            K, C, _ = dynamic_coefficients(kernel, prm, fws, ex, ey, vx, vy, w_in, w_out, D=D, L=L, c=c, mu=mu, p_s=ps)
            result[name] = (K, C)
        return result

    def _direct_films(self, ws):
        """(name, packed parameters, workspace view) of each direct Reynolds film."""
        p = self.params
        for name, (im, io, il, iw, iwl) in (("inner", (P_MODEL_I, P_OFF_I, P_LEN_I, P_WS_I, P_WSLEN_I)),
                                             ("outer", (P_MODEL_O, P_OFF_O, P_LEN_O, P_WS_O, P_WSLEN_O))):
            if int(p[im]) == DIRECT:
                yield (name, p[int(p[io]):int(p[io]) + int(p[il])], ws[int(p[iw]):int(p[iw]) + int(p[iwl])])

    @contextmanager
    def tight_films(self):
        """Within the block every call of the direct Reynolds films is solved to DIRECT_FILM_TOL (a root
        finder differences residuals at points of its own choosing, not only near calls)."""
        from turbobearing.film.direct_flat import far_tolerance_index

        held = []
        for _, prm, _ in self._direct_films(self._ws0):
            k = far_tolerance_index()
            held.append((prm, k, prm[k]))
            prm[k] = DIRECT_FILM_TOL
        try:
            yield
        finally:
            for prm, k, v in held:
                prm[k] = v

    def solver_counters(self, ws, reset=False):
        """``{film: (calls, sweeps, memo hits, near calls solved, their sweeps, reference refinements, near
        calls scaled)}`` counted by the direct Reynolds films in the bearing workspace ``ws`` (e.g. the bearing's slice of an assembled
        system's workspaces); ``reset`` zeroes them after reading. Calls minus memo hits are the solves
        (``film.direct_flat.solver_counters``)."""
        from turbobearing.film.direct_flat import reset_counters, solver_counters

        res = {}
        for name, prm, fws in self._direct_films(ws):
            res[name] = solver_counters(prm, fws)
            if reset:
                reset_counters(prm, fws)
        return res

    def coefficient_scales(self, kin):
        c = self.spec.inner.clearance
        return c, c * max(abs(kin[4]), 1.0)

    def outputs(self, state, kin):
        return self.outputs_dict(self.evaluate(state, kin)[1])


def _unit_disc(a0, a1):
    """Map R² onto the open unit disc (keeps eccentricities inside the clearance during root finding)."""
    s = 1.0 / math.sqrt(1.0 + a0 * a0 + a1 * a1)
    return a0 * s, a1 * s


def _from_unit_disc(x, y):
    r2 = min(x * x + y * y, 1.0 - 1e-12)
    s = 1.0 / math.sqrt(1.0 - r2)
    return x * s, y * s


def rest_state(bearing: FloatingRingBearing, load, housing=(0.0, 0.0), speed=0.0):
    """Journal and ring at rest, each resting on its film's asperities (Greenwood–Tripp contact): the
    journal sinks into the inner film along the ``load`` (N, the force the rotor puts on the journal)
    until the contact carries it, the ring into the outer film until it carries the load and the ring's
    weight. Ring not spinning, films at their start temperatures. Returns ``(states, journal (x, y))``.

    At a creeping shaft ``speed`` (rad/s) the inner film's wedge pressure carries part of the load and
    pushes the journal sideways: journal and ring are then placed where contact and film together balance
    the load and the ring's weight (ring at rest), so that the start carries exactly its load (at 20 rpm
    the resting position alone put 52.5 N on a 14.8 N journal at t = 0).

    A film without roughness has no contact model and cannot carry a load at rest (no hydrodynamic
    pressure without motion): that is an error naming the roughness keys."""
    from scipy.optimize import brentq

    spec = bearing.spec
    state = bearing.initial_state(0.0)
    _, c_i, _, c_o = bearing.operating_geometry(state[S_TI], state[S_TO])
    w = np.array([float(load[0]), float(load[1])])
    if not np.all(np.isfinite(w)):
        raise ParameterError(f"load = {tuple(load)} must be finite")
    ring_load = w - np.array([0.0, spec.ring_mass * bearing.params[P_G]])
    hx, hy = float(housing[0]), float(housing[1])
    ws = bearing.workspace()

    def carried(which, e, d, e_inner=0.0, d_inner=(0.0, -1.0)):
        """Contact force of one film along the load direction d, the film's inner member displaced by e
        clearances along d (the inner film relative to a ring at the housing centre)."""
        st = state.copy()
        if which == "inner":
            jour = (hx + e * c_i * d[0], hy + e * c_i * d[1])
        else:
            st[S_X], st[S_Y] = hx + e * c_o * d[0], hy + e * c_o * d[1]
            jour = (st[S_X] + e_inner * c_i * d_inner[0], st[S_Y] + e_inner * c_i * d_inner[1])
        _, out = bearing.evaluate(st, kinematics((jour[0], jour[1], 0.0, 0.0), 0.0, (hx, hy, 0.0, 0.0)), ws)
        if which == "inner":
            return -(out[OUT_FX] * d[0] + out[OUT_FY] * d[1])
        return out[OUT_HFX] * d[0] + out[OUT_HFY] * d[1]

    def sink(which, force, e_inner=0.0, d_inner=(0.0, -1.0)):
        mag = float(np.hypot(*force))
        if mag == 0.0:
            return 0.0, (0.0, -1.0)
        d = (force[0] / mag, force[1] / mag)
        film = spec.inner if which == "inner" else spec.outer
        c = c_i if which == "inner" else c_o
        sigma = 1.25 * math.hypot(film.roughness_inner, film.roughness_outer)
        if sigma == 0.0:
            raise ParameterError(
                f"bearing {bearing.name!r}: at rest the {which} film carries its load ({mag:.3g} N) on its asperities, "
                f"but [bearing.{which}] roughness_inner_um = roughness_outer_um = 0 (no contact model); give a roughness > 0 "
                "or start at a speed > 0")
        g = lambda e: carried(which, e, d, e_inner, d_inner) - mag
        lo = max(0.0, 1.0 - 6.0 * sigma / c)  # no asperity touches below (LAMBDA_CONTACT)
        hi = 1.0
        while g(hi) < 0.0:
            hi += 2.0 * sigma / c
            if hi > 1.0 + 40.0 * sigma / c:
                raise TurbobearingError(f"bearing {bearing.name!r}: the {which} film's asperities cannot carry {mag:.3g} N at rest")
        return brentq(g, lo, hi, xtol=1e-12, rtol=1e-12), d

    e_i, d_i = sink("inner", w)
    e_o, d_o = sink("outer", ring_load, e_i, d_i)
    state[S_X], state[S_Y] = hx + e_o * c_o * d_o[0], hy + e_o * c_o * d_o[1]
    state[S_W] = 0.0
    jour = (state[S_X] + e_i * c_i * d_i[0], state[S_Y] + e_i * c_i * d_i[1])
    if speed != 0.0:
        state, jour = _balanced_at_speed(bearing, state, jour, w, speed, (hx, hy), ws)
    return state, jour


def _balanced_at_speed(bearing, state, jour, load, speed, housing, ws):
    """The journal moved from its rest position to where its asperity contact and the inner film's wedge
    pressure at shaft ``speed`` together carry ``load``: Newton on its eccentricity and angle in the (not
    turning) ring. The ring stays: it still carries the load and its weight, and its outer film, with
    neither surface turning, has no wedge."""
    from scipy.optimize import root

    _, c_i, _, _ = bearing.operating_geometry(state[S_TI], state[S_TO])
    scale = max(math.hypot(*load), 1e-9)
    hk = (housing[0], housing[1], 0.0, 0.0)

    def place(u):
        return state[S_X] + u[0] * c_i * math.cos(u[1]), state[S_Y] + u[0] * c_i * math.sin(u[1])

    def residual(u):
        j = place(u)
        _, out = bearing.evaluate(state, kinematics((j[0], j[1], 0.0, 0.0), speed, hk), ws)
        return np.array([out[OUT_FX] + load[0], out[OUT_FY] + load[1]]) / scale

    u0 = np.array([math.hypot(jour[0] - state[S_X], jour[1] - state[S_Y]) / c_i,
                   math.atan2(jour[1] - state[S_Y], jour[0] - state[S_X])])
    sol = root(residual, u0, method="hybr", tol=1e-13)
    r = np.abs(residual(sol.x)).max() if np.all(np.isfinite(sol.x)) else np.inf
    if not r < 1e-9:
        raise TurbobearingError(
            f"bearing {bearing.name!r}: no resting journal position carries the load at {speed * 30 / math.pi:.3g} rpm "
            f"(largest scaled residual {r:.2e})")
    return state, place(sol.x)


def steady_state(bearing: FloatingRingBearing, load, speed, housing=(0.0, 0.0), tol=1e-10):
    """Solve for the journal and ring positions, ring speed and film temperatures at which a constant
    ``load`` (N, (Wx, Wy), the force the rotor puts on the journal) is carried at shaft ``speed`` (rad/s).

    Residuals: journal force balance, ring force balance, ring torque balance, both energy balances.
    """
    from scipy.optimize import root

    wx, wy = (float(load[0]), float(load[1]))
    if not (math.isfinite(wx) and math.isfinite(wy)):
        raise ParameterError(f"load = {load} must be finite")
    if not speed > 0.0:
        raise ParameterError(f"speed = {speed} rad/s must be > 0 for a steady hydrodynamic operating point")
    spec = bearing.spec
    t0 = spec.supply_temperature
    f_scale = max(math.hypot(wx, wy) + spec.ring_mass * bearing.params[P_G], 1e-3)
    ws = bearing.workspace()
    petroff = bearing.petroff_speed_ratio(t0, t0, speed)
    d_i, c_i, d_o, c_o = bearing.operating_geometry(t0, t0, speed)
    mu_i, _ = bearing.viscosities(t0, t0)
    t_scale = mu_i * (0.5 * d_i) ** 3 * spec.inner.length * speed / c_i * 2 * math.pi  # Petroff torque

    _, _, fix_i, fix_o = spec.thermal.at(speed)
    tau = spec.thermal.time_constant

    def unpack(u):
        # a film temperature the model file fixes is not an unknown (its residual is identically zero)
        t_i = fix_i if fix_i is not None else t0 + 10.0 * u[5]
        t_o = fix_o if fix_o is not None else t0 + 10.0 * u[6]
        _, ci, _, co = bearing.operating_geometry(t_i, t_o, speed)
        rx, ry = _unit_disc(u[2], u[3])
        jx, jy = _unit_disc(u[0], u[1])
        ring = (housing[0] + co * rx, housing[1] + co * ry)
        jour = (ring[0] + ci * jx, ring[1] + ci * jy)
        state = np.array([ring[0], ring[1], 0.0, 0.0, u[4] * petroff * speed, t_i, t_o, 0.0])
        kin = kinematics((jour[0], jour[1], 0.0, 0.0), speed, (housing[0], housing[1], 0.0, 0.0))
        return state, kin

    far = np.full(7, 1e6)  # the residual of a trial point the root finder ran off to (not a root)

    def residual(u):
        if not np.all(np.isfinite(u)):
            return far
        try:
            state, kin = unpack(u)
        except ParameterError:  # a trial temperature outside the oil's range
            return far
        ds, out = bearing.evaluate(state, kin, ws)
        return np.array([
            (out[OUT_FX] + wx) / f_scale,
            (out[OUT_FY] + wy) / f_scale,
            ds[S_VX] * spec.ring_mass / f_scale,
            ds[S_VY] * spec.ring_mass / f_scale,
            ds[S_W] * spec.ring_polar_inertia / t_scale,
            ds[S_TI] * tau / 10.0,
            ds[S_TO] * tau / 10.0,
        ])

    # first guess: both films at eps 0.3, 45° ahead of the load direction, Petroff ring speed
    ang = math.atan2(-wy, -wx) if (wx or wy) else -0.5 * math.pi
    guess_dir = ang + math.radians(45.0)
    a = _from_unit_disc(0.3 * math.cos(guess_dir), 0.3 * math.sin(guess_dir))
    best = None
    with bearing.tight_films():
        for u0 in (np.array([*a, *a, 1.0, 1.0, 1.0]), np.array([*a, *a, 1.0, 3.0, 2.0]), np.array([0.05, -0.3, 0.05, -0.3, 0.8, 2.0, 1.0])):
            for method in ("hybr", "lm"):
                sol = root(residual, u0, method=method, tol=tol)
                r = np.max(np.abs(residual(sol.x)))
                if best is None or r < best[1]:
                    best = (sol.x, r)
                if r < 1e-7:
                    break
            if best[1] < 1e-7:
                break
    u, r = best
    if r > 1e-6:
        raise TurbobearingError(
            f"bearing {bearing.name!r}: no steady operating point found at {speed * 30 / math.pi:.0f} rpm "
            f"under load ({wx:.3g}, {wy:.3g}) N (largest scaled residual {r:.2e})"
        )
    state, kin = unpack(u)
    _, out = bearing.evaluate(state, kin, ws)
    return SteadyState(bearing, state, kin, out, (wx, wy))
