"""Instantaneous linearisation of a bearing's journal force, compiled: K = −∂F/∂(x, y), C = −∂F/∂(vx, vy)
(and axially k_zz, c_zz) by central differences with the bearing's own states frozen (what a rotor sees
within one step).

One implementation for every caller: ``Bearing.journal_coefficients`` (scripts, tests) and the bearing
FMU, which asks for it every communication step (one compiled call instead of eight kernel calls from
Python: ~15 µs instead of ~56 µs for a floating-ring bearing).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from turbobearing.bearings.dispatch import bearing_kernel
from turbobearing.bearings.interface import KIN_JVZ, KIN_JZ, OUT_FZ


@njit(cache=True)
def journal_coefficients_fd(kind, p, ws, state, kin, dx, dv, k, c, out, dstate):
    """Fill k, c (2×2) from the journal force (inputs KIN_JX..KIN_JVY = 0..3) with steps dx, dv."""
    kp = kin.copy()
    for j in range(4):
        h = dx if j < 2 else dv
        kp[j] = kin[j] + h
        bearing_kernel(kind, p, ws, state, kp, dstate, out)
        fpx = out[0]
        fpy = out[1]
        kp[j] = kin[j] - h
        bearing_kernel(kind, p, ws, state, kp, dstate, out)
        kp[j] = kin[j]
        m = k if j < 2 else c
        m[0, j % 2] = -(fpx - out[0]) / (2.0 * h)
        m[1, j % 2] = -(fpy - out[1]) / (2.0 * h)


def journal_coefficients(bearing, state, kin, ws, k, c, out, dstate, rel_step=1e-4):
    """Fill preallocated k, c (2×2); steps are ``rel_step`` times ``bearing.coefficient_scales(kin)``."""
    dx, dv = bearing.coefficient_scales(kin)
    journal_coefficients_fd(bearing.kind_id, bearing.params, ws, state, kin, dx * rel_step, dv * rel_step,
                            k, c, out, dstate)


@njit(cache=True)
def axial_coefficients_fd(kind, p, ws, state, kin, dz, dv, kc, out, dstate):
    """Fill kc = (k_zz, c_zz) = −∂F_z/∂(z, v_z) of the journal's axial force (inputs KIN_JZ, KIN_JVZ) with
    steps dz, dv, the bearing's states frozen."""
    kp = kin.copy()
    for i in range(2):
        j = KIN_JZ if i == 0 else KIN_JVZ
        h = dz if i == 0 else dv
        kp[j] = kin[j] + h
        bearing_kernel(kind, p, ws, state, kp, dstate, out)
        fp = out[OUT_FZ]
        kp[j] = kin[j] - h
        bearing_kernel(kind, p, ws, state, kp, dstate, out)
        kp[j] = kin[j]
        kc[i] = -(fp - out[OUT_FZ]) / (2.0 * h)


#: axial steps of ``axial_coefficients_fd``: films and Hertz approaches are µm, their rates those at 2 kHz
AXIAL_STEP = 1e-9
AXIAL_RATE_STEP = AXIAL_STEP * 2.0 * np.pi * 2000.0


def axial_coefficients(bearing, state, kin, ws, kc, out, dstate):
    """Fill a preallocated kc (2,) with (k_zz, c_zz) of ``bearing`` at ``kin`` (``axial_coefficients_fd``)."""
    axial_coefficients_fd(bearing.kind_id, bearing.params, ws, state, kin, AXIAL_STEP, AXIAL_RATE_STEP, kc, out, dstate)
