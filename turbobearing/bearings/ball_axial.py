"""The axial load path of the ball bearings: rotor's axial coordinate | balls | cartridge | stop | housing.

Each ball bearing's inner race moves with the rotor's axial coordinate z (the system's z column, shared
with the axial kinds), its outer race with its cartridge (states cartridge.z, cartridge.vz), and the
cartridge rests on its axial stop in the housing on the side toward the bearing's ``thrust_direction``
d = ±1: a Hertz dry contact of crowning radius ``axial_contact_radius_mm`` (seed 004 § 3.4). With
δa = δa0 + d (z − z_c) the inner race's axial displacement relative to the outer race and s = s0 + d z_c
the stop's penetration, the rigid preload P sets δa0 and s0 (F_balls(δa0) = F_stop(s0) = P): at
z = z_c = 0 balls and stop carry the preload, the preload loop closing through the spacer between the
inner races and the housing between the stops. A thrust T on the rotor (``[axial_load]``) moves z until

    Σ_b d_b F_b(δa0_b + d_b (z − z_c,b), Ω) = T(Ω),   F_b(δa_b, Ω) = F_stop(s0_b + d_b z_c,b)   (each b),

so the stops' forces, signed by d_b, sum to the thrust: it reaches the housing through them. F_b is the
ball set's axial force (with the centrifugal forces of the speed; the radial deflection of the journal
adds to it in the time simulation). The compressor-side bearing that the thrust unloads loses its
preload and runs with axial clearance (seed 004), its cartridge then held by the damper film's axial
shear alone until the balls take it up again.
"""

from __future__ import annotations

from scipy.optimize import brentq


def cartridge_position(bearing, z: float, speed: float) -> float:
    """Axial position (m) of ``bearing``'s cartridge at rest with the centred journal at z (m) and shaft
    ``speed`` (rad/s): where the ball set's axial force and the stop's balance."""
    from turbobearing.bearings.ball_sfd import P_DA0, P_S0

    p = bearing.params
    d = bearing.spec.thrust_direction
    da0, s0 = float(p[P_DA0]), float(p[P_S0])

    def residual(w):  # w = d z_c, the stop's penetration beyond s0
        return bearing.ball_set_force(da0 + d * z - w, speed) - bearing.stop_force(s0 + w)

    lo = -s0
    if residual(lo) <= 0.0:  # balls clear of the races: the cartridge just touching its stop
        return d * lo
    hi = lo + 1e-7
    while residual(hi) > 0.0:  # the residual falls with w: the stop presses, the balls unload
        hi = lo + 2.0 * (hi - lo)
    return d * brentq(residual, lo, hi, xtol=1e-16, rtol=1e-13)


def axial_position(bearings, speed: float) -> float:
    """The rotor's axial position z (m) at which ``bearings`` (ball bearings, axial supports and loads;
    others are skipped) balance at rest at ``speed`` (rad/s)."""
    from turbobearing.bearings.axial import axial_equilibrium

    acting = [b for b in bearings if b.axial or getattr(b, "carries_axial", False)]
    return axial_equilibrium(acting, speed) if acting else 0.0
