"""Co-simulate a model file's rotor-bearing system and keep the results in the monolithic layout."""

from __future__ import annotations

import time
from pathlib import Path

from turbobearing.cosim.master import Master
from turbobearing.cosim.model_system import SYSTEM_FMU, record_map, system_for_model
from turbobearing.system.simulate import SimulationRecord
from turbobearing.units import RPM


def operation_values(from_rpm=None, to_rpm=None, duration=None) -> dict:
    """Rotor start values of a run-up from_rpm -> to_rpm in ``duration`` s (None keeps the model's)."""
    out = {}
    if from_rpm is not None:
        out["operation.from_rpm"] = float(from_rpm)
    if to_rpm is not None:
        out["operation.to_rpm"] = float(to_rpm)
    if duration is not None:
        out["operation.duration_s"] = float(duration)
    return out


def cosimulate(model, fmu_dir, duration, step=1e-5, method="interface", operation=None, inprocess=False,
               rollback=False, record_every=1, sink=None, whole=False) -> SimulationRecord:
    """Run the co-simulation; returns a SimulationRecord with the monolithic model's channels (data in
    memory unless ``sink(t, rows)`` takes the blocks) and the master's statistics. ``whole``: run
    TurbochargerSystem.fmu (the whole model as one FMU) instead of the rotor and bearing FMUs."""
    if whole:
        system, rmap = whole_system(model, fmu_dir, step, operation)
    else:
        system = system_for_model(model, fmu_dir, step, method, operation)
        rmap = record_map(model)
    channels = [(c, u) for c, u, _ in rmap]
    wall = time.perf_counter()
    with Master(system, inprocess=inprocess, rollback=rollback, profile=True) as m:
        m.initialize(stop_time=duration)
        t_init = time.perf_counter() - wall
        wall = time.perf_counter()
        t, data = m.run(duration, [s for _, _, s in rmap], every=record_every, sink=sink)
        wall = time.perf_counter() - wall
        prof = m.profile
        steps = max(prof["steps"], 1)
        stats = {"master": "turbobearing.cosim", "method": "whole" if whole else method, "step_s": step, "inprocess": inprocess,
                 "communication_steps": prof["steps"], "rejected": m.rejected, "wall_s": wall, "init_s": t_init,
                 "us_per_step": 1e6 * wall / steps, "us_exchange": 1e6 * prof["exchange"] / steps,
                 **{f"us_do_step.{n}": 1e6 * v / steps for n, v in prof["do_step"].items()},
                 "simulated_s": m.time, "complete": True}
    return SimulationRecord(channels, t, data, stats)


def whole_system(model, fmu_dir, step, operation=None):
    """TurbochargerSystem.fmu alone (component "tc", start values ``operation``) and its record map."""
    from turbobearing.cosim.system import System
    from turbobearing.cosim.turbocharger import output_name
    from turbobearing.system.assembly import AssembledSystem

    system = System(name=model.name, step=step, method="jacobi")
    system.add_component("tc", Path(fmu_dir) / SYSTEM_FMU, **dict(operation or {}))
    rmap = [(ch, u, f"tc.{output_name(ch)}") for ch, u in AssembledSystem(model, n_modes=None).channels()]
    return system, rmap


def default_run_speeds(model):
    p = model.operation
    return p.speed_start / RPM, p.speed_end / RPM, p.duration
