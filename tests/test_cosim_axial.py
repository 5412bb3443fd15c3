"""The decomposed co-simulation on the rotor's axial coordinate (tc-ffrb's thrust bearing) against the
monolithic model.

Reference: the monolithic model (rosw, rtol 1e-6) at 20 krpm with a host's thrust of +20 N on top of the
model's axial load from t = 0 (the rotor FMU's ``axial_load.force`` input; in the monolithic run the same
input of its axial-load kernel), from the same start: the collar leaves its equilibrium by ~6 µm towards
+z in a damped ~500 Hz transient (thrust film k_zz 2.2e6 N/m, c_zz 730 N s/m on the 0.219 kg rotor,
ζ ≈ 0.5). The co-simulation (rotor, two floating-ring and one thrust bearing FMU, in process) must give
the collar's position, the thrust bearing's force, friction torque and power loss, and the radial nose
orbit of the monolithic run.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pythonfmu")
pytest.importorskip("fmpy")
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

from turbobearing.cosim.run import cosimulate, operation_values  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402

RPM, T, EXTRA = 20000.0, 0.005, 20.0


@pytest.fixture(scope="module")
def reference():
    import dataclasses

    from turbobearing.bearings.axial_load import P_INPUT, AxialLoad
    from turbobearing.system.assembly import AssembledSystem
    from turbobearing.system.simulate import simulate

    model = load_model("tc-ffrb")
    w = RPM * math.pi / 30
    system = AssembledSystem(model, dataclasses.replace(model.operation, speed_start=w, speed_end=w, duration=1.0))
    y0 = system.initial_state()
    i = next(k for k, b in enumerate(system.bearings) if isinstance(b, AxialLoad))
    system.params_slice(i)[P_INPUT] = EXTRA
    return model, simulate(system, T, y0=y0, rtol=1e-6, sample_rate=200e3)


def _errors(rec, ref):
    from bench_cosim import compare

    later = rec.time > 0.0  # at t = 0 the rotor's outputs precede its first held input
    out = {"nose_err": compare(rec, ref)["nose_err"]}
    for name in ("journal.z", "force.z", "friction_torque", "power_loss", "plus_z.h_min"):
        ch = f"bearings/thrust/{name}"
        r = np.interp(rec.time, ref.time, ref[ch])
        scale = np.ptp(r) if name in ("journal.z", "plus_z.h_min") else np.max(np.abs(r))
        out[name] = float(np.max(np.abs(rec[ch] - r)[later]) / scale)
    return out


# bounds per method (measured at 5 µs): collar position and film (share of the travel), power loss and
# friction torque, axial force (share of its peak), radial nose orbit (share of its amplitude)
BOUNDS = {"interface": {"journal.z": 0.015, "plus_z.h_min": 0.015, "power_loss": 0.005, "friction_torque": 0.005,
                        "force.z": 0.01, "nose_err": 1e-3},
          "implicit": {"journal.z": 1e-4, "plus_z.h_min": 5e-4, "power_loss": 1e-3, "friction_torque": 1e-3,
                       "force.z": 0.01, "nose_err": 0.02}}


@pytest.mark.parametrize("method", ["interface", "implicit"])
def test_collar_and_thrust_bearing_follow_the_monolithic_run(fmus, reference, method):
    """Measured at 5 µs. Interface coupling (the master's default: lateral on the local journal models,
    axially the thrust bearing stepped first and its force linearised with k_zz, c_zz): collar position
    0.83 % of its travel, power loss and torque 0.20 %, force 0.70 % (the axial force is taken at the
    bearing's end-of-step kinematics: a first-order lag). Implicit (force at the step's start, then
    linearised): position 1.4e-5 of the travel, torque 3.8e-4; the bearing's own records (film 1.8e-4,
    force 0.70 %, the first step's record: the bearing extrapolated the collar at rest while it started to
    move) are at its end-of-step kinematics. The radial nose orbit:
    interface 1.4e-5, implicit (first order laterally) 1.03 % at this step (test_cosim_accuracy: < 1 % at
    1.25 µs)."""
    model, ref = reference
    op = operation_values(RPM, RPM, 1.0)
    op["axial_load.force"] = EXTRA
    rec = cosimulate(model, fmus, T, 5e-6, method, op, inprocess=True)
    assert [ch for ch, _ in rec.channels] == [ch for ch, _ in ref.channels]  # the monolithic layout
    z = ref["bearings/thrust/journal.z"]
    assert z[-1] - z[0] > 5e-6  # the thrust moved the collar: a dynamic comparison
    err = _errors(rec, ref)
    assert all(err[k] < b for k, b in BOUNDS[method].items()), err
    assert rec["bearings/axial_load/thrust"][-1] == pytest.approx(ref["bearings/axial_load/thrust"][-1], rel=1e-12)
