"""Monolithic simulation with direct Reynolds films: tc-ffrb at constant speed, 121x21 finite-difference
films solved at every right-hand side (``--film reynolds``), today's solver against the old path.

    python benchmarks/bench_reynolds_system.py [--revolutions N] [--speed RPM] [--rtol R] [--only new|old]

Default: 360 revolutions at 100 krpm (0.216 s). The operating point is seed 003's: constant controller
speeds (its rotor runs 50-150 krpm; Figure 3c/d is the spectrum at 100 krpm) with at least 0.15 s of
response kept after the start transient; 360 revolutions at 100 krpm are 0.216 s, i.e. the paper's
0.15 s plus a start transient of ~0.07 s, and a sub-synchronous whirl near 0.5 (Omega + omega_R) of about
400 Hz gets 85 cycles. The start is the steady operating point of both bearings (films solved by the same
direct solver).

Two runs in one process from the same start: "old", every film call solved to DIRECT_FILM_TOL (the
solver path before the two tolerances of ``film.direct``), and "new", the films as packed (calls away
from the reference to DIRECT_FILM_TOL_FAR, the Jacobian's perturbed calls to DIRECT_FILM_TOL, calls
along an earlier perturbation scaled). Printed side by side: wall and process CPU time (the machine is
shared: CPU time is the steadier of the two), steps, rejections, right-hand-side evaluations, Jacobians,
LU factorisations; the films' calls, memo hits, solves far from and near the reference, scaled near calls,
sweeps (the kernels count them); and the results: ring speed ratios, the strongest sub-synchronous
frequency and the peak-to-peak of the compressor nose (seed 000 Eq. 24) over the second half of the run.
With fewer than 360 revolutions the 360-revolution wall time is extrapolated from the chunks after the first.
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

from turbobearing.bearings.floating_ring import DIRECT_FILM_TOL, DIRECT_FILM_TOL_FAR, FloatingRingBearing  # noqa: E402
from turbobearing.film.direct import F_MAX_ITER, F_TOL, F_TOL_FAR  # noqa: E402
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
    """(film calls, sweeps, memo hits, near calls solved, their sweeps, reference refinements, near calls
    scaled) summed over all direct films."""
    tot = np.zeros(7, dtype=np.int64)
    for b, ws in film_workspaces(system):
        for c in b.solver_counters(ws, reset=reset).values():
            tot += np.array(c)
    return tuple(int(v) for v in tot)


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
    saved = [(P[o + F_TOL], P[o + F_TOL_FAR], P[o + F_MAX_ITER]) for o in offs]
    WS = system.S[7]
    ws0 = WS.copy()
    dy = np.zeros_like(y)
    bout = np.zeros(system.bout_size)
    res = {}
    try:
        for n_sweeps in (1, 41):
            for o in offs:
                P[o + F_TOL] = P[o + F_TOL_FAR] = 1e-300
                P[o + F_MAX_ITER] = n_sweeps
            _rhs_loop(y, system.S, dy, bout, 2, fields)
            best = np.inf
            for _ in range(5):
                t0 = time.perf_counter()
                _rhs_loop(y, system.S, dy, bout, repeats, fields)
                best = min(best, (time.perf_counter() - t0) / repeats)
            res[n_sweeps] = best
    finally:
        for o, (tol, far, mi) in zip(offs, saved):
            P[o + F_TOL] = tol
            P[o + F_TOL_FAR] = far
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


def nose_p2p(t, x, y):
    """Seed 000 Eq. 24 over the whole of (t, x, y): 2 sqrt(ex^2 + ey^2), e the half peak-to-peak values."""
    return 2.0 * math.hypot(0.5 * np.ptp(x), 0.5 * np.ptp(y))


def run(system, y0, ws0, duration, rtol, far, label):
    """One run from (y0, ws0) with the films' far tolerance set to ``far``; a dict of what main prints."""
    P = system.S[5]
    offs, _ = film_offsets(system)
    for o in offs:
        P[o + F_TOL_FAR] = far
    system.S[7][:] = ws0
    counters(system, reset=True)
    w = system.profile.speed_start
    rev = 2 * math.pi / w
    chunks = []
    t_last = [time.perf_counter()]

    def progress(t, speed):
        now = time.perf_counter()
        chunks.append((t, now - t_last[0]))
        t_last[0] = now
        print(f"\r  {label}: t = {t * 1e3:7.2f} ms of {duration * 1e3:.2f} ms, wall {sum(c for _, c in chunks):7.1f} s",
              end="", file=sys.stderr, flush=True)

    # control returns to Python every 10 revolutions (progress line; the integrator starts each chunk
    # with a fresh Jacobian, ~1 % of the run); the first chunk carries the start transient
    t0, c0 = time.perf_counter(), time.process_time()
    r = simulate(system, duration, rtol=rtol, y0=y0, chunk=10 * rev, progress=progress)
    res = dict(wall=time.perf_counter() - t0, cpu=time.process_time() - c0, stats=r.stats, chunks=chunks)
    print(file=sys.stderr)
    res["counts"] = counters(system)
    res["per_solve"], res["per_sweep"] = solve_costs(system, r.final_state)
    sel = r.time > 0.5 * duration
    if sel.sum() > 64:
        res["ratios"] = [float(np.mean(r[f"bearings/{b.name}/ring.speed_ratio"][sel])) for b in system.bearings]
        x, y = r["outputs/compressor_nose/x"][sel], r["outputs/compressor_nose/y"][sel]
        res["f_sub"] = strongest_subsynchronous(r.time[sel], x, y, 0.95 * w / (2 * math.pi))
        res["p2p"] = nose_p2p(r.time[sel], x, y)
    for o in offs:
        P[o + F_TOL_FAR] = DIRECT_FILM_TOL_FAR
    return res


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--revolutions", type=float, default=360.0, help="revolutions to simulate (default 360)")
    ap.add_argument("--speed", type=float, default=100000.0, help="rotor speed in rpm (default 100000)")
    ap.add_argument("--rtol", type=float, default=1e-4)
    ap.add_argument("--grid", default=None, help="film grid n_phi x n_z (default: the model's, 121x21)")
    ap.add_argument("--only", choices=("old", "new"), default=None, help="run one of the two paths only")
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
    ws0 = system.S[7].copy()
    paths = [("old", DIRECT_FILM_TOL), ("new", DIRECT_FILM_TOL_FAR)]
    res = {name: run(system, y0, ws0, duration, a.rtol, far, name) for name, far in paths if a.only in (None, name)}
    rev = 2 * math.pi / w
    print(f"tc-ffrb, direct Reynolds films {model.bearings[0].inner.grid[0]}x{model.bearings[0].inner.grid[1]}, "
          f"{a.speed:g} rpm constant ({model.operation.drive} drive), {a.revolutions:g} revolutions = {duration * 1e3:.1f} ms, "
          f"rtol {a.rtol:g}; steady start (incl. compile) {t_init:.1f} s")
    print(f"  old: every film call to {DIRECT_FILM_TOL:g};  new: calls away from the reference to {DIRECT_FILM_TOL_FAR:g}, "
          f"the Jacobian's near calls to {DIRECT_FILM_TOL:g}")
    names = list(res)

    def row(label, fn):
        print(f"  {label:<30s}" + "".join(f"{fn(res[k]):>24s}" for k in names))

    row("", lambda r: next(k for k in names if res[k] is r))
    row("wall time (s)", lambda r: f"{r['wall']:.1f}" + ("" if r["stats"]["complete"] else " INCOMPLETE"))
    row("process CPU time (s)", lambda r: f"{r['cpu']:.1f}")
    row("steps / rejected", lambda r: f"{r['stats']['steps']} / {r['stats']['rejected']}")
    row("rhs evaluations / Jacobians", lambda r: f"{r['stats']['rhs_evaluations']} / {r['stats']['jacobians']}")
    row("time per step (ms)", lambda r: f"{1e3 * r['wall'] / max(r['stats']['steps'], 1):.2f}")
    row("film calls / memo hits", lambda r: f"{r['counts'][0]} / {r['counts'][2]}")
    row("solves far / near / scaled", lambda r: f"{r['counts'][0] - r['counts'][2] - r['counts'][3] - r['counts'][6]} / "
        f"{r['counts'][3]} / {r['counts'][6]}")
    row("sweeps per far / near solve", lambda r: f"{(r['counts'][1] - r['counts'][4]) / max(r['counts'][0] - r['counts'][2] - r['counts'][3] - r['counts'][6], 1):.1f} / "
        f"{r['counts'][4] / max(r['counts'][3], 1):.1f}")
    row("reference refinements", lambda r: f"{r['counts'][5]}")
    row("one solve + one sweep (us)", lambda r: f"{r['per_solve'] * 1e6:.1f} + {r['per_sweep'] * 1e6:.2f}")
    row("time in film solves (est., s)", lambda r: f"{(r['counts'][0] - r['counts'][2] - r['counts'][6] + r['counts'][5]) * r['per_solve'] + r['counts'][1] * r['per_sweep']:.1f}")
    if a.revolutions < 360:
        def extrapolated(r):
            first_t, first_wall = r["chunks"][0]
            later = r["chunks"][1:]
            per_rev = (sum(c for _, c in later) / ((r["chunks"][-1][0] - first_t) / rev)) if later else first_wall / (first_t / rev)
            return f"{first_wall + per_rev * (360 - first_t / rev):.1f}"
        row("360 revolutions, extrap. (s)", extrapolated)
    if all("ratios" in r for r in res.values()):
        row("ring speed ratios", lambda r: ", ".join(f"{q:.5f}" for q in r["ratios"]))
        row("strongest sub-synchronous (Hz)", lambda r: f"{r['f_sub']:.1f}")
        row("nose p2p, 2nd half (um)", lambda r: f"{r['p2p'] * 1e6:.3f}")


if __name__ == "__main__":
    main()
