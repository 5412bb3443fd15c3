"""``turbobearing bearing``: steady operating point of each floating-ring bearing of a model."""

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


def register(sub):
    p = sub.add_parser("bearing", help="steady operating point of each floating-ring bearing under the rotor's weight")
    add_model_argument(p)
    p.add_argument("--speed", type=float, required=True, help="shaft speed (rpm)")
    p.add_argument("--film", choices=("short", "database", "reynolds"), default=None, help="override the film model of every film")
    p.add_argument("--coefficients", action="store_true", help="also the linearised stiffness and damping of each film")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=run)


def operating_points(model, speed_rpm, film=None, coefficients=False):
    """{bearing name: {field: value}} with the static load and the steady state of each floating ring."""
    from turbobearing.bearings.factory import build_bearing
    from turbobearing.bearings.floating_ring import FloatingRingBearing, steady_state
    from turbobearing.rotor import build_rotor
    from turbobearing.rotor.statics import bearing_reactions

    if not speed_rpm > 0:
        raise ParameterError(f"--speed {speed_rpm} must be > 0 rpm")
    loads = bearing_reactions(build_rotor(model.rotor), [b.node for b in model.bearings], model.gravity)
    result = {}
    for spec, load in zip(model.bearings, loads):
        if getattr(spec, "kind", None) != "floating_ring":
            continue
        b = build_bearing(spec, model.gravity, film)
        assert isinstance(b, FloatingRingBearing)
        ss = steady_state(b, load, speed_rpm * RPM)
        out = ss.outputs()
        row = {"load_N": [load[0], load[1]]}
        for key, name, factor, _ in FIELDS:
            row[key] = kelvin_to_celsius(out[name]) if factor is None else out[name] * factor
        if coefficients:
            for fname, (K, C) in b.film_coefficients(ss.state, ss.kinematics).items():
                row[f"{fname}_stiffness_N_per_m"] = K.tolist()
                row[f"{fname}_damping_Ns_per_m"] = C.tolist()
        result[spec.name] = row
    if not result:
        raise ParameterError(f"model {model.name!r} has no floating-ring bearings")
    return result


def run(args):
    from turbobearing.model.loader import load_model

    model = load_model(args.model)
    points = operating_points(model, args.speed, args.film, args.coefficients)
    if args.json:
        print(json.dumps({"speed_rpm": args.speed, "bearings": points}))
        return 0
    names = list(points)
    print(f"{model.name}: steady floating-ring operating points at {args.speed:.0f} rpm")
    print(f"  {'':26s}" + "".join(f"{n:>14s}" for n in names))
    print(f"  {'load (N)':26s}" + "".join(f"{points[n]['load_N'][1]:14.3f}" for n in names))
    for key, _, _, unit in FIELDS:
        label = f"{key} ({unit})"
        print(f"  {label:26s}" + "".join(f"{points[n][key]:14.4g}" for n in names))
    if args.coefficients:
        for n in names:
            for film in ("inner", "outer"):
                K = points[n][f"{film}_stiffness_N_per_m"]
                C = points[n][f"{film}_damping_Ns_per_m"]
                print(f"  {n} {film} film: K = [[{K[0][0]:.4g}, {K[0][1]:.4g}], [{K[1][0]:.4g}, {K[1][1]:.4g}]] N/m, "
                      f"C = [[{C[0][0]:.4g}, {C[0][1]:.4g}], [{C[1][0]:.4g}, {C[1][1]:.4g}]] N s/m")
    return 0
