"""Seed 003's qualitative findings on tc-ffrb with grooved rings, run as turbobearing studies.

    python benchmarks/study_seed003.py --out /tmp/seed003 [--grid 61,11] [--settle 0.03] [--record 0.03]
                                       [--speeds 60000,100000,130000,150000] [--samples 10] [--workers 2]

1. Sweep of both layouts (seed 003's mass-produced bearing: no grooves; modified: 4 axial grooves in
   each ring bore, tc-ffrb-grooved) over ``--speeds``: sub1 and sub2 at the compressor nose.
2. Monte Carlo at 130 krpm (and ``--mc-speeds``) over groove depth uniform(2, 16) um and arc
   uniform(10, 40) deg (seed 003's ranges): Pearson's r of depth against sub2, eccentricities, power loss.

Inner films: direct Reynolds on ``--grid`` (seed 003: 121 x 21), the only film model with grooves;
outer films: the combined database (no grooves). Prints markdown tables for docs/studies.md and the
wall times. Each part resumes in its directory under ``--out``.
"""

from __future__ import annotations

import argparse
import re
import time
from pathlib import Path

import numpy as np

from turbobearing.model.loader import read_model_text
from turbobearing.post.correlation import pearson
from turbobearing.studies import montecarlo, sweep


def layouts(grid: str) -> dict[str, str]:
    """Model texts of the two layouts on the inner-film grid ``grid`` ("61,11")."""
    text, _ = read_model_text("tc-ffrb-grooved")
    text = text.replace("grid = [121, 21]", f"grid = [{grid}]")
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
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--skip-sweep", action="store_true")
    ap.add_argument("--skip-mc", action="store_true")
    a = ap.parse_args()
    out = Path(a.out)
    models = layouts(a.grid)
    run = dict(duration=a.record, settle=a.settle, workers=a.workers)
    speeds = [float(s) for s in a.speeds.split(",")]
    if not a.skip_sweep:
        t0 = time.perf_counter()
        tables = {k: sweep(m, speeds, out / f"sweep-{k}", **run) for k, m in models.items()}
        wall = time.perf_counter() - t0
        print(f"\nsweep: {2 * len(speeds)} cases in {wall:.0f} s wall\n")
        print("| speed (krpm) | layout | sub1 at nose (µm) | sub1 (× shaft) | sub2 at nose (µm) | sub2 (× shaft) | nose p2p (µm) | power loss turbine (W) |")
        print("|---|---|---|---|---|---|---|---|")
        for s in speeds:
            for k, df in tables.items():
                r = df[(df.speed_rpm == s)]
                if r.empty or r.status.iloc[0] != "completed":
                    print(f"| {s / 1e3:.0f} | {k} | failed: {r.reason.iloc[0] if not r.empty else 'lost'} |")
                    continue
                t = r[r.bearing == "turbine"].iloc[0]
                print(f"| {s / 1e3:.0f} | {k} | {fmt(t.sub1_um)} | {fmt(t.sub1_ratio, '{:.3f}')} | {fmt(t.sub2_um)} | "
                      f"{fmt(t.sub2_ratio, '{:.3f}')} | {fmt(t.p2p_um)} | {fmt(t.power_loss_W)} |")
    if not a.skip_mc:
        t0 = time.perf_counter()
        df = montecarlo(models["grooved"], a.samples, a.seed,
                        ["inner.axial_groove.depth_um=uniform(2,16)", "inner.axial_groove.arc_deg=uniform(10,40)"],
                        [float(s) for s in a.mc_speeds.split(",")], out / "montecarlo", **run)
        wall = time.perf_counter() - t0
        n = df.case.nunique()
        print(f"\nmontecarlo: {n} cases in {wall:.0f} s wall; failed: {(df.drop_duplicates('case').status != 'completed').sum()}\n")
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


if __name__ == "__main__":
    main()
