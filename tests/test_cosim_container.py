"""An FMU container (fmu-manipulation-toolbox, FMI 2 and FMI 3) of the rotor and both bearing FMUs runs in
FMPy, passes ``fmpy validate``, and equals our own master's run of the same system.

Measured (tc-ffrb, 30 krpm, 10 µs steps, 3 ms): the parallel container equals ``Master(method="jacobi")``
and the sequential one ``Master(method="gauss-seidel")`` bit for bit, FMI 2 and FMI 3 alike (before the
master counted communication points as t0 + k·h, as FMPy and the container do, the running sum made them
part at the 7th step and reach 5e-10 of the nose amplitude in 200 steps). The tolerance below, 1e-12 of
each signal's largest value, is rounding level: it holds for the measured 0 and fails for that drift.
"""

from __future__ import annotations

import zipfile

import numpy as np
import pytest

pytest.importorskip("pythonfmu")
fmpy = pytest.importorskip("fmpy")
pytest.importorskip("fmu_manipulation_toolbox")

from turbobearing.cosim.container import make_container  # noqa: E402
from turbobearing.cosim.master import Master  # noqa: E402
from turbobearing.cosim.model_system import system_for_model  # noqa: E402
from turbobearing.cosim.run import operation_values  # noqa: E402
from turbobearing.errors import ParameterError  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402

H, STOP = 1e-5, 3e-3
RECORD = ["rotor.compressor_nose.x", "rotor.compressor_nose.y", "turbine.ring.speed", "compressor.ring.speed",
          "rotor.shaft.speed"]
ROUNDING = 1e-12


def _system(fmus, method):
    return system_for_model(load_model("tc-ffrb"), fmus, H, method, operation_values(30000, 30000, 1.0))


@pytest.fixture(scope="module")
def ours(fmus):
    """Our master's runs (in process: the same components, no FMI), per method."""
    out = {}
    for method in ("jacobi", "gauss-seidel"):
        with Master(_system(fmus, method), inprocess=True) as m:
            out[method] = m.run(STOP, RECORD)
    return out


def _run_container(path):
    r = fmpy.simulate_fmu(str(path), stop_time=STOP, step_size=H, output=RECORD)
    # simulate_fmu stops silently at a refused step: every row must be there
    assert len(r) == round(STOP / H) + 1
    return r["time"], np.column_stack([r[n] for n in RECORD])


def _deviation(a, b):
    """Largest deviation per signal relative to the signal's largest value."""
    return np.max(np.abs(a - b), axis=0) / np.max(np.abs(b), axis=0)


@pytest.fixture(scope="module")
def containers(tmp_path_factory, fmus):
    """The Jacobi containers of tc-ffrb, FMI 2 and FMI 3."""
    d = tmp_path_factory.mktemp("containers")
    return {fmi: make_container(_system(fmus, "jacobi"), d / f"tc-ffrb_fmi{fmi}.fmu", fmi=fmi) for fmi in (2, 3)}


@pytest.mark.parametrize("fmi", [2, 3])
def test_container_runs_in_fmpy_and_equals_our_jacobi(containers, ours, fmi):
    from fmpy.validation import validate_fmu

    path = containers[fmi]
    assert validate_fmu(str(path)) == []
    md = fmpy.read_model_description(str(path))
    assert md.fmiVersion.startswith(str(fmi))
    names = {v.name: v for v in md.modelVariables}
    assert names["rotor.compressor_nose.x"].causality == "output"
    assert names["turbine.housing.x"].causality == "input"  # unconnected inputs stay drivable
    assert "rotor.turbine.stiffness.xx" not in names  # explicit coupling: no coefficient links
    with zipfile.ZipFile(path) as z:  # the wiring file travels with the container
        assert "documentation/tc_ffrb_fmi%d.json" % fmi in z.namelist()

    t, theirs = _run_container(path)
    t_ours, mine = ours["jacobi"]
    assert np.array_equal(t, t_ours)
    dev = _deviation(theirs, mine)
    assert np.all(dev <= ROUNDING), dict(zip(RECORD, dev))
    # and the run is the physical one: ring at a floating-ring speed ratio, shaft at 30 krpm
    assert 0.2 < theirs[-1, 2] / theirs[-1, 4] < 0.5
    assert abs(theirs[-1, 4] / (30000 * np.pi / 30) - 1) < 1e-3


@pytest.mark.parametrize("fmi", [2, 3])
def test_container_metadata_is_the_fmus(containers, fmus, fmi):
    """Units, ranges, nominal values and descriptions of the container's variables are the embedded FMUs'
    (checked against the FMUs' own modelDescriptions); author and licence are ours; every parameter is
    exposed with the system's start value; the interface coupling's signals are not exposed (a container
    cannot couple that way)."""
    md = fmpy.read_model_description(str(containers[fmi]))
    assert md.author == "turbobearing developers" and md.license == "MIT"
    assert "coupling parallel" in md.description and "interface coupling" in md.description
    sources = {"rotor": "BeamRotor", "turbine": "FloatingRingBearing", "compressor": "FloatingRingBearing",
               "thrust": "ThrustBearing"}
    own = {c: {v.name: v for v in fmpy.read_model_description(str(fmus / f"{f}.fmu")).modelVariables}
           for c, f in sources.items()}
    exposed = [v for v in md.modelVariables if v.name != "time"]
    checked = 0
    for v in exposed:
        comp, _, var = v.name.partition(".")
        src = own[comp.removesuffix("_fmu")][var]
        assert (v.unit, v.min, v.max, v.nominal) == (src.unit, src.min, src.max, src.nominal), v.name
        assert v.description == f"{comp.removesuffix('_fmu')}: {src.description}"
        checked += v.unit is not None
    assert checked > 300  # measured 355 of 356 Reals (all but time)
    names = {v.name: v for v in exposed}
    for comp, variables in own.items():
        for var in variables.values():
            if var.causality == "parameter":
                assert names[f"{comp}.{var.name}"].causality == "parameter"
    assert float(names["rotor.operation.from_rpm"].start) == 30000.0  # the system's start value
    assert not [n for n in names if ".interface." in f".{n}"]


def test_a_container_parameter_reaches_its_fmu(containers, fmus):
    """A parameter set on the container (the turbine's inner clearance) is the embedded FMU's: the run
    equals our master's with the same start value, and differs from the nominal one."""
    start = {"turbine.inner.clearance_um": 16.0}
    stop = 30 * H
    r = fmpy.simulate_fmu(str(containers[2]), stop_time=stop, step_size=H, output=RECORD, start_values=start)
    theirs = np.column_stack([r[n] for n in RECORD])
    system = _system(fmus, "jacobi")
    system.components["turbine"].start_values["inner.clearance_um"] = 16.0
    with Master(system, inprocess=True) as m:
        _, mine = m.run(stop, RECORD)
    with Master(_system(fmus, "jacobi"), inprocess=True) as m:
        _, nominal = m.run(stop, RECORD)
    assert np.all(_deviation(theirs, mine) <= ROUNDING)
    assert _deviation(theirs, nominal)[2] > 1e-3  # the turbine ring speed: measured 3.3e-2


def test_sequential_container_equals_our_gauss_seidel(tmp_path, fmus, ours):
    path = make_container(_system(fmus, "gauss-seidel"), tmp_path / "tc_gs.fmu", fmi=2)
    _, theirs = _run_container(path)
    assert np.all(_deviation(theirs, ours["gauss-seidel"][1]) <= ROUNDING)
    # the sequential mode is in effect: Gauss-Seidel is not Jacobi
    assert _deviation(theirs, ours["jacobi"][1])[0] > 1e-4  # measured 4.3e-3


def test_container_refuses_what_it_cannot_do(tmp_path, fmus):
    for method in ("implicit", "interface"):
        with pytest.raises(ParameterError, match="implicit and interface couplings need"):
            make_container(_system(fmus, method), tmp_path / "x.fmu")
    with pytest.raises(ParameterError, match="FMI 2 or FMI 3"):
        make_container(_system(fmus, "jacobi"), tmp_path / "x.fmu", fmi=1)
