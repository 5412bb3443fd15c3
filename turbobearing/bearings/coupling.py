"""A bearing whose force comes from outside (a bearing FMU, through the master), linearised within a
communication step: F = F0 − K (r − r0) − C (v − v0), with r, v the journal motion relative to the housing;
the same along the axis, F_z = F0_z − k_zz (z − z0) − c_zz (v_z − v_z0), where the stand-in acts on the
journal's z (an axial bearing's, or a radial kind that ``carries_axial``, e.g. a ball bearing).

This is the stabilised (implicit) coupling: the rotor integrates against the bearing's current stiffness
and damping instead of a force frozen over the step. The host writes F0, K, C, r0, v0 and the friction
torque into the parameters each communication step (``set_coupling``).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from turbobearing.bearings.interface import (
    INPUT_FORCE, INPUT_FORCE_AXIAL, KIN_HVX, KIN_HVY, KIN_HVZ, KIN_HX, KIN_HY, KIN_HZ, KIN_JVX, KIN_JVY, KIN_JVZ,
    KIN_JX, KIN_JY, KIN_JZ, OUT_FX, OUT_FY, OUT_FZ, OUT_HFX, OUT_HFY, OUT_HFZ, OUT_HTZ, OUT_TZ, Bearing,
)
from turbobearing.errors import ParameterError

(C_FX, C_FY, C_KXX, C_KXY, C_KYX, C_KYY, C_CXX, C_CXY, C_CYX, C_CYY, C_X0, C_Y0, C_VX0, C_VY0, C_TZ,
 C_HFX, C_HFY, C_HTZ, C_FZ, C_KZZ, C_CZZ, C_Z0, C_VZ0, C_HFZ) = range(24)
N_COUPLING = 24


@njit(cache=True)
def input_force_kernel(p, ws, state, kin, dstate, out):
    dx = kin[KIN_JX] - kin[KIN_HX] - p[C_X0]
    dy = kin[KIN_JY] - kin[KIN_HY] - p[C_Y0]
    dvx = kin[KIN_JVX] - kin[KIN_HVX] - p[C_VX0]
    dvy = kin[KIN_JVY] - kin[KIN_HVY] - p[C_VY0]
    fx = p[C_FX] - (p[C_KXX] * dx + p[C_KXY] * dy + p[C_CXX] * dvx + p[C_CXY] * dvy)
    fy = p[C_FY] - (p[C_KYX] * dx + p[C_KYY] * dy + p[C_CYX] * dvx + p[C_CYY] * dvy)
    fz = p[C_FZ] - (p[C_KZZ] * (kin[KIN_JZ] - kin[KIN_HZ] - p[C_Z0]) + p[C_CZZ] * (kin[KIN_JVZ] - kin[KIN_HVZ] - p[C_VZ0]))
    out[:] = 0.0
    out[OUT_FX] = fx
    out[OUT_FY] = fy
    out[OUT_TZ] = p[C_TZ]
    out[OUT_HFX] = p[C_HFX] - (fx - p[C_FX])  # the linearised change reaches the housing with opposite sign
    out[OUT_HFY] = p[C_HFY] - (fy - p[C_FY])
    out[OUT_HTZ] = p[C_HTZ]
    out[OUT_FZ] = fz
    out[OUT_HFZ] = p[C_HFZ] - (fz - p[C_FZ])


class InputForceBearing(Bearing):
    """Stand-in for a bearing computed elsewhere; no states, parameters rewritten every step. ``axial``: it
    stands for an axial bearing (acts on the journal's z only); ``carries_axial``: a radial one that also
    acts on z."""

    kernel = staticmethod(input_force_kernel)

    def __init__(self, name, node, axial=False, carries_axial=False):
        super().__init__(name, node)
        self.axial = bool(axial)
        self.carries_axial = bool(carries_axial) and not self.axial
        self.kind_id = INPUT_FORCE_AXIAL if self.axial else INPUT_FORCE
        self.params = np.zeros(N_COUPLING)

    def set_coupling(self, params_view, force, stiffness, damping, position, velocity, torque=0.0,
                     housing_force=None, housing_torque=0.0):
        """Write one step's lateral linearisation into ``params_view`` (this bearing's slice of the packed
        array; the axial entries 0)."""
        k = np.asarray(stiffness, float)
        c = np.asarray(damping, float)
        vals = np.array([force[0], force[1], *k.ravel(), *c.ravel(), position[0], position[1], velocity[0], velocity[1],
                         torque, *(housing_force if housing_force is not None else (-force[0], -force[1])), housing_torque])
        if not np.all(np.isfinite(vals)):
            raise ParameterError(f"bearing {self.name!r}: coupling inputs must be finite")
        params_view[:] = 0.0
        params_view[:C_FZ] = vals
