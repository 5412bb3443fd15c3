"""Co-simulation against the monolithic model: error per coupling and communication step, cost per step.

    python benchmarks/bench_cosim.py [--fmus DIR] [--speed RPM] [--duration S] [--runup S] [--system-runup S]
                                     [--runup-accuracy S] [--runup-steps H,...] [--reference-tolerance S]
                                     [--methods M,...] [--steps H,...]

1. Constant speed (default 20 krpm, 20 ms): for each coupling of ``--methods`` ('' skips) and
   communication step, the largest deviation of the compressor-nose displacement from the monolithic
   reference (relative to the largest |x_ref|), the ring speed deviation and the dominant frequency of
   the nose motion; a run whose component refuses a step (journal outside the clearance) is unstable.
2. ``--runup S`` (0 skips): the default run-up's first S s, the default coupling (interface, 5 µs) through
   FMI and in process and TurbochargerSystem.fmu, against the monolithic run measured here: wall and CPU
   time, ratios, where the microseconds of a communication step go. ``--fmi-calls S``: the
   interface coupling through FMI at 5 us, the master's direct library calls against FMPy's wrapper
   methods (the baseline), alternating in one process.
3. ``--runup-accuracy S``: the first S s of the default run-up co-simulated with the interface coupling
   (in process) against the monolithic run at rtol 1e-6: nose peak-to-peak, ring speed and the strongest
   sub-synchronous frequency per 50 ms window, wall-time ratio.
4. ``--reference-tolerance S``: the same windows for the monolithic run at rtol 1e-4 and 1e-5 against
   1e-6 (how well the reference itself is converged).
5. ``--system-runup S`` (0 skips): the whole default run-up with TurbochargerSystem.fmu (the monolithic model as one FMU) stepped by the
   master through FMI at 100 µs, against the monolithic run: wall-time ratio and nose p2p per 0.1 s.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(HERE))

from turbobearing.cosim.run import cosimulate, operation_values  # noqa: E402
from turbobearing.cosim.slaves import CosimError  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402
from turbobearing.system.assembly import AssembledSystem  # noqa: E402
from turbobearing.system.simulate import simulate  # noqa: E402

NOSE = "outputs/compressor_nose/x"
RING = "bearings/turbine/ring.speed"
EPS = "bearings/turbine/inner.eps"


def peak_frequency(t, x):
    """Dominant frequency of x (mean removed, second half), Hann window, parabolic peak refinement."""
    sel = t >= 0.5 * t[-1]
    x = x[sel] - x[sel].mean()
    dt = t[1] - t[0]
    n = 1 << 16
    X = np.abs(np.fft.rfft(x * np.hanning(x.size), n))
    k = int(np.argmax(X[1:-1])) + 1
    a, b, c = np.log(X[k - 1:k + 2] + 1e-300)
    return (k + 0.5 * (a - c) / (a - 2 * b + c)) / (n * dt)


def compare(rec, ref):
    x = rec[NOSE]
    xr = np.interp(rec.time, ref.time, ref[NOSE])
    w = rec[RING]
    wr = np.interp(rec.time, ref.time, ref[RING])
    return {"nose_err": float(np.max(np.abs(x - xr)) / np.max(np.abs(xr))),
            "ring_err": float(np.max(np.abs(w - wr)) / np.max(np.abs(wr))),
            "f": peak_frequency(rec.time, x), "f_ref": peak_frequency(rec.time, xr),
            "eps_end": float(rec[EPS][-1] / np.interp(rec.time[-1], ref.time, ref[EPS]) - 1)}


def reference(model, rpm, duration, rtol=1e-6):
    w = rpm * math.pi / 30
    prof = dataclasses.replace(model.operation, speed_start=w, speed_end=w, duration=1.0)
    return simulate(AssembledSystem(model, prof), duration, rtol=rtol, sample_rate=200e3)


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmus", default=None)
    ap.add_argument("--speed", type=float, default=20000.0)
    ap.add_argument("--duration", type=float, default=0.02)
    ap.add_argument("--runup", type=float, default=0.08, help="run-up duration for the timing (s)")
    ap.add_argument("--fmi-calls", type=float, default=0.0,
                    help="run-up duration (s) for the FMI-call timing at 5 us: direct calls against FMPy's wrappers (0: skip)")
    ap.add_argument("--steps", default="2.5e-6,5e-6,1e-5,2e-5,4e-5")
    ap.add_argument("--methods", default="jacobi,gauss-seidel,implicit,interface", help="couplings of part 1 ('': skip)")
    ap.add_argument("--runup-accuracy", type=float, default=0.0,
                    help="run-up duration (s) co-simulated with the interface coupling against the monolithic run (0: skip)")
    ap.add_argument("--runup-steps", default="2e-5,4e-5", help="communication steps of --runup-accuracy")
    ap.add_argument("--reference-tolerance", type=float, default=0.0,
                    help="run-up duration (s) of the monolithic runs at rtol 1e-4 and 1e-5 against 1e-6 (0: skip)")
    ap.add_argument("--system-runup", type=float, default=5.0,
                    help="run-up duration (s) for TurbochargerSystem.fmu against the monolithic model (0: skip)")
    a = ap.parse_args(argv)
    model = load_model("tc-ffrb")
    fmus = a.fmus
    if fmus is None:
        from turbobearing.fmu.build import build_all
        fmus = tempfile.mkdtemp(prefix="tbfmu_bench_")
        build_all(fmus, check=False)
    methods = [m for m in a.methods.split(",") if m]
    if methods:
        step_accuracy(model, fmus, a.speed, a.duration, methods, [float(h) for h in a.steps.split(",")])
    if a.runup > 0:
        run_up_timing(model, fmus, a.runup)
    if a.fmi_calls > 0:
        fmi_call_timing(model, fmus, a.fmi_calls)
    if a.runup_accuracy > 0:
        runup_accuracy(model, fmus, a.runup_accuracy, [float(h) for h in a.runup_steps.split(",")])
    if a.reference_tolerance > 0:
        reference_tolerance(model, a.reference_tolerance)
    if a.system_runup > 0:
        system_fmu_runup(model, fmus, a.system_runup, 1e-4)


def step_accuracy(model, fmus, rpm, duration, methods, steps):
    """Error of each coupling and communication step against the monolithic run at constant speed."""
    ref = reference(model, rpm, duration)
    op = operation_values(rpm, rpm, 1.0)
    print(f"## accuracy at {rpm:.0f} rpm, {duration * 1e3:.0f} ms (in process; reference rosw rtol 1e-6)")
    print("| coupling | step (s) | nose max err | ring speed max err | f nose (Hz) | f ref (Hz) | turbine inner eps at the end | us/step |")
    print("|---|---|---|---|---|---|---|---|")
    for method in methods:
        for h in steps:
            try:
                rec = cosimulate(model, fmus, duration, h, method, op, inprocess=True)
                c = compare(rec, ref)
                print(f"| {method} | {h:g} | {c['nose_err']:.3%} | {c['ring_err']:.2e} | {c['f']:.1f} | {c['f_ref']:.1f} | "
                      f"{c['eps_end']:+.2%} | {rec.stats['us_per_step']:.0f} |", flush=True)
            except CosimError as e:
                print(f"| {method} | {h:g} | unstable: {str(e).splitlines()[-1].strip()[:90]} | | | | | |", flush=True)


class _FmpyWrapperSlave:
    """The baseline of the per-step FMI calls: through FMPy's wrapper methods (``FMU2Slave.fmi2GetReal``
    etc.: a dictionary lookup, a logger test and a status check raising an exception per call), as the
    master made them before it called the library's functions directly."""

    @staticmethod
    def make():
        import ctypes

        from fmpy.fmi1 import FMICallException
        from fmpy.fmi2 import fmi2ValueReference

        from turbobearing.cosim.slaves import FmuSlave

        class Slave(FmuSlave):
            def reader(self, vrs, buf):
                return self._wrapped(self.f.fmi2GetReal, vrs, buf)

            def writer(self, vrs, buf):
                return self._wrapped(self.f.fmi2SetReal, vrs, buf)

            def _wrapped(self, fn, vrs, buf):
                n = len(vrs)
                arr = (fmi2ValueReference * n)(*vrs)
                ptr = buf.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
                comp = self.f.component
                return lambda: fn(comp, arr, n, ptr)

            def do_step(self, t, h):
                self.time = t
                try:
                    self.f.fmi2DoStep(self._comp, t, h, 1)
                except FMICallException as e:
                    self._failed("doStep", e.status)
        return Slave


def fmi_call_timing(model, fmus, duration, h=5e-6, repeats=3):
    """The run-up's first ``duration`` s, interface coupling through FMI at ``h``: us per communication
    step with the master's direct library calls against FMPy's wrapper methods, alternating in one
    process, the order alternating (best of ``repeats``; the machine is shared: see the load printed)."""
    import os

    from turbobearing.cosim import master as M

    direct = M.FmuSlave
    wrapped = _FmpyWrapperSlave.make()
    cosimulate(model, fmus, 2 * h * 20, h, "interface", None, record_every=10)  # compile / load
    best = {"FMPy wrappers": np.inf, "direct calls": np.inf}
    parts = {}
    variants = [("FMPy wrappers", wrapped), ("direct calls", direct)]
    for k in range(repeats):
        # the order alternates: on a shared machine the second run of a pair was measured up to 25 % off
        for label, cls in (variants if k % 2 else variants[::-1]):
            M.FmuSlave = cls
            try:
                s = cosimulate(model, fmus, duration, h, "interface", None, record_every=10).stats
            finally:
                M.FmuSlave = direct
            if s["us_per_step"] < best[label]:
                best[label] = s["us_per_step"]
                parts[label] = ", ".join(f"{k[3:]} {v:.0f}" for k, v in s.items() if k.startswith("us_") and k != "us_per_step")
    print(f"\n## FMI calls per communication step: interface coupling through FMI, h = {h:g} s, run-up first {duration:g} s "
          f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores)")
    for label, us in best.items():
        print(f"{label}: {us:.1f} us/step ({parts[label]})")
    print(f"ratio direct / wrappers: {best['direct calls'] / best['FMPy wrappers']:.3f}")


def run_up_timing(model, fmus, duration, step=5e-6):
    """Cost of the default co-simulated run-up's first ``duration`` s against the monolithic run (the one
    of bench_system.py, thrust bearing included) in this process: wall and CPU time, ratios, µs per
    communication step and where they go; the interface coupling at ``step`` through FMI and in process,
    TurbochargerSystem.fmu at 100 µs. CPU time is the steadier figure on a shared machine."""
    import os

    sysm = AssembledSystem(model)
    simulate(sysm, 0.002)  # warm
    cosimulate(model, fmus, 40 * step, step, "interface", None, record_every=10)  # load the FMUs' code
    w0, c0 = time.perf_counter(), time.process_time()
    mono = simulate(sysm, duration)
    t_mono, c_mono = time.perf_counter() - w0, time.process_time() - c0
    print(f"\n## run-up 20 krpm -> (5 s programme), first {duration:g} s (load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores)")
    print(f"monolithic: {t_mono:.2f} s wall, {c_mono:.2f} s CPU, {mono.stats['steps']} steps, "
          f"{1e6 * c_mono / max(mono.stats['steps'], 1):.0f} us CPU/step")
    print("| run | wall (s) | CPU (s) | ratio to monolithic (wall / CPU) | us per communication step (wall; CPU) | "
          "where it goes (wall us/step) | 5 s run-up at this rate |")
    print("|---|---|---|---|---|---|---|")
    runs = ((f"interface {step * 1e6:g} us, FMI", dict(step=step, inprocess=False)),
            (f"interface {step * 1e6:g} us, in process", dict(step=step, inprocess=True)),
            ("TurbochargerSystem.fmu 100 us, FMI", dict(step=1e-4, inprocess=False, whole=True)))
    for label, kw in runs:
        c0 = time.process_time()
        rec = cosimulate(model, fmus, duration, kw.pop("step"), "interface", None, record_every=10, **kw)
        cpu = time.process_time() - c0 - rec.stats["init_s"]  # the start's CPU is about its wall time
        s = rec.stats
        n = max(s["communication_steps"], 1)
        parts = ", ".join(f"{k[3:]} {v:.0f}" for k, v in s.items() if k.startswith("us_") and k != "us_per_step")
        print(f"| {label} | {s['wall_s']:.2f} | {cpu:.2f} | {s['wall_s'] / t_mono:.2f}x / {cpu / c_mono:.2f}x | "
              f"{s['us_per_step']:.0f}; {1e6 * cpu / n:.0f} | {parts} | {s['wall_s'] * 5.0 / duration:.0f} s |", flush=True)


def window_deviations(a, b):
    """(p2p, ring speed, sub-synchronous frequency) relative deviations of window metrics a from b."""
    (pc, rc, fc), (pm, rm, fm) = a, b
    m = min(pc.size, pm.size)
    both = np.isfinite(fc[:m]) & np.isfinite(fm[:m])
    return (np.abs(pc[:m] / pm[:m] - 1), np.abs(rc[:m] / rm[:m] - 1), np.abs(fc[:m][both] / fm[:m][both] - 1))


def reference_tolerance(model, duration):
    runs = {rtol: window_metrics(simulate(AssembledSystem(model), duration, rtol=rtol, sample_rate=50e3))
            for rtol in (1e-4, 1e-5, 1e-6)}
    print(f"\n## monolithic run-up, first {duration:g} s: rtol against 1e-6, per 50 ms window (median / largest)")
    print("| rtol | nose p2p | ring speed | strongest sub-synchronous frequency | worst p2p windows (s) |")
    print("|---|---|---|---|---|")
    for rtol in (1e-4, 1e-5):
        dp, dr, df = window_deviations(runs[rtol], runs[1e-6])
        worst = ", ".join(f"{(i + 0.5) * 0.05:.3f}" for i in np.argsort(dp)[-3:])
        print(f"| {rtol:g} | {np.median(dp):.2%} / {dp.max():.1%} | {np.median(dr):.1e} / {dr.max():.1e} | "
              f"{np.median(df):.2%} / {df.max():.2%} | {worst} |", flush=True)


def window_metrics(rec, window=0.05):
    """Per window of the run-up: nose p2p (m), mean turbine ring speed (rad/s), strongest sub-synchronous
    frequency of the nose (Hz, NaN where none)."""
    from turbobearing.post.subsync import subsynchronous

    t = rec.time
    x, y = rec["outputs/compressor_nose/x"], rec["outputs/compressor_nose/y"]
    k = window_index(t, window)
    p2p = window_p2p(k, x, y)
    ring = np.array([rec[RING][k == i].mean() for i in range(p2p.size)])
    sub = subsynchronous(t, rec["rotor/angle"], rec["rotor/speed"], x, y, duration=window, overlap=0.0)
    f = np.abs(sub.peak_frequency_hz[:, 0])
    m = min(p2p.size, f.size)
    return p2p[:m], ring[:m], f[:m]


def window_index(t, window):
    """Window number of each sample (the sample at the end of the last window belongs to it)."""
    k = np.floor(t / window).astype(int)
    k[-1] = k[-2]
    return k


def window_p2p(k, x, y):
    """Orbit peak-to-peak per window (``window_index``): 2·hypot of the half ranges of x and y."""
    return np.array([2 * np.hypot(np.ptp(x[k == i]) / 2, np.ptp(y[k == i]) / 2) for i in range(k.max() + 1)])


def runup_accuracy(model, fmus, duration, steps):
    sysm = AssembledSystem(model)
    simulate(sysm, 0.002)  # warm
    t0 = time.perf_counter()
    simulate(sysm, duration, sample_rate=50e3)  # the wall-time baseline: the default tolerance
    t_mono = time.perf_counter() - t0
    pm, rm, fm = window_metrics(simulate(sysm, duration, rtol=1e-6, sample_rate=50e3))
    print(f"\n## run-up, first {duration:g} s, interface coupling in process against the monolithic run at rtol 1e-6 "
          f"(ratio: to the monolithic run at its default tolerance, {t_mono:.1f} s); deviations per 50 ms window: "
          "median / largest")
    print("| step | wall (s) | ratio | nose p2p | ring speed | strongest sub-synchronous frequency |")
    print("|---|---|---|---|---|---|")
    for h in steps:
        rec = cosimulate(model, fmus, duration, h, "interface", None, inprocess=True, record_every=max(1, int(round(2e-5 / h))))
        dp, dr, df = window_deviations(window_metrics(rec), (pm, rm, fm))
        m = dp.size
        s = rec.stats
        print(f"| {h * 1e6:g} us | {s['wall_s']:.1f} | {s['wall_s'] / t_mono:.1f}x | {np.median(dp):.2%} / {dp.max():.2%} | "
              f"{np.median(dr):.1e} / {dr.max():.1e} | {np.median(df):.2%} / {df.max():.2%} ({df.size} of {m} windows) |",
              flush=True)


def system_fmu_runup(model, fmus, duration, step):
    """The default run-up's first ``duration`` s: the monolithic model against TurbochargerSystem.fmu (the
    same model as one FMU) stepped through FMI by the master; wall times and the nose p2p per 0.1 s."""
    from turbobearing.cosim.master import Master
    from turbobearing.cosim.system import System

    sysm = AssembledSystem(model)
    simulate(sysm, 0.002)  # warm
    t0 = time.perf_counter()
    mono = simulate(sysm, duration)
    t_mono = time.perf_counter() - t0
    s = System(name="tc", step=step, method="jacobi")
    s.add_component("tc", Path(fmus) / "TurbochargerSystem.fmu")
    with Master(s) as m:
        m.initialize(stop_time=duration)
        t0 = time.perf_counter()
        t, data = m.run(duration, ["tc.compressor_nose.x", "tc.compressor_nose.y"])
        t_co = time.perf_counter() - t0
    ref = np.column_stack([np.interp(t, mono.time, mono[f"outputs/compressor_nose/{q}"]) for q in "xy"])
    k = window_index(t, 0.1)
    a, b = window_p2p(k, data[:, 0], data[:, 1]), window_p2p(k, ref[:, 0], ref[:, 1])
    print(f"\n## TurbochargerSystem.fmu through FMI, {step * 1e6:.0f} us steps, run-up first {duration:g} s")
    print(f"monolithic {t_mono:.2f} s, system FMU {t_co:.2f} s: ratio {t_co / t_mono:.2f}x, "
          f"{1e6 * t_co / (duration / step):.0f} us per communication step")
    print(f"nose p2p per 0.1 s (both sampled at the communication points): max {a.max() * 1e6:.1f} vs "
          f"{b.max() * 1e6:.1f} um, median window deviation {np.median(np.abs(a - b) / b):.2%}")


if __name__ == "__main__":
    main()
