"""The direct film's fast paths against its plain solve (one tolerance, every call solved afresh from the
previous field; for the mass-conserving model the natural-order sweep): plain, grooved, holed and
mass-conserving films along a whirl, with the perturbations a finite-difference Jacobian makes."""

import math

import numpy as np
import pytest

from turbobearing.film import outputs as o
from turbobearing.film.direct import W_G, W_P, pack_reynolds, reynolds_film, set_member_angles
from turbobearing.film.direct_flat import pack_reynolds_flat, reynolds_film_flat, solver_counters
from turbobearing.film.geometry import AxialGroove, CircumferentialGroove, FilmGeometry, Grid, SupplyHole

D, L, C, MU, P_S = 8.5e-3, 7.4e-3, 15e-6, 6e-3, 3e5
W_J, W_R = 10500.0, 3100.0
FILMS = {
    "plain": (FilmGeometry(D=D, L=L, c=C), "reynolds"),
    "grooved": (FilmGeometry(D=D, L=L, c=C, axial_grooves=tuple(
        AxialGroove(angle=k * math.pi / 3, arc=math.radians(24), depth=8e-6) for k in range(6))), "reynolds"),
    "holed": (FilmGeometry(D=D, L=L, c=C, holes=tuple(
        SupplyHole(2 * math.pi * k / 4, 0.0, 1.2e-3, surface="outer") for k in range(4))), "reynolds"),
}
FILMS["jfo"] = (FILMS["holed"][0], "jfo")  # a mass-conserving film needs its supply
TOL, TOL_FAR = 1e-11, 1e-7
KEYS = [o.FX, o.FY, o.T_INNER, o.T_OUTER, o.Q_SIDE]


def whirl(k):
    """(ex, ey, vex, vey, ring angle) of a journal whirling at half speed, 40 steps per period."""
    a = 2 * math.pi * k / 40
    e = 0.5 * C * (1 + 0.15 * math.sin(3 * a))
    wh = 0.45 * W_J
    return e * math.cos(a), e * math.sin(a), -e * wh * math.sin(a), e * wh * math.cos(a), 0.4 + 0.02 * k


def call(prm, ws, ex, ey, vx, vy, ang, w_in=W_J):
    out = np.zeros(o.N_OUT)
    set_member_angles(ws, 0.0, ang)
    reynolds_film(ex, ey, vx, vy, w_in, W_R, D, L, C, MU, P_S, prm, ws, out)
    return out


@pytest.mark.parametrize("name", list(FILMS))
def test_two_tolerances_give_the_plain_solves_forces_and_their_finite_differences(name):
    """Calls away from the reference at tol_far = 1e-7 stay within 1e-5 of the plain solve at 1e-11; the
    Jacobian's kind of perturbations (near calls: position, velocity, ring angle, journal speed; here a
    few 1e-7 of their scales, so that the plain solve's own error stays well below the differences)
    give the plain solve's difference quotients within 0.5 %, also a perturbation along an earlier
    one's direction, answered by scaling without a solve."""
    geo, cav = FILMS[name]
    plain = pack_reynolds(geo, Grid(121, 21), cavitation=cav, tol=TOL, max_iter=100000)
    fast = pack_reynolds(geo, Grid(121, 21), cavitation=cav, tol=TOL, tol_far=TOL_FAR, max_iter=100000)
    for k in range(4):
        ex, ey, vx, vy, ang = whirl(k)
        a = call(*plain, ex, ey, vx, vy, ang)
        b = call(*fast, ex, ey, vx, vy, ang)
        scale = math.hypot(a[o.FX], a[o.FY])
        assert np.all(np.abs(b[KEYS[:2]] - a[KEYS[:2]]) < 1e-5 * scale), (k, a[KEYS], b[KEYS])
        assert b[o.T_INNER] == pytest.approx(a[o.T_INNER], rel=1e-5)
    dx, dv, da = 1e-11, 1e-7, 1e-4
    perturbed = [((ex + dx, ey, vx, vy, ang), dx), ((ex, ey + dx, vx, vy, ang), dx), ((ex, ey, vx + dv, vy, ang), dv),
                 ((ex, ey, vx, vy, ang + da), da), ((ex - 2 * dx, ey, vx, vy, ang), -2 * dx)]
    noise = 1e-9 * np.abs(a[KEYS])  # the plain solve's own error (a few times its tolerance)
    dw = 1e-6 * W_J  # journal speed: a relative perturbation, as the Jacobian's drive column makes it
    perturbed.append(((ex, ey, vx, vy, ang, W_J + dw), dw))
    for (args, d) in perturbed:
        change = [call(prm, ws, *args)[KEYS] - base[KEYS] for prm, ws, base in ((*plain, a), (*fast, b))]
        assert np.all(np.abs(change[1] - change[0]) <= 5e-3 * np.abs(change[0]) + noise), (name, d, change)


def test_near_calls_along_an_earlier_direction_are_scaled_and_counted():
    """A ring-position perturbation moves the inner film like the journal's, with the opposite sign: the
    flat kernel (as the bearings call it) answers it from the journal's without sweeping."""
    geo, _ = FILMS["holed"]
    prm, ws = pack_reynolds_flat(geo, Grid(121, 21), tol=TOL, tol_far=TOL_FAR, max_iter=100000)
    out = np.zeros(o.N_OUT)
    ex, ey, vx, vy, _ = whirl(3)
    args = (W_J, W_R, D, L, C, MU, P_S, prm, ws, out)
    reynolds_film_flat(ex, ey, vx, vy, *args)
    base = out.copy()
    reynolds_film_flat(ex + 1e-13, ey, vx, vy, *args)
    up = out.copy()
    calls, sweeps, hits, near, near_sweeps, refine, scaled = solver_counters(prm, ws)
    assert near == 1 and refine == 1 and scaled == 0
    reynolds_film_flat(ex - 3e-13, ey, vx, vy, *args)
    assert solver_counters(prm, ws)[-1] == 1 and solver_counters(prm, ws)[1] == sweeps and out[o.N_ITER] == 0
    assert np.allclose((out[KEYS] - base[KEYS]) / -3e-13, (up[KEYS] - base[KEYS]) / 1e-13, rtol=1e-9, atol=0)


def test_features_kept_between_calls_equal_features_evaluated_afresh():
    """Calls at the same member angles reuse the hole weights and groove fields of the previous call: the
    same outputs as a fresh workspace (which evaluates them)."""
    for name in ("holed", "grooved"):
        geo, _ = FILMS[name]
        prm, ws = pack_reynolds(geo, Grid(121, 21), tol=1e-10, max_iter=100000)
        call(prm, ws, *whirl(1))
        ex, ey, vx, vy, _ = whirl(2)
        again = call(prm, ws, ex, ey, vx, vy, whirl(1)[4])
        fresh = call(*pack_reynolds(geo, Grid(121, 21), tol=1e-10, max_iter=100000), ex, ey, vx, vy, whirl(1)[4])
        assert np.allclose(again[KEYS], fresh[KEYS], rtol=1e-8, atol=0), name


@pytest.mark.parametrize("n_phi", [121, 120])
def test_jfo_zebra_sweep_equals_the_natural_sweep(n_phi):
    """The mass-conserving model in zebra row order (the default) and in ``reynolds.sor``'s natural order
    solve the same discrete problem: same pressure and fill fields from a cold start on fed films with
    holes, grooves and a supply groove."""
    grooved = FilmGeometry(D=D, L=L, c=C, axial_grooves=FILMS["grooved"][0].axial_grooves,
                           holes=(SupplyHole(0.0, 0.0, 1.5e-3, surface="outer"),))
    circ = FilmGeometry(D=D, L=L, c=C, holes=(SupplyHole(0.3, 1.5e-3, 1.2e-3, surface="outer"),),
                        circumferential_grooves=(CircumferentialGroove(-2.0e-3, 0.8e-3),))
    for geo in (FILMS["holed"][0], grooved, circ):
        fields = []
        for solver in ("ordered", "natural"):
            prm, ws = pack_reynolds(geo, Grid(n_phi, 21), cavitation="jfo", tol=1e-12, max_iter=200000, solver=solver)
            out = call(prm, ws, *whirl(5))
            assert out[o.RESIDUAL] <= 1e-12 and 0.1 < out[o.CAV_FRAC] < 0.9
            fields.append((ws[W_P].copy(), ws[W_G].copy(), out[KEYS].copy()))
        (p0, g0, f0), (p1, g1, f1) = fields
        assert np.abs(p0 - p1).max() < 1e-9 * p1.max() and np.abs(g0 - g1).max() < 1e-8
        assert np.allclose(f0, f1, rtol=1e-8, atol=0)
