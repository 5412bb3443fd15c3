"""``turbobearing sweep`` and ``turbobearing montecarlo``: studies of constant-speed cases on Dask."""

from __future__ import annotations

from turbobearing.cli.common import add_model_argument, speed_list
from turbobearing.cli.simulate import INTEGRATOR_CHOICES
from turbobearing.errors import ParameterError


def speed_range(text: str) -> list[float]:
    """'50000:150000:10000' (start:stop:step, stop included) or '60000,130000' -> speeds in rpm."""
    if ":" not in text:
        return speed_list(text)
    try:
        a, b, step = (float(v) for v in text.split(":"))
    except ValueError:
        raise ParameterError(f"--speeds {text!r} must be START:STOP:STEP or comma-separated speeds in rpm") from None
    if not (a > 0 and b >= a and step > 0):
        raise ParameterError(f"--speeds {text!r}: needs 0 < START <= STOP and STEP > 0 (rpm)")
    n = int((b - a) / step + 1e-9) + 1
    return [a + k * step for k in range(n)]


def _settings(items) -> dict:
    out = {}
    for item in items or ():
        key, sep, value = item.partition("=")
        try:
            out[key.strip()] = float(value)
        except ValueError:
            raise ParameterError(f"--set {item!r} must read PATH=NUMBER") from None
        if not sep or not key.strip():
            raise ParameterError(f"--set {item!r} must read PATH=NUMBER")
    return out


def _run_options(p):
    add_model_argument(p)
    p.add_argument("--speeds", required=True, help="rpm: START:STOP:STEP (stop included) or a comma-separated list")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--duration", type=float, help="steady record analysed per case (s, after --settle)")
    g.add_argument("--revolutions", type=float, help="steady record analysed per case (shaft revolutions, after --settle)")
    p.add_argument("--settle", type=float, default=0.0, help="transient simulated first and dropped from the analysis (s; default 0)")
    p.add_argument("--out", required=True, help="study directory (a rerun into it skips the finished cases)")
    p.add_argument("--film", choices=("short", "database", "reynolds"), default=None, help="film model of every film (default: as in the model file)")
    p.add_argument("--set", action="append", metavar="PATH=VALUE", help="override a model parameter in every case (key path, edge unit); repeatable")
    s = p.add_mutually_exclusive_group()
    s.add_argument("--scheduler", default=None, metavar="ADDRESS", help="address of a running Dask scheduler (default: a local cluster)")
    s.add_argument("--workers", type=int, default=None, help="worker processes of the local cluster (default: one per core; 0: run the cases in this process)")
    p.add_argument("--integrator", choices=INTEGRATOR_CHOICES, default="rosw", help="time integrator (default rosw)")
    p.add_argument("--rtol", type=float, default=1e-4, help="relative tolerance (default 1e-4)")
    p.add_argument("--modes", type=int, default=8, help="Craig-Bampton fixed-interface modes kept (default 8)")
    p.add_argument("--retries", type=int, default=2, help="retries of a case whose task failed outside the simulation (default 2)")
    p.add_argument("--no-figures", action="store_true", help="write the summary table only")


def register(sub):
    p = sub.add_parser("sweep", help="constant-speed cases on Dask; summary table and spectra over speed in DIR")
    _run_options(p)
    p.set_defaults(func=run_sweep)
    p = sub.add_parser("montecarlo", help="Monte Carlo over model parameters at constant speeds on Dask; table, correlations, contours in DIR")
    _run_options(p)
    p.add_argument("--samples", type=int, required=True, help="number of samples (each run at every speed)")
    p.add_argument("--seed", type=int, required=True, help="seed of the random draws (same seed, same samples)")
    p.add_argument("--vary", action="append", required=True, metavar="PATH=DIST(ARGS)",
                   help="a varied parameter by key path, e.g. \"inner.axial_groove.depth_um=uniform(2,16)\"; "
                        "uniform, loguniform, triangular, normal, truncnormal; repeatable")
    p.add_argument("--per-groove", action="store_true", help="draw each axial groove of a bearing independently")
    p.add_argument("--sampling", choices=("random", "lhs"), default="random", help="independent draws or a Latin hypercube (default random)")
    p.set_defaults(func=run_montecarlo)


def _common(args) -> dict:
    if args.workers is not None and args.workers < 0:
        raise ParameterError(f"--workers {args.workers} must be >= 0")
    return dict(out=args.out, duration=args.duration, revolutions=args.revolutions, settle=args.settle, film=args.film,
                set=_settings(args.set), scheduler=args.scheduler, workers=args.workers, integrator=args.integrator,
                rtol=args.rtol, n_modes=args.modes, retries=args.retries, figures=not args.no_figures)


def _status(args, df) -> int:
    """0 when every case has a record (completed or failed with its reason), 1 when some were lost."""
    import json
    from pathlib import Path

    from turbobearing.studies.api import STUDY

    n = len(json.loads((Path(args.out) / STUDY).read_text())["cases"])
    return 0 if (0 if df.empty else df.case.nunique()) == n else 1


def run_sweep(args):
    from turbobearing.studies import sweep

    return _status(args, sweep(args.model, speed_range(args.speeds), **_common(args)))


def run_montecarlo(args):
    from turbobearing.studies import montecarlo

    return _status(args, montecarlo(args.model, args.samples, args.seed, args.vary, speed_range(args.speeds),
                              per_groove=args.per_groove, sampling=args.sampling, **_common(args)))
