"""Grooved lands in the fast films (film/lands.py) against the direct Reynolds film of the same geometry."""

import math

import numpy as np
import pytest

from turbobearing.film import geometry as fg
from turbobearing.film import outputs as o
from turbobearing.film.database_combined import get_combined, pack_combined
from turbobearing.film.direct_flat import pack_reynolds_flat
from turbobearing.film.dispatch import DATABASE, DIRECT, SHORT
from turbobearing.film.lands import grooved_film
from turbobearing.film.short import pack_short

# tc-ffrb outer film near its 50 krpm operating point: ring at ~15.8 krpm, hot clearance, 0.5 MPa supply
D, L, C, W, MU, PS, OMEGA = 13.09e-3, 8.415e-3, 43.8e-6, 1.5e-3, 6.2e-3, 0.5e6, 1650.0


@pytest.fixture(scope="module")
def films():
    holes = tuple(fg.SupplyHole(2 * math.pi * k / 4, 0.0, 1.2e-3, surface="inner") for k in range(4))
    geo = fg.FilmGeometry(D=D, L=L, c=C, circumferential_grooves=(fg.CircumferentialGroove(0.0, W),), holes=holes)
    prm_r, ws_r = pack_reynolds_flat(geo, fg.Grid(121, 81), tol=1e-10)  # 121x81 within 0.1 % of 241x161
    return {"reynolds": (DIRECT, prm_r, ws_r), "short": (SHORT, pack_short(edge_feed=True), np.zeros(0)),
            "database": (DATABASE, pack_combined(get_combined(), 0.5 * (L - W) / D), np.zeros(0))}


def force(films, name, eps, v, p_s=PS):
    model, prm, ws = films[name]
    out = np.zeros(o.N_OUT)
    grooved_film(model, W / L, eps * C, 0.0, v, 0.0, OMEGA, 0.0, D, L, C, MU, p_s, prm, ws, out)
    return complex(out[o.FX], out[o.FY])


@pytest.mark.parametrize("eps, v", [(0.05, 0.0), (0.23, 0.0), (0.23, 0.02), (0.46, 0.0)])
def test_grooved_fast_films_carry_the_reynolds_force(films, eps, v):
    ref = force(films, "reynolds", eps, v)
    for name in ("short", "database"):
        assert abs(force(films, name, eps, v) - ref) < 0.05 * abs(ref), name


def test_the_supply_keeps_a_fed_land_full():
    """Superposing the supply before the cavitation condition: a land held at 0.5 MPa carries about twice the
    force of an unfed (π-film) land at small eccentricity, as the Reynolds film does."""
    f = {}
    for p_s in (0.0, PS):
        model, prm, ws = DIRECT, *pack_reynolds_flat(
            fg.FilmGeometry(D=D, L=L, c=C, circumferential_grooves=(fg.CircumferentialGroove(0.0, W),)), fg.Grid(121, 81), tol=1e-10)
        out = np.zeros(o.N_OUT)
        grooved_film(model, W / L, 0.1 * C, 0.0, 0.0, 0.0, OMEGA, 0.0, D, L, C, MU, p_s, prm, ws, out)
        short = np.zeros(o.N_OUT)
        grooved_film(SHORT, W / L, 0.1 * C, 0.0, 0.0, 0.0, OMEGA, 0.0, D, L, C, MU, p_s, pack_short(edge_feed=True), np.zeros(0), short)
        f[p_s] = (math.hypot(out[o.FX], out[o.FY]), math.hypot(short[o.FX], short[o.FY]))
    for k in (0, 1):
        assert 1.6 < f[PS][k] / f[0.0][k] < 2.1


def test_the_reynolds_film_shears_its_lands_not_the_deep_supply_groove(films):
    """Nearly concentric, full film: the grooved direct Reynolds film's friction torque is Petroff's of the two
    lands, 2π μ Ω R³ (L − w) / c, on the 121×81 grid and on seed 003's 121×21 (3 nodes in the groove, the
    rows weighted by the part of their cell outside it); and at the operating eccentricity the fed short
    lands' friction power within 3 % of the Reynolds film's (before: L / (L − w) = 1.22 times)."""
    petroff = 2 * math.pi * MU * OMEGA * (0.5 * D) ** 3 * (L - W) / C
    geo = fg.FilmGeometry(D=D, L=L, c=C, circumferential_grooves=(fg.CircumferentialGroove(0.0, W),))
    coarse = pack_reynolds_flat(geo, fg.Grid(121, 21), tol=1e-10)
    for prm, ws in (films["reynolds"][1:], coarse):
        out = np.zeros(o.N_OUT)
        grooved_film(DIRECT, W / L, 1e-4 * C, 0.0, 0.0, 0.0, OMEGA, 0.0, D, L, C, MU, PS, prm, ws, out)
        assert out[o.T_OUTER] == pytest.approx(petroff, rel=2e-3)  # drags the housing along
    power = {}
    for name in ("reynolds", "short"):
        model, prm, ws = films[name]
        out = np.zeros(o.N_OUT)
        grooved_film(model, W / L, 0.23 * C, 0.0, 0.0, 0.0, OMEGA, 0.0, D, L, C, MU, PS, prm, ws, out)
        power[name] = out[o.POWER]
    assert power["short"] == pytest.approx(power["reynolds"], rel=0.03)


@pytest.mark.parametrize("eps, p_s, rel", [(0.05, PS, 0.005), (0.46, PS, 0.005), (0.46, 0.1 * PS, 0.04)])
def test_fed_table_lands_shear_as_the_reynolds_film(films, eps, p_s, rel):
    """The supply fills the tables' cavitated zone: fed table lands' friction power with the Reynolds film's
    (with the unfed solution's shear they were 2 % / 15 % / 12 % below)."""
    power = {}
    for name in ("reynolds", "database"):
        model, prm, ws = films[name]
        out = np.zeros(o.N_OUT)
        grooved_film(model, W / L, eps * C, 0.0, 0.0, 0.0, OMEGA, 0.0, D, L, C, MU, p_s, prm, ws, out)
        power[name] = out[o.POWER]
        assert out[o.T_OUTER] - out[o.T_INNER] > 0.0  # the shear drags the housing side along
    assert power["database"] == pytest.approx(power["reynolds"], rel=rel)


def test_whole_bearing_outer_film_fast_against_reynolds():
    """tc-ffrb turbine bearing at 50 krpm: the short grooved lands against the direct Reynolds outer film
    (121×81) in the whole bearing: outer ε, ring speed ratio and power loss within 5 % (they were 14 %, 18 %
    and 4 % apart while the Reynolds film sheared the groove as clearance-thick)."""
    import dataclasses

    from turbobearing.bearings.floating_ring import FloatingRingBearing, steady_state
    from turbobearing.model.loader import load_model
    from turbobearing.units import RPM

    spec = load_model("tc-ffrb").bearings[0]
    rey = dataclasses.replace(spec, outer=dataclasses.replace(spec.outer, model="reynolds", grid=(121, 81)))
    got = {name: steady_state(FloatingRingBearing(s), (0.0, -2.085), 50000 * RPM).outputs()
           for name, s in (("short", spec), ("reynolds", rey))}
    for key in ("outer.eps", "ring.speed_ratio", "power_loss"):
        assert got["short"][key] == pytest.approx(got["reynolds"][key], rel=0.05), key
