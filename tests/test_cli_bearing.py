"""``turbobearing bearing`` end to end: loads from the rotor statics, steady operating points."""

import json
import subprocess
import sys

import pytest

from turbobearing.model.loader import load_model
from turbobearing.rotor import build_rotor
from turbobearing.rotor.statics import bearing_reactions


def cli(*args):
    return subprocess.run([sys.executable, "-m", "turbobearing", *args], capture_output=True, text=True, timeout=300)


def test_static_reactions_carry_the_rotor_weight_and_balance_its_moment():
    m = load_model("tc-ffrb")
    rotor = build_rotor(m.rotor)
    loads = bearing_reactions(rotor, [b.node for b in m.bearings], 9.81)
    weight = rotor.total_mass * 9.81
    assert sum(f[1] for f in loads) == pytest.approx(-weight, rel=1e-9)
    # moment balance about x through the turbine bearing: gravity (nodal forces and consistent nodal
    # moments) plus the support forces on the rotor, which are minus the bearing loads
    z = rotor.node_z
    g = rotor.gravity_force(9.81)
    m_x = sum(-(z[i] - z[6]) * g[rotor.dof(i, "y")] + g[rotor.dof(i, "rx")] for i in range(len(z)))
    m_x += -(z[14] - z[6]) * -loads[1][1]
    assert abs(m_x) < 1e-9 * weight * (z[-1] - z[0])


def test_bearing_command_json():
    r = cli("bearing", "tc-ffrb", "--speed", "100000", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert set(d["bearings"]) == {"turbine", "compressor"}
    t = d["bearings"]["turbine"]
    assert 0.15 < t["ring_speed_ratio"] < 0.45
    assert t["temperature_inner_C"] > t["temperature_outer_C"] > 100.0  # hotter inner film, supply at 100 °C
    assert t["p_max_inner_MPa"] >= 0.5 * 0.99 - 0.2  # supply pressure less the centrifugal head, plus the wedge
    assert 0.05 < t["oil_flow_l_per_min"] < 5.0
    assert t["power_loss_W"] == pytest.approx(-t["friction_torque_Nm"] * 100000 * 3.141592653589793 / 30, rel=1e-6)


def test_bearing_command_errors():
    r = cli("bearing", "tc-ffrb", "--speed", "0")
    assert r.returncode == 2 and "--speed 0.0 must be > 0 rpm" in r.stderr
    r = cli("bearing", "jeffcott-ffrb", "--speed", "30000", "--film", "bogus")
    assert r.returncode == 2 and "bogus" in r.stderr


def test_bearing_temperatures_against_seed_003_table_3():
    """`bearing tc-ffrb` (heat-path balance, Table 3 shaft and housing, supply 90 °C) against seed 003 Table 3
    where the heat paths reproduce it (docs/floating-ring.md has the whole table and why the inner films
    differ): turbine outer films within ±5 K, the turbine inner-film rise 50 → 150 krpm within ±5 K of
    +14 K, and the hot housing lifting the turbine outer film above the supply."""
    from turbobearing.cli.bearing import operating_points  # what `bearing --json` prints, in process

    model = load_model("tc-ffrb")
    t = {rpm: operating_points(model, rpm)["turbine"] for rpm in (50000, 150000)}
    assert t[50000]["temperature_outer_C"] == pytest.approx(105.0, abs=5.0)
    assert t[150000]["temperature_outer_C"] == pytest.approx(108.0, abs=5.0)
    assert t[150000]["temperature_inner_C"] - t[50000]["temperature_inner_C"] == pytest.approx(14.0, abs=5.0)
    for rpm in (50000, 150000):
        assert t[rpm]["heat_to_housing_W"] < 0 and t[rpm]["temperature_outer_C"] > 90.0 + 5.0


def test_a_floating_journal_brings_the_50_krpm_inner_films_to_table_3():
    """With the shaft's axial conduction (shaft_conductivity_W_per_mK = 45) the journal surface no longer pins
    the inner film at the shaft temperature: at 50 krpm both inner films move towards seed 003 Table 3
    (114 / 105 °C; pinned 133 / 94 °C), the turbine one now below its 145 °C shaft, the compressor one above
    its 90 °C shaft, each journal between its film and its shaft (docs/floating-ring.md has 150 krpm too)."""
    from turbobearing.cli.bearing import operating_points
    from turbobearing.model.loader import parse_model, read_model_text

    text = read_model_text("tc-ffrb")[0].replace("[bearing.thermal]", "[bearing.thermal]\nshaft_conductivity_W_per_mK = 45.0")
    floating = operating_points(parse_model(text, "tc-ffrb-journal.toml"), 50000)
    pinned = operating_points(load_model("tc-ffrb"), 50000)
    for name, seed in (("turbine", 114.0), ("compressor", 105.0)):
        f, p = floating[name], pinned[name]
        assert abs(f["temperature_inner_C"] - seed) < 0.5 * abs(p["temperature_inner_C"] - seed), name
        lo, hi = sorted((f["temperature_inner_C"], f["temperature_shaft_C"]))
        assert lo < f["temperature_journal_C"] < hi and p["temperature_journal_C"] == p["temperature_shaft_C"]


def test_bearing_command_ball_bearings():
    # tc-ball at 30 krpm: the thrust (200 N) on the turbine-side bearing, the compressor side nearly
    # unloaded by it; the balls' Hertz pressures, EHL films and slide-to-roll ratios; cartridges seated
    r = cli("bearing", "tc-ball", "--speed", "30000", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    t, c = d["bearings"]["turbine"], d["bearings"]["compressor"]
    assert t["kind"] == c["kind"] == "ball_sfd"
    # the journals' weight deflection adds to the balls' axial forces of the centred start solve
    assert t["axial_force_N"] + c["axial_force_N"] == pytest.approx(-200.0, rel=0.02)
    assert t["cartridge_axial_contact_force_N"] - c["cartridge_axial_contact_force_N"] == pytest.approx(200.0, rel=0.02)
    assert t["ball_load_N_inner"] > c["ball_load_N_inner"]
    for b in (t, c):
        assert b["ball_load_N_outer"] > b["ball_load_N_inner"]  # centrifugal force on the outer race
        assert 0.3 < b["p_max_GPa_inner"] < 3.5 and 0.1 < b["h_min_um_inner"] < 10.0 and 0.0 < b["srr_inner"] < 0.2
        assert b["damper_contact"] == 1.0 and b["cartridge_eccentricity"] > 0.9
        assert len(b["balls"]["inner"]["load_N"]) == 10
    r = cli("bearing", "tc-ball", "--speed", "30000")
    assert r.returncode == 0 and "p_max_GPa_inner" in r.stdout and "ball-bearing operating points" in r.stdout
