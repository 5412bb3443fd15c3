"""Axial load on the rotor: constant + thrust table over speed (cubic spline) + axial weight + a host input.

Acts as a kernel of its own at its node (no states), so the monolithic model, the FMUs and the
whole-system FMU share it; a host (the whole-system FMU's ``axial_load.force`` input) writes ``P_INPUT``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from scipy.interpolate import CubicSpline

from turbobearing.bearings.axial import AxialBearing
from turbobearing.bearings.axial_specs import AxialLoadSpec
from turbobearing.bearings.interface import AXIAL_LOAD, KIN_OMEGA, N_FORCE, OUT_FZ

P_CONST, P_WEIGHT, P_INPUT, P_NSEG, N_HEAD = range(5)  # then breakpoints (n + 1), coefficients (4 × n)
D_THRUST = N_FORCE


@njit(cache=True)
def speed_table(p, off, n_seg, speed):
    """The cubic spline at |speed| (rad/s) from breakpoints p[off:off + n + 1] and local coefficients
    (c3, c2, c1, c0) per segment after them; the end values outside the breakpoints."""
    if n_seg == 0:
        return 0.0
    x = abs(speed)
    c = off + n_seg + 1
    if x <= p[off]:
        return p[c + 3]
    if x >= p[off + n_seg]:
        k = n_seg - 1
        d = p[off + n_seg] - p[off + k]
    else:
        k = 0
        while k < n_seg - 1 and x >= p[off + k + 1]:
            k += 1
        d = x - p[off + k]
    a = c + 4 * k
    return ((p[a] * d + p[a + 1]) * d + p[a + 2]) * d + p[a + 3]


@njit(cache=True)
def axial_load_kernel(p, ws, state, kin, dstate, out):
    f = p[P_CONST] + p[P_WEIGHT] + p[P_INPUT] + speed_table(p, N_HEAD, int(p[P_NSEG]), kin[KIN_OMEGA])
    out[:] = 0.0
    out[OUT_FZ] = f
    out[D_THRUST] = f


def pack_speed_table(speeds, forces) -> np.ndarray:
    """[breakpoints, coefficients] of the not-a-knot cubic spline through (speed, force) (empty: none)."""
    if len(speeds) == 0:
        return np.zeros(0)
    if len(speeds) == 2:  # a spline through two points is the line
        sp = CubicSpline(speeds, forces, bc_type="natural")
    else:
        sp = CubicSpline(speeds, forces)
    return np.concatenate([sp.x, sp.c.T.ravel()])


class AxialLoad(AxialBearing):
    kind_id = AXIAL_LOAD
    kernel = staticmethod(axial_load_kernel)
    diag_names = ("thrust",)
    diag_units = ("N",)

    def __init__(self, spec: AxialLoadSpec, rotor_mass: float, name: str = "axial_load"):
        spec.check()
        super().__init__(name, spec.node)
        self.spec = spec
        table = pack_speed_table(spec.speeds, spec.forces)
        self.params = np.concatenate([np.zeros(N_HEAD), table])
        self.params[P_CONST] = spec.constant
        self.params[P_WEIGHT] = -rotor_mass * spec.gravity * math.sin(spec.axis_tilt)
        self.params[P_NSEG] = max(len(spec.speeds) - 1, 0)

    def travel(self):
        return None  # a load, not a support

    def force(self, speed: float) -> float:
        """The axial load (N) at shaft speed (rad/s), input 0."""
        return self.axial_force(0.0, speed)
