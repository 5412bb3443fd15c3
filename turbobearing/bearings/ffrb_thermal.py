"""Heat paths of a full-floating ring bearing: one lumped thermal network, used by the steady state
(``floating_ring.steady_state``), the time simulation and the FMUs (all through ``floating_ring_kernel``).

Nodes are the bulk temperatures of the inner film T_i and the outer film T_o and the ring T_r (at the
geometric-mean radius of its wall); the supply oil T_s, the shaft T_J and the housing T_H are boundaries::

    inner film:  P_i = C_i (T_i − T_s) + G_JS (T_i − T_J) + G_ri (T_i − T_r)
    outer film:  P_o = C_o (T_o − T_s) + G_ro (T_o − T_r) + G_H (T_o − T_H)
    ring:        0   = G_ri (T_i − T_r) + G_ro (T_o − T_r)

* P: friction power of the film; C = ρ c_p Q_side: the side flow leaves at the bulk temperature and is
  replaced by supply oil (seed 000 Eq. 23 is this balance with every G = 0).
* G_J = h A_J, G_H = h A_H: film to journal and to housing bore; h = Nu k / (2 c), the laminar
  fully developed coefficient between isothermal parallel plates, Nu = 7.54 on the hydraulic diameter
  2c (R. K. Shah, A. L. London, "Laminar flow forced convection in ducts", Academic Press 1978, Table 45);
  k of the oil from Cragoe's relation (``lubricant.oil_conductivity``), A over the lands (a supply
  groove's surface is left out), c the nominal clearance.
* G_ri, G_ro: film to ring surface (h A) in series with the radial conduction of the ring wall from that
  surface to the mean radius r_m = √(r_bore r_out): 2π k_ring L / ln(r_m / r_bore) (and likewise outside).
  The ring node then carries the heat from one film to the other: G_ring = G_ri G_ro / (G_ri + G_ro).
* The journal surface is at the given shaft temperature (G_JS = G_J), unless the model file gives the
  shaft's conductivity k_shaft: then the journal surface is a node, G_J in series with the shaft's axial
  conduction G_S = 1 / Σ L_e / (k_shaft A_e) over the beam elements from the bearing to the nearer end of
  the rotor (the wheel whose side sets the shaft temperature: the turbine wheel's hub, the compressor's
  stub; ``shaft_path_conductance``). The given shaft temperature then holds at that end, and the journal
  surface floats between it and the film, T_journal = (G_J T_i + G_S T_shaft) / (G_J + G_S); the
  journal's expansion follows it.
* A shaft or housing temperature the model file omits makes that part a lumped node whose only path is its
  film: in steady state it sits at the film temperature and carries no heat (G_J or G_H drops out).
* A prescribed film temperature (seed 003 Table 3) replaces that film's equation; the other film still
  exchanges heat with it through the ring.

Inlet mixing. The film is fed at one place around the circumference (groove, holes); there the supply flow
Q_side mixes with the oil the surfaces carry round, Q_c = ½ |U_in + U_out| c L (Couette flow of the
concentric film), of which Q_c − Q_side (when positive) comes back hot. With the temperature rising
linearly from the inlet T_in to the exit T_out = 2 T − T_in, the mixing balance
Q_c T_in = Q_side T_s + (Q_c − Q_side) T_out gives T_in and T_out (the film's coolest and hottest oil,
what seed 001 Fig. 8 shows as minimum and maximum). The bulk balance above holds whatever the mixing: the
carried-over oil stays in the film, so the film as a whole exchanges only Q_side with the supply.

Time simulation: T_i and T_o are states relaxing to the network's equilibrium with the time constant τ
(the heat capacity of ring and nearby solids over their conductances); the ring follows the films
quasi-statically. In a steady state the state is the equilibrium, and the heat flows reported
(``heat_flows``) add up to the friction power to rounding.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from turbobearing.bearings.specs import TemperatureTable, ThermalSpec
from turbobearing.lubricant import oil_conductivity

# --- packed thermal block (offsets into the block); temperature tables follow the head -------------------
(TH_TAU, TH_T_REF, TH_ALPHA_S, TH_ALPHA_R, TH_ALPHA_H,
 TH_FJ, TH_FRI, TH_FRO, TH_FH,  # Nu A / (2 c) of each film surface (times k_oil gives h A), m
 TH_WI, TH_WO,  # ring wall conductance from the bore / outer surface to the mean radius, W/K
 TH_G_SHAFT, TH_G_HOUSING,  # given film-to-journal / film-to-housing conductances (NaN: correlation)
 TH_G_PATH,  # axial conduction of the shaft from the journal to where its temperature is given (NaN: none)
 TH_SHAFT, TH_HOUSING, TH_INNER, TH_OUTER,  # offsets of the temperature tables (each [n, speeds, values])
 N_TH_HEAD) = range(19)

# --- results of ``heat_balance`` ------------------------------------------------------------------------
(HB_TEQ_I, HB_TEQ_O, HB_T_RING, HB_T_SHAFT, HB_T_JOURNAL, HB_T_HOUSING,
 HB_CONV_I, HB_CONV_O, HB_TO_SHAFT, HB_THROUGH_RING, HB_TO_HOUSING, N_HB) = range(12)

EPS_T = 1e-300


def _table(t) -> np.ndarray:
    if t is None:
        return np.zeros(1)
    if isinstance(t, TemperatureTable):
        return np.concatenate([[len(t.speeds)], t.speeds, t.values])
    return np.array([1.0, 0.0, float(t)])


def pack_thermal(th: ThermalSpec, inner, outer) -> np.ndarray:
    """Packed thermal block for the bearing kernel from the thermal data and the two ``FilmSpec``."""
    head = np.zeros(N_TH_HEAD)
    head[[TH_TAU, TH_T_REF, TH_ALPHA_S, TH_ALPHA_R, TH_ALPHA_H]] = (
        th.time_constant, th.reference, th.expansion_shaft, th.expansion_ring, th.expansion_housing)
    nu = th.film_nusselt
    l_i = inner.length - inner.circumferential_groove_width  # wetted (land) lengths
    l_o = outer.length - outer.circumferential_groove_width
    r_j = 0.5 * inner.diameter
    r_b = r_j + inner.clearance  # ring bore
    r_r = 0.5 * outer.diameter  # ring outer surface
    r_h = r_r + outer.clearance  # housing bore
    head[TH_FJ] = nu * 2 * math.pi * r_j * l_i / (2 * inner.clearance)
    head[TH_FRI] = nu * 2 * math.pi * r_b * l_i / (2 * inner.clearance)
    head[TH_FRO] = nu * 2 * math.pi * r_r * l_o / (2 * outer.clearance)
    head[TH_FH] = nu * 2 * math.pi * r_h * l_o / (2 * outer.clearance)
    r_m = math.sqrt(r_b * r_r)
    head[TH_WI] = 2 * math.pi * th.ring_conductivity * inner.length / math.log(r_m / r_b)
    head[TH_WO] = 2 * math.pi * th.ring_conductivity * outer.length / math.log(r_r / r_m)
    head[TH_G_SHAFT] = math.nan if th.shaft_conductance is None else th.shaft_conductance
    head[TH_G_HOUSING] = math.nan if th.housing_conductance is None else th.housing_conductance
    g_path = th.shaft_path_conductance
    head[TH_G_PATH] = math.nan if g_path is None or not math.isfinite(g_path) else g_path
    parts = [head]
    off = N_TH_HEAD
    for slot, t in ((TH_SHAFT, th.shaft), (TH_HOUSING, th.housing), (TH_INNER, th.inner_film), (TH_OUTER, th.outer_film)):
        tab = _table(t)
        head[slot] = off
        off += tab.size
        parts.append(tab)
    return np.concatenate(parts)


def shaft_path_conductance(elements, node: int, conductivity: float) -> float:
    """Axial conduction (W/K) of a beam shaft from ``node`` (the bearing's) to the nearer end of the rotor:
    1 / Σ L_e / (k A_e) over the elements in between (A_e of the hollow section); inf at an end node."""
    lengths = np.array([e.length for e in elements])
    areas = np.array([0.25 * math.pi * (e.outer_diameter ** 2 - e.inner_diameter ** 2) for e in elements])
    z = np.concatenate([[0.0], np.cumsum(lengths)])
    side = slice(0, node) if z[node] <= z[-1] - z[node] else slice(node, len(elements))
    resistance = float(np.sum(lengths[side] / areas[side]))
    if resistance == 0.0:
        return math.inf
    return conductivity / resistance


@njit(cache=True)
def given_temperature(th, slot, speed):
    """Temperature (K) of table ``slot`` at shaft ``speed`` (rad/s): linear in speed, end values held
    beyond the table; NaN when the model file gives none."""
    off = int(th[slot])
    n = int(th[off])
    if n == 0:
        return math.nan
    s = abs(speed)
    x = th[off + 1:off + 1 + n]
    y = th[off + 1 + n:off + 1 + 2 * n]
    if n == 1 or s <= x[0]:
        return y[0]
    if s >= x[n - 1]:
        return y[n - 1]
    k = np.searchsorted(x, s) - 1
    w = (s - x[k]) / (x[k + 1] - x[k])
    return y[k] + w * (y[k + 1] - y[k])


@njit(cache=True)
def _series(a, b):
    return a * b / (a + b) if a > 0.0 and b > 0.0 else 0.0


@njit(cache=True)
def film_to_journal(th, rho15, t_i):
    """Conductance (W/K) from the inner film to the journal surface (h A, or the given one)."""
    return th[TH_FJ] * oil_conductivity(rho15, t_i) if th[TH_G_SHAFT] != th[TH_G_SHAFT] else th[TH_G_SHAFT]


@njit(cache=True)
def conductances(th, rho15, t_i, t_o):
    """(G_JS, G_ri, G_ro, G_H) in W/K at the film temperatures (K), G_JS film to shaft (journal surface and
    the shaft's axial conduction in series); see the module docstring."""
    k_o = oil_conductivity(rho15, t_o)
    g_j = film_to_journal(th, rho15, t_i)
    if th[TH_G_PATH] == th[TH_G_PATH]:
        g_j = _series(g_j, th[TH_G_PATH])
    g_h = th[TH_FH] * k_o if th[TH_G_HOUSING] != th[TH_G_HOUSING] else th[TH_G_HOUSING]
    g_ri = _series(th[TH_FRI] * oil_conductivity(rho15, t_i), th[TH_WI])
    return g_j, g_ri, _series(th[TH_FRO] * k_o, th[TH_WO]), g_h


@njit(cache=True)
def journal_temperature(th, rho15, t_i, t_shaft):
    """Journal surface temperature (K) between the film at t_i and the shaft at t_shaft (its given end)."""
    g_path = th[TH_G_PATH]
    if g_path != g_path:
        return t_shaft
    g_j = film_to_journal(th, rho15, t_i)
    return (g_j * t_i + g_path * t_shaft) / (g_j + g_path) if g_j + g_path > 0.0 else t_shaft


@njit(cache=True)
def part_temperatures(th, rho15, speed, t_i, t_o):
    """(journal surface, ring, housing) temperatures (K) with the films at t_i, t_o: the journal between the
    film and the given shaft temperature, the given housing, the adjacent film's for an omitted (lumped,
    adiabatic) part, the ring node between the films."""
    t_j = given_temperature(th, TH_SHAFT, speed)
    t_h = given_temperature(th, TH_HOUSING, speed)
    _, g_ri, g_ro, _ = conductances(th, rho15, t_i, t_o)
    t_r = (g_ri * t_i + g_ro * t_o) / (g_ri + g_ro) if g_ri + g_ro > 0.0 else 0.5 * (t_i + t_o)
    t_js = t_i if t_j != t_j else journal_temperature(th, rho15, t_i, t_j)
    return t_js, t_r, (t_o if t_h != t_h else t_h)


@njit(cache=True)
def heat_balance(th, rho15, speed, t_s, rcq_i, rcq_o, p_i, p_o, t_i, t_o, res):
    """Fill ``res`` (HB_* layout): equilibrium film temperatures of the network for friction powers p_i, p_o
    (W) and side-flow heat capacities rcq = ρ c_p Q_side (W/K), and the heat flows (W) with the films at
    their present temperatures t_i, t_o (K). A prescribed film keeps its given temperature."""
    g_j, g_ri, g_ro, g_h = conductances(th, rho15, t_i, t_o)
    g_ring = _series(g_ri, g_ro)
    t_j = given_temperature(th, TH_SHAFT, speed)
    t_h = given_temperature(th, TH_HOUSING, speed)
    if t_j != t_j:  # lumped shaft: adiabatic
        g_j = 0.0
        t_j = t_i
    if t_h != t_h:
        g_h = 0.0
        t_h = t_o
    fix_i = given_temperature(th, TH_INNER, speed)
    fix_o = given_temperature(th, TH_OUTER, speed)
    a11 = rcq_i + g_j + g_ring
    a22 = rcq_o + g_h + g_ring
    b1 = p_i + rcq_i * t_s + g_j * t_j
    b2 = p_o + rcq_o * t_s + g_h * t_h
    if fix_i == fix_i and fix_o == fix_o:
        te_i, te_o = fix_i, fix_o
    elif fix_i == fix_i:
        te_i = fix_i
        te_o = (b2 + g_ring * te_i) / a22 if a22 > 0.0 else t_o
    elif fix_o == fix_o:
        te_o = fix_o
        te_i = (b1 + g_ring * te_o) / a11 if a11 > 0.0 else t_i
    else:
        det = a11 * a22 - g_ring * g_ring
        if det > 0.0:
            te_i = (b1 * a22 + g_ring * b2) / det
            te_o = (a11 * b2 + g_ring * b1) / det
        else:  # a film with no heat path at all (no flow, no conductance) keeps its temperature
            te_i = (b1 + g_ring * t_o) / a11 if a11 > 0.0 else t_i
            te_o = (b2 + g_ring * t_i) / a22 if a22 > 0.0 else t_o
    res[HB_TEQ_I] = te_i
    res[HB_TEQ_O] = te_o
    res[HB_T_RING] = (g_ri * t_i + g_ro * t_o) / (g_ri + g_ro) if g_ri + g_ro > 0.0 else 0.5 * (t_i + t_o)
    res[HB_T_SHAFT] = t_j
    res[HB_T_JOURNAL] = journal_temperature(th, rho15, t_i, t_j)  # a lumped shaft: t_j = t_i
    res[HB_T_HOUSING] = t_h
    res[HB_CONV_I] = rcq_i * (t_i - t_s)
    res[HB_CONV_O] = rcq_o * (t_o - t_s)
    res[HB_TO_SHAFT] = g_j * (t_i - t_j)
    res[HB_THROUGH_RING] = g_ring * (t_i - t_o)
    res[HB_TO_HOUSING] = g_h * (t_o - t_h)


@njit(cache=True)
def inlet_outlet(t_bulk, t_s, q_side, q_carried):
    """(T_in, T_out) of a film of bulk temperature t_bulk whose feed mixes supply oil (q_side at t_s) with
    the carried-round flow q_carried (m³/s, the Couette flow at the feed); linear rise from inlet to exit."""
    q_back = max(q_carried - q_side, 0.0)
    den = q_side + 2.0 * q_back
    t_in = (q_side * t_s + 2.0 * q_back * t_bulk) / den if den > EPS_T else t_bulk
    return t_in, 2.0 * t_bulk - t_in
