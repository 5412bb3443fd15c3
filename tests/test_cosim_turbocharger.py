"""The turbocharger system FMU: the monolithic model as one co-simulation block with housing inputs.

References: the monolithic run itself (housings at rest, the same integrator and tolerance; the only
difference is that the communication points cut the steps), and a rigid displacement of both housings,
which the rotor must follow (bearing forces depend on the journal relative to its housing).
"""

from __future__ import annotations

import dataclasses
import math
import sys

import numpy as np
import pytest

pytest.importorskip("pythonfmu")
fmpy = pytest.importorskip("fmpy")

from turbobearing.cosim.master import Master  # noqa: E402
from turbobearing.cosim.system import System  # noqa: E402
from turbobearing.cosim.turbocharger import TurbochargerComponent  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402
from turbobearing.system.assembly import AssembledSystem  # noqa: E402
from turbobearing.system.simulate import simulate  # noqa: E402

RPM, H, T = 30000.0, 1e-4, 0.01
RECORD = ["tc.compressor_nose.x", "tc.compressor_nose.y", "tc.turbine.ring.speed", "tc.turbine.housing_force.y"]
CHANNELS = ["outputs/compressor_nose/x", "outputs/compressor_nose/y", "bearings/turbine/ring.speed",
            "bearings/turbine/housing_force.y"]


def one_block(fmus):
    s = System(name="tc", step=H, method="jacobi")
    s.add_component("tc", fmus / "TurbochargerSystem.fmu", **{"operation.from_rpm": RPM, "operation.to_rpm": RPM})
    return s


def test_system_fmu_validates_and_equals_the_monolithic_run(fmus):
    from fmpy.validation import validate_fmu

    path = fmus / "TurbochargerSystem.fmu"
    assert validate_fmu(str(path)) == []
    names = {v.name for v in fmpy.read_model_description(str(path)).modelVariables}
    assert {"turbine.housing.x", "compressor.housing.vy", "turbine.inner.clearance_um", "turbine.housing_force.x",
            "compressor.ring.speed", "shaft.speed", "operation.from_rpm"} <= names
    model = load_model("tc-ffrb")
    w = RPM * math.pi / 30
    ref = simulate(AssembledSystem(model, dataclasses.replace(model.operation, speed_start=w, speed_end=w)), T,
                   rtol=1e-4, sample_rate=1 / H)
    runs = []
    for inprocess in (False, True):
        with Master(one_block(fmus), inprocess=inprocess) as m:
            t, data = m.run(T, RECORD)
        runs.append(data)
    assert np.allclose(runs[0], runs[1], rtol=1e-12, atol=0.0)  # FMI and in process: the same code
    for j, ch in enumerate(CHANNELS):
        r = np.interp(t, ref.time, ref[ch])
        # measured 1.4e-4 for the nose (the steps are cut at the communication points), 3e-8 ring speed
        assert np.abs(runs[0][:, j] - r).max() < 1e-3 * np.abs(r).max(), ch


def test_displaced_housings_carry_the_rotor_with_them():
    """Housing displacement inputs move the rotor with them. tc-ffrb's fed outer films (0.5 MPa) whirl at
    30 krpm, so its journals never settle about the new housing centre (measured over the last 20 ms:
    3.6 / 8.1 µm of 10); with the supply pressure off the films cavitate, the rings settle in ~40 ms
    (measured 10.10 / 10.23 µm) and the test sees the coupling rather than the whirl."""
    import tomllib

    from turbobearing.cosim.toml_write import dumps
    from turbobearing.model.loader import read_model_text
    from turbobearing.studies.overrides import apply

    text = dumps(apply(tomllib.loads(read_model_text("tc-ffrb")[0]),
                       {"turbine.supply_pressure_MPa": 0.0, "compressor.supply_pressure_MPa": 0.0}))

    def run(dx):
        c = TurbochargerComponent(text)
        c.set([c.vr("operation.from_rpm"), c.vr("operation.to_rpm")], [RPM, RPM])
        c.initialize(0.0)
        c.set([c.vr("turbine.housing.x"), c.vr("compressor.housing.x")], [dx, dx])
        out = []
        for k in range(400):  # 40 ms
            c.step(k * H, H)
            out.append(c.get([c.vr("turbine.journal.x"), c.vr("compressor.journal.x"),
                              c.vr("turbine.housing_force.y"), c.vr("compressor.housing_force.y")]))
        return np.array(out)[200:].mean(axis=0)  # the last 20 ms

    still, moved = run(0.0), run(10e-6)
    shift = moved[:2] - still[:2]
    assert np.allclose(shift, 10e-6, rtol=0.05), shift
    # the rotor's weight still rests on the housings
    assert np.allclose(moved[2:], still[2:], rtol=0.02, atol=0.02)


def test_cosim_command_runs_the_system_fmu_into_a_results_file(tmp_path, fmus):
    import subprocess

    from turbobearing.results import Results

    out = tmp_path / "cw"
    r = subprocess.run([sys.executable, "-m", "turbobearing", "cosim", "tc-ffrb", "--whole", "--fmus", str(fmus),
                        "--step", "1e-4", "--duration", "0.005", "--from", str(RPM), "--to", str(RPM), "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "TurbochargerSystem.fmu" in r.stdout
    model = load_model("tc-ffrb")
    w = RPM * math.pi / 30
    ref = simulate(AssembledSystem(model, dataclasses.replace(model.operation, speed_start=w, speed_end=w)), 0.005,
                   rtol=1e-4, sample_rate=1 / H)
    with Results(out / "results.h5") as res:
        assert res.complete and [c for c, _ in ref.channels] == list(res.channels)
        x = res.channel("outputs/compressor_nose/x")
        xr = np.interp(res.time, ref.time, ref["outputs/compressor_nose/x"])
        assert np.abs(x - xr).max() < 1e-3 * np.abs(xr).max()
