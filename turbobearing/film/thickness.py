"""Film thickness field, its time derivative and the pressure-boundary mask, evaluated per call.

h(theta, z) = c - ex(z) cos(theta) - ey(z) sin(theta) + sum of features of both members, with the
tilt entering as a linear change of the centre offset along the film, ex(z) = ex + z tx and
ey(z) = ey + z ty (tx, ty: small misalignment angles, rad).  This is the physical form of seed 000
Eq. 8: at the film ends the centre offset is changed by (L/2) (tx, ty).

The time derivative is taken in a frame turning at ``omega_f`` about +z (the solver picks the
line-of-centres frame for the quasi-steady mass-conserving model and the inertial frame otherwise):
dh/dt|_f = dh/dt|_inertial + omega_f dh/dtheta.  A feature fixed to a member spinning at w_k moves
at (omega_f - w_k) relative to that frame.

Features on a member are evaluated at inertial angle theta_i - alpha_k (alpha_k: the member's
rotation angle).  A groove's depth is weighted by the fraction of the node's cell [theta_i +- dphi/2]
it covers, so the film changes continuously as a groove turns.  The rate of change of a member's
feature field F_k under rotation, -w_k dF_k/dtheta, uses the same central difference as the wedge
term of the solver: a film seen from the inertial frame and from a frame turning with a grooved
member then gives the same discrete equations (only the smooth eccentric part is differentiated
analytically).

Supply holes are pressure boundaries whose edge the grid does not resolve.  A node whose cell the hole
covers completely holds p_s (mask ``SUPPLY``); a node it covers in part stays a film node with a
supply weight 0 < w < 1 (``SW``), and the solver blends its flow balance with the supply condition,
(1 - w) (flow balance) + w sum(a) (p_s - p) = 0, i.e. a conductance w/(1 - w) sum(a) to the supply.
The weight is the hole's footprint seen through the node's bilinear hat function (the finite-element
"tent" over the neighbouring cells, a partition of unity: the weights of all nodes add up to the hole
area over the cell area).  It is a C1 function of the hole's angle, so a hole turning with the ring
changes the film continuously; a footprint test of the node centres would switch nodes on and off
and make the film force jump hundreds of thousands of times per second at turbocharger ring speeds.
Supply (``fed``) axial grooves still take whole nodes (those at least half inside the arc): on a turning
member they switch nodes like the old holes did (the built-in models have none).
"""

import math

import numpy as np
from numba import njit

from turbobearing.film.geometry import (
    AG_ANGLE, AG_ARC, AG_DEPTH, AG_FED, AG_SURF, AG_Z0, AG_Z1, CG_W, CG_Z, SH_ANGLE, SH_D, SH_SURF, SH_Z,
)
from turbobearing.film.kinematics import TWO_PI

FREE, END, SUPPLY = 0, 1, 2


def z_nodes(n_z):
    """Dimensionless axial node coordinates Z in [-1, 1] (a single node at 0 for the long bearing)."""
    return np.zeros(1) if n_z == 1 else np.linspace(-1.0, 1.0, n_z)


@njit(cache=True)
def _wrap_pi(a):
    """Angle -> (-pi, pi]."""
    return a - TWO_PI * math.floor((a + math.pi) / TWO_PI)


@njit(cache=True)
def _cell_overlap(theta, dphi, start, arc):
    """Length of the intersection of the cell [theta - dphi/2, theta + dphi/2] with the arc
    [start, start + arc] (all periodic copies)."""
    c0 = theta - 0.5 * dphi
    # bring the arc start to within one turn below the cell start
    s = c0 + _wrap_pi(start - c0)
    if s > c0:
        s -= TWO_PI
    tot = 0.0
    for _ in range(3):
        a0 = max(c0, s)
        a1 = min(c0 + dphi, s + arc)
        if a1 > a0:
            tot += a1 - a0
        s += TWO_PI
    return tot


@njit(cache=True)
def film_field(ex, ey, vex, vey, tx, ty, vtx, vty, c, D, L, alpha_in, alpha_out, w_in, w_out, omega_f,
               cos_t, sin_t, zeta, ag, cg, sh, hmap, map_surf, H, Ht, mask, F, SW, keep_features=False):
    """Fill H = h/c, Ht = (dh/dt in the omega_f frame)/c (1/s), the boundary mask and the supply weights
    SW of partly covered hole nodes, all of shape (n_z, n_phi).

    ``hmap``: additive thickness (m) in the map member's frame, or an array of shape (0, 0).
    ``F``: scratch array (2, n_z, n_phi) for the feature fields of the inner and outer member (m).
    ``keep_features``: F, mask and SW still hold the features of the same member angles, D and L (the
    caller knows), so only the smooth part is evaluated again.
    Returns nothing; mask: 0 free, 1 film end (ambient), 2 supply (p_s); SW in [0, 1), 0 off the holes.
    """
    n_z, n = H.shape
    dphi = TWO_PI / n
    R = 0.5 * D
    has_map = hmap.shape[0] == n_z and hmap.shape[1] == n
    for j in range(n_z):
        z = 0.5 * L * zeta[j]
        exz = ex + z * tx
        eyz = ey + z * ty
        vxz = vex + z * vtx
        vyz = vey + z * vty
        for i in range(n):
            ct = cos_t[i]
            st = sin_t[i]
            H[j, i] = 1.0 - (exz * ct + eyz * st) / c
            Ht[j, i] = (-(vxz * ct + vyz * st) + omega_f * (exz * st - eyz * ct)) / c
    # recesses that change the gap (maps, grooves that are not supply grooves); none: no feature field
    any_feature = has_map
    for k in range(ag.shape[0]):
        if ag[k, AG_FED] == 0.0:
            any_feature = True
    if not keep_features:
        _features(L, alpha_in, alpha_out, zeta, ag, cg, sh, hmap, map_surf, any_feature, has_map, R, mask, F, SW)
    # features move with their members: dF/dt|frame = (omega_f - w_k) dF/dtheta (central difference)
    for k in range(2 if any_feature else 0):
        rate = (omega_f - (w_in if k == 0 else w_out)) / (2.0 * dphi * c)
        for j in range(n_z):
            for i in range(n):
                ie = i + 1 if i < n - 1 else 0
                iw = i - 1 if i > 0 else n - 1
                H[j, i] += F[k, j, i] / c
                Ht[j, i] += rate * (F[k, j, ie] - F[k, j, iw])


@njit(cache=True)
def _features(L, alpha_in, alpha_out, zeta, ag, cg, sh, hmap, map_surf, any_feature, has_map, R, mask, F, SW):
    """The feature part of ``film_field``: mask, supply weights and the members' recess fields F."""
    n_z, n = mask.shape
    dphi = TWO_PI / n
    for j in range(n_z):
        for i in range(n):
            mask[j, i] = FREE
            SW[j, i] = 0.0
        if n_z > 1 and (j == 0 or j == n_z - 1):
            for i in range(n):
                mask[j, i] = END
    if any_feature:
        for k in range(2):
            for j in range(n_z):
                for i in range(n):
                    F[k, j, i] = 0.0
    # additive map, rotated with its member (linear periodic interpolation)
    if has_map:
        alpha = alpha_in if map_surf == 0 else alpha_out
        shift = alpha / dphi
        for i in range(n):
            x = i - shift
            x = x - n * math.floor(x / n)
            i0 = int(x) % n
            f = x - math.floor(x)
            i1 = (i0 + 1) % n
            for j in range(n_z):
                F[map_surf, j, i] += (1.0 - f) * hmap[j, i0] + f * hmap[j, i1]
    # axial grooves
    for k in range(ag.shape[0]):
        surf = int(ag[k, AG_SURF])
        alpha = alpha_in if surf == 0 else alpha_out
        start = ag[k, AG_ANGLE] + alpha - 0.5 * ag[k, AG_ARC]
        fed = ag[k, AG_FED] > 0.0
        best = 0
        best_d = 1e300
        any_fed = False
        for i in range(n):
            ov = _cell_overlap(i * dphi, dphi, start, ag[k, AG_ARC])
            if fed:
                dist = abs(_wrap_pi(i * dphi - (start + 0.5 * ag[k, AG_ARC])))
                if dist < best_d:
                    best_d = dist
                    best = i
            if ov <= 0.0:
                continue
            for j in range(n_z):
                z = 0.5 * zeta[j]  # fraction of L
                if n_z > 1 and (z < ag[k, AG_Z0] - 1e-12 or z > ag[k, AG_Z1] + 1e-12):
                    continue
                if fed:
                    if ov >= 0.5 * dphi and mask[j, i] != END:
                        mask[j, i] = SUPPLY
                        any_fed = True
                else:
                    F[surf, j, i] += ag[k, AG_DEPTH] * ov / dphi
        if fed and not any_fed:
            for j in range(n_z):
                z = 0.5 * zeta[j]
                if mask[j, best] != END and (n_z == 1 or ag[k, AG_Z0] - 1e-12 <= z <= ag[k, AG_Z1] + 1e-12):
                    mask[j, best] = SUPPLY
    # circumferential grooves: all nodes whose axial cell is at least half inside the groove
    if n_z > 1:
        rows = np.zeros(n_z, dtype=np.bool_)
        _groove_rows(cg, zeta, rows)
        for j in range(n_z):
            if rows[j]:
                for i in range(n):
                    mask[j, i] = SUPPLY
    # supply holes: footprint seen through each node's hat function (see the module docstring)
    if sh.shape[0] > 0:
        _hole_weights(sh, L, R, alpha_in, alpha_out, zeta, mask, SW)


@njit(cache=True)
def _groove_rows(cg, zeta, rows):
    """Mark the rows of the circumferential grooves: every row whose axial cell is at least half inside
    a groove, or the row nearest to a groove narrower than that."""
    n_z = zeta.size
    dz = 1.0 / (n_z - 1)  # cell height as fraction of L
    for k in range(cg.shape[0]):
        z0 = cg[k, CG_Z] - 0.5 * cg[k, CG_W]
        z1 = cg[k, CG_Z] + 0.5 * cg[k, CG_W]
        hit = False
        best = 0
        best_d = 1e300
        for j in range(1, n_z - 1):
            zc = 0.5 * zeta[j]
            ov = min(zc + 0.5 * dz, z1) - max(zc - 0.5 * dz, z0)
            if abs(zc - cg[k, CG_Z]) < best_d:
                best_d = abs(zc - cg[k, CG_Z])
                best = j
            if ov >= 0.5 * dz - 1e-12:
                hit = True
                rows[j] = True
        if not hit:
            rows[best] = True


def circumferential_groove_rows(cg, zeta):
    """Indices of the rows the circumferential grooves (packed table) hold at the supply pressure."""
    rows = np.zeros(len(zeta), dtype=np.bool_)
    if len(zeta) > 1 and len(cg):
        _groove_rows(np.ascontiguousarray(cg, dtype=float), np.ascontiguousarray(zeta, dtype=float), rows)
    return tuple(int(j) for j in np.flatnonzero(rows))


@njit(cache=True)
def _hat_cdf(u, d):
    """Integral from -inf to u of the unit-area hat of half-width d centred at 0 (C1, piecewise quadratic)."""
    if u <= -d:
        return 0.0
    if u >= d:
        return 1.0
    if u <= 0.0:
        v = (u + d) / d
        return 0.5 * v * v
    v = (d - u) / d
    return 1.0 - 0.5 * v * v


# 4-point Gauss–Legendre on [-1, 1]
_GL_X = (-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526)
_GL_W = (0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538)


@njit(cache=True)
def _hole_weights(sh, L, R, alpha_in, alpha_out, zeta, mask, SW):
    """Add each hole's weight to the free nodes it reaches; a node it covers completely becomes SUPPLY.

    w(i, j) = integral of hat_theta(x - x_i) hat_z(z - z_j) over the hole's disc (hats of unit area,
    half-widths one node spacing): the z integral by Gauss–Legendre over the two halves of the z hat
    cut to the disc, the circumferential one exactly (difference of the hat's integral at the chord
    ends).  Exact in the hole angle for any fixed quadrature, hence smooth as the member turns."""
    n_z, n = mask.shape
    dphi = TWO_PI / n
    dx = R * dphi
    if n_z > 1:
        dz = L / (n_z - 1)
    else:
        dz = 0.0
    for k in range(sh.shape[0]):
        alpha = alpha_in if int(sh[k, SH_SURF]) == 0 else alpha_out
        ac = sh[k, SH_ANGLE] + alpha
        rad = 0.5 * sh[k, SH_D] * L
        zc = sh[k, SH_Z] * L
        reach = int((rad + dx) / dx) + 1  # nodes either side of the centre that the hat can reach
        if 2 * reach + 1 > n:
            reach = (n - 1) // 2
        ic = int(math.floor(_wrap_pi(ac) / dphi + 0.5))
        for j in range(n_z):
            if mask[j, 0] == END and n_z > 1:
                continue
            z_j = 0.5 * L * zeta[j]
            if n_z > 1 and abs(z_j - zc) >= rad + dz:
                continue
            for di in range(-reach, reach + 1):
                i = (ic + di) % n
                if mask[j, i] != FREE:
                    continue
                s_c = R * _wrap_pi(ac - i * dphi)  # hole centre relative to the node, along the surface
                if abs(s_c) >= rad + dx:
                    continue
                if n_z == 1:
                    w = _hat_cdf(s_c + rad, dx) - _hat_cdf(s_c - rad, dx)  # long bearing: a slot along z
                else:
                    w = 0.0
                    for half in range(2):
                        lo = z_j - dz if half == 0 else z_j
                        hi = z_j if half == 0 else z_j + dz
                        lo = max(lo, zc - rad)
                        hi = min(hi, zc + rad)
                        if hi <= lo:
                            continue
                        mid = 0.5 * (lo + hi)
                        hl = 0.5 * (hi - lo)
                        for q in range(4):
                            z = mid + hl * _GL_X[q]
                            a2 = rad * rad - (z - zc) * (z - zc)
                            a = math.sqrt(a2) if a2 > 0.0 else 0.0
                            hat_z = (1.0 - abs(z - z_j) / dz) / dz
                            w += _GL_W[q] * hl * hat_z * (_hat_cdf(s_c + a, dx) - _hat_cdf(s_c - a, dx))
                SW[j, i] += w
    for j in range(n_z):
        for i in range(n):
            if SW[j, i] >= 1.0 - 1e-12:
                mask[j, i] = SUPPLY
                SW[j, i] = 0.0
            elif mask[j, i] != FREE:
                SW[j, i] = 0.0
