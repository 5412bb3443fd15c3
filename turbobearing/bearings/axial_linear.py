"""Linear axial spring and damper (seed 003's k_a, d_a): F_z = −k_a (z_j − z_h) − d_a (v_j − v_h); no states."""

from __future__ import annotations

import numpy as np
from numba import njit

from turbobearing.bearings.axial import AxialBearing
from turbobearing.bearings.axial_specs import AxialLinearSpec
from turbobearing.bearings.interface import AXIAL_LINEAR, KIN_HVZ, KIN_HZ, KIN_JVZ, KIN_JZ, OUT_FZ, OUT_HFZ, N_FORCE

P_K, P_D, N_P = range(3)
D_DZ = N_FORCE


@njit(cache=True)
def axial_linear_kernel(p, ws, state, kin, dstate, out):
    dz = kin[KIN_JZ] - kin[KIN_HZ]
    f = -(p[P_K] * dz + p[P_D] * (kin[KIN_JVZ] - kin[KIN_HVZ]))
    out[:] = 0.0
    out[OUT_FZ] = f
    out[OUT_HFZ] = -f
    out[D_DZ] = dz


class AxialLinearBearing(AxialBearing):
    kind_id = AXIAL_LINEAR
    kernel = staticmethod(axial_linear_kernel)
    diag_names = ("displacement",)
    diag_units = ("m",)

    def __init__(self, spec: AxialLinearSpec):
        spec.check()
        super().__init__(spec.name, spec.node)
        self.spec = spec
        self.params = np.zeros(N_P)
        self.params[P_K] = spec.stiffness
        self.params[P_D] = spec.damping
