"""Hydrodynamic thrust bearing: a collar on the shaft between two faces of fixed tapered-land pads.

Per evaluation, with dz = z_journal − z_housing and e the end play:

* films h₊ = e/2 − dz on the collar's +z side and h₋ = e/2 + dz on its −z side, their rates ∓ dvz;
* each face from the pad table (``film.thrust.thrust_face``, one table for both faces): force, friction
  torque, power, oil flow, h_min, p_max, Greenwood–Tripp contact; viscosity from the oil's Walther law at
  the face's film temperature;
* axial force on the journal F_z = F₋ − F₊ (the +z face pushes the collar back towards −z), the friction
  torques of both faces on the shaft (they reach the drive through ``friction_torque``);
* film temperature of each face: the radial films' energy balance (seed 000 Eq. 23 with a conduction
  conductance G), T_eq = T_s + P / (ρ c_p Q + G), reached with the time constant τ; a temperature given in
  the model file is held.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from scipy.optimize import brentq

from turbobearing.bearings.axial import AxialBearing
from turbobearing.bearings.axial_specs import ThrustBearingSpec
from turbobearing.bearings.interface import (
    KIN_HVZ, KIN_HZ, KIN_JVZ, KIN_JZ, KIN_OMEGA, N_FORCE, OUT_FZ, OUT_HFZ, OUT_HTZ, OUT_TZ, THRUST, kinematics,
)
from turbobearing.film import thrust as ft
from turbobearing.film.contact import pack_contact
from turbobearing.lubricant import oil_density, oil_dynamic_viscosity, oil_heat_capacity

# --- packed parameters: head, then the pad table ---------------------------------------------------
(P_END_PLAY, P_PS, P_TS, P_TAU, P_G, P_OIL_A, P_OIL_B, P_OIL_RHO, P_FIX_T, N_HEAD) = range(10)

# --- states ----------------------------------------------------------------------------------------
S_TP, S_TM = range(2)
STATE_NAMES = ("plus_z.temperature", "minus_z.temperature")
STATE_UNITS = ("K", "K")

# --- diagnostics -----------------------------------------------------------------------------------
_FACE = (("h_min", "m"), ("force", "N"), ("power_loss", "W"), ("oil_flow", "m^3/s"), ("temperature", "K"),
         ("viscosity", "Pa*s"), ("p_max", "Pa"), ("contact_force", "N"), ("contact", "-"),
         ("cavitated_fraction", "-"))
_DIAG = (("displacement", "m"), ("power_loss", "W"), ("oil_flow", "m^3/s"), ("contact", "-")) + tuple(
    (f"{side}.{n}", u) for side in ("plus_z", "minus_z") for n, u in _FACE)
DIAG_NAMES = tuple(n for n, _ in _DIAG)
DIAG_UNITS = tuple(u for _, u in _DIAG)
D = {name: N_FORCE + i for i, name in enumerate(DIAG_NAMES)}
D_DZ, D_POWER, D_FLOW, D_CONTACT = (D[n] for n in ("displacement", "power_loss", "oil_flow", "contact"))
D_PLUS = D["plus_z.h_min"]  # first entry of each face's block (order of _FACE)
D_MINUS = D["minus_z.h_min"]
(DF_HMIN, DF_FORCE, DF_POWER, DF_FLOW, DF_T, DF_MU, DF_PMAX, DF_FC, DF_CONTACT, DF_CAV) = range(len(_FACE))
N_OUT = N_FORCE + len(DIAG_NAMES)


@njit(cache=True)
def _face(p, tab, h, hdot, omega, t, out, d0, face_out):
    """One face: the film, its temperature rate; diagnostics into out[d0:]; returns (force, torque, dT/dt)."""
    mu = oil_dynamic_viscosity(p[P_OIL_A:P_OIL_RHO + 1], t)
    ft.thrust_face(tab, h, hdot, omega, mu, p[P_PS], face_out)
    rho15 = p[P_OIL_RHO]
    g = oil_density(rho15, t) * oil_heat_capacity(rho15, t) * face_out[ft.F_FLOW] + p[P_G]
    t_eq = p[P_TS] + face_out[ft.F_POWER] / g if g > 0.0 else t
    rate = 0.0 if p[P_FIX_T] == p[P_FIX_T] else (t_eq - t) / p[P_TAU]
    out[d0 + DF_HMIN] = h
    out[d0 + DF_FORCE] = face_out[ft.F_FORCE]
    out[d0 + DF_POWER] = face_out[ft.F_POWER]
    out[d0 + DF_FLOW] = face_out[ft.F_FLOW]
    out[d0 + DF_T] = t
    out[d0 + DF_MU] = mu
    out[d0 + DF_PMAX] = face_out[ft.F_PMAX]
    out[d0 + DF_FC] = face_out[ft.F_CONTACT_FORCE]
    out[d0 + DF_CONTACT] = face_out[ft.F_CONTACT]
    out[d0 + DF_CAV] = face_out[ft.F_CAV]
    return face_out[ft.F_FORCE], face_out[ft.F_TORQUE], rate


@njit(cache=True)
def thrust_kernel(p, ws, state, kin, dstate, out):
    tab = p[N_HEAD:]
    dz = kin[KIN_JZ] - kin[KIN_HZ]
    dv = kin[KIN_JVZ] - kin[KIN_HVZ]
    half = 0.5 * p[P_END_PLAY]
    omega = kin[KIN_OMEGA]
    face_out = np.empty(ft.N_FACE_OUT)
    out[:] = 0.0
    f_p, t_p, r_p = _face(p, tab, half - dz, -dv, omega, state[S_TP], out, D_PLUS, face_out)
    f_m, t_m, r_m = _face(p, tab, half + dz, dv, omega, state[S_TM], out, D_MINUS, face_out)
    dstate[S_TP] = r_p
    dstate[S_TM] = r_m
    fz = f_m - f_p
    out[OUT_FZ] = fz
    out[OUT_HFZ] = -fz
    out[OUT_TZ] = t_p + t_m
    out[OUT_HTZ] = -(t_p + t_m)  # the pads take the drag's reaction (pressure moments about z are nil)
    out[D_DZ] = dz
    out[D_POWER] = out[D_PLUS + DF_POWER] + out[D_MINUS + DF_POWER]
    out[D_FLOW] = out[D_PLUS + DF_FLOW] + out[D_MINUS + DF_FLOW]
    out[D_CONTACT] = max(out[D_PLUS + DF_CONTACT], out[D_MINUS + DF_CONTACT])


class ThrustBearing(AxialBearing):
    kind_id = THRUST
    kernel = staticmethod(thrust_kernel)
    state_names = STATE_NAMES
    state_units = STATE_UNITS
    diag_names = DIAG_NAMES
    diag_units = DIAG_UNITS

    def __init__(self, spec: ThrustBearingSpec):
        spec.check()
        super().__init__(spec.name, spec.node)
        self.spec = spec
        self.table = ft.sector_table(spec.pads, *spec.grid, where=f"axial_bearing {spec.name!r}")
        contact = pack_contact(sigma=spec.roughness, e_composite=1.15e11) if spec.roughness > 0.0 else None
        head = np.zeros(N_HEAD)
        head[P_END_PLAY] = spec.end_play
        head[P_PS] = spec.supply_pressure
        head[P_TS] = spec.supply_temperature
        head[P_TAU] = spec.thermal_time_constant
        head[P_G] = spec.conductance
        head[P_OIL_A:P_OIL_RHO + 1] = spec.oil.params
        head[P_FIX_T] = np.nan if spec.temperature is None else spec.temperature
        self.params = np.concatenate([head, ft.pack_table(self.table, contact)])

    def initial_state(self) -> np.ndarray:
        t = self.spec.supply_temperature if self.spec.temperature is None else self.spec.temperature
        return np.full(2, t)

    def travel(self):
        half = 0.5 * self.spec.end_play
        return -half, half

    def axial_start_state(self, z: float, speed: float) -> np.ndarray:
        """Film temperatures in thermal equilibrium at rest in position z (fixed-point iteration of the
        energy balance; the flow and the power change slowly with the temperature)."""
        st = self.initial_state()
        if self.spec.temperature is not None:
            return st
        kin = kinematics(speed=speed, axial=(z, 0.0, 0.0, 0.0))
        for _ in range(200):
            ds, _ = self.evaluate(st, kin)
            new = np.clip(st + ds * self.spec.thermal_time_constant, 273.15, 473.15)
            if np.max(np.abs(new - st)) < 1e-6:
                return new
            st = 0.5 * (st + new)
        return st

    def operating_point(self, load: float, speed: float) -> dict:
        """Steady operating point under an axial load (N on the rotor, +z positive) at shaft speed (rad/s):
        the collar position that balances it, with both faces' films (SI dict of the outputs)."""
        lo, hi = self.travel()

        def net(z):
            return self.axial_force(z, speed) + load

        z = brentq(net, lo, hi, xtol=1e-13, rtol=1e-12)
        st = self.axial_start_state(z, speed)
        _, out = self.evaluate(st, kinematics(speed=speed, axial=(z, 0.0, 0.0, 0.0)))
        return self.outputs_dict(out)



def film_thickness_for_load(bearing: ThrustBearing, load: float, speed: float, temperature: float) -> float:
    """The land film h (m) at which one face carries ``load`` (N, ≥ 0) at speed and film temperature,
    from the table alone (the other face's force neglected): the check of the axial force balance."""
    p = bearing.params
    mu = oil_dynamic_viscosity(p[P_OIL_A:P_OIL_RHO + 1], temperature)
    out = np.zeros(ft.N_FACE_OUT)

    def f(h):
        ft.thrust_face(p[N_HEAD:], h, 0.0, speed, mu, p[P_PS], out)
        return out[ft.F_FORCE] - load

    return brentq(f, 1e-9, bearing.spec.end_play, xtol=1e-14)
