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
