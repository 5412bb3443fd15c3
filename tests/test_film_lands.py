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
