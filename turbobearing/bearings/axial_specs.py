"""Plain SI descriptions of the axial supports and loads as a model file states them (``[[axial_bearing]]``,
``[axial_load]``); the axial bearing models are built from these."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from turbobearing.errors import ParameterError, check_range
from turbobearing.film.thrust import SectorPads
from turbobearing.lubricant import Oil
from turbobearing.speed_table import SpeedTable


@dataclass(frozen=True)
class AxialLinearSpec:
    """Linear axial spring and damper between the journal and the housing (seed 003: k_a, d_a)."""

    name: str
    node: int
    stiffness: float  # N/m
    damping: float  # N s/m
    kind: str = "linear"  # the model file's kind

    def check(self) -> None:
        w = f"axial_bearing {self.name!r}"
        check_range(f"{w}.stiffness_N_per_m", self.stiffness, 0.0, lo_inclusive=False, unit=" N/m")
        check_range(f"{w}.damping_Ns_per_m", self.damping, 0.0, unit=" N s/m")


@dataclass(frozen=True)
class ThrustBearingSpec:
    """Fixed-geometry hydrodynamic thrust bearing: a collar on the shaft between two pad faces alike.

    ``end_play`` is the total axial clearance (both films together at a centred collar); a collar moved by
    dz towards +z has films end_play/2 − dz (the face on its +z side) and end_play/2 + dz. The pads
    (``film.thrust.SectorPads``) turn against the collar at shaft speed; oil at ``supply_pressure`` and
    ``supply_temperature`` fills the grooves. Film temperatures: the energy balance of the radial films,
    T_eq = T_s + P / (ρ c_p Q + G) per face (Q the face's oil flow, G a conduction conductance), reached
    with the time constant ``thermal_time_constant``; ``temperature`` (K) given holds both faces.
    """

    name: str
    node: int
    pads: SectorPads
    end_play: float  # m
    oil: Oil
    supply_pressure: float  # Pa, gauge
    supply_temperature: float  # K
    collar_diameter: float  # m
    grid: tuple[int, int] = (31, 15)  # kernel nodes per pad (θ, r)
    conductance: float = 0.0  # W/K per face
    thermal_time_constant: float = 0.5  # s
    temperature: float | None = None  # K, held when given
    roughness: float = 0.4e-6  # m, composite rms of pad and collar (Greenwood–Tripp contact)
    kind: str = "thrust"  # the model file's kind

    def check(self) -> None:
        w = f"axial_bearing {self.name!r}"
        self.pads.check(w)
        if 2.0 * self.pads.outer_radius > self.collar_diameter:
            raise ParameterError(f"{w}.outer_diameter_mm = {2e3 * self.pads.outer_radius:g} mm: the pads do not fit the "
                                 f"collar (collar_diameter_mm = {1e3 * self.collar_diameter:g} mm)")
        check_range(f"{w}.end_play_um", self.end_play * 1e6, 0.0, 2000.0, lo_inclusive=False, unit=" µm")
        check_range(f"{w}.supply_pressure_MPa", self.supply_pressure / 1e6, 0.0, 10.0, unit=" MPa")
        check_range(f"{w}.supply_temperature_C", self.supply_temperature - 273.15, 0.0, 200.0, unit=" °C")
        check_range(f"{w}.conductance_W_per_K", self.conductance, 0.0, unit=" W/K")
        check_range(f"{w}.thermal_time_constant_s", self.thermal_time_constant, 0.0, lo_inclusive=False, unit=" s")
        check_range(f"{w}.roughness_um", self.roughness * 1e6, 0.0, 100.0, unit=" µm")
        if self.temperature is not None:
            check_range(f"{w}.temperature_C", self.temperature - 273.15, 0.0, 200.0, unit=" °C")


@dataclass(frozen=True)
class AxialLoadSpec:
    """Axial load on the rotor at ``node`` (N, +z positive): a constant, a thrust table over speed (cubic
    spline through the points, the end values held outside them), and the axial component of the weight
    −m g sin(tilt) of a rotor whose +z end is raised by ``axis_tilt`` (rad)."""

    node: int
    constant: float = 0.0  # N
    speeds: tuple[float, ...] = ()  # rad/s, strictly increasing
    forces: tuple[float, ...] = ()  # N
    axis_tilt: float = 0.0  # rad
    gravity: float = 9.81  # m/s², the whole of it (the model's lateral gravity is g cos(tilt))

    @property
    def table(self):
        """The thrust table as a ``speed_table.SpeedTable`` (None without one)."""
        if not self.speeds:
            return None
        return SpeedTable(tuple(self.speeds), tuple(self.forces), "axial_load.speed_rpm/thrust_N")

    def check(self) -> None:
        check_range("axial_load.force_N", self.constant, unit=" N")
        check_range("axial_load.axis_tilt_deg", math.degrees(self.axis_tilt), -90.0, 90.0, unit="°")
        if len(self.speeds) != len(self.forces):
            raise ParameterError(f"axial_load.speed_rpm has {len(self.speeds)} values but thrust_N has {len(self.forces)}")
        if self.speeds:
            s = np.asarray(self.speeds)
            if len(s) < 2 or not np.all(np.isfinite(s)) or np.any(s < 0.0) or np.any(np.diff(s) <= 0.0):
                raise ParameterError(f"axial_load.speed_rpm = {list(np.round(s * 30 / math.pi, 3))} must hold at least 2 "
                                     "speeds, >= 0 and strictly increasing")
            for f in self.forces:
                check_range("axial_load.thrust_N", f, unit=" N")
