"""A film's fixed dynamic viscosity (``viscosity_mPas``): steady state against the Ocvirk short-bearing load
at that viscosity with the heat paths still active, the time simulation and FMU path, bad input."""

import dataclasses
import math
import re
import tomllib

import numpy as np
import pytest

from turbobearing.bearings.floating_ring import FloatingRingBearing, S_TI, S_TO, steady_state
from turbobearing.bearings.interface import kinematics
from turbobearing.cosim import modelparams as mp
from turbobearing.errors import ParameterError, TurbobearingError
from turbobearing.model.loader import parse_model, read_model_text
from turbobearing.units import RPM

ETA_I, ETA_O = 8.0e-3, 6.0e-3  # Pa s: about the 10W-30 at 95 / 105 degC, where the films run near 150 degC
TEXT = read_model_text("jeffcott-ffrb")[0]


def with_viscosity(text, inner="viscosity_mPas = 8.0", outer="viscosity_mPas = 6.0"):
    """jeffcott-ffrb with the given lines added to the first bearing's film tables."""
    text = text.replace("[bearing.inner]\n", f"[bearing.inner]\n{inner}\n", 1)
    return text.replace("[bearing.outer]\n", f"[bearing.outer]\n{outer}\n", 1)


def ocvirk_load(eta, R, L, c, w_sum, eps):
    """Short-bearing (pi film) load capacity W = eta R w L^3 eps / (4 c^2 (1-eps^2)^2) sqrt(16 eps^2 + pi^2 (1-eps^2)),
    w the sum of the surface speeds (Ocvirk 1952)."""
    return eta * R * w_sum * L**3 * eps / (4 * c**2 * (1 - eps**2) ** 2) * math.sqrt(16 * eps**2 + math.pi**2 * (1 - eps**2))


@pytest.fixture(scope="module")
def spec():
    s = parse_model(with_viscosity(TEXT), "fixed viscosity").bearings[0]
    assert s.inner.viscosity == pytest.approx(ETA_I) and s.outer.viscosity == pytest.approx(ETA_O)
    return dataclasses.replace(s, supply_pressure=0.0, feed_holes=None)  # no feed flow: films = Ocvirk's


def test_steady_state_carries_the_load_of_the_closed_form_at_the_fixed_viscosity(spec):
    b = FloatingRingBearing(spec, gravity=9.81)
    load, speed = (0.0, -6.0), 60000 * RPM
    ss = steady_state(b, load, speed)
    out = ss.outputs()
    t_i, t_o = out["inner.temperature"], out["outer.temperature"]
    # the heat paths still work: the films heat up well above the supply, where the oil's own viscosity
    # is far from the fixed one (so the check below can tell which viscosity the films used)
    assert t_i > spec.supply_temperature + 20.0 and t_o > spec.supply_temperature + 20.0
    assert spec.oil.dynamic_viscosity(t_i) < 0.7 * ETA_I
    assert (out["inner.viscosity"], out["outer.viscosity"]) == (ETA_I, ETA_O)
    d_i, c_i, d_o, c_o = b.operating_geometry(t_i, t_o, speed)
    assert out["inner.clearance"] == pytest.approx(c_i, rel=1e-12)
    w_i = ocvirk_load(ETA_I, d_i / 2, spec.inner.length, c_i, speed + out["ring.speed"], out["inner.eps"])
    w_o = ocvirk_load(ETA_O, d_o / 2, spec.outer.length, c_o, out["ring.speed"], out["outer.eps"])
    assert w_i == pytest.approx(6.0, rel=1e-5)
    assert w_o == pytest.approx(6.0 + spec.ring_mass * 9.81, rel=1e-5)
    # the Petroff start and the steady-state scales take the fixed viscosity too
    assert b.viscosities(t_i, t_o) == (ETA_I, ETA_O)


def test_kernel_holds_the_viscosity_whatever_the_film_temperature(spec):
    b = FloatingRingBearing(spec)
    free = FloatingRingBearing(dataclasses.replace(spec, inner=dataclasses.replace(spec.inner, viscosity=None)))
    kin = kinematics((1e-6, -4e-6, 0.0, 0.0), 50000 * RPM)
    for t in (330.0, 400.0):
        st = b.initial_state(50000 * RPM)
        st[S_TI] = st[S_TO] = t
        out = b.outputs_dict(b.evaluate(st, kin)[1])
        assert (out["inner.viscosity"], out["outer.viscosity"]) == (ETA_I, ETA_O)
        assert out["inner.temperature"] == t
        assert free.outputs_dict(free.evaluate(st, kin)[1])["inner.viscosity"] == pytest.approx(spec.oil.dynamic_viscosity(t))


def test_fmu_parameter_sets_the_viscosity_of_the_time_integration():
    from turbobearing.cosim.bearing import FloatingRingComponent

    text = with_viscosity(TEXT)
    params = {p.name: p for p in mp.with_ranges(mp.bearing_parameters(tomllib.loads(text), 0), text)}
    p = params["inner.viscosity_mPas"]
    assert (p.unit, p.start, p.lo, p.lo_inclusive, p.hi) == ("mPa.s", 8.0, 0.0, False, 10000.0)
    assert "outer.viscosity_mPas" in params
    c = FloatingRingComponent(text)
    c.set([c.vr("inner.viscosity_mPas")], [5.0])
    c.initialize(0.0)
    kin = {"journal.x": 0.0, "journal.y": -3e-6, "journal.vx": 0.0, "journal.vy": 0.0, "shaft.speed": 50000 * RPM}
    c.set([c.vr(n) for n in kin], list(kin.values()))
    for k in range(3):
        c.step(k * 1e-5, 1e-5)
    mu_i, mu_o = c.get([c.vr("inner.viscosity"), c.vr("outer.viscosity")])
    assert (mu_i, mu_o) == (pytest.approx(5.0e-3, rel=1e-12), pytest.approx(ETA_O, rel=1e-12))


@pytest.mark.parametrize("line", ["viscosity_mPas = 0.0", "viscosity_mPas = -2.0", "viscosity_mPas = 2e4",
                                  'viscosity_mPas = "thin"'])
def test_bad_viscosity_is_named_with_its_range(line):
    with pytest.raises(TurbobearingError, match=re.escape("viscosity_mPas")) as exc:
        parse_model(with_viscosity(TEXT, inner=line), "bad viscosity")
    assert "number" in str(exc.value) or "(0, 10000]" in str(exc.value)


def test_bad_viscosity_through_the_api():
    s = parse_model(TEXT, "api").bearings[0]
    with pytest.raises(ParameterError, match=r"inner\.viscosity = -1 mPa·s is outside"):
        dataclasses.replace(s, inner=dataclasses.replace(s.inner, viscosity=-1e-3))


def test_ball_bearing_damper_takes_the_fixed_viscosity():
    from turbobearing.bearings.ball_sfd import D_DMU
    from turbobearing.bearings.factory import build_bearings

    text = read_model_text("tc-ball")[0].replace("[bearing.damper]\n", "[bearing.damper]\nviscosity_mPas = 12.5\n", 1)
    model = parse_model(text, "tc-ball fixed damper viscosity")
    assert model.bearings[0].damper.viscosity == pytest.approx(12.5e-3)
    b = build_bearings(model)[0]
    _, out = b.evaluate(b.initial_state(), kinematics((1e-6, 0.0, 0.0, 0.0), 30000 * RPM))
    assert out[D_DMU] == pytest.approx(12.5e-3, rel=1e-12)
    assert np.isfinite(out).all()
