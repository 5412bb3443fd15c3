"""Monolithic simulation with direct Reynolds films: tc-ffrb at constant speed, 121x21 finite-difference
films solved at every right-hand side (``--film reynolds``).

    python benchmarks/bench_reynolds_system.py [--revolutions N] [--speed RPM] [--rtol R]

Default: 360 revolutions at 100 krpm (0.216 s). The operating point is seed 003's: constant controller
speeds (its rotor runs 50-150 krpm; Figure 3c/d is the spectrum at 100 krpm) with at least 0.15 s of
response kept after the start transient; 360 revolutions at 100 krpm are 0.216 s, i.e. the paper's
0.15 s plus a start transient of ~0.07 s, and a sub-synchronous whirl near 0.5 (Omega + omega_R) of about
400 Hz gets 85 cycles. The start is the steady operating point of both bearings (films solved by the same
direct solver).

Prints wall time (after a warm-up that compiles everything), steps, rejections, right-hand-side
evaluations, Jacobians, LU factorisations, time per step; the direct films' calls, memo hits (calls with
exactly the inputs of the previous one, answered without solving), solves and SOR sweeps (the kernels
count them) and the time spent in them, estimated from the cost of one solve and one sweep measured on
the final state; with fewer than 360 revolutions the 360-revolution wall time extrapolated from the
revolutions after the first; and two physical sanity values (ring speed ratios, the strongest
sub-synchronous frequency of the compressor nose over the second half of the run).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np
from numba import njit

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from turbobearing.bearings.floating_ring import FloatingRingBearing  # noqa: E402
from turbobearing.film.direct import F_MAX_ITER, F_TOL  # noqa: E402
from turbobearing.film.direct_flat import H_M, H_N, N_HDR, memo_flag_offset  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402
from turbobearing.speed_profile import SpeedProfile  # noqa: E402
from turbobearing.system.assembly import AssembledSystem  # noqa: E402
from turbobearing.system.rhs import rhs  # noqa: E402
from turbobearing.system.simulate import simulate  # noqa: E402
from turbobearing.units import RPM  # noqa: E402


@njit(cache=True)
def _rhs_loop(y, S, dy, bout, n, p_fields):
    """n right-hand sides at y, each solving every film from zero pressure (rows of p_fields: offset and
    length of its pressure field in S[7], offset of its memo flag)."""
    WS = S[7]
    for _ in range(n):
        for f in range(p_fields.shape[0]):
            WS[p_fields[f, 0]:p_fields[f, 0] + p_fields[f, 1]] = 0.0
            WS[p_fields[f, 2]] = 0.0
        rhs(0.0, y, S, dy, bout)


def film_workspaces(system):
    """(bearing, its workspace view in S) for each floating-ring bearing."""
    WS, wsoff = system.S[7], system.S[8]
    return [(b, WS[int(wsoff[i]):int(wsoff[i + 1])]) for i, b in enumerate(system.bearings)
            if isinstance(b, FloatingRingBearing)]


def counters(system, reset=False):
    """(film calls, sweeps, memo hits) summed over all direct films."""
    calls = sweeps = hits = 0
    for b, ws in film_workspaces(system):
        for c, s, h, *_ in b.solver_counters(ws, reset=reset).values():
            calls += c
            sweeps += s
            hits += h
    return calls, sweeps, hits


def film_offsets(system):
    """Offsets in S[5] (all packed bearing parameters) of every direct film's settings vector, and
    (offset, length) in S[7] (all workspaces) of every direct film's pressure field."""
    from turbobearing.bearings import floating_ring as fr

    poff, wsoff = system.S[6], system.S[8]
    offs, fields = [], []
    for i, b in enumerate(system.bearings):
        if not isinstance(b, FloatingRingBearing):
            continue
        p = b.params
        for im, io, iw in ((fr.P_MODEL_I, fr.P_OFF_I, fr.P_WS_I), (fr.P_MODEL_O, fr.P_OFF_O, fr.P_WS_O)):
            if int(p[im]) == fr.DIRECT:
                o = int(p[io])
                offs.append(int(poff[i]) + o + N_HDR)
                w0 = int(wsoff[i]) + int(p[iw])
                prm = p[o:]
                # P is the first field of the flat workspace
                fields.append((w0, int(prm[H_N]) * int(prm[H_M]), w0 + memo_flag_offset(prm)))
    return offs, np.array(fields, dtype=np.int64)


def solve_costs(system, y, repeats=30):
    """(seconds per solve apart from the sweeps, seconds per sweep), both for one film, from timing the
    right-hand side at state ``y`` with every film started from zero pressure and limited to 1 and to 41
    sweeps (tolerance 0: they run all of them, checking convergence on the schedule of a real solve).
    The rotor part of the right-hand side (a few µs) is counted with the solves."""
    P = system.S[5]
    offs, fields = film_offsets(system)
    saved = [(P[o + F_TOL], P[o + F_MAX_ITER]) for o in offs]
    WS = system.S[7]
    ws0 = WS.copy()
    dy = np.zeros_like(y)
    bout = np.zeros(system.bout_size)
    res = {}
    try:
        for n_sweeps in (1, 41):
            for o in offs:
                P[o + F_TOL] = 1e-300
                P[o + F_MAX_ITER] = n_sweeps
            _rhs_loop(y, system.S, dy, bout, 2, fields)
            best = np.inf
            for _ in range(5):
                t0 = time.perf_counter()
                _rhs_loop(y, system.S, dy, bout, repeats, fields)
                best = min(best, (time.perf_counter() - t0) / repeats)
            res[n_sweeps] = best
    finally:
        for o, (tol, mi) in zip(offs, saved):
            P[o + F_TOL] = tol
            P[o + F_MAX_ITER] = mi
        WS[:] = ws0
    per_sweep = (res[41] - res[1]) / (40 * len(offs))
    per_solve = res[1] / len(offs) - per_sweep
    return per_solve, per_sweep


def strongest_subsynchronous(t, x, y, f_max):
    """Frequency (Hz) of the largest forward or backward peak of x + i y below f_max (Hann window)."""
    z = (x - x.mean()) + 1j * (y - y.mean())
    Z = np.abs(np.fft.fft(z * np.hanning(z.size)))
    f = np.fft.fftfreq(z.size, t[1] - t[0])
    sel = (np.abs(f) > 20.0) & (np.abs(f) < f_max)
    return float(f[sel][np.argmax(Z[sel])])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--revolutions", type=float, default=360.0, help="revolutions to simulate (default 360)")
    ap.add_argument("--speed", type=float, default=100000.0, help="rotor speed in rpm (default 100000)")
    ap.add_argument("--rtol", type=float, default=1e-4)
    ap.add_argument("--grid", default=None, help="film grid n_phi x n_z (default: the model's, 121x21)")
    a = ap.parse_args(argv)
    if not a.revolutions > 0 or not a.speed > 0:
        ap.error("--revolutions and --speed must be > 0")
    model = load_model("tc-ffrb")
    if a.grid:
        import dataclasses

        from turbobearing.film.geometry import Grid

        g = Grid.parse(a.grid)
        model = dataclasses.replace(model, bearings=[
            dataclasses.replace(b, inner=dataclasses.replace(b.inner, grid=(g.n_phi, g.n_z)),
                                outer=dataclasses.replace(b.outer, grid=(g.n_phi, g.n_z))) for b in model.bearings])
    w = a.speed * RPM
    duration = a.revolutions * 2 * math.pi / w
    prof = SpeedProfile.constant(w, duration, drive=model.operation.drive)
    t0 = time.perf_counter()
    system = AssembledSystem(model, profile=prof, film="reynolds")
    y0 = system.initial_state()
    t_init = time.perf_counter() - t0
    simulate(system, 2e-5, rtol=a.rtol, y0=y0)  # warm-up: compile or load every kernel
    counters(system, reset=True)
    chunk_walls = []
    t_last = [time.perf_counter()]

    def progress(t, speed):
        now = time.perf_counter()
        chunk_walls.append((t, now - t_last[0]))
        t_last[0] = now
        print(f"\r  t = {t * 1e3:7.2f} ms of {duration * 1e3:.2f} ms, wall {sum(c for _, c in chunk_walls):7.1f} s",
              end="", file=sys.stderr, flush=True)

    # control returns to Python every 10 revolutions (progress line; the integrator starts each chunk
    # with a fresh Jacobian, ~1 % of the run); the first chunk carries the start transient
    rev = 2 * math.pi / w
    t0 = time.perf_counter()
    r = simulate(system, duration, rtol=a.rtol, y0=y0, chunk=10 * rev, progress=progress)
    wall = time.perf_counter() - t0
    print(file=sys.stderr)
    st = r.stats
    calls, sweeps, hits = counters(system)
    per_solve, per_sweep = solve_costs(system, r.final_state)
    t_film = (calls - hits) * per_solve + sweeps * per_sweep
    n = max(st["steps"], 1)
    print(f"tc-ffrb, direct Reynolds films {model.bearings[0].inner.grid[0]}x{model.bearings[0].inner.grid[1]}, "
          f"{a.speed:g} rpm constant ({model.operation.drive} drive), {a.revolutions:g} revolutions = {duration * 1e3:.1f} ms, "
          f"rtol {a.rtol:g}")
    print(f"  steady start (incl. compile)  {t_init:8.2f} s")
    print(f"  wall time                     {wall:8.1f} s   {'(complete)' if st['complete'] else '(INCOMPLETE)'}")
    print(f"  steps / rejected              {st['steps']} / {st['rejected']}")
    print(f"  rhs evaluations               {st['rhs_evaluations']}  ({st['rhs_evaluations'] / n:.2f} per step)  "
          f"jacobians {st['jacobians']}  LU {st['lu_factorisations']}")
    print(f"  time per step                 {1e3 * wall / n:8.2f} ms   mean h {st['h_mean_s'] * 1e6:.2f} µs "
          f"(min {st['h_min_s'] * 1e6:.3g}, max {st['h_max_s'] * 1e6:.3g})")
    print(f"  film calls / memo hits        {calls} / {hits}  (calls with the inputs of the previous one)")
    print(f"  film solves / sweeps          {calls - hits} / {sweeps}  ({sweeps / max(calls - hits, 1):.1f} sweeps per solve)")
    print(f"  one solve, one sweep          {per_solve * 1e6:8.1f} µs + {per_sweep * 1e6:.2f} µs per sweep "
          f"(measured on the final state)")
    print(f"  time in film solves           {t_film:8.1f} s   ({100 * t_film / wall:.0f} % of the wall time, estimated)")
    if a.revolutions < 360:
        # first 10 revolutions as measured, the rest at the rate of the later chunks (all chunks if only one)
        first_t, first_wall = chunk_walls[0]
        later = chunk_walls[1:]
        if later:
            per_rev = sum(c for _, c in later) / ((chunk_walls[-1][0] - first_t) / rev)
        else:
            per_rev = first_wall / (first_t / rev)
        est = first_wall + per_rev * (360 - first_t / rev)
        print(f"  360 revolutions, extrapolated {est:8.1f} s   ({per_rev:.2f} s per revolution after the first chunk)")
    sel = r.time > 0.5 * duration
    if sel.sum() > 64:
        ratios = [float(np.mean(r[f"bearings/{b.name}/ring.speed_ratio"][sel])) for b in system.bearings]
        f_sub = strongest_subsynchronous(r.time[sel], r["outputs/compressor_nose/x"][sel], r["outputs/compressor_nose/y"][sel],
                                         0.95 * a.speed / 60)
        print(f"  ring speed ratios             " + ", ".join(f"{b.name} {q:.3f}" for b, q in zip(system.bearings, ratios)))
        print(f"  strongest sub-synchronous     {f_sub:8.1f} Hz at the compressor nose (second half of the run)")


if __name__ == "__main__":
    main()
