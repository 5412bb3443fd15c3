"""tc-ball's speed: the ball-bearing kernel per call and per ball (timed in a compiled loop, no Python
call overhead, the cage turning between calls as in a run-up), the monolithic 4 s run-up of seed 004
(10 -> 50 krpm; target <= 10 s), and the co-simulation (rotor and bearing FMUs' components in process,
interface coupling at 5 us) against the monolithic run over the same short stretch.

    python benchmarks/bench_ball.py [--runup 4.0] [--cosim 0.01] [--fmus DIR]
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
import time

import numpy as np
from numba import njit

from turbobearing.bearings.dispatch import bearing_kernel
from turbobearing.bearings.factory import build_bearings
from turbobearing.bearings.interface import kinematics
from turbobearing.model.loader import load_model


@njit(cache=True)
def _loop(kind, p, ws, st, kin, ds, out, n):
    s = 0.0
    for i in range(n):
        st[4] = 1e-4 * i
        kin[0] = 1e-6 * np.sin(1e-3 * i)
        bearing_kernel(kind, p, ws, st, kin, ds, out)
        s += out[0]
    return s


def kernel_cost(b, speed_rpm, n=200_000):
    kin = kinematics((1e-6, -2e-6, 1e-3, 0.0), speed_rpm * np.pi / 30)
    st, ws = b.initial_state(), b.workspace()
    ds, out = np.zeros(b.n_states), np.zeros(b.n_out)
    _loop(b.kind_id, b.params, ws, st, kin, ds, out, 10)
    t = time.perf_counter()
    _loop(b.kind_id, b.params, ws, st, kin, ds, out, n)
    return (time.perf_counter() - t) / n


def runup(model, duration):
    """Wall time and statistics of the monolithic run-up over ``duration`` s of the model's programme."""
    from turbobearing.system.assembly import AssembledSystem
    from turbobearing.system.simulate import simulate

    p = model.operation
    prof = type(p).runup(p.speed_start, p.speed_start + (p.speed_end - p.speed_start) * duration / p.duration, duration)
    t, c = time.perf_counter(), time.process_time()
    rec = simulate(AssembledSystem(model, prof), duration, progress=None)
    rec.stats["cpu_s"] = time.process_time() - c  # less sensitive than wall time to the other users' load
    return time.perf_counter() - t, rec.stats


def cosim_ratio(model, duration, fmus):
    """(co-simulation wall, monolithic wall) over ``duration`` s at 30 krpm, in process, interface coupling."""
    from turbobearing.cosim.run import cosimulate, operation_values
    from turbobearing.speed_profile import SpeedProfile
    from turbobearing.system.assembly import AssembledSystem
    from turbobearing.system.simulate import simulate

    w = 30000 * math.pi / 30
    t = time.perf_counter()
    simulate(AssembledSystem(model, SpeedProfile.constant(w, 1.0)), duration, progress=None)
    mono = time.perf_counter() - t
    rec = cosimulate(model, fmus, duration, 5e-6, "interface", operation_values(30000, 30000, 1.0), inprocess=True)
    return rec.stats["wall_s"], mono


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--runup", type=float, default=4.0, help="run-up seconds to time (0: skip)")
    ap.add_argument("--cosim", type=float, default=0.01, help="co-simulated seconds for the ratio (0: skip)")
    ap.add_argument("--fmus", default=None, help="folder with tc-ball's FMUs (default: build them)")
    a = ap.parse_args(argv)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores (shared machine: absolute times are noisy)")
    model = load_model("tc-ball")
    for b in build_bearings(model):
        for rpm in (10_000, 50_000):
            dt = kernel_cost(b, rpm)
            z = b.spec.ball_count
            print(f"{b.name:11s} {rpm:6d} rpm: {dt * 1e6:7.2f} us per kernel call, {dt / z * 1e9:6.0f} ns per ball ({z} balls)")
    if a.runup > 0:
        runup(model, 0.002)  # compile and warm the integrator
        wall, st = runup(model, a.runup)
        print(f"run-up {a.runup:g} s of 10 -> 50 krpm: {wall:.1f} s wall ({st['cpu_s']:.1f} s CPU), {st['steps']} steps ({st['rejected']} rejected), "
              f"{st['rhs_evaluations']} rhs, {st['jacobians']} Jacobians, {1e6 * wall / st['steps']:.0f} us/step "
              f"(load average now {os.getloadavg()[0]:.1f})")
    if a.cosim > 0:
        fmus = a.fmus
        if fmus is None:
            from turbobearing.fmu.build import build_all

            fmus = tempfile.mkdtemp(prefix="tbfmu_bench_ball_")
            build_all(fmus, model="tc-ball", check=False)
        co, mono = cosim_ratio(model, a.cosim, fmus)
        print(f"co-simulation {a.cosim:g} s at 30 krpm (interface, 5 us, in process): {co:.1f} s wall vs monolithic "
              f"{mono:.1f} s: ratio {co / mono:.1f} (load average now {os.getloadavg()[0]:.1f})")


if __name__ == "__main__":
    main()
