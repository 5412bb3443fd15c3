"""The FMUs: build, modelDescription (units, dependencies, state support), bad input, exact FMU state.

The FMUs come from the ``fmus`` fixture (tests/conftest.py: built once per code version). What a host
can do wrong, case by case, is in test_fmu_host_safety.py.
"""

from __future__ import annotations

import math
import zipfile
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]

pytest.importorskip("pythonfmu")
fmpy = pytest.importorskip("fmpy")


def _slave(path, name="b"):
    from fmpy.fmi2 import FMU2Slave
    md = fmpy.read_model_description(str(path))
    f = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(path)), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    msgs = []
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, defaultCallbacks
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda e, i, s, c, m: msgs.append(m.decode()))
    cb.allocateMemory = defaultCallbacks.allocateMemory
    cb.freeMemory = defaultCallbacks.freeMemory
    f.instantiate(callbacks=cb, loggingOn=True)
    f._keep = cb
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return f, vr, msgs, md


def test_fmus_validate_and_describe_themselves(fmus):
    from fmpy.validation import validate_fmu
    for name in ("FloatingRingBearing", "BeamRotor"):
        path = fmus / f"{name}.fmu"
        assert validate_fmu(str(path)) == []
        md = fmpy.read_model_description(str(path))
        assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
        with zipfile.ZipFile(path) as z:
            names = z.namelist()
            assert "resources/model.toml" in names
            # the vendored package and the slave module carry the code tag: unique per code version
            assert any(n.startswith("resources/tbv_") for n in names)
            assert z.read("resources/slavemodule.txt").decode().startswith(f"tb_{name.lower()}_")
        v = {x.name: x for x in md.modelVariables}
        assert all(x.initial == "calculated" for x in md.modelVariables if x.causality == "output")
        deps = {u.variable.name: [d.name for d in u.dependencies] for u in md.outputs}
        if name == "FloatingRingBearing":
            assert v["inner.clearance_um"].unit == "um" and float(v["inner.clearance_um"].start) == 15.0
            assert v["supply_temperature_C"].unit == "degC"
            assert set(deps["force.x"]) == {"journal.x", "journal.y", "journal.vx", "journal.vy", "shaft.speed",
                                            "housing.x", "housing.y", "housing.vx", "housing.vy"}
            for n in ("stiffness.xy", "damping.yy", "ring.speed", "inner.eps", "inner.h_min", "inner.p_max",
                      "inner.temperature", "power_loss", "oil_flow", "housing_force.y", "friction_torque"):
                assert n in v
        else:
            assert deps["compressor_nose.x"] == [] and deps["turbine.journal.x"] == []
            assert float(v["body[0].mass_kg"].start) == 0.142
            assert "turbine.stiffness.xx" in v and "compressor.force.y" in v


def _init_bearing(fmus):
    f, vr, msgs, md = _slave(fmus / "FloatingRingBearing.fmu")
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.exitInitializationMode()
    return f, vr, msgs


JOURNAL = [0.0, 0.0]  # the journal at the bearing's steady start (filled by _journal_start)


@pytest.fixture(scope="module", autouse=True)
def _journal_start(steady_journal):
    JOURNAL[:] = steady_journal()


def _set_kin(f, vr, dx=0.0, dy=0.0, speed=20000 * math.pi / 30):
    """The journal ``dx``, ``dy`` from its steady start, at rest, at ``speed``."""
    f.setReal([vr[n] for n in ("journal.x", "journal.y", "journal.vx", "journal.vy", "shaft.speed")],
              [JOURNAL[0] + dx, JOURNAL[1] + dy, 0.0, 0.0, speed])


def test_bearing_fmu_bad_inputs_give_discard_naming_the_variable(fmus):
    import sys

    from fmpy.fmi1 import FMICallException
    f, vr, msgs = _init_bearing(fmus)
    # the FMU runs on the installed turbobearing, whose code it carries (the same code tag; the build
    # itself instantiated the vendored copy): one numba compilation for the test process and the FMU
    shim = next(m for n, m in sys.modules.items() if n.startswith("tb_floatingringbearing_tc_ffrb_"))
    assert shim.FloatingRingBearing.__module__ == "fmu_src.floating_ring"
    f.setReal([vr["journal.y"]], [-5e-6])
    with pytest.raises(FMICallException) as e:  # journal.x, vx, vy, shaft.speed never set
        f.doStep(0.0, 1e-5)
    assert e.value.status == 3 and "required input journal.x was never set" in msgs[-1]
    _set_kin(f, vr)
    f.doStep(0.0, 1e-5)  # the host survived and the FMU steps once the inputs are there
    f.setReal([vr["housing.vx"]], [float("nan")])
    with pytest.raises(FMICallException):
        f.doStep(1e-5, 1e-5)
    assert "input housing.vx = nan is not finite" in msgs[-1]
    f.setReal([vr["housing.vx"]], [0.0])
    f.setReal([vr["journal.x"]], [math.inf])
    with pytest.raises(FMICallException):
        f.doStep(1e-5, 1e-5)
    assert "journal.x = inf is not finite" in msgs[-1]
    _set_kin(f, vr, dx=60e-6)  # far outside the 15 µm inner clearance
    with pytest.raises(FMICallException):
        f.doStep(1e-5, 1e-5)
    assert "journal.x" in msgs[-1] and "outside the inner clearance" in msgs[-1]
    _set_kin(f, vr)
    for h in (0.0, -1e-5):
        with pytest.raises(FMICallException):
            f.doStep(1e-5, h)
        assert "step size" in msgs[-1] and "must be a positive" in msgs[-1]
    f.doStep(1e-5, 1e-5)
    assert all(math.isfinite(x) for x in f.getReal([vr["force.x"], vr["force.y"], vr["ring.speed"]]))
    f.terminate()
    f.freeInstance()


def test_bearing_parameter_out_of_range_is_an_error_of_the_initialisation(fmus):
    from fmpy.fmi1 import FMICallException
    f, vr, msgs, md = _slave(fmus / "FloatingRingBearing.fmu")
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.setReal([vr["inner.clearance_um"]], [-3.0])
    with pytest.raises(FMICallException) as e:
        f.exitInitializationMode()
    assert e.value.status == 3 and "clearance_um" in msgs[-1] and "-3" in msgs[-1]
    _set_kin(f, vr)
    with pytest.raises(FMICallException) as e:
        f.doStep(0.0, 1e-5)
    assert e.value.status == 3 and "not initialised" in msgs[-1]


def test_fmu_state_rollback_and_serialisation_are_exact(fmus):
    f, vr, msgs = _init_bearing(fmus)
    h = 1e-5
    _set_kin(f, vr)
    outs = [vr[n] for n in ("force.x", "force.y", "ring.speed", "inner.temperature", "stiffness.xy")]
    for k in range(20):
        _set_kin(f, vr, dy=1e-7 * math.sin(k))
        f.doStep(k * h, h)
    state = f.getFMUstate()
    blob = f.serializeFMUstate(state)

    def run():
        rows = []
        for k in range(20, 30):
            _set_kin(f, vr, dy=1e-7 * math.sin(k))
            f.doStep(k * h, h)
            rows.append(f.getReal(outs))
        return np.array(rows)
    a = run()
    f.setFMUstate(state)
    b = run()
    f.setFMUstate(f.deSerializeFMUstate(blob))
    c = run()
    assert np.array_equal(a, b) and np.array_equal(a, c)
    assert not np.allclose(a[0], a[-1])  # the steps did something
    f.freeFMUstate(state)
    f.terminate()
    f.freeInstance()


@pytest.mark.parametrize("name, model", [("FloatingRingBearing", "tc-ffrb"), ("BeamRotor", "tc-ffrb"),
                                         ("BallBearingSFD", "tc-ball"), ("ThrustBearing", "tc-ffrb")])
def test_fmu_readme_lists_the_variables_as_built(name, model):
    # the table is generated (turbobearing fmu build --variables NAME --model MODEL); a variable added
    # without it fails here
    from turbobearing.fmu.build import variable_table
    readme = (REPO / "docs" / "fmus.md").read_text(encoding="utf-8")
    assert variable_table(name, model) in readme
