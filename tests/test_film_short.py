"""Short-bearing kernel against the Ocvirk closed forms and an independent quadrature of its pressure."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from turbobearing.errors import ParameterError
from turbobearing.film import outputs as o
from turbobearing.film.call import call_film
from turbobearing.film.contact import f52, f52_closed_form, f52_exact, pack_contact
from turbobearing.film.short import CAVITATION_ONSET, pack_short, short_film

D, L, C, MU = 0.02, 0.005, 20e-6, 0.01
R = D / 2
WS = np.empty(0)


def run(ex, ey, vex=0.0, vey=0.0, w_in=0.0, w_out=0.0, prm=None, p_s=0.0):
    prm = pack_short() if prm is None else prm
    return call_film(short_film, prm, WS, ex, ey, vex, vey, w_in, w_out, D=D, L=L, c=C, mu=MU, p_s=p_s)


def ocvirk(eps, w):
    """Classical Ocvirk pi-film forces on the journal in the line-of-centres frame (Fr towards h_min)."""
    fr = -MU * R * w * L**3 * eps**2 / (C**2 * (1 - eps**2) ** 2)
    ft = math.pi * MU * R * w * L**3 * eps / (4 * C**2 * (1 - eps**2) ** 1.5)
    return fr, ft


@pytest.mark.parametrize("eps", [0.01, 0.1, 0.5, 0.8, 0.95])
@pytest.mark.parametrize("psi_deg", [0.0, 37.0, 250.0])
def test_steady_forces_match_ocvirk(eps, psi_deg):
    w = 3000.0
    psi = math.radians(psi_deg)
    r = run(eps * C * math.cos(psi), eps * C * math.sin(psi), w_in=w)
    fr_ref, ft_ref = ocvirk(eps, w)
    fr = r["FX"] * math.cos(psi) + r["FY"] * math.sin(psi)
    ft = -r["FX"] * math.sin(psi) + r["FY"] * math.cos(psi)
    assert fr == pytest.approx(fr_ref, rel=1e-10)
    assert ft == pytest.approx(ft_ref, rel=1e-10)
    # attitude angle of the classical solution: tan(phi) = pi sqrt(1-eps^2) / (4 eps)
    assert math.atan2(ft, -fr) == pytest.approx(math.atan(math.pi * math.sqrt(1 - eps**2) / (4 * eps)), rel=1e-10)
    assert r["Q_SIDE"] == pytest.approx(eps * w * R * C * L, rel=1e-12)  # Q = U c eps L
    assert r["EPS"] == pytest.approx(eps) and r["H_MIN"] == pytest.approx(C * (1 - eps))
    assert r["CAV_FRAC"] == 0.5 and r["CONTACT"] == 0.0


def pressure(phi, z, eps, a, b):
    """Independent re-statement of the short-bearing pressure (Guembel: negative part dropped)."""
    h = C * (1 + eps * math.cos(phi))
    p = 6 * MU / h**3 * (L**2 / 4 - z**2) * C * (a * math.sin(phi) - b * math.cos(phi))
    return max(p, 0.0)


@pytest.mark.parametrize("eps,vr,vt,w_in,w_out", [
    (0.3, 0.02, 0.01, 2000.0, 500.0),
    (0.7, -0.05, 0.03, 1000.0, 0.0),
    (0.5, 0.0, 0.0, 0.0, 0.0),  # no motion: no force
    (0.015, 0.01, -0.02, 800.0, 100.0),  # Gauss–Legendre branch
    (0.85, 0.1, -0.01, -1500.0, 300.0),  # negative spins
])
def test_dynamic_forces_match_quadrature(eps, vr, vt, w_in, w_out):
    psi = 0.7
    ex, ey = eps * C * math.cos(psi), eps * C * math.sin(psi)
    # radial/tangential centre velocity -> inertial
    vex = vr * math.cos(psi) - vt * math.sin(psi)
    vey = vr * math.sin(psi) + vt * math.cos(psi)
    r = run(ex, ey, vex, vey, w_in, w_out)
    eps_dot = vr / C
    psi_dot = vt / (eps * C)
    a = eps * (w_in + w_out - 2 * psi_dot) / 2
    b = eps_dot
    kinks = sorted([math.atan2(b, a) % (2 * math.pi), (math.atan2(b, a) + math.pi) % (2 * math.pi)])

    # axial integral of (L^2/4 - z^2) is L^3/6; integrate the circumferential part numerically
    def comp(f):
        return quad(lambda ph: pressure(ph, 0.0, eps, a, b) / (L**2 / 4) * L**3 / 6 * f(ph) * R,
                    0, 2 * math.pi, limit=400, points=kinks)[0]
    fr = comp(math.cos)
    ft = comp(math.sin)
    fx = fr * math.cos(psi) - ft * math.sin(psi)
    fy = fr * math.sin(psi) + ft * math.cos(psi)
    scale = max(abs(fx), abs(fy), 1e-30)
    assert abs(r["FX"] - fx) < 1e-7 * scale + 1e-18
    assert abs(r["FY"] - fy) < 1e-7 * scale + 1e-18
    pmax_ref = max(pressure(ph, 0.0, eps, a, b) for ph in np.linspace(0, 2 * math.pi, 200001))
    assert r["P_MAX"] == pytest.approx(pmax_ref, rel=1e-6, abs=1e-12)
    kinks = sorted([math.atan2(b, a) % (2 * math.pi), (math.atan2(b, a) + math.pi) % (2 * math.pi)])
    q_ref = quad(lambda ph: max(a * math.sin(ph) - b * math.cos(ph), 0.0) * L * R * C, 0, 2 * math.pi,
                 limit=400, points=kinks)[0]
    assert r["Q_SIDE"] == pytest.approx(q_ref, rel=1e-7, abs=1e-20)
    # moment balance of the film: T_in + T_out = -e x F  (z-component, e = (ex, ey))
    assert r["T_INNER"] + r["T_OUTER"] == pytest.approx(-(ex * r["FY"] - ey * r["FX"]), rel=1e-9, abs=1e-18)


def test_closed_form_and_quadrature_branches_agree():
    w, vr = 2000.0, 0.01
    below = run(0.0199999 * C, 0.0, vr, 0.0, w_in=w)
    above = run(0.0200001 * C, 0.0, vr, 0.0, w_in=w)
    for k in ("FX", "FY", "T_INNER", "P_MAX"):
        assert below[k] == pytest.approx(above[k], rel=1e-4)


def test_squeeze_damping_matches_closed_form():
    """C_rr = mu R L^3 / c^3 * pi (1 + 2 eps^2) / (2 (1 - eps^2)^2.5) about a steady pi-film."""
    eps, w, dv = 0.6, 2000.0, 1e-6
    plus = run(eps * C, 0.0, dv, 0.0, w_in=w)
    minus = run(eps * C, 0.0, -dv, 0.0, w_in=w)
    c_rr = -(plus["FX"] - minus["FX"]) / (2 * dv)
    ref = MU * R * L**3 / C**3 * math.pi * (1 + 2 * eps**2) / (2 * (1 - eps**2) ** 2.5)
    assert c_rr == pytest.approx(ref, rel=1e-6)


def test_half_frequency_whirl_carries_no_wedge_load():
    """Circular whirl at half the journal speed: omega_e = 0, so a pure whirl orbit has zero force."""
    w, eps = 1000.0, 0.4
    e = eps * C
    r = run(e, 0.0, 0.0, e * w / 2, w_in=w)
    assert abs(r["FX"]) < 1e-12 and abs(r["FY"]) < 1e-12
    assert r["OMEGA_E"] == pytest.approx(0.0, abs=1e-9)


def pi_film_squeeze(eps, eps_dot):
    """Radial force of a pure squeeze pi-film (no rotation) by quadrature of its positive pressure."""
    return comp_radial(lambda ph: max(-eps_dot * math.cos(ph), 0.0), eps)


def comp_radial(g, eps):
    return quad(lambda ph: 6 * MU / (C**2 * (1 + eps * math.cos(ph)) ** 3) * L**3 / 6 * R * g(ph) * math.cos(ph),
                0, 2 * math.pi, points=[math.pi / 2, 1.5 * math.pi], limit=400)[0]


@pytest.mark.parametrize("eps", [0.6, 0.97])
def test_cavitation_onset_smooths_the_squeeze_force_at_rest(eps):
    """A journal squeezing its film without rotation: the pi-film's damping jumps at eps_dot = 0 (approach
    against separation: 16 times at eps 0.6, 38 000 at 0.97). Slowly driven, the film holds tension: its
    damping at rest is the full film's closed form mu R L^3 pi (1 + 2 eps^2) / (c^3 (1 - eps^2)^2.5), the
    force's slope is continuous through rest, and driven faster than 6.3 omega_c it is the pi-film's
    (quadrature of the positive pressure) to rounding."""
    d = eps * CAVITATION_ONSET  # eps_dot scale of the onset (1/s)
    full = MU * R * L**3 / C**3 * math.pi * (1 + 2 * eps**2) / (1 - eps**2) ** 2.5
    f = lambda edot: run(eps * C, 0.0, edot * C, 0.0)["FX"]  # noqa: E731
    h = 1e-6 * d
    assert -(f(h) - f(-h)) / (2 * h * C) == pytest.approx(full, rel=1e-6)
    # slope of the force across the onset: no jump between neighbouring points (the sharp film jumps by
    # its approach/separation ratio at 0)
    x = np.linspace(-4 * d, 4 * d, 161)
    slope = np.diff([f(v) for v in x]) / np.diff(x)
    assert np.abs(np.diff(slope)).max() < 0.1 * np.abs(slope).max()
    sharp = pack_short(cavitation_onset=0.0)
    assert abs(run(eps * C, 0.0, h * C, 0.0, prm=sharp)["FX"] - run(eps * C, 0.0, -h * C, 0.0, prm=sharp)["FX"]) > 0
    for edot in (7 * d, -7 * d):
        assert f(edot) == pytest.approx(pi_film_squeeze(eps, edot), rel=1e-8)
        assert f(edot) == run(eps * C, 0.0, edot * C, 0.0, prm=sharp)["FX"]
        assert run(eps * C, 0.0, edot * C, 0.0)["CAV_FRAC"] == 0.5


def test_cavitation_onset_leaves_normal_speeds_exact():
    """Wherever the surfaces turn (rms) or the film is driven (omega_e/2 for the wedge, eps_dot/eps for
    the squeeze) faster than 6.3 omega_c the film is the sharp Guembel pi-film bit for bit: steady and
    whirling journals up to 30 000 rpm, squeezing at any rate, whirl orbits at the film's mean speed
    included; slower it blends smoothly towards the full film."""
    rng = np.random.default_rng(7)
    sharp = pack_short(cavitation_onset=0.0)
    n_exact = n_kink = 0
    for _ in range(400):
        eps = rng.uniform(0.01, 0.98)
        psi = rng.uniform(0, 2 * math.pi)
        w_in, w_out = np.array([rng.uniform(-3000.0, 3000.0), rng.uniform(-500.0, 500.0)]) * 10.0 ** rng.uniform(-3, 0)
        vr, vt = rng.normal(0.0, 0.05, 2) * 10.0 ** rng.uniform(-6, 0)
        if rng.uniform() < 0.2:  # whirl at the film's mean speed: no wedge
            vt = 0.5 * (w_in + w_out) * eps * C
        ex, ey = eps * C * math.cos(psi), eps * C * math.sin(psi)
        vex, vey = vr * math.cos(psi) - vt * math.sin(psi), vr * math.sin(psi) + vt * math.cos(psi)
        a = 0.5 * (w_in + w_out) - vt / (eps * C)  # omega_e / 2
        rate = math.sqrt(a * a + (vr / (eps * C)) ** 2 + 0.5 * (w_in**2 + w_out**2))
        got, ref = run(ex, ey, vex, vey, w_in, w_out), run(ex, ey, vex, vey, w_in, w_out, prm=sharp)
        if rate >= 6.33 * CAVITATION_ONSET:
            assert all(got[k] == ref[k] for k in got), (eps, rate)
            n_exact += 1
            n_kink += math.hypot(a, vr / (eps * C)) < CAVITATION_ONSET  # on the pi-film's kink, yet exact
        else:  # the blend: the positive half (p_max, side flow) unchanged, forces between pi and 2 pi film
            full = run(ex, ey, vex, vey, w_in, w_out, prm=pack_short(full_film=True))
            wt = math.exp(-(rate / CAVITATION_ONSET) ** 2)
            assert got["P_MAX"] == ref["P_MAX"] and got["Q_SIDE"] == ref["Q_SIDE"]
            for k in ("FX", "FY", "T_INNER", "T_OUTER"):
                assert got[k] == pytest.approx((1 - wt) * ref[k] + wt * full[k], rel=1e-9, abs=1e-12 * abs(full[k]))
    assert n_exact > 200 and n_kink > 10 and n_exact < 390, (n_exact, n_kink)  # both branches seen


def test_friction_petroff_limit_and_power():
    w = 1500.0
    r = run(1e-9 * C, 0.0, w_in=w)
    petroff = 2 * math.pi * MU * R**3 * L * w / C
    assert r["T_INNER"] == pytest.approx(-petroff, rel=1e-6)
    assert r["T_OUTER"] == pytest.approx(petroff, rel=1e-6)
    assert r["POWER"] == pytest.approx(petroff * w, rel=1e-6)
    # shear only in the full half when cav_shear = 0: exactly half of Petroff at the centre
    r0 = run(1e-9 * C, 0.0, w_in=w, prm=pack_short(cav_shear=0.0))
    assert r0["T_OUTER"] == pytest.approx(petroff / 2, rel=1e-6)


def test_spin_of_either_surface_is_equivalent():
    """Only w_in + w_out enters the wedge: a spinning bush and a spinning journal give equal forces."""
    a = run(0.5 * C, 0.1 * C, w_in=1200.0)
    b = run(0.5 * C, 0.1 * C, w_out=1200.0)
    assert a["FX"] == pytest.approx(b["FX"]) and a["FY"] == pytest.approx(b["FY"])
    assert a["T_INNER"] - b["T_INNER"] == pytest.approx(2 * (a["T_INNER"] - (a["T_INNER"] + a["T_OUTER"]) / 2))


def test_feed_line_adds_poiseuille_flow():
    eps, ps = 0.4, 3e5
    base = run(eps * C, 0.0, w_in=1000.0)
    fed = run(eps * C, 0.0, w_in=1000.0, prm=pack_short(feed=True), p_s=ps)
    ref = R * C**3 * ps / (3 * MU * L) * 2 * math.pi * (1 + 1.5 * eps**2)
    assert fed["Q_SIDE"] - base["Q_SIDE"] == pytest.approx(ref, rel=1e-12)
    assert fed["FX"] == pytest.approx(base["FX"]) and fed["Q_IN"] == fed["Q_SIDE"]


def test_eccentricity_beyond_clearance_gives_contact_not_failure():
    r = run(1.02 * C, 0.0, w_in=1000.0)
    assert r["CONTACT"] == 1.0 and np.isfinite(r["FX"]) and r["H_MIN"] < 0
    prm = pack_short(contact=pack_contact(sigma=0.4e-6, e_composite=1.1e11))
    forces = [run(e * C, 0.0, w_in=0.0, prm=prm) for e in (0.85, 0.97, 0.99, 1.0, 1.01)]
    assert forces[0]["F_CONTACT"] == 0.0 and forces[0]["CONTACT"] == 0.0  # h = 3 um > 6 sigma
    fc = [f["F_CONTACT"] for f in forces[1:]]
    assert all(np.diff(fc) > 0) and all(f["CONTACT"] == 1.0 for f in forces[1:])
    assert forces[-1]["FX"] == pytest.approx(-forces[-1]["F_CONTACT"])  # pushes the journal back


@pytest.mark.parametrize("lam", [-5.0, -1.0, 0.0, 0.5, 1.0, 2.0, 3.0, 4.5, 5.9])
def test_greenwood_tripp_integral_table(lam):
    assert f52(lam) == pytest.approx(f52_exact(lam), rel=2e-3 if lam < -4 else 1e-4)


def test_greenwood_tripp_closed_form_equals_quadrature():
    """The table's source, Gamma(7/2)/sqrt(2 pi) exp(-l^2/4) D_{-7/2}(l), against direct quadrature of the
    Gaussian integral over the tabulated range and beyond its ends."""
    lam = np.linspace(-6.0, 8.0, 57)
    exact = np.array([f52_exact(v) for v in lam])
    assert np.max(np.abs(f52_closed_form(lam) / exact - 1.0)) < 1e-8


def test_bad_parameters_are_named():
    with pytest.raises(ParameterError, match="eps_max"):
        pack_short(eps_max=1.0)
    with pytest.raises(ParameterError, match="cav_shear"):
        pack_short(cav_shear=1.5)
    with pytest.raises(ParameterError, match="cavitation_onset"):
        pack_short(cavitation_onset=-1.0)
    with pytest.raises(ParameterError, match="radial clearance"):
        call_film(short_film, pack_short(), WS, 0.0, 0.0, D=D, L=L, c=0.0, mu=MU)
    with pytest.raises(ParameterError, match="viscosity"):
        call_film(short_film, pack_short(), WS, 0.0, 0.0, D=D, L=L, c=C, mu=-1.0)
