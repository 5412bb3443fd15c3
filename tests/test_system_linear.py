"""The time integration in the linear limit: a rotor in linear bearings, started on its steady unbalance
response computed in the frequency domain, must stay on it (independent reference: the complex solve)."""

import dataclasses
import math

import numpy as np
import pytest

from turbobearing.model.loader import load_model
from turbobearing.model.supports import linear_supports
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system.assembly import AssembledSystem
from turbobearing.system.simulate import simulate

SPEED = 60000 * math.pi / 30


@pytest.fixture(scope="module")
def linear_system():
    m = load_model("tc-ffrb")
    m = dataclasses.replace(m, bearings=tuple(linear_supports(m)), gravity=0.0, axial_bearings=(), axial_load=None)
    return AssembledSystem(m, profile=SpeedProfile.constant(SPEED, 1.0, drive="prescribed"))


def frequency_response(system, w):
    """Complex amplitude X of q = Re(X e^{iwt}) for the unbalance at speed w."""
    rot = system.rotor
    K = rot.K.copy()
    C = rot.C.copy()
    for b in system.bearings:
        idx = [rot.dof(b.node, "x"), rot.dof(b.node, "y")]
        K[np.ix_(idx, idx)] += b.stiffness
        C[np.ix_(idx, idx)] += b.damping
    P = rot.unbalance_force(0.0, 1.0, 0.0)
    Q = rot.unbalance_force(0.5 * math.pi, 1.0, 0.0)
    H = K - w**2 * rot.M + 1j * w * (C + w * rot.G)
    return np.linalg.solve(H, w**2 * (P - 1j * Q))


@pytest.mark.parametrize("integrator, rtol, kw", [("rosw", 1e-6, {}), ("dopri5", 1e-7, {}), ("rk4", 1e-4, {"step": 2e-6})])
def test_steady_unbalance_response_equals_frequency_domain(linear_system, integrator, rtol, kw):
    s = linear_system
    X = frequency_response(s, SPEED)
    y0 = s.initial_state()
    n = s.n
    y0[:n] = X.real
    y0[n:2 * n] = (1j * SPEED * X).real
    r = simulate(s, 0.01, integrator=integrator, rtol=rtol, y0=y0, **kw)
    nose = s.model.output("compressor_nose")
    rows = s.rotor._displacement_rows(nose.node, nose.offset)
    ref = rows @ X  # complex x, y amplitudes at the nose
    t = r.time
    x_ref = (ref[0] * np.exp(1j * SPEED * t)).real
    y_ref = (ref[1] * np.exp(1j * SPEED * t)).real
    amp = np.abs(ref).max()
    err = max(np.abs(r["outputs/compressor_nose/x"] - x_ref).max(), np.abs(r["outputs/compressor_nose/y"] - y_ref).max())
    assert err / amp < 0.01, (integrator, err / amp)
    assert r.stats["steps"] > 0 and r.stats["complete"]
