"""``turbobearing modes`` and ``turbobearing campbell``: damped modes, Campbell diagram, critical speeds."""

from __future__ import annotations

import csv
import json
from pathlib import Path

from turbobearing.cli.common import add_model_argument, speed_list
from turbobearing.errors import ParameterError
from turbobearing.units import RPM


def register(sub):
    p = sub.add_parser("modes", help="damped natural frequencies, whirl and log decrement at given speeds")
    add_model_argument(p)
    p.add_argument("--speeds", type=str, default=None, help="rpm, comma separated (default: the model's campbell_speeds_rpm)")
    p.add_argument("--free", action="store_true", help="ignore the bearings (free-free rotor)")
    p.add_argument("--count", type=int, default=10, help="modes listed per speed (default 10)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=run_modes)

    p = sub.add_parser("campbell", help="Campbell diagram (PNG + CSV), critical speeds and a mode table")
    add_model_argument(p, optional=True)
    p.add_argument("--out", required=True, help="directory for campbell.png and campbell.csv")
    p.add_argument("--speeds", type=str, default=None, help="rpm, comma separated (default: 21 speeds over the model's campbell range)")
    p.add_argument("--free", action="store_true", help="ignore the bearings")
    p.add_argument("--branches", type=int, default=8, help="mode branches tracked (default 8)")
    p.set_defaults(func=run_campbell)


def _setup(args):
    """(model, rotor, supports): supports a list, or for ball bearings a function of speed (their
    linearisation at each speed's operating point, ``model.supports.speed_supports``)."""
    from turbobearing.model.loader import load_model
    from turbobearing.model.supports import linear_supports, speed_supports
    from turbobearing.rotor import build_rotor

    model = load_model(args.model)
    rotor = build_rotor(model.rotor)
    if args.free:
        return model, rotor, []
    return model, rotor, speed_supports(model) or linear_supports(model)


def modes_table(model, rotor, supports, speeds_rpm, free, count):
    """[(speed_rpm, [Mode, ...]), ...] with rigid-body modes left out, ascending frequency."""
    from turbobearing.rotor import modal_analysis

    if count < 1:
        raise ParameterError(f"--count {count} must be >= 1")
    return [(s, modal_analysis(rotor, s * RPM, supports(s * RPM) if callable(supports) else supports, free=free,
                               n_modes=count).modes) for s in speeds_rpm]


def run_modes(args):
    model, rotor, supports = _setup(args)
    speeds = speed_list(args.speeds) if args.speeds else [s / RPM for s in model.campbell_speeds]
    table = modes_table(model, rotor, supports, speeds, args.free, args.count)
    if args.json:
        print(json.dumps({
            "speeds_rpm": speeds,
            "modes": [[{"frequency_hz": m.frequency_hz, "whirl": m.whirl, "log_dec": m.log_dec, "kind": m.kind}
                       for m in modes] for _, modes in table],
        }))
    else:
        print_modes(model, table, args.free)
    return 0


def print_modes(model, table, free):
    print(f"{model.name}: damped natural frequencies ({'free-free' if free else 'on ' + ', '.join(b.name for b in model.bearings) + ' bearings'})")
    for speed, modes in table:
        print(f"\n  {speed:9.0f} rpm    f (Hz)    whirl      log dec   kind")
        for i, m in enumerate(modes, 1):
            print(f"      {i:2d}        {m.frequency_hz:9.1f}  {m.whirl:9s}  {m.log_dec:8.3f}   {m.kind}")


def run_campbell(args):
    import numpy as np

    from turbobearing.rotor import campbell

    model, rotor, supports = _setup(args)
    if args.speeds:
        speeds = speed_list(args.speeds)
    else:
        lo, hi = min(model.campbell_speeds) / RPM, max(model.campbell_speeds) / RPM
        speeds = list(np.linspace(lo, hi, 21))
    if args.branches < 1:
        raise ParameterError(f"--branches {args.branches} must be >= 1")
    result = campbell(rotor, np.array(speeds) * RPM, supports, free=args.free, n_modes=args.branches)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_campbell_csv(result, out / "campbell.csv")
    plot_campbell(result, model, out / "campbell.png")
    table_speeds = sorted({speeds[0], speeds[len(speeds) // 2], speeds[-1]})
    print_modes(model, modes_table(model, rotor, supports, table_speeds, args.free, 6), args.free)
    print("\n  critical speeds (forward whirl crossing 1x):")
    for c in result.critical_speeds:
        print(f"      {c.speed_rpm:9.0f} rpm   {c.frequency_hz:8.1f} Hz   branch {c.branch}")
    if not result.critical_speeds:
        print("      none in the speed range")
    print(f"\nwrote {out / 'campbell.png'} and {out / 'campbell.csv'}")
    return 0


def write_campbell_csv(result, path):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["speed_rpm"] + [f"{col}_{j}" for j in range(result.n_branches) for col in ("frequency_hz", "log_dec", "whirl")])
        for i, s in enumerate(result.speeds_rpm):
            row = [f"{s:.6g}"]
            for j in range(result.n_branches):
                row += [f"{result.frequency_hz[i, j]:.6g}", f"{result.log_dec[i, j]:.6g}", result.whirl[i, j]]
            w.writerow(row)


def plot_campbell(result, model, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.5))
    result.plot(ax=ax)
    ax.set_title(f"Campbell diagram: {model.name}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
