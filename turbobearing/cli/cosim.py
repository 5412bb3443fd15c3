"""``turbobearing cosim``: co-simulate a model's rotor and bearings as FMUs (or their components in process)."""

from __future__ import annotations

import json
import sys
import zipfile
from pathlib import Path

from turbobearing.cli.common import add_model_argument
from turbobearing.cosim.system import METHODS
from turbobearing.errors import ParameterError, check_range

def register(subparsers) -> None:
    p = subparsers.add_parser(
        "cosim", help="co-simulate rotor and bearing FMUs (run-up), results and figures to a folder",
        description="Build the rotor and bearing FMUs of MODEL (unless --fmus names a folder with them), "
        "connect them as the model describes, run them with a fixed communication step and write the results "
        "(same channels as the monolithic model), the system structure (cosim.ssd, for other FMI hosts) and "
        "figures to --out.")
    add_model_argument(p)
    p.add_argument("--from", dest="from_rpm", type=float, default=None, help="start speed in rpm (default: the model's)")
    p.add_argument("--to", dest="to_rpm", type=float, default=None, help="end speed in rpm (default: the model's)")
    p.add_argument("--duration", type=float, default=None, help="run-up time in s (default: the model's)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--coupling", choices=METHODS, default="interface",
                   help="communication step method (default interface: each bearing integrates its journal on the "
                   "rotor's local journal model and hands the rotor the step's mean force)")
    p.add_argument("--step", type=float, default=None,
                   help="communication step in s (default 5e-6: the step at which the interface coupling follows the "
                   "monolithic run-up through its whirl regimes; with --whole 1e-4)")
    p.add_argument("--fmus", default=None, help="folder holding BeamRotor.fmu and the bearing FMUs built for MODEL")
    p.add_argument("--inprocess", action="store_true", help="call the FMUs' components directly (no FMI calls; faster)")
    p.add_argument("--whole", action="store_true",
                   help="co-simulate TurbochargerSystem.fmu, the whole model as one FMU, instead of the rotor and "
                   "bearing FMUs (fast: the monolithic model's cost plus FMI per step; default step 1e-4)")
    p.add_argument("--rollback", action="store_true", help="retry a refused communication step as two half steps")
    p.add_argument("--every", type=int, default=None,
                   help="record every N-th communication point (default 4; with --whole 1)")
    p.set_defaults(func=run)


def _build(model_arg: str, dest: Path) -> None:
    from turbobearing.fmu.build import build_all

    print(f"building the FMUs of {model_arg} into {dest} ...", file=sys.stderr)
    build_all(dest, model_arg)


def _check_fmus(fmu_dir: Path, model) -> None:
    from turbobearing.cosim.model_system import fmu_files

    for name in fmu_files(model):
        f = fmu_dir / name
        if not f.is_file():
            raise ParameterError(f"--fmus {fmu_dir}: {name} is missing (build it: turbobearing fmu build "
                                 f"--model {model.origin} --out {fmu_dir})")
        with zipfile.ZipFile(f) as z:
            if z.read("resources/model.toml").decode("utf-8") != model.source:
                raise ParameterError(f"--fmus {fmu_dir}: {name} embeds another model file than {model.origin!r}; "
                                     f"build them for it (turbobearing fmu build --model {model.origin} --out DIR)")


def run(args) -> int:
    from turbobearing.cosim.model_system import system_for_model
    from turbobearing.cosim.run import cosimulate, operation_values
    from turbobearing.model.loader import load_model

    model = load_model(args.model)
    step = (1e-4 if args.whole else 5e-6) if args.step is None else args.step
    step = check_range("--step", step, 0.0, 1e-3, lo_inclusive=False, unit=" s")
    every = (1 if args.whole else 4) if args.every is None else args.every
    if every < 1:
        raise ParameterError(f"--every = {every} must be >= 1")
    p = model.operation
    from_rpm = p.speed_start * 30 / 3.141592653589793 if args.from_rpm is None else check_range("--from", args.from_rpm, 0.0, unit=" rpm")
    to_rpm = p.speed_end * 30 / 3.141592653589793 if args.to_rpm is None else check_range("--to", args.to_rpm, 0.0, unit=" rpm")
    duration = p.duration if args.duration is None else check_range("--duration", args.duration, 0.0, lo_inclusive=False, unit=" s")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    fmu_dir = Path(args.fmus) if args.fmus else out / "fmus"
    if args.fmus is None:
        _build(args.model, fmu_dir)
    _check_fmus(fmu_dir, model)
    op = operation_values(from_rpm, to_rpm, duration)
    if args.whole:
        from turbobearing.cosim.run import whole_system
        system, _ = whole_system(model, fmu_dir, step, op)
    else:
        system = system_for_model(model, fmu_dir, step, args.coupling, op)
    system.stop_time = duration
    system.to_ssd(out / "cosim.ssd")

    def progress(t):
        print(f"\r  t = {t:.4f} s", end="", file=sys.stderr, flush=True)

    rec = cosimulate(model, fmu_dir, duration, step, args.coupling, op, inprocess=args.inprocess,
                     rollback=args.rollback, record_every=every, whole=args.whole)
    print(file=sys.stderr)
    _write_results(out, model, rec)
    _figures(out, rec, model)
    s = rec.stats
    how = "TurbochargerSystem.fmu" if args.whole else f"coupling {args.coupling}"
    print(f"co-simulated {s['simulated_s']:.4g} s in {s['wall_s']:.1f} s ({s['communication_steps']} steps, "
          f"{s['us_per_step']:.0f} us/step, {how}, step {step:g} s)")
    print(f"results: {out / 'results.h5'} (and .npz), figures: {out / 'cosim.png'}, system: {out / 'cosim.ssd'}")
    return 0


def _write_results(out: Path, model, rec) -> None:
    """Results with the monolithic channel names: results.h5 (the monolithic layout) and results.npz."""
    import numpy as np

    from turbobearing.results import ResultWriter

    with ResultWriter(out / "results.h5", rec.channels, model_source=model.source,
                      attrs={"model": model.name, "master": "turbobearing.cosim", "method": rec.stats["method"],
                             "step_s": rec.stats["step_s"]}) as w:
        w.append(rec.time, rec.data)
        w.set_stats({k: v for k, v in rec.stats.items() if isinstance(v, (int, float, str, bool))})
    np.savez_compressed(out / "results.npz", time=rec.time, data=rec.data,
                        channels=np.array([c for c, _ in rec.channels]), units=np.array([u for _, u in rec.channels]),
                        model_source=np.array(model.source), stats=np.array(json.dumps(rec.stats, default=float)))


def _figures(out: Path, rec, model) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    t = rec.time
    rpm = rec["rotor/speed"] * 30 / np.pi
    for p in model.outputs:
        ax[0].plot(t, rec[f"outputs/{p.name}/x"] * 1e6, lw=0.5, label=f"{p.name} x")
    ax[0].set_ylabel("displacement (µm)")
    ax[0].legend(loc="upper right", fontsize=8)
    for b in model.bearings:  # floating rings: their speed ratio; ball bearings: the cage's
        q = "cage.speed_ratio" if b.kind == "ball_sfd" else "ring.speed_ratio"
        ax[1].plot(t, rec[f"bearings/{b.name}/{q}"], label=f"{b.name} {q}")
    ax[1].set_ylabel("ring / cage speed ratio")
    ax[1].legend(fontsize=8)
    ax[2].plot(t, rpm / 1000.0)
    ax[2].set_ylabel("speed (krpm)")
    ax[2].set_xlabel("time (s)")
    fig.suptitle(f"{model.name}: co-simulation ({rec.stats['method']}, step {rec.stats['step_s']:g} s)")
    fig.tight_layout()
    fig.savefig(out / "cosim.png", dpi=120)
    plt.close(fig)
