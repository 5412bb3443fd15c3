"""One compiled entry point for every bearing kind, selected by its kind id (see ``interface``)."""

from numba import njit

from turbobearing.bearings.ball_sfd import ball_sfd_kernel
from turbobearing.bearings.coupling import input_force_kernel
from turbobearing.bearings.floating_ring import floating_ring_kernel
from turbobearing.bearings.interface import BALL_SFD, FLOATING_RING, INPUT_FORCE, LINEAR
from turbobearing.bearings.linear import linear_kernel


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
