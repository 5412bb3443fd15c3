"""Thrust pad films (turbobearing.film.thrust) against closed forms, series solutions and conservation."""

import math

import numpy as np
import pytest
from scipy.integrate import dblquad, quad, solve_bvp, trapezoid

from turbobearing.errors import ParameterError
from turbobearing.film import thrust as T
from turbobearing.film.contact import asperity_pressure, pack_contact


# --- plane inclined slider, infinitely wide: closed form ------------------------------------------
# With K = a − 1 (a = h_max / h_min) and ξ = x / L from the leading edge, the 1-D Reynolds equation
# integrates to p h_min² / (μ U L) = 6 K ξ (1 − ξ) / ((2 + K)(a − K ξ)²), which gives
#   load     = 6 / K² [ln a − 2 K / (2 + K)]
#   friction = 4 / K ln a − 6 / (2 + K)            (drag on the moving runner)
# (e.g. Hamrock, Schmid & Jacobson, Fundamentals of Fluid Film Lubrication, 2nd ed., 2004, ch. 8).
# The centre of pressure is the quadrature of that closed-form pressure.

def closed_form(a):
    K = a - 1.0

    def p(xi):
        return 6.0 * K * xi * (1.0 - xi) / ((2.0 + K) * (a - K * xi) ** 2)

    load = 6.0 / K**2 * (math.log(a) - 2.0 * K / (2.0 + K))
    friction = 4.0 / K * math.log(a) - 6.0 / (2.0 + K)
    x_cp = quad(lambda x: x * p(x), 0.0, 1.0, epsabs=1e-14)[0] / quad(p, 0.0, 1.0, epsabs=1e-14)[0]
    return load, friction, x_cp


@pytest.mark.parametrize("a", [1.2, 1.5, 2.2, 3.0, 5.0])
def test_infinitely_wide_slider_matches_the_closed_form(a):
    load, friction, x_cp = closed_form(a)
    r = T.slider_pad(a, math.inf, n_along=801)
    assert r.load == pytest.approx(load, rel=2e-5)
    assert r.friction == pytest.approx(friction, rel=5e-5)
    assert r.x_cp == pytest.approx(x_cp, abs=1e-5)
    assert r.flow == pytest.approx(a / (1.0 + a), rel=2e-5)  # Q = U h_min a / (1 + a): the flux at p' = 0


def test_load_is_largest_near_taper_ratio_2_2():
    ratios = np.round(np.arange(1.8, 2.61, 0.05), 3)
    loads = [T.slider_pad(a, n_along=401).load for a in ratios]
    best = ratios[int(np.argmax(loads))]
    assert best == pytest.approx(2.2, abs=0.05)  # the closed form's optimum: K = 1.19, a = 2.19, load 0.1602
    assert max(loads) == pytest.approx(0.1602, abs=2e-4)


# --- finite width: the series solution ------------------------------------------------------------
# Michell (1905) and Muskat, Morgan & Meres (J. Appl. Phys. 11, 208, 1940) solve the finite pad by a Fourier
# series across the width, p = Σ p_n(ξ) sin(nπ y / B) over odd n, each p_n from the ODE
# (H³ p_n')' − (nπ L/B)² H³ p_n = 6 H' · 4 / (nπ). Here each p_n is integrated independently of the
# finite-volume solver (scipy collocation, solve_bvp); 13 odd modes converge the load to 3e-5.

def series_solution(a, width_over_length, n_max=25):
    K = a - 1.0
    lam = 1.0 / width_over_length
    x = np.linspace(0.0, 1.0, 201)

    def H(s):
        return a - K * s

    load = xm = 0.0
    friction = math.log(a) / K  # ∫ 1/H dξ
    for n in range(1, n_max + 1, 2):
        k2 = (lam * n * math.pi) ** 2
        src = -6.0 * K * 4.0 / (n * math.pi)
        sol = solve_bvp(lambda s, y: np.vstack([y[1] / H(s) ** 3, k2 * H(s) ** 3 * y[0] + src]),
                        lambda ya, yb: np.array([ya[0], yb[0]]), x, np.zeros((2, x.size)), tol=1e-8, max_nodes=100000)
        assert sol.success
        s, p, q = sol.x, sol.y[0], sol.y[1]
        wy = 2.0 / (n * math.pi)  # ∫ sin(nπY) dY
        load += wy * trapezoid(p, s)
        xm += wy * trapezoid(p * s, s)
        friction += wy * trapezoid(0.5 * q / H(s) ** 2, s)
    return load, friction, xm / load


@pytest.fixture(scope="module")
def square_series():
    return series_solution(2.0, 1.0)


@pytest.mark.parametrize("bl", [0.5, 2.0])
def test_finite_width_slider_matches_the_series_solution(bl):
    load, friction, x_cp = series_solution(2.0, bl)
    r = T.slider_pad(2.0, bl, n_along=121, n_across=61)
    assert r.load == pytest.approx(load, rel=1.5e-3)
    assert r.friction == pytest.approx(friction, rel=2e-4)
    assert r.x_cp == pytest.approx(x_cp, abs=2e-4)


def test_square_pad_side_leakage_factor(square_series):
    # the square pad at a = 2 carries 0.0693 / 0.1589 = 0.436 of the infinitely wide pad's load
    load, _, _ = square_series
    r = T.slider_pad(2.0, 1.0, n_along=121, n_across=61)
    wide = T.slider_pad(2.0, math.inf, n_along=401)
    assert r.load == pytest.approx(load, rel=1.5e-3)
    assert r.load / wide.load == pytest.approx(0.436, abs=0.002)


def test_finite_width_grid_convergence_is_second_order(square_series):
    load, _, _ = square_series
    err = [abs(T.slider_pad(2.0, 1.0, n_along=n, n_across=(n + 1) // 2).load - load) for n in (21, 41, 81)]
    ratios = [err[0] / err[1], err[1] / err[2]]
    assert all(3.0 < q < 5.0 for q in ratios), ratios  # 2nd order: the error quarters per halving of the step


def test_slider_bad_input_names_the_parameter():
    with pytest.raises(ParameterError, match="taper_ratio"):
        T.slider_pad(0.8)
    with pytest.raises(ParameterError, match="width_over_length"):
        T.slider_pad(2.0, -1.0)


# --- sector pads and the kernel table --------------------------------------------------------------

PADS = T.SectorPads(inner_radius=0.006, outer_radius=0.011, n_pads=6, groove_angle=math.radians(12.0),
                    taper_depth=25e-6, taper_fraction=0.7)


@pytest.fixture(scope="module")
def table():
    return T.sector_table(PADS)


@pytest.fixture(scope="module")
def prm(table):
    return T.pack_table(table, pack_contact(sigma=0.3e-6, e_composite=1.1e11))


def face(prm, h, hdot=0.0, omega=8000.0, mu=0.008, p_s=3e5):
    out = np.zeros(T.N_FACE_OUT)
    T.thrust_face(prm, h, hdot, omega, mu, p_s, out)
    return dict(zip(T.FACE_OUT_NAMES, out))


def direct_load(h, hdot, omega, mu, p_s, grid=(121, 61)):
    """Load of all pads from a fresh solve on a finer grid than the table's."""
    (pw, psq, ps), th, rho = T.sector_fields(PADS, h / PADS.taper_depth, *grid)
    d = PADS.taper_depth
    p = mu * omega * PADS.outer_radius**2 / d**2 * pw + mu * hdot * PADS.outer_radius**2 / d**3 * psq + p_s * ps
    w = (T._trapezoid(rho) * rho)[:, None] * T._trapezoid(th)[None, :]
    return np.sum(w * np.maximum(p, 0.0)) * PADS.outer_radius**2 * PADS.n_pads, p.min()


@pytest.mark.parametrize("h, hdot", [(3.3e-6, 0.0), (8.7e-6, -2e-3), (21e-6, 0.0), (61e-6, -1e-2)])
def test_kernel_load_matches_a_direct_solve_between_table_nodes(prm, h, hdot):
    ref, pmin = direct_load(h, hdot, 8000.0, 0.008, 3e5)
    assert pmin >= 0.0  # steady or approaching: every share is non-negative, the superposition is exact
    assert face(prm, h, hdot)["force"] == pytest.approx(ref, rel=2e-3)


def test_speed_enters_linearly_through_the_wedge_share(prm):
    w_only = [face(prm, 10e-6, omega=w, p_s=0.0)["force"] for w in (2000.0, 4000.0, 8000.0)]
    assert w_only[1] == pytest.approx(2 * w_only[0], rel=1e-12)
    assert w_only[2] == pytest.approx(4 * w_only[0], rel=1e-12)
    supply_only = face(prm, 10e-6, omega=0.0, p_s=3e5)
    assert 0.0 < supply_only["force"] < 3e5 * PADS.n_pads * PADS.pad_angle / 2 * (PADS.outer_radius**2 - PADS.inner_radius**2)
    assert supply_only["power_loss"] == 0.0  # a runner at rest: its Poiseuille shear does no work


def test_couette_friction_matches_quadrature_of_the_shear(prm):
    """p_s = 0 and a thick film: the pressure share of the drag is checked on its own by the slider tests;
    here the Couette part μ ω ∫ r³ / h dr dθ from an independent quadrature of the pad geometry."""
    h, omega, mu = 40e-6, 8000.0, 0.008
    end = PADS.taper_fraction * PADS.pad_angle

    def hh(th):
        return h + PADS.taper_depth * max(0.0, 1.0 - th / end)

    couette = PADS.n_pads * mu * omega * dblquad(lambda r, th: r**3 / hh(th), 0.0, PADS.pad_angle,
                                                  PADS.inner_radius, PADS.outer_radius, epsabs=0, epsrel=1e-10)[0]
    r = face(prm, h, omega=omega, mu=mu, p_s=0.0)
    drag = -r["friction_torque"]
    assert drag > couette  # the pressure flow adds drag on the runner over a converging film
    assert drag == pytest.approx(couette, rel=0.05)
    assert r["power_loss"] == pytest.approx(drag * omega, rel=1e-12)


def test_separating_film_is_truncated_at_ambient_and_flagged(prm):
    ref, pmin = direct_load(8.0e-6, 0.05, 8000.0, 0.008, 3e5)
    assert pmin < 0.0
    r = face(prm, 8.0e-6, hdot=0.05)
    assert r["cavitated_fraction"] > 0.0
    assert r["force"] == pytest.approx(ref, rel=0.03)  # on the table's coarser nodes, same truncation
    assert face(prm, 8.0e-6)["cavitated_fraction"] == 0.0


def test_collapsed_film_gives_greenwood_tripp_contact_and_the_flag(prm):
    thin = face(prm, 0.3e-6, omega=0.0, p_s=0.0)
    assert thin["contact"] == 1.0 and thin["contact_force"] > 0.0
    # the flat land (1 − f of the pad) sits at h_min: its asperity pressure over its area bounds the force
    land = PADS.n_pads * (1.0 - PADS.taper_fraction) * PADS.pad_angle / 2 * (PADS.outer_radius**2 - PADS.inner_radius**2)
    ke = pack_contact(sigma=0.3e-6, e_composite=1.1e11)[1]
    p_land = asperity_pressure(0.3e-6, 0.3e-6, ke)
    assert thin["contact_force"] == pytest.approx(p_land * land, rel=0.15)
    assert face(prm, 5e-6)["contact"] == 0.0


def test_oil_flow_balances_the_couette_flow_of_a_thick_film(prm):
    """Far from the pads (H = 80) the pressure is small: the inflow is nearly the Couette flow ω r h / 2 at
    the leading edge, Σ_pads ω (h + δ) ∫ r dr / 2, less the pressure's back flow (0.6 % for the infinitely
    wide slider of the same taper ratio, 2 / (1 + a); less with side leakage)."""
    h, omega = 2e-3, 8000.0
    r = face(prm, h, omega=omega, p_s=0.0)
    couette = PADS.n_pads * omega * (h + PADS.taper_depth) * (PADS.outer_radius**2 - PADS.inner_radius**2) / 4.0
    a = 1.0 + PADS.taper_depth / h
    assert couette * 2.0 / (1.0 + a) < r["oil_flow"] < couette


@pytest.mark.parametrize("change, key", [
    (dict(outer_radius=0.006), "outer_diameter_mm"),
    (dict(taper_depth=-5e-6), "taper_depth_um"),
    (dict(groove_angle=math.radians(55.0)), "groove_angle_deg"),
    (dict(taper_fraction=1.4), "taper_fraction"),
    (dict(n_pads=0), "pads"),
])
def test_sector_pads_bad_input_names_the_key(change, key):
    import dataclasses

    with pytest.raises(ParameterError, match=key):
        T.sector_table(dataclasses.replace(PADS, **change))


def test_pressure_flow_torque_matches_the_gradient_form_on_a_fine_grid(prm):
    """The kernel's pressure share of the drag (by parts, on its coarse nodes) against ∫∫ (h/2) ∂θp r dr dθ
    with ∂θp from np.gradient on a fresh 4× finer solve, supply pressure included."""
    h, omega, mu, p_s = 12e-6, 8000.0, 0.008, 3e5
    d, ro = PADS.taper_depth, PADS.outer_radius
    (pw, psq, ps), th, rho = T.sector_fields(PADS, h / d, 121, 57)
    p = mu * omega * ro**2 / d**2 * pw + p_s * ps
    H = h / d + T._taper_shape(PADS)(th[None, :], rho[:, None])
    w = T._trapezoid(rho)[:, None] * T._trapezoid(th)[None, :]
    ref = PADS.n_pads * ro**2 * d * np.sum(w * 0.5 * H * rho[:, None] * np.gradient(p, th, axis=1, edge_order=2))
    end = PADS.taper_fraction * PADS.pad_angle
    couette = PADS.n_pads * mu * omega * dblquad(
        lambda r, t: r**3 / (h + d * max(0.0, 1.0 - t / end)), 0.0, PADS.pad_angle, PADS.inner_radius,
        PADS.outer_radius, epsabs=0, epsrel=1e-10)[0]
    drag = -face(prm, h, omega=omega, mu=mu, p_s=p_s)["friction_torque"]
    assert drag - couette == pytest.approx(ref, rel=0.02)


def test_sector_table_from_the_user_cache_equals_a_fresh_build(tmp_path, monkeypatch):
    """A later process loads the table from the user cache: the same numbers as the build; a damaged
    file is rebuilt, another geometry gets its own file."""
    import dataclasses

    monkeypatch.setenv("TURBOBEARING_CACHE", str(tmp_path))
    small = dataclasses.replace(PADS, taper_fraction=0.6)
    T._cached_table.cache_clear()
    built = T.sector_table(small, 11, 5)
    (path,) = tmp_path.glob("thrust-sector-*.npz")
    T._cached_table.cache_clear()
    loaded = T.sector_table(small, 11, 5)
    ref = T._build_table(small, 11, 5)
    for f in dataclasses.fields(T.SectorTable):
        a, b, c = (getattr(t, f.name) for t in (built, loaded, ref))
        if f.name == "pads":
            assert a == b == c
        else:
            assert np.array_equal(a, c) and np.array_equal(b, c), f.name
            assert type(b) is type(c)
    path.write_bytes(path.read_bytes()[:-200])  # truncated
    T._cached_table.cache_clear()
    assert np.array_equal(T.sector_table(small, 11, 5).wedge, ref.wedge)
    T._cached_table.cache_clear()
    T.sector_table(dataclasses.replace(small, taper_depth=30e-6), 11, 5)
    assert len(list(tmp_path.glob("thrust-sector-*.npz"))) == 2
    T._cached_table.cache_clear()
