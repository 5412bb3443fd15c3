"""Co-simulation against the monolithic model on the same run (in process and through FMI).

Reference: the monolithic model (rosw, rtol 1e-6) at 20 krpm for 20 ms. Measured errors per coupling
and step are in benchmarks/bench_cosim.py; here the combinations that must stay within 1 %, and one
that must not (so the comparison can fail).
"""

from __future__ import annotations

import dataclasses
import math
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pythonfmu")
pytest.importorskip("fmpy")
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

from turbobearing.cosim.run import cosimulate, operation_values  # noqa: E402
from turbobearing.cosim.slaves import CosimError  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402
from turbobearing.system.assembly import AssembledSystem  # noqa: E402
from turbobearing.system.simulate import simulate  # noqa: E402

RPM, T = 20000.0, 0.02


@pytest.fixture(scope="module")
def setup(fmus):
    model = load_model("tc-ffrb")
    w = RPM * math.pi / 30
    prof = dataclasses.replace(model.operation, speed_start=w, speed_end=w, duration=1.0)
    ref = simulate(AssembledSystem(model, prof), T, rtol=1e-6, sample_rate=200e3)
    return model, fmus, ref


def _compare(rec, ref):
    from bench_cosim import compare
    return compare(rec, ref)


@pytest.mark.parametrize("method,step", [("jacobi", 5e-6), ("gauss-seidel", 5e-6), ("implicit", 2.5e-6)])
def test_cosim_matches_monolithic_within_one_percent(setup, method, step):
    model, fmus, ref = setup
    rec = cosimulate(model, fmus, T, step, method, operation_values(RPM, RPM, 1.0), inprocess=True)
    c = _compare(rec, ref)
    assert c["nose_err"] < 0.01, c
    assert c["ring_err"] < 0.01, c
    assert abs(c["f"] - c["f_ref"]) < 0.01 * c["f_ref"], c
    assert [ch for ch, _ in rec.channels] == [ch for ch, _ in ref.channels]  # the monolithic layout


def test_fmi_and_in_process_give_the_same_run(setup):
    model, fmus, ref = setup
    op = operation_values(RPM, RPM, 1.0)
    a = cosimulate(model, fmus, 0.002, 1e-5, "implicit", op, inprocess=True)
    b = cosimulate(model, fmus, 0.002, 1e-5, "implicit", op, inprocess=False)
    assert np.allclose(a.data, b.data, rtol=1e-12, atol=1e-15)


def test_explicit_coupling_fails_at_a_step_the_implicit_one_survives(setup):
    model, fmus, ref = setup
    op = operation_values(RPM, RPM, 1.0)
    with pytest.raises(CosimError, match="outside the inner clearance"):
        cosimulate(model, fmus, T, 2e-5, "jacobi", op, inprocess=True)
    rec = cosimulate(model, fmus, T, 2e-5, "implicit", op, inprocess=True)
    c = _compare(rec, ref)
    assert 0.01 < c["nose_err"] < 0.1  # stable, but first order: 3.8 % at this step


def test_short_runup_matches_monolithic(setup):
    model, fmus, _ = setup
    mono = simulate(AssembledSystem(model), 0.01, rtol=1e-6, sample_rate=200e3)
    rec = cosimulate(model, fmus, 0.01, 5e-6, "jacobi", None, inprocess=True)
    c = _compare(rec, mono)
    assert c["nose_err"] < 0.01 and c["ring_err"] < 0.01, c
    assert abs(rec["rotor/speed"][-1] - np.interp(rec.time[-1], mono.time, mono["rotor/speed"])) < 1e-3 * rec["rotor/speed"][-1]
