"""Finite-volume Reynolds equation and its Gauss–Seidel SOR solution with cavitation.

Dimensionless form on the (theta, Z) grid, P = (p - p_cav) / (mu (R/c)^2) in 1/s, H = h/c:

    d/dtheta(phi_x H^3 dP/dtheta) + (D/L)^2 d/dZ(phi_z H^3 dP/dZ)
        = 12 d/dtheta[(Om_m Hb + Om_d s phi_s) g] + 12 d(g Hb)/dt

Om_m = (w_in + w_out)/2 - omega_f (mean surface speed in the solution frame), Om_d = (w_in - w_out)/2,
Hb the mean gap (= H for smooth surfaces), s = sigma/c, g the fill ratio.  With the line-of-centres
frame and smooth surfaces this is seed 000 Eqs. 10-12 times (omega_e/2, eps_dot, p_B) combined.

Discretisation (node-centred finite volumes, periodic in theta): face conductances
AE = phi_x H_e^3 / dtheta^2 and AN = (D/L)^2 phi_z H_n^3 / dZ^2 with H at the face the mean of its
two nodes; Couette face coefficient CE = 12 (Om_m Hb_e + Om_d s phi_s) / dtheta, carrying the fill
ratio of the upwind node.  The time term is TA g + TB per node (TA = 12 dHb/dt, TB = 0 for the
Reynolds and quasi-steady models; TA = 12 Hb/dt, TB = -12 (g Hb)_old / dt for the transient
mass-conserving model).

Cavitation models
* Reynolds (Swift–Stieber): g = 1 everywhere, projected SOR with P >= 0.  The rupture boundary gets
  dP/dn = 0 by itself as the grid is refined.
* JFO / Elrod (mass conserving): each node is either full (P > 0, g = 1) or cavitated (P = 0,
  g <= 1).  Per node the update assumes full film first; if that gives P <= 0 the node is set to
  P = 0 and the same balance is solved for g (clipped to [0, 1]).  At convergence this is the
  complementarity P (1 - g) = 0 with exact discrete mass conservation, because all fluxes are face
  fluxes (the approach of Ausas et al. 2009, J. Tribol. 131, written anew here).

The convergence criterion is the largest change of P in a sweep relative to the range of P in the
film, and the largest change of g; both must fall below ``tol``.  Iterations and that final change are reported.

Partly covered supply-hole nodes (weight 0 < w < 1, see ``thickness``) solve the blend
(1 - w) (flow balance) + w sum(a) (P_s - P) = 0 in both models.

Solvers
* ``sor_red_black`` (Reynolds model, finite films): red-black projected SOR on a copy of the field in
  colour-contiguous storage, every colour of a row one unit-stride stream that the compiler turns into
  SIMD code (about 1 ns per node and sweep on AVX2/AVX-512, against 5 ns for the natural layout).  With
  an odd number of circumferential nodes the last column (the periodic seam, where the two colours
  would meet) is a third colour, relaxed after the other two.  The same iteration as the red-black
  ordering of ``sor``, so the same rate.
* ``sor`` (both models, also the long bearing): the general sweep in natural storage.
"""

import math

import numpy as np
from numba import njit, uint64

from turbobearing.film.roughness import mean_gap, phi_s, phi_x, phi_z
from turbobearing.film.thickness import FREE

MODEL_REYNOLDS, MODEL_JFO = 0, 1
_FM = {"nsz", "arcp", "contract", "afn", "reassoc"}  # fast-math flags of the SIMD loops; no nnan/ninf: non-finite inputs stay visible


def optimal_omega(n_phi, n_z, ld, long_bearing=False, supply_rows=(), cavitating=True):
    """SOR factor 2 / (1 + sqrt(1 - rho^2)) from the Jacobi spectral radius rho of the uniform-film
    problem (H = 1) with the film's fixed pressure rows.

    Slowest Jacobi mode: in Z a half sine over the longest run of free rows between the film ends and
    the rows held at the supply pressure (``supply_rows``: circumferential grooves split the film);
    in theta constant (periodic) for a full film, or, for a film that cavitates, a half sine over the
    converging half of the circumference, where a plain film carries its pressure (measured on the
    tc-ffrb films: iterations within 10 % of those at the best factor, against 30-100 % more with the
    full-film factor, which ignores both).
    """
    dphi = 2 * math.pi / n_phi
    a_t = 1.0 / dphi**2
    if long_bearing:
        rho = math.cos(math.pi / n_phi)  # a pressure hump over about half the circumference
    else:
        dz = 2.0 / (n_z - 1)
        a_z = 1.0 / (ld**2 * dz**2)
        fixed = {0, n_z - 1} | {int(j) for j in supply_rows}
        run = longest = 0
        for j in range(n_z):
            run = 0 if j in fixed else run + 1
            longest = max(longest, run)
        if longest == 0:
            return 1.0  # nothing to solve
        rho_z = math.cos(math.pi / (longest + 1))
        rho_t = math.cos(dphi) if cavitating else 1.0  # half sine over pi: phase pi dphi / pi per node
        rho = (2 * a_t * rho_t + 2 * a_z * rho_z) / (2 * a_t + 2 * a_z)
    return 2.0 / (1.0 + math.sqrt(max(1.0 - rho * rho, 1e-12)))


@njit(cache=True)
def coefficients(H, Ht, dl2, om_m, om_d, dt, mold, model, transient, h_floor, rough, s_hat,
                 AE, AN, CE, TA, TB, HB, ID, RR):
    """Face and node coefficients of the discrete equation (arrays preallocated, shape (n_z, n_phi)).

    Also the inverse diagonal ID and, for the Reynolds model, the full right-hand side RR, so that a
    sweep does no division (the Gauss–Seidel recurrence is latency bound)."""
    n_z, n = H.shape
    dphi = 2.0 * math.pi / n
    idphi2 = 1.0 / (dphi * dphi)
    idz2 = 0.0 if n_z == 1 else 1.0 / (2.0 / (n_z - 1)) ** 2
    is_rough = s_hat > 0.0
    if not is_rough and not (model == MODEL_JFO and transient):
        _coefficients_smooth(H.reshape(-1), Ht.reshape(-1), n_z, n, dl2, om_m, h_floor, idphi2, idz2, dphi,
                             AE.reshape(-1), AN.reshape(-1), CE.reshape(-1), TA.reshape(-1), TB.reshape(-1),
                             HB.reshape(-1), ID.reshape(-1), RR.reshape(-1))
        return
    for j in range(n_z):
        for i in range(n):
            h = max(H[j, i], h_floor)
            if is_rough:
                hb, dhb = mean_gap(h / s_hat)
                HB[j, i] = hb * s_hat
            else:
                HB[j, i] = h
                dhb = 1.0
            if model == MODEL_JFO and transient:
                TA[j, i] = 12.0 * HB[j, i] / dt
                TB[j, i] = -12.0 * mold[j, i] / dt
            else:
                TA[j, i] = 12.0 * dhb * Ht[j, i]
                TB[j, i] = 0.0
    for j in range(n_z):
        for i in range(n):
            ie = i + 1 if i < n - 1 else 0
            he = 0.5 * (max(H[j, i], h_floor) + max(H[j, ie], h_floor))
            fx = phi_x(he / s_hat, rough) if is_rough else 1.0
            AE[j, i] = fx * he * he * he * idphi2
            ce = om_m * 0.5 * (HB[j, i] + HB[j, ie])
            if is_rough:
                ce += om_d * s_hat * phi_s(he / s_hat, rough)
            CE[j, i] = 12.0 * ce / dphi
            if j < n_z - 1:
                hn = 0.5 * (max(H[j, i], h_floor) + max(H[j + 1, i], h_floor))
                fz = phi_z(hn / s_hat, rough) if is_rough else 1.0
                AN[j, i] = dl2 * fz * hn * hn * hn * idz2
            else:
                AN[j, i] = 0.0
    for j in range(n_z):
        for i in range(n):
            iw = i - 1 if i > 0 else n - 1
            asum = AE[j, i] + AE[j, iw]
            if n_z > 1:
                asum += AN[j, i] + (AN[j - 1, i] if j > 0 else 0.0)
            ID[j, i] = 1.0 / asum if asum > 0.0 else 0.0
            RR[j, i] = CE[j, i] - CE[j, iw] + TA[j, i] + TB[j, i]


@njit(cache=True, fastmath=_FM)
def _coefficients_smooth(H, Ht, n_z, n, dl2, om_m, h_floor, idphi2, idz2, dphi, AE, AN, CE, TA, TB, HB, ID, RR):
    """``coefficients`` for smooth surfaces and the quasi-steady models on flat arrays: the same values,
    in unit-stride loops (unsigned offsets, the seam node of each row apart) that compile to SIMD code."""
    nn = uint64(n)
    kc = 6.0 * om_m / dphi  # 12 om_m (HB_i + HB_e) / 2 / dphi
    for j in range(n_z):
        b = uint64(j) * nn
        for ii in range(n):
            k = b + uint64(ii)
            h = H[k]
            h = h_floor if h < h_floor else h
            HB[k] = h
            TA[k] = 12.0 * Ht[k]
            TB[k] = 0.0
        for ii in range(n - 1):
            k = b + uint64(ii)
            he = 0.5 * (HB[k] + HB[k + uint64(1)])
            AE[k] = he * he * he * idphi2
            CE[k] = kc * (HB[k] + HB[k + uint64(1)])
        k = b + nn - uint64(1)
        he = 0.5 * (HB[k] + HB[b])
        AE[k] = he * he * he * idphi2
        CE[k] = kc * (HB[k] + HB[b])
    for j in range(n_z):
        b = uint64(j) * nn
        if j < n_z - 1:
            for ii in range(n):
                k = b + uint64(ii)
                hn = 0.5 * (HB[k] + HB[k + nn])
                AN[k] = dl2 * hn * hn * hn * idz2
        else:
            for ii in range(n):
                AN[b + uint64(ii)] = 0.0
    for j in range(n_z):
        b = uint64(j) * nn
        for ii in range(n):
            k = b + uint64(ii)
            kw = k - uint64(1) if ii > 0 else b + nn - uint64(1)
            asum = AE[k] + AE[kw]
            if n_z > 1:
                asum += AN[k] + (AN[k - nn] if j > 0 else 0.0)
            ID[k] = 1.0 / asum if asum > 0.0 else 0.0
            RR[k] = CE[k] - CE[kw] + TA[k] + TB[k]


@njit(cache=True)
def set_boundaries(P, G, mask, p_end, p_supply):
    """Dirichlet values: film ends at ambient, supply features at p_s (both relative to p_cav; a supply
    below the cavitation pressure is held at it: the liquid cannot be below that pressure)."""
    n_z, n = P.shape
    p_supply = max(p_supply, 0.0)
    for j in range(n_z):
        for i in range(n):
            m = mask[j, i]
            if m != FREE:
                P[j, i] = p_end if m == 1 else p_supply
                G[j, i] = 1.0
            elif P[j, i] < 0.0:
                P[j, i] = 0.0


@njit(cache=True)
def sor(P, G, mask, AE, AN, CE, TA, TB, ID, RR, SW, p_supply, model, omega_p, omega_g, tol, max_iter):
    """Gauss–Seidel SOR sweeps until converged; returns (iterations, final relative change).

    Works on flat views (linear index k = j n + i, neighbours k +- 1 and k +- n); the film-end rows
    are Dirichlet and skipped, the periodic seam is handled by the first and last column of a row.
    """
    n_z, n = P.shape
    p = P.reshape(-1)
    g = G.reshape(-1)
    m = mask.reshape(-1)
    ae = AE.reshape(-1)
    an = AN.reshape(-1)
    ce_ = CE.reshape(-1)
    ta = TA.reshape(-1)
    tb = TB.reshape(-1)
    idg = ID.reshape(-1)
    rr = RR.reshape(-1)
    sw = SW.reshape(-1)
    psup = max(p_supply, 0.0)
    two_d = n_z > 1
    j0 = 1 if two_d else 0
    j1 = n_z - 1 if two_d else 1
    jfo = model == 1
    # JFO: natural order in the direction of the Couette flow, so that the fill ratio is carried
    # downstream through a whole line in one sweep; Reynolds: red-black (no recurrence, see below)
    tot = 0.0
    for k in range(ce_.size):
        tot += ce_[k]
    downstream = tot >= 0.0
    nrow = j1 - j0
    change = 0.0
    it = 0
    for it in range(1, max_iter + 1):
        dp = 0.0
        dg = 0.0
        pm = 0.0
        pl = 1e300
        for jc in range(nrow if jfo else 2 * nrow):
            # red-black ordering: nodes of one colour do not depend on each other, so a sweep is not
            # one long latency-bound recurrence (same asymptotic rate as the natural order for this
            # five-point stencil).  With n odd the seam pairs two nodes of one colour; harmless.
            if jfo:
                j = j0 + jc
                i_start, i_step, i_count = (0, 1, n) if downstream else (n - 1, -1, n)
            else:
                color = 0 if jc < nrow else 1
                j = j0 + (jc if color == 0 else jc - nrow)
                i_start = (j + color) & 1
                i_step = 2
                i_count = (n - i_start + 1) // 2
            base = j * n
            for ii in range(i_count):
                i = i_start + ii * i_step
                k = base + i
                if m[k] != 0:
                    continue
                kw = k - 1 if i > 0 else k + n - 1
                ke = k + 1 if i < n - 1 else k - n + 1
                snb = ae[k] * p[ke] + ae[kw] * p[kw]
                if two_d:
                    snb += an[k] * p[k + n] + an[k - n] * p[k - n]
                pk = p[k]
                wk = sw[k]
                if not jfo:
                    pg = (snb - rr[k]) * idg[k]
                    if wk > 0.0:
                        pg = (1.0 - wk) * pg + wk * psup
                    pn = pk + omega_p * (pg - pk)
                    if pn < 0.0:
                        pn = 0.0
                    d = abs(pn - pk)
                    if d > dp:
                        dp = d
                    p[k] = pn
                    if pn > pm:
                        pm = pn
                    if pn < pl:
                        pl = pn
                    continue
                # mass-conserving: the fill ratio travels with the Couette flux (upwind)
                ce = ce_[k]
                cw = ce_[kw]
                fe_const = ce * g[ke] if ce < 0.0 else 0.0  # east-face flux not carried by g_k
                fw_const = cw * g[kw] if cw > 0.0 else 0.0
                alpha = (ce if ce > 0.0 else 0.0) - (cw if cw < 0.0 else 0.0) + ta[k]
                beta = fe_const - fw_const + tb[k]
                pg = (snb - alpha - beta) * idg[k]  # full-film trial, g_k = 1
                if wk > 0.0:
                    pg = (1.0 - wk) * pg + wk * psup
                pn = pk + omega_p * (pg - pk)
                if pn > 0.0:
                    d = abs(pn - pk)
                    if d > dp:
                        dp = d
                    p[k] = pn
                    if pn > pm:
                        pm = pn
                    if pn < pl:
                        pl = pn
                    d = 1.0 - g[k]
                    if d > dg:
                        dg = d
                    g[k] = 1.0
                else:
                    if pk > dp:
                        dp = pk
                    p[k] = 0.0
                    pl = 0.0
                    src = wk / ((1.0 - wk) * idg[k]) * psup if (wk > 0.0 and idg[k] > 0.0) else 0.0
                    gn = (snb - beta + src) / alpha if alpha > 0.0 else 1.0
                    gn = g[k] + omega_g * (gn - g[k])
                    if gn > 1.0:
                        gn = 1.0
                    elif gn < 0.0:
                        gn = 0.0
                    d = abs(gn - g[k])
                    if d > dg:
                        dg = d
                    g[k] = gn
        # relative to the pressure range in the film (a large supply or cavitation offset must not
        # make a small hydrodynamic field look converged)
        span = pm - pl if pm - pl > 1e-9 * pm else pm
        change = dp / span if span > 0.0 else (0.0 if dp == 0.0 else 1.0)
        if dg > change:
            change = dg
        if change <= tol:
            break
    return it, change


# ------------------------------------------------------------------------------------------------
# red-black projected SOR for the Reynolds model in colour-contiguous storage
N_RB_ARRAYS = 14  # p, aE, aW, aN, aS, 1/diag (blended), offset (blended), each for 2 colours


# mass-conserving zebra sweep: per row parity an (n_phi, rows + 2) array of each: P, g, AE east, AE west,
# AN north, AN south, (1 - w)/diag, alpha, 1/alpha, east and west upwind Couette factors, TB, supply
# terms of the full and the cavitated update, free-node flag
(Z_P, Z_G, Z_AEE, Z_AEW, Z_ANN, Z_ANS, Z_IDG, Z_AL, Z_IAL, Z_GE, Z_GW, Z_TB, Z_WPS, Z_SRC, Z_FR) = range(15)
N_Z_ARRAYS = 15


@njit(cache=True)
def rb_scratch_size(n_phi, n_z):
    """Length of the scratch vector ``sor_red_black`` (two colours, then the seam column) and
    ``sor_jfo_zebra`` (two row parities) work in."""
    return max(N_RB_ARRAYS * n_z * (n_phi // 2) + 7 * n_z, N_Z_ARRAYS * n_phi * (n_z + 4))


@njit(cache=True)
def _node_coefficients(P, mask, ID, RR, SW, psup, j, i):
    """(1/diag, offset) of node (j, i): the update is P <- P + omega (snb / diag - offset - P), with the
    supply blend folded in; a Dirichlet node gets (0, -P) and stays where it is."""
    if mask[j, i] != 0:
        return 0.0, -P[j, i]
    w = SW[j, i]
    idg = (1.0 - w) * ID[j, i]
    return idg, idg * RR[j, i] - w * psup


@njit(inline="always")
def _relaxed(pk, snb, idg, q, omega):
    """One over-relaxed Gauss–Seidel update of a node, clamped at zero (Gümbel); NaN stays NaN. Inlined
    in numba's IR, so the unit-stride rows keep their vectorisation and the callers' fastmath flags."""
    pn = pk + omega * (snb * idg - q - pk)
    return 0.0 if pn < 0.0 else pn


@njit(inline="always")
def _measured(dp, pm, pl, pk, pn, free):
    """Convergence bookkeeping of one node update: largest change, range of the free-node pressures."""
    d = abs(pn - pk)
    dp = d if d > dp else dp
    v = pn if free else 0.0
    pm = v if v > pm else pm
    v = pn if free else 1e300
    pl = v if v < pl else pl
    return dp, pm, pl


@njit(cache=True, fastmath=_FM)
def _rb_row(pc, po, aE, aW, aN, aS, idg, q, b, e0, w0, bn, bs, count, omega):
    """Relax ``count`` nodes of one colour in one row; unsigned offsets so that the compiler sees unit
    strides (signed indices carry numba's negative-index wraparound, which defeats vectorisation)."""
    for m in range(count):
        um = uint64(m)
        k = b + um
        snb = aE[k] * po[e0 + um] + aW[k] * po[w0 + um] + aN[k] * po[bn + um] + aS[k] * po[bs + um]
        pc[k] = _relaxed(pc[k], snb, idg[k], q[k], omega)


@njit(cache=True, fastmath=_FM)
def _rb_row_check(pc, po, aE, aW, aN, aS, idg, q, b, e0, w0, bn, bs, count, omega, acc):
    """``_rb_row`` that also gathers the largest change and the range of the free-node pressures."""
    dp = acc[0]
    pm = acc[1]
    pl = acc[2]
    for m in range(count):
        um = uint64(m)
        k = b + um
        snb = aE[k] * po[e0 + um] + aW[k] * po[w0 + um] + aN[k] * po[bn + um] + aS[k] * po[bs + um]
        pk = pc[k]
        pn = _relaxed(pk, snb, idg[k], q[k], omega)
        pc[k] = pn
        dp, pm, pl = _measured(dp, pm, pl, pk, pn, idg[k] > 0.0)
    acc[0] = dp
    acc[1] = pm
    acc[2] = pl


@njit(cache=True)
def _track(pk, pn, idg, acc):
    """Convergence bookkeeping of one node: largest change, range of the free-node pressures."""
    acc[0] = max(acc[0], abs(pn - pk))
    if idg > 0.0:
        acc[1] = max(acc[1], pn)
        acc[2] = min(acc[2], pn)


@njit(cache=True, fastmath=_FM)
def _gather_row(RB, k, Pf, AEf, ANf, IDf, RRf, SWf, maskf, b, i0, hw, n, psup, sz):
    """Colour i0 of the interior row starting at flat index b into RB[k...] (see ``sor_red_black``): the
    pressures, east/west/north/south conductances, and (1/diag, offset) as ``_node_coefficients`` gives
    them (stride-2 loads, which the compiler vectorises; unsigned offsets as in ``_rb_row``)."""
    ub = uint64(b)
    un = uint64(n)
    usz = uint64(sz)
    uk = uint64(k)
    m0 = 1 if i0 == 0 else 0
    for m in range(m0, hw):
        um = uint64(m)
        i = ub + uint64(i0) + uint64(2) * um
        kk = uk + um
        free = maskf[i] == 0
        w = SWf[i]
        idg = (1.0 - w) * IDf[i]
        RB[kk] = Pf[i]
        RB[uint64(2) * usz + kk] = AEf[i]
        RB[uint64(4) * usz + kk] = AEf[i - uint64(1)]
        RB[uint64(6) * usz + kk] = ANf[i]
        RB[uint64(8) * usz + kk] = ANf[i - un]
        RB[uint64(10) * usz + kk] = idg if free else 0.0
        RB[uint64(12) * usz + kk] = (idg * RRf[i] - w * psup) if free else -Pf[i]
    if m0 == 1:
        # node 0: its west neighbour is across the seam
        i = ub
        free = maskf[i] == 0
        w = SWf[i]
        idg = (1.0 - w) * IDf[i]
        RB[uk] = Pf[i]
        RB[uint64(2) * usz + uk] = AEf[i]
        RB[uint64(4) * usz + uk] = AEf[i + un - uint64(1)]
        RB[uint64(6) * usz + uk] = ANf[i]
        RB[uint64(8) * usz + uk] = ANf[i - un]
        RB[uint64(10) * usz + uk] = idg if free else 0.0
        RB[uint64(12) * usz + uk] = (idg * RRf[i] - w * psup) if free else -Pf[i]


@njit(cache=True, fastmath=_FM)
def _scatter_row(Pf, RB, k, b, hw):
    """Inverse of the pressure part of ``_gather_row`` for one colour of one row (natural index b = first node)."""
    for m in range(hw):
        um = uint64(m)
        Pf[uint64(b) + uint64(2) * um] = RB[uint64(k) + um]


@njit(cache=True)
def _rb_gather_row(P, mask, AE, AN, ID, RR, SW, psup, RB, j):
    """Row j of P and of the per-node coefficients into the colour-contiguous storage of ``sor_red_black``
    (both colours and, with n odd, the seam node)."""
    n_z, n = P.shape
    hw = n // 2
    sz = n_z * hw
    Pf = P.reshape(-1)
    for c in range(2):
        i0 = (j + c) & 1
        k = c * sz + j * hw
        if 0 < j < n_z - 1:
            _gather_row(RB, k, Pf, AE.reshape(-1), AN.reshape(-1), ID.reshape(-1), RR.reshape(-1), SW.reshape(-1),
                        mask.reshape(-1), j * n, i0, hw, n, psup, sz)
        else:
            for m in range(hw):
                RB[k + m] = P[j, i0 + 2 * m]
                for f in range(1, 7):
                    RB[2 * f * sz + k + m] = 0.0
                RB[12 * sz + k + m] = -P[j, i0 + 2 * m]
    if n % 2 == 1:
        # the seam column with its coefficients, in the scratch after the two colours
        base = N_RB_ARRAYS * sz
        RB[base + j] = P[j, n - 1]
        if 0 < j < n_z - 1:
            RB[base + n_z + j] = AE[j, n - 1]
            RB[base + 2 * n_z + j] = AE[j, n - 2]
            RB[base + 3 * n_z + j] = AN[j, n - 1]
            RB[base + 4 * n_z + j] = AN[j - 1, n - 1]
            RB[base + 5 * n_z + j], RB[base + 6 * n_z + j] = _node_coefficients(P, mask, ID, RR, SW, psup, j, n - 1)


@njit(cache=True)
def _rb_scatter(P, RB):
    """The pressures in the colour-contiguous storage back into P."""
    n_z, n = P.shape
    hw = n // 2
    sz = n_z * hw
    if n % 2 == 1:
        base = N_RB_ARRAYS * sz
        for j in range(n_z):
            P[j, n - 1] = RB[base + j]
    Pf = P.reshape(-1)
    for c in range(2):
        for j in range(n_z):
            _scatter_row(Pf, RB, c * sz + j * hw, j * n + ((j + c) & 1), hw)


@njit(cache=True)
def _rb_sweep(RB, n_z, n, omega, check, acc):
    """One red-black sweep (both colours, then the seam column) in the storage of ``sor_red_black``; with
    ``check`` it gathers the largest change and the range of the free-node pressures into acc."""
    hw = n // 2
    odd = n % 2 == 1
    sz = n_z * hw
    base = N_RB_ARRAYS * sz
    p_seam = RB[base:base + n_z]
    s_e = RB[base + n_z:base + 2 * n_z]
    s_w = RB[base + 2 * n_z:base + 3 * n_z]
    s_n = RB[base + 3 * n_z:base + 4 * n_z]
    s_s = RB[base + 4 * n_z:base + 5 * n_z]
    s_idg = RB[base + 5 * n_z:base + 6 * n_z]
    s_q = RB[base + 6 * n_z:base + 7 * n_z]
    for c in range(2):
        pc = RB[c * sz:(c + 1) * sz]
        po = RB[(1 - c) * sz:(2 - c) * sz]
        aE = RB[(2 + c) * sz:(3 + c) * sz]
        aW = RB[(4 + c) * sz:(5 + c) * sz]
        aN = RB[(6 + c) * sz:(7 + c) * sz]
        aS = RB[(8 + c) * sz:(9 + c) * sz]
        idg = RB[(10 + c) * sz:(11 + c) * sz]
        q = RB[(12 + c) * sz:(13 + c) * sz]
        for j in range(1, n_z - 1):
            i0 = (j + c) & 1
            b = j * hw
            # the unit-stride run: all nodes but the one at the seam
            m0 = 1 if i0 == 0 else 0
            ub = uint64(b + m0)
            ue = uint64(b + m0 + i0)
            uw = uint64(b + m0 + i0 - 1)
            un = uint64(b + hw + m0)
            us = uint64(b - hw + m0)
            if check:
                _rb_row_check(pc, po, aE, aW, aN, aS, idg, q, ub, ue, uw, un, us, hw - 1, omega, acc)
            else:
                _rb_row(pc, po, aE, aW, aN, aS, idg, q, ub, ue, uw, un, us, hw - 1, omega)
            # the seam node of this row and colour
            if i0 == 0:
                k = uint64(b)
                wrap = p_seam[j] if odd else po[k + uint64(hw - 1)]
                snb = aE[k] * po[k] + aW[k] * wrap
            else:
                k = uint64(b + hw - 1)
                wrap = p_seam[j] if odd else po[uint64(b)]
                snb = aE[k] * wrap + aW[k] * po[k]
            snb += aN[k] * po[k + uint64(hw)] + aS[k] * po[k - uint64(hw)]
            pk = pc[k]
            pn = _relaxed(pk, snb, idg[k], q[k], omega)
            pc[k] = pn
            if check:
                _track(pk, pn, idg[k], acc)
    if odd:
        # seam column n - 1, sequential along z: west (j, n - 2) is the last node of its colour,
        # east (j, 0) the first of its colour
        for j in range(1, n_z - 1):
            pw = RB[((n - 2 + j) & 1) * sz + j * hw + hw - 1]
            pe = RB[(j & 1) * sz + j * hw]
            snb = s_e[j] * pe + s_w[j] * pw + s_n[j] * p_seam[j + 1] + s_s[j] * p_seam[j - 1]
            pk = p_seam[j]
            pn = _relaxed(pk, snb, s_idg[j], s_q[j], omega)
            p_seam[j] = pn
            if check:
                _track(pk, pn, s_idg[j], acc)


@njit(cache=True)
def _relative_change(acc):
    """Largest change relative to the range of the free-node pressures (acc from a check sweep)."""
    dp, pm, pl = acc[0], acc[1], acc[2]
    span = pm - pl if pm - pl > 1e-9 * pm else pm
    return dp / span if span > 0.0 else (0.0 if dp == 0.0 else 1.0)


@njit(cache=True)
def _next_check(it, change, it_prev, change_prev, tol):
    """Sweep of the next convergence check: after as many sweeps as the geometric rate between the last
    two checks says are still needed (at least 2, at most 24; 4 after the first check)."""
    jump = 4
    if it_prev > 0 and 0.0 < change < change_prev:
        rate = math.log(change / change_prev) / (it - it_prev)  # < 0
        need = math.log(tol / change) / rate
        jump = 24 if need > 24.0 else (2 if need < 2.0 else int(math.ceil(need)))
    return it + jump


@njit(cache=True)
def sor_red_black(P, mask, AE, AN, ID, RR, SW, p_supply, omega, tol, max_iter, RB):
    """Projected red-black SOR of the Reynolds model (n_z >= 3); returns (iterations, final change).

    Same equations, boundary handling and convergence measure as ``sor`` for the Reynolds model.  The
    measure (two reductions over the film) costs three times a plain sweep, which the compiler turns
    into SIMD code only without them, so it is not taken every sweep: from the change at the last two
    checks the geometric rate of the iteration predicts how many sweeps are still needed, and the next
    check comes after that many (at least 2, at most 24; the first after one sweep, then after 4 more).  The result is the same
    deterministic function of the inputs and the warm start; it may do a few sweeps more than needed,
    never fewer.  ``RB``: scratch of ``rb_scratch_size``.

    Colour c of row j holds the nodes i = i0 + 2 m (i0 = (j + c) mod 2, m < hw = n // 2) in
    RB[c sz + j hw + m]; their east/west neighbours are m + i0 and m + i0 - 1 of the other colour in
    the same row, north/south neighbours m of the other colour in the rows above and below.  One node
    per row and colour wraps around the periodic seam: with n odd it meets the seam column n - 1 (a
    third colour, relaxed in natural storage after the other two), with n even the other colour's
    first or last node.
    """
    n_z, n = P.shape
    psup = max(p_supply, 0.0)
    for j in range(n_z):
        _rb_gather_row(P, mask, AE, AN, ID, RR, SW, psup, RB, j)
    acc = np.zeros(3)
    it = 0
    change = 1.0
    next_check = 1  # a warm start that already solves the problem costs one sweep
    it_prev = 0
    change_prev = 0.0
    for it in range(1, max_iter + 1):
        check = it >= next_check or it == max_iter
        acc[0] = 0.0
        acc[1] = 0.0
        acc[2] = 1e300
        _rb_sweep(RB, n_z, n, omega, check, acc)
        if check:
            change = _relative_change(acc)
            if change <= tol:
                break
            next_check = _next_check(it, change, it_prev, change_prev, tol)
            it_prev = it
            change_prev = change
    _rb_scatter(P, RB)
    return it, change


@njit(cache=True, fastmath=_FM)
def _jfo_zebra_rows(ZS, b, bo, w, wo, n, c0, cnt, off_s, downstream, omega_p, omega_g, acc):
    """One pass of ``sor_jfo_zebra`` over the rows of one parity (columns c0 .. c0 + cnt of its arrays at
    ZS[b ...], the other parity's at ZS[bo ...]), node by node in the flow direction, all rows at once."""
    sz = n * w
    szo = n * wo
    X = ZS[b + Z_P * sz:b + (Z_P + 1) * sz]
    Gf = ZS[b + Z_G * sz:b + (Z_G + 1) * sz]
    AEE = ZS[b + Z_AEE * sz:b + (Z_AEE + 1) * sz]
    AEW = ZS[b + Z_AEW * sz:b + (Z_AEW + 1) * sz]
    ANN = ZS[b + Z_ANN * sz:b + (Z_ANN + 1) * sz]
    ANS = ZS[b + Z_ANS * sz:b + (Z_ANS + 1) * sz]
    IDG = ZS[b + Z_IDG * sz:b + (Z_IDG + 1) * sz]
    AL = ZS[b + Z_AL * sz:b + (Z_AL + 1) * sz]
    IAL = ZS[b + Z_IAL * sz:b + (Z_IAL + 1) * sz]
    GE = ZS[b + Z_GE * sz:b + (Z_GE + 1) * sz]
    GW = ZS[b + Z_GW * sz:b + (Z_GW + 1) * sz]
    TBv = ZS[b + Z_TB * sz:b + (Z_TB + 1) * sz]
    WPS = ZS[b + Z_WPS * sz:b + (Z_WPS + 1) * sz]
    SRC = ZS[b + Z_SRC * sz:b + (Z_SRC + 1) * sz]
    FR = ZS[b + Z_FR * sz:b + (Z_FR + 1) * sz]
    Xo = ZS[bo + Z_P * szo:bo + (Z_P + 1) * szo]
    dp = acc[0]
    pm = acc[1]
    pl = acc[2]
    dg = acc[3]
    uw = uint64(w)
    for ii in range(n):
        i = ii if downstream else n - 1 - ii
        iw = i - 1 if i > 0 else n - 1
        ie = i + 1 if i < n - 1 else 0
        k0 = uint64(i) * uw + uint64(c0)
        kw0 = uint64(iw) * uw + uint64(c0)
        ke0 = uint64(ie) * uw + uint64(c0)
        ks0 = uint64(i) * uint64(wo) + uint64(c0 + off_s)
        for m in range(cnt):
            um = uint64(m)
            k = k0 + um
            ks = ks0 + um
            pk = X[k]
            gk = Gf[k]
            snb = AEE[k] * X[ke0 + um] + AEW[k] * X[kw0 + um] + ANN[k] * Xo[ks + uint64(1)] + ANS[k] * Xo[ks]
            beta = GE[k] * Gf[ke0 + um] - GW[k] * Gf[kw0 + um] + TBv[k]
            pn = pk + omega_p * ((snb - AL[k] - beta) * IDG[k] + WPS[k] - pk)  # full-film trial
            gc = (snb - beta) * IAL[k] + SRC[k]  # the fill that balances the node's flows at P = 0
            gn = gk + omega_g * (gc - gk)
            gn = 1.0 if gn > 1.0 else (0.0 if gn < 0.0 else gn)
            full = pn > 0.0
            fr = FR[k] > 0.0
            pn = (pn if full else 0.0) if fr else pk
            gn = (1.0 if full else gn) if fr else gk
            X[k] = pn
            Gf[k] = gn
            dp, pm, pl = _measured(dp, pm, pl, pk, pn, fr)
            d = abs(gn - gk)
            dg = d if d > dg else dg
    acc[0] = dp
    acc[1] = pm
    acc[2] = pl
    acc[3] = dg


@njit(cache=True)
def sor_jfo_zebra(P, G, mask, AE, AN, CE, TA, TB, ID, SW, p_supply, omega_p, omega_g, tol, max_iter, ZS):
    """The mass-conserving (JFO) sweep of ``sor`` in zebra order (n_z >= 3); returns (iterations, change).

    The same node update as ``sor`` (full-film trial, else P = 0 and the fill ratio from the node's flow
    balance, upwinded Couette fluxes, supply blend) and the same order along each row, node by node in
    the direction of the Couette flow, so that the fill is carried through a cavitated arc in one
    sweep; but the rows of one parity (odd, then even) are relaxed together: rows of one parity do not
    touch each other, so their nodes at one angle are independent and the processor overlaps their
    updates, where ``sor`` waits for each node's predecessor (the loop stays scalar: the reductions of
    the convergence measure keep the compiler from SIMD code; storing the changes instead and reducing
    them apart was measured no faster).  Rows side by side in per-parity arrays of
    (n_phi, rows + 2) (a never-written padding column at either end); per-node constants of the update
    (alpha, 1/alpha, upwind factors, supply terms) are set up once.  Same convergence measure as
    ``sor``; ``ZS``: scratch of ``rb_scratch_size``."""
    n_z, n = P.shape
    psup = max(p_supply, 0.0)
    tot = 0.0
    for j in range(n_z):
        for i in range(n):
            tot += CE[j, i]
    downstream = tot >= 0.0
    wd = ((n_z + 1) // 2 + 2, n_z // 2 + 2)
    base = (0, N_Z_ARRAYS * n * wd[0])
    ZS[:N_Z_ARRAYS * n * (wd[0] + wd[1])] = 0.0
    for j in range(n_z):
        k0, w, sz = _zebra_place(j, n, wd, base)
        for i in range(n):
            k = k0 + i * w
            ZS[k + Z_P * sz] = P[j, i]
            ZS[k + Z_G * sz] = G[j, i]
            if 0 < j < n_z - 1 and mask[j, i] == FREE:
                iw = i - 1 if i > 0 else n - 1
                wk = SW[j, i]
                ce = CE[j, i]
                cw = CE[j, iw]
                alpha = (ce if ce > 0.0 else 0.0) - (cw if cw < 0.0 else 0.0) + TA[j, i]
                ZS[k + Z_AEE * sz] = AE[j, i]
                ZS[k + Z_AEW * sz] = AE[j, iw]
                ZS[k + Z_ANN * sz] = AN[j, i]
                ZS[k + Z_ANS * sz] = AN[j - 1, i]
                ZS[k + Z_IDG * sz] = (1.0 - wk) * ID[j, i]
                ZS[k + Z_AL * sz] = alpha
                ZS[k + Z_GE * sz] = ce if ce < 0.0 else 0.0
                ZS[k + Z_GW * sz] = cw if cw > 0.0 else 0.0
                ZS[k + Z_TB * sz] = TB[j, i]
                ZS[k + Z_WPS * sz] = wk * psup
                src = wk / ((1.0 - wk) * ID[j, i]) * psup if (wk > 0.0 and ID[j, i] > 0.0) else 0.0
                if alpha > 0.0:
                    ZS[k + Z_IAL * sz] = 1.0 / alpha
                    ZS[k + Z_SRC * sz] = src / alpha
                else:
                    ZS[k + Z_SRC * sz] = 1.0  # no outflow to balance: full
                ZS[k + Z_FR * sz] = 1.0
    acc = np.zeros(4)
    it = 0
    change = 1.0
    for it in range(1, max_iter + 1):
        acc[0] = 0.0
        acc[1] = 0.0
        acc[2] = 1e300
        acc[3] = 0.0
        for c in (1, 0):
            lo = 1 if c == 1 else 2
            hi = n_z - 2 if (n_z - 2) % 2 == c else n_z - 3
            if hi < lo:
                continue
            c0 = lo // 2 + 1
            _jfo_zebra_rows(ZS, base[c], base[1 - c], wd[c], wd[1 - c], n, c0, hi // 2 + 1 - c0 + 1,
                            0 if c == 1 else -1, downstream, omega_p, omega_g, acc)
        change = max(_relative_change(acc), acc[3])
        if change <= tol:
            break
    for j in range(n_z):
        k0, w, sz = _zebra_place(j, n, wd, base)
        for i in range(n):
            P[j, i] = ZS[k0 + i * w + Z_P * sz]
            G[j, i] = ZS[k0 + i * w + Z_G * sz]
    return it, change


@njit(cache=True)
def _zebra_place(j, n, wd, base):
    """(index of node (j, 0) in its parity's first array, row width, array size) in ``sor_jfo_zebra``'s
    storage; node (j, i) is i widths further."""
    c = j & 1
    return base[c] + j // 2 + 1, wd[c], n * wd[c]


@njit(cache=True)
def supply_injection(P, G, mask, AE, AN, CE, TA, TB, RR, SW, model):
    """Sum over the partly covered supply nodes of what they inject, -(node flow balance), in the
    solver's units (times c R dphi/12 and the row width it is m^3/s).  Reynolds model: the balance of
    the solved equation (full film; a node held at the cavitation pressure injects nothing); JFO: the
    upwinded balance with the fill ratio, so the mass balance of the film stays exact."""
    n_z, n = P.shape
    two_d = n_z > 1
    tot = 0.0
    for j in range(n_z):
        for i in range(n):
            if mask[j, i] != FREE or SW[j, i] <= 0.0:
                continue
            iw = i - 1 if i > 0 else n - 1
            ie = i + 1 if i < n - 1 else 0
            pk = P[j, i]
            snb = AE[j, i] * P[j, ie] + AE[j, iw] * P[j, iw]
            asum = AE[j, i] + AE[j, iw]
            if two_d:
                snb += AN[j, i] * P[j + 1, i] + AN[j - 1, i] * P[j - 1, i]
                asum += AN[j, i] + AN[j - 1, i]
            if model == MODEL_JFO:
                ce = CE[j, i]
                cw = CE[j, iw]
                out = ce * (G[j, i] if ce > 0.0 else G[j, ie]) - cw * (G[j, iw] if cw > 0.0 else G[j, i])
                r = snb - asum * pk - out - (TA[j, i] * G[j, i] + TB[j, i])
            else:
                if pk <= 0.0:
                    continue
                r = snb - asum * pk - RR[j, i]
            tot -= r
    return tot


@njit(cache=True)
def streamer_fill(P, G, mask, CE):
    """Fill ratio behind the rupture line for the Reynolds model (post-processing).

    Under the Reynolds condition no pressure flow leaves the cavitated zone, so the oil travels as
    Couette streamers: the face flux CE g is carried on unchanged, g_i = CE_w g_(i-1) / CE_e, marching
    downstream from the last full-film node of each circumferential line.  A line without any
    full-film node keeps g = 1 (the model cannot tell).
    """
    n_z, n = P.shape
    for j in range(n_z):
        tot = 0.0
        start = -1
        cav = False
        for i in range(n):
            G[j, i] = 1.0
            tot += CE[j, i]
            full = P[j, i] > 0.0 or mask[j, i] != FREE
            if start < 0 and full:
                start = i
            cav = cav or not full
        if start < 0 or tot == 0.0 or not cav:
            continue
        if tot > 0.0:
            ip = start
            i = start + 1 if start < n - 1 else 0
            for _ in range(n - 1):
                if mask[j, i] == FREE and P[j, i] <= 0.0:
                    fout = CE[j, i]
                    g = CE[j, ip] * G[j, ip] / fout if fout > 0.0 else 1.0
                    G[j, i] = min(max(g, 0.0), 1.0)
                ip = i
                i = i + 1 if i < n - 1 else 0
        else:
            ip = start
            i = start - 1 if start > 0 else n - 1
            for _ in range(n - 1):
                if mask[j, i] == FREE and P[j, i] <= 0.0:
                    iw = i - 1 if i > 0 else n - 1
                    fout = -CE[j, iw]
                    g = -CE[j, i] * G[j, ip] / fout if fout > 0.0 else 1.0
                    G[j, i] = min(max(g, 0.0), 1.0)
                ip = i
                i = i - 1 if i > 0 else n - 1
