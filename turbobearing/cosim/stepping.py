"""One communication step of a component's compiled system: the integrator call, its failure as a clear
error, and the first internal step of the next call. Shared by the bearing, rotor and turbocharger
components."""

from __future__ import annotations

import numpy as np

from turbobearing.errors import TurbobearingError
from turbobearing.system import integrators as I

# no records inside a communication step: a one-row buffer and the next sampling time at infinity
_NO_RECORD = (np.array([np.inf]), np.zeros(1), np.zeros((1, 1)))


def advance(y, t, h, h_int, S, atol, rtol, bout, stats, work=None, what="component", hint=""):
    """Integrate y from t to t + h (rosw keeping ``work`` across calls; dopri5 if ``work`` is None) and
    return the first internal step for the next call: this call's mean step (the last step, cut short to
    land on t + h, is often tiny and would make every call start small)."""
    t_end = t + h
    steps0 = stats[I.STAT_STEPS]
    t_rec, rec_t, rec = _NO_RECORD
    args = (y, t, t_end, min(h_int, h), S, atol, rtol, h, np.inf, t_rec, rec_t, rec, bout, stats)
    tt, _, _, status = I.rosw_work(*args, *work) if work is not None else I.dopri5(*args)
    if status == I.STATUS_NONFINITE or (status == I.STATUS_UNDERFLOW and t_end - tt > 1e-12 * max(1.0, abs(t_end))):
        cause = "non-finite state" if status == I.STATUS_NONFINITE else "step size underflow"
        raise TurbobearingError(f"{what}: internal integration failed at t = {tt:.9g} s ({cause}){hint}")
    return 2.0 * h / max(stats[I.STAT_STEPS] - steps0, 1.0)
