"""Model files (TOML) → SystemModel. Units at the edge (mm, µm, g·mm, rpm, °C), SI after this module.

The format is documented in docs/model-files.md; every key is read here and nowhere else.
"""

from __future__ import annotations

import tomllib
from dataclasses import replace
from importlib import resources
from pathlib import Path

import numpy as np

from turbobearing.bearings.ffrb_thermal import shaft_path_conductance
from turbobearing.bearings.specs import (
    BallSFDSpec,
    CAVITATION_MODELS,
    FILM_MODELS,
    AxialGroove,
    CageSpec,
    EHLSpec,
    FeedHoles,
    FilmSpec,
    FloatingRingSpec,
    OIL_RANGE_C,
    PART_RANGE_C,
    LinearCoefficients,
    TemperatureTable,
    ThermalSpec,
    VISCOSITY_MAX,
)
from turbobearing.errors import ModelFileError, ParameterError
from turbobearing.lubricant import SAE_GRADES, Oil
from turbobearing.model import axial
from turbobearing.model.schema import Table
from turbobearing.model.system_model import OutputPoint, SystemModel
from turbobearing.rotor.components import (
    BeamRotorSpec,
    JeffcottRotorSpec,
    LinearSupport,
    Material,
    RigidBody,
    ShaftElement,
    Spring,
)
from turbobearing.speed_profile import SpeedProfile
from turbobearing.units import DEG, G_MM, G_MM2, GPA, MM, MPA, MPAS, RPM, UM, celsius_to_kelvin

BUILTIN_PACKAGE = "turbobearing.model.builtin"


def builtin_models() -> list[str]:
    return sorted(p.name[:-5] for p in resources.files(BUILTIN_PACKAGE).iterdir() if p.name.endswith(".toml"))


def load_model(name_or_path: str | Path) -> SystemModel:
    """Load a built-in model by name (e.g. ``"tc-ffrb"``) or a TOML file by path."""
    text, origin = read_model_text(name_or_path)
    return parse_model(text, origin)


def read_model_text(name_or_path: str | Path) -> tuple[str, str]:
    name = str(name_or_path)
    if name in builtin_models():
        return resources.files(BUILTIN_PACKAGE).joinpath(f"{name}.toml").read_text(encoding="utf-8"), name
    path = Path(name)
    if not path.is_file():
        raise ModelFileError(
            f"model {name!r} is neither a built-in model ({', '.join(builtin_models())}) nor an existing file"
        )
    return path.read_text(encoding="utf-8"), str(path)


def parse_model(text: str, origin: str = "<string>") -> SystemModel:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ModelFileError(f"{origin}: not valid TOML: {exc}") from None
    try:
        return _parse(Table(data, "", origin), text, origin)
    except ParameterError as exc:  # a physics-level check on values the file gave
        raise ModelFileError(f"{origin}: {exc}") from None


def _parse(top: Table, text: str, origin: str) -> SystemModel:
    meta = top.table("model")
    name = meta.string("name")
    description = meta.string("description", "")
    gravity = meta.nonnegative("gravity_m_per_s2", 9.81)
    meta.finish()

    materials = _materials(top)
    rotor_t = top.table("rotor")
    kind = rotor_t.string("kind", choices=("beam", "jeffcott"))
    bodies_t = top.tables("body")
    if kind == "beam":
        rotor = _beam_rotor(rotor_t, materials, bodies_t)
    else:
        rotor = _jeffcott_rotor(rotor_t, bodies_t)
    rotor_t.finish()
    n_nodes = rotor.n_nodes

    bearings = tuple(_with_shaft_path(_bearing(t, n_nodes), rotor) for t in top.tables("bearing"))
    names = [b.name for b in bearings]
    for b in bearings:
        if names.count(b.name) > 1:
            raise ModelFileError(f"{origin}: two bearings are named {b.name!r}")
    nodes = [b.node for b in bearings]
    for b in bearings:
        if nodes.count(b.node) > 1:
            raise ModelFileError(f"{origin}: bearings {[x.name for x in bearings if x.node == b.node]} share node {b.node}")

    axial_bearings = axial.axial_bearings(top, n_nodes, _oil)
    load, gravity = axial.axial_load(top, n_nodes, gravity)
    operation, campbell = _operation(top.table("operation"))
    outputs = tuple(_output(t, n_nodes) for t in top.tables("output"))
    if top.table("thrust", required=False) is not None:
        raise ModelFileError(f"{origin}: [thrust] is now [axial_load] (node, speed_rpm, thrust_N: the same cubic spline "
                             "over speed); the cartridge's axial contact keys moved to [bearing.cartridge] "
                             "(axial_contact_radius_mm, axial_contact_E_GPa, axial_contact_nu)")
    top.finish()
    return SystemModel(
        name=name,
        description=description,
        rotor=rotor,
        bearings=bearings,
        operation=operation,
        outputs=outputs,
        gravity=gravity,
        campbell_speeds=campbell,
        source=text,
        origin=origin,
        axial_bearings=axial_bearings,
        axial_load=load,
    )


def _materials(top: Table) -> dict[str, Material]:
    out = {}
    mats = top.table("materials", required=False)
    if mats is None:
        return out
    for key in list(mats.data):
        t = mats.table(key)
        out[key] = Material(
            name=key,
            youngs_modulus=t.positive("E_GPa") * GPA,
            poisson_ratio=t.number("nu", lo=-1.0, hi=0.5, lo_inclusive=False, hi_inclusive=False),
            density=t.positive("rho_kg_per_m3"),
        )
        t.finish()
    mats.finish()
    return out


def _material(t: Table, key: str, materials: dict[str, Material], default: str | None) -> Material:
    name = t.string(key, default) if default is not None else t.string(key)  # required without a default
    if name not in materials:
        raise t.error(key, f"= {name!r} names no material in [materials] (defined: {', '.join(materials) or 'none'})")
    return materials[name]


def _beam_rotor(t: Table, materials, bodies_t) -> BeamRotorSpec:
    default_material = t.string("material", None)
    if default_material is not None and default_material not in materials:
        raise t.error("material", f"= {default_material!r} names no material in [materials] (defined: {', '.join(materials) or 'none'})")
    elements = []
    for et in t.tables("element"):
        repeat = et.integer("repeat", 1, lo=1)
        od = et.positive("outer_diameter_mm") * MM
        inner = et.nonnegative("inner_diameter_mm", 0.0) * MM
        if inner >= od:
            raise et.error("inner_diameter_mm", f"= {inner / MM:g} must be smaller than outer_diameter_mm = {od / MM:g}")
        length = et.positive("length_mm") * MM
        mat = _material(et, "material", materials, default_material)
        et.finish()
        elements += [ShaftElement(length, od, inner, mat)] * repeat
    if not elements:
        raise t.error("element", "is missing: a beam rotor needs at least one [[rotor.element]]")
    n_nodes = len(elements) + 1
    spec = BeamRotorSpec(
        elements=tuple(elements),
        bodies=tuple(_body(b, n_nodes) for b in bodies_t),
        rayleigh_alpha=t.nonnegative("rayleigh_alpha_per_s", 0.0),
        rayleigh_beta=t.nonnegative("rayleigh_beta_s", 0.0),
        axial=t.boolean("axial", False),
        torsional=t.boolean("torsional", False),
        axial_force=t.number("axial_force_N", 0.0),
        spin_softening=t.boolean("spin_softening", False),
    )
    return spec


def _jeffcott_rotor(t: Table, bodies_t) -> JeffcottRotorSpec:
    springs = []
    for st in t.tables("spring"):
        springs.append(Spring(st.positive("stiffness_N_per_m"), st.nonnegative("damping_Ns_per_m", 0.0)))
        st.finish()
    if not springs:
        raise t.error("spring", "is missing: a Jeffcott rotor needs at least one [[rotor.spring]]")
    n_nodes = len(springs) + 1
    z = t.numbers("node_z_mm", None, length=n_nodes)
    bodies = tuple(_body(b, n_nodes) for b in bodies_t)
    massless = sorted(set(range(n_nodes)) - {b.node for b in bodies if b.mass > 0})
    if massless:
        raise ModelFileError(f"{t.source}: Jeffcott rotor nodes {massless} carry no [[body]] with mass; every lumped node needs one")
    return JeffcottRotorSpec(
        springs=tuple(springs),
        bodies=bodies,
        node_z=tuple(np.asarray(z) * MM) if z is not None else tuple(float(i) * 0.01 for i in range(n_nodes)),
        rayleigh_alpha=t.nonnegative("rayleigh_alpha_per_s", 0.0),
        rayleigh_beta=t.nonnegative("rayleigh_beta_s", 0.0),
    )


def _node(t: Table, key: str, n_nodes: int) -> int:
    return t.integer(key, lo=0, hi=n_nodes - 1)


def _body(t: Table, n_nodes: int) -> RigidBody:
    b = RigidBody(
        name=t.string("name"),
        node=_node(t, "node", n_nodes),
        mass=t.nonnegative("mass_kg"),
        polar_inertia=t.nonnegative("polar_inertia_kgm2", 0.0),
        transverse_inertia=t.nonnegative("transverse_inertia_kgm2", 0.0),
        unbalance=t.nonnegative("unbalance_gmm", 0.0) * G_MM,
        unbalance_angle=t.number("unbalance_angle_deg", 0.0) * DEG,
        couple_unbalance=t.nonnegative("couple_unbalance_gmm2", 0.0) * G_MM2,
        couple_angle=t.number("couple_angle_deg", 0.0) * DEG,
    )
    t.finish()
    return b


def _matrix(t: Table, prefix: str, unit_suffix: str) -> np.ndarray:
    return np.array(
        [[t.number(f"{prefix}xx_{unit_suffix}", 0.0), t.number(f"{prefix}xy_{unit_suffix}", 0.0)],
         [t.number(f"{prefix}yx_{unit_suffix}", 0.0), t.number(f"{prefix}yy_{unit_suffix}", 0.0)]]
    )


def _bearing(t: Table, n_nodes: int):
    kind = t.string("kind", choices=("linear", "floating_ring", "ball_sfd"))
    name = t.string("name")
    node = _node(t, "node", n_nodes)
    if kind == "linear":
        b = LinearSupport(name, node, _matrix(t, "k", "N_per_m"), _matrix(t, "c", "Ns_per_m"))
    elif kind == "floating_ring":
        b = _floating_ring(t, name, node)
    else:
        b = _ball_sfd(t, name, node)
    t.finish()
    return b


def _with_shaft_path(b, rotor):
    """A floating-ring bearing with ``shaft_conductivity_W_per_mK`` on a beam rotor gets the shaft's axial
    conduction from its journal to the nearer rotor end (ffrb_thermal: the journal surface floats between
    film and shaft temperature)."""
    if not isinstance(b, FloatingRingSpec) or b.thermal.shaft_conductivity is None:
        return b
    if not isinstance(rotor, BeamRotorSpec):
        raise ParameterError(f"bearing {b.name!r} thermal.shaft_conductivity_W_per_mK needs a beam rotor "
                             "([rotor] kind = \"beam\"): the shaft's conduction comes from its elements")
    g = shaft_path_conductance(rotor.elements, b.node, b.thermal.shaft_conductivity)
    return replace(b, thermal=replace(b.thermal, shaft_path_conductance=g))


def _oil(t: Table) -> Oil:
    if t.has("oil") and isinstance(t.data["oil"], dict):
        o = t.table("oil")
        oil = Oil(o.string("name", "custom"), o.positive("nu40_cSt"), o.positive("nu100_cSt"), o.positive("density_kg_per_m3"))
        o.finish()
        return oil
    grade = t.string("oil")
    if grade not in SAE_GRADES:
        raise t.error("oil", f"= {grade!r} is not a known grade ({', '.join(SAE_GRADES)}) nor a table {{nu40_cSt, nu100_cSt, density_kg_per_m3}}")
    return SAE_GRADES[grade]


def _film(t: Table) -> FilmSpec:
    grid = t.numbers("grid", [121, 21], length=2)
    grooves = []
    for g in t.tables("axial_groove"):
        count = g.integer("count", 1, lo=1)
        first = g.number("position_deg", 0.0) * DEG
        arc = g.positive("arc_deg") * DEG
        depth = g.positive("depth_um") * UM
        g.finish()
        grooves += [AxialGroove(first + k * 2 * np.pi / count, arc, depth) for k in range(count)]
    f = FilmSpec(
        diameter=t.positive("diameter_mm") * MM,
        length=t.positive("length_mm") * MM,
        clearance=t.positive("clearance_um") * UM,
        model=t.string("film", "short", choices=FILM_MODELS),
        grid=(int(grid[0]), int(grid[1])),
        cavitation=t.string("cavitation", "reynolds", choices=CAVITATION_MODELS),
        roughness_inner=t.nonnegative("roughness_inner_um", 0.2) * UM,
        roughness_outer=t.nonnegative("roughness_outer_um", 0.2) * UM,
        circumferential_groove_width=t.nonnegative("circumferential_groove_mm", 0.0) * MM,
        axial_grooves=tuple(grooves),
        viscosity=_scaled(t.number("viscosity_mPas", None, lo=0.0, hi=VISCOSITY_MAX / MPAS, lo_inclusive=False), MPAS),
    )
    t.finish()
    return f


def _temperature(t: Table, key: str, lo: float, hi: float):
    """A temperature key: a number (°C), a table over speed ``{ speed_rpm = [...], C = [...] }`` or absent."""
    if isinstance(t.data.get(key), dict):
        tab = t.table(key)
        speeds = tab.numbers("speed_rpm", lo=0.0)
        values = tab.numbers("C", lo=lo, hi=hi)
        tab.finish()
        if len(speeds) != len(values) or not speeds:
            raise t.error(key, f"needs speed_rpm and C of the same length >= 1 (got {len(speeds)} and {len(values)})")
        if any(b <= a for a, b in zip(speeds, speeds[1:])):
            raise t.error(f"{key}.speed_rpm", f"= {speeds} must be strictly increasing")
        return TemperatureTable(tuple(v * RPM for v in speeds), tuple(celsius_to_kelvin(v) for v in values))
    v = t.number(key, None, lo=lo, hi=hi)
    return None if v is None else celsius_to_kelvin(v)


def _floating_ring(t: Table, name: str, node: int) -> FloatingRingSpec:
    oil = _oil(t)
    supply_pressure = t.nonnegative("supply_pressure_MPa") * MPA
    supply_temperature = celsius_to_kelvin(t.number("supply_temperature_C", lo=0.0, hi=200.0))
    inner = _film(t.table("inner"))
    outer = _film(t.table("outer"))
    ring = t.table("ring")
    ring_mass = ring.positive("mass_kg")
    ring_ip = ring.positive("polar_inertia_kgm2")
    ring_it = ring.positive("transverse_inertia_kgm2", None)  # the ring does not tilt in the model: optional
    ring.finish()
    holes_t = t.table("feed_holes", required=False)
    holes = None
    if holes_t is not None:
        holes = FeedHoles(
            count=holes_t.integer("count", lo=1, hi=64),
            diameter=holes_t.positive("diameter_mm") * MM,
            axial_position=holes_t.number("axial_position_mm", 0.0) * MM,
            angle=holes_t.number("angle_deg", 0.0) * DEG,
        )
        holes_t.finish()
    th = t.table("thermal", required=False)
    thermal = ThermalSpec()
    if th is not None:
        if th.has("conductance_W_per_K"):
            raise th.error("conductance_W_per_K", "was replaced by the heat-path model: film_nusselt, "
                           "ring_conductivity_W_per_mK, shaft_conductance_W_per_K, housing_conductance_W_per_K "
                           "(docs/floating-ring.md)")
        d = ThermalSpec()
        thermal = ThermalSpec(
            shaft=_temperature(th, "shaft_C", *PART_RANGE_C),
            housing=_temperature(th, "housing_C", *PART_RANGE_C),
            inner_film=_temperature(th, "inner_film_C", *OIL_RANGE_C),
            outer_film=_temperature(th, "outer_film_C", *OIL_RANGE_C),
            reference=celsius_to_kelvin(th.number("reference_C", 20.0, lo=-50.0, hi=100.0)),
            expansion_shaft=th.number("expansion_shaft_per_K", d.expansion_shaft, lo=0.0, hi=1e-4),
            expansion_ring=th.number("expansion_ring_per_K", d.expansion_ring, lo=0.0, hi=1e-4),
            expansion_housing=th.number("expansion_housing_per_K", d.expansion_housing, lo=0.0, hi=1e-4),
            film_nusselt=th.nonnegative("film_nusselt", d.film_nusselt),
            ring_conductivity=th.nonnegative("ring_conductivity_W_per_mK", d.ring_conductivity),
            shaft_conductance=th.nonnegative("shaft_conductance_W_per_K", None),
            housing_conductance=th.nonnegative("housing_conductance_W_per_K", None),
            shaft_conductivity=th.nonnegative("shaft_conductivity_W_per_mK", None),
            time_constant=th.positive("time_constant_s", d.time_constant),
        )
        th.finish()
    return FloatingRingSpec(
        name=name,
        node=node,
        oil=oil,
        supply_pressure=supply_pressure,
        supply_temperature=supply_temperature,
        inner=inner,
        outer=outer,
        ring_mass=ring_mass,
        ring_polar_inertia=ring_ip,
        ring_transverse_inertia=ring_it,
        feed_holes=holes,
        thermal=thermal,
        linearized=_linearized(t),
    )


def _linearized(t: Table) -> LinearCoefficients | None:
    lin_t = t.table("linearized", required=False)
    if lin_t is None:
        return None
    k = _matrix(lin_t, "k", "N_per_m")
    c = _matrix(lin_t, "c", "Ns_per_m")
    lin_t.finish()
    return LinearCoefficients(tuple(map(tuple, k)), tuple(map(tuple, c)))


def _ball_sfd(t: Table, name: str, node: int) -> BallSFDSpec:
    oil = _oil(t)
    supply_pressure = t.nonnegative("supply_pressure_MPa") * MPA
    supply_temperature = celsius_to_kelvin(t.number("supply_temperature_C", lo=0.0, hi=200.0))
    b = t.table("balls")
    diameter = b.positive("diameter_mm") * MM
    pitch, clearance = _ball_races(b, diameter)
    direction = b.string("thrust_direction", "+z", choices=("+z", "-z"))
    spec = dict(
        ball_count=b.integer("count", lo=3, hi=100),
        ball_diameter=diameter,
        pitch_diameter=pitch,
        contact_angle=b.number("contact_angle_deg", lo=0.0, hi=90.0, lo_inclusive=False, hi_inclusive=False) * DEG,
        inner_curvature=b.number("inner_groove_curvature", lo=0.5, hi=0.6, lo_inclusive=False),
        outer_curvature=b.number("outer_groove_curvature", lo=0.5, hi=0.6, lo_inclusive=False),
        radial_clearance=clearance,
        preload=b.nonnegative("axial_preload_N", 0.0),
        elastic_modulus=b.positive("E_GPa", 208.0) * GPA,
        poisson_ratio=b.number("nu", 0.3, lo=0.0, hi=0.5, hi_inclusive=False),
        ball_modulus=_scaled(b.number("ball_E_GPa", None, lo=0.0, lo_inclusive=False), GPA),
        ball_poisson=b.number("ball_nu", None, lo=0.0, hi=0.5, hi_inclusive=False),
        ball_density=b.positive("ball_density_kg_per_m3", 7800.0),
        thrust_direction=1 if direction == "+z" else -1,
        per_ball_outputs=b.boolean("per_ball_outputs", False),
    )
    b.finish()
    damper = _film(t.table("damper"))
    cartridge = t.table("cartridge")
    cartridge_mass = cartridge.positive("mass_kg")
    spec.update(stop_radius=cartridge.positive("axial_contact_radius_mm", 20.0) * MM,
                stop_modulus=cartridge.positive("axial_contact_E_GPa", 208.0) * GPA,
                stop_poisson=cartridge.number("axial_contact_nu", 0.3, lo=0.0, hi=0.5, hi_inclusive=False))
    cartridge.finish()
    c = t.table("cage", required=False)
    if c is not None:
        spec.update(cage=CageSpec(pocket_clearance=c.positive("pocket_clearance_um") * UM, mass=c.positive("mass_g") * 1e-3,
                                  modulus=c.positive("E_GPa", 208.0) * GPA,
                                  poisson=c.number("nu", 0.3, lo=0.0, hi=0.5, hi_inclusive=False)))
        c.finish()
    e = t.table("ehl", required=False)
    ehl = EHLSpec()
    if e is not None:
        ehl = EHLSpec(
            pressure_viscosity=e.number("pressure_viscosity_per_GPa", 20.0, lo=0.0, hi=100.0, lo_inclusive=False) * 1e-9,
            temperature=_celsius(e, "temperature_C"),
            traction_coefficient=e.number("traction_coefficient", 0.05, lo=0.0, hi=0.2),
            roughness_ball=e.nonnegative("roughness_ball_um", 0.02) * UM,
            roughness_race=e.nonnegative("roughness_race_um", 0.05) * UM,
            solid_conductivity=e.positive("solid_conductivity_W_per_mK", 46.0),
            solid_density=e.positive("solid_density_kg_per_m3", 7800.0),
            solid_heat_capacity=e.positive("solid_heat_capacity_J_per_kgK", 475.0),
        )
        e.finish()
    return BallSFDSpec(name=name, node=node, oil=oil, supply_pressure=supply_pressure,
                       supply_temperature=supply_temperature, damper=damper, cartridge_mass=cartridge_mass,
                       linearized=_linearized(t), ehl=ehl, **spec)


def _scaled(v, factor):
    return None if v is None else v * factor


def _ball_races(b: Table, diameter: float) -> tuple[float, float]:
    """(pitch diameter, radial clearance) in m: given directly, or from the raceway (groove bottom)
    diameters, Pd = d_o − d_i − 2D; both ways at once must agree."""
    pitch = b.number("pitch_diameter_mm", None, lo=0.0, lo_inclusive=False)
    clearance = b.number("radial_clearance_um", None, lo=0.0)
    d_i = b.number("inner_raceway_diameter_mm", None, lo=0.0, lo_inclusive=False)
    d_o = b.number("outer_raceway_diameter_mm", None, lo=0.0, lo_inclusive=False)
    if (d_i is None) != (d_o is None):
        raise b.error("inner_raceway_diameter_mm" if d_i is None else "outer_raceway_diameter_mm",
                      "is missing: give both raceway diameters or neither")
    if d_i is None:
        if pitch is None:
            raise b.error("pitch_diameter_mm", "is missing (or give inner_ and outer_raceway_diameter_mm)")
        return pitch * MM, (clearance or 0.0) * UM
    gap = (d_o - d_i) * MM - 2.0 * diameter
    if gap < 0.0:
        raise b.error("diameter_mm", f"= {diameter / MM:g}: the ball does not fit between the raceways "
                                     f"(outer_raceway_diameter_mm − inner_raceway_diameter_mm − 2 × diameter_mm = "
                                     f"{gap / UM:.4g} µm < 0)")
    r_pitch = 0.5 * (d_i + d_o) * MM
    r_clear = 0.5 * gap
    if pitch is not None and abs(pitch * MM - r_pitch) > 1e-7:
        raise b.error("pitch_diameter_mm", f"= {pitch:g} is inconsistent with the raceways (their mean is {r_pitch / MM:g} mm)")
    if clearance is not None and abs(clearance * UM - r_clear) > 1e-7:
        raise b.error("radial_clearance_um", f"= {clearance:g} is inconsistent with the raceways and the ball "
                                             f"((d_o − d_i − 2D)/2 = {r_clear / UM:.4g} µm)")
    return r_pitch, r_clear


def _operation(t: Table) -> tuple[SpeedProfile, tuple[float, ...]]:
    kind = t.string("kind", choices=("constant", "runup"))
    drive = t.string("drive", "prescribed", choices=("prescribed", "controller"))
    kw = dict(
        drive=drive,
        drive_stiffness=t.positive("drive_stiffness_Nm_per_rad", 100.0),
        drive_damping=t.nonnegative("drive_damping_Nms_per_rad", 1.0),
    )
    if kind == "constant":
        speed = t.nonnegative("speed_rpm") * RPM
        profile = SpeedProfile.constant(speed, t.positive("duration_s"), **kw)
    else:
        profile = SpeedProfile.runup(t.nonnegative("from_rpm") * RPM, t.nonnegative("to_rpm") * RPM, t.positive("duration_s"), **kw)
    default = [0.0, max(profile.speed_start, profile.speed_end) / RPM]
    speeds = t.numbers("campbell_speeds_rpm", default, lo=0.0)
    t.finish()
    return profile, tuple(float(s) * RPM for s in speeds)


def _output(t: Table, n_nodes: int) -> OutputPoint:
    p = OutputPoint(t.string("name"), _node(t, "node", n_nodes), t.number("offset_mm", 0.0) * MM)
    t.finish()
    return p
