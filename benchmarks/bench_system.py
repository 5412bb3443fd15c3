"""Monolithic simulation speed: the default tc-ffrb run-up (seed 000: 20 -> 100 krpm in 5 s).

    python benchmarks/bench_system.py [--film short|database] [--duration S] [--profile]
    python benchmarks/bench_system.py --compare [--model tc-ffrb|tc-ball] [--duration S] [--baseline-src DIR]
                                      [--reference-rtol R]

Prints wall time (after a warm-up that compiles everything), steps, rejections, right-hand-side
evaluations, Jacobians, LU factorisations and time per step; --profile adds a breakdown of one right-hand
side (bearing kernels vs rotor) measured in the same process.

``--compare``: the model's default run-up (its first ``--duration`` s, same acceleration) at ``--rtol``
with this tree and, with ``--baseline-src DIR``, in a subprocess importing the package from DIR (before /
after in one command): steps, rejections, wall and CPU seconds side by side, and per 50 ms window the
compressor-nose peak-to-peak, the mean ring speed of the first floating-ring bearing (if any) and the
strongest sub-synchronous frequency against a run of this tree at ``--reference-rtol`` (median / largest
relative deviation; 0 skips). Absolute seconds depend on the machine's load: read the ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
from numba import njit

from turbobearing.model.loader import load_model
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system.assembly import AssembledSystem
from turbobearing.system.rhs import rhs
from turbobearing.system.simulate import simulate
from turbobearing.units import RPM


@njit(cache=True)
def _rhs_loop(y, S, dy, bout, n):
    for _ in range(n):
        rhs(0.0, y, S, dy, bout)


NOSE = ("outputs/compressor_nose/x", "outputs/compressor_nose/y")
WINDOW = 0.05


def runup_system(model_name, duration):
    from turbobearing.model.loader import load_model

    m = load_model(model_name)
    op = m.operation
    if duration is not None and duration < op.duration:
        end = op.speed_start + (op.speed_end - op.speed_start) / op.duration * duration
        op = SpeedProfile.runup(op.speed_start, end, duration, drive=op.drive)
    return AssembledSystem(m, profile=op)


def window_metrics(r):
    """Per 50 ms window: nose p2p (m), mean ring speed of the first floating ring (rad/s, NaN if none),
    strongest sub-synchronous frequency of the nose (Hz, NaN where none)."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from bench_cosim import window_index, window_p2p  # the windows of the co-simulation's accuracy tables

    from turbobearing.post.subsync import subsynchronous

    t = r.time
    x, y = r[NOSE[0]], r[NOSE[1]]
    k = window_index(t, WINDOW)
    p2p = window_p2p(k, x, y)
    nw = p2p.size
    rings = [c for c, _ in r.channels if c.endswith("/ring.speed")]
    ring = np.array([r[rings[0]][k == i].mean() for i in range(nw)]) if rings else np.full(nw, np.nan)
    sub = subsynchronous(t, r["rotor/angle"], r["rotor/speed"], x, y, duration=WINDOW, overlap=0.0)
    f = np.abs(sub.peak_frequency_hz[:, 0])
    m = min(nw, f.size)
    return {"p2p": p2p[:m].tolist(), "ring": ring[:m].tolist(), "sub_hz": f[:m].tolist()}


def timed_runup(model_name, duration, rtol):
    s = runup_system(model_name, duration)
    simulate(s, 1e-4, rtol=rtol)  # compile or load every kernel
    w0, c0 = time.perf_counter(), time.process_time()
    r = simulate(s, rtol=rtol, sample_rate=50e3)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    st = r.stats
    import turbobearing

    return {"src": os.path.dirname(turbobearing.__file__), "wall_s": wall, "cpu_s": cpu, "steps": st["steps"], "rejected": st["rejected"],
            "rhs_evaluations": st["rhs_evaluations"], "jacobians": st["jacobians"], **window_metrics(r)}


def deviations(a, b):
    out = {}
    for q in ("p2p", "ring", "sub_hz"):
        x, y = np.array(a[q]), np.array(b[q])
        m = min(x.size, y.size)
        ok = np.isfinite(x[:m]) & np.isfinite(y[:m])
        d = np.abs(x[:m][ok] / y[:m][ok] - 1)
        out[q] = f"{np.median(d):.2e} / {d.max():.2e}" if d.size else "-"
    return out


def compare(a):
    print(f"{a.model} run-up, first {a.duration or 'whole'} s, rtol {a.rtol:g}; load {os.getloadavg()[0]:.1f}", flush=True)
    res = {"this tree": timed_runup(a.model, a.duration, a.rtol)}
    if a.baseline_src:
        env = dict(os.environ, PYTHONPATH=os.path.abspath(a.baseline_src))
        cmd = [sys.executable, os.path.abspath(__file__), "--json-run", "--model", a.model, "--rtol", str(a.rtol)]
        if a.duration:
            cmd += ["--duration", str(a.duration)]
        out = subprocess.run(cmd, env=env, cwd="/", capture_output=True, text=True)
        if out.returncode:
            raise SystemExit(out.stderr[-2000:])
        res["baseline"] = json.loads(out.stdout.strip().splitlines()[-1])
    ref = timed_runup(a.model, a.duration, a.reference_rtol) if a.reference_rtol else None
    print(f"load after: {os.getloadavg()[0]:.1f}")
    for k, v in res.items():
        row = ", ".join(f"{q} {v[q]:.4g}" if isinstance(v[q], float) else f"{q} {v[q]}"
                        for q in ("wall_s", "cpu_s", "steps", "rejected", "rhs_evaluations", "jacobians"))
        print(f"  {k:10s} {row} ({v['src']})")
        if ref:
            d = deviations(v, ref)
            print(f"  {'':10s} against rtol {a.reference_rtol:g} per {WINDOW * 1e3:g} ms window (median / largest): "
                  f"nose p2p {d['p2p']}, ring speed {d['ring']}, sub-synchronous frequency {d['sub_hz']}")
    if ref:
        print(f"  reference  wall_s {ref['wall_s']:.4g}, steps {ref['steps']}, rejected {ref['rejected']}")
    if "baseline" in res:
        b, t = res["baseline"], res["this tree"]
        print(f"  baseline / this tree: steps {b['steps'] / t['steps']:.3g}, wall {b['wall_s'] / t['wall_s']:.3g}, "
              f"CPU {b['cpu_s'] / t['cpu_s']:.3g}")
        d = deviations(t, b)
        print(f"  this tree against baseline (median / largest): nose p2p {d['p2p']}, ring speed {d['ring']}, "
              f"sub-synchronous frequency {d['sub_hz']}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--film", default="database", choices=("short", "database"))
    ap.add_argument("--duration", type=float, default=None,
                    help="run-up duration (s): 20 -> 100 krpm in it (default 5); with --compare the model's run-up cut to it")
    ap.add_argument("--rtol", type=float, default=1e-4)
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--compare", action="store_true", help="before/after and against a tight rtol (module docstring)")
    ap.add_argument("--model", default="tc-ffrb")
    ap.add_argument("--baseline-src", default=None)
    ap.add_argument("--reference-rtol", type=float, default=0.0)
    ap.add_argument("--json-run", action="store_true", help=argparse.SUPPRESS)  # the subprocess of --baseline-src
    a = ap.parse_args()
    if a.json_run:
        print(json.dumps(timed_runup(a.model, a.duration, a.rtol)))
        return
    if a.compare:
        compare(a)
        return
    a.duration = a.duration or 5.0
    model = load_model("tc-ffrb")
    prof = SpeedProfile.runup(20000 * RPM, 100000 * RPM, a.duration, drive=model.operation.drive)
    t0 = time.perf_counter()
    system = AssembledSystem(model, profile=prof, film=a.film)
    t_build = time.perf_counter() - t0
    simulate(system, 1e-3, rtol=a.rtol)  # warm-up: compile or load every kernel
    t0 = time.perf_counter()
    r = simulate(system, rtol=a.rtol)
    wall = time.perf_counter() - t0
    st = r.stats
    print(f"tc-ffrb run-up 20->100 krpm in {a.duration:g} s, films: {a.film}, rtol {a.rtol:g}")
    print(f"  assembly (incl. tables)   {t_build:8.2f} s")
    print(f"  wall time                 {wall:8.2f} s   (seed 000's commercial tool: about 240 s)")
    print(f"  steps / rejected          {st['steps']} / {st['rejected']}")
    print(f"  rhs evaluations           {st['rhs_evaluations']}  jacobians {st['jacobians']}  LU {st['lu_factorisations']}")
    print(f"  time per step             {1e6 * wall / max(st['steps'], 1):8.1f} us   mean h {st['h_mean_s'] * 1e6:.1f} us")
    print(f"  samples written           {r.time.size}")
    if a.profile:
        y = r.final_state.copy()
        dy = np.zeros_like(y)
        bout = np.zeros(system.bout_size)
        _rhs_loop(y, system.S, dy, bout, 10)
        n = 20000
        t0 = time.perf_counter()
        _rhs_loop(y, system.S, dy, bout, n)
        t_rhs = (time.perf_counter() - t0) / n
        print(f"  one right-hand side       {t_rhs * 1e6:8.2f} us")
        print(f"  share of rhs in the run   {st['rhs_evaluations'] * t_rhs / wall * 100:8.1f} %")


if __name__ == "__main__":
    main()
