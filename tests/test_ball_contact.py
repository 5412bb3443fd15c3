"""Contact laws of the ball bearing against independent references: exact Hertz (complete elliptic
integrals), a published worked example, the Hamrock–Dowson formulas written out, and the short
squeeze-film-damper closed forms."""

import math

import numpy as np
import pytest

from turbobearing.bearings import sfd
from turbobearing.bearings.ball import ehl_film_thickness, hertz_point_contact
from turbobearing.bearings.ball_contact import ehl_stiffness_damping
from turbobearing.errors import ParameterError

E_STEEL, NU_STEEL = 208e9, 0.3


@pytest.mark.parametrize("ratio", [2.0, 4.0, 12.0, 30.0, 50.0])
def test_hertz_matches_the_exact_elliptic_integral_solution(ratio, exact_hertz):
    # a ball (r = 3 mm) in a conforming groove, Ry/Rx from 2 to 50 (ball-raceway contacts: 10-40;
    # the approximations drift beyond, 3 % in δ at 80)
    rx = 2.1e-3
    r_ball = 3e-3
    rx2 = 1.0 / (1.0 / rx - 1.0 / r_ball)  # race radius that gives this Rx with the ball
    ry_target = ratio * rx
    ry2 = -1.0 / (1.0 / r_ball - 1.0 / ry_target)  # concave groove
    c = hertz_point_contact(200.0, r_ball, r_ball, rx2, ry2, E_STEEL, NU_STEEL, E_STEEL, NU_STEEL)
    assert c.rx == pytest.approx(rx, rel=1e-12) and c.ry == pytest.approx(ry_target, rel=1e-12)
    k, a, b, delta, p = exact_hertz(200.0, c.rx, c.ry, c.e_reduced)
    # Hamrock–Brewe: ellipticity within 3.5 %, semi-axes and approach within 2.5 %, pressure 1.5 %
    assert c.k == pytest.approx(k, rel=0.035)
    assert c.a == pytest.approx(a, rel=0.025) and c.b == pytest.approx(b, rel=0.025)
    assert c.delta == pytest.approx(delta, rel=0.025) and c.p_max == pytest.approx(p, rel=0.015)


def test_hertz_circular_contact_is_the_classical_sphere_result():
    # two equal spheres: a = (3QR/(4E*))^(1/3), δ = a²/R (R the relative radius). Ry = Rx is the edge of
    # the Hamrock–Brewe fits (k = 1.034 instead of 1): √(ab) +1.1 %, p_max −2.2 %, δ −5.4 %
    q, r = 50.0, 5e-3
    c = hertz_point_contact(q, r, r, r, r, E_STEEL, NU_STEEL, E_STEEL, NU_STEEL)
    e_star = c.e_reduced / 2.0
    rr = r / 2.0
    a = (3.0 * q * rr / (4.0 * e_star)) ** (1 / 3)
    assert math.sqrt(c.a * c.b) == pytest.approx(a, rel=0.015)
    assert c.delta == pytest.approx(a * a / rr, rel=0.06)
    assert c.p_max == pytest.approx(3.0 * q / (2.0 * math.pi * a * a), rel=0.03)


def test_hertz_worked_example_6206_inner_race():
    # eng-tools.dev "Hertz contact" worked example: 6206 bearing, 1000 N radial, AISI 52100
    # (E = 210 GPa, ν = 0.3), ball 9.525 mm, inner groove radius 4.89 mm, pitch diameter 46.0 mm,
    # 9 balls, α = 0. Its inputs give the maximum ball load of Stribeck's rule with ordinary clearance,
    # Q = 5 F_r / Z = 555.6 N. Published: E* 115.4 GPa, R_eq 3.700 mm, k 12.19, a × b = 1.368 × 0.112 mm,
    # p0 1728 MPa.
    d, dm = 9.525e-3, 46.0e-3
    q = 5 * 1000.0 / 9
    c = hertz_point_contact(q, d / 2, d / 2, (dm - d) / 2, -4.89e-3, 210e9, 0.3, 210e9, 0.3)
    assert c.e_reduced / 2 == pytest.approx(115.4e9, rel=1e-3)
    assert 1.0 / (1.0 / c.rx + 1.0 / c.ry) == pytest.approx(3.700e-3, rel=1e-3)
    assert c.k == pytest.approx(12.19, rel=2e-3)
    assert c.a == pytest.approx(1.368e-3, rel=2e-3) and c.b == pytest.approx(0.112e-3, rel=5e-3)
    assert c.p_max == pytest.approx(1728e6, rel=2e-3)


def test_hertz_load_deflection_is_the_1_5_power_law():
    args = (3e-3, 3e-3, 9e-3, -3.12e-3, E_STEEL, NU_STEEL, E_STEEL, NU_STEEL)
    c1, c8 = hertz_point_contact(10.0, *args), hertz_point_contact(80.0, *args)
    assert c8.delta / c1.delta == pytest.approx(8.0 ** (2 / 3), rel=1e-12)
    assert c8.p_max / c1.p_max == pytest.approx(2.0, rel=1e-12)  # p ∝ Q^(1/3)
    assert c1.stiffness == pytest.approx(1.5 * 10.0 / c1.delta, rel=1e-12)


def test_hertz_bad_input_names_the_parameter():
    args = (3e-3, 3e-3, 9e-3, -3.12e-3, E_STEEL, NU_STEEL, E_STEEL, NU_STEEL)
    with pytest.raises(ParameterError, match="load = -1"):
        hertz_point_contact(-1.0, *args)
    with pytest.raises(ParameterError, match="do not touch"):  # groove tighter than the ball
        hertz_point_contact(1.0, 3e-3, 3e-3, 9e-3, -2.9e-3, E_STEEL, NU_STEEL, E_STEEL, NU_STEEL)
    with pytest.raises(ParameterError, match="nu1"):
        hertz_point_contact(1.0, 3e-3, 3e-3, 9e-3, -3.12e-3, E_STEEL, 0.6, E_STEEL, NU_STEEL)
    # zero load: no contact, no NaN
    c0 = hertz_point_contact(0.0, *args)
    assert c0.a == 0.0 and c0.p_max == 0.0 and c0.delta == 0.0


def hamrock_dowson(w, rx, ry, u, eta0, alpha, e_eff):
    """Hamrock & Dowson (1977) written out: H = h/Rx from U, G, W and k = 1.03 (Ry/Rx)^0.64."""
    U, G, W = eta0 * u / (e_eff * rx), alpha * e_eff, w / (e_eff * rx * rx)
    k = 1.0339 * (ry / rx) ** 0.636
    hc = 2.69 * U**0.67 * G**0.53 * W**-0.067 * (1 - 0.61 * math.exp(-0.73 * k))
    hm = 3.63 * U**0.68 * G**0.49 * W**-0.073 * (1 - math.exp(-0.68 * k))
    return hc * rx, hm * rx


@pytest.mark.parametrize("w, u", [(20.0, 5.0), (150.0, 20.0), (600.0, 2.0)])
def test_hamrock_dowson_formula_values(w, u):
    rx, ry, eta0, alpha, e_eff = 2.3e-3, 40e-3, 0.05, 2.0e-8, 228e9
    f = ehl_film_thickness(w, rx, ry, u, eta0, alpha, e_eff)
    hc, hm = hamrock_dowson(w, rx, ry, u, eta0, alpha, e_eff)
    assert f.h_central == pytest.approx(hc, rel=1e-12) and f.h_min == pytest.approx(hm, rel=1e-12)
    assert 0.5 < f.h_min / f.h_central < 1.0  # the minimum film is the side lobes' (Hamrock–Dowson)


def test_hamrock_dowson_exponents_and_floor():
    args = (2.3e-3, 40e-3)
    f1 = ehl_film_thickness(50.0, *args, 4.0, 0.05, 2e-8, 228e9)
    f2 = ehl_film_thickness(50.0, *args, 8.0, 0.05, 2e-8, 228e9)
    f3 = ehl_film_thickness(400.0, *args, 4.0, 0.05, 2e-8, 228e9)
    assert f2.h_central / f1.h_central == pytest.approx(2.0**0.67, rel=1e-12)
    assert f3.h_min / f1.h_min == pytest.approx(8.0**-0.073, rel=1e-12)
    # at zero load the fits are evaluated at seed 004's floor of 1 mN: finite, never inf
    f0 = ehl_film_thickness(0.0, *args, 4.0, 0.05, 2e-8, 228e9)
    assert f0.h_central == pytest.approx(ehl_film_thickness(1e-3, *args, 4.0, 0.05, 2e-8, 228e9).h_central)
    assert ehl_film_thickness(10.0, *args, 0.0, 0.05, 2e-8, 228e9).h_central == 0.0
    with pytest.raises(ParameterError, match="u_entrainment"):
        ehl_film_thickness(10.0, *args, -1.0, 0.05, 2e-8, 228e9)


def test_ehl_stiffness_is_softer_than_hertz_and_tends_to_it_at_high_load():
    args = (3e-3, 3e-3, 9e-3, -3.12e-3, E_STEEL, NU_STEEL, E_STEEL, NU_STEEL)
    ratios = []
    for q in (0.01, 1.0, 100.0):
        c = hertz_point_contact(q, *args)
        f = ehl_film_thickness(q, c.rx, c.ry, 10.0, 0.02, 2e-8, c.e_reduced)
        k, damp = ehl_stiffness_damping(q, c.delta, f.h_central, c.b, 10.0)
        ratios.append(k / c.stiffness)
        assert damp > 0.0
        # series spring: 1/k = 1/k_H + 1/k_f with k_f = Q/(0.067 h_c)
        assert 1.0 / k == pytest.approx(1.0 / c.stiffness + 0.067 * f.h_central / q, rel=1e-12)
    assert ratios[0] < ratios[1] < ratios[2] < 1.0 and ratios[2] > 0.98


@pytest.mark.parametrize("film", ["pi", "2pi"])
@pytest.mark.parametrize("eps", [0.1, 0.5, 0.8])
def test_sfd_short_kernel_matches_the_short_damper_closed_forms(film, eps):
    args = (18e-3, 12e-3, 60e-6, 0.03, eps, 2 * math.pi * 500.0)
    fr, ft = sfd.circular_orbit_forces(*args, film=film)
    rr, rt = sfd.short_sfd_forces(*args, film=film)
    assert ft == pytest.approx(rt, rel=1e-9)
    assert fr == pytest.approx(rr, rel=1e-9, abs=1e-9 * abs(rt))


def test_sfd_reynolds_solver_tends_to_the_short_damper_closed_form():
    # finite-difference Reynolds (π film, Gümbel) at L/D = 0.1 against the short-damper closed form: <= 3 %
    for eps in (0.3, 0.6):
        args = (20e-3, 4e-3, 60e-6, 0.03, eps, 2 * math.pi * 400.0)
        fr, ft = sfd.circular_orbit_forces(*args, film="pi", model="reynolds", grid=(121, 21))
        rr, rt = sfd.short_sfd_forces(*args, film="pi")
        assert ft == pytest.approx(rt, rel=0.03)
        assert fr == pytest.approx(rr, rel=0.03)


def test_sfd_small_orbit_damping_and_bad_input():
    r, length, c, mu = 18e-3, 12e-3, 60e-6, 0.03
    w = 2 * math.pi * 300.0
    for film in ("pi", "2pi"):
        _, ft = sfd.circular_orbit_forces(r, length, c, mu, 1e-3, w, film=film)
        assert -ft / (1e-3 * c * w) == pytest.approx(sfd.short_sfd_damping(r, length, c, mu, film), rel=1e-5)
    with pytest.raises(ParameterError, match="clearance"):
        sfd.circular_orbit_forces(r, length, 0.0, mu, 0.3, w)
    with pytest.raises(ParameterError, match="film"):
        sfd.circular_orbit_forces(r, length, c, mu, 0.3, w, film="half")
    with pytest.raises(ParameterError, match="eps"):
        sfd.circular_orbit_forces(r, length, c, mu, 1.0, w)
