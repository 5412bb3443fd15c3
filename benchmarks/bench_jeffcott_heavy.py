"""The heavy-disc Jeffcott run-up (model ``jeffcott-heavy``: 20 rpm -> 120 krpm in 10 s, 60 kHz output)
against an LSODA baseline, side by side in one process, and optionally against another source tree.

    python benchmarks/bench_jeffcott_heavy.py [--duration S] [--start-rpm R] [--baseline-src DIR] [--no-lsoda]
    python benchmarks/bench_jeffcott_heavy.py --creep [--creep-window S] [--baseline-src DIR]

* turbobearing: ``simulate`` with its defaults (rosw, rtol 1e-4), records in memory;
* LSODA baseline: scipy's ``solve_ivp(method="LSODA")`` on the compiled right-hand side of the same
  equations (``system.rhs``: one Python call per evaluation, as a Python/numba LSODA script has), the
  same tolerances (rtol 1e-4, atol from the state scales), ``t_eval`` at the output rate and the same
  channels evaluated afterwards in a compiled loop;
* ``--baseline-src DIR``: the turbobearing run once more in a subprocess importing the package from
  DIR (e.g. a checkout of main: before/after in one command).

``--sharp``: the π films with Gümbel's sharp condition at every speed (``cavitation_onset = 0``), to tell
the cavitation onset's effect from the start state's.

``--creep``: the start near rest instead (issue 13): a short window (default 2 ms) of the run-up from
0, 20, 200, 600 and 2 000 rpm with the π films and from 0 and 20 rpm with full (2π) films, each printing
steps, rejections, wall time, the recorded journal and housing force range and the t = 0 sample.

The run-up is shortened with ``--duration`` (same acceleration: the end speed scales with it). Prints wall
times, steps, rejections, and the largest recorded housing force and mean power loss of each bearing (the
outputs of issue 13). Absolute seconds depend on the machine's load; the ratios are what this measures.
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

from pathlib import Path

# by path, so that a baseline source tree without this built-in model reads the same file
MODEL = str(Path(__file__).resolve().parents[1] / "turbobearing" / "model" / "builtin" / "jeffcott-heavy.toml")


def build(duration, start_rpm, full_films=False):
    from turbobearing.model.loader import parse_model
    from turbobearing.speed_profile import SpeedProfile
    from turbobearing.system.assembly import AssembledSystem
    from turbobearing.units import RPM

    text = Path(MODEL).read_text()
    if full_films:
        for f in ("inner", "outer"):
            text = text.replace(f"[bearing.{f}]\n", f"[bearing.{f}]\ncavitation = \"none\"\n")
    m = parse_model(text, MODEL)
    op = m.operation
    rate = (op.speed_end - op.speed_start) / op.duration
    w0 = start_rpm * RPM
    prof = SpeedProfile.runup(w0, w0 + rate * duration, duration, drive=op.drive)
    return AssembledSystem(m, profile=prof)


def summary(channels, data):
    names = [c for c, _ in channels]
    out = {}
    for b in ("left", "right"):
        hf = np.hypot(data[:, names.index(f"bearings/{b}/housing_force.x")], data[:, names.index(f"bearings/{b}/housing_force.y")])
        out[b] = {"max_housing_force_N": float(hf.max()),
                  "mean_power_loss_W": float(data[:, names.index(f"bearings/{b}/power_loss")].mean())}
    return out


def run_turbobearing(duration, start_rpm, rate):
    from turbobearing.system.simulate import simulate

    s = build(duration, start_rpm)
    simulate(s, 1e-4, sample_rate=rate)  # compile or load every kernel
    t0 = time.perf_counter()
    r = simulate(s, duration, sample_rate=rate)
    wall = time.perf_counter() - t0
    st = r.stats
    return {"wall_s": wall, "steps": st["steps"], "rejected": st["rejected"], "h_mean_us": 1e6 * st["h_mean_s"],
            "samples": int(r.time.size), **summary(r.channels, r.data)}


CREEP_CASES = ((0.0, False), (20.0, False), (200.0, False), (600.0, False), (2000.0, False), (0.0, True), (20.0, True))


def run_creep(window, rate):
    """Steps and recorded forces of the first ``window`` seconds from each of ``CREEP_CASES``."""
    from turbobearing.system.simulate import simulate

    res = {}
    for rpm, full in CREEP_CASES:
        s = build(0.5, rpm, full)  # the run-up's acceleration (12 krpm/s)
        simulate(s, 1e-6, sample_rate=rate)
        t0 = time.perf_counter()
        r = simulate(s, window, sample_rate=rate)
        wall = time.perf_counter() - t0
        row = {"steps": r.stats["steps"], "rejected": r.stats["rejected"], "wall_s": wall}
        for q in ("force", "housing_force"):
            f = np.hypot(r[f"bearings/left/{q}.x"], r[f"bearings/left/{q}.y"])
            row[f"left {q} t=0 N"] = float(f[0])
            row[f"left {q} min..max N"] = f"{f[1:].min():.4g}..{f[1:].max():.4g}"
        res[f"{rpm:g} rpm {'2pi' if full else 'pi'}"] = row
    return res


def _sampler():
    """Compiled loop evaluating every channel at LSODA's output states (numba cannot import inside it)."""
    from turbobearing.system.rhs import sample

    @njit
    def sample_all(t, Y, S, rows, bout):
        dy = np.empty(Y.shape[0])
        y = np.empty(Y.shape[0])
        for k in range(t.size):
            y[:] = Y[:, k]
            sample(t[k], y, S, dy, bout, rows[k])

    return sample_all


def run_lsoda(duration, start_rpm, rate):
    from scipy.integrate import solve_ivp

    from turbobearing.system.rhs import rhs

    s = build(duration, start_rpm)
    y0 = s.initial_state()
    S, bout = s.S, np.zeros(s.bout_size)
    nfev = [0]

    def f(t, y):
        dy = np.empty_like(y)
        rhs(t, y, S, dy, bout)
        nfev[0] += 1
        return dy

    f(0.0, y0)
    sample_all = _sampler()
    sample_all(np.zeros(1), y0[:, None].copy(), S, np.zeros((1, len(s.channels()))), bout)  # compile
    t_eval = np.arange(0.0, duration, 1.0 / rate)
    t0 = time.perf_counter()
    sol = solve_ivp(f, (0.0, duration), y0, method="LSODA", t_eval=t_eval, rtol=1e-4, atol=s.atol(1e-4))
    rows = np.zeros((sol.t.size, len(s.channels())))
    sample_all(sol.t, np.ascontiguousarray(sol.y), S, rows, bout)
    wall = time.perf_counter() - t0
    return {"wall_s": wall, "status": int(sol.status), "rhs_evaluations": nfev[0], "samples": int(sol.t.size),
            **summary(s.channels(), rows)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--duration", type=float, default=10.0)
    ap.add_argument("--start-rpm", type=float, default=20.0)
    ap.add_argument("--rate", type=float, default=60000.0, help="output samples per second")
    ap.add_argument("--baseline-src", default=None, help="source tree to import turbobearing from for a second run")
    ap.add_argument("--no-lsoda", action="store_true")
    ap.add_argument("--creep", action="store_true", help="the start near rest (see the module docstring)")
    ap.add_argument("--creep-window", type=float, default=0.002)
    ap.add_argument("--sharp", action="store_true", help="the π films with Gümbel's sharp condition at every speed "
                    "(cavitation_onset = 0; versions without the onset ignore it)")
    ap.add_argument("--json-only", action="store_true", help=argparse.SUPPRESS)  # the subprocess of --baseline-src
    a = ap.parse_args()
    if a.sharp:
        import functools

        from turbobearing.bearings import floating_ring
        from turbobearing.film.short import pack_short

        floating_ring.pack_short = functools.partial(pack_short, cavitation_onset=0.0)
    if a.json_only:
        print(json.dumps(run_creep(a.creep_window, a.rate) if a.creep else run_turbobearing(a.duration, a.start_rpm, a.rate)))
        return
    if a.creep:
        print(f"jeffcott-heavy: first {a.creep_window:g} s from creeping starts, {a.rate:g} Hz output; load: {os.getloadavg()[0]:.1f}")
        res = {"this tree": run_creep(a.creep_window, a.rate)}
        if a.baseline_src:
            env = dict(os.environ, PYTHONPATH=os.path.abspath(a.baseline_src))
            out = subprocess.run([sys.executable, os.path.abspath(__file__), "--json-only", "--creep", "--creep-window",
                                  str(a.creep_window), "--rate", str(a.rate)] + (["--sharp"] if a.sharp else []),
                                 env=env, cwd="/", capture_output=True, text=True)
            res["baseline"] = json.loads(out.stdout.strip().splitlines()[-1]) if out.returncode == 0 else {"error": out.stderr[-500:]}
        for case in res["this tree"]:
            for src, rows in res.items():
                v = rows.get(case, rows)
                print(f"  {case:14s} {src:9s} " + ", ".join(f"{kk} {vv:.4g}" if isinstance(vv, float) else f"{kk} {vv}" for kk, vv in v.items()))
            if "baseline" in res and case in res["baseline"]:
                print(f"  {case:14s} steps baseline / this tree: {res['baseline'][case]['steps'] / res['this tree'][case]['steps']:.3g}, "
                      f"wall: {res['baseline'][case]['wall_s'] / res['this tree'][case]['wall_s']:.3g}")
        return
    print(f"jeffcott-heavy: run-up from {a.start_rpm:g} rpm over {a.duration:g} s, {a.rate:g} Hz output; load: {os.getloadavg()[0]:.1f}")
    res = {"turbobearing": run_turbobearing(a.duration, a.start_rpm, a.rate)}
    print(f"  turbobearing     {res['turbobearing']}", flush=True)
    if a.baseline_src:
        env = dict(os.environ, PYTHONPATH=os.path.abspath(a.baseline_src))
        out = subprocess.run([sys.executable, os.path.abspath(__file__), "--json-only", "--duration", str(a.duration),
                              "--start-rpm", str(a.start_rpm), "--rate", str(a.rate)], env=env, cwd="/",
                             capture_output=True, text=True)
        res["baseline source"] = json.loads(out.stdout.strip().splitlines()[-1]) if out.returncode == 0 else {"error": out.stderr[-500:]}
    if not a.no_lsoda:
        res["LSODA"] = run_lsoda(a.duration, a.start_rpm, a.rate)
    for k, v in res.items():
        print(f"  {k:16s} " + ", ".join(f"{kk} {vv:.4g}" if isinstance(vv, float) else f"{kk} {vv}" for kk, vv in v.items()))
    if "LSODA" in res:
        print(f"  LSODA wall / turbobearing wall: {res['LSODA']['wall_s'] / res['turbobearing']['wall_s']:.2f}")
    if "baseline source" in res and "wall_s" in res["baseline source"]:
        print(f"  baseline wall / turbobearing wall: {res['baseline source']['wall_s'] / res['turbobearing']['wall_s']:.2f}")


if __name__ == "__main__":
    main()
