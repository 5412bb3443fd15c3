"""One compiled entry point for every bearing kind, selected by its kind id (see ``interface``)."""

from numba import njit

from turbobearing.bearings.axial_linear import axial_linear_kernel
from turbobearing.bearings.axial_load import axial_load_kernel
from turbobearing.bearings.ball_sfd import ball_sfd_kernel, ball_sfd_partials
from turbobearing.bearings.coupling import input_force_kernel
from turbobearing.bearings.floating_ring import floating_ring_kernel
from turbobearing.bearings.interface import AXIAL_LINEAR, AXIAL_LOAD, BALL_SFD, FLOATING_RING, INPUT_FORCE, LINEAR, THRUST
from turbobearing.bearings.linear import linear_kernel
from turbobearing.bearings.thrust import thrust_kernel


@njit(cache=True)
def bearing_kernel(kind, p, ws, state, kin, dstate, out):
    if kind == FLOATING_RING:
        floating_ring_kernel(p, ws, state, kin, dstate, out)
    elif kind == LINEAR:
        linear_kernel(p, ws, state, kin, dstate, out)
    elif kind == INPUT_FORCE:
        input_force_kernel(p, ws, state, kin, dstate, out)
    elif kind == BALL_SFD:
        ball_sfd_kernel(p, ws, state, kin, dstate, out)
    elif kind == THRUST:
        thrust_kernel(p, ws, state, kin, dstate, out)
    elif kind == AXIAL_LINEAR:
        axial_linear_kernel(p, ws, state, kin, dstate, out)
    elif kind == AXIAL_LOAD:
        axial_load_kernel(p, ws, state, kin, dstate, out)


@njit(cache=True)
def bearing_partials(kind, p, ws, state, kin, dstate, out, jac):
    """The kernel call plus its partial derivatives in ``jac`` (``interface``: partials) for the kinds
    that provide them; returns False, having done nothing, for the others (callers difference the kernel)."""
    if kind == BALL_SFD:
        return ball_sfd_partials(p, ws, state, kin, dstate, out, jac)
    return False
