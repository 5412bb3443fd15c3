"""One communication step of a component's compiled system: the integrator call, its failure as a clear
error, the work limit, and the first internal step of the next call. Shared by the bearing, rotor and
turbocharger components.

The work limit (parameter ``solver.max_steps``, ``MAX_STEPS`` by default): a communication step that needs
more internal steps (accepted or rejected) stops there and is refused (fmi2Discard, the state as before
it). At 5 µs a bearing takes 1-6 internal steps, the rotor 1-3, the whole-system FMU at 100 µs 2-10;
absurd inputs (a journal at 1 km/s) made one doStep run 30-48 s before.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from turbobearing.cosim.component import Var
from turbobearing.errors import TurbobearingError
from turbobearing.system import integrators as I

MAX_STEPS = 500


class WorkLimitError(TurbobearingError):
    """A communication step needed more internal steps than ``solver.max_steps``."""


def max_steps_var() -> Var:
    return Var("solver.max_steps", "parameter", "1",
               "work limit: internal integration steps (accepted or rejected) one communication step may take; "
               "a step that needs more is refused (fmi2Discard)", MAX_STEPS, type="Integer", lo=1, hi=10**9)

# no records inside a communication step: a one-row buffer and the next sampling time at infinity
NO_RECORD = (np.array([np.inf]), np.zeros(1), np.zeros((1, 1)))


# Simulated time a component's rosw Jacobian is kept across communication steps (``advance``'s ``jac_clock``).
# rosw refreshes it every JAC_AGE internal steps, tuned for the monolithic run's steps of ~30-130 µs; a
# bearing at 5 µs communication steps takes one internal step per call, so that rule renewed its
# Jacobian every 15 µs of simulated time (15 kernel calls and 3 right-hand sides, about as much as the
# step itself). Kept for 50 µs it is as fresh, in simulated time, as the monolithic run's.
JAC_INTERVAL = 50e-6


def new_jac_clock() -> np.ndarray:
    """Simulated time since the Jacobian in a rosw work was computed (in an array: restored in place)."""
    return np.zeros(1)


@njit(cache=True)
def finish_call(stats, steps0, jacs0, h, jac_clock, wst, keep_jacobian):
    """After a communication step's integrator call (``stats`` counted from ``steps0`` steps and ``jacs0``
    Jacobians): the first internal step of the next call, this call's mean step (the last step, cut short
    to land on t + h, is often tiny and would make every call start small); with ``keep_jacobian`` the
    rosw Jacobian's age by simulated time (``JAC_INTERVAL``; a Jacobian made in this call is counted from
    the call's start: it is made at its first step unless a rejection renewed it later)."""
    if keep_jacobian:
        jac_clock[0] = h if stats[I.STAT_NJAC] > jacs0 else jac_clock[0] + h
        # the relative margin: a host's step sizes differ in their last bits (libcosim's from integer
        # nanoseconds), and the count of steps to a renewal must not depend on that rounding
        wst[I.W_AGE] = float(I.JAC_AGE) if jac_clock[0] >= JAC_INTERVAL * (1.0 - 1e-9) else 0.0
    return 2.0 * h / max(stats[I.STAT_STEPS] - steps0, 1.0)


def check_status(status, t, h, tt, max_steps, what, hint) -> None:
    """Raise the error of an integrator ``status`` for the communication step from t (size h) that
    stopped at ``tt`` (nothing for a completed step)."""
    t_end = t + h
    if status == I.STATUS_BUDGET:
        raise WorkLimitError(f"{what}: the step from t = {t:.9g} s (h = {h:.6g} s) needed more than {max_steps:g} internal "
                             f"steps and stopped at t = {tt:.9g} s (parameter solver.max_steps = {max_steps:g}); the "
                             f"inputs ask for an extremely fine integration{hint or ''}")
    if status == I.STATUS_NONFINITE or (status == I.STATUS_UNDERFLOW and not completed(t_end, tt)):
        cause = "non-finite state" if status == I.STATUS_NONFINITE else "step size underflow"
        raise TurbobearingError(f"{what}: internal integration failed at t = {tt:.9g} s ({cause}){hint}")


@njit(cache=True)
def completed(t_end, tt):
    """An integration that stopped at ``tt`` reached ``t_end`` (to rounding)."""
    return t_end - tt <= 1e-12 * max(1.0, abs(t_end))


def advance(y, t, h, h_int, S, atol, rtol, bout, stats, work=None, what="component", hint="", max_steps=np.inf,
            jac_clock=None):
    """Integrate y from t to t + h (rosw keeping ``work`` across calls; dopri5 if ``work`` is None) in at
    most ``max_steps`` internal steps and return the first internal step for the next call
    (``finish_call``). ``jac_clock`` (``new_jac_clock``): keep the Jacobian for ``JAC_INTERVAL`` of
    simulated time across calls (rosw still renews it after a rejected step)."""
    steps0 = stats[I.STAT_STEPS]
    jacs0 = stats[I.STAT_NJAC]
    t_rec, rec_t, rec = NO_RECORD
    args = (y, t, t + h, min(h_int, h), S, atol, rtol, h, np.inf, t_rec, rec_t, rec, bout, stats)
    stats[I.STAT_BUDGET] = max_steps
    try:
        tt, _, _, status = I.rosw_work(*args, *work) if work is not None else I.dopri5(*args)
    finally:
        stats[I.STAT_BUDGET] = np.inf
    check_status(status, t, h, tt, max_steps, what, hint)
    keep = jac_clock is not None and work is not None
    return finish_call(stats, steps0, jacs0, h, jac_clock if keep else _NO_CLOCK, work[3] if keep else _NO_CLOCK, keep)


_NO_CLOCK = np.zeros(1)
