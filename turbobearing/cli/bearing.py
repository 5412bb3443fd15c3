"""``turbobearing bearing``: steady operating point of each floating-ring or ball bearing of a model."""

from __future__ import annotations

import json

from turbobearing.cli.common import add_model_argument
from turbobearing.errors import ParameterError
from turbobearing.units import RPM, kelvin_to_celsius

FIELDS = (  # (key in the JSON, bearing output, factor, unit)
    ("ring_speed_ratio", "ring.speed_ratio", 1.0, "-"),
    ("ring_speed_rpm", "ring.speed", 1.0 / RPM, "rpm"),
    ("eps_inner", "inner.eps", 1.0, "-"),
    ("eps_outer", "outer.eps", 1.0, "-"),
    ("h_min_inner_um", "inner.h_min", 1e6, "µm"),
    ("h_min_outer_um", "outer.h_min", 1e6, "µm"),
    ("h_min_sigma_inner", "inner.h_min_sigma", 1.0, "-"),
    ("h_min_sigma_outer", "outer.h_min_sigma", 1.0, "-"),
    ("p_max_inner_MPa", "inner.p_max", 1e-6, "MPa"),
    ("p_max_outer_MPa", "outer.p_max", 1e-6, "MPa"),
    ("temperature_inner_C", "inner.temperature", None, "°C"),
    ("temperature_outer_C", "outer.temperature", None, "°C"),
    ("temperature_ring_C", "ring.temperature", None, "°C"),
    ("temperature_shaft_C", "shaft.temperature", None, "°C"),
    ("temperature_journal_C", "shaft.journal_temperature", None, "°C"),
    ("temperature_housing_C", "housing.temperature", None, "°C"),
    ("inlet_temperature_inner_C", "inner.inlet_temperature", None, "°C"),
    ("outlet_temperature_inner_C", "inner.outlet_temperature", None, "°C"),
    ("inlet_temperature_outer_C", "outer.inlet_temperature", None, "°C"),
    ("outlet_temperature_outer_C", "outer.outlet_temperature", None, "°C"),
    ("heat_to_oil_inner_W", "inner.heat_to_oil", 1.0, "W"),
    ("heat_to_oil_outer_W", "outer.heat_to_oil", 1.0, "W"),
    ("heat_to_shaft_W", "inner.heat_to_shaft", 1.0, "W"),
    ("heat_to_housing_W", "outer.heat_to_housing", 1.0, "W"),
    ("heat_through_ring_W", "ring.heat_conducted", 1.0, "W"),
    ("oil_temperature_out_of_range", "oil_temperature_out_of_range", 1.0, "-"),
    ("clearance_inner_um", "inner.clearance", 1e6, "µm"),
    ("clearance_outer_um", "outer.clearance", 1e6, "µm"),
    ("power_loss_W", "power_loss", 1.0, "W"),
    ("oil_flow_l_per_min", "oil_flow", 6e4, "l/min"),
    ("friction_torque_Nm", "friction_torque", 1.0, "N m"),
)
# the ball bearing: per race (inner, outer) the worst ball, then the bearing
BALL_RACE_FIELDS = (
    ("p_max_GPa", "p_max", 1e-9, "GPa"),
    ("h_min_um", "h_min", 1e6, "µm"),
    ("h_central_um", "h_central", 1e6, "µm"),
    ("lambda", "lambda", 1.0, "-"),
    ("srr", "srr", 1.0, "-"),
    ("contact_angle_deg", "contact_angle", 180.0 / 3.141592653589793, "°"),
    ("ball_load_N", "load", 1.0, "N"),
    ("flash_temperature_C", "flash_temperature", None, "°C"),
    ("loaded_balls", "loaded_balls", 1.0, "-"),
)
BALL_FIELDS = tuple((f"{key}_{race}", f"{race}.{name}", f, u) for race in ("inner", "outer")
                    for key, name, f, u in BALL_RACE_FIELDS) + (
    ("axial_force_N", "axial.force", 1.0, "N"),
    ("cartridge_axial_contact_force_N", "cartridge.axial_contact_force", 1.0, "N"),
    ("cage_speed_ratio", "cage.speed_ratio", 1.0, "-"),
    ("ball_centrifugal_force_N", "ball.centrifugal_force", 1.0, "N"),
    ("cartridge_eccentricity", "damper.eps", 1.0, "-"),
    ("damper_contact", "damper.contact", 1.0, "-"),
    ("cartridge_axial_contact_pressure_GPa", "cartridge.axial_contact_pressure", 1e-9, "GPa"),
    ("power_loss_W", "power_loss", 1.0, "W"),
    ("friction_torque_Nm", "friction_torque", 1.0, "N m"),
)
PER_BALL = (("load_N", "load", 1.0), ("p_max_GPa", "p_max", 1e-9), ("h_min_um", "h_min", 1e6), ("srr", "srr", 1.0),
            ("contact_angle_deg", "contact_angle", 180.0 / 3.141592653589793))


def register(sub):
    p = sub.add_parser("bearing", help="steady operating point of each floating-ring or ball bearing under the rotor's weight")
    add_model_argument(p)
    p.add_argument("--speed", type=float, required=True, help="shaft speed (rpm)")
    p.add_argument("--film", choices=("short", "database", "reynolds"), default=None, help="override the film model of every film")
    p.add_argument("--coefficients", action="store_true", help="also the linearised stiffness and damping of each film "
                   "(ball bearings: of the ball set)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)


def operating_points(model, speed_rpm, film=None, coefficients=False):
    """{bearing name: {field: value}} with the static load and the steady state of each floating ring
    and ball bearing (``kind`` says which fields a row has)."""
    import dataclasses

    from turbobearing.bearings.ball_axial import axial_position
    from turbobearing.bearings.factory import axial_elements, build_bearings
    from turbobearing.bearings.specs import BallSFDSpec
    from turbobearing.rotor import build_rotor
    from turbobearing.rotor.statics import bearing_reactions

    if not speed_rpm > 0:
        raise ParameterError(f"--speed {speed_rpm} must be > 0 rpm")
    rotor = build_rotor(model.rotor)
    loads = bearing_reactions(rotor, [b.node for b in model.bearings], model.gravity)
    # every ball with its own outputs (the time simulation keeps them only on request)
    specs = tuple(dataclasses.replace(s, per_ball_outputs=True) if isinstance(s, BallSFDSpec) else s for s in model.bearings)
    bearings = build_bearings(dataclasses.replace(model, bearings=specs), film)
    z = axial_position(bearings + axial_elements(model, rotor.total_mass), speed_rpm * RPM)  # ball bearings' share
    result = {}
    for spec, b, load in zip(specs, bearings, loads):
        point = _POINTS.get(getattr(spec, "kind", None))
        if point is not None:
            result[spec.name] = {"kind": spec.kind, "load_N": [load[0], load[1]],
                                 **point(b, load, speed_rpm * RPM, coefficients, z)}
    if not result:
        raise ParameterError(f"model {model.name!r} has no floating-ring or ball bearings")
    return result


def _floating_ring_point(b, load, speed, coefficients, z):
    from turbobearing.bearings.floating_ring import steady_state

    ss = steady_state(b, load, speed)
    out = ss.outputs()
    row = {key: kelvin_to_celsius(out[name]) if factor is None else out[name] * factor for key, name, factor, _ in FIELDS}
    if coefficients:
        for fname, (K, C) in b.film_coefficients(ss.state, ss.kinematics).items():
            row[f"{fname}_stiffness_N_per_m"] = K.tolist()
            row[f"{fname}_damping_Ns_per_m"] = C.tolist()
    return row


def _ball_point(b, load, speed, coefficients, z):
    from turbobearing.bearings.ball_sfd import steady_state

    ss = steady_state(b, load, speed, z=z)
    out = ss.outputs()
    row = {key: kelvin_to_celsius(out[name]) if factor is None else out[name] * factor for key, name, factor, _ in BALL_FIELDS}
    row["balls"] = {race: {key: [out[f"ball{j}.{race}.{name}"] * f for j in range(b.spec.ball_count)]
                           for key, name, f in PER_BALL} for race in ("inner", "outer")}
    if coefficients:
        K, C = b.journal_coefficients(ss.state, ss.kinematics)
        row["balls_stiffness_N_per_m"] = K.tolist()
        row["balls_damping_Ns_per_m"] = C.tolist()
    return row


_POINTS = {"floating_ring": _floating_ring_point, "ball_sfd": _ball_point}
# --- thrust bearings: their own block (key "axial_bearings" in the JSON) -----------------------------
AXIAL_FIELDS = (  # (key in the JSON, thrust bearing output, factor, unit)
    ("displacement_um", "displacement", 1e6, "µm"),
    ("h_min_plus_z_um", "plus_z.h_min", 1e6, "µm"),
    ("h_min_minus_z_um", "minus_z.h_min", 1e6, "µm"),
    ("force_plus_z_N", "plus_z.force", 1.0, "N"),
    ("force_minus_z_N", "minus_z.force", 1.0, "N"),
    ("p_max_plus_z_MPa", "plus_z.p_max", 1e-6, "MPa"),
    ("p_max_minus_z_MPa", "minus_z.p_max", 1e-6, "MPa"),
    ("temperature_plus_z_C", "plus_z.temperature", None, "°C"),
    ("temperature_minus_z_C", "minus_z.temperature", None, "°C"),
    ("power_loss_W", "power_loss", 1.0, "W"),
    ("oil_flow_l_per_min", "oil_flow", 6e4, "l/min"),
    ("friction_torque_Nm", "friction_torque", 1.0, "N m"),
    ("contact", "contact", 1.0, "-"),
)


def axial_operating_points(model, speed_rpm):
    """{thrust bearing name: {field: value}}: the collar position that carries the model's axial load at
    the speed, with both faces' films (empty without thrust bearings)."""
    from turbobearing.bearings.axial_load import AxialLoad
    from turbobearing.bearings.factory import build_bearing
    from turbobearing.bearings.thrust import ThrustBearing
    from turbobearing.rotor import build_rotor

    speed = speed_rpm * RPM
    load = 0.0
    if model.axial_load is not None:
        load = AxialLoad(model.axial_load, build_rotor(model.rotor).total_mass).force(speed)
    thrust = [b for b in (build_bearing(s) for s in model.axial_bearings) if isinstance(b, ThrustBearing)]
    result = {}
    for b in thrust:  # the whole axial load on each (one thrust bearing per rotor is the rule)
        out = b.operating_point(load, speed)
        row = {"load_N": load}
        for key, name, factor, _ in AXIAL_FIELDS:
            row[key] = kelvin_to_celsius(out[name]) if factor is None else out[name] * factor
        result[b.name] = row
    return result


def run(args):
    from turbobearing.model.loader import load_model

    model = load_model(args.model)
    points = operating_points(model, args.speed, args.film, args.coefficients)
    axial = axial_operating_points(model, args.speed)
    if args.json:
        print(json.dumps({"speed_rpm": args.speed, "bearings": points, "axial_bearings": axial}))
        return 0
    for kind, fields, what in (("floating_ring", FIELDS, "floating-ring"), ("ball_sfd", BALL_FIELDS, "ball-bearing")):
        names = [n for n, row in points.items() if row["kind"] == kind]
        if names:
            _print_table(model, args.speed, points, names, fields, what, args.coefficients)
    for n, row in axial.items():
        print(f"{n}: thrust bearing under {row['load_N']:.4g} N axial load")
        for key, _, _, unit in AXIAL_FIELDS:
            print(f"  {key + ' (' + unit + ')':36s}{row[key]:14.4g}")
    return 0


def _print_table(model, speed, points, names, fields, what, coefficients):
    print(f"{model.name}: steady {what} operating points at {speed:.0f} rpm")
    print(f"  {'':36s}" + "".join(f"{n:>14s}" for n in names))
    print(f"  {'load (N)':36s}" + "".join(f"{points[n]['load_N'][1]:14.3f}" for n in names))
    for key, _, _, unit in fields:
        label = f"{key} ({unit})"
        print(f"  {label:36s}" + "".join(f"{points[n][key]:14.4g}" for n in names))
    if coefficients:
        for n in names:
            films = ("balls",) if points[n]["kind"] == "ball_sfd" else ("inner", "outer")
            for film in films:
                K = points[n][f"{film}_stiffness_N_per_m"]
                C = points[n][f"{film}_damping_Ns_per_m"]
                print(f"  {n} {film}: K = [[{K[0][0]:.4g}, {K[0][1]:.4g}], [{K[1][0]:.4g}, {K[1][1]:.4g}]] N/m, "
                      f"C = [[{C[0][0]:.4g}, {C[0][1]:.4g}], [{C[1][0]:.4g}, {C[1][1]:.4g}]] N s/m")
