"""Co-simulation against the monolithic model on the same run (in process and through FMI).

Reference: the monolithic model (rosw, rtol 1e-6) at 20 krpm for 20 ms. Measured errors per coupling
and step are in benchmarks/bench_cosim.py; here the combinations that must stay within 1 %, and one
that must not (so the comparison can fail).
"""

from __future__ import annotations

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
def setup(fmus, ffrb_reference):
    rpm, duration, ref = ffrb_reference
    assert (rpm, duration) == (RPM, T)
    return load_model("tc-ffrb"), fmus, ref


def _compare(rec, ref):
    from bench_cosim import compare
    return compare(rec, ref)


def test_cosim_matches_monolithic_within_one_percent(setup):
    model, fmus, ref = setup
    rec = cosimulate(model, fmus, T, 1.25e-6, "implicit", operation_values(RPM, RPM, 1.0), inprocess=True)
    c = _compare(rec, ref)
    assert c["nose_err"] < 0.01, c  # measured 0.58 % (2.5 us: 1.2 %)
    assert c["ring_err"] < 0.01, c
    assert abs(c["f"] - c["f_ref"]) < 0.01 * c["f_ref"], c
    assert [ch for ch, _ in rec.channels] == [ch for ch, _ in ref.channels]  # the monolithic layout


def test_explicit_couplings_converge_to_the_monolithic_run(setup):
    """Jacobi and Gauss-Seidel converge with the step: at 20 krpm, where the well-fed outer films whirl
    (sub1), the Jacobi nose error is 1.07 % at 5 us, 0.69 % at 2.5 us, 0.40 % at 1.25 us (measured; 18 /
    6.8 / 2.8 % while a bearing's outputs after a step mixed the step's end state with its start
    kinematics); the interface coupling is within 0.009 % at 5 us (measured; test_cosim_interface tests it
    at 20 us)."""
    model, fmus, ref = setup
    err = [_compare(cosimulate(model, fmus, T, h, "jacobi", operation_values(RPM, RPM, 1.0), inprocess=True), ref)
           for h in (5e-6, 2.5e-6)]
    assert err[1]["nose_err"] < 0.75 * err[0]["nose_err"] and err[1]["nose_err"] < 0.01, err
    assert abs(err[1]["f"] - err[1]["f_ref"]) < 0.01 * err[1]["f_ref"], err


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
        cosimulate(model, fmus, T, 4e-5, "jacobi", op, inprocess=True)  # stable at 20 us (1.3 %)
    rec = cosimulate(model, fmus, T, 4e-5, "implicit", op, inprocess=True)
    c = _compare(rec, ref)
    assert 0.01 < c["nose_err"] < 0.1  # stable, but first order: 8.7 % at this step (measured)


def test_short_runup_matches_monolithic(setup):
    model, fmus, _ = setup
    mono = simulate(AssembledSystem(model), 0.01, rtol=1e-6, sample_rate=200e3)
    rec = cosimulate(model, fmus, 0.01, 5e-6, "jacobi", None, inprocess=True)
    c = _compare(rec, mono)
    # Jacobi is first order (see above): 3.3 % on the nose at 5 us since the outer films whirl at 20 krpm
    assert c["nose_err"] < 0.05 and c["ring_err"] < 0.01, c
    assert abs(rec["rotor/speed"][-1] - np.interp(rec.time[-1], mono.time, mono["rotor/speed"])) < 1e-3 * rec["rotor/speed"][-1]
