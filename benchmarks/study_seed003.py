"""Seed 003's qualitative findings on tc-ffrb with grooved rings, run as turbobearing studies.

    python benchmarks/study_seed003.py --out /tmp/seed003 [--grid 61,11] [--settle 0.03] [--record 0.03]
                                       [--speeds 60000,100000,130000,150000] [--samples 10] [--workers 2]

1. Sweep of both layouts (seed 003's mass-produced bearing: no grooves; modified: 4 axial grooves in
   each ring bore, tc-ffrb-grooved) over ``--speeds``: sub1 and sub2 at the compressor nose.
2. Monte Carlo at 130 krpm (and ``--mc-speeds``) over groove depth uniform(2, 16) um and arc
   uniform(10, 40) deg (seed 003's ranges): Pearson's r of depth against sub2, eccentricities, power loss.

Inner films: direct Reynolds on ``--grid`` (seed 003: 121 x 21), the only film model with grooves;
outer films: the combined database (no grooves). Film temperatures held at seed 003's Table 3 values,
interpolated in speed (one study per speed); all studies share one local cluster and run at once. Prints markdown tables for docs/studies.md and the
wall times. Each part resumes in its directory under ``--out``.
"""

from __future__ import annotations

import argparse
import os
import re
import threading
import time
from pathlib import Path

import numpy as np

from turbobearing.model.loader import read_model_text
from turbobearing.post.correlation import pearson
from turbobearing.studies import montecarlo, sweep


# seed 003 Table 3: film temperatures (degC) at 50 and 150 krpm, (inner, outer); shaft and housing as in tc-ffrb
TABLE3 = {"turbine": ((114.0, 105.0), (128.0, 108.0)), "compressor": ((105.0, 90.0), (115.0, 95.0))}


def film_temperatures(speed_rpm: float) -> dict[str, tuple[float, float]]:
    """Table 3 interpolated linearly in speed."""
    w = (speed_rpm - 50000.0) / 100000.0
    return {b: tuple(lo + w * (hi - lo) for lo, hi in zip(*t)) for b, t in TABLE3.items()}


def layouts(grid: str, speed_rpm: float) -> dict[str, str]:
    """Model texts of the two layouts on the inner-film grid ``grid`` ("61,11"), film temperatures held
    at seed 003's Table 3 values for ``speed_rpm`` (seed 003 prescribes them from CFD)."""
    text, _ = read_model_text("tc-ffrb-grooved")
    text = text.replace("grid = [121, 21]", f"grid = [{grid}]")
    temps = film_temperatures(speed_rpm)
    for bearing, housing in (("turbine", "160.0"), ("compressor", "120.0")):
        ti, to = temps[bearing]
        text = text.replace(f"housing_C = {housing}\n", f"housing_C = {housing}\ninner_film_C = {ti:.2f}\nouter_film_C = {to:.2f}\n", 1)
    plain = re.sub(r"\[\[bearing\.inner\.axial_groove\]\][^\n]*\n(?:[a-z_]+ = [^\n]*\n)+", "", text)
    plain = plain.replace('name = "tc-ffrb-grooved"', 'name = "tc-ffrb-plain-reynolds"')
    return {"plain": plain, "grooved": text}


def fmt(v, f="{:.3g}"):
    return "-" if v is None or not np.isfinite(v) else f.format(v)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", required=True)
    ap.add_argument("--grid", default="61,11")
    ap.add_argument("--settle", type=float, default=0.03)
    ap.add_argument("--record", type=float, default=0.03)
    ap.add_argument("--speeds", default="60000,100000,130000,150000")
    ap.add_argument("--mc-speeds", default="130000")
    ap.add_argument("--samples", type=int, default=10)
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--sampling", choices=("random", "lhs"), default="lhs")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--skip-sweep", action="store_true")
    ap.add_argument("--skip-mc", action="store_true")
    a = ap.parse_args()
    out = Path(a.out)
    from distributed import LocalCluster

    # one cluster for all three studies, run at the same time: no worker waits for a study's last case
    cluster = LocalCluster(n_workers=a.workers or os.cpu_count(), threads_per_worker=1, dashboard_address=":0")
    run = dict(duration=a.record, settle=a.settle, scheduler=cluster.scheduler_address)
    speeds = [float(s) for s in a.speeds.split(",")]
    jobs, walls = {}, {}

    def job(name, fn, *args, **kw):
        t0 = time.perf_counter()
        jobs[name] = fn(*args, say=lambda s: print(f"{name}: {s}", flush=True), **kw)
        walls[name] = time.perf_counter() - t0

    threads = []
    if not a.skip_mc:  # first: its cases are the longest
        for sp in [float(s) for s in a.mc_speeds.split(",")]:
            threads.append(threading.Thread(target=job, args=(f"mc-{sp:06.0f}", montecarlo, layouts(a.grid, sp)["grooved"], a.samples,
                           a.seed, ["inner.axial_groove.depth_um=uniform(2,16)", "inner.axial_groove.arc_deg=uniform(10,40)"],
                           [sp], out / f"montecarlo-{sp:06.0f}rpm"), kwargs=dict(sampling=a.sampling, **run)))
    if not a.skip_sweep:  # one study per speed: the film temperatures depend on it
        for sp in speeds:
            for k, m in layouts(a.grid, sp).items():
                threads.append(threading.Thread(target=job, args=(f"{k}-{sp:06.0f}", sweep, m, [sp], out / f"sweep-{k}-{sp:06.0f}rpm"), kwargs=run))
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    cluster.close()
    print(f"\nall studies: {time.perf_counter() - t0:.0f} s wall on {a.workers or os.cpu_count()} workers; "
          + ", ".join(f"{k} {v:.0f} s" for k, v in walls.items()))
    if not a.skip_sweep:
        print("\n| speed (krpm) | layout | sub1 at nose (µm) | sub1 (× shaft) | sub2 at nose (µm) | sub2 (× shaft) | nose p2p (µm) | max ε inner turbine / compressor | power loss turbine + compressor (W) |")
        print("|---|---|---|---|---|---|---|---|---|")
        for s in speeds:
            for k in ("plain", "grooved"):
                df = jobs[f"{k}-{s:06.0f}"]
                r = df[(df.speed_rpm == s)]
                if r.empty or r.status.iloc[0] != "completed":
                    print(f"| {s / 1e3:.0f} | {k} | failed: {r.reason.iloc[0] if not r.empty else 'lost'} |")
                    continue
                t, c = r[r.bearing == "turbine"].iloc[0], r[r.bearing == "compressor"].iloc[0]
                print(f"| {s / 1e3:.0f} | {k} | {fmt(t.sub1_um)} | {fmt(t.sub1_ratio, '{:.3f}')} | {fmt(t.sub2_um)} | "
                      f"{fmt(t.sub2_ratio, '{:.3f}')} | {fmt(t.p2p_um)} | {fmt(t.max_eps_inner, '{:.2f}')} / {fmt(c.max_eps_inner, '{:.2f}')} | "
                      f"{fmt(t.power_loss_W + c.power_loss_W)} |")
    if not a.skip_mc:
        import pandas as pd

        df = pd.concat([v for k, v in jobs.items() if k.startswith("mc-")])
        print(f"\nmontecarlo: {df.case.nunique()} cases; failed: {(df.drop_duplicates('case').status != 'completed').sum()}\n")
        outputs = ("journal_sub2_um", "journal_sub2_hz", "sub2_um", "max_eps_inner", "max_eps_outer", "power_loss_W", "ring_speed_ratio")
        print("| speed (krpm) | bearing | n | " + " | ".join(f"r(depth, {o})" for o in outputs) + " | r(arc, power_loss_W) |")
        print("|---|---|---|" + "---|" * (len(outputs) + 1))
        ok = df[df.status == "completed"]
        for s in sorted(ok.speed_rpm.unique()):
            for b in ("turbine", "compressor"):
                d = ok[(ok.speed_rpm == s) & (ok.bearing == b)]
                x = d["inner.axial_groove.depth_um"].to_numpy(float)
                rs = [fmt(pearson(x, d[o].to_numpy(float)), "{:.2f}") for o in outputs]
                ra = fmt(pearson(d["inner.axial_groove.arc_deg"].to_numpy(float), d["power_loss_W"].to_numpy(float)), "{:.2f}")
                print(f"| {s / 1e3:.0f} | {b} | {len(d)} | " + " | ".join(rs) + f" | {ra} |")
        cols = ["case", "inner.axial_groove.depth_um", "inner.axial_groove.arc_deg", "bearing", "journal_sub2_um", "sub2_um",
                "max_eps_inner", "max_eps_outer", "power_loss_W", "status"]
        print(df[[c for c in cols if c in df]].to_string())


if __name__ == "__main__":
    main()
