"""What the axial kinds (thrust bearing, axial spring/damper, axial load) share: the axial flag, the axial
force at a given collar position, and the rotor's axial equilibrium at the start of a run."""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from turbobearing.bearings.interface import OUT_FZ, Bearing, kinematics
from turbobearing.errors import ParameterError


class AxialBearing(Bearing):
    """Base of the axial kinds; they act on the journal's z DOF only."""

    axial = True

    def axial_start_state(self, z: float, speed: float) -> np.ndarray:
        """The bearing's own states at rest in axial position z (m) and shaft speed (rad/s)."""
        return self.initial_state()

    def axial_force(self, z: float, speed: float, state=None) -> float:
        """Axial force (N) on the journal at position z at rest, states ``state`` (default: axial_start_state)."""
        st = self.axial_start_state(z, speed) if state is None else state
        _, out = self.evaluate(st, kinematics(speed=speed, axial=(z, 0.0, 0.0, 0.0)))
        return float(out[OUT_FZ])

    def travel(self) -> tuple[float, float]:
        """Axial positions (m) between which the support can hold the journal (for the start solve)."""
        return -1e-3, 1e-3


def axial_equilibrium(bearings, speed: float) -> float:
    """The axial position z (m) where the axial forces of ``bearings`` (supports and loads) balance at rest.

    All see the same z (a rigid rotor, or the quasi-static axial shaft of a flexible one). Raises
    ParameterError when the supports cannot hold the loads within their travel.
    """
    supports = [b for b in bearings if b.travel() is not None]
    if not supports:
        if any(abs(b.axial_force(0.0, speed)) > 0.0 for b in bearings):
            raise ParameterError("an axial load needs an [[axial_bearing]] to carry it")
        return 0.0
    lo = max(b.travel()[0] for b in supports)
    hi = min(b.travel()[1] for b in supports)

    def total(z):
        return sum(b.axial_force(z, speed) for b in bearings)

    f_lo, f_hi = total(lo), total(hi)
    if f_lo * f_hi > 0.0:
        raise ParameterError(f"the axial supports cannot balance the axial load at {speed * 30 / np.pi:.0f} rpm within their "
                             f"travel [{lo * 1e6:.1f}, {hi * 1e6:.1f}] µm (net force {f_lo:.3g} N ... {f_hi:.3g} N)")
    return float(brentq(total, lo, hi, xtol=1e-13, rtol=1e-12))
