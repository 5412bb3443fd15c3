"""Film benchmarks (not a test): warm direct solve, database look-up, default table build, compile time.

    python benchmarks/bench_film.py [--skip-build] [--combined] [--compile]

Targets: warm 121x21 solve <= 1 ms (Reynolds and mass-conserving), database look-up with force assembly
in numba <= 1 us, default tables <= 60 s on 2 cores.  Timing: the best of three rounds of
time.perf_counter around many repetitions (the machine is shared); compilation is excluded by a first
call (and numba's on-disk cache).  The mass-conserving (JFO) films are timed on the old path (natural-order
sweep, relaxation factor capped at 1.7) and today's (zebra row order, optimal factor) side by side.  A JFO film needs a supply: the plain JFO film of
earlier versions of this benchmark had none and was empty (fully cavitated, zero force), so the JFO
lines time fed films.  ``--compile``: first use of the film kernels in a fresh numba cache (a
subprocess), i.e. what a new install compiles before its first direct-film run.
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

from turbobearing.film import outputs as o  # noqa: E402
from turbobearing.film.database import build_database, database_film, default_eps, pack_database  # noqa: E402
from turbobearing.film.database_combined import build_combined, combined_film, pack_combined  # noqa: E402
from turbobearing.film.direct import F_OMEGA_P, pack_reynolds, reynolds_film  # noqa: E402
from turbobearing.film.reynolds import optimal_omega  # noqa: E402
from turbobearing.film.geometry import AxialGroove, FilmGeometry, Grid, SupplyHole  # noqa: E402
from turbobearing.film.short import pack_short, short_film  # noqa: E402

D, L, C, MU = 0.0085, 0.0074, 15e-6, 0.006  # turbocharger inner film (seed 003 Table 2 scale)


def orbit_state(k, n_per_rev, eps=0.55, w=2 * math.pi * 1500.0):
    """A whirling journal (half-speed whirl with a wobble) sampled n_per_rev times per whirl period."""
    wh = 0.45 * w
    t = k * 2 * math.pi / (wh * n_per_rev)
    r = eps * C * (1 + 0.2 * math.sin(3 * wh * t))
    rd = eps * C * 0.2 * 3 * wh * math.cos(3 * wh * t)
    a = wh * t
    ex, ey = r * math.cos(a), r * math.sin(a)
    vex = rd * math.cos(a) - r * wh * math.sin(a)
    vey = rd * math.sin(a) + r * wh * math.cos(a)
    return ex, ey, vex, vey, w, 0.3 * w


def bench_direct(cavitation, geometry, label, steps=400, n_per_rev=200, omega=None, solver="ordered"):
    prm, ws = pack_reynolds(geometry, Grid(121, 21), cavitation=cavitation, tol=1e-6, omega=omega, solver=solver)
    out = np.zeros(o.N_OUT)
    for k in range(20):  # compile / cold start / settle
        reynolds_film(*orbit_state(k, n_per_rev), D, L, C, MU, 3e5, prm, ws, out)
    best = np.inf
    for r in range(3):
        t0 = time.perf_counter()
        iters = 0
        for k in range(20 + r * steps, 20 + (r + 1) * steps):
            reynolds_film(*orbit_state(k, n_per_rev), D, L, C, MU, 3e5, prm, ws, out)
            iters += out[o.N_ITER]
        best = min(best, (time.perf_counter() - t0) / steps)
    print(f"  direct 121x21 {label:<44s} {best * 1e3:7.3f} ms per warm solve  ({iters / steps:.0f} sweeps, "
          f"omega {prm[0][F_OMEGA_P]:.3f}, |F| {math.hypot(out[o.FX], out[o.FY]):.1f} N, {n_per_rev} steps per whirl period)")
    return best


def bench_compile():
    """Seconds to import the package and make the first direct-film calls (tuple and flat kernels, both
    cavitation models, a floating-ring bearing with direct films) in a fresh numba cache."""
    import subprocess
    import tempfile

    code = (
        "import time; t0 = time.perf_counter()\n"
        "import numpy as np, math\n"
        "from turbobearing.film import outputs as o\n"
        "from turbobearing.film.direct import pack_reynolds, reynolds_film\n"
        "from turbobearing.film.direct_flat import pack_reynolds_flat, reynolds_film_flat\n"
        "from turbobearing.film.geometry import FilmGeometry, Grid\n"
        "t1 = time.perf_counter(); out = np.zeros(o.N_OUT); geo = FilmGeometry(D=0.0085, L=0.0074, c=15e-6)\n"
        "for cav in ('reynolds', 'jfo'):\n"
        "    prm, ws = pack_reynolds(geo, Grid(61, 11), cavitation=cav); reynolds_film(3e-6, 0.0, 0.0, 0.0, 1e4, 3e3, 0.0085, 0.0074, 15e-6, 0.006, 3e5, prm, ws, out)\n"
        "t2 = time.perf_counter()\n"
        "prm, ws = pack_reynolds_flat(geo, Grid(61, 11)); reynolds_film_flat(3e-6, 0.0, 0.0, 0.0, 1e4, 3e3, 0.0085, 0.0074, 15e-6, 0.006, 3e5, prm, ws, out)\n"
        "t3 = time.perf_counter()\n"
        "print(f'{t1 - t0:.1f} {t2 - t1:.1f} {t3 - t2:.1f}')\n"
    )
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, TURBOBEARING_CACHE=tmp)
        env.pop("NUMBA_CACHE_DIR", None)
        t0 = time.perf_counter()
        res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
        total = time.perf_counter() - t0
    t_imp, t_tuple, t_flat = (float(v) for v in res.stdout.split())
    print(f"  fresh cache: import {t_imp:.1f} s, first tuple-kernel calls (Reynolds + JFO) {t_tuple:.1f} s, "
          f"first flat-kernel call {t_flat:.1f} s; process {total:.1f} s")


@njit(cache=True)
def _lookup_loop(kernel, prm, n, out):
    acc = 0.0
    ws = np.empty(0)
    for k in range(n):
        e = 0.05 + 0.9 * ((k * 0.6180339887) % 1.0)
        a = 6.283185307 * ((k * 0.414213562) % 1.0)
        kernel(e * 15e-6 * math.cos(a), e * 15e-6 * math.sin(a), 1e-3 * math.sin(a), 2e-3, 9000.0, 2000.0,
               0.0085, 0.0074, 15e-6, 0.006, 3e5, prm, ws, out)
        acc += out[0]
    return acc


def bench_lookup(kernel, prm, label, n=2_000_000):
    out = np.zeros(o.N_OUT)
    _lookup_loop(kernel, prm, 10, out)
    t0 = time.perf_counter()
    _lookup_loop(kernel, prm, n, out)
    dt = (time.perf_counter() - t0) / n
    print(f"  {label:<49s} {dt * 1e9:7.0f} ns per call (inside numba, all outputs)")
    return dt


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skip-build", action="store_true", help="skip the table-build timing")
    ap.add_argument("--combined", action="store_true", help="also time the default combined tables")
    ap.add_argument("--compile", action="store_true", help="time the film kernels' first use in a fresh numba cache")
    args = ap.parse_args(argv)
    print(f"film benchmarks ({os.cpu_count()} cpus, load average {os.getloadavg()[0]:.1f})")
    if args.compile:
        print("compile")
        bench_compile()
    plain = FilmGeometry(D=D, L=L, c=C)
    grooved = FilmGeometry(D=D, L=L, c=C, axial_grooves=tuple(
        AxialGroove(angle=k * math.pi / 3, arc=math.radians(24), depth=8e-6) for k in range(6)),
        holes=(SupplyHole(angle=0.0, z=0.0, diameter=1.5e-3, surface="outer"),))
    holed = FilmGeometry(D=D, L=L, c=C, holes=tuple(SupplyHole(angle=k * math.pi / 2, z=0.0, diameter=1.2e-3, surface="outer")
                                                    for k in range(4)))
    bench_direct("reynolds", plain, "Reynolds, plain")
    bench_direct("reynolds", grooved, "Reynolds, 6 grooves + feed hole")
    old_omega = min(optimal_omega(121, 21, L / D), 1.7)
    for geo, name in ((holed, "4 feed holes"), (grooved, "6 grooves + feed hole")):
        bench_direct("jfo", geo, f"JFO (quasi-steady), {name}, old", omega=old_omega, solver="natural")
        bench_direct("jfo", geo, f"JFO (quasi-steady), {name}, new")
    print("look-ups")
    bench_lookup(short_film, pack_short(), "short bearing (closed form)")
    small = build_database((0.6, 0.8, 0.9, 1.0), default_eps(41), Grid(61, 11), tol=1e-7)
    bench_lookup(database_film, pack_database(small, 0.87), "split database, 41 eps")
    comb = build_combined((0.6, 0.8, 0.9, 1.0), default_eps(41), None, Grid(41, 9), tol=1e-7)
    bench_lookup(combined_film, pack_combined(comb, 0.87), "combined database, 41 eps x 37 beta")
    if not args.skip_build:
        print("default table build (2 threads)")
        t0 = time.perf_counter()
        db = build_database(workers=2)
        print(f"  split tables, {len(db['ld'])} B/D x {len(db['eps'])} eps, grid {db['meta']['grid']}: "
              f"{time.perf_counter() - t0:.1f} s")
        if args.combined:
            t0 = time.perf_counter()
            db = build_combined(workers=2)
            print(f"  combined tables, {len(db['ld'])} B/D x {len(db['eps'])} eps x {len(db['beta'])} beta, grid "
                  f"{db['meta']['grid']}: {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
