"""The force-unit tolerances of rosw's step-end defect for velocities (``integrators.force_tolerances``),
against their closed form on a Jacobian built by hand: an undamped 10 kHz mode, a lightly damped 500 Hz
mode, a velocity slaved by a squeeze film (the 5 g journal of jeffcott-heavy at rest, per unit mass) and
a state that is no rate."""

import math

import numpy as np
import pytest

from turbobearing.system.integrators import force_tolerances

W_REF = 2 * math.pi * 2000.0  # the state scales' velocity per displacement


def test_only_slaved_velocities_are_held_to_their_force_units():
    n = 7
    jac = np.zeros((n, n))
    vq = np.full(n, -1, dtype=np.int64)
    atol = np.full(n, 1e-10)
    for q, v, k, c in ((0, 1, (2 * math.pi * 1e4) ** 2, 0.0), (2, 3, (2 * math.pi * 500.0) ** 2, 10.0),
                       (4, 5, 2.327e10, 9.105e9)):
        jac[q, v] = 1.0
        jac[v, q] = -k
        jac[v, v] = -c
        vq[v] = q
        atol[v] = 1e-10 * W_REF
    jac[6, 6] = -5.0  # a temperature: no rate
    tol = np.empty(n)
    force_tolerances(jac, atol, vq, tol)
    # the damping force of the journal's velocity error at most the stiffness force of its position's
    # tolerance: 2.6e-10 m/s, 0.012 N on the 5 g journal
    assert tol[5] == pytest.approx(1e-10 * 2.327e10 / 9.105e9, rel=1e-12)
    others = [0, 1, 2, 3, 4, 6]  # k/c above 2 kHz or no damping; no rates
    assert np.array_equal(tol[others], atol[others])
    force_tolerances(np.zeros((n, n)), atol, vq, tol)  # a fresh (all-zero) Jacobian leaves atol
    assert np.array_equal(tol, atol)
