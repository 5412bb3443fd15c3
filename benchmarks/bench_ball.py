"""Cost of the ball-bearing kernel per call and per ball (tc-ball's turbine bearing), timed in a compiled
loop (no Python call overhead), the cage turning between calls as in a run-up.

    python benchmarks/bench_ball.py
"""

from __future__ import annotations

import os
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


def main():
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores (shared machine: absolute times are noisy)")
    model = load_model("tc-ball")
    for b in build_bearings(model):
        for rpm in (10_000, 50_000):
            dt = kernel_cost(b, rpm)
            z = b.spec.ball_count
            print(f"{b.name:11s} {rpm:6d} rpm: {dt * 1e6:7.2f} us per kernel call, {dt / z * 1e9:6.0f} ns per ball ({z} balls)")


if __name__ == "__main__":
    main()
