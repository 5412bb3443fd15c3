"""Where the time of `turbobearing runup` goes, as a whole process (warm numba cache).

    python benchmarks/bench_cli.py [--model tc-ffrb] [--duration S] [--baseline-src DIR] [--repeat N]

Runs the command as a user does (a fresh interpreter per run, results file written), after one warm-up
run that fills the numba cache, and prints per run: the whole process, the imports with cached compiled
code loaded (a bare ``import`` of the simulation modules plus one tiny simulation), and the integration
itself (``wall_s`` of the run statistics); the rest is assembly, the steady-state start, sampling and
writing the results. ``--baseline-src DIR`` runs the same with the package imported from DIR (before/after
in one command). ``--duration`` shortens the run-up with the model's acceleration (the end speed scales).
Absolute seconds depend on the machine's load: read the ratios.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

WARM = ("import time; t=time.perf_counter(); "
        "from turbobearing.model.loader import load_model; from turbobearing.system.assembly import AssembledSystem; "
        "from turbobearing.system.simulate import simulate; from turbobearing.speed_profile import SpeedProfile; "
        "m=load_model({model!r}); s=AssembledSystem(m, profile=SpeedProfile.constant(m.operation.speed_end, 1.0)); "
        "simulate(s, 1e-5); print(time.perf_counter()-t)")


def runup_args(model, duration):
    if duration is None:
        return []
    from turbobearing.model.loader import load_model
    from turbobearing.units import RPM

    op = load_model(model).operation
    end = op.speed_start + (op.speed_end - op.speed_start) / op.duration * duration
    return ["--duration", str(duration), "--to", f"{end / RPM:.6g}"]


def one(src, model, extra):
    env = dict(os.environ)
    if src:
        env["PYTHONPATH"] = os.path.abspath(src)
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        out = subprocess.run([sys.executable, "-m", "turbobearing", "runup", model, "--out", d, "--json", *extra],
                             env=env, cwd="/", capture_output=True, text=True)
        whole = time.perf_counter() - t0
        size = os.path.getsize(os.path.join(d, "results.h5")) / 1e6 if out.returncode == 0 else float("nan")
    if out.returncode != 0:
        return {"error": out.stderr.strip().splitlines()[-1] if out.stderr.strip() else f"exit {out.returncode}"}
    st = json.loads(out.stdout.strip().splitlines()[-1])
    imp = subprocess.run([sys.executable, "-c", WARM.format(model=model)], env=env, cwd="/", capture_output=True, text=True)
    return {"whole_s": whole, "integration_s": st["wall_s"], "imports_and_load_s": float(imp.stdout.strip() or "nan"),
            "rest_s": whole - st["wall_s"], "steps": st["steps"], "file_MB": size}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", default="tc-ffrb")
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--baseline-src", default=None)
    ap.add_argument("--repeat", type=int, default=1)
    a = ap.parse_args()
    extra = runup_args(a.model, a.duration)
    print(f"turbobearing runup {a.model} {' '.join(extra)}; load {os.getloadavg()[0]:.1f}")
    for label, src in (("this tree", None), ("baseline", a.baseline_src)):
        if label == "baseline" and not src:
            continue
        one(src, a.model, extra)  # warm-up: compile or load every kernel
        for _ in range(a.repeat):
            r = one(src, a.model, extra)
            print(f"  {label:10s} " + ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in r.items()))


if __name__ == "__main__":
    main()
