"""The thrust bearing as an FMU (ThrustBearing.fmu, built for tc-ffrb) against the monolithic model.

Reference: a monolithic run (rosw, rtol 1e-6) of a shaft on linear radial supports carrying tc-ffrb's
thrust bearing under a constant axial load, its collar released 5 µm off its equilibrium; the FMU's
component, driven by the collar motion of that run (journal.z, journal.vz, shaft speed), gives the axial
force, friction torque and face films of the monolithic bearing; fmpy validates the FMU."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("pythonfmu")
fmpy = pytest.importorskip("fmpy")

from turbobearing.model.loader import parse_model, read_model_text  # noqa: E402
from turbobearing.system.assembly import AssembledSystem  # noqa: E402
from turbobearing.system.simulate import simulate  # noqa: E402

RPM, LOAD, T = 60000.0, 40.0, 0.004


def bed_text() -> str:
    """The axial test bed of test_thrust_bearing (a shaft on linear radial supports, rigid axial coordinate)
    with tc-ffrb's thrust bearing at node 3 under the axial load."""
    from test_thrust_bearing import SHAFT

    part = f"{tc_ffrb_thrust_table()}\n[axial_load]\nnode = 3\nforce_N = {LOAD}\n"
    return SHAFT.format(axial="false", axial_part=part, rpm=RPM, duration=1.0)


def tc_ffrb_thrust_table() -> str:
    """tc-ffrb's [[axial_bearing]] table as the model file writes it, at node 3 of the bed."""
    text, _ = read_model_text("tc-ffrb")
    block = text[text.index("\n[[axial_bearing]]") + 1:]
    block = block[:block.index("\n\n")]
    return block.replace("node = 16", "node = 3")


@pytest.fixture(scope="module")
def setup(fmus):
    model = parse_model(bed_text(), "thrust FMU bed")
    system = AssembledSystem(model)
    y0 = system.initial_state()
    i = next(k for k, b in enumerate(system.bearings) if b.name == "thrust")
    iz = system.rotor.dof(3, "z")
    y0[iz] += 5e-6
    y0[system.state_slice(i)] = system.bearings[i].axial_start_state(y0[iz], RPM * math.pi / 30)
    ref = simulate(system, T, y0=y0, rtol=1e-6, sample_rate=200e3, progress=None)
    return fmus / "ThrustBearing.fmu", ref


def test_thrust_fmu_validates_and_lists_its_variables(setup):
    from fmpy.validation import validate_fmu

    f, _ = setup
    assert validate_fmu(str(f)) == []
    md = fmpy.read_model_description(str(f))
    names = {v.name for v in md.modelVariables}
    deps = {u.variable.name: {d.name for d in u.dependencies} for u in md.outputs}
    assert deps["force.z"] == {"journal.z", "journal.vz", "shaft.speed", "housing.z", "housing.vz"}
    for n in ("journal.z", "journal.vz", "shaft.speed", "housing.z", "housing.vz", "force.z", "housing_force.z",
              "friction_torque", "power_loss", "oil_flow", "plus_z.h_min", "minus_z.temperature", "plus_z.p_max",
              "contact", "end_play_um", "taper_depth_um", "init.steady", "bearing.index"):
        assert n in names, n
    assert "journal.x" not in names and "stiffness.xx" not in names
    assert deps["stiffness.zz"] == deps["damping.zz"] == deps["force.z"]


def test_thrust_dependencies_are_measured_and_declared(setup):
    """Every output that changes when an input is perturbed (no step) declares that input, and the
    linearised k_zz, c_zz are the slopes of the film force the kernel gives on a wider difference."""
    from test_fmu_metadata import _declared_in, _measured

    from turbobearing.cosim.bearing import ThrustComponent

    f, ref = setup
    c = ThrustComponent(read_model_text("tc-ffrb")[0])
    c.initialize(0.0)
    z, w = float(ref["bearings/thrust/journal.z"][0]), RPM * math.pi / 30
    kin = {"journal.z": z, "journal.vz": 1e-3, "shaft.speed": w, "housing.z": 1e-7, "housing.vz": 1e-4}
    c.set([c.vr(n) for n in kin], list(kin.values()))
    c.step(0.0, 1e-5)
    c.set([c.vr(n) for n in kin], list(kin.values()))
    measured = _measured(c)
    declared = _declared_in(f)
    for out, ins in measured.items():
        assert ins <= declared[out], (out, ins - declared[out])
    assert measured["stiffness.zz"] >= {"journal.z", "housing.z", "shaft.speed"}
    assert measured["damping.zz"] >= {"journal.z", "journal.vz"}
    k, cz = c.get([c.vr("stiffness.zz"), c.vr("damping.zz")])
    force = []
    for dz, dv in ((1e-8, 0.0), (-1e-8, 0.0), (0.0, 1e-3), (0.0, -1e-3)):
        c.set([c.vr("journal.z"), c.vr("journal.vz")], [kin["journal.z"] + dz, kin["journal.vz"] + dv])
        force.append(c.get([c.vr("force.z")])[0])
    assert k > 1e5 and k == pytest.approx(-(force[0] - force[1]) / 2e-8, rel=1e-3)
    assert cz > 10.0 and cz == pytest.approx(-(force[2] - force[3]) / 2e-3, rel=1e-3)


def test_thrust_component_follows_the_monolithic_bearing(setup):
    # the component the FMU wraps, in process (the FMU's first load compiles its vendored code for a minute;
    # FMI itself is covered by the radial bearings' FMU tests and the validation above)
    from turbobearing.cosim.bearing import ThrustComponent

    _, ref = setup
    t, z, vz = ref.time, ref["bearings/thrust/journal.z"], ref["bearings/thrust/journal.vz"]
    assert np.ptp(z) > 5e-6  # the collar moves: a dynamic comparison
    c = ThrustComponent(read_model_text("tc-ffrb")[0])
    c.set([c.vr("solver.rtol")], [1e-6])
    c.initialize(0.0)
    names = ("force.z", "friction_torque", "plus_z.h_min", "minus_z.h_min", "plus_z.temperature", "power_loss")
    inputs = [c.vr("journal.z"), c.vr("journal.vz"), c.vr("shaft.speed")]
    outputs = [c.vr(n) for n in names]
    h = 5e-6
    times, got = [], []
    for k in range(int(round(T / h)) - 1):
        tk = k * h
        c.set(inputs, [np.interp(tk, t, z), np.interp(tk, t, vz), RPM * math.pi / 30])
        c.step(tk, h)
        times.append(tk + h)
        got.append(c.get(outputs))
    got = np.array(got)
    for j, name in enumerate(names):
        r = np.interp(times, t, ref[f"bearings/thrust/{name}"])
        assert np.max(np.abs(got[:, j] - r)) <= 0.01 * np.max(np.abs(r)), name


def test_whole_system_component_takes_a_hosts_thrust():
    """``axial_load.force`` of the whole-system component adds to the model's axial load: driven with +20 N
    it runs as the monolithic model whose axial load kernel carries the 20 N (same start, same steps)."""
    from turbobearing.bearings.axial_load import P_INPUT, AxialLoad
    from turbobearing.cosim.turbocharger import TurbochargerComponent

    model = parse_model(bed_text(), "thrust FMU bed")
    h, n, extra = 1e-4, 30, 20.0
    c = TurbochargerComponent(model.source)
    c.initialize(0.0)
    c.set([c.vr("axial_load.force")], [extra])
    for k in range(n):
        c.step(k * h, h)
    got = c.get([c.vr("thrust.journal.z"), c.vr("axial_load.thrust")])
    system = AssembledSystem(model)
    y0 = system.initial_state()
    i = next(k for k, b in enumerate(system.bearings) if isinstance(b, AxialLoad))
    system.params_slice(i)[P_INPUT] = extra
    ref = simulate(system, n * h, y0=y0, rtol=1e-4, sample_rate=1.0 / h, progress=None)
    assert got[1] == pytest.approx(LOAD + extra, rel=1e-12)
    z0, z1 = ref["bearings/thrust/journal.z"][0], ref["bearings/thrust/journal.z"][-1]
    assert z1 - z0 > 0.1e-6  # the extra thrust moves the collar towards +z
    assert got[0] == pytest.approx(z1, abs=0.02 * (z1 - z0))
