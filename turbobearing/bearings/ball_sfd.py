"""Angular-contact ball bearing in a cartridge on a squeeze film damper: shaft | balls | cartridge | film | housing.

The inner race turns with the shaft (the journal); the outer race sits in the cartridge, which moves
radially in the damper and is kept from turning. States: cartridge position and velocity (x, y, vx, vy)
and the cage angle. Per evaluation:

* the axial displacement δa of the inner race relative to the outer race (positive loads this bearing)
  follows the shaft speed through a packed spline (``ball_axial``: rigid preload and the thrust shared
  with the partner bearing); the contact geometry of ball j at angle ψ_j = θ_cage + 2πj/Z is that of
  Jones and Harris: inner groove-curvature centre relative to the outer one
  A = (A0 sin α0 + δa, A0 cos α0 − c_r + e·ê_r(ψ_j)), e the journal's displacement in the cartridge;
* each ball is massless but carries its centrifugal force F_c = m_b (d_m/2) ω_c0² (ω_c0 the nominal cage
  speed): its centre X (relative to the outer groove centre) solves the ball's force balance
      Q_i (A − X)/|A − X| − Q_o X/|X| + F_c ê_r = 0,   Q = K δ^1.5 (Hertz, ``ball_contact``),
  δ_i = |A − X| − (f_i − ½) D, δ_o = |X| − (f_o − ½) D, by Newton's method (warm-started per ball from
  the workspace, converged to machine precision so that the force is a smooth function of the inputs);
  the contact angles α_i, α_o follow from X. A ball the centrifugal force alone keeps off the inner race
  loads the outer race with F_c at α_o = 0 and counts as unloaded;
* EHL damping (``ehl_stiffness_damping``) of both contacts, combined in series, acts along the ball's
  line on the approach velocity of the races;
* kinematics by race control (Harris): pure rolling at both contacts and no spin at the race with the
  larger spin friction moment (Q a Ē): cage speed ω_c, rolling (entrainment) speeds u_i = (Ω − ω_c) ρ_i,
  u_o = ω_c ρ_o, spin ω_s at the other race. Slide-to-roll ratio SRR = (|ω_s| a + u ξ) / u at the edge
  of the contact ellipse, ξ = a²/(2R_d) (2/D ± cos α/ρ) Heathcote's differential slip of the conforming
  groove (R_d = 2 r_b r_g/(r_b + r_g) the radius of the deformed contact, + inner, − outer race);
* tribology per contact: Hertz a, b, p_max; Hamrock–Dowson h_c, h_min at the rolling speed; Λ = h_min/σ;
  friction power μ Q ((3/8) a Ē |ω_s| + u ξ/5) (spin moment (3/8) μ Q a Ē, Heathcote slip's pressure-
  weighted mean u ξ/5); flash temperature: the inlet oil temperature plus the rise of seed 004 Eq. 2 with
  the power-equivalent sliding speed. An unloaded contact reports zeros and the inlet temperature;
* the cartridge: m_c r̈ = Σ (ball forces on the outer race) + F_damper − m_c g ŷ, with the damper a film
  of ``turbobearing.film`` at w_in = w_out = 0 (asperity contact and its flag at the wall);
* the friction power P is paid by the shaft: friction torque −P/Ω on the journal, +P/Ω on the housing
  (through the anti-rotation pin). No ball spin dynamics: no gyroscopic moment;
* with ``[bearing.cage]`` the cage is a body with its own speed and each ball a place in its pocket: Hertz
  pocket contacts (seed 004 § 3.4) drive the cage and hold the ball back against its race traction
  (creep up to the traction limit), docs/ball-bearing.md.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from turbobearing.bearings.ball_contact import (
    ehl_stiffness_damping, effective_modulus, film_constants, film_ellipticity, film_thickness,
    flash_temperature, hertz_constants, hertz_semi_axes,
)
from turbobearing.bearings.interface import (
    BALL_SFD, KIN_HVX, KIN_HVY, KIN_HVZ, KIN_HX, KIN_HY, KIN_HZ, KIN_JVX, KIN_JVY, KIN_JVZ, KIN_JX, KIN_JY, KIN_JZ,
    KIN_OMEGA, N_FORCE, N_KIN, OUT_FX, OUT_FY, OUT_FZ, OUT_HFX, OUT_HFY, OUT_HFZ, OUT_HTZ, OUT_MX, OUT_MY, OUT_TZ, Bearing,
    SteadyState,
)
from turbobearing.bearings.specs import BallSFDSpec
from turbobearing.film import outputs as fo
from turbobearing.film.dispatch import FILM_MODEL_IDS, film_kernel

# --- packed parameters ----------------------------------------------------------------------------
(P_Z, P_D, P_DM, P_RGI, P_RGO, P_A1, P_A2, P_COS0, P_K_I, P_K_O, P_KE_I, P_KE_O, P_EB_I, P_EB_O,
 P_R_I, P_R_O, P_EEFF, P_FC_I, P_FM_I, P_FC_O, P_FM_O, P_XI_I, P_XI_O, P_SIGMA, P_MU_T,
 P_K_S, P_RHOC_S, P_K_OIL, P_MBALL, P_DIR, P_MASS, P_G, P_DD, P_DL, P_DC, P_DMU, P_PS, P_DMODEL,
 P_DOFF, P_DLEN, P_DA0, P_S0, P_AXDRAG, P_STOP_K, P_STOP_KE, P_STOP_EB, P_STOP_R,
 P_STOP_E, P_PERBALL, P_T_OIL, P_CAGE_K, P_CAGE_KE, P_CAGE_EB, P_CAGE_R, P_CAGE_E, P_CAGE_C, P_CAGE_J,
 P_CAGE_OUT) = range(58)
N_HEAD = 58

# --- states ---------------------------------------------------------------------------------------
S_X, S_Y, S_VX, S_VY, S_CAGE, S_Z, S_VZ = range(7)
# with ball–cage contacts ([bearing.cage]): the cage's speed, then each ball's pocket offset (arc length of
# its centre ahead of its pocket's centre on the pitch circle)
S_WCAGE, S_POCKET = 7, 8
STATE_NAMES = ("cartridge.x", "cartridge.y", "cartridge.vx", "cartridge.vy", "cage.angle", "cartridge.z", "cartridge.vz")
STATE_UNITS = ("m", "m", "m/s", "m/s", "rad", "m", "m/s")

# --- diagnostics (after the N_FORCE force outputs) ------------------------------------------------
RACE_QUANTITIES = (
    ("load", "N"), ("p_max", "Pa"), ("h_central", "m"), ("h_min", "m"), ("lambda", "-"), ("srr", "-"),
    ("flash_temperature", "K"), ("friction_power", "W"), ("contact_angle", "rad"),
)
N_RQ = len(RACE_QUANTITIES)
(RQ_LOAD, RQ_PMAX, RQ_HC, RQ_HMIN, RQ_LAMBDA, RQ_SRR, RQ_DT, RQ_POWER, RQ_ANGLE) = range(N_RQ)
_SUMMARY = tuple((f"{race}.{q}", u) for race in ("inner", "outer") for q, u in RACE_QUANTITIES) + (
    ("inner.loaded_balls", "-"), ("outer.loaded_balls", "-"),
    ("cage.speed", "rad/s"), ("cage.speed_ratio", "-"), ("ball.centrifugal_force", "N"),
    ("axial.displacement", "m"), ("axial.force", "N"), ("cartridge.z", "m"),
    ("cartridge.axial_contact_force", "N"), ("cartridge.axial_penetration", "m"), ("cartridge.axial_contact_pressure", "Pa"),
    ("cartridge.x", "m"), ("cartridge.y", "m"),
    ("damper.eps", "-"), ("damper.h_min", "m"), ("damper.p_max", "Pa"), ("damper.force", "N"),
    ("damper.power_loss", "W"), ("damper.viscosity", "Pa*s"), ("damper.contact", "-"),
    ("balls.power_loss", "W"), ("power_loss", "W"), ("unloaded_balls", "-"),
)
N_SUMMARY = len(_SUMMARY)
D = {name: N_FORCE + i for i, (name, _) in enumerate(_SUMMARY)}
D_RACE_I = D["inner.load"]  # inner.<quantity> = D_RACE_I + RQ_*, outer.<quantity> = D_RACE_O + RQ_*
D_RACE_O = D["outer.load"]
(D_NLOAD_I, D_NLOAD_O, D_WC, D_WC_RATIO, D_FC, D_DA, D_FA, D_CZ, D_STOP_F, D_STOP_PEN, D_STOP_P,
 D_CX, D_CY, D_EPS, D_DHMIN, D_DPMAX, D_DFORCE, D_DPOWER, D_DMU, D_DCONTACT, D_BPOWER, D_POWER,
 D_UNLOADED) = [D[n] for n, _ in _SUMMARY[2 * N_RQ:]]
D_BALLS = N_FORCE + N_SUMMARY  # per ball j: inner quantities at D_BALLS + 2 N_RQ j, outer after them

# the ball–cage contacts' diagnostics (after the per-ball ones), with [bearing.cage] only
CAGE_QUANTITIES = (("cage.pocket_force", "N"), ("cage.pocket_pressure", "Pa"), ("cage.pocket_contacts", "-"),
                   ("cage.drive_power", "W"), ("cage.power_loss", "W"), ("cage.pocket_energy", "J"))
(C_FORCE, C_PMAX, C_COUNT, C_DRIVE, C_LOSS, C_ENERGY) = range(len(CAGE_QUANTITIES))
# the slide-to-roll ratio s_c of a ball's race traction T = μ (Q_i + Q_o) tanh(SRR / s_c): the EHL traction
# curve's initial slope, its plateau reached at a few per cent slip
CREEP_SRR = 0.01

NEWTON_MAX = 60


def diagnostics(ball_count: int, per_ball: bool, cage: bool = False) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(names, units) of the diagnostics of a bearing with ``ball_count`` balls."""
    items = list(_SUMMARY)
    if per_ball:
        for j in range(ball_count):
            items += [(f"ball{j}.{race}.{q}", u) for race in ("inner", "outer") for q, u in RACE_QUANTITIES]
    if cage:
        items += list(CAGE_QUANTITIES)
    return tuple(n for n, _ in items), tuple(u for _, u in items)


@njit(cache=True)
def _contact(delta, k):
    """(Q, dQ/dδ) of Q = K max(δ, 0)^1.5."""
    if delta <= 0.0:
        return 0.0, 0.0
    s = math.sqrt(delta)
    return k * delta * s, 1.5 * k * s


@njit(cache=True)
def _creep(force, t_max, v0):
    """Slip speed of a ball whose race traction T = T_max tanh(v / v0) balances ``force``: v0 atanh(F/T_max),
    continued linearly (with its slope there) beyond 0.99 T_max, where the ball slides grossly; 0 for a
    ball without traction or speed."""
    if t_max <= 0.0 or v0 <= 0.0:
        return 0.0
    f = abs(force) / t_max
    if f <= 0.99:
        v = v0 * math.atanh(f)
    else:
        v = v0 * (math.atanh(0.99) + (f - 0.99) / (1.0 - 0.99 * 0.99))
    return v if force >= 0.0 else -v


@njit(cache=True)
def _ball_energy(x0, x1, a1, a2, rg_i, rg_o, k_i, k_o, fc):
    """Potential of a ball at (x0, x1): elastic energy (2/5) K δ^2.5 of both contacts minus the work of F_c."""
    di = math.sqrt((a1 - x0) ** 2 + (a2 - x1) ** 2) - rg_i
    do = math.sqrt(x0 * x0 + x1 * x1) - rg_o
    e = -fc * x1
    if di > 0.0:
        e += 0.4 * k_i * di * di * math.sqrt(di)
    if do > 0.0:
        e += 0.4 * k_o * do * do * math.sqrt(do)
    return e


@njit(cache=True)
def ball_equilibrium(a1, a2, rg_i, rg_o, k_i, k_o, fc, x):
    """Solve the ball's force balance for its centre ``x`` (2, axial and radial, relative to the outer
    groove-curvature centre; in: the warm start or zeros, out: the solution). Returns (Q_i, Q_o,
    sin α_i, cos α_i, sin α_o, cos α_o, δ_i, δ_o); Q_i = 0 marks a ball off the inner race.

    The balance is the minimum of the ball's potential U(X) = (2/5)(K_i δ_i^2.5 + K_o δ_o^2.5) − F_c X_r,
    which is convex (δ = |·| − r is convex, t^2.5 convex and increasing): one equilibrium, reached by
    Newton's method (Hessian = the contact stiffness, positive definite in contact) with a backtracking
    line search on U.
    """
    la = math.sqrt(a1 * a1 + a2 * a2)
    dc = (fc / k_o) ** (2.0 / 3.0) if fc > 0.0 else 0.0
    # the ball on the outer race alone, pressed by F_c at α_o = 0 (the minimum of U without the inner
    # race): if it is clear of the inner race there, it is the equilibrium
    xo2 = rg_o + dc
    d_free = math.sqrt(a1 * a1 + (a2 - xo2) ** 2) - rg_i
    if d_free <= 0.0 or (fc <= 0.0 and la <= rg_i + rg_o):
        x[0] = 0.0
        x[1] = xo2
        return 0.0, fc, 0.0, 1.0, 0.0, 1.0, d_free, dc
    if x[1] <= 0.0:  # no warm start: the F_c = 0 balance (on the line of the groove centres, the overlap
        over = la - rg_i - rg_o  # split as K_i δ_i^1.5 = K_o δ_o^1.5), or the seat if that line has none
        if over > 0.0:
            t = (rg_o + over / (1.0 + (k_o / k_i) ** (2.0 / 3.0))) / la
            x[0] = a1 * t
            x[1] = a2 * t
        else:
            x[0] = 0.0
            x[1] = xo2
    x0 = x[0]
    x1 = x[1]
    e0 = 0.0
    e_known = False  # U at (x0, x1), evaluated only when a line search needs it
    for _ in range(NEWTON_MAX):
        p0 = a1 - x0
        p1 = a2 - x1
        li = math.sqrt(p0 * p0 + p1 * p1)
        lo = math.sqrt(x0 * x0 + x1 * x1)
        qi, dqi = _contact(li - rg_i, k_i)
        qo, dqo = _contact(lo - rg_o, k_o)
        gi = qi / li
        go = qo / lo
        # −∇U = net force on the ball; ∇²U = g_i I + h_i p pᵀ + g_o I + h_o x xᵀ, h = (Q' L − Q) / L³
        f0 = gi * p0 - go * x0
        f1 = gi * p1 - go * x1 + fc
        hi = (dqi * li - qi) / (li * li * li)
        ho = (dqo * lo - qo) / (lo * lo * lo)
        h00 = gi + hi * p0 * p0 + go + ho * x0 * x0
        h01 = hi * p0 * p1 + ho * x0 * x1
        h11 = gi + hi * p1 * p1 + go + ho * x1 * x1
        det = h00 * h11 - h01 * h01
        if not det > 0.0:  # out of contact (a far warm start): back to the seat, where both touch
            x0 = 0.0
            x1 = xo2
            e_known = False
            continue
        s0 = (h11 * f0 - h01 * f1) / det
        s1 = (-h01 * f0 + h00 * f1) / det
        sn = abs(s0) + abs(s1)
        if sn <= 1e-18:
            break
        # a step small beside both deflections is in Newton's quadratic range (the Hessian, ~ δ^0.5,
        # changes by ~ s/2δ over it): taken whole; a larger one backtracks until U falls (Armijo)
        if sn > 0.1 * min(li - rg_i, lo - rg_o):
            if not e_known:
                e0 = _ball_energy(x0, x1, a1, a2, rg_i, rg_o, k_i, k_o, fc)
            slope = -(f0 * s0 + f1 * s1)
            step = 1.0
            for _k in range(40):
                e1 = _ball_energy(x0 + step * s0, x1 + step * s1, a1, a2, rg_i, rg_o, k_i, k_o, fc)
                if e1 <= e0 + 1e-4 * step * slope:
                    break
                step *= 0.5
            s0 *= step
            s1 *= step
            e0 = e1
            e_known = True
        else:
            e_known = False
        x0 += s0
        x1 += s1
        # quadratic convergence: the error after a step s is ~ |s|² / δ, below 1e-17 m once |s| < 1e-12 m
        if abs(s0) + abs(s1) <= 1e-12:
            break
    x[0] = x0
    x[1] = x1
    p0 = a1 - x0
    p1 = a2 - x1
    li = math.sqrt(p0 * p0 + p1 * p1)
    lo = math.sqrt(x0 * x0 + x1 * x1)
    qi, _ = _contact(li - rg_i, k_i)
    qo, _ = _contact(lo - rg_o, k_o)
    return qi, qo, p0 / li, p1 / li, x0 / lo, x1 / lo, li - rg_i, lo - rg_o


@njit(cache=True)
def race_control_kinematics(w, sa_i, ca_i, sa_o, ca_o, d, dm, outer_control):
    """(ω_c, u_i, u_o, ω_s,i, ω_s,o): cage speed, rolling speeds and spins of a ball rolling without slip
    at both contacts with no spin at the controlling race (outer or inner), shaft speed w, outer race
    still (Harris, race control; derivation in docs/ball-bearing.md)."""
    rho_i = 0.5 * dm - 0.5 * d * ca_i
    rho_o = 0.5 * dm + 0.5 * d * ca_o
    c_d = ca_o * ca_i + sa_o * sa_i  # cos(α_o − α_i)
    s_d = sa_o * ca_i - ca_o * sa_i  # sin(α_o − α_i)
    if outer_control:
        g = rho_o * c_d + 0.5 * d * sa_o * s_d
        wc = w * rho_i / (g + rho_i)
        ws_i = wc * (-(2.0 * rho_o / d) * s_d + sa_o * c_d) + (w - wc) * sa_i
        ws_o = 0.0
    else:
        h = rho_i * c_d + 0.5 * d * sa_i * s_d
        wc = w * h / (h + rho_o)
        ws_o = (w - wc) * (sa_i * c_d - (2.0 * rho_i / d) * s_d) + wc * sa_o
        ws_i = 0.0
    return wc, (w - wc) * rho_i, wc * rho_o, ws_i, ws_o


@njit(cache=True)
def _race(p, race, q, a, b, pmax, u, w_spin, xi, con):
    """Tribology of one loaded contact (race 0 inner, 1 outer; Hertz semi-axes a, b, p_max) into
    con[RQ_*]; returns (friction power, h_c)."""
    eb = p[P_EB_I + race]
    hc, hm = film_thickness(q, u, p[P_FC_I + 2 * race], p[P_FM_I + 2 * race])
    mu = p[P_MU_T]
    heath = u * xi * a * a  # Heathcote slip speed at the edge of the contact
    slide = 0.375 * a * eb * abs(w_spin) + 0.2 * heath  # power-equivalent mean sliding speed
    power = mu * q * slide
    con[RQ_LOAD] = q
    con[RQ_PMAX] = pmax
    con[RQ_HC] = hc
    con[RQ_HMIN] = hm
    con[RQ_LAMBDA] = hm / p[P_SIGMA]
    con[RQ_SRR] = (abs(w_spin) * a + heath) / u if u > 0.0 else 0.0
    con[RQ_DT] = p[P_T_OIL] + flash_temperature(mu, q, a, b, u, slide, hc, p[P_K_S], p[P_RHOC_S], p[P_K_OIL])
    con[RQ_POWER] = power
    return power, hc


@njit(cache=True)
def _fold(out, con, s):
    """Fold one contact's quantities ``con`` into the race summary out[s:] (maxima; films: minima;
    the contact angle of the most loaded ball; powers summed)."""
    first = out[s + RQ_LOAD] == 0.0
    if con[RQ_LOAD] >= out[s + RQ_LOAD]:
        out[s + RQ_ANGLE] = con[RQ_ANGLE]
    for k in (RQ_LOAD, RQ_PMAX, RQ_SRR, RQ_DT):
        if con[k] > out[s + k]:
            out[s + k] = con[k]
    for k in (RQ_HC, RQ_HMIN, RQ_LAMBDA):
        if first or con[k] < out[s + k]:
            out[s + k] = con[k]
    out[s + RQ_POWER] += con[RQ_POWER]


@njit(cache=True)
def ball_sfd_kernel(p, ws, state, kin, dstate, out):
    _ball_sfd(p, ws, state, kin, dstate, out, None)


@njit(cache=True)
def ball_sfd_partials(p, ws, state, kin, dstate, out, jac):
    """The kernel plus its partial derivatives (``interface.partials`` layout): jac[r, c], rows the
    states' derivatives then the N_FORCE force outputs, columns the KIN inputs then the states.

    Analytic where the force is stiff: each ball's contact pair is the series stiffness
    S = H_i (H_i + H_o)⁻¹ H_o of its two Hertz contacts (H the Hessian of a contact's elastic energy in
    the ball's plane; the massless ball's equilibrium eliminated by the implicit-function theorem), the
    ball set's rotation with the cage, the EHL dashpots, the axial stop and the damper's axial shear; the
    damper film by differences of its kernel. Left out (zero), as a W-method allows: how the EHL damping
    coefficients, the cage speed and the friction torque vary with the states. Returns False, having
    done nothing, for a bearing with ball–cage contacts (its caller differences the kernel)."""
    if p[P_CAGE_K] > 0.0:
        return False
    for r in range(jac.shape[0]):
        for c in range(jac.shape[1]):
            jac[r, c] = 0.0
    _ball_sfd(p, ws, state, kin, dstate, out, jac)
    return True


@njit(cache=True)
def _ball_sfd(p, ws, state, kin, dstate, out, jac):
    z = int(p[P_Z])
    d = p[P_D]
    dm = p[P_DM]
    w = kin[KIN_OMEGA]
    wa = abs(w)
    ex = kin[KIN_JX] - state[S_X]
    ey = kin[KIN_JY] - state[S_Y]
    evx = kin[KIN_JVX] - state[S_VX]
    evy = kin[KIN_JVY] - state[S_VY]
    sgn = p[P_DIR]
    # the inner race's axial displacement relative to the outer race: preload + shaft shift in the cartridge
    da = p[P_DA0] + sgn * (kin[KIN_JZ] - state[S_Z])
    dav = sgn * (kin[KIN_JVZ] - state[S_VZ])
    a1 = p[P_A1] + da
    # nominal cage speed (free contact angle) for the centrifugal force
    wc0 = 0.5 * wa * (1.0 - d * p[P_COS0] / dm)
    fc = p[P_MBALL] * 0.5 * dm * wc0 * wc0
    per_ball = p[P_PERBALL] > 0.0

    for i in range(N_FORCE, out.size):
        out[i] = 0.0
    out[D_RACE_I + RQ_DT] = p[P_T_OIL]  # no contact: the oil at its inlet temperature
    out[D_RACE_O + RQ_DT] = p[P_T_OIL]
    if per_ball:
        for j in range(z):
            out[D_BALLS + 2 * N_RQ * j + RQ_DT] = p[P_T_OIL]
            out[D_BALLS + 2 * N_RQ * j + N_RQ + RQ_DT] = p[P_T_OIL]
    fx = 0.0
    fy = 0.0
    fz = 0.0
    cfx = 0.0
    cfy = 0.0
    cfa = 0.0
    power = 0.0
    wc_sum = 0.0
    q_sum = 0.0
    n_i = 0
    n_o = 0
    xb = np.empty(2)
    if jac is not None:
        # d(journal fx, fy, f_axial) / d(ex, ey, δa): the balls' series stiffness (the cartridge's is its
        # negative); by the cage angle (journal, cartridge); by (evx, evy, δa') (journal, cartridge)
        kj = np.zeros((3, 3))
        tj = np.zeros(3)
        tc = np.zeros(3)
        cj = np.zeros((3, 3))
        cc = np.zeros((3, 3))
        gi_v = np.empty(3)
        go_v = np.empty(3)
    con_i = np.empty(N_RQ)
    con_o = np.empty(N_RQ)
    cage = p[P_CAGE_K] > 0.0
    r_m = 0.5 * dm
    w_g = state[S_WCAGE] if cage else 0.0
    f_cage = 0.0  # Σ pocket forces on the cage (+: ahead), drive power, creep loss, elastic energy, largest
    p_drive = 0.0
    p_creep = 0.0
    e_pocket = 0.0
    f_pocket = 0.0
    n_pocket = 0
    # ball j at ψ_j = θ + 2πj/Z: (cos ψ, sin ψ) by turning (cos θ, sin θ) ball by ball
    cp_next = math.cos(state[S_CAGE])
    sp_next = math.sin(state[S_CAGE])
    c_pitch = math.cos(2.0 * math.pi / z)
    s_pitch = math.sin(2.0 * math.pi / z)
    for j in range(z):
        cp = cp_next
        sp = sp_next
        cp_next = cp * c_pitch - sp * s_pitch
        sp_next = sp * c_pitch + cp * s_pitch
        if cage:  # the ball where it sits in its pocket
            psi = state[S_CAGE] + 2.0 * math.pi * j / z + state[S_POCKET + j] / r_m
            cp = math.cos(psi)
            sp = math.sin(psi)
        w_kin = w_g  # the ball's own orbital speed (a ball off the inner race goes with the cage)
        u_roll = abs(w_g) * (r_m + 0.5 * d)
        a2 = p[P_A2] + ex * cp + ey * sp
        xb[0] = ws[2 * j]
        xb[1] = ws[2 * j + 1]
        qi, qo, sa_i, ca_i, sa_o, ca_o, di, do = ball_equilibrium(a1, a2, p[P_RGI], p[P_RGO], p[P_K_I], p[P_K_O], fc, xb)
        ws[2 * j] = xb[0]
        ws[2 * j + 1] = xb[1]
        qi_t = 0.0
        qo_t = qo
        if qi > 0.0:
            n_i += 1
            # kinematics of this ball; the race with the larger spin friction moment (Q a Ē) controls
            ai, bi, pi_ = hertz_semi_axes(qi, p[P_KE_I], p[P_EB_I], p[P_R_I], p[P_EEFF])
            ao, bo, po_ = hertz_semi_axes(qo, p[P_KE_O], p[P_EB_O], p[P_R_O], p[P_EEFF])
            outer_control = qo * ao * p[P_EB_O] >= qi * ai * p[P_EB_I]
            wc, u_i, u_o, ws_i, ws_o = race_control_kinematics(wa, sa_i, ca_i, sa_o, ca_o, d, dm, outer_control)
            w_kin = wc if w >= 0.0 else -wc
            u_roll = u_o
            wc_sum += wc * qi
            q_sum += qi
            xi_i = p[P_XI_I] * (2.0 / d + ca_i / (0.5 * dm - 0.5 * d * ca_i))
            xi_o = p[P_XI_O] * (2.0 / d - ca_o / (0.5 * dm + 0.5 * d * ca_o))
            pw_i, hci = _race(p, 0, qi, ai, bi, pi_, u_i, ws_i, xi_i, con_i)
            pw_o, hco = _race(p, 1, qo, ao, bo, po_, u_o, ws_o, xi_o, con_o)
            # contact angles: per ball, or where _fold keeps them (the most loaded ball so far)
            con_i[RQ_ANGLE] = math.atan2(sa_i, ca_i) if per_ball or qi >= out[D_RACE_I + RQ_LOAD] else 0.0
            con_o[RQ_ANGLE] = math.atan2(sa_o, ca_o) if per_ball or qo >= out[D_RACE_O + RQ_LOAD] else 0.0
            _fold(out, con_i, D_RACE_I)
            _fold(out, con_o, D_RACE_O)
            if per_ball:
                o = D_BALLS + 2 * N_RQ * j
                out[o:o + N_RQ] = con_i
                out[o + N_RQ:o + 2 * N_RQ] = con_o
            power += pw_i + pw_o
            # EHL damping of the two contacts in series, on the races' approach along the ball's line
            k_i, c_i = ehl_stiffness_damping(qi, di, hci, bi, u_i)
            k_o, c_o = ehl_stiffness_damping(qo, do, hco, bo, u_o)
            ks = k_i + k_o
            c_eq = (c_i * k_o * k_o + c_o * k_i * k_i) / (ks * ks) if ks > 0.0 else 0.0
            fd = c_eq * ((evx * cp + evy * sp) * ca_i + dav * sa_i)
            qi_t = max(qi + fd, 0.0)
            qo_t = max(qo + fd, 0.0)
            if jac is not None:
                if qi_t > 0.0:
                    _ball_partials(p, qi, qo, di, do, sa_i, ca_i, sa_o, ca_o, cp, sp, -ex * sp + ey * cp,
                                   c_eq * ca_i * (evy * cp - evx * sp), qi_t, qo_t, c_eq, kj, tj, tc, cj, cc,
                                   gi_v, go_v)
        elif qo > 0.0:
            n_o += 1
        fr = -qi_t * ca_i
        fx += fr * cp
        fy += fr * sp
        fz -= qi_t * sa_i
        cr = qo_t * ca_o
        cfx += cr * cp
        cfy += cr * sp
        cfa += qo_t * sa_o
        if cage:
            # the pocket's Hertz contact (seed 004 § 3.4), F > 0 when the ball runs ahead and drives the
            # cage; the cage holds the ball back against its race traction T = μ (Q_i + Q_o) tanh(v / v0),
            # v0 = s_c u: the ball slips at v = r_m (ω_kin − ω_ball) = v0 atanh(F / T_max)
            s_j = state[S_POCKET + j]
            f_j, _ = _contact(abs(s_j) - p[P_CAGE_C], p[P_CAGE_K])
            if s_j < 0.0:
                f_j = -f_j
            v_j = _creep(f_j, p[P_MU_T] * (qi + qo), CREEP_SRR * u_roll)
            dstate[S_POCKET + j] = r_m * (w_kin - w_g) - v_j
            f_cage += f_j
            p_drive += f_j * r_m * w_kin
            p_creep += f_j * v_j
            if f_j != 0.0:
                n_pocket += 1
                pen_j = abs(s_j) - p[P_CAGE_C]
                e_pocket += 0.4 * p[P_CAGE_K] * pen_j * pen_j * math.sqrt(pen_j)
                f_pocket = max(f_pocket, abs(f_j))

    # damper film: the cartridge in the housing, neither spinning
    doff = int(p[P_DOFF])
    ff = np.empty(fo.N_OUT)
    film_kernel(int(p[P_DMODEL]), state[S_X] - kin[KIN_HX], state[S_Y] - kin[KIN_HY],
                state[S_VX] - kin[KIN_HVX], state[S_VY] - kin[KIN_HVY], 0.0, 0.0,
                p[P_DD], p[P_DL], p[P_DC], p[P_DMU], p[P_PS], p[doff:doff + int(p[P_DLEN])], ws[2 * z:], ff)

    # the cartridge's axial stop on the housing, on its side toward thrust_direction (Hertz dry contact,
    # seed 004 § 3.4; it carries the preload at rest), and the damper film's axial Couette shear
    pen = p[P_S0] + sgn * (state[S_Z] - kin[KIN_HZ])
    f_stop, _ = _contact(pen, p[P_STOP_K])
    eps = min(ff[fo.EPS], 0.99)
    f_drag = -p[P_AXDRAG] * (state[S_VZ] - kin[KIN_HVZ]) / math.sqrt(1.0 - eps * eps)
    m = p[P_MASS]
    dstate[S_Z] = state[S_VZ]
    dstate[S_VZ] = (sgn * (cfa - f_stop) + f_drag) / m
    dstate[S_X] = state[S_VX]
    dstate[S_Y] = state[S_VY]
    dstate[S_VX] = (cfx + ff[fo.FX]) / m
    dstate[S_VY] = (cfy + ff[fo.FY]) / m - p[P_G]
    wc = wc_sum / q_sum if q_sum > 0.0 else wc0
    dstate[S_CAGE] = wc if w >= 0.0 else -wc
    if cage:  # the cage a body driven by its pockets: J ω̇ = r_m Σ F
        dstate[S_CAGE] = w_g
        dstate[S_WCAGE] = r_m * f_cage / p[P_CAGE_J]
        wc = abs(w_g)
        power += p_creep
        o = int(p[P_CAGE_OUT])
        out[o + C_FORCE] = f_pocket
        out[o + C_PMAX] = hertz_semi_axes(f_pocket, p[P_CAGE_KE], p[P_CAGE_EB], p[P_CAGE_R], p[P_CAGE_E])[2]
        out[o + C_COUNT] = n_pocket
        out[o + C_DRIVE] = p_drive
        out[o + C_LOSS] = p_creep
        out[o + C_ENERGY] = e_pocket

    torque = power / wa if wa > 0.0 else 0.0
    out[OUT_FX] = fx
    out[OUT_FY] = fy
    out[OUT_MX] = 0.0
    out[OUT_MY] = 0.0
    out[OUT_TZ] = -torque if w >= 0.0 else torque
    out[OUT_HFX] = -ff[fo.FX]
    out[OUT_HFY] = -ff[fo.FY]
    out[OUT_HTZ] = -out[OUT_TZ]
    out[OUT_FZ] = sgn * fz
    out[OUT_HFZ] = sgn * f_stop - f_drag
    out[D_NLOAD_I] = n_i
    out[D_NLOAD_O] = n_i + n_o
    out[D_WC] = wc
    out[D_WC_RATIO] = wc / wa if wa > 0.0 else 0.0
    out[D_FC] = fc
    out[D_DA] = da
    out[D_FA] = sgn * fz
    out[D_CZ] = state[S_Z]
    out[D_STOP_F] = f_stop
    out[D_STOP_PEN] = pen
    out[D_STOP_P] = hertz_semi_axes(f_stop, p[P_STOP_KE], p[P_STOP_EB], p[P_STOP_R], p[P_STOP_E])[2] if f_stop > 0.0 else 0.0
    out[D_CX] = state[S_X]
    out[D_CY] = state[S_Y]
    out[D_EPS] = ff[fo.EPS]
    out[D_DHMIN] = ff[fo.H_MIN]
    out[D_DPMAX] = ff[fo.P_MAX]
    out[D_DFORCE] = math.hypot(ff[fo.FX], ff[fo.FY])
    out[D_DPOWER] = ff[fo.POWER]
    out[D_DMU] = p[P_DMU]
    out[D_DCONTACT] = ff[fo.CONTACT]
    out[D_BPOWER] = power
    out[D_POWER] = power + ff[fo.POWER]
    out[D_UNLOADED] = z - n_i
    if jac is not None:
        _fill_partials(p, ws, state, kin, z, m, sgn, pen, eps, kj, tj, tc, cj, cc, ff, jac)


@njit(cache=True)
def _ball_partials(p, qi, qo, di, do, sa_i, ca_i, sa_o, ca_o, cp, sp, r_theta, fd_theta, qi_t, qo_t, c_eq,
                   kj, tj, tc, cj, cc, gi_v, go_v):
    """Add one loaded ball's partial derivatives to the accumulators of ``_ball_sfd`` (r_θ = ∂A_r/∂θ,
    fd_θ = ∂f_d/∂θ of its EHL damping force)."""
    # Hessians of the contacts' energies in the ball's plane (axial, radial): H = (Q/L)(I − n nᵀ) + Q' n nᵀ
    li = di + p[P_RGI]
    lo = do + p[P_RGO]
    g_i = qi / li
    g_o = qo / lo
    dq_i = 1.5 * p[P_K_I] * math.sqrt(di)
    dq_o = 1.5 * p[P_K_O] * math.sqrt(do) if do > 0.0 else 0.0
    hi00 = g_i + (dq_i - g_i) * sa_i * sa_i
    hi01 = (dq_i - g_i) * sa_i * ca_i
    hi11 = g_i + (dq_i - g_i) * ca_i * ca_i
    ho00 = g_o + (dq_o - g_o) * sa_o * sa_o
    ho01 = (dq_o - g_o) * sa_o * ca_o
    ho11 = g_o + (dq_o - g_o) * ca_o * ca_o
    # S = H_i (H_i + H_o)⁻¹ H_o: dF = S dA for the force F the inner race puts on the ball (and, the ball
    # massless, the ball on the outer race), A the inner groove centre
    h00 = hi00 + ho00
    h01 = hi01 + ho01
    h11 = hi11 + ho11
    det = h00 * h11 - h01 * h01
    if not det > 0.0:
        return
    m00 = (h11 * ho00 - h01 * ho01) / det  # (H_i + H_o)⁻¹ H_o
    m01 = (h11 * ho01 - h01 * ho11) / det
    m10 = (-h01 * ho00 + h00 * ho01) / det
    m11 = (-h01 * ho01 + h00 * ho11) / det
    s00 = hi00 * m00 + hi01 * m10
    s01 = hi00 * m01 + hi01 * m11
    s10 = hi01 * m00 + hi11 * m10
    s11 = hi01 * m01 + hi11 * m11
    # the journal's force (fx, fy, f_axial) = −(F_r cp, F_r sp, F_a); dA = (dδa, cp dex + sp dey + r_θ dθ)
    ur = (cp, sp)
    for r in range(2):
        kj[r, 0] -= s11 * ur[r] * cp
        kj[r, 1] -= s11 * ur[r] * sp
        kj[r, 2] -= s10 * ur[r]
    kj[2, 0] -= s01 * cp
    kj[2, 1] -= s01 * sp
    kj[2, 2] -= s00
    # the cage angle turns the ball's plane: the load's change plus the rotation of its radial direction
    f_ri = qi_t * ca_i
    f_ro = qo_t * ca_o
    tj[0] += -s11 * r_theta * cp + f_ri * sp - fd_theta * ca_i * cp
    tj[1] += -s11 * r_theta * sp - f_ri * cp - fd_theta * ca_i * sp
    tj[2] += -s01 * r_theta - fd_theta * sa_i
    tc[0] += s11 * r_theta * cp - f_ro * sp + fd_theta * ca_o * cp
    tc[1] += s11 * r_theta * sp + f_ro * cp + fd_theta * ca_o * sp
    tc[2] += s01 * r_theta + fd_theta * sa_o
    # EHL dashpots: fd = c_eq g_i·(evx, evy, δa'), along −n_i on the journal, +n_o on the cartridge
    gi_v[0] = ca_i * cp
    gi_v[1] = ca_i * sp
    gi_v[2] = sa_i
    go_v[0] = ca_o * cp
    go_v[1] = ca_o * sp
    go_v[2] = sa_o
    for r in range(3):
        for c in range(3):
            cj[r, c] -= c_eq * gi_v[r] * gi_v[c]
            cc[r, c] += c_eq * go_v[r] * gi_v[c]


@njit(cache=True)
def _fill_partials(p, ws, state, kin, z, m, sgn, pen, eps, kj, tj, tc, cj, cc, ff, jac):
    """Write the accumulated partials into jac (``ball_sfd_partials``), the damper film by forward
    differences of its kernel (steps as ``system.jacobian``'s: 1e-7 of 1 µm or 1 µm at 2 kHz)."""
    ns = len(STATE_NAMES)
    kx = (KIN_JX, KIN_JY, KIN_JZ)
    kv = (KIN_JVX, KIN_JVY, KIN_JVZ)
    sx = (S_X, S_Y, S_Z)
    sv = (S_VX, S_VY, S_VZ)
    sg = (1.0, 1.0, sgn)  # d(ex, ey, δa)/d(journal x, y, z); the cartridge's with the opposite sign
    rows_j = (ns + OUT_FX, ns + OUT_FY, ns + OUT_FZ)
    rows_c = (S_VX, S_VY, S_VZ)
    og = (1.0, 1.0, sgn)  # the axial rows: out[OUT_FZ] = sgn f_axial, m dvz = sgn (Σ F_o,a − F_stop)
    for r in range(3):
        for c in range(3):
            kjc = kj[r, c] * sg[c] * og[r]
            jac[rows_j[r], kx[c]] += kjc
            jac[rows_j[r], N_KIN + sx[c]] -= kjc
            jac[rows_c[r], kx[c]] -= kjc / m
            jac[rows_c[r], N_KIN + sx[c]] += kjc / m
            cjc = cj[r, c] * sg[c] * og[r]
            ccc = cc[r, c] * sg[c] * og[r] / m
            jac[rows_j[r], kv[c]] += cjc
            jac[rows_j[r], N_KIN + sv[c]] -= cjc
            jac[rows_c[r], kv[c]] += ccc
            jac[rows_c[r], N_KIN + sv[c]] -= ccc
        jac[rows_j[r], N_KIN + S_CAGE] += tj[r] * og[r]
        jac[rows_c[r], N_KIN + S_CAGE] += tc[r] * og[r] / m
    for k in range(3):
        jac[sx[k], N_KIN + sv[k]] = 1.0
    # the axial stop (Hertz, K s^1.5) and the damper film's axial shear
    if pen > 0.0:
        jac[S_VZ, N_KIN + S_Z] -= 1.5 * p[P_STOP_K] * math.sqrt(pen) / m
    jac[S_VZ, N_KIN + S_VZ] -= p[P_AXDRAG] / math.sqrt(1.0 - eps * eps) / m
    # the damper film on the cartridge, by differences
    doff = int(p[P_DOFF])
    prm = p[doff:doff + int(p[P_DLEN])]
    wsd = ws[2 * z:]
    fp = np.empty(fo.N_OUT)
    arg = np.empty(4)
    arg[0] = state[S_X] - kin[KIN_HX]
    arg[1] = state[S_Y] - kin[KIN_HY]
    arg[2] = state[S_VX] - kin[KIN_HVX]
    arg[3] = state[S_VY] - kin[KIN_HVY]
    cols = (S_X, S_Y, S_VX, S_VY)
    for k in range(4):
        scale = 1e-6 if k < 2 else 1e-6 * 2.0 * math.pi * 2000.0
        h = 1e-7 * max(abs(arg[k]), scale)
        a0 = arg[k]
        arg[k] = a0 + h
        film_kernel(int(p[P_DMODEL]), arg[0], arg[1], arg[2], arg[3], 0.0, 0.0,
                    p[P_DD], p[P_DL], p[P_DC], p[P_DMU], p[P_PS], prm, wsd, fp)
        arg[k] = a0
        jac[S_VX, N_KIN + cols[k]] += (fp[fo.FX] - ff[fo.FX]) / (h * m)
        jac[S_VY, N_KIN + cols[k]] += (fp[fo.FY] - ff[fo.FY]) / (h * m)


@njit(cache=True)
def ball_set_axial_force(p, da, speed):
    """Axial force (N, ≥ 0) the balls of a centred bearing carry at axial displacement ``da`` and shaft
    ``speed`` (the kernel's ball balance with the journal on the cartridge axis)."""
    wc0 = 0.5 * abs(speed) * (1.0 - p[P_D] * p[P_COS0] / p[P_DM])
    fc = p[P_MBALL] * 0.5 * p[P_DM] * wc0 * wc0
    x = np.zeros(2)
    qi, qo, sa_i, ca_i, sa_o, ca_o, di, do = ball_equilibrium(p[P_A1] + da, p[P_A2], p[P_RGI], p[P_RGO],
                                                              p[P_K_I], p[P_K_O], fc, x)
    return p[P_Z] * qi * sa_i


def race_radii(spec: BallSFDSpec):
    """((Rx, Ry) inner, (Rx, Ry) outer) relative radii of the ball–race contacts at the free contact angle
    (Rx in the rolling direction; the grooves are concave)."""
    from turbobearing.bearings.ball_contact import relative_radii

    d, dm, ca = spec.ball_diameter, spec.pitch_diameter, math.cos(spec.contact_angle)
    r = 0.5 * d
    inner = relative_radii(r, r, (dm - d * ca) / (2.0 * ca), -spec.inner_curvature * d)
    outer = relative_radii(r, r, -(dm + d * ca) / (2.0 * ca), -spec.outer_curvature * d)
    return inner, outer


class BallSFDBearing(Bearing):
    """An angular-contact ball bearing in a squeeze-film-damped cartridge, built from a ``BallSFDSpec``.

    Axially the bearing sits between the rotor's axial coordinate (journal.z) and its cartridge (states
    cartridge.z, cartridge.vz), which rests on its axial stop in the housing (``ball_axial``): at
    journal.z = cartridge.z = housing.z = 0 balls and stop carry the rigid preload.
    """

    kind_id = BALL_SFD
    kernel = staticmethod(ball_sfd_kernel)
    state_names = STATE_NAMES
    state_units = STATE_UNITS
    carries_axial = True  # a radial bearing that also acts on the journal's z DOF

    def __init__(self, spec: BallSFDSpec, gravity=9.81):
        from turbobearing.bearings.floating_ring import _pack_film

        super().__init__(spec.name, spec.node)
        self.spec = spec
        cage = spec.cage
        self.diag_names, self.diag_units = diagnostics(spec.ball_count, spec.per_ball_outputs, cage is not None)
        if cage is not None:
            self.state_names = STATE_NAMES + ("cage.speed",) + tuple(f"ball{j}.pocket_offset" for j in range(spec.ball_count))
            self.state_units = STATE_UNITS + ("rad/s",) + ("m",) * spec.ball_count
        d, dm, a0 = spec.ball_diameter, spec.pitch_diameter, spec.contact_angle
        e_ball = spec.elastic_modulus if spec.ball_modulus is None else spec.ball_modulus
        nu_ball = spec.poisson_ratio if spec.ball_poisson is None else spec.ball_poisson
        e_eff = effective_modulus(e_ball, nu_ball, spec.elastic_modulus, spec.poisson_ratio)
        ehl = spec.ehl
        t_oil = spec.supply_temperature if ehl.temperature is None else ehl.temperature
        eta = float(spec.oil.dynamic_viscosity(t_oil))
        head = np.zeros(N_HEAD)
        head[P_T_OIL] = t_oil
        big_a = spec.conformity_distance
        head[[P_Z, P_D, P_DM]] = spec.ball_count, d, dm
        head[P_RGI] = (spec.inner_curvature - 0.5) * d
        head[P_RGO] = (spec.outer_curvature - 0.5) * d
        head[P_A1] = big_a * math.sin(a0)
        head[P_A2] = big_a * math.cos(a0) - spec.radial_clearance
        head[P_COS0] = math.cos(a0)
        head[P_EEFF] = e_eff
        for race, ((rx, ry), f) in enumerate(zip(race_radii(spec), (spec.inner_curvature, spec.outer_curvature))):
            k, e_bar, _, r, stiff = hertz_constants(rx, ry, e_eff)
            head[[P_K_I + race, P_KE_I + race, P_EB_I + race, P_R_I + race]] = stiff, k, e_bar, r
            head[[P_FC_I + 2 * race, P_FM_I + 2 * race]] = film_constants(rx, film_ellipticity(rx, ry), eta,
                                                                          ehl.pressure_viscosity, e_eff)
            r_b, r_g = 0.5 * d, f * d
            head[P_XI_I + race] = (r_b + r_g) / (4.0 * r_b * r_g)  # 1 / (2 R_d)
        head[P_SIGMA] = math.hypot(ehl.roughness_ball, ehl.roughness_race)
        head[[P_MU_T, P_K_S, P_RHOC_S, P_K_OIL]] = (ehl.traction_coefficient, ehl.solid_conductivity,
                                                    ehl.solid_density * ehl.solid_heat_capacity,
                                                    float(spec.oil.conductivity(t_oil)))
        head[P_MBALL] = spec.ball_density * math.pi * d**3 / 6.0
        head[[P_DIR, P_MASS, P_G]] = spec.thrust_direction, spec.cartridge_mass, gravity
        damper = spec.damper
        prm_d, ws_d = _pack_film(damper, damper.model, "outer", None)
        head[[P_DD, P_DL, P_DC]] = damper.diameter, damper.length, damper.clearance
        head[[P_DMU, P_PS, P_DMODEL]] = (float(spec.oil.dynamic_viscosity(spec.supply_temperature)) if damper.viscosity is None
                                          else damper.viscosity), spec.supply_pressure, FILM_MODEL_IDS[damper.model]
        head[[P_DOFF, P_DLEN]] = N_HEAD, prm_d.size
        # the damper film's axial shear on the centred cartridge, μ π D L / c (Couette)
        head[P_AXDRAG] = head[P_DMU] * math.pi * damper.diameter * damper.length / damper.clearance
        # the stop: a crowned face (sphere of radius R) on a flat, the exact Hertz point contact (the
        # elliptic fits of ``hertz_constants`` are 9 % stiff at k = 1): Q = (4/3) E* √R δ^1.5, E* = E'/2
        e_stop = effective_modulus(spec.stop_modulus, spec.stop_poisson, spec.stop_modulus, spec.stop_poisson)
        stiff = (2.0 / 3.0) * e_stop * math.sqrt(spec.stop_radius)
        head[[P_STOP_K, P_STOP_KE, P_STOP_EB, P_STOP_R, P_STOP_E]] = stiff, 1.0, 0.5 * math.pi, 0.5 * spec.stop_radius, e_stop
        head[P_PERBALL] = 1.0 if spec.per_ball_outputs else 0.0
        if cage is not None:
            # ball (D/2 both ways) in a radially oriented cylindrical pocket of radius D/2 + clearance
            # (seed 004 § 3.1: the cage as a set of radial cylinders): relative radii (D/2 + c)D/(2c) and D/2
            e_cage = effective_modulus(e_ball, nu_ball, cage.modulus, cage.poisson)
            r_p = 0.5 * d + cage.pocket_clearance
            k, e_bar, _, r, stiff = hertz_constants(1.0 / (2.0 / d - 1.0 / r_p), 0.5 * d, e_cage)
            head[[P_CAGE_K, P_CAGE_KE, P_CAGE_EB, P_CAGE_R, P_CAGE_E]] = stiff, k, e_bar, r, e_cage
            head[P_CAGE_C] = cage.pocket_clearance
            head[P_CAGE_J] = cage.mass * (0.5 * dm) ** 2
            head[P_CAGE_OUT] = N_FORCE + self.diag_names.index("cage.pocket_force")
        self.params = np.concatenate([head, prm_d])
        self._ws0 = np.concatenate([np.zeros(2 * spec.ball_count), ws_d])
        self.params[P_DA0] = self.preload_displacement()
        self.params[P_S0] = (spec.preload / stiff) ** (2.0 / 3.0)

    # ---------------------------------------------------------------- axial load path (``ball_axial``)
    def ball_set_force(self, displacement, speed=0.0) -> float:
        """Axial force (N, >= 0: an angular-contact bearing carries load one way) the centred ball set
        carries at axial ``displacement`` (m) and ``speed`` (rad/s)."""
        return max(float(ball_set_axial_force(self.params, float(displacement), float(speed))), 0.0)

    def stop_force(self, penetration) -> float:
        """Force (N) of the cartridge's axial stop at ``penetration`` (m; Hertz, K δ^1.5)."""
        return float(self.params[P_STOP_K] * max(penetration, 0.0) ** 1.5)

    def axial_start_state(self, z: float, speed: float) -> np.ndarray:
        """The bearing's states at rest with the journal centred at axial position z (m): the cartridge
        where the balls' axial force and its stop balance (``ball_axial.cartridge_position``)."""
        from turbobearing.bearings.ball_axial import cartridge_position

        st = self.initial_state(speed)
        st[S_Z] = cartridge_position(self, z, speed)
        return st

    def axial_force(self, z: float, speed: float, state=None) -> float:
        """Axial force (N) on the centred journal at axial position z (m) at rest, the cartridge at its
        balance (or in ``state``)."""
        st = self.axial_start_state(z, speed) if state is None else state
        da = self.params[P_DA0] + self.spec.thrust_direction * (z - st[S_Z])
        return -self.spec.thrust_direction * self.ball_set_force(da, speed)

    def travel(self) -> tuple[float, float]:
        return -2e-4, 2e-4

    def contact_displacement(self) -> float:
        """Axial displacement (m) at which the centred balls first touch both races (the clearance taken up)."""
        p = self.params
        a = p[P_RGI] + p[P_RGO]
        return math.sqrt(max(a * a - p[P_A2] ** 2, 0.0)) - p[P_A1]

    def preload_displacement(self, force=None) -> float:
        """Axial displacement (m) at which the bearing carries its preload (or ``force``, N) at standstill."""
        from scipy.optimize import brentq

        force = self.spec.preload if force is None else force
        d0 = self.contact_displacement()
        if force <= 0.0:
            return d0
        hi = d0 + 1e-7
        while self.ball_set_force(hi) < force:
            hi = d0 + 2.0 * (hi - d0)
        return brentq(lambda x: self.ball_set_force(x) - force, d0, hi, xtol=1e-16, rtol=1e-14)

    # ---------------------------------------------------------------- interface
    def workspace(self):
        return self._ws0.copy()

    def initial_state(self, shaft_speed=0.0):
        """Cartridge centred at rest, cage at angle 0 (with ball–cage contacts: at the balls' nominal
        speed, each ball centred in its pocket)."""
        st = np.zeros(self.n_states)
        if self.spec.cage is not None:
            st[S_WCAGE] = 0.5 * shaft_speed * (1.0 - self.spec.ball_diameter * math.cos(self.spec.contact_angle)
                                               / self.spec.pitch_diameter)
        return st

    def start_state(self, load, speed, housing=(0.0, 0.0), z=0.0):
        """The steady operating point under ``load`` at ``speed`` with the journal at axial position ``z``
        (``steady_state``): the ball set deflected under the load, the cartridge resting in its damper."""
        ss = steady_state(self, load, speed, housing, z=z)
        return ss.state, ss.journal

    def damper_coefficients(self) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) of the damper film for small motion of the centred cartridge (2×2; a squeeze film has
        no stiffness of its own)."""
        from turbobearing.film.dyncoef import dynamic_coefficients

        p = self.params
        z = self.spec.ball_count
        model = int(p[P_DMODEL])
        prm = p[int(p[P_DOFF]):int(p[P_DOFF]) + int(p[P_DLEN])]

        def kernel(*a):
            film_kernel(model, *a)

        K, C, _ = dynamic_coefficients(kernel, prm, self.workspace()[2 * z:], 0.0, 0.0, D=p[P_DD], L=p[P_DL],
                                       c=p[P_DC], mu=p[P_DMU], p_s=p[P_PS], dx=1e-3 * p[P_DC])
        return K, C

    def support_coefficients(self, load, speed, whirl=None, z=0.0) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) (2×2) of the whole support as the rotor sees it at whirl frequency ``whirl`` (rad/s;
        default ``speed``, where the critical speeds lie): the ball set, linearised at the steady
        operating point under ``load`` at ``speed``, in series with the cartridge mass on the damper
        film (centred), Z = ((K_b + iωC_b)⁻¹ + (−m_c ω² + iωC_d + K_d)⁻¹)⁻¹, K = Re Z, C = Im Z / ω.
        At ω = 0 the support has no stiffness: the damper carries no static load. ``z``: the journal's
        axial position (``ball_axial.axial_position``: the rotor's thrust shared by the pair)."""
        w = float(speed if whirl is None else whirl)
        ss = steady_state(self, load, speed, z=z)
        kb, cb = self.journal_coefficients(ss.state, ss.kinematics)
        if w == 0.0:
            return np.zeros((2, 2)), np.zeros((2, 2))
        kd, cd = self.damper_coefficients()
        zb = kb + 1j * w * cb
        zc = -self.spec.cartridge_mass * w * w * np.eye(2) + 1j * w * cd + kd
        z = np.linalg.inv(np.linalg.inv(zb) + np.linalg.inv(zc))
        return z.real, z.imag / w

    def coefficient_scales(self, kin):
        return 1e-6, 1e-6 * max(abs(kin[KIN_OMEGA]), 1.0)

    def outputs(self, state, kin):
        return self.outputs_dict(self.evaluate(state, kin)[1])


def steady_state(bearing: BallSFDBearing, load, speed, housing=(0.0, 0.0), tol=1e-10, z=0.0) -> SteadyState:
    """Journal and cartridge positions at which the bearing carries a constant ``load`` (N, (Wx, Wy), the
    force the rotor puts on the journal) at shaft ``speed`` (rad/s), cage at angle 0.

    The balls are massless and evenly spaced, so the cartridge takes the ball set's force unchanged: the
    ball set's deflection (journal relative to cartridge) and the cartridge's seat in the damper under
    load plus its weight are two separate balances. The journal sits at axial position ``z`` (m), the
    cartridge on its axial stop where the centred ball set's axial force puts it.
    """
    from scipy.optimize import root

    from turbobearing.bearings.interface import kinematics
    from turbobearing.errors import ParameterError, TurbobearingError

    wx, wy = float(load[0]), float(load[1])
    if not (math.isfinite(wx) and math.isfinite(wy)):
        raise ParameterError(f"load = {load} must be finite")
    if not (math.isfinite(speed) and speed >= 0.0):
        raise ParameterError(f"speed = {speed} rad/s must be >= 0")
    spec = bearing.spec
    ws = bearing.workspace()
    f_scale = max(math.hypot(wx, wy), 1.0)
    state = bearing.axial_start_state(z, speed)
    hx, hy = float(housing[0]), float(housing[1])
    ax = (float(z), 0.0, 0.0, 0.0)

    def solve(residual, guess, what):
        best = None
        for method in ("hybr", "lm"):
            sol = root(residual, guess, method=method, tol=tol)
            r = np.max(np.abs(residual(sol.x)))
            if best is None or r < best[1]:
                best = (sol.x, r)
            if r < 1e-8:
                break
        if best[1] > 1e-6:
            raise TurbobearingError(f"bearing {bearing.name!r}: no steady {what} found at {speed * 30 / math.pi:.0f} rpm "
                                    f"under load ({wx:.3g}, {wy:.3g}) N (largest scaled residual {best[1]:.2e})")
        return best[0]

    # ball set: journal displacement in the centred cartridge (µm unknowns)
    def balls(u):
        kin = kinematics((1e-6 * u[0], 1e-6 * u[1], 0.0, 0.0), speed, axial=ax)
        _, out = bearing.evaluate(state, kin, ws)
        return np.array([(out[OUT_FX] + wx) / f_scale, (out[OUT_FY] + wy) / f_scale])

    e = 1e-6 * solve(balls, np.array([0.0, 0.0]), "ball-set deflection")
    # cartridge in the damper under load + weight, the journal carried along (ball forces as above)
    c = spec.damper.clearance
    m_g = spec.cartridge_mass * bearing.params[P_G]
    fc_scale = max(math.hypot(wx, wy - m_g), 1.0)

    def cartridge(u):
        st = state.copy()
        st[S_X], st[S_Y] = hx + c * u[0], hy + c * u[1]
        kin = kinematics((st[S_X] + e[0], st[S_Y] + e[1], 0.0, 0.0), speed, (hx, hy, 0.0, 0.0), ax)
        ds, _ = bearing.evaluate(st, kin, ws)
        return np.array([ds[S_VX], ds[S_VY]]) * spec.cartridge_mass / fc_scale

    direction = math.atan2(wy - m_g, wx) if (wx or wy - m_g) else -0.5 * math.pi
    u = solve(cartridge, np.array([math.cos(direction), math.sin(direction)]), "cartridge seat")
    st = state.copy()
    st[S_X], st[S_Y] = hx + c * u[0], hy + c * u[1]
    kin = kinematics((st[S_X] + e[0], st[S_Y] + e[1], 0.0, 0.0), speed, (hx, hy, 0.0, 0.0), ax)
    _, out = bearing.evaluate(st, kin, ws)
    return SteadyState(bearing, st, kin, out, (wx, wy))
