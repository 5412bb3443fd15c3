"""Direct Reynolds film kernel: a finite-difference solution at every call, warm-started.

    reynolds_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out)

Same inputs and outputs as every film kernel (see ``turbobearing.film``).  ``prm, ws =
pack_reynolds(geometry, grid, ...)``: ``prm`` is a tuple of read-only arrays (settings, grid
trigonometry, feature tables, thickness map, roughness block), ``ws`` a tuple of arrays the kernel
works in: the pressure and fill-ratio fields kept from the previous call (the warm start), the
film-thickness and coefficient fields, and a small ``aux`` vector with per-call extras the common
signature has no room for:

=========  ==================================================================================
aux index  meaning (set with the helpers below, default 0)
=========  ==================================================================================
A_TX/TY    tilt of the inner axis relative to the outer one, d(ex)/dz, d(ey)/dz (rad)
A_VTX/VTY  tilt rates (rad/s)
A_ALPHA_*  rotation angles of the inner / outer member (rad): where their grooves, holes and maps are
A_DT       time step for the transient mass-conserving model (s); 0 = quasi-steady
A_CALLS    calls so far, A_SWEEPS solver sweeps so far, A_HITS calls answered from the memo, A_NEAR
           calls solved as near calls (below), A_NEAR_SWEEPS their sweeps, A_REFINE reference
           refinements, A_SCALED near calls answered along an earlier one's direction (counters the
           kernel increments; for benchmarks)
A_MEMO     1 when the memo below holds the inputs and outputs of the last solve (0 after ``commit``)
=========  ==================================================================================

Memo: a call with exactly the inputs of the previous one (all arguments and the aux settings above)
returns that call's outputs without solving (``N_ITER`` = 0).  A finite-difference Jacobian perturbs
one state at a time, and most of the films of a rotor do not see most of the states (a journal
position moves one inner film; the rotor's modal coordinates move none): those films are answered from
the memo, exactly as their unperturbed solution, instead of re-running a converged solver.

Two tolerances (``tol_far`` > ``tol``): a finite-difference Jacobian needs the change of the film
force between the unperturbed and a perturbed call to a few digits, where the perturbation is ~1e-8 of
the clearance (so the solution error must be ~1e-11 of the pressure), while a time step only needs the
force itself to far fewer digits.  So a call is solved to ``tol_far`` and becomes the *reference*,
unless it is *near* the reference (every input within ``NEAR`` of the reference's, relative to its
scale: clearance for positions, clearance times surface speed for velocities, ...).  A near call is
solved to ``tol`` from the reference solution refined to ``tol`` (refined once, at the first near
call) and answered as the reference's outputs plus the change between the two refined solutions; a
near call whose input change is a multiple of an earlier near call's (a journal and a ring position
move an inner film's eccentricity alike) is answered by scaling that call's change, without a solve.  The
outputs are then one smooth function of the inputs around the reference, with the reference's error
(of order ``tol_far``) as a constant offset that cancels in every difference quotient.  With
``tol_far = tol`` (the default) every call is solved alike.

Cavitation per film: ``'reynolds'`` (Swift–Stieber, p >= p_cav) or ``'jfo'`` (mass conserving, fill
ratio).  The JFO model runs quasi-steady in the line-of-centres frame (d g/dt = 0 there: exact for
steady whirl, the common choice in rotor-dynamic time integration) unless a time step is set; then it
is transient (Elrod-type history, inertial frame): call ``commit(ws)`` after each accepted step so
that the film content of that step becomes the history of the next.

Warm start: the fields in ``ws`` are the initial guess of the next call; the number of iterations
and the final relative change are reported in ``out[N_ITER]`` and ``out[RESIDUAL]``.
"""

import math

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError, check_range
from turbobearing.film import outputs as o
from turbobearing.film.contact import C_KE, C_MU, C_SIGMA, N_CONTACT, pack_contact
from turbobearing.film.geometry import OUTER, FilmGeometry, Grid, _surface, check_geometry, check_grid, pack_features
from turbobearing.film.kinematics import TWO_PI, film_power, line_of_centres
from turbobearing.film.loads import integrate
from turbobearing.film.reynolds import (
    MODEL_JFO, MODEL_REYNOLDS, coefficients, optimal_omega, rb_scratch_size, set_boundaries, sor, sor_jfo_zebra, sor_red_black,
    streamer_fill, supply_injection,
)
from turbobearing.film.roughness import N_ROUGH, R_SIGMA, pack_roughness
from turbobearing.film.thickness import circumferential_groove_rows, film_field, z_nodes

# settings vector prm[0]
(F_MODEL, F_P_CAV, F_TOL, F_MAX_ITER, F_OMEGA_P, F_OMEGA_G, F_H_FLOOR, F_FULL_SHEAR, F_MAP_SURF, F_TOL_FAR,
 F_SOLVER, F_CONTACT) = range(12)
SOLVERS = ("ordered", "natural")  # F_SOLVER: red-black (Reynolds) / zebra (JFO) sweeps, or reynolds.sor for both
N_SETTINGS = F_CONTACT + N_CONTACT
# aux vector ws[-1]
(A_TX, A_TY, A_VTX, A_VTY, A_ALPHA_IN, A_ALPHA_OUT, A_DT, A_MOLD_OK, A_CALLS, A_SWEEPS, A_HITS, A_MEMO, A_NEAR,
 A_NEAR_SWEEPS, A_REFINE, A_REF, A_REF_TIGHT, A_FEAT, A_FEAT_AI, A_FEAT_AO, A_FEAT_D, A_FEAT_L, A_NSLOT,
 A_SCALED) = range(24)
# key of a call: ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, then aux[A_TX:A_DT + 1]
(K_EX, K_EY, K_VX, K_VY, K_WI, K_WO, K_D, K_L, K_C, K_MU, K_PS, K_TX, K_TY, K_VTX, K_VTY, K_AI, K_AO,
 K_DT) = range(18)
N_MEMO_KEY = 18
A_MEMO_KEY = A_SCALED + 1
A_MEMO_OUT = A_MEMO_KEY + N_MEMO_KEY
A_REF_KEY = A_MEMO_OUT + o.N_OUT  # the reference call (see "Two tolerances"): its key,
A_REF_OUT = A_REF_KEY + N_MEMO_KEY  # its outputs at tol_far
A_REF_OUT_T = A_REF_OUT + o.N_OUT  # and at tol
# near calls of the present reference: normalised input change and outputs of each (a near call along the
# direction of an earlier one is answered by scaling that one's change: a journal and a ring position
# move the inner film's eccentricity alike)
N_SLOTS = 24
A_SLOTS = A_REF_OUT_T + o.N_OUT
SLOT = N_MEMO_KEY + o.N_OUT
N_AUX = A_SLOTS + N_SLOTS * SLOT
# workspace tuple positions
(W_P, W_G, W_MOLD, W_H, W_HT, W_HB, W_MASK, W_AE, W_AN, W_CE, W_TA, W_TB, W_ID, W_RR, W_F, W_AUX, W_SW, W_RB, W_PREF,
 W_GREF) = range(20)
# a near call: every input within NEAR of the reference's, relative to its scale (the time integrator's
# Jacobian perturbs a state by 1e-7 of its size; a time step moves a film by far more); member angles
# within NEAR_ANGLE node spacings
NEAR = 1e-5
NEAR_ANGLE = 0.02
# outputs that are answered as the reference's plus the change (the others: geometry, places, counts)
_SHIFTED = (o.FX, o.FY, o.T_INNER, o.T_OUTER, o.Q_SIDE, o.Q_IN, o.P_MAX, o.POWER, o.CAV_FRAC, o.F_CONTACT, o.MX, o.MY)
_DISCRETE = np.zeros(o.N_OUT, dtype=np.bool_)  # outputs not scaled along a direction: places, flags, counts
_DISCRETE[[o.PHI_PMAX, o.Z_PMAX, o.PHI_HMIN, o.CONTACT, o.N_ITER, o.RESIDUAL]] = True
PARALLEL = 1e-6  # a near call is along an earlier one's direction when it differs from it by less than this


def pack_reynolds(geometry: FilmGeometry, grid: Grid = Grid(), cavitation="reynolds", p_cav=0.0, tol=1e-6,
                  max_iter=20000, omega=None, omega_fill=1.0, h_floor=1e-3, full_film_shear=False,
                  roughness=None, contact=None, long_bearing=False, tol_far=None, solver="ordered"):
    """Validate and pack a film for ``reynolds_film``; returns ``(prm, ws)``.

    cavitation: 'reynolds' | 'jfo'.  p_cav: cavitation pressure, gauge (Pa), <= 0.  tol: convergence
    tolerance (relative change per sweep).  tol_far: tolerance of the calls that are not near the
    reference call (module docstring; None = tol).  solver: 'ordered' (red-black sweeps for the Reynolds
    model, zebra row order for JFO, SIMD code) or 'natural' (``reynolds.sor``, the general sweep; same
    solution).  omega: SOR factor (None = from the grid).  h_floor:
    smallest gap used in the flow terms, as a fraction of c (the film does not fail when it closes).
    full_film_shear: shear over the whole film as if filled (Raimondi & Boyd convention) instead of
    the fill ratio.  roughness: ``roughness.pack_roughness(...)`` (Patir–Cheng), contact:
    ``contact.pack_contact(...)`` (Greenwood–Tripp).  long_bearing: infinitely long film (grid n_z = 1).
    """
    check_grid(grid, long_bearing)
    D, L, c = check_geometry(geometry, grid)
    if cavitation not in ("reynolds", "jfo"):
        raise ParameterError(f"cavitation must be 'reynolds' or 'jfo', got {cavitation!r}")
    fp = np.zeros(N_SETTINGS)
    fp[F_MODEL] = MODEL_JFO if cavitation == "jfo" else MODEL_REYNOLDS
    fp[F_P_CAV] = check_range("p_cav (cavitation pressure)", p_cav, -1.0e5, 0.0, unit=" Pa")
    fp[F_TOL] = check_range("tol", tol, 0.0, 1e-2, lo_inclusive=False)
    fp[F_TOL_FAR] = tol if tol_far is None else check_range("tol_far", tol_far, tol, 1e-2)
    if solver not in SOLVERS:
        raise ParameterError(f"solver must be one of {', '.join(SOLVERS)}, got {solver!r}")
    fp[F_SOLVER] = SOLVERS.index(solver)
    fp[F_MAX_ITER] = int(check_range("max_iter", max_iter, 1, 1e7))
    n, m = grid.n_phi, grid.n_z
    theta = np.arange(n) * (TWO_PI / n)
    ag, cg, sh = pack_features(geometry)
    if omega is None:
        rows = circumferential_groove_rows(cg, z_nodes(m)) if m > 1 else ()
        # also for the mass-conserving model: its old cap at 1.7 took 1.5-1.9 times the sweeps of this factor
        # on fed films (feed holes, grooves; 121 x 21) and did not make the full/cavitated switching safer
        omega = optimal_omega(n, m, L / D, long_bearing, supply_rows=rows)
    fp[F_OMEGA_P] = check_range("omega (SOR factor)", omega, 0.0, 2.0, lo_inclusive=False, hi_inclusive=False)
    fp[F_OMEGA_G] = check_range("omega_fill", omega_fill, 0.0, 1.0, lo_inclusive=False)
    fp[F_H_FLOOR] = check_range("h_floor", h_floor, 0.0, 0.1, lo_inclusive=False)
    fp[F_FULL_SHEAR] = 1.0 if full_film_shear else 0.0
    fp[F_MAP_SURF] = _surface("map_surface", geometry.map_surface)
    fp[F_CONTACT:] = pack_contact() if contact is None else np.asarray(contact, dtype=float)
    rough = pack_roughness() if roughness is None else np.asarray(roughness, dtype=float)
    if rough.shape != (N_ROUGH,):
        raise ParameterError("roughness must come from roughness.pack_roughness")
    if geometry.thickness_map is not None:
        hmap = np.ascontiguousarray(geometry.thickness_map, dtype=float)
    else:
        hmap = np.zeros((0, 0))
    prm = (fp, np.cos(theta), np.sin(theta), z_nodes(m), ag, cg, sh, hmap, rough)
    ws = new_workspace(grid)
    return prm, ws


def new_workspace(grid: Grid):
    """Fresh workspace (cold start: zero pressure, full film)."""
    n, m = grid.n_phi, grid.n_z
    f = lambda: np.zeros((m, n))  # noqa: E731
    return (f(), np.ones((m, n)), f(), f(), f(), f(), np.zeros((m, n), dtype=np.int8), f(), f(), f(), f(), f(),
            f(), f(), np.zeros((2, m, n)), np.zeros(N_AUX), f(), np.zeros(rb_scratch_size(n, m)), f(), np.ones((m, n)))


def set_tilt(ws, tx, ty, vtx=0.0, vty=0.0):
    aux = ws[W_AUX]
    aux[A_TX], aux[A_TY], aux[A_VTX], aux[A_VTY] = tx, ty, vtx, vty


def set_member_angles(ws, alpha_in, alpha_out):
    ws[W_AUX][A_ALPHA_IN] = alpha_in
    ws[W_AUX][A_ALPHA_OUT] = alpha_out


def set_time_step(ws, dt):
    """dt > 0: transient mass-conserving model from the committed history; 0: quasi-steady."""
    ws[W_AUX][A_DT] = check_range("dt", dt, 0.0, None, unit=" s")


@njit(cache=True)
def commit(ws):
    """Make the film content of the last solve the history of the next transient step."""
    G = ws[W_G]
    HB = ws[W_HB]
    M = ws[W_MOLD]
    n_z, n = G.shape
    for j in range(n_z):
        for i in range(n):
            M[j, i] = G[j, i] * HB[j, i]
    ws[W_AUX][A_MOLD_OK] = 1.0
    ws[W_AUX][A_MEMO] = 0.0  # the same inputs now have another history
    ws[W_AUX][A_REF] = 0.0


@njit(cache=True)
def _memo_key(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, aux, key):
    key[K_EX] = ex
    key[K_EY] = ey
    key[K_VX] = vex
    key[K_VY] = vey
    key[K_WI] = w_in
    key[K_WO] = w_out
    key[K_D] = D
    key[K_L] = L
    key[K_C] = c
    key[K_MU] = mu
    key[K_PS] = p_s
    for k in range(A_DT + 1 - A_TX):
        key[K_TX + k] = aux[A_TX + k]


@njit(cache=True)
def _near(key, aux, n_phi, delta):
    """Is the call ``key`` near the reference call (module docstring)?  ``delta``: its change from the
    reference in units of NEAR times each input's scale."""
    r = aux[A_REF_KEY:A_REF_KEY + N_MEMO_KEY]
    c = abs(r[K_C])
    w = abs(r[K_WI]) + abs(r[K_WO]) + math.hypot(r[K_VX], r[K_VY]) / c
    R = 0.5 * abs(r[K_D])
    tilt = c / abs(r[K_L])
    da = NEAR_ANGLE * TWO_PI / n_phi / NEAR
    scale = (c, c, c * w, c * w, w, w, abs(r[K_D]), abs(r[K_L]), c, abs(r[K_MU]),
             abs(r[K_PS]) + abs(r[K_MU]) * (R / c) ** 2 * w, tilt, tilt, tilt * w, tilt * w, da, da, abs(r[K_DT]))
    near = True
    for k in range(N_MEMO_KEY):
        d = key[k] - r[k]
        delta[k] = d / (NEAR * scale[k]) if d != 0.0 else 0.0
        if not abs(d) <= NEAR * scale[k]:
            near = False
    return near


@njit(cache=True)
def _along_slot(delta, aux):
    """(slot, factor) of an earlier near call of this reference whose change ``delta`` is a multiple of, or
    (-1, 0)."""
    big = 0
    for k in range(N_MEMO_KEY):
        if abs(delta[k]) > abs(delta[big]):
            big = k
    if delta[big] == 0.0:
        return -1, 0.0
    for s in range(int(aux[A_NSLOT])):
        d0 = aux[A_SLOTS + s * SLOT:A_SLOTS + s * SLOT + N_MEMO_KEY]
        if d0[big] == 0.0:
            continue
        lam = delta[big] / d0[big]
        ok = True
        for k in range(N_MEMO_KEY):
            if abs(delta[k] - lam * d0[k]) > PARALLEL * abs(delta[big]):
                ok = False
                break
        if ok:
            return s, lam
    return -1, 0.0


@njit(cache=True, nogil=True)
def _solve(key, tol, prm, ws, out):
    """Solve the film of call ``key`` to ``tol`` from the fields in ``ws`` and fill ``out``."""
    fp, cos_t, sin_t, zeta, ag, cg, sh, hmap, rough = prm
    P, G, MOLD, H, Ht, HB, mask, AE, AN, CE, TA, TB, ID, RR, F, aux, SW, RB, PREF, GREF = ws
    ex, ey, vex, vey, w_in, w_out = key[K_EX], key[K_EY], key[K_VX], key[K_VY], key[K_WI], key[K_WO]
    D, L, c, mu, p_s = key[K_D], key[K_L], key[K_C], key[K_MU], key[K_PS]
    R = 0.5 * D
    model = int(fp[F_MODEL])
    dt = key[K_DT]
    transient = model == MODEL_JFO and dt > 0.0
    eps, cp, sp, eps_dot, eps_psi_dot = line_of_centres(ex, ey, vex, vey, c)
    psi_dot = eps_psi_dot / eps if eps > 1e-6 else 0.0
    omega_f = psi_dot if (model == MODEL_JFO and not transient) else 0.0
    # the features (holes, grooves, maps) depend on the member angles, D and L only
    keep = (aux[A_FEAT] == 1.0 and aux[A_FEAT_AI] == key[K_AI] and aux[A_FEAT_AO] == key[K_AO] and aux[A_FEAT_D] == D
            and aux[A_FEAT_L] == L)
    film_field(ex, ey, vex, vey, key[K_TX], key[K_TY], key[K_VTX], key[K_VTY], c, D, L, key[K_AI],
               key[K_AO], w_in, w_out, omega_f, cos_t, sin_t, zeta, ag, cg, sh, hmap,
               int(fp[F_MAP_SURF]), H, Ht, mask, F, SW, keep)
    aux[A_FEAT] = 1.0
    aux[A_FEAT_AI] = key[K_AI]
    aux[A_FEAT_AO] = key[K_AO]
    aux[A_FEAT_D] = D
    aux[A_FEAT_L] = L
    s_hat = rough[R_SIGMA] / c
    if transient and aux[A_MOLD_OK] == 0.0:
        # no history yet: start from a full film of the present shape
        for j in range(H.shape[0]):
            for i in range(H.shape[1]):
                MOLD[j, i] = max(H[j, i], fp[F_H_FLOOR])
        aux[A_MOLD_OK] = 1.0
    n_z = H.shape[0]
    dl2 = (D / L) ** 2 if n_z > 1 else 0.0
    om_m = 0.5 * (w_in + w_out) - omega_f
    om_d = 0.5 * (w_in - w_out)
    coefficients(H, Ht, dl2, om_m, om_d, dt, MOLD, model, transient, fp[F_H_FLOOR], rough, s_hat,
                 AE, AN, CE, TA, TB, HB, ID, RR)
    psc = mu * (R / c) ** 2
    p_cav = fp[F_P_CAV]
    p_sup = (p_s - p_cav) / psc
    set_boundaries(P, G, mask, -p_cav / psc, p_sup)
    ordered = fp[F_SOLVER] == 0.0 and n_z > 2
    if ordered and model == MODEL_REYNOLDS:
        iters, change = sor_red_black(P, mask, AE, AN, ID, RR, SW, p_sup, fp[F_OMEGA_P], tol, int(fp[F_MAX_ITER]), RB)
    elif ordered:
        iters, change = sor_jfo_zebra(P, G, mask, AE, AN, CE, TA, TB, ID, SW, p_sup, fp[F_OMEGA_P], fp[F_OMEGA_G], tol,
                                      int(fp[F_MAX_ITER]), RB)
    else:
        iters, change = sor(P, G, mask, AE, AN, CE, TA, TB, ID, RR, SW, p_sup, model, fp[F_OMEGA_P], fp[F_OMEGA_G],
                            tol, int(fp[F_MAX_ITER]))
    q_part = supply_injection(P, G, mask, AE, AN, CE, TA, TB, RR, SW, model) if sh.shape[0] > 0 else 0.0
    if model == MODEL_REYNOLDS:
        streamer_fill(P, G, mask, CE)
    if n_z > 2:
        # end strips take the fill of the adjacent row (see loads.integrate)
        for i in range(H.shape[1]):
            G[0, i] = G[1, i] if mask[1, i] != 2 else 1.0
            G[n_z - 1, i] = G[n_z - 2, i] if mask[n_z - 2, i] != 2 else 1.0
    integrate(P, G, H, mask, AE, AN, CE, TA, TB, cos_t, sin_t, zeta, cg, R, L, c, mu, p_cav, w_in, w_out,
              fp[F_H_FLOOR], fp[F_FULL_SHEAR] > 0.0, fp[F_CONTACT + C_SIGMA], fp[F_CONTACT + C_KE],
              fp[F_CONTACT + C_MU], out)
    # what the partly covered hole nodes inject (the fully covered ones are counted by integrate)
    width = L if n_z == 1 else L / (n_z - 1)
    out[o.Q_IN] += c * R * (TWO_PI / H.shape[1]) / 12.0 * width * q_part
    out[o.EPS] = eps
    out[o.POWER] = film_power(out[o.T_INNER], out[o.T_OUTER], w_in, w_out, out[o.FX], out[o.FY], vex, vey)
    out[o.OMEGA_E] = w_in + w_out - 2.0 * psi_dot
    out[o.N_ITER] = iters
    out[o.RESIDUAL] = change
    aux[A_SWEEPS] += iters


@njit(cache=True, nogil=True)
def reynolds_film(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, prm, ws, out):
    """Direct finite-difference Reynolds film; see the module docstring."""
    fp = prm[0]
    P, G, aux, PREF, GREF = ws[W_P], ws[W_G], ws[W_AUX], ws[W_PREF], ws[W_GREF]
    aux[A_CALLS] += 1.0
    key = np.empty(N_MEMO_KEY)
    _memo_key(ex, ey, vex, vey, w_in, w_out, D, L, c, mu, p_s, aux, key)
    if aux[A_MEMO] == 1.0:
        same = True
        for k in range(N_MEMO_KEY):
            if key[k] != aux[A_MEMO_KEY + k]:
                same = False
                break
        if same:
            for k in range(o.N_OUT):
                out[k] = aux[A_MEMO_OUT + k]
            out[o.N_ITER] = 0.0
            aux[A_HITS] += 1.0
            return
    tol = fp[F_TOL]
    two_tol = fp[F_TOL_FAR] > tol
    delta = np.empty(N_MEMO_KEY)
    if two_tol and aux[A_REF] == 1.0 and _near(key, aux, P.shape[1], delta):
        s, lam = _along_slot(delta, aux)
        if s >= 0:
            sl = A_SLOTS + s * SLOT + N_MEMO_KEY
            for k in range(o.N_OUT):
                out[k] = aux[sl + k]
                if not _DISCRETE[k]:
                    out[k] = aux[A_REF_OUT + k] + lam * (aux[sl + k] - aux[A_REF_OUT + k])
            out[o.N_ITER] = 0.0
            aux[A_SCALED] += 1.0
            _remember(key, out, aux)
            return
        if aux[A_REF_TIGHT] == 0.0:
            # refine the reference once, from its own solution
            P[:, :] = PREF
            G[:, :] = GREF
            _solve(aux[A_REF_KEY:A_REF_KEY + N_MEMO_KEY].copy(), tol, prm, ws, out)
            PREF[:, :] = P
            GREF[:, :] = G
            aux[A_REF_OUT_T:A_REF_OUT_T + o.N_OUT] = out
            aux[A_REF_TIGHT] = 1.0
            aux[A_REFINE] += 1.0
        else:
            P[:, :] = PREF
            G[:, :] = GREF
        _solve(key, tol, prm, ws, out)
        for k in _SHIFTED:
            out[k] += aux[A_REF_OUT + k] - aux[A_REF_OUT_T + k]
        aux[A_NEAR] += 1.0
        aux[A_NEAR_SWEEPS] += out[o.N_ITER]
        ns = int(aux[A_NSLOT])
        if ns < N_SLOTS:
            aux[A_SLOTS + ns * SLOT:A_SLOTS + ns * SLOT + N_MEMO_KEY] = delta
            aux[A_SLOTS + ns * SLOT + N_MEMO_KEY:A_SLOTS + (ns + 1) * SLOT] = out
            aux[A_NSLOT] = ns + 1
    else:
        _solve(key, fp[F_TOL_FAR], prm, ws, out)
        if two_tol:
            PREF[:, :] = P
            GREF[:, :] = G
            aux[A_REF_KEY:A_REF_KEY + N_MEMO_KEY] = key
            aux[A_REF_OUT:A_REF_OUT + o.N_OUT] = out
            aux[A_REF] = 1.0
            aux[A_REF_TIGHT] = 0.0
            aux[A_NSLOT] = 0.0
    _remember(key, out, aux)


@njit(cache=True)
def _remember(key, out, aux):
    """The memo: inputs and outputs of this call."""
    for k in range(N_MEMO_KEY):
        aux[A_MEMO_KEY + k] = key[k]
    for k in range(o.N_OUT):
        aux[A_MEMO_OUT + k] = out[k]
    aux[A_MEMO] = 1.0
