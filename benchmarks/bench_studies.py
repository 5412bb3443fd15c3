"""Studies on Dask: parallel efficiency of a sweep, cost per Monte Carlo case, seed 003's study projected.

    python benchmarks/bench_studies.py efficiency [--cases 10] [--duration 0.4] [--workers 2]
    python benchmarks/bench_studies.py cost [--simulated 0.004] [--speed 130000]

``efficiency``: the same constant-speed sweep of tc-ffrb (short-bearing films, 60 ... 150 krpm) run
serially in this process (after one warm-up case) and on a local Dask cluster, side by side; prints
both wall times, the speed-up of the case phase (first submit to last result) and of the whole call
(cluster start and worker imports included), and the load average before and after. Then the machine's
own ceiling without Dask: the same cases split over ``--workers`` plain processes started together
(each warmed first, then released at once), so a loss that is not Dask's shows as the same speed-up.

``cost``: one tc-ffrb-grooved case at ``--speed`` simulated for ``--simulated`` s and twice that (after a warm-up)
with direct Reynolds inner films on 121 x 21 and 61 x 11 (outer films: the combined database), and
one tc-ffrb case with the fast films (database, short; they do not model axial grooves); prints the wall time per simulated
second (the difference of the two runs), the fixed cost per case and the projection of seed 003's whole Monte Carlo study (60 samples x 2 speeds, 0.05 s
settling + 0.15 s steady record per case) on N workers.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import shutil
import tempfile
import time
from pathlib import Path

from turbobearing.model.loader import read_model_text
from turbobearing.studies import sweep
from turbobearing.studies.case import Case, Operation


def load():
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def efficiency(a):
    speeds = [60000.0 + k * 90000.0 / max(a.cases - 1, 1) for k in range(a.cases)]
    tmp = Path(tempfile.mkdtemp())
    quiet = lambda s: None  # noqa: E731
    print(f"{a.cases} cases of tc-ffrb (short films), {a.duration} s each; before: {load()}")
    sweep("tc-ffrb", [speeds[0]], tmp / "warm", duration=0.01, workers=0, figures=False, say=quiet)  # compile / load
    t0 = time.perf_counter()
    sweep("tc-ffrb", speeds, tmp / "serial", duration=a.duration, workers=0, figures=False, say=quiet)
    serial = time.perf_counter() - t0
    marks = []

    def say(s):
        marks.append((time.perf_counter(), s))

    t0 = time.perf_counter()
    sweep("tc-ffrb", speeds, tmp / "dask", duration=a.duration, workers=a.workers, figures=False, say=say)
    total = time.perf_counter() - t0
    start = next(t for t, s in marks if s.startswith("numba cache warm"))
    end = max(t for t, s in marks if s.startswith("["))
    cases = end - start
    print(f"serial: {serial:.1f} s; dask, {a.workers} workers: {total:.1f} s in all, {cases:.1f} s from first submit "
          f"to last result; speed-up {serial / cases:.2f}x (cases), {serial / total:.2f}x (whole call); {load()}", flush=True)
    ctx = multiprocessing.get_context("spawn")
    with ctx.Manager() as manager, ctx.Pool(a.workers) as pool:
        start = manager.Barrier(a.workers)  # perf_counter is the system's monotonic clock: spans compare
        spans = pool.starmap(_plain_share, [(speeds[i::a.workers], str(tmp / f"plain{i}"), a.duration, start)
                                            for i in range(a.workers)])
    plain = max(e for _, e, _ in spans) - min(b for b, _, _ in spans)
    alone = ", ".join(f"{e - b:.1f} s for {n}" for b, e, n in spans)
    print(f"{a.workers} plain processes at once: {plain:.1f} s ({alone} cases); speed-up {serial / plain:.2f}x; "
          f"after: {load()}")
    shutil.rmtree(tmp, ignore_errors=True)


def _plain_share(speeds, out, duration, start):
    """One plain process's share of the sweep, timed from the moment every process is warm."""
    quiet = lambda s: None  # noqa: E731
    sweep("tc-ffrb", [speeds[0]], Path(out) / "warm", duration=0.01, workers=0, figures=False, say=quiet)
    start.wait()
    t0 = time.perf_counter()
    sweep("tc-ffrb", speeds, Path(out) / "cases", duration=duration, workers=0, figures=False, say=quiet)
    return t0, time.perf_counter(), len(speeds)


def _one(text, speed, simulated, film=None):
    from turbobearing.system.run import run_to_file

    system = Case("bench", text, Operation(speed, simulated), film=film).system()
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        _, stats = run_to_file(system, d, progress=False)
        return time.perf_counter() - t0, stats


def cost(a):
    """Wall time of runs of T and 2T: the difference is the cost of T simulated seconds, the rest the
    fixed cost of a case (steady operating point of the films, set-up)."""
    text, _ = read_model_text("tc-ffrb-grooved")
    plain, _ = read_model_text("tc-ffrb")
    variants = [("grooved, direct Reynolds inner 121x21, database outer", text, None),
                ("grooved, direct Reynolds inner 61x11, database outer", text.replace("grid = [121, 21]", "grid = [61, 11]"), None),
                ("tc-ffrb (no grooves), database films", plain, "database"),
                ("tc-ffrb (no grooves), short films", plain, "short")]
    if a.only:
        variants = [v for v in variants if a.only in v[0]]
    case_s = 0.05 + 0.15
    T = a.simulated
    print(f"at {a.speed:.0f} rpm, runs of {T} s and {2 * T} s; before: {load()}")
    print("| films | wall per simulated s | fixed per case | seed 003 case (0.2 s) | whole study, 120 cases, on N = 1 / 2 / 16 / 120 workers |")
    print("|---|---|---|---|---|")
    for name, t, film in variants:
        _one(t, a.speed, 2e-4, film)  # warm-up: compiles or loads the kernels
        w1, _ = _one(t, a.speed, T, film)
        w2, stats = _one(t, a.speed, 2 * T, film)
        per = max(w2 - w1, 0.0) / T
        fixed = max(w1 - per * T, 0.0)
        one = fixed + per * case_s
        proj = [120 * one / n / 3600 for n in (1, 2, 16)] + [one / 3600]
        print(f"| {name} | {per:.0f} s ({stats['steps'] / (2 * T):.0f} steps per simulated s) | {fixed:.1f} s | {one / 60:.1f} min | "
              + " / ".join(f"{h:.2f} h" for h in proj) + " |", flush=True)
    print(f"after: {load()}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("part", choices=("efficiency", "cost"))
    ap.add_argument("--cases", type=int, default=10)
    ap.add_argument("--duration", type=float, default=0.4)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--simulated", type=float, default=0.004)
    ap.add_argument("--speed", type=float, default=130000.0)
    ap.add_argument("--only", default=None, help="run the variants whose name contains this")
    a = ap.parse_args()
    efficiency(a) if a.part == "efficiency" else cost(a)


if __name__ == "__main__":
    main()
