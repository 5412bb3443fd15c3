"""Engine oils: viscosity–temperature law (Walther / ASTM D341), density and heat capacity.

Walther: log10(log10(ν + 0.7)) = A − B·log10(T), ν in mm²/s, T in K, fitted exactly through the
kinematic viscosities at 40 °C and 100 °C. ASTM D341 states the form is reliable between the cloud point
and the initial boiling point; outside 0–200 °C this module refuses to extrapolate.

Density: linear thermal expansion ρ(T) = ρ15 (1 − β (T − 15 °C)), β = 6.5e-4 1/K (typical of mineral
and PAO base oils, ASTM D1250 tables give 6–7e-4 for this density class).
Heat capacity: Cragoe's relation for petroleum oils, c_p = (1684 + 3.39 T[°C]) / sqrt(ρ15/1000) J/(kg K).
Thermal conductivity: Cragoe's relation, k = 0.1172 (1 − 5.4e-4 T[°C]) / (ρ15/1000) W/(m K) (both from
C. S. Cragoe, "Thermal properties of petroleum products", US Bureau of Standards Misc. Publ. 97, 1929).

The built-in SAE grades are representative commercial oils of each grade (kinematic viscosity at 100 °C
inside the SAE J300 window: 9.3–12.5 mm²/s for xW-30, 12.5–16.3 mm²/s for xW-40; 40 °C values as
typical of current multigrades), not one named product: give measured ν40/ν100 of the real oil
in the model file when you have them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError, check_range
from turbobearing.units import ZERO_CELSIUS

EXPANSION = 6.5e-4  # 1/K, volumetric thermal expansion of the oil
T_MIN_C, T_MAX_C = 0.0, 200.0  # range where the fit is trusted


@dataclass(frozen=True)
class Oil:
    name: str
    nu40: float  # mm²/s at 40 °C
    nu100: float  # mm²/s at 100 °C
    rho15: float  # kg/m³ at 15 °C

    def __post_init__(self):
        check_range(f"oil {self.name!r} nu40_cSt", self.nu40, 1.0, 2000.0)
        check_range(f"oil {self.name!r} nu100_cSt", self.nu100, 1.0, 200.0)
        if self.nu100 >= self.nu40:
            raise ParameterError(f"oil {self.name!r}: nu100_cSt = {self.nu100:g} must be below nu40_cSt = {self.nu40:g}")
        check_range(f"oil {self.name!r} density_kg_per_m3", self.rho15, 600.0, 1200.0)

    @property
    def walther(self) -> tuple[float, float]:
        """(A, B) of log10(log10(ν + 0.7)) = A − B log10(T)."""
        t1, t2 = 40.0 + ZERO_CELSIUS, 100.0 + ZERO_CELSIUS
        w1 = math.log10(math.log10(self.nu40 + 0.7))
        w2 = math.log10(math.log10(self.nu100 + 0.7))
        b = (w1 - w2) / (math.log10(t2) - math.log10(t1))
        return w1 + b * math.log10(t1), b

    @property
    def params(self) -> np.ndarray:
        """Packed (A, B, ρ15) for the compiled kernels below."""
        a, b = self.walther
        return np.array([a, b, self.rho15])

    def _check(self, temperature):
        t = np.asarray(temperature, dtype=float)
        lo, hi = T_MIN_C + ZERO_CELSIUS, T_MAX_C + ZERO_CELSIUS
        if not np.all(np.isfinite(t)) or np.any(t < lo) or np.any(t > hi):
            raise ParameterError(
                f"oil temperature {np.atleast_1d(t - ZERO_CELSIUS)} °C is outside the allowed range [{T_MIN_C:g}, {T_MAX_C:g}] °C"
            )
        return t

    def kinematic_viscosity(self, temperature):
        """m²/s at temperature in K."""
        a, b = self.walther
        return walther_nu(a, b, self._check(temperature))

    def density(self, temperature):
        """kg/m³ at temperature in K."""
        return oil_density(self.rho15, self._check(temperature))

    def dynamic_viscosity(self, temperature):
        """Pa s at temperature in K."""
        t = self._check(temperature)
        return self.kinematic_viscosity(t) * self.density(t)

    def heat_capacity(self, temperature):
        """J/(kg K) at temperature in K."""
        return oil_heat_capacity(self.rho15, self._check(temperature))

    def conductivity(self, temperature):
        """W/(m K) at temperature in K."""
        return oil_conductivity(self.rho15, self._check(temperature))


@njit(cache=True)
def walther_nu(a, b, temperature):
    """Kinematic viscosity (m²/s) from Walther coefficients at temperature (K)."""
    return (10.0 ** (10.0 ** (a - b * np.log10(temperature))) - 0.7) * 1e-6


@njit(cache=True)
def oil_density(rho15, temperature):
    return rho15 * (1.0 - EXPANSION * (temperature - (15.0 + ZERO_CELSIUS)))


@njit(cache=True)
def oil_heat_capacity(rho15, temperature):
    return (1684.0 + 3.39 * (temperature - ZERO_CELSIUS)) / np.sqrt(rho15 / 1000.0)


@njit(cache=True)
def oil_conductivity(rho15, temperature):
    return 0.1172 * (1.0 - 5.4e-4 * (temperature - ZERO_CELSIUS)) / (rho15 / 1000.0)


@njit(cache=True)
def oil_dynamic_viscosity(params, temperature):
    """Pa s from packed (A, B, ρ15) at temperature (K); the form a compiled right-hand side calls."""
    return walther_nu(params[0], params[1], temperature) * oil_density(params[2], temperature)


SAE_GRADES = {
    "0W-30": Oil("0W-30", nu40=57.0, nu100=10.2, rho15=845.0),
    "5W-30": Oil("5W-30", nu40=66.0, nu100=11.2, rho15=850.0),
    "10W-30": Oil("10W-30", nu40=72.0, nu100=11.0, rho15=868.0),
    "10W-40": Oil("10W-40", nu40=95.0, nu100=14.5, rho15=870.0),
}


def oil_by_name(name: str) -> Oil:
    try:
        return SAE_GRADES[name]
    except KeyError:
        raise ParameterError(f"oil grade {name!r} is unknown; built-in grades: {', '.join(SAE_GRADES)}") from None
