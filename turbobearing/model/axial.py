"""``[[axial_bearing]]`` and ``[axial_load]`` of a model file → their SI descriptions (``bearings.axial_specs``)."""

from __future__ import annotations

import math

from turbobearing.bearings.axial_specs import AxialLinearSpec, AxialLoadSpec, ThrustBearingSpec
from turbobearing.film.thrust import SectorPads
from turbobearing.model.schema import Table
from turbobearing.units import DEG, MM, MPA, RPM, UM, celsius_to_kelvin


def axial_bearings(top: Table, n_nodes: int, oil_of) -> tuple:
    """Every ``[[axial_bearing]]``; ``oil_of(table)`` reads an ``oil`` key as the radial bearings do."""
    out = []
    for t in top.tables("axial_bearing"):
        kind = t.string("kind", choices=("thrust", "linear"))
        name = t.string("name")
        node = t.integer("node", lo=0, hi=n_nodes - 1)
        if kind == "linear":
            spec = AxialLinearSpec(name, node, t.positive("stiffness_N_per_m"), t.nonnegative("damping_Ns_per_m", 0.0))
        else:
            spec = _thrust(t, name, node, oil_of)
        t.finish()
        spec.check()
        out.append(spec)
    return tuple(out)


def _thrust(t: Table, name: str, node: int, oil_of) -> ThrustBearingSpec:
    grid = t.numbers("grid", [31, 15], length=2)
    temperature = t.number("temperature_C", None)
    pads = SectorPads(
        inner_radius=0.5 * t.positive("inner_diameter_mm") * MM,
        outer_radius=0.5 * t.positive("outer_diameter_mm") * MM,
        n_pads=t.integer("pads", lo=1, hi=64),
        groove_angle=t.nonnegative("groove_angle_deg") * DEG,
        taper_depth=t.number("taper_depth_um") * UM,
        taper_fraction=t.number("taper_fraction", 0.8),
    )
    return ThrustBearingSpec(
        name=name, node=node, pads=pads,
        end_play=t.positive("end_play_um") * UM,
        oil=oil_of(t),
        supply_pressure=t.nonnegative("supply_pressure_MPa") * MPA,
        supply_temperature=celsius_to_kelvin(t.number("supply_temperature_C", lo=0.0, hi=200.0)),
        collar_diameter=t.positive("collar_diameter_mm") * MM,
        grid=(int(grid[0]), int(grid[1])),
        conductance=t.nonnegative("conductance_W_per_K", 0.0),
        thermal_time_constant=t.positive("thermal_time_constant_s", 0.5),
        temperature=None if temperature is None else celsius_to_kelvin(temperature),
        roughness=t.nonnegative("roughness_um", 0.4) * UM,
    )


def axial_load(top: Table, n_nodes: int, gravity: float) -> tuple[AxialLoadSpec | None, float]:
    """``[axial_load]`` (or None) and the lateral gravity g cos(tilt) of a tilted axis."""
    t = top.table("axial_load", required=False)
    if t is None:
        return None, gravity
    speeds = t.numbers("speed_rpm", [])
    forces = t.numbers("thrust_N", [])
    spec = AxialLoadSpec(
        node=t.integer("node", lo=0, hi=n_nodes - 1),
        constant=t.number("force_N", 0.0),
        speeds=tuple(s * RPM for s in speeds),
        forces=tuple(forces),
        axis_tilt=t.number("axis_tilt_deg", 0.0) * DEG,
        gravity=gravity,
    )
    t.finish()
    spec.check()
    return spec, gravity * math.cos(spec.axis_tilt)
