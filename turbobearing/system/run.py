"""A simulation run as the command line starts it: results file, progress line, clean interruption."""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import numpy as np

from turbobearing.results import ResultWriter
from turbobearing.system.assembly import AssembledSystem
from turbobearing.system.simulate import simulate
from turbobearing.units import RPM


class Progress:
    """One self-overwriting line on stderr: simulated time, speed, wall time (only on a terminal)."""

    def __init__(self, duration, stream=sys.stderr):
        self.duration = duration
        self.stream = stream
        self.tty = stream.isatty()
        self.t0 = time.perf_counter()
        self.last = 0.0

    def __call__(self, t, speed):
        now = time.perf_counter()
        if not self.tty or (now - self.last < 0.2 and t < self.duration):
            return
        self.last = now
        frac = min(t / self.duration, 1.0)
        bar = "#" * int(30 * frac)
        self.stream.write(f"\r  [{bar:30s}] t = {t:8.4f} s of {self.duration:g} s  {speed / RPM:8.0f} rpm  "
                          f"wall {now - self.t0:6.1f} s")
        self.stream.flush()

    def done(self):
        if self.tty:
            self.stream.write("\n")


class BlockSink:
    """Collects the simulation's record blocks (one per 20 ms chunk) and appends them to the results file
    in large blocks: HDF5 pays per dataset write. Writing tc-ffrb's 5 s run-up (200 001 samples of 178
    channels, gzip, 4096-sample chunks) took 1.96 s CPU in blocks of 16384 samples and 5.96 s in blocks of
    2560, which a 1 s flush interval gave on the loaded machine (78 appends, 15 % of the run's wall time).
    A block goes out when it holds ``samples`` records or ``seconds`` of wall time have passed, so a reader
    of the running file (SWMR) lags by at most about that, and the fixed cost of an append (~0.1 s on
    178 channels) stays a few per cent of the wall time of slow runs."""

    def __init__(self, writer, samples=16384, seconds=5.0):
        self.writer = writer
        self.samples = samples
        self.seconds = seconds
        self._t, self._d, self._n = [], [], 0
        self._last = time.perf_counter()

    def __call__(self, t, rows):
        self._t.append(t)
        self._d.append(rows)
        self._n += t.size
        if self._n >= self.samples or time.perf_counter() - self._last >= self.seconds:
            self.flush()

    def flush(self):
        if self._n:
            self.writer.append(np.concatenate(self._t), np.concatenate(self._d))
        self._t, self._d, self._n = [], [], 0
        self._last = time.perf_counter()


def run_to_file(system: AssembledSystem, out_dir, duration=None, integrator="rosw", rtol=1e-4, step=None,
                sample_rate=None, attrs=None, progress=True):
    """Simulate and write ``out_dir/results.h5``; returns (path, stats). A KeyboardInterrupt stops the
    run and leaves a readable partial file (``complete = False``)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "results.h5"
    duration = system.profile.duration if duration is None else duration
    run_attrs = {
        "model": system.model.name,
        "origin": system.model.origin,
        "integrator": integrator,
        "rtol": rtol,
        "film": system.film or "as in the model file",
        "profile": system.profile.kind,
        "speed_start_rpm": system.profile.speed_start / RPM,
        "speed_end_rpm": system.profile.speed_end / RPM,
        "duration_s": duration,
        "drive": system.profile.drive,
        "rotor_dof": system.n,
        "states": system.n_states,
    }
    run_attrs.update(attrs or {})
    prog = Progress(duration) if progress else None
    writer = ResultWriter(path, system.channels(), model_source=system.model.source, attrs=run_attrs)
    sink = BlockSink(writer)
    interrupted = False
    try:
        try:
            rec = simulate(system, duration, integrator=integrator, rtol=rtol, step=step, sample_rate=sample_rate,
                           sink=sink, progress=prog)
        finally:
            sink.flush()
        stats = {k: (v if not isinstance(v, float) or math.isfinite(v) else -1.0) for k, v in rec.stats.items()}
        writer.set_stats(stats)
        interrupted = not stats["complete"]
    except BaseException as exc:
        writer.close(complete=False, reason=type(exc).__name__)
        raise
    finally:
        if prog is not None:
            prog.done()
    writer.close(complete=not interrupted, reason="KeyboardInterrupt" if interrupted else None)
    return path, stats
