"""Interface coupling: the bearing integrates its journal on the rotor's local journal model.

References: the rotor's own right-hand side (the local model must reproduce the journal acceleration at
the communication point, and its rate along the motion), and the monolithic model (rosw, rtol 1e-6) at
20 krpm for 20 ms, at a step where Jacobi coupling is unstable.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("fmpy")
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))

from turbobearing.cosim import interface_model as IM  # noqa: E402
from turbobearing.cosim.master import Master  # noqa: E402
from turbobearing.cosim.model_system import system_for_model  # noqa: E402
from turbobearing.cosim.run import cosimulate, operation_values  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402
from turbobearing.system import rhs as R  # noqa: E402
from turbobearing.system.assembly import AssembledSystem  # noqa: E402

RPM, T = 20000.0, 0.02


@pytest.fixture(scope="module")
def model():
    return load_model("tc-ffrb")


def _rotor_with_forces(model, forces):
    w = 60000 * math.pi / 30
    prof = dataclasses.replace(model.operation, speed_start=w, speed_end=w, duration=1.0, drive="prescribed")
    sysm = AssembledSystem(model.without_axial(), prof, external_bearings=True)
    for b, f in enumerate(forces):
        sysm.bearings[b].set_coupling(sysm.params_slice(b), f, np.zeros((2, 2)), np.zeros((2, 2)), (0, 0), (0, 0))
    y = AssembledSystem(model.without_axial(), prof).initial_state()[:2 * sysm.n + 2]
    y[sysm.n:2 * sysm.n] = 0.05 * np.random.default_rng(1).standard_normal(sysm.n)  # some motion
    return sysm, y


def test_local_model_reproduces_the_journal_acceleration_and_its_rate(model):
    forces = [(3.0, -1.5), (-2.0, 4.0)]
    sysm, y = _rotor_with_forces(model, forces)
    n = sysm.n
    dy = np.zeros_like(y)
    bout = np.zeros(sysm.bout_size)

    def journal_acc(t, yy, b):
        R.rhs(t, yy, sysm.S, dy, bout)
        ix, iy = sysm.S[3][b, 0], sysm.S[3][b, 1]
        return np.array([dy[n + ix], dy[n + iy]]), dy.copy()

    signals = np.zeros((2, IM.N_SIGNALS))
    IM.interface_signals(sysm, 0.0, y, bout, signals)
    for b in range(2):
        sig = signals[b]
        ix, iy = sysm.S[3][b, 0], sysm.S[3][b, 1]
        r, v = y[[ix, iy]], y[[n + ix, n + iy]]
        g = sig[IM.I_G:IM.I_G + 4].reshape(2, 2)
        lk = sig[IM.I_LK:IM.I_LK + 4].reshape(2, 2)
        lc = sig[IM.I_LC:IM.I_LC + 4].reshape(2, 2)
        a_local = sig[IM.I_ACC:IM.I_ACC + 2] - lk @ r - lc @ v + g @ np.array(forces[b])
        a_true, d = journal_acc(0.0, y, b)
        assert np.allclose(a_local, a_true, rtol=1e-12, atol=1e-9 * np.abs(a_true).max())
        # the rate of the local model's driving term, against a central difference along the motion
        e = 1e-7
        ap, dp = journal_acc(e, y + e * d, b)
        am, _ = journal_acc(-e, y - e * d, b)
        jerk_true = (ap - am) / (2 * e)
        vdot = d[[n + ix, n + iy]]
        jerk_local = sig[IM.I_RATE:IM.I_RATE + 2] - lk @ v - lc @ vdot
        assert np.allclose(jerk_local, jerk_true, rtol=1e-4, atol=1e-4 * np.abs(jerk_true).max())
        assert g[0, 0] > 0 and np.allclose(g, g.T, atol=1e-9 * g[0, 0])  # an inverse mass: symmetric, positive


@pytest.fixture(scope="module")
def setup(fmus, ffrb_reference):
    rpm, duration, ref = ffrb_reference
    assert (rpm, duration) == (RPM, T)
    return fmus, ref


def test_interface_coupling_within_one_percent_where_jacobi_is_unstable(model, setup):
    # at 20 µs Jacobi pushes the journal outside its clearance (test_cosim_accuracy); measured 0.22 %
    from bench_cosim import compare
    fmus, ref = setup
    rec = cosimulate(model, fmus, T, 2e-5, "interface", operation_values(RPM, RPM, 1.0), inprocess=True)
    c = compare(rec, ref)
    assert c["nose_err"] < 0.01, c
    assert c["ring_err"] < 0.01, c
    assert abs(c["f"] - c["f_ref"]) < 0.01 * c["f_ref"], c


def test_interface_coupling_through_fmi_equals_in_process_and_rolls_back_exactly(model, setup):
    fmus, _ = setup
    op = operation_values(RPM, RPM, 1.0)
    a = cosimulate(model, fmus, 0.001, 2e-5, "interface", op, inprocess=True)
    b = cosimulate(model, fmus, 0.001, 2e-5, "interface", op, inprocess=False)
    assert np.allclose(a.data, b.data, rtol=1e-12, atol=1e-15)
    system = system_for_model(model, fmus, 2e-5, "interface", op)
    record = ["rotor.compressor_nose.x", "turbine.ring.speed", "turbine.force_mean.y"]
    with Master(system, inprocess=True) as m:
        assert m.order[-1] == "rotor"  # bearings first, the rotor holds their mean forces
        m.run(10 * 2e-5)
        saved = m.get_state()
        r1 = m.run(30 * 2e-5, record)
        m.set_state(saved)
        r2 = m.run(30 * 2e-5, record)
        m.free_state(saved)
    assert np.array_equal(r1[1], r2[1])
    assert not np.allclose(r1[1][0], r1[1][-1])


def test_cosim_command_runs_the_decomposed_system_with_the_interface_coupling(tmp_path, model, setup, console_script):
    import subprocess

    from turbobearing.cosim.system import System
    from turbobearing.results import Results

    fmus, ref = setup
    out = tmp_path / "co"
    # the installed command, from outside the checkout (the README's quick start)
    r = subprocess.run([str(console_script), "cosim", "tc-ffrb", "--fmus", str(fmus), "--inprocess",
                        "--duration", "0.004", "--from", str(RPM), "--to", str(RPM), "--out", str(out)],
                       capture_output=True, text=True, timeout=600, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "coupling interface, step 5e-06 s" in r.stdout  # the defaults
    assert System.from_ssd(out / "cosim.ssd").method == "interface"
    with Results(out / "results.h5") as res:
        assert res.complete and [c for c, _ in ref.channels] == list(res.channels)
        x = res.channel("outputs/compressor_nose/x")
        xr = np.interp(res.time, ref.time, ref["outputs/compressor_nose/x"])
        assert np.abs(x - xr).max() < 1e-3 * np.abs(xr).max()


def test_bearing_refuses_interface_signals_that_are_no_journal_model(model, steady_journal):
    from turbobearing.cosim.bearing import FloatingRingComponent
    from turbobearing.cosim.component import CosimInputError

    c = FloatingRingComponent(model.source)
    c.initialize(0.0)
    w = RPM * math.pi / 30
    x, y = steady_journal(rpm=RPM)
    c.set([c.vr(n) for n in ("journal.x", "journal.y", "journal.vx", "journal.vy", "shaft.speed")], [x, y, 0.0, 0.0, w])
    sig = dict(zip(IM.NAMES, np.zeros(IM.N_SIGNALS)))
    sig.update({"interface.compliance.xx": 65.0, "interface.compliance.yy": 65.0})
    c.set([c.vr(n) for n in sig], list(sig.values()))
    c.step(0.0, 1e-5)  # a plain 15 g journal: fine
    fm = c.get([c.vr("force_mean.y")])[0]
    assert math.isfinite(fm) and fm != c.get([c.vr("force.y")])[0]  # a mean over the step, not the end value
    for bad in ({"interface.compliance.yy": -65.0}, {"interface.compliance.xy": 200.0, "interface.compliance.yx": 200.0}):
        c.set([c.vr(n) for n in bad], list(bad.values()))
        with pytest.raises(CosimInputError, match="interface.compliance.xx.*not an inverse mass"):
            c.step(1e-5, 1e-5)
        c.set([c.vr(n) for n in sig], [sig[n] for n in sig])
    c.set([c.vr("interface.horizon")], [-1e-5])
    with pytest.raises(CosimInputError, match="interface.horizon = -1e-05 s must be >= 0"):
        c.step(1e-5, 1e-5)
