"""The axial load path of the ball bearings: rigid preload and the rotor's thrust shared by the pair.

The ball bearings of a model are set up against each other with a rigid (position) preload: at standstill
bearing b carries its preload at the axial displacement δa0_b of its inner race. The shaft's axial shift u
relative to the cartridge then loads the bearings whose contact angle carries shaft load along its sign
(``thrust_direction`` d_b = ±1) and unloads the others, δa_b = δa0_b + d_b u, and at each speed it takes
the value at which the balls carry the thrust T(Ω) (seed 004 Table 1, a cubic spline):

    Σ_b d_b F_b(δa0_b + d_b u, Ω) = T(Ω),

F_b the axial force of bearing b's centred ball set with the centrifugal forces of that speed (under a rigid
preload the centrifugal wedging of the balls between the outer groove and the inner flank raises both
bearings' axial loads with speed). The table's cubic spline meets this balance exactly at its knots and
within ~1 % between them (the force is ~10⁸ N/m stiff in δa). The shaft's axial motion is quasi-static here (the thrust changes over seconds; the rotor has no axial degree of
freedom in the time simulation); δa_b(Ω) goes to each bearing's kernel as a packed spline. The thrust
reaches the housing through the cartridge's axial stop (a Hertz dry contact, seed 004 § 3.4), which each
bearing reports. A bearing whose balls lose their preload under the thrust runs with axial clearance
(seed 004's compressor-side bearing).
"""

from __future__ import annotations

import numpy as np

from turbobearing.errors import ParameterError
from turbobearing.speed_table import SpeedTable, constant_table

N_SPEEDS = 57  # uniform knots of the axial displacement tables (plus the thrust table's own speeds)


def shaft_shift(bearings, speed, thrust, d0=None) -> float:
    """Axial shift u (m, +z) of the shaft relative to the cartridge at which the ball bearings carry
    ``thrust`` (N, +z) at ``speed`` (rad/s); ``d0``: their preload displacements, if known."""
    from scipy.optimize import brentq

    d0 = [b.preload_displacement() for b in bearings] if d0 is None else d0

    def residual(u):
        return sum(b.spec.thrust_direction * b.axial_force(d + b.spec.thrust_direction * u, speed)
                   for b, d in zip(bearings, d0)) - thrust

    step = 1e-6
    lo, hi = -step, step
    for _ in range(60):
        if residual(lo) <= 0.0 <= residual(hi):
            return brentq(residual, lo, hi, xtol=1e-15, rtol=1e-13)
        if residual(lo) > 0.0:
            lo *= 2.0
        if residual(hi) < 0.0:
            hi *= 2.0
    toward = "+z" if thrust > 0 else "-z"
    raise ParameterError(f"a thrust of {thrust:.4g} N toward {toward} at {speed * 30 / np.pi:.0f} rpm finds no ball "
                         f"bearing to carry it: no bearing has thrust_direction = \"{toward}\"")


def set_axial_tables(bearings, thrust=None, speed_max=None) -> None:
    """Give each ``BallSFDBearing`` of a model its axial displacement over speed (0 … ``speed_max``
    rad/s) and the thrust table; ``thrust`` is the model's ``ThrustSpec`` (None: preload alone)."""
    if not bearings:
        return
    table = None if thrust is None else thrust.table
    top = max(speed_max or 0.0, table.speeds[-1] if table is not None else 0.0, 100.0)
    n_table = 0 if table is None else len(table.speeds)
    if n_table > 48:
        raise ParameterError(f"thrust: {n_table} speeds; the ball bearings' axial tables take at most 48")
    speeds = np.linspace(0.0, top, min(N_SPEEDS, 65 - n_table))
    if table is not None:  # the thrust's own knots, where its spline (held beyond its ends) has kinks
        speeds = np.union1d(speeds, np.asarray(table.speeds))
    loads = table(speeds) if table is not None else np.zeros(speeds.size)
    d0 = [b.preload_displacement() for b in bearings]
    shifts = np.array([shaft_shift(bearings, w, t, d0) for w, t in zip(speeds, loads)])
    for b, d in zip(bearings, d0):
        da = d + b.spec.thrust_direction * shifts
        force = [b.axial_force(x, w) for x, w in zip(da, speeds)]
        b.set_axial_tables(SpeedTable(tuple(speeds), tuple(da), "axial").pack(),
                           SpeedTable(tuple(speeds), tuple(force), "axial force").pack())
        b.set_thrust_table(table.pack() if table is not None else constant_table(0.0))
