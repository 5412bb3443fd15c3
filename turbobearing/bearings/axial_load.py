"""Axial load on the rotor: constant + thrust table over speed (the cubic spline of ``speed_table``, seed 004
Table 1) + axial weight + a host input.

Acts as a kernel of its own at its node (no states), so the monolithic model, the FMUs and the
whole-system FMU share it; a host (the whole-system FMU's ``axial_load.force`` input) writes ``P_INPUT``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from turbobearing.bearings.axial import AxialBearing
from turbobearing.bearings.axial_specs import AxialLoadSpec
from turbobearing.bearings.interface import AXIAL_LOAD, KIN_OMEGA, N_FORCE, OUT_FZ
from turbobearing.speed_table import speed_table_value

P_CONST, P_WEIGHT, P_INPUT, P_TABLE, N_HEAD = range(5)  # then the packed thrust table (``speed_table``)
D_THRUST = N_FORCE


@njit(cache=True)
def axial_load_kernel(p, ws, state, kin, dstate, out):
    f = p[P_CONST] + p[P_WEIGHT] + p[P_INPUT]
    if p[P_TABLE] > 0.0:
        f += speed_table_value(p[N_HEAD:], abs(kin[KIN_OMEGA]))
    out[:] = 0.0
    out[OUT_FZ] = f
    out[D_THRUST] = f


class AxialLoad(AxialBearing):
    kind_id = AXIAL_LOAD
    kernel = staticmethod(axial_load_kernel)
    diag_names = ("thrust",)
    diag_units = ("N",)

    def __init__(self, spec: AxialLoadSpec, rotor_mass: float, name: str = "axial_load"):
        spec.check()
        super().__init__(name, spec.node)
        self.spec = spec
        table = spec.table
        self.params = np.concatenate([np.zeros(N_HEAD), np.zeros(0) if table is None else table.pack()])
        self.params[P_CONST] = spec.constant
        self.params[P_WEIGHT] = -rotor_mass * spec.gravity * math.sin(spec.axis_tilt)
        self.params[P_TABLE] = 0.0 if table is None else 1.0

    def travel(self):
        return None  # a load, not a support

    def force(self, speed: float) -> float:
        """The axial load (N) at shaft speed (rad/s), input 0."""
        return self.axial_force(0.0, speed)
