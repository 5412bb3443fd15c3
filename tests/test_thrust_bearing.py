"""Axial rotor dynamics and the thrust bearing through the system layer: natural frequency on a linear
axial support, axial force balance on the thrust bearing, the axial load table and bad model input."""

import math

import numpy as np
import pytest

from turbobearing.bearings.axial_load import AxialLoad
from turbobearing.bearings.axial_specs import AxialLoadSpec
from turbobearing.errors import ModelFileError, ParameterError
from turbobearing.model.loader import parse_model
from turbobearing.system.assembly import AssembledSystem
from turbobearing.system.simulate import simulate

SHAFT = """
[model]
name = "axial-bed"
gravity_m_per_s2 = 9.81
[materials.steel]
E_GPa = 205.0
nu = 0.29
rho_kg_per_m3 = 7850.0
[rotor]
kind = "beam"
material = "steel"
axial = {axial}
[[rotor.element]]
repeat = 4
length_mm = 10.0
outer_diameter_mm = 10.0
[[body]]
name = "wheel"
node = 2
mass_kg = 0.2
polar_inertia_kgm2 = 2e-5
transverse_inertia_kgm2 = 1.2e-5
[[bearing]]
name = "left"
kind = "linear"
node = 0
kxx_N_per_m = 5e6
kyy_N_per_m = 5e6
cxx_Ns_per_m = 50.0
cyy_Ns_per_m = 50.0
[[bearing]]
name = "right"
kind = "linear"
node = 4
kxx_N_per_m = 5e6
kyy_N_per_m = 5e6
cxx_Ns_per_m = 50.0
cyy_Ns_per_m = 50.0
{axial_part}
[operation]
kind = "constant"
speed_rpm = {rpm}
duration_s = {duration}
"""

LINEAR_SUPPORT = """
[[axial_bearing]]
name = "spring"
kind = "linear"
node = 3
stiffness_N_per_m = {k}
damping_Ns_per_m = {d}
"""

THRUST = """
[[axial_bearing]]
name = "thrust"
kind = "thrust"
node = 3
inner_diameter_mm = 11.0
outer_diameter_mm = 20.0
collar_diameter_mm = 22.0
pads = 6
groove_angle_deg = 10.0
taper_depth_um = 30.0
taper_fraction = 0.75
end_play_um = 80.0
oil = "10W-30"
supply_pressure_MPa = 0.3
supply_temperature_C = 90.0
temperature_C = 100.0
[axial_load]
node = 3
force_N = {load}
"""


def bed(axial="false", axial_part="", rpm=30000.0, duration=0.02):
    return parse_model(SHAFT.format(axial=axial, axial_part=axial_part, rpm=rpm, duration=duration), "axial bed")


def free_axial_frequency(model, z0):
    """Frequency (Hz) of the free axial vibration from a rigid axial offset z0 of the whole rotor (every
    axial coordinate the reduced rotor keeps), by zero crossings."""
    system = AssembledSystem(model)
    y0 = system.initial_state()
    for iz in {system.rotor.dof(node, "z") for node in range(5)} - {-1}:
        y0[iz] += z0
    rec = simulate(system, 0.006, y0=y0, sample_rate=100e3, rtol=1e-6)
    z = rec["bearings/spring/journal.z"]
    t = rec.time
    up = np.flatnonzero((z[:-1] < 0.0) & (z[1:] >= 0.0))
    tc = t[up] - z[up] * (t[up + 1] - t[up]) / (z[up + 1] - z[up])
    return 1.0 / np.mean(np.diff(tc)), system


@pytest.mark.parametrize("axial", ["false", "true"])
def test_axial_natural_frequency_on_a_linear_support(axial):
    k = 2e7
    model = bed(axial, LINEAR_SUPPORT.format(k=k, d=0.0))
    f, system = free_axial_frequency(model, 1e-6)
    m = system.full_rotor.total_mass
    f_rigid = math.sqrt(k / m) / (2 * math.pi)
    if axial == "false":
        assert f == pytest.approx(f_rigid, rel=1e-3)
    else:  # the shaft's axial compliance in series lowers it a little, the beam's mass distribution too
        assert 0.97 * f_rigid < f < f_rigid


def test_thrust_collar_settles_at_the_tables_film_thickness():
    load = 60.0
    model = bed("false", THRUST.format(load=load), rpm=60000.0)
    system = AssembledSystem(model)
    thrust = next(b for b in system.bearings if b.name == "thrust")
    speed = 60000.0 * math.pi / 30.0
    op = thrust.operating_point(load, speed)
    y0 = system.initial_state()
    iz = system.rotor.dof(3, "z")
    assert y0[iz] == pytest.approx(op["displacement"], abs=1e-12)  # the start solve is the same balance
    y0[iz] = 0.0  # centred collar: the load pushes it onto the +z face
    rec = simulate(system, 0.02, y0=y0, rtol=1e-6)
    h_end = rec["bearings/thrust/plus_z.h_min"][-1]
    assert h_end == pytest.approx(op["plus_z.h_min"], rel=1e-3)
    assert rec["bearings/thrust/force.z"][-1] == pytest.approx(-load, rel=1e-3)
    assert rec["bearings/thrust/power_loss"][-1] == pytest.approx(op["power_loss"], rel=1e-3)
    assert rec["bearings/thrust/contact"][-1] == 0.0


def test_axial_load_table_is_the_cubic_spline_through_its_points():
    from scipy.interpolate import CubicSpline

    rpm = np.array([10000.0, 20000.0, 30000.0, 40000.0, 50000.0])
    thrust = np.array([100.0, 130.0, 160.0, 200.0, 230.0])  # the shape of seed 004 Table 1
    spec = AxialLoadSpec(node=0, speeds=tuple(rpm * math.pi / 30), forces=tuple(thrust), axis_tilt=math.radians(30.0))
    load = AxialLoad(spec, rotor_mass=0.5)
    ref = CubicSpline(rpm * math.pi / 30, thrust)
    weight = -0.5 * 9.81 * 0.5
    for s in (12000.0, 25000.0, 37000.0, 49000.0):
        w = s * math.pi / 30
        assert load.force(w) == pytest.approx(float(ref(w)) + weight, rel=1e-12)
    assert load.force(5000 * math.pi / 30) == pytest.approx(100.0 + weight)  # end values held outside
    assert load.force(60000 * math.pi / 30) == pytest.approx(230.0 + weight)


@pytest.mark.parametrize("part, key", [
    (THRUST.format(load=10).replace("outer_diameter_mm = 20.0", "outer_diameter_mm = 10.0"), "outer_diameter_mm"),
    (THRUST.format(load=10).replace("collar_diameter_mm = 22.0", "collar_diameter_mm = 18.0"), "do not fit the collar"),
    (THRUST.format(load=10).replace("taper_depth_um = 30.0", "taper_depth_um = -3.0"), "taper_depth_um"),
    (THRUST.format(load=10).replace("groove_angle_deg = 10.0", "groove_angle_deg = 55.0"), "groove_angle_deg"),
    (THRUST.format(load=10).replace("force_N = 10", "speed_rpm = [1000.0, 3000.0, 2000.0]\nthrust_N = [1.0, 2.0, 3.0]"),
     "speed_rpm"),
    (LINEAR_SUPPORT.format(k=-1.0, d=0.0), "stiffness_N_per_m"),
])
def test_bad_axial_input_names_the_key(part, key):
    with pytest.raises(ModelFileError, match=key):
        bed("false", part)


def test_axial_load_without_an_axial_support_is_refused():
    model = bed("false", "[axial_load]\nnode = 3\nforce_N = 5.0\n")
    with pytest.raises(ParameterError, match="axial_bearing"):
        AssembledSystem(model).initial_state()


def test_bearing_command_json_has_the_thrust_operating_point():
    import json
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-m", "turbobearing", "bearing", "tc-ffrb", "--speed", "100000", "--json"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    t = json.loads(r.stdout)["axial_bearings"]["thrust"]
    assert t["load_N"] == pytest.approx(120.0)  # tc-ffrb's thrust table at its last point
    assert t["force_plus_z_N"] - t["force_minus_z_N"] == pytest.approx(t["load_N"], rel=1e-6)
    assert t["h_min_plus_z_um"] < t["h_min_minus_z_um"]  # the loaded face runs thinner
    assert t["h_min_plus_z_um"] + t["h_min_minus_z_um"] == pytest.approx(80.0)  # the end play
    assert t["temperature_plus_z_C"] > t["temperature_minus_z_C"] > 100.0 and t["power_loss_W"] > 0.0
    assert t["contact"] == 0.0
