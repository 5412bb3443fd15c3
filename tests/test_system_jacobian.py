"""The structured Jacobian (system.jacobian) against central differences of the whole right-hand side,
and the reduced W solve (system.linalg) against a dense solve of (d I − J) u = r."""

import math

import numpy as np
import pytest

from turbobearing.model.loader import load_model
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system.assembly import AssembledSystem
from turbobearing.system.jacobian import jacobian
from turbobearing.system.linalg import w_factor, w_solve
from turbobearing.system.rhs import rhs

RPM = math.pi / 30


def whirling_state(name, drive, rpm=60000):
    model = load_model(name)
    s = AssembledSystem(model, profile=SpeedProfile.runup(rpm * RPM, 1.2 * rpm * RPM, 1.0, drive=drive))
    y = s.initial_state()
    rng = np.random.default_rng(1)
    sc = s.state_scales()
    y = y + 3.0 * sc * rng.standard_normal(y.size) * (np.arange(y.size) < 2 * s.n)  # journal off its static point
    return s, y


def rhs_at(s, t, y):
    f = np.zeros(y.size)
    rhs(t, y, s.S, f, np.zeros(s.bout_size))
    return f


def central_jacobian(s, t, y, rtol):
    atol = s.atol(rtol)
    J = np.zeros((y.size, y.size))
    # the thrust bearing's friction torque reaches dΩ/dt over I_p beside the drive terms, so a change of the
    # axial coordinate or its velocity by 1e-6 of its size drowns in their rounding there: 1e-4 (the torque
    # is smooth in z and vz; measured for vz: -185.8 / -210.5 / -216.71 / -216.34 / -216.38 at 1e-7 … 1e-3)
    z = {s.rotor.dof(b.node, "z") for b in s.bearings if b.axial}
    axial = z | {j + s.n for j in z}
    for j in range(y.size):
        d = (1e-4 if j in axial else 1e-6) * max(abs(y[j]), atol[j] / rtol)
        yp, ym = y.copy(), y.copy()
        yp[j] += d
        ym[j] -= d
        J[:, j] = (rhs_at(s, t, yp) - rhs_at(s, t, ym)) / (2 * d)
    return J


@pytest.mark.parametrize("name,drive", [("tc-ffrb", "controller"), ("tc-ffrb", "prescribed"),
                                        ("jeffcott-ffrb", "prescribed")])
def test_structured_jacobian_equals_differences_of_the_whole_rhs(name, drive):
    s, y = whirling_state(name, drive)
    t, rtol = 0.3, 1e-4
    f0 = rhs_at(s, t, y)
    jac = np.zeros((y.size, y.size))
    calls = jacobian(t, y, f0, s.S, s.atol(rtol), rtol, np.zeros(s.bout_size), jac)
    ref = central_jacobian(s, t, y, rtol)
    n = s.n
    assert np.array_equal(jac[:n], np.hstack([np.zeros((n, n)), np.eye(n), np.zeros((n, y.size - 2 * n))]))
    # column by column, relative to the column's size (forward against central differences)
    scale = np.abs(ref).max(axis=0) + 1e-300
    err = np.abs(jac - ref).max(axis=0) / scale
    assert err.max() < 1e-4, (int(err.argmax()), err.max())
    nb = len(s.bearings)
    assert calls == nb + sum((2 if b.axial else 4) + b.n_states for b in s.bearings)  # axial kinds: z, vz


def test_reduced_w_solve_equals_dense_solve():
    s, y = whirling_state("tc-ffrb", "controller")
    rtol = 1e-4
    f0 = rhs_at(s, 0.3, y)
    N, n = y.size, s.n
    jac = np.zeros((N, N))
    jacobian(0.3, y, f0, s.S, s.atol(rtol), rtol, np.zeros(s.bout_size), jac)
    rng = np.random.default_rng(2)
    for h in (1e-7, 2.5e-5, 1e-3):
        d = 1.0 / (h * 0.43586652150845900)
        lu, piv = np.zeros((N, N)), np.zeros(N, dtype=np.int64)
        assert w_factor(jac, d, n, lu, piv)
        r = rng.standard_normal(N) * np.abs(f0 + 1e-3)
        u = r.copy()
        w_solve(jac, d, n, lu, piv, u, np.empty(N - n))
        ref = np.linalg.solve(d * np.eye(N) - jac, r)
        # both are exact eliminations up to rounding. Since tc-ffrb has a thrust bearing (a stiff axial film on
        # a light rigid axial coordinate, its torque on dΩ/dt over a small I_p), d I − J has condition numbers
        # of 4e10–4e14 and the forward errors of the two solves differ by up to 5e-5 at h = 1e-7 (7e-9 at
        # 1e-3; 1e-9 everywhere before): check the backward error, the solver's own guarantee, tightly
        A = d * np.eye(N) - jac
        assert np.abs(A @ u - r).max() <= 1e-10 * np.abs(r).max()
        assert np.allclose(u, ref, rtol=1e-4, atol=1e-12 * np.abs(ref).max())
