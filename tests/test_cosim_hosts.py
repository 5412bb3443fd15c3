"""The FMUs in a host nobody here wrote: libcosim runs the rotor and two bearing FMUs from our .ssd."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("pythonfmu")
pytest.importorskip("fmpy")
libcosim = pytest.importorskip("libcosimpy")

from turbobearing.cosim.master import Master  # noqa: E402
from turbobearing.cosim.model_system import system_for_model  # noqa: E402
from turbobearing.cosim.run import operation_values  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402

NS = 1_000_000_000  # libcosim times are int64 nanoseconds


def test_libcosim_runs_rotor_and_two_bearings_from_our_ssd(tmp_path, fmus):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    model = load_model("tc-ffrb")
    h, stop = 1e-5, 2e-3
    system = system_for_model(model, fmus, h, "jacobi", operation_values(30000, 30000, 1.0))
    ssd = system.to_ssd(tmp_path / "SystemStructure.ssd")
    _check_ssp_schema_and_units(ssd, fmus)
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssd))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    assert ex.simulate_until(target_time=int(round(stop * NS)))
    idx = {n: ex.slave_index_from_instance_name(n) for n in ("rotor", "turbine", "compressor")}
    vr = {n: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for n, i in idx.items()}
    names = ["compressor_nose.x", "compressor_nose.y", "turbine.journal.x", "shaft.speed"]
    theirs = obs.last_real_values(idx["rotor"], [vr["rotor"][n] for n in names])
    ring = obs.last_real_values(idx["turbine"], [vr["turbine"]["ring.speed"]])[0]
    # libcosim is a Jacobi master that uses every connection of the .ssd (the coefficients too)
    with Master(system, method="jacobi", coefficients=True, inprocess=True) as m:
        t, ours = m.run(stop, [f"rotor.{n}" for n in names] + ["turbine.ring.speed"])
    assert math.isclose(theirs[3], 30000 * math.pi / 30, rel_tol=1e-4)  # the .ssv start value reached the rotor (controller drive: friction lag)
    # libcosim reads the rotor's outputs in initialisation mode and hands them to the bearings, which build
    # their start state from them: the rotor computes them from its parameters there, so libcosim's run is
    # ours to rounding
    assert np.allclose([*theirs, ring], ours[-1], rtol=1e-8, atol=0.0)  # measured: 3e-10


def _check_ssp_schema_and_units(ssd, fmus):
    """The .ssd is valid SSP 1.0 (the standard's schema, as FMPy ships it) and defines every unit its
    connectors name, with the FMUs' own SI base units; its description says which coupling it encodes."""
    import fmpy
    from fmpy.ssp.ssd import validate_tree
    from lxml import etree

    root = etree.parse(str(ssd)).getroot()
    validate_tree(root, "SystemStructureDescription.xsd")
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}
    assert "Jacobi coupling" in root.get("description") and "reproduces" in root.get("description")
    defined = {u.get("name"): u.find("ssc:BaseUnit", ns) for u in root.findall("ssd:Units/ssc:Unit", ns)}
    named = {e.get("unit") for e in root.iter() if e.get("unit")}
    assert named and named <= set(defined)
    own = {u.name: u.baseUnit for f in ("BeamRotor", "FloatingRingBearing", "ThrustBearing")
           for u in fmpy.read_model_description(str(fmus / f"{f}.fmu")).unitDefinitions}
    for name in named:
        base = defined[name]
        for a in ("kg", "m", "s", "K", "rad"):
            assert int(base.get(a, 0)) == getattr(own[name], a), (name, a)
        assert float(base.get("factor", 1.0)) == own[name].factor and float(base.get("offset", 0.0)) == own[name].offset
