"""Model-file keys as co-simulation parameters: every physical number of a model file, by its key path.

An FMU carries its model file (TOML) as a resource. Each physical number of the tables it adapts – the
keys present in the file and the optional keys the loader fills with defaults – becomes one FMU
parameter named by its key path relative to the component (``inner.clearance_um``,
``body[0].mass_kg``, ``model.gravity_m_per_s2``), in the edge unit its key names (``mm``, ``um``,
``degC``, ...; FMI unit definitions with factor and offset to SI below). At initialisation the values
are written back into the file's data and the file is parsed by the ordinary loader
(``turbobearing.model.loader.parse_model``), so overrides get exactly the checks, messages and SI
conversion of a model file.

Structural entries stay fixed by the embedded file: names, kinds, film models, oil grade names, node
numbers, counts, repeats, grids, flags and lists (changing them changes the system's structure, not a
value).
"""

from __future__ import annotations

import copy
import math
import tomllib
from dataclasses import dataclass, replace

from turbobearing.cosim.toml_write import dumps
from turbobearing.errors import ParameterError, TurbobearingError
from turbobearing.lubricant import SAE_GRADES

# keys that are structural (integers that pick nodes or counts, grids) although numeric
STRUCTURAL = frozenset({"count", "pads", "node", "repeat", "grid", "campbell_speeds_rpm", "node_z_mm"})

# FMI unit definitions: name -> (base-unit exponents, factor, offset); SI value = factor * value + offset
UNITS: dict[str, tuple[dict[str, int], float, float]] = {
    "m": ({"m": 1}, 1.0, 0.0),
    "mm": ({"m": 1}, 1e-3, 0.0),
    "um": ({"m": 1}, 1e-6, 0.0),
    "m/s": ({"m": 1, "s": -1}, 1.0, 0.0),
    "m/s2": ({"m": 1, "s": -2}, 1.0, 0.0),
    "m/s3": ({"m": 1, "s": -3}, 1.0, 0.0),
    "1/kg": ({"kg": -1}, 1.0, 0.0),
    "1/s2": ({"s": -2}, 1.0, 0.0),
    "kg": ({"kg": 1}, 1.0, 0.0),
    "kg.m2": ({"kg": 1, "m": 2}, 1.0, 0.0),
    "kg/m3": ({"kg": 1, "m": -3}, 1.0, 0.0),
    "g.mm": ({"kg": 1, "m": 1}, 1e-6, 0.0),
    "g.mm2": ({"kg": 1, "m": 2}, 1e-9, 0.0),
    "N": ({"kg": 1, "m": 1, "s": -2}, 1.0, 0.0),
    "N.m": ({"kg": 1, "m": 2, "s": -2}, 1.0, 0.0),
    "N/m": ({"kg": 1, "s": -2}, 1.0, 0.0),
    "N.s/m": ({"kg": 1, "s": -1}, 1.0, 0.0),
    "N.m/rad": ({"kg": 1, "m": 2, "s": -2, "rad": -1}, 1.0, 0.0),
    "N.m.s/rad": ({"kg": 1, "m": 2, "s": -1, "rad": -1}, 1.0, 0.0),
    "Pa": ({"kg": 1, "m": -1, "s": -2}, 1.0, 0.0),
    "MPa": ({"kg": 1, "m": -1, "s": -2}, 1e6, 0.0),
    "GPa": ({"kg": 1, "m": -1, "s": -2}, 1e9, 0.0),
    "Pa.s": ({"kg": 1, "m": -1, "s": -1}, 1.0, 0.0),
    "mPa.s": ({"kg": 1, "m": -1, "s": -1}, 1e-3, 0.0),
    "cSt": ({"m": 2, "s": -1}, 1e-6, 0.0),
    "m3/s": ({"m": 3, "s": -1}, 1.0, 0.0),
    "K": ({"K": 1}, 1.0, 0.0),
    "degC": ({"K": 1}, 1.0, 273.15),
    "1/K": ({"K": -1}, 1.0, 0.0),
    "W": ({"kg": 1, "m": 2, "s": -3}, 1.0, 0.0),
    "W/K": ({"kg": 1, "m": 2, "s": -3, "K": -1}, 1.0, 0.0),
    "W/(m.K)": ({"kg": 1, "m": 1, "s": -3, "K": -1}, 1.0, 0.0),
    "s": ({"s": 1}, 1.0, 0.0),
    "1/s": ({"s": -1}, 1.0, 0.0),
    "rad": ({"rad": 1}, 1.0, 0.0),
    "deg": ({"rad": 1}, math.pi / 180.0, 0.0),
    "rad/s": ({"rad": 1, "s": -1}, 1.0, 0.0),
    "rpm": ({"rad": 1, "s": -1}, math.pi / 30.0, 0.0),
    "1": ({}, 1.0, 0.0),
}

# key suffix -> unit, longest first (the model file's unit-in-the-name convention)
_SUFFIX = [
    ("_Nms_per_rad", "N.m.s/rad"), ("_Nm_per_rad", "N.m/rad"), ("_Ns_per_m", "N.s/m"), ("_N_per_m", "N/m"),
    ("_W_per_mK", "W/(m.K)"), ("_W_per_K", "W/K"), ("_per_K", "1/K"), ("_kg_per_m3", "kg/m3"), ("_m_per_s2", "m/s2"), ("_per_s", "1/s"),
    ("_kgm2", "kg.m2"), ("_gmm2", "g.mm2"), ("_gmm", "g.mm"), ("_GPa", "GPa"), ("_MPa", "MPa"), ("_mPas", "mPa.s"), ("_cSt", "cSt"),
    ("_rpm", "rpm"), ("_deg", "deg"), ("_mm", "mm"), ("_um", "um"), ("_kg", "kg"), ("_C", "degC"), ("_N", "N"),
    ("_s", "s"),
]


def unit_of_key(key: str) -> str:
    for suffix, unit in _SUFFIX:
        if key.endswith(suffix):
            return unit
    return "1"


# defaults the loader uses for optional keys, by table kind (a test checks they rebuild the same model)
DEFAULTS = {
    "model": {"gravity_m_per_s2": 9.81},
    "rotor.beam": {"rayleigh_alpha_per_s": 0.0, "rayleigh_beta_s": 0.0, "axial_force_N": 0.0},
    "rotor.jeffcott": {"rayleigh_alpha_per_s": 0.0, "rayleigh_beta_s": 0.0},
    "element": {"inner_diameter_mm": 0.0},
    "spring": {"damping_Ns_per_m": 0.0},
    "body": {"polar_inertia_kgm2": 0.0, "transverse_inertia_kgm2": 0.0, "unbalance_gmm": 0.0,
             "unbalance_angle_deg": 0.0, "couple_unbalance_gmm2": 0.0, "couple_angle_deg": 0.0},
    "film": {"roughness_inner_um": 0.2, "roughness_outer_um": 0.2, "circumferential_groove_mm": 0.0},
    "feed_holes": {"axial_position_mm": 0.0, "angle_deg": 0.0},
    "thermal": {"reference_C": 20.0, "expansion_shaft_per_K": 9.0e-6, "expansion_ring_per_K": 1.1e-5,
                "expansion_housing_per_K": 2.04e-5, "film_nusselt": 7.54, "ring_conductivity_W_per_mK": 50.0,
                "time_constant_s": 0.2},
    "operation": {"drive_stiffness_Nm_per_rad": 100.0, "drive_damping_Nms_per_rad": 1.0},
    "output": {"offset_mm": 0.0},
}

_DESCRIPTIONS = {
    "gravity_m_per_s2": "gravitational acceleration (along -y)",
    "E_GPa": "Young's modulus", "nu": "Poisson's ratio", "rho_kg_per_m3": "density",
    "rayleigh_alpha_per_s": "Rayleigh damping, mass factor (C = alpha M + beta K)",
    "rayleigh_beta_s": "Rayleigh damping, stiffness factor", "axial_force_N": "axial tension (stress stiffening)",
    "length_mm": "length", "outer_diameter_mm": "outer diameter", "inner_diameter_mm": "inner (bore) diameter",
    "stiffness_N_per_m": "spring stiffness", "damping_Ns_per_m": "spring damping",
    "mass_kg": "mass", "polar_inertia_kgm2": "polar moment of inertia", "transverse_inertia_kgm2": "transverse moment of inertia",
    "unbalance_gmm": "static unbalance", "unbalance_angle_deg": "angle of the static unbalance (rotor-fixed x axis)",
    "couple_unbalance_gmm2": "couple unbalance", "couple_angle_deg": "angle of the couple unbalance",
    "supply_pressure_MPa": "oil supply pressure (gauge)", "supply_temperature_C": "oil supply temperature",
    "diameter_mm": "diameter", "clearance_um": "radial clearance (nominal, at the reference temperature)",
    "roughness_inner_um": "roughness Ra of the inner surface", "roughness_outer_um": "roughness Ra of the bore",
    "circumferential_groove_mm": "width of a central circumferential groove",
    "viscosity_mPas": "dynamic viscosity held fixed (replaces the oil's viscosity law in this film)", "position_deg": "angle of the first groove centre",
    "arc_deg": "angular width", "depth_um": "depth", "axial_position_mm": "axial position from the film mid-plane",
    "angle_deg": "angle of the first hole", "shaft_C": "shaft temperature", "housing_C": "housing temperature",
    "inner_film_C": "inner film temperature (held)", "outer_film_C": "outer film temperature (held)",
    "reference_C": "temperature of the nominal dimensions", "expansion_shaft_per_K": "expansion coefficient of the shaft",
    "expansion_ring_per_K": "expansion coefficient of the ring", "expansion_housing_per_K": "expansion coefficient of the housing",
    "film_nusselt": "Nusselt number of the film-to-wall heat transfer (hydraulic diameter 2c)",
    "ring_conductivity_W_per_mK": "thermal conductivity of the ring",
    "shaft_conductivity_W_per_mK": "thermal conductivity of the shaft (its axial conduction from the journal)",
    "shaft_conductance_W_per_K": "film-to-journal conductance (replaces the correlation)",
    "housing_conductance_W_per_K": "film-to-housing conductance (replaces the correlation)",
    "time_constant_s": "lag of the film temperatures",
    "nu40_cSt": "kinematic viscosity at 40 degC", "nu100_cSt": "kinematic viscosity at 100 degC",
    "density_kg_per_m3": "density at 15 degC", "from_rpm": "speed at the start of the run-up", "to_rpm": "speed at the end of the run-up",
    "speed_rpm": "constant speed", "duration_s": "duration of the run-up (speed held after it)",
    "drive_stiffness_Nm_per_rad": "speed controller: torsional stiffness", "drive_damping_Nms_per_rad": "speed controller: torsional damping",
    "offset_mm": "axial offset from the node (rigid extension)",
    # ball bearings
    "pitch_diameter_mm": "pitch circle diameter", "contact_angle_deg": "free contact angle",
    "inner_groove_curvature": "inner groove radius / ball diameter", "outer_groove_curvature": "outer groove radius / ball diameter",
    "radial_clearance_um": "radial clearance Pd/2", "axial_preload_N": "rigid axial preload at standstill",
    "inner_raceway_diameter_mm": "inner raceway (groove bottom) diameter", "outer_raceway_diameter_mm": "outer raceway (groove bottom) diameter",
    "ball_E_GPa": "Young's modulus of the balls", "ball_nu": "Poisson's ratio of the balls", "ball_density_kg_per_m3": "density of the balls",
    "pressure_viscosity_per_GPa": "pressure-viscosity coefficient", "temperature_C": "oil temperature at the contact inlets",
    "traction_coefficient": "EHL traction coefficient", "roughness_ball_um": "rms roughness of the balls",
    "roughness_race_um": "rms roughness of the raceways", "solid_conductivity_W_per_mK": "thermal conductivity of the rings",
    "solid_density_kg_per_m3": "density of the rings", "solid_heat_capacity_J_per_kgK": "heat capacity of the rings",
    "axial_contact_radius_mm": "crowning radius of the cartridge's axial stop (Hertz dry contact)",
    "axial_contact_E_GPa": "Young's modulus of the axial stop", "axial_contact_nu": "Poisson's ratio of the axial stop",
    # thrust bearings
    "collar_diameter_mm": "thrust collar diameter", "groove_angle_deg": "angular width of each radial feed groove",
    "taper_depth_um": "depth of each pad's taper at its leading edge", "taper_fraction": "tapered share of each pad's arc",
    "end_play_um": "total axial clearance (both films at a centred collar)",
    "conductance_W_per_K": "heat conductance of each face into collar and thrust plate",
    "thermal_time_constant_s": "time constant of the film temperatures", "roughness_um": "composite rms roughness of pad and collar",
}
for _k in ("kxx", "kxy", "kyx", "kyy"):
    _DESCRIPTIONS[f"{_k}_N_per_m"] = f"linear stiffness {_k[1:]}"
for _k in ("cxx", "cxy", "cyx", "cyy"):
    _DESCRIPTIONS[f"{_k}_Ns_per_m"] = f"linear damping {_k[1:]}"


@dataclass(frozen=True)
class ModelParameter:
    """One FMU parameter: a number of the model file, by its path into the TOML document."""

    name: str  # FMU variable name
    path: tuple  # keys and list indices into the TOML document
    unit: str
    description: str
    start: float
    # the range the loader checks (None: unchecked), in the parameter's unit
    lo: float | None = None
    hi: float | None = None
    lo_inclusive: bool = True
    hi_inclusive: bool = True


def with_ranges(params: list[ModelParameter], source: str) -> list[ModelParameter]:
    """``params`` with the ranges the loader checks when it parses ``source`` (recorded while it parses:
    the same checks the component's initialisation runs, so an FMU's min/max are what it enforces)."""
    from turbobearing.model.loader import parse_model
    from turbobearing.model.schema import recorded_ranges

    with recorded_ranges() as ranges:
        try:
            parse_model(source, "<ranges>")
        except TurbobearingError:
            pass
    out = []
    for p in params:
        *table, key = p.path
        where = "".join(f"[{k}]" if isinstance(k, int) else (f".{k}" if i else k) for i, k in enumerate(table))
        r = ranges.get((where, key))
        out.append(replace(p, lo=r[0], hi=r[1], lo_inclusive=r[2], hi_inclusive=r[3]) if r else p)
    return out


def _table_kind(path: tuple, data: dict) -> str | None:
    keys = [p for p in path if isinstance(p, str)]
    last = keys[-1] if keys else ""
    if path == ("model",):
        return "model"
    if path == ("rotor",):
        return f"rotor.{data['rotor'].get('kind', 'beam')}"
    if keys[:1] == ["rotor"] and last in ("element", "spring"):
        return last
    if keys[:1] == ["bearing"] and last in ("inner", "outer", "damper"):
        return "film"
    return {"body": "body", "feed_holes": "feed_holes", "thermal": "thermal", "operation": "operation",
            "output": "output"}.get(last)


def _get(data, path):
    for p in path:
        data = data[p]
    return data


def _flatten(data: dict, path: tuple, name: str, context: str, out: list, skip=frozenset()) -> None:
    table = _get(data, path)
    kind = _table_kind(path, data)
    items = dict(table)  # the file's keys in its order, then the loader's defaults for absent ones
    for key, value in DEFAULTS.get(kind, {}).items():
        items.setdefault(key, value)
    for key, value in items.items():
        if key in STRUCTURAL or key in skip:
            continue
        pname = f"{name}.{key}" if name else key
        if isinstance(value, dict):
            _flatten(data, path + (key,), pname, f"{context} {key}".strip(), out)
        elif isinstance(value, list) and value and all(isinstance(x, dict) for x in value):
            for i in range(len(value)):
                _flatten(data, path + (key, i), f"{pname}[{i}]", f"{context} {key}[{i}]".strip(), out)
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            desc = _DESCRIPTIONS.get(key, key)
            out.append(ModelParameter(pname, path + (key,), unit_of_key(key), f"{context}: {desc}" if context else desc,
                                      float(value)))


def _oil_parameters(data: dict, path: tuple, prefix: str, context: str, out: list) -> None:
    """The oil as three numbers; a grade name is replaced by its table form on write-back."""
    oil = _get(data, path).get("oil")
    if isinstance(oil, str):
        if oil not in SAE_GRADES:
            return  # the loader reports the unknown grade
        g = SAE_GRADES[oil]
        vals = {"nu40_cSt": g.nu40, "nu100_cSt": g.nu100, "density_kg_per_m3": g.rho15}
    elif isinstance(oil, dict):
        vals = {k: oil[k] for k in ("nu40_cSt", "nu100_cSt", "density_kg_per_m3") if k in oil}
    else:
        return
    for k, v in vals.items():
        out.append(ModelParameter(f"{prefix}oil.{k}", path + ("oil", k), unit_of_key(k),
                                  f"{context} oil: {_DESCRIPTIONS[k]}".strip(), float(v)))


def ensure_tables(data: dict, bearing_index: int | None = None) -> dict:
    """A copy of the document with the optional tables whose defaults become parameters made explicit."""
    data = copy.deepcopy(data)
    if bearing_index is not None:
        b = data["bearing"][bearing_index]
        if b.get("kind") == "floating_ring":
            b.setdefault("thermal", {})
    return data


def bearing_parameters(data: dict, index: int, table: str = "bearing") -> list[ModelParameter]:
    """Parameters of bearing ``index`` of a model document's ``[[table]]`` (``bearing`` or
    ``axial_bearing``; names relative to its table) + gravity."""
    data = ensure_tables(data, index if table == "bearing" else None)
    out: list[ModelParameter] = []
    # no bearing name in the texts: one FMU file serves every bearing of its kind (start values per instance)
    context = table.replace("_", " ")
    _oil_parameters(data, (table, index), "", context, out)
    _flatten(data, (table, index), "", context, out, skip=frozenset({"oil", "linearized"}))
    _flatten(data, ("model",), "model", "", out)
    return out


def rotor_parameters(data: dict) -> list[ModelParameter]:
    """Parameters of rotor, bodies, materials, speed programme, output points and gravity."""
    data = ensure_tables(data)
    out: list[ModelParameter] = []
    _flatten(data, ("model",), "model", "", out)
    for mat in data.get("materials", {}):
        _flatten(data, ("materials", mat), f"materials.{mat}", f"material {mat!r}", out)
    _flatten(data, ("rotor",), "rotor", "rotor", out)
    for i, b in enumerate(data.get("body", [])):
        _flatten(data, ("body", i), f"body[{i}]", f"body {b.get('name', i)!r}", out)
    _flatten(data, ("operation",), "operation", "operation", out)
    for i, p in enumerate(data.get("output", [])):
        _flatten(data, ("output", i), f"output[{i}]", f"output point {p.get('name', i)!r}", out)
    return out


def apply_parameters(data: dict, params: list[ModelParameter], values: dict[str, float],
                     bearing_index: int | None = None) -> dict:
    """A copy of the document with each parameter's value written at its path (tables created as needed)."""
    data = ensure_tables(data, bearing_index)
    for p in params:
        if p.name not in values:
            continue
        v = float(values[p.name])
        if not math.isfinite(v):
            raise ParameterError(f"parameter {p.name} = {v} must be finite")
        node = data
        for k in p.path[:-1]:
            if k == "oil" and isinstance(node.get("oil"), str):
                grade = SAE_GRADES[node["oil"]]
                node["oil"] = {"name": grade.name, "nu40_cSt": grade.nu40, "nu100_cSt": grade.nu100,
                               "density_kg_per_m3": grade.rho15}
            node = node[k]
        node[p.path[-1]] = v
    return data


def model_text(source: str, params: list[ModelParameter], values: dict[str, float],
               bearing_index: int | None = None) -> str:
    """The model file text with the parameter values written in (checked by parsing it afterwards)."""
    return dumps(apply_parameters(tomllib.loads(source), params, values, bearing_index))


def bearing_index(data: dict, name: str | None = None, kind: str | None = None, table: str = "bearing") -> int:
    """Index of the bearing named ``name`` (or the first one of ``kind``) in a model document's ``[[table]]``."""
    bearings = data.get(table, [])
    for i, b in enumerate(bearings):
        if (name is not None and b.get("name") == name) or (name is None and b.get("kind") == kind):
            return i
    what = f"named {name!r}" if name is not None else f"of kind {kind!r}"
    raise ParameterError(f"the model has no bearing {what} (bearings: {', '.join(b.get('name', '?') for b in bearings) or 'none'})")
