"""Floating-ring bearing: torque balance (Petroff), energy and power balance, frames, feed holes, errors."""

import dataclasses
import math

import numpy as np
import pytest

from turbobearing.bearings.floating_ring import D_PFEED, D_STARVED, FloatingRingBearing, S_W, steady_state
from turbobearing.bearings.interface import OUT_FX, OUT_FY, OUT_HFX, OUT_HFY, OUT_TZ, kinematics
from turbobearing.bearings.specs import FeedHoles, ThermalSpec
from turbobearing.errors import ParameterError
from turbobearing.model.loader import load_model
from turbobearing.units import RPM

SPEC = load_model("tc-ffrb").bearings[0]


def isothermal(spec, t=373.15, **changes):
    th = dataclasses.replace(spec.thermal, inner_film=t, outer_film=t, shaft=t, housing=t)
    return dataclasses.replace(spec, thermal=th, **changes)


def with_clearances(spec, c_i, c_o):
    return dataclasses.replace(spec, inner=dataclasses.replace(spec.inner, clearance=c_i),
                               outer=dataclasses.replace(spec.outer, clearance=c_o))


def test_ring_speed_matches_petroff_torque_balance_at_light_load():
    b = FloatingRingBearing(isothermal(SPEC))
    speed = 60000 * RPM
    ss = steady_state(b, (0.0, -0.05), speed)
    out = ss.outputs()
    assert out["inner.eps"] < 0.05 and out["outer.eps"] < 0.05
    d_i, c_i, d_o, c_o = b.operating_geometry(373.15, 373.15)
    l_o = SPEC.outer.length - SPEC.outer.circumferential_groove_width  # the groove's two lands carry the shear
    ratio = 1.0 / (1.0 + (c_i / c_o) * (d_o / d_i) ** 3 * (l_o / SPEC.inner.length))  # μo = μi
    assert out["ring.speed_ratio"] == pytest.approx(ratio, rel=0.03)
    assert b.petroff_speed_ratio(373.15, 373.15) == pytest.approx(ratio, rel=1e-12)


def test_isothermal_ring_speed_trends_with_clearances():
    """Wilcock (1983): isothermal ring speeds between about Ω/3 and 0.45 Ω for usual clearance ratios;
    a larger outer clearance lets the ring run faster, a larger inner clearance slows it."""
    speed = 80000 * RPM
    ratios = {}
    for c_i, c_o in ((15e-6, 25e-6), (15e-6, 32.5e-6), (15e-6, 40e-6), (12e-6, 32.5e-6), (20e-6, 32.5e-6)):
        b = FloatingRingBearing(isothermal(with_clearances(SPEC, c_i, c_o)))
        ratios[(c_i, c_o)] = steady_state(b, (0.0, -1.0), speed).outputs()["ring.speed_ratio"]
    assert 1 / 3 < ratios[(15e-6, 32.5e-6)] < 0.45  # the tc-ffrb design
    assert all(0.25 < r < 0.5 for r in ratios.values()), ratios
    assert ratios[(15e-6, 25e-6)] < ratios[(15e-6, 32.5e-6)] < ratios[(15e-6, 40e-6)]
    assert ratios[(20e-6, 32.5e-6)] < ratios[(15e-6, 32.5e-6)] < ratios[(12e-6, 32.5e-6)]


def test_thermal_ring_speed_ratio_falls_with_speed():
    """Self-heating of the inner film (shaft and housing lumped, i.e. adiabatic) slows the ring relative to
    the shaft as speed rises. (With a 145 °C shaft prescribed, the inner film is hot already at low speed.)"""
    b = FloatingRingBearing(dataclasses.replace(SPEC, thermal=dataclasses.replace(SPEC.thermal, shaft=None, housing=None)))
    r = [steady_state(b, (0.0, -1.0), n * RPM).outputs()["ring.speed_ratio"] for n in (30000, 80000, 150000)]
    assert r[0] > r[1] > r[2] and r[2] < 0.3


def test_force_balance_journal_ring_housing():
    b = FloatingRingBearing(SPEC, gravity=9.81)
    load = (0.5, -3.0)
    ss = steady_state(b, load, 70000 * RPM)
    f = ss.out
    assert f[OUT_FX] == pytest.approx(-load[0], abs=1e-6) and f[OUT_FY] == pytest.approx(-load[1], abs=1e-6)
    # the housing carries the journal load plus the ring's weight
    assert f[OUT_HFX] == pytest.approx(load[0], abs=1e-6)
    assert f[OUT_HFY] == pytest.approx(load[1] - SPEC.ring_mass * 9.81, abs=1e-6)


@pytest.mark.parametrize("angle_deg", [30.0, 135.0, 250.0])
def test_rotating_the_bearing_rotates_the_forces(angle_deg):
    b = FloatingRingBearing(SPEC, gravity=0.0)
    a = math.radians(angle_deg)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    speed = 90000 * RPM
    state = np.array([3e-6, -5e-6, 0.02, 0.01, 0.3 * speed, 390.0, 375.0, 0.4])
    j = np.array([2e-6, -12e-6]), np.array([0.03, -0.05])
    _, out = b.evaluate(state, kinematics((*j[0], *j[1]), speed))
    st2 = state.copy()
    st2[0:2] = rot @ state[0:2]
    st2[2:4] = rot @ state[2:4]
    ds2, out2 = b.evaluate(st2, kinematics((*(rot @ j[0]), *(rot @ j[1])), speed))
    np.testing.assert_allclose(out2[[OUT_FX, OUT_FY]], rot @ out[[OUT_FX, OUT_FY]], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(out2[[OUT_HFX, OUT_HFY]], rot @ out[[OUT_HFX, OUT_HFY]], rtol=1e-9, atol=1e-9)
    assert out2[OUT_TZ] == pytest.approx(out[OUT_TZ], rel=1e-9)


def test_feed_holes_lose_the_centrifugal_head_and_can_run_dry():
    b = FloatingRingBearing(SPEC)
    speed = 100000 * RPM
    for ring_speed in (2000.0, 9000.0):
        state = np.array([0, 0, 0, 0, ring_speed, 380.0, 380.0, 0.0])
        _, out = b.evaluate(state, kinematics((1e-6, 0, 0, 0), speed))
        d_i, c_i, d_o, _ = b.operating_geometry(380.0, 380.0)
        head = 0.5 * SPEC.oil.density(380.0) * ring_speed**2 * ((d_o / 2) ** 2 - (d_i / 2 + c_i) ** 2)
        expect = SPEC.supply_pressure - head
        if expect > 0:
            assert out[D_PFEED] == pytest.approx(expect, rel=1e-9) and out[D_STARVED] == 0.0
        else:
            assert out[D_PFEED] == 0.0 and out[D_STARVED] == 1.0


def test_operating_clearances_follow_thermal_expansion():
    b = FloatingRingBearing(SPEC)
    th = SPEC.thermal
    d_i, c_i, d_o, c_o = b.operating_geometry(400.0, 380.0)
    t_shaft, t_ring, t_house = b.part_temperatures(400.0, 380.0)
    assert (t_shaft, t_house) == (th.shaft, th.housing) and 380.0 < t_ring < 400.0  # ring node between the films
    r_j, r_ri, r_ro = SPEC.inner.diameter / 2, SPEC.inner.diameter / 2 + SPEC.inner.clearance, SPEC.outer.diameter / 2
    r_h = r_ro + SPEC.outer.clearance
    assert c_i == pytest.approx(r_ri * (1 + th.expansion_ring * (t_ring - th.reference)) - r_j * (1 + th.expansion_shaft * (th.shaft - th.reference)))
    assert c_o == pytest.approx(r_h * (1 + th.expansion_housing * (th.housing - th.reference)) - r_ro * (1 + th.expansion_ring * (t_ring - th.reference)))
    assert c_o > SPEC.outer.clearance  # the cast-iron housing grows most


def test_petroff_initial_state_and_ring_spin_derivative_sign():
    b = FloatingRingBearing(isothermal(SPEC))
    speed = 50000 * RPM
    s = b.initial_state(speed)
    slow = s.copy()
    slow[S_W] = 0.1 * s[S_W]
    fast = s.copy()
    fast[S_W] = min(0.9 * speed, 3 * s[S_W])
    kin = kinematics((0.0, 0.0, 0.0, 0.0), speed)
    assert b.evaluate(slow, kin)[0][S_W] > 0 > b.evaluate(fast, kin)[0][S_W]


def test_bad_bearing_inputs():
    with pytest.raises(ParameterError, match="ring outer diameter"):
        dataclasses.replace(SPEC, outer=dataclasses.replace(SPEC.outer, diameter=8.0e-3))
    with pytest.raises(ParameterError, match=r"inner\.clearance = -1 µm"):
        dataclasses.replace(SPEC, inner=dataclasses.replace(SPEC.inner, clearance=-1e-6))
    with pytest.raises(ParameterError, match="feed_holes.axial_position"):
        dataclasses.replace(SPEC, feed_holes=FeedHoles(4, 1.2e-3, axial_position=4e-3))
    with pytest.raises(ParameterError, match="thermal.time_constant"):
        dataclasses.replace(SPEC, thermal=ThermalSpec(time_constant=0.0))
    with pytest.raises(ParameterError, match="speed"):
        steady_state(FloatingRingBearing(SPEC), (0, -1), 0.0)
    with pytest.raises(ParameterError, match="journal.x"):
        kinematics((float("nan"), 0, 0, 0), 1000.0)


def test_direct_reynolds_films_agree_with_the_combined_tables():
    """The same plain films (no supply features, no supply pressure) solved per call on a 121×21 grid and
    looked up in the combined tables built by the same solver give the same operating point."""
    plain = dataclasses.replace(SPEC, feed_holes=None, supply_pressure=0.0,
                                outer=dataclasses.replace(SPEC.outer, circumferential_groove_width=0.0))
    from turbobearing.bearings.factory import build_bearing

    speed = 80000 * RPM
    res = {}
    for film in ("database", "reynolds"):
        res[film] = steady_state(build_bearing(plain, film=film), (0.0, -15.0), speed).outputs()
    for key in ("ring.speed_ratio", "inner.eps", "outer.eps", "power_loss", "inner.temperature"):
        assert res["reynolds"][key] == pytest.approx(res["database"][key], rel=0.03), key


def test_film_coefficients_match_the_journal_linearisation():
    """The inner film's K and C (film level) equal the journal force derivatives with the ring frozen
    (bearing level): two code paths, one physics."""
    b = FloatingRingBearing(SPEC)
    ss = steady_state(b, (0.5, -3.0), 90000 * RPM)
    coef = b.film_coefficients(ss.state, ss.kinematics)
    k_j, c_j = b.journal_coefficients(ss.state, ss.kinematics)
    K, C = coef["inner"]
    # central differences with different steps (0.5 % vs 0.01 % of c): agree to 0.3 % of the largest term
    np.testing.assert_allclose(K, k_j, rtol=2e-3, atol=3e-3 * np.abs(K).max())
    np.testing.assert_allclose(C, c_j, rtol=2e-3, atol=3e-3 * np.abs(C).max())
    Ko, Co = coef["outer"]
    # the supply groove keeps the lightly loaded outer film nearly full: like a full (2π) film its
    # stiffness is mostly cross-coupled, its direct damping positive
    assert Co[0, 0] > 0 and Co[1, 1] > 0
    assert abs(Ko[0, 1] - Ko[1, 0]) > abs(Ko[0, 0] + Ko[1, 1])
