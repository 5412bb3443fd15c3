"""True metadata (issue 11, Build 3): what the modelDescription says is what the FMU does.

* Output dependencies are measured: every input is perturbed without a step, and every output that
  changes must declare that input (the declarations the builder writes into ModelStructure come from the
  components, so the components in process are perturbed, and their declarations compared with the
  built FMU's). The test also checks the declarations are not empty where the physics feeds through.
* Outputs are ``initial="calculated"`` (no start values the FMU does not return) and listed in
  InitialUnknowns; ``fmpy validate`` stays clean (test_fmu_build).
* min/max on every range-checked parameter, from the loader's own checks; nominal on µm-scale lengths.
* Descriptions say something; the bearing FMU's texts name no bearing of the model.
* modelName/modelIdentifier/description name the embedded model, and two FMUs of the same class built from
  different model files run side by side in one host.
* ``documentation/index.html`` lists every variable; ``documentation/requirements.json`` says what the
  importing machine needs.
"""

from __future__ import annotations

import json
import math
import zipfile

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")

from turbobearing.cosim.bearing import FloatingRingComponent  # noqa: E402
from turbobearing.cosim.rotor import RotorComponent  # noqa: E402
from turbobearing.model.loader import read_model_text  # noqa: E402

W = 20000 * math.pi / 30
SCALE = {"m": 1e-7, "m/s": 1e-4, "rad/s": 10.0, "N": 1.0, "N/m": 1e4, "N.s/m": 10.0, "N.m": 1e-3}


def _measured(c, skip=()):
    """{output: inputs whose perturbation (no step) changed it}; inputs named with a prefix in ``skip`` are
    not perturbed."""
    outs = [i for i, v in enumerate(c.vars) if v.causality == "output"]
    ins = [i for i, v in enumerate(c.vars) if v.causality == "input" and not v.name.startswith(tuple(skip))]
    base = np.array(c.get(outs))
    found = {c.vars[o].name: set() for o in outs}
    for i in ins:
        v0 = c.v[i]
        d = 1e-3 * abs(v0) if v0 != 0.0 else SCALE.get(c.vars[i].unit, 1e-3)
        c.set([i], [v0 + d])
        now = np.array(c.get(outs))
        c.set([i], [v0])
        for o, a, b in zip(outs, base, now):
            if a != b:
                found[c.vars[o].name].add(c.vars[i].name)
    return found


@pytest.fixture(scope="module")
def source():
    return read_model_text("tc-ffrb")[0]


def _declared_in(fmu):
    md = fmpy.read_model_description(str(fmu))
    return {u.variable.name: {d.name for d in u.dependencies} for u in md.outputs}


def test_bearing_dependencies_are_measured_and_declared(source, fmus, steady_journal):
    c = FloatingRingComponent(source)
    c.initialize(0.0)
    x, y = steady_journal()
    kin = {"journal.x": x + 1e-6, "journal.y": y - 1e-6, "journal.vx": 1e-3, "journal.vy": -2e-3, "shaft.speed": W,
           "housing.x": 1e-7, "housing.y": -1e-7, "housing.vx": 1e-4, "housing.vy": 1e-4}
    c.set([c.vr(n) for n in kin], list(kin.values()))
    for k in range(3):
        c.step(k * 1e-5, 1e-5)
    c.set([c.vr(n) for n in kin], list(kin.values()))
    measured = _measured(c)
    declared = _declared_in(fmus / "FloatingRingBearing.fmu")
    assert declared == {v.name: set(v.depends_on) for v in c.vars if v.causality == "output"}
    for out, ins in measured.items():
        assert ins <= declared[out], (out, ins - declared[out])
    # what feeds through: the inner film's force on the journal kinematics, the outer film's on the housing's
    # (the ring between them is a state), nothing on the interface signals
    assert measured["force.x"] >= {"journal.x", "journal.y", "journal.vx", "journal.vy", "shaft.speed"}
    assert measured["housing_force.x"] >= {"housing.x", "housing.y", "housing.vx", "housing.vy"}
    assert not any(n.startswith("interface.") for ins in measured.values() for n in ins)
    # force_mean: before the first step it is the force at the inputs
    fresh = FloatingRingComponent(source)
    fresh.initialize(0.0)
    fresh.set([fresh.vr(n) for n in kin], list(kin.values()))
    assert _measured(fresh)["force_mean.x"] >= {"journal.x", "shaft.speed"}


def test_ball_bearing_axial_dependencies_are_measured_and_declared(fmus_tc_ball, steady_journal):
    """The ball bearing on the rotor's axial coordinate: its axial force and k_zz, c_zz feed through from
    journal.z (the balls' contact angles), and every measured dependency is declared."""
    from turbobearing.cosim.bearing import BallSFDComponent

    c = BallSFDComponent(read_model_text("tc-ball")[0])
    c.initialize(0.0)
    w = 30000 * math.pi / 30
    x, y = steady_journal("tc-ball", 0, 30000.0)
    kin = {"journal.x": x, "journal.y": y, "journal.vx": 1e-4, "journal.vy": -1e-4, "shaft.speed": w,
           "journal.z": 2e-6, "journal.vz": 1e-4, "housing.z": 1e-7, "housing.vz": 1e-5}
    c.set([c.vr(n) for n in kin], list(kin.values()))
    for k in range(3):
        c.step(k * 1e-5, 1e-5)
    c.set([c.vr(n) for n in kin], list(kin.values()))
    # the interface signals are not perturbed: without a step they reach nothing, but every evaluation of
    # the ball equilibria starts from the one before (warm start), so any perturbation and its undoing
    # move the outputs in their last digits
    measured = _measured(c, skip=("interface.",))
    declared = _declared_in(fmus_tc_ball / "BallBearingSFD.fmu")
    assert declared == {v.name: set(v.depends_on) for v in c.vars if v.causality == "output"}
    for out, ins in measured.items():
        assert ins <= declared[out], (out, ins - declared[out])
    assert measured["force.z"] >= {"journal.z", "housing.z", "journal.x"}
    assert measured["stiffness.zz"] >= {"journal.z"}


def test_rotor_dependencies_are_measured_and_declared(source, fmus):
    c = RotorComponent(source)
    c.initialize(0.0)
    u = {f"{s}.force.{q}": f for s in ("turbine", "compressor") for q, f in (("x", 1.0), ("y", 2.0))}
    u.update({"turbine.stiffness.xx": 1e6, "compressor.damping.yy": 50.0, "drive.torque": 0.01,
              "turbine.friction_torque": -0.002, "thrust.force.z": -20.0, "thrust.stiffness.zz": 2e6,
              "thrust.damping.zz": 700.0, "thrust.friction_torque": -0.009, "axial_load.force": 5.0})
    c.set([c.vr(n) for n in u], list(u.values()))
    for k in range(3):
        c.step(k * 1e-5, 1e-5)
    measured = _measured(c)
    declared = _declared_in(fmus / "BeamRotor.fmu")
    assert declared == {v.name: set(v.depends_on) for v in c.vars if v.causality == "output"}
    for out, ins in measured.items():
        assert ins <= declared[out], (out, ins - declared[out])
    # the interface signals feed the forces through (the prediction over the last step holds them);
    # positions and velocities are states
    assert {"turbine.force.x", "compressor.force.y"} <= measured["turbine.interface.acceleration_end.x"]
    assert measured["compressor_nose.x"] == set() and declared["turbine.journal.x"] == set()
    # the axial coordinate: the collar's motion and the axial load computed inside are states too
    assert declared["thrust.journal.z"] == declared["thrust.journal.vz"] == declared["axial_load.force.z"] == set()
    assert "thrust.force.z" in declared["turbine.interface.acceleration.x"]


def test_model_description_tells_the_truth(fmus):
    for name in ("FloatingRingBearing", "BeamRotor", "TurbochargerSystem"):
        path = fmus / f"{name}.fmu"
        md = fmpy.read_model_description(str(path))
        v = {x.name: x for x in md.modelVariables}
        # named by the embedded model
        assert md.modelName.startswith(f"{name}_tc_ffrb_") and md.coSimulation.modelIdentifier == md.modelName
        assert "Embedded model: 'tc-ffrb'" in md.description
        assert md.author == "turbobearing developers" and md.license == "MIT"
        outputs = [x for x in md.modelVariables if x.causality == "output"]
        assert all(x.initial == "calculated" and x.start is None for x in outputs)
        assert {u.variable.name for u in md.initialUnknowns} == {x.name for x in outputs}
        # descriptions say more than the name
        for x in md.modelVariables:
            assert x.description and x.description.replace(" ", "") != x.name.replace(".", "").replace("_", ""), x.name
        # min/max: the component's ranges and the loader's
        assert (float(v["solver.rtol"].min), float(v["solver.rtol"].max)) == (1e-10, 0.1)
        with zipfile.ZipFile(path) as z:
            index = z.read("documentation/index.html").decode()
            req = json.loads(z.read("documentation/requirements.json"))
            ident = json.loads(z.read("resources/turbobearing.json"))
        assert all(f"<code>{x.name}</code>" in index for x in md.modelVariables)
        assert ident["fmu"] == name and ident["model"] == "tc-ffrb"
        assert set(req["packages"]) == {"numpy", "scipy", "numba"} and req["python"]["version"].startswith("3.")
    md = fmpy.read_model_description(str(fmus / "FloatingRingBearing.fmu"))
    v = {x.name: x for x in md.modelVariables}
    assert (float(v["supply_temperature_C"].min), float(v["supply_temperature_C"].max)) == (0.0, 200.0)
    assert float(v["inner.clearance_um"].min) == 0.0 and "(> 0)" in v["inner.clearance_um"].description
    assert float(v["journal.x"].nominal) == 1e-5 and float(v["inner.h_min"].nominal) == 1e-5
    assert not any("turbine" in (x.description or "") for x in md.modelVariables)
    assert v["inner.h_min"].description == "inner film (journal-ring): minimum film thickness"


def test_two_builds_from_different_model_files_meet_in_one_host(fmus, tmp_path, fmi2_instance, console_script,
                                                                 steady_journal):
    """FloatingRingBearing.fmu of tc-ffrb and of a copy with a larger inner clearance, built by the
    installed command from outside the checkout: two model identifiers, two binaries, in one process,
    each computing with its own model."""
    import subprocess

    text = read_model_text("tc-ffrb")[0].replace("clearance_um = 15.0", "clearance_um = 20.0", 1)
    assert "clearance_um = 20.0" in text
    (tmp_path / "wide.toml").write_text(text)
    r = subprocess.run([str(console_script), "fmu", "build", "--model", "wide.toml", "--only", "FloatingRingBearing",
                        "--out", "fmus"], cwd=tmp_path, capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    other = tmp_path / "fmus" / "FloatingRingBearing.fmu"
    a = fmi2_instance(fmus / "FloatingRingBearing.fmu", "a")
    b = fmi2_instance(other, "b")
    try:
        assert a.md.coSimulation.modelIdentifier != b.md.coSimulation.modelIdentifier
        out = []
        for f, m in ((a, "tc-ffrb"), (b, str(tmp_path / "wide.toml"))):
            x, y = steady_journal(m)
            kin = {"journal.x": x, "journal.y": y, "journal.vx": 0.0, "journal.vy": 0.0, "shaft.speed": W}
            assert f.init() == 0 and f.set(kin) == 0 and f.step(0.0, 1e-5) == 0
            st, vals = f.get(["inner.clearance", "force.y"])
            assert st == 0
            out.append(vals)
        assert out[1][0] > out[0][0] + 4e-6  # the wider clearance is the other FMU's (thermal growth aside)
    finally:
        a.free()
        b.free()
