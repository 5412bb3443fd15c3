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
    for n, row in axial.items():
        print(f"{n}: thrust bearing under {row['load_N']:.4g} N axial load")
        for key, _, _, unit in AXIAL_FIELDS:
            print(f"  {key + ' (' + unit + ')':26s}{row[key]:14.4g}")
    return 0
