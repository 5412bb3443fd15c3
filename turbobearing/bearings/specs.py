"""Plain SI descriptions of bearings as a model file states them; the bearing models are built from these.

Geometry is nominal (cold, at the reference temperature); operating clearances follow from the thermal
expansion data in ``ThermalSpec``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from turbobearing.errors import ParameterError, check_range
from turbobearing.lubricant import T_MAX_C, T_MIN_C, Oil
from turbobearing.units import ZERO_CELSIUS

FILM_MODELS = ("short", "database", "reynolds")
VISCOSITY_MAX = 10.0  # Pa s, largest fixed film viscosity accepted (an SAE 40 oil near 0 °C)
CAVITATION_MODELS = ("reynolds", "jfo", "none")  # "none": full (2π) film, short-bearing model only


@dataclass(frozen=True)
class AxialGroove:
    """A shallow axial groove in the outer surface of a film (the ring bore for the inner film).

    ``position`` is the angle of the groove centre in the frame of the grooved body (rad), ``arc`` its
    angular width (rad), ``depth`` (m) added to the film thickness over the arc and the full length.
    """

    position: float
    arc: float
    depth: float


@dataclass(frozen=True)
class FilmSpec:
    """One oil film between an inner cylinder (diameter ``diameter``) and an outer bore."""

    diameter: float  # m, of the inner member
    length: float  # m
    clearance: float  # m, radial, nominal
    model: str = "short"
    grid: tuple[int, int] = (121, 21)  # (circumferential, axial) nodes for database/Reynolds
    cavitation: str = "reynolds"
    roughness_inner: float = 0.2e-6  # m, Ra of the inner surface
    roughness_outer: float = 0.2e-6  # m, Ra of the bore
    circumferential_groove_width: float = 0.0  # m, a central supply groove in the bore (0 = none)
    axial_grooves: tuple[AxialGroove, ...] = ()
    # Pa s, a dynamic viscosity held fixed (isothermal studies, published models that give eta); None: the
    # oil's viscosity law at the film temperature. The film temperature still follows its heat balance.
    viscosity: float | None = None

    def check(self, where: str) -> None:
        check_range(f"{where}.diameter", self.diameter, 0.0, lo_inclusive=False, scale=1e-3, unit=" mm")
        check_range(f"{where}.length", self.length, 0.0, lo_inclusive=False, scale=1e-3, unit=" mm")
        check_range(f"{where}.clearance", self.clearance, 0.0, 0.05 * self.diameter, lo_inclusive=False, scale=1e-6, unit=" µm")
        if self.model not in FILM_MODELS:
            raise ParameterError(f"{where}.film = {self.model!r} is not one of {', '.join(FILM_MODELS)}")
        if self.cavitation not in CAVITATION_MODELS:
            raise ParameterError(f"{where}.cavitation = {self.cavitation!r} is not one of {', '.join(CAVITATION_MODELS)}")
        if self.cavitation == "none" and self.model != "short":
            raise ParameterError(f"{where}.cavitation = 'none' (full 2π film) is available with film = 'short' only, "
                                 f"not {self.model!r}")
        if self.grid[0] < 8 or self.grid[1] < 3:
            raise ParameterError(f"{where}.grid = {list(self.grid)} needs at least 8 circumferential and 3 axial nodes")
        check_range(f"{where}.roughness_inner", self.roughness_inner, 0.0, scale=1e-6, unit=" µm")
        check_range(f"{where}.roughness_outer", self.roughness_outer, 0.0, scale=1e-6, unit=" µm")
        check_range(f"{where}.circumferential_groove_width", self.circumferential_groove_width, 0.0, 0.5 * self.length, scale=1e-3, unit=" mm")
        if self.viscosity is not None:
            check_range(f"{where}.viscosity", self.viscosity, 0.0, VISCOSITY_MAX, lo_inclusive=False, scale=1e-3,
                        unit=" mPa·s")
        starts = []
        for i, g in enumerate(self.axial_grooves):
            check_range(f"{where}.axial_groove[{i}].arc", g.arc, 0.0, 2 * math.pi, lo_inclusive=False, scale=math.pi / 180, unit="°")
            check_range(f"{where}.axial_groove[{i}].depth", g.depth, 0.0, 10.0 * self.clearance, lo_inclusive=False, scale=1e-6, unit=" µm")
            starts.append(((g.position - 0.5 * g.arc) % (2 * math.pi), i))
        starts.sort()
        # each groove must end before the next one (cyclically) begins
        for k, (start, i) in enumerate(starts):
            nxt_start, j = starts[(k + 1) % len(starts)]
            if len(starts) > 1:
                gap = (nxt_start - start) % (2 * math.pi) or 2 * math.pi
                if self.axial_grooves[i].arc > gap + 1e-12:
                    raise ParameterError(f"{where}: axial grooves {i} and {j} overlap")


@dataclass(frozen=True)
class FeedHoles:
    """Radial oil holes through the floating ring, connecting outer and inner film at mid-length."""

    count: int
    diameter: float  # m
    axial_position: float = 0.0  # m from the film mid-plane
    angle: float = 0.0  # rad, angular position of the first hole in the ring frame


@dataclass(frozen=True)
class TemperatureTable:
    """A temperature (K) given over shaft speed (rad/s): linear between the points, the end values held
    beyond them (seed 003 Table 3 gives two speeds)."""

    speeds: tuple[float, ...]
    values: tuple[float, ...]

    def __call__(self, speed: float) -> float:
        return float(np.interp(abs(speed), self.speeds, self.values))

    def check(self, name: str, lo_c: float, hi_c: float) -> None:
        if len(self.speeds) != len(self.values) or len(self.speeds) < 1:
            raise ParameterError(f"{name}: speed_rpm and C must have the same number (>= 1) of entries")
        if any(b <= a for a, b in zip(self.speeds, self.speeds[1:])) or self.speeds[0] < 0.0:
            raise ParameterError(f"{name}: speed_rpm = {[round(s * 30 / math.pi, 6) for s in self.speeds]} must be >= 0 "
                                 "and strictly increasing")
        for i, v in enumerate(self.values):
            check_range(f"{name}.C[{i}]", v - ZERO_CELSIUS, lo_c, hi_c, unit=" °C")


Temperature = float | TemperatureTable | None  # K, K over speed, or not given


def temperature_at(t: Temperature, speed: float) -> float | None:
    """A given temperature (K) at shaft ``speed`` (rad/s); None when not given."""
    if t is None:
        return None
    return t(speed) if isinstance(t, TemperatureTable) else float(t)


# Solid parts may be hotter than the oil can be (a turbine-side housing); oil temperatures are held to
# the range where the viscosity law is trusted (turbobearing.lubricant: 0-200 °C).
PART_RANGE_C = (-50.0, 400.0)
OIL_RANGE_C = (T_MIN_C, T_MAX_C)


@dataclass(frozen=True)
class ThermalSpec:
    """Temperatures of the parts, their expansion coefficients (1/K) and the heat-path data.

    Each temperature is a number (K), a ``TemperatureTable`` over shaft speed or None. ``shaft`` and ``housing``
    given are boundary temperatures (seed 003 Table 3); omitted, the part is a lumped node whose only
    heat path is its film (an adiabatic wall at that film's temperature). ``inner_film`` / ``outer_film``
    given are prescribed (seed 003's method); omitted, they follow from the heat balance of
    ``turbobearing.bearings.ffrb_thermal``. Expansion defaults are seed 003's: steel shaft 9.0e-6, bronze
    ring 1.1e-5, cast-iron housing 2.04e-5.

    Heat paths: ``film_nusselt`` is the Nusselt number (hydraulic diameter 2c) of the film-to-wall
    coefficient h = Nu k / (2 c), 7.54 for laminar flow between isothermal parallel plates (Shah & London
    1978); ``ring_conductivity`` (W/(m K)) the ring's radial conduction (leaded tin bronze ~50);
    ``shaft_conductance`` / ``housing_conductance`` (W/K), when given, replace the film-to-journal /
    film-to-housing conductance h A of the correlation. ``shaft_conductivity`` (W/(m K)), when given, makes
    the journal surface a node between the film and the shaft: ``shaft_path_conductance`` (W/K) is the
    shaft's axial conduction from the journal to where ``shaft`` holds (the loader derives it from a beam
    rotor's elements); None: the journal is at the shaft temperature. ``time_constant`` is the lag of the
    film temperatures in time simulation (heat capacity of the ring and nearby solids over their
    conductance: tenths of a second for a 6 g ring and a few W/K).
    """

    shaft: Temperature = None
    housing: Temperature = None
    inner_film: Temperature = None
    outer_film: Temperature = None
    reference: float = 293.15
    expansion_shaft: float = 9.0e-6
    expansion_ring: float = 1.1e-5
    expansion_housing: float = 2.04e-5
    film_nusselt: float = 7.54
    ring_conductivity: float = 50.0  # W/(m K)
    shaft_conductance: float | None = None  # W/K
    housing_conductance: float | None = None  # W/K
    shaft_conductivity: float | None = None  # W/(m K)
    shaft_path_conductance: float | None = None  # W/K
    time_constant: float = 0.2  # s

    def check(self, where: str) -> None:
        for name, t, (lo, hi) in (("shaft", self.shaft, PART_RANGE_C), ("housing", self.housing, PART_RANGE_C),
                                  ("inner_film", self.inner_film, OIL_RANGE_C),
                                  ("outer_film", self.outer_film, OIL_RANGE_C)):
            key = f"{where} thermal.{name}_C"
            if isinstance(t, TemperatureTable):
                t.check(key, lo, hi)
            elif t is not None:
                check_range(key, t - ZERO_CELSIUS, lo, hi, unit=" °C")
        check_range(f"{where} thermal.film_nusselt", self.film_nusselt, 0.0)
        check_range(f"{where} thermal.ring_conductivity_W_per_mK", self.ring_conductivity, 0.0, unit=" W/(m K)")
        if self.shaft_conductivity is not None:
            check_range(f"{where} thermal.shaft_conductivity_W_per_mK", self.shaft_conductivity, 0.0, unit=" W/(m K)")
        for name, g in (("shaft_conductance_W_per_K", self.shaft_conductance),
                        ("housing_conductance_W_per_K", self.housing_conductance),
                        ("shaft_path_conductance", self.shaft_path_conductance)):
            if g is not None:
                check_range(f"{where} thermal.{name}", g, 0.0, unit=" W/K")
        check_range(f"{where} thermal.time_constant", self.time_constant, 0.0, lo_inclusive=False, unit=" s")

    def at(self, speed: float) -> tuple[float | None, float | None, float | None, float | None]:
        """(shaft, housing, inner film, outer film) temperatures (K) given at shaft ``speed`` (rad/s)."""
        return tuple(temperature_at(t, speed) for t in (self.shaft, self.housing, self.inner_film, self.outer_film))


@dataclass(frozen=True)
class LinearCoefficients:
    """Stiffness and damping (N/m, N s/m) standing in for a nonlinear bearing in modal analysis."""

    stiffness: tuple[tuple[float, float], tuple[float, float]]
    damping: tuple[tuple[float, float], tuple[float, float]]


@dataclass(frozen=True)
class FloatingRingSpec:
    name: str
    node: int
    oil: Oil
    supply_pressure: float  # Pa (gauge)
    supply_temperature: float  # K
    inner: FilmSpec
    outer: FilmSpec
    ring_mass: float  # kg
    ring_polar_inertia: float  # kg m²
    ring_transverse_inertia: float | None  # kg m²; not used (the ring translates and spins, it does not tilt)
    feed_holes: FeedHoles | None = None
    thermal: ThermalSpec = field(default_factory=ThermalSpec)
    linearized: LinearCoefficients | None = None
    kind: str = "floating_ring"

    @property
    def ring_inner_diameter(self) -> float:
        return self.inner.diameter + 2.0 * self.inner.clearance

    @property
    def ring_outer_diameter(self) -> float:
        return self.outer.diameter

    def __post_init__(self):
        where = f"bearing {self.name!r}"
        self.inner.check(f"{where} inner")
        self.outer.check(f"{where} outer")
        if self.ring_outer_diameter <= self.ring_inner_diameter:
            raise ParameterError(
                f"{where}: ring outer diameter {self.ring_outer_diameter * 1e3:g} mm must be larger than the ring "
                f"inner diameter {self.ring_inner_diameter * 1e3:g} mm (journal diameter + 2 × inner clearance)"
            )
        check_range(f"{where} supply_pressure", self.supply_pressure, 0.0, 1e8, scale=1e6, unit=" MPa")
        self.thermal.check(where)
        check_range(f"{where} ring.mass", self.ring_mass, 0.0, lo_inclusive=False)
        check_range(f"{where} ring.polar_inertia", self.ring_polar_inertia, 0.0, lo_inclusive=False)
        if self.ring_transverse_inertia is not None:
            check_range(f"{where} ring.transverse_inertia", self.ring_transverse_inertia, 0.0, lo_inclusive=False)
        if self.feed_holes is not None:
            h = self.feed_holes
            if h.count < 1:
                raise ParameterError(f"{where} feed_holes.count = {h.count} must be >= 1")
            wall = 0.5 * (self.ring_outer_diameter - self.ring_inner_diameter)
            check_range(f"{where} feed_holes.diameter", h.diameter, 0.0, min(self.inner.length, math.pi * self.ring_inner_diameter / h.count), lo_inclusive=False, scale=1e-3, unit=" mm")
            half = 0.5 * min(self.inner.length, self.outer.length) - 0.5 * h.diameter
            check_range(f"{where} feed_holes.axial_position", h.axial_position, -half, half, scale=1e-3, unit=" mm")
            if wall <= 0:
                raise ParameterError(f"{where}: the ring wall is too thin for feed holes")


@dataclass(frozen=True)
class CageSpec:
    """The cage as a body with ball–pocket dry contacts (``[bearing.cage]``, seed 004 § 3.4): pockets with
    ``pocket_clearance`` (circumferential play of a ball at the pitch circle), the cage's ``mass`` (a
    ring at the pitch radius) and its material."""

    pocket_clearance: float  # m
    mass: float  # kg
    modulus: float = 208e9  # Pa
    poisson: float = 0.3

    def check(self, where: str, ball_count: int, ball_diameter: float, pitch_diameter: float) -> None:
        web = math.pi * pitch_diameter / ball_count - ball_diameter  # ball-to-ball gap on the pitch circle
        check_range(f"{where} cage.pocket_clearance", self.pocket_clearance, 0.0, 0.5 * web, lo_inclusive=False,
                    hi_inclusive=False, scale=1e-6, unit=" µm (the pockets must leave a web between the balls)")
        check_range(f"{where} cage.mass", self.mass, 0.0, lo_inclusive=False, scale=1e-3, unit=" g")
        check_range(f"{where} cage.E", self.modulus, 0.0, lo_inclusive=False, scale=1e9, unit=" GPa")
        check_range(f"{where} cage.nu", self.poisson, 0.0, 0.5, hi_inclusive=False)


@dataclass(frozen=True)
class EHLSpec:
    """Lubrication and surface data of the ball–raceway contacts (``[bearing.ehl]``).

    ``temperature`` is the oil temperature at the contact inlets (None: the supply temperature);
    ``roughness_*`` are rms values (Λ = h_min / √(σ_ball² + σ_race²)); the solid's conductivity,
    density and heat capacity enter the flash temperature (seed 004 Eq. 2; AISI 52100 defaults).
    """

    pressure_viscosity: float = 2.0e-8  # 1/Pa
    temperature: float | None = None  # K
    traction_coefficient: float = 0.05
    roughness_ball: float = 0.02e-6  # m rms
    roughness_race: float = 0.05e-6  # m rms
    solid_conductivity: float = 46.0  # W/(m K)
    solid_density: float = 7800.0  # kg/m³
    solid_heat_capacity: float = 475.0  # J/(kg K)

    def check(self, where: str) -> None:
        check_range(f"{where} ehl.pressure_viscosity", self.pressure_viscosity, 0.0, 1e-7, lo_inclusive=False, scale=1e-9, unit=" 1/GPa")
        check_range(f"{where} ehl.traction_coefficient", self.traction_coefficient, 0.0, 0.2)
        check_range(f"{where} ehl.roughness_ball", self.roughness_ball, 0.0, 5e-6, scale=1e-6, unit=" µm")
        check_range(f"{where} ehl.roughness_race", self.roughness_race, 0.0, 5e-6, scale=1e-6, unit=" µm")
        if self.roughness_ball + self.roughness_race <= 0.0:
            raise ParameterError(f"{where} ehl: roughness_ball and roughness_race are both 0 (Λ needs a roughness)")
        check_range(f"{where} ehl.solid_conductivity", self.solid_conductivity, 0.0, lo_inclusive=False, unit=" W/(m K)")
        check_range(f"{where} ehl.solid_density", self.solid_density, 0.0, lo_inclusive=False, unit=" kg/m³")
        check_range(f"{where} ehl.solid_heat_capacity", self.solid_heat_capacity, 0.0, lo_inclusive=False, unit=" J/(kg K)")


@dataclass(frozen=True)
class BallSFDSpec:
    """An angular-contact ball bearing in a non-rotating cartridge carried by a squeeze film damper.

    Ring and ball geometry after the usual Harris notation: groove curvature ratios f = r_groove / d_ball,
    free contact angle α0 (the angle of the unloaded contact line when the clearance is taken up
    axially), radial clearance c_r (the radial distance the groove-curvature centres lack for contact in
    the centred bearing, = Pd/2), rigid axial preload (the force each bearing carries at standstill when
    the pair is set up). ``thrust_direction`` (+1 / −1) is the direction of shaft load along z this
    bearing's contact angle carries. The damper film is a ``FilmSpec`` whose inner member (the
    cartridge) does not spin; ``cartridge_mass`` is the share of the cartridge this bearing carries.
    """

    name: str
    node: int
    oil: Oil
    supply_pressure: float  # Pa
    supply_temperature: float  # K
    ball_count: int
    ball_diameter: float  # m
    pitch_diameter: float  # m
    contact_angle: float  # rad
    inner_curvature: float  # -
    outer_curvature: float  # -
    radial_clearance: float  # m
    preload: float  # N, axial
    elastic_modulus: float  # Pa (rings; balls too unless ball_modulus is given)
    poisson_ratio: float
    damper: FilmSpec
    cartridge_mass: float  # kg
    linearized: LinearCoefficients | None = None
    ball_modulus: float | None = None  # Pa (None: the rings')
    ball_poisson: float | None = None
    ball_density: float = 7800.0  # kg/m³
    thrust_direction: int = 1
    ehl: EHLSpec = field(default_factory=EHLSpec)
    per_ball_outputs: bool = False
    stop_radius: float = 0.02  # m, crowning radius of the cartridge's axial stop (Hertz dry contact)
    stop_modulus: float = 208e9  # Pa
    stop_poisson: float = 0.3
    cage: CageSpec | None = None  # None: no ball–cage contacts (the cage turns with the balls' mean speed)
    kind: str = "ball_sfd"

    @property
    def conformity_distance(self) -> float:
        """A0 = (f_i + f_o − 1) D: distance of the groove-curvature centres at first contact (m)."""
        return (self.inner_curvature + self.outer_curvature - 1.0) * self.ball_diameter

    def __post_init__(self):
        where = f"bearing {self.name!r}"
        if self.ball_count < 3:
            raise ParameterError(f"{where} ball_count = {self.ball_count} must be >= 3")
        check_range(f"{where} ball_diameter", self.ball_diameter, 0.0, lo_inclusive=False, scale=1e-3, unit=" mm")
        check_range(f"{where} pitch_diameter", self.pitch_diameter, self.ball_diameter, lo_inclusive=False, scale=1e-3, unit=" mm")
        if self.ball_count * self.ball_diameter >= math.pi * self.pitch_diameter:
            raise ParameterError(f"{where}: {self.ball_count} balls of {self.ball_diameter * 1e3:g} mm do not fit on a "
                                 f"{self.pitch_diameter * 1e3:g} mm pitch circle")
        check_range(f"{where} contact_angle", self.contact_angle, 0.0, 0.5 * math.pi, lo_inclusive=False,
                    hi_inclusive=False, scale=math.pi / 180, unit="°")
        check_range(f"{where} inner_curvature", self.inner_curvature, 0.5, 0.6, lo_inclusive=False)
        check_range(f"{where} outer_curvature", self.outer_curvature, 0.5, 0.6, lo_inclusive=False)
        # the groove centres of the unloaded bearing must keep their radial order (A0 cos α0 − c_r > 0)
        radial = self.conformity_distance * math.cos(self.contact_angle)
        check_range(f"{where} radial_clearance", self.radial_clearance, 0.0, radial, hi_inclusive=False, scale=1e-6,
                    unit=" µm (a larger clearance lets the ball out of the grooves)")
        check_range(f"{where} preload", self.preload, 0.0, unit=" N")
        check_range(f"{where} elastic_modulus", self.elastic_modulus, 0.0, lo_inclusive=False, scale=1e9, unit=" GPa")
        check_range(f"{where} poisson_ratio", self.poisson_ratio, 0.0, 0.5, hi_inclusive=False)
        if self.ball_modulus is not None:
            check_range(f"{where} ball_modulus", self.ball_modulus, 0.0, lo_inclusive=False, scale=1e9, unit=" GPa")
        if self.ball_poisson is not None:
            check_range(f"{where} ball_poisson", self.ball_poisson, 0.0, 0.5, hi_inclusive=False)
        check_range(f"{where} ball_density", self.ball_density, 0.0, lo_inclusive=False, unit=" kg/m³")
        if self.thrust_direction not in (1, -1):
            raise ParameterError(f"{where} thrust_direction = {self.thrust_direction!r} must be +1 or -1")
        check_range(f"{where} cartridge_mass", self.cartridge_mass, 0.0, lo_inclusive=False, unit=" kg")
        check_range(f"{where} cartridge.axial_contact_radius", self.stop_radius, 0.0, lo_inclusive=False, scale=1e-3, unit=" mm")
        check_range(f"{where} cartridge.axial_contact_E", self.stop_modulus, 0.0, lo_inclusive=False, scale=1e9, unit=" GPa")
        check_range(f"{where} cartridge.axial_contact_nu", self.stop_poisson, 0.0, 0.5, hi_inclusive=False)
        check_range(f"{where} supply_pressure", self.supply_pressure, 0.0, 1e8, scale=1e6, unit=" MPa")
        self.damper.check(f"{where} damper")
        self.ehl.check(where)
        if self.cage is not None:
            self.cage.check(where, self.ball_count, self.ball_diameter, self.pitch_diameter)
