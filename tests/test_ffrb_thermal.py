"""Heat paths of the floating-ring bearing (bearings/ffrb_thermal.py): conservation, limits, tables, errors."""

import dataclasses

import numpy as np
import pytest

from turbobearing.bearings import ffrb_thermal as tf
from turbobearing.bearings.floating_ring import FloatingRingBearing, steady_state
from turbobearing.bearings.specs import TemperatureTable
from turbobearing.errors import ModelFileError, ParameterError
from turbobearing.model.loader import load_model, parse_model, read_model_text
from turbobearing.units import RPM

SPEC = load_model("tc-ffrb").bearings[0]
LOAD = (0.3, -2.0)


def with_thermal(spec=SPEC, **changes):
    return dataclasses.replace(spec, thermal=dataclasses.replace(spec.thermal, **changes))


@pytest.fixture(scope="module")
def hot_point():
    """The turbine bearing of tc-ffrb at 120 krpm, heat-path balance with Table 3 shaft and housing."""
    return steady_state(FloatingRingBearing(SPEC), LOAD, 120000 * RPM).outputs()


def test_every_watt_of_friction_leaves_through_a_heat_path(hot_point):
    """Conservation per film and for the whole bearing, and the shaft's input power is the friction power."""
    o = hot_point
    assert o["inner.power_loss"] == pytest.approx(o["inner.heat_to_oil"] + o["inner.heat_to_shaft"] + o["ring.heat_conducted"],
                                                  rel=1e-8)
    assert o["outer.power_loss"] + o["ring.heat_conducted"] == pytest.approx(o["outer.heat_to_oil"] + o["outer.heat_to_housing"],
                                                                             rel=1e-8)
    out = o["inner.heat_to_oil"] + o["outer.heat_to_oil"] + o["inner.heat_to_shaft"] + o["outer.heat_to_housing"]
    assert out == pytest.approx(o["power_loss"], rel=1e-8)
    assert -o["friction_torque"] * 120000 * RPM == pytest.approx(o["power_loss"], rel=1e-8)
    # heat runs from the hotter of film and shaft to the other
    assert (o["inner.heat_to_shaft"] > 0) == (o["inner.temperature"] > o["shaft.temperature"])
    # the 160 °C housing heats the outer film
    assert o["outer.heat_to_housing"] < 0 and o["outer.temperature"] > SPEC.supply_temperature


def test_adiabatic_walls_give_the_side_flow_balance_of_seed_000():
    """All conductances 0: T = T_s + P / (ρ c_p Q_side) per film (seed 000 Eq. 23)."""
    b = FloatingRingBearing(with_thermal(film_nusselt=0.0, ring_conductivity=0.0))
    o = steady_state(b, LOAD, 80000 * RPM).outputs()
    oil = SPEC.oil
    for film in ("inner", "outer"):
        t = o[f"{film}.temperature"]
        expect = SPEC.supply_temperature + o[f"{film}.power_loss"] / (oil.density(t) * oil.heat_capacity(t) * o[f"{film}.side_flow"])
        assert t == pytest.approx(expect, rel=1e-9)
    assert o["ring.heat_conducted"] == 0.0 and o["inner.heat_to_shaft"] == 0.0 and o["outer.heat_to_housing"] == 0.0


def test_a_huge_conductance_pins_the_film_at_the_wall_temperature():
    b = FloatingRingBearing(with_thermal(shaft_conductance=1e7, housing_conductance=1e7))
    o = steady_state(b, LOAD, 80000 * RPM).outputs()
    assert o["inner.temperature"] == pytest.approx(SPEC.thermal.shaft, abs=1e-3)
    assert o["outer.temperature"] == pytest.approx(SPEC.thermal.housing, abs=1e-3)


def test_an_omitted_shaft_is_an_adiabatic_lumped_node():
    b = FloatingRingBearing(with_thermal(shaft=None, housing=None))
    o = steady_state(b, LOAD, 80000 * RPM).outputs()
    assert o["shaft.temperature"] == o["inner.temperature"] and o["inner.heat_to_shaft"] == 0.0
    assert o["housing.temperature"] == o["outer.temperature"] and o["outer.heat_to_housing"] == 0.0
    # the ring node sits between the films and carries the inner film's surplus outwards
    assert o["outer.temperature"] < o["ring.temperature"] < o["inner.temperature"]
    assert o["ring.heat_conducted"] > 0


def test_the_shaft_path_is_the_axial_conduction_of_the_elements_to_the_nearer_rotor_end():
    """tc-ffrb with shaft_conductivity_W_per_mK = 45: 1 / Σ L / (k A) by hand over the turbine hub (nodes 0-6)
    and the compressor stub (nodes 14-25)."""
    text = FFRB.replace(THERMAL, THERMAL + "shaft_conductivity_W_per_mK = 45.0\n", 1)
    m = parse_model(text.replace("[bearing.thermal]       # seed 003 Table 3, compressor side\n",
                                 "[bearing.thermal]\nshaft_conductivity_W_per_mK = 45.0\n", 1), "ffrb.toml")

    def area(d_mm):
        return np.pi / 4 * (d_mm * 1e-3) ** 2

    turbine = 4e-3 * (2 / area(14) + 1 / area(12) + 1 / area(10) + 1 / area(9)) + 3.7e-3 / area(8.5)
    compressor = 3.7e-3 / area(8.5) + 8e-3 / area(6) + 31e-3 / area(5)
    got = [b.thermal.shaft_path_conductance for b in m.bearings]
    assert got == pytest.approx([45.0 / turbine, 45.0 / compressor], rel=1e-12)
    assert load_model("tc-ffrb").bearings[0].thermal.shaft_path_conductance is None  # default: journal at T_shaft


@pytest.fixture(scope="module")
def floating_journal():
    g = tf.shaft_path_conductance(load_model("tc-ffrb").rotor.elements, SPEC.node, 45.0)
    spec = with_thermal(shaft_conductivity=45.0, shaft_path_conductance=g)
    b = FloatingRingBearing(spec)
    return b, g, steady_state(b, LOAD, 120000 * RPM).outputs()


def test_a_conducting_shaft_lets_the_journal_surface_float(floating_journal, hot_point):
    """The journal surface as a node: what the film gives it, G_J (T_i − T_journal), the shaft conducts on,
    G_S (T_journal − T_shaft); energy conserved to rounding; the film runs hotter than on a pinned journal,
    and the inner clearance follows the journal's expansion."""
    b, g_s, o = floating_journal
    t_i, t_j, t_shaft = o["inner.temperature"], o["shaft.journal_temperature"], o["shaft.temperature"]
    assert t_shaft == SPEC.thermal.shaft and t_shaft > t_j > t_i or t_shaft < t_j < t_i
    q = o["inner.heat_to_shaft"]
    assert q == pytest.approx(g_s * (t_j - t_shaft), rel=1e-9)
    g_j = tf.film_to_journal(tf.pack_thermal(b.spec.thermal, SPEC.inner, SPEC.outer), SPEC.oil.rho15, t_i)
    assert q == pytest.approx(g_j * (t_i - t_j), rel=1e-9)
    assert o["inner.power_loss"] == pytest.approx(o["inner.heat_to_oil"] + q + o["ring.heat_conducted"], rel=1e-8)
    out = o["inner.heat_to_oil"] + o["outer.heat_to_oil"] + q + o["outer.heat_to_housing"]
    assert out == pytest.approx(o["power_loss"], rel=1e-8)
    assert abs(q) < abs(hot_point["inner.heat_to_shaft"])
    assert b.part_temperatures(t_i, o["outer.temperature"], 120000 * RPM)[0] == pytest.approx(t_j, rel=1e-12)
    assert hot_point["shaft.journal_temperature"] == hot_point["shaft.temperature"]  # default: pinned


def test_shaft_conduction_limits():
    """k_shaft → ∞ is the pinned journal; k_shaft = 0 an adiabatic journal at the film's temperature."""
    pinned = steady_state(FloatingRingBearing(SPEC), LOAD, 80000 * RPM).outputs()
    stiff = steady_state(FloatingRingBearing(with_thermal(shaft_conductivity=1e12, shaft_path_conductance=1e12)),
                         LOAD, 80000 * RPM).outputs()
    assert stiff["inner.temperature"] == pytest.approx(pinned["inner.temperature"], abs=1e-6)
    assert stiff["shaft.journal_temperature"] == pytest.approx(SPEC.thermal.shaft, abs=1e-6)
    cut = steady_state(FloatingRingBearing(with_thermal(shaft_conductivity=0.0, shaft_path_conductance=0.0)),
                       LOAD, 80000 * RPM).outputs()
    assert cut["inner.heat_to_shaft"] == 0.0 and cut["shaft.journal_temperature"] == cut["inner.temperature"]


def test_shaft_conductivity_needs_a_beam_rotor():
    text = read_model_text("jeffcott-ffrb")[0].replace("[bearing.thermal]", "[bearing.thermal]\nshaft_conductivity_W_per_mK = 45.0", 1)
    with pytest.raises(ModelFileError, match=r"thermal\.shaft_conductivity_W_per_mK needs a beam rotor"):
        parse_model(text, "jf.toml")


def test_inlet_mixing_balance():
    """Q_c T_in = Q_s T_s + (Q_c − Q_s) T_out with T the mean of inlet and exit; no carry-over: T_in = T_s."""
    t_in, t_out = tf.inlet_outlet(400.0, 360.0, 2e-7, 9e-7)
    assert 9e-7 * t_in == pytest.approx(2e-7 * 360.0 + 7e-7 * t_out, rel=1e-14)
    assert 0.5 * (t_in + t_out) == pytest.approx(400.0, rel=1e-14)
    assert tf.inlet_outlet(400.0, 360.0, 2e-6, 9e-7) == (360.0, 440.0)


def test_temperature_tables_over_speed_are_interpolated_and_held():
    """Prescribed temperatures over speed (seed 003's method): linear between the points, end values beyond."""
    tab = TemperatureTable((50000 * RPM, 150000 * RPM), (387.15, 401.15))
    spec = with_thermal(inner_film=tab, outer_film=378.15)
    b = FloatingRingBearing(spec)
    for rpm, expect in ((30000, 387.15), (100000, 394.15), (150000, 401.15)):
        o = steady_state(b, LOAD, rpm * RPM).outputs()
        assert o["inner.temperature"] == pytest.approx(expect, abs=1e-9)
        assert o["outer.temperature"] == pytest.approx(378.15, abs=1e-9)
        assert b.initial_state(rpm * RPM)[5] == pytest.approx(expect, abs=1e-9)


FFRB = read_model_text("tc-ffrb")[0]
THERMAL = "[bearing.thermal]       # seed 003 Table 3, turbine side (films solved by the energy balance)\n"


@pytest.mark.parametrize("lines, message", [
    ("shaft_conductance_W_per_K = -1.0", r"thermal\.shaft_conductance_W_per_K = -1 is outside the allowed range >= 0"),
    ("film_nusselt = -7.54", r"thermal\.film_nusselt = -7\.54 is outside the allowed range >= 0"),
    ("ring_conductivity_W_per_mK = -50.0", r"thermal\.ring_conductivity_W_per_mK = -50 is outside"),
    ("shaft_conductivity_W_per_mK = -45.0", r"thermal\.shaft_conductivity_W_per_mK = -45 is outside"),
    ("inner_film_C = { speed_rpm = [150000.0, 50000.0], C = [128.0, 114.0] }",
     r"thermal\.inner_film_C\.speed_rpm = \[150000\.0, 50000\.0\] must be strictly increasing"),
    ("inner_film_C = { speed_rpm = [50000.0, 150000.0], C = [114.0] }", r"thermal\.inner_film_C needs speed_rpm and C of the same length"),
    ("outer_film_C = 250.0", r"thermal\.outer_film_C = 250 is outside the allowed range \[0, 200\]"),
    ("outer_film_C = { speed_rpm = [50000.0], C = [-20.0] }", r"thermal\.outer_film_C\.C\[0\] = -20 is outside the allowed range \[0, 200\]"),
    ("conductance_W_per_K = 1.0", r"thermal\.conductance_W_per_K was replaced by the heat-path model"),
])
def test_bad_thermal_input_names_the_key(lines, message):
    with pytest.raises(ModelFileError, match=message):
        parse_model(FFRB.replace(THERMAL, THERMAL + lines + "\n", 1), "ffrb.toml")


def test_bad_thermal_spec_in_python():
    with pytest.raises(ParameterError, match=r"thermal\.housing_conductance_W_per_K"):
        with_thermal(housing_conductance=-1.0)
    with pytest.raises(ParameterError, match="strictly increasing"):
        with_thermal(shaft=TemperatureTable((2000.0, 1000.0), (400.0, 410.0)))


def test_computed_oil_temperature_beyond_the_viscosity_law_is_flagged():
    b = FloatingRingBearing(with_thermal(film_nusselt=0.0, ring_conductivity=0.0))
    state = np.array([0.0, 0.0, 0.0, 0.0, 3000.0, 400.0, 380.0, 0.0])
    from turbobearing.bearings.interface import kinematics

    out = b.outputs(state, kinematics((1e-6, 0, 0, 0), 250000 * RPM))
    assert out["oil_temperature_out_of_range"] == 1.0  # adiabatic inner film at 250 krpm: far above 200 °C


def test_shallow_axial_grooves_lower_the_power_loss_with_table_3_temperatures():
    """Seed 003 § 4 (Figs. 4g, 4h): with the Table 3 temperatures prescribed, the turbine bearing's power loss
    falls as shallow axial grooves in the ring bore deepen from 0 to ~10 µm (4 grooves of 24°; the inner
    film solved by the direct Reynolds film on a 61×11 grid)."""
    import math

    from turbobearing.bearings.specs import AxialGroove

    m = load_model("tc-ffrb-table3")
    spec = m.bearings[0]
    for rpm in (130000, 150000):
        loss = []
        for depth in (0.0, 10e-6):
            grooves = tuple(AxialGroove(2 * math.pi * k / 4, math.radians(24.0), depth) for k in range(4)) if depth else ()
            inner = dataclasses.replace(spec.inner, model="reynolds", axial_grooves=grooves, grid=(61, 11))
            b = FloatingRingBearing(dataclasses.replace(spec, inner=inner))
            o = steady_state(b, (0.0, -2.085), rpm * RPM).outputs()
            assert o["inner.temperature"] == pytest.approx(spec.thermal.at(rpm * RPM)[2], abs=1e-9)
            loss.append(o["power_loss"])
        assert loss[1] < 0.98 * loss[0], (rpm, loss)
