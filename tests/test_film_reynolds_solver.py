"""Direct Reynolds solver internals that a time integrator relies on: the red-black solver solves the
same equations as the general one, a turning feed hole changes the film continuously, and the forces
at the bearings' tolerance are smooth enough for finite-difference Jacobians."""

import math

import numpy as np
import pytest

from turbobearing.bearings.floating_ring import DIRECT_FILM_TOL
from turbobearing.film import outputs as o
from turbobearing.film.direct import (
    F_OMEGA_P, commit, set_time_step, W_AE, W_AN, W_CE, W_G, W_ID, W_MASK, W_P, W_RB, W_RR, W_SW, W_TA, W_TB, pack_reynolds, reynolds_film,
    set_member_angles,
)
from turbobearing.film.geometry import CircumferentialGroove, FilmGeometry, Grid, SupplyHole
from turbobearing.film.reynolds import MODEL_REYNOLDS, sor, sor_red_black
from turbobearing.film.thickness import FREE, SUPPLY

D, L, C, MU = 8.5e-3, 7.4e-3, 15e-6, 6e-3  # a turbocharger inner film
W_J, W_R = 10500.0, 3100.0  # journal and ring speed, rad/s
P_S = 3e5


def ring_film(grid, tol=1e-12, holes=4):
    geo = FilmGeometry(D=D, L=L, c=C, holes=tuple(SupplyHole(2 * math.pi * k / holes, 0.0, 1.2e-3, surface="outer")
                                                  for k in range(holes)))
    return pack_reynolds(geo, grid, tol=tol, max_iter=100000)


def solve(prm, ws, ex, ey, vex=0.0, vey=0.0):
    out = np.zeros(o.N_OUT)
    reynolds_film(ex, ey, vex, vey, W_J, W_R, D, L, C, MU, P_S, prm, ws, out)
    return out


@pytest.mark.parametrize("n_phi", [121, 120])
def test_red_black_solver_equals_the_general_sweep(n_phi):
    """Same discrete problem (cavitation, partly covered hole nodes, a supply groove; odd n has the
    seam colour, even n none), solved by both solvers from zero: same pressure field."""
    geo = FilmGeometry(D=D, L=L, c=C, holes=(SupplyHole(0.3, 1.5e-3, 1.2e-3, surface="outer"),),
                       circumferential_grooves=(CircumferentialGroove(-2.0e-3, 0.8e-3),))
    prm, ws = pack_reynolds(geo, Grid(n_phi, 21), tol=1e-13, max_iter=100000)
    out = solve(prm, ws, 0.6 * C * math.cos(-1.0), 0.6 * C * math.sin(-1.0), 0.1 * C * W_J, 0.0)
    assert 0.2 < out[o.CAV_FRAC] < 0.8
    mask, sw = ws[W_MASK], ws[W_SW]
    assert np.any((sw > 0) & (mask == FREE)) and np.any(mask == SUPPLY)
    p_sup = P_S / (MU * (D / 2 / C) ** 2)
    fields = []
    for solver in ("red-black", "general"):
        P = np.where(mask == FREE, 0.0, ws[W_P])
        if solver == "red-black":
            it, ch = sor_red_black(P, mask, ws[W_AE], ws[W_AN], ws[W_ID], ws[W_RR], sw, p_sup, prm[0][F_OMEGA_P],
                                   1e-14, 100000, ws[W_RB])
        else:
            it, ch = sor(P, ws[W_G].copy(), mask, ws[W_AE], ws[W_AN], ws[W_CE], ws[W_TA], ws[W_TB], ws[W_ID], ws[W_RR],
                         sw, p_sup, MODEL_REYNOLDS, prm[0][F_OMEGA_P], 1.0, 1e-14, 100000)
        assert ch <= 1e-14 and it < 100000
        fields.append(P)
    assert np.abs(fields[0] - fields[1]).max() < 1e-11 * fields[1].max()
    assert np.abs(fields[0] - ws[W_P]).max() < 1e-10 * fields[1].max()  # and what the kernel left


def test_turning_feed_holes_change_the_film_continuously():
    """A ring with four feed holes turning by two node spacings in 40 steps: the force changes in steps
    of similar size (before the hole weights, nodes entering and leaving a footprint made jumps of up to
    3 % of the force between steps a twentieth of a node apart).  The friction torque keeps the small
    jumps of the Reynolds model itself: its fill ratio (streamers) switches to 1 where a node's pressure
    leaves the cavitation pressure, a node's share of the shear (here < 5e-4 of the torque)."""
    grid = Grid(121, 21)
    prm, ws = ring_film(grid)
    ex, ey = 0.5 * C * math.cos(-1.0), 0.5 * C * math.sin(-1.0)
    dphi = 2 * math.pi / grid.n_phi
    f = []
    for k in range(41):
        set_member_angles(ws, 0.0, 0.37 + k * dphi / 20)
        out = solve(prm, ws, ex, ey)
        f.append((out[o.FX], out[o.FY], out[o.T_OUTER]))
    f = np.array(f)
    d = np.abs(np.diff(f, axis=0))
    assert np.all(d[:, :2].max(axis=0) < 3.0 * np.median(d[:, :2], axis=0)), d.max(axis=0) / np.median(d, axis=0)
    assert d[:, 2].max() < 5e-4 * np.abs(f[:, 2]).max()
    # the turning is felt (the holes are no pressure-free decoration) but smoothly
    assert np.ptp(f[:, 1]) > 1e-3 * abs(f[:, 1]).max()


def test_hole_weights_are_a_partition_of_the_hole_area():
    grid = Grid(121, 21)
    prm, ws = ring_film(grid, holes=1)
    for alpha in (0.0, 0.013, 0.4):
        set_member_angles(ws, 0.0, alpha)
        solve(prm, ws, 0.0, 0.3 * C)
        mask, sw = ws[W_MASK], ws[W_SW]
        cells = (mask == SUPPLY).sum() + sw[mask == FREE].sum()
        cell_area = (D / 2 * 2 * math.pi / grid.n_phi) * (L / (grid.n_z - 1))
        assert cells * cell_area == pytest.approx(math.pi * 0.6e-3**2, rel=5e-3), alpha
        assert np.all((sw >= 0) & (sw < 1)) and np.all(sw[mask != FREE] == 0)


def test_forces_at_the_bearing_tolerance_are_smooth_for_finite_differences():
    """The integrator perturbs positions by 1e-7 of max(|x|, 1 µm): at the floating-ring films'
    tolerance a 1e-13 m step gives the derivative of a 1e-9 m central difference within 0.5 %, warm
    started from the neighbouring solution as in a Jacobian (at the old 1e-9 it was 8 % off)."""
    prm, ws = ring_film(Grid(121, 21), tol=DIRECT_FILM_TOL)
    ex, ey, vx, vy = 0.5 * C * math.cos(-1.0), 0.5 * C * math.sin(-1.0), -0.3 * C * 2000, 0.2 * C * 2000
    for k in range(3):
        solve(prm, ws, ex * (1 + 0.01 * k), ey, vx, vy)
    base = solve(prm, ws, ex, ey, vx, vy)[[o.FX, o.FY]].copy()
    ref = (solve(prm, ws, ex + 1e-9, ey, vx, vy)[[o.FX, o.FY]] - solve(prm, ws, ex - 1e-9, ey, vx, vy)[[o.FX, o.FY]]) / 2e-9
    solve(prm, ws, ex, ey, vx, vy)
    small = (solve(prm, ws, ex + 1e-13, ey, vx, vy)[[o.FX, o.FY]] - base) / 1e-13
    assert np.abs(small - ref).max() < 5e-3 * np.abs(ref).max(), (small, ref)


def test_a_repeated_call_is_answered_from_the_memo():
    """Same inputs as the previous call: the previous outputs, no sweep; any changed input (here the
    ring angle, or a committed history in the transient model) solves again."""
    prm, ws = ring_film(Grid(61, 11))
    ex, ey = 0.4 * C, -0.2 * C
    first = solve(prm, ws, ex, ey, 0.01, 0.0).copy()
    again = solve(prm, ws, ex, ey, 0.01, 0.0)
    assert again[o.N_ITER] == 0 and first[o.N_ITER] > 10
    same = [k for k in range(o.N_OUT) if k != o.N_ITER]
    assert np.array_equal(again[same], first[same])
    set_member_angles(ws, 0.0, 0.01)
    turned = solve(prm, ws, ex, ey, 0.01, 0.0)
    assert turned[o.N_ITER] > 0 and turned[o.FY] != first[o.FY]
    prm, ws = pack_reynolds(FilmGeometry(D=D, L=L, c=C), Grid(61, 11), cavitation="jfo", tol=1e-10, max_iter=100000)
    set_time_step(ws, 1e-5)
    solve(prm, ws, ex, ey, 0.01, 0.0)
    commit(ws)
    assert solve(prm, ws, ex, ey, 0.01, 0.0)[o.N_ITER] > 0
