"""``turbobearing runup`` and ``turbobearing simulate``: the monolithic time simulation to a results file."""

from __future__ import annotations

import json

from turbobearing.cli.common import add_model_argument
from turbobearing.errors import ParameterError, check_range
from turbobearing.units import RPM

INTEGRATOR_CHOICES = ("rosw", "dopri5", "rk4", "radau", "bdf", "lsoda")


def _common(p):
    add_model_argument(p, optional=True)
    p.add_argument("--out", required=True, help="directory for results.h5")
    p.add_argument("--film", choices=("short", "database", "reynolds"), default=None, help="film model of every film (default: as in the model file)")
    p.add_argument("--integrator", choices=INTEGRATOR_CHOICES, default="rosw", help="time integrator (default rosw: stiff Rosenbrock-W)")
    p.add_argument("--rtol", type=float, default=1e-4, help="relative tolerance (default 1e-4)")
    p.add_argument("--step", type=float, default=None, help="fixed step (s) for --integrator rk4")
    p.add_argument("--modes", type=int, default=8, help="Craig-Bampton fixed-interface modes kept (default 8)")
    p.add_argument("--sample-rate", type=float, default=None, help="records per second (default 24 per revolution at top speed)")
    p.add_argument("--drive", choices=("prescribed", "controller"), default=None, help="drive (default: as in the model file)")
    p.add_argument("--json", action="store_true", help="print the run statistics as JSON")


def register(sub):
    p = sub.add_parser("runup", help="linear run-up in time; results to DIR/results.h5")
    _common(p)
    p.add_argument("--from", dest="speed_from", type=float, default=None, help="start speed (rpm; default from the model; 0 starts from rest)")
    p.add_argument("--to", dest="speed_to", type=float, default=None, help="end speed (rpm; default from the model)")
    p.add_argument("--duration", type=float, default=None, help="run-up time (s; default from the model)")
    p.set_defaults(func=run_runup)

    p = sub.add_parser("simulate", help="constant speed in time; results to DIR/results.h5")
    _common(p)
    p.add_argument("--speed", type=float, required=True, help="speed (rpm)")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--duration", type=float, help="simulated time (s)")
    g.add_argument("--revolutions", type=float, help="simulated shaft revolutions")
    p.set_defaults(func=run_simulate)


def _run(args, profile):
    from turbobearing.model.loader import load_model
    from turbobearing.system.assembly import AssembledSystem
    from turbobearing.system.run import run_to_file

    model = load_model(args.model)
    check_range("--rtol", args.rtol, 1e-10, 1e-1)
    if args.modes < 2:
        raise ParameterError(f"--modes {args.modes} must be >= 2")
    system = AssembledSystem(model, profile=profile(model), film=args.film, n_modes=args.modes)
    path, stats = run_to_file(system, args.out, integrator=args.integrator, rtol=args.rtol, step=args.step,
                              sample_rate=args.sample_rate)
    if args.json:
        print(json.dumps({"results": str(path), **stats}))
    else:
        print(f"wrote {path}: {stats['simulated_s']:.4g} s simulated in {stats['wall_s']:.1f} s wall, "
              f"{stats['steps']} steps ({stats['rejected']} rejected)" + ("" if stats["complete"] else " - interrupted, partial file"))
    return 0 if stats["complete"] else 130


def _drive(args, model):
    op = model.operation
    return dict(drive=args.drive or op.drive, drive_stiffness=op.drive_stiffness, drive_damping=op.drive_damping)


def run_runup(args):
    from turbobearing.speed_profile import SpeedProfile

    def profile(model):
        op = model.operation
        w0 = op.speed_start if args.speed_from is None else check_range("--from", args.speed_from, 0.0, unit=" rpm") * RPM
        w1 = op.speed_end if args.speed_to is None else check_range("--to", args.speed_to, 0.0, unit=" rpm") * RPM
        dur = op.duration if args.duration is None else check_range("--duration", args.duration, 0.0, lo_inclusive=False, unit=" s")
        return SpeedProfile.runup(w0, w1, dur, **_drive(args, model))

    return _run(args, profile)


def run_simulate(args):
    from turbobearing.speed_profile import SpeedProfile

    def profile(model):
        w = check_range("--speed", args.speed, 0.0, lo_inclusive=False, unit=" rpm") * RPM
        if args.duration is not None:
            dur = check_range("--duration", args.duration, 0.0, lo_inclusive=False, unit=" s")
        else:
            dur = check_range("--revolutions", args.revolutions, 0.0, lo_inclusive=False) * 2 * 3.141592653589793 / w
        return SpeedProfile.constant(w, dur, **_drive(args, model))

    return _run(args, profile)
