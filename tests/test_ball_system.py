"""tc-ball in time and in modal analysis: the ball bearings in the assembled rotor system, the run-up
from the command line with its report, tolerance convergence, the support linearisation against the
closed-form stiffness of a preloaded bearing, critical speeds that follow the preload."""

import csv
import dataclasses
import json
import math

import numpy as np
import pytest

from turbobearing.bearings.factory import build_bearing
from turbobearing.bearings.interface import kinematics
from turbobearing.model.loader import load_model
from turbobearing.model.supports import speed_supports
from turbobearing.rotor import build_rotor, campbell
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system.assembly import AssembledSystem
from turbobearing.system.simulate import simulate
from turbobearing.units import RPM

@pytest.fixture(scope="module")
def tc_ball():
    return load_model("tc-ball")


def test_constant_speed_converges_in_tolerance(tc_ball):
    """rtol 1e-4 (the default) against 1e-6 at 30 krpm: the nose orbit and the tribology of the last 5 ms
    (after the start transient) agree within 2 %."""
    got = []
    for rtol in (1e-4, 1e-6):
        s = AssembledSystem(tc_ball, SpeedProfile.constant(30000 * RPM, 1.0))
        r = simulate(s, 0.012, rtol=rtol, sample_rate=100e3, progress=None)
        sel = r.time > 0.007
        x, y = r["outputs/compressor_nose/x"][sel], r["outputs/compressor_nose/y"][sel]
        got.append((2 * math.hypot(0.5 * np.ptp(x), 0.5 * np.ptp(y)), r["bearings/compressor/inner.p_max"][sel].max(),
                    r["bearings/turbine/outer.h_min"][sel].min()))
        assert np.all(np.isfinite(r.data))
    assert got[0] == pytest.approx(got[1], rel=0.02)


def test_runup_command_and_report(tmp_path, capsys):
    from turbobearing.cli import main

    d = tmp_path / "run"
    assert main(["runup", "tc-ball", "--from", "30000", "--to", "33000", "--duration", "0.06", "--out", str(d), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["complete"]
    assert main(["report", str(d), "--json", "--revolutions", "2"]) == 0
    s = json.loads(capsys.readouterr().out)
    for b in ("turbine", "compressor"):
        for race in ("inner", "outer"):
            assert 500.0 < s["max_p_max_MPa"][b][race] < 4000.0  # Hertz pressure
            assert 0.1 < s["min_h_min_um"][b][race] < 10.0
            assert 0.0 < s["max_srr"][b][race] < 0.2
            assert s["max_flash_temperature_C"][b][race] >= 30.0  # inlet 30 °C
    with open(d / "report" / "tribology_compressor.csv") as fh:
        head = next(csv.reader(fh))
    for q in ("inner.p_max_max_MPa", "outer.h_min_min_um", "inner.srr_max", "outer.flash_temperature_max_C",
              "cage.speed_ratio_mean", "damper.eps_max"):
        assert q in head, q
    assert (d / "report" / "tribology_compressor.png").stat().st_size > 10_000


def test_ball_set_stiffness_is_the_preloaded_bearing_closed_form(tc_ball):
    """Centred preloaded bearing at standstill: every ball at the same contact angle α with normal load Q
    and series normal stiffness k_n = 1.5 Q (δ_i + δ_o)⁻¹; a radial displacement e changes ball j's
    overlap by e cos α cos ψ_j and turns its line of contact, so K_r = Σ cos²ψ_j (k_n cos²α + (Q/L) sin²α)
    with L = |A| the distance of the groove centres (Harris)."""
    spec = dataclasses.replace(tc_ball.bearings[0], per_ball_outputs=True)
    b = build_bearing(spec)
    state = b.initial_state()
    k, c = b.journal_coefficients(state, kinematics((0.0, 0.0, 0.0, 0.0), 0.0))
    out = b.outputs(state, kinematics((0.0, 0.0, 0.0, 0.0), 0.0))
    q, alpha = out["ball0.inner.load"], out["ball0.inner.contact_angle"]
    p = b.params
    from turbobearing.bearings import ball_sfd as B

    kn = 1.5 * q / ((q / p[B.P_K_I]) ** (2 / 3) + (q / p[B.P_K_O]) ** (2 / 3))
    big_l = p[B.P_RGI] + p[B.P_RGO] + (q / p[B.P_K_I]) ** (2 / 3) + (q / p[B.P_K_O]) ** (2 / 3)
    z = spec.ball_count
    k_r = 0.5 * z * (kn * math.cos(alpha) ** 2 + q / big_l * math.sin(alpha) ** 2)
    assert k[0, 0] == pytest.approx(k_r, rel=0.01) and k[1, 1] == pytest.approx(k_r, rel=0.01)
    assert abs(k[0, 1]) < 1e-6 * k_r and np.all(c == 0.0)  # no film at standstill: no damping


def test_campbell_critical_speeds_follow_the_preload(tc_ball):
    """Critical speeds of tc-ball from the ball bearings linearised at each speed (ball set in series with
    the cartridge on its damper at the synchronous whirl): a stiffer preload moves them up. (The support
    of the preloaded turbine side hardly changes: in series with the cold damper's impedance ωC_d, which
    is as large as the ball set's stiffness at 30 krpm, a stiffer ball set stiffens it no further; the
    compressor side, which the thrust has all but unloaded, gains fourfold.)"""
    speeds = np.linspace(10000, 50000, 6) * RPM
    rotor = build_rotor(tc_ball.rotor)
    crit = []
    for preload in (50.0, 200.0):
        m = dataclasses.replace(tc_ball, bearings=tuple(dataclasses.replace(b, preload=preload) for b in tc_ball.bearings))
        sup = speed_supports(m)
        k30 = sup(30000 * RPM)[1].stiffness[0, 0]
        res = campbell(rotor, speeds, sup, n_modes=4)
        crit.append((k30, [c.speed_rpm for c in res.critical_speeds]))
    (k_lo, c_lo), (k_hi, c_hi) = crit
    assert k_hi > 2.0 * k_lo > 0.0
    assert len(c_lo) >= 2 and len(c_hi) >= 2 and c_hi[0] > c_lo[0] and c_hi[1] > c_lo[1]


def test_axial_forces_balance_the_thrust_on_the_rotors_axial_coordinate(tc_ball):
    """Balanced tc-ball at 40 krpm, short run: the balls' axial forces on the rotor's axial coordinate sum
    to the thrust of seed 004 Table 1 (the rotor's axial momentum balance), the cartridges' stops, signed by
    the bearings' thrust directions, carry it to the housing, and each stop's penetration is the Hertz
    closed form δ = (9 F² / (16 E*² R))^(1/3) of its force, its pressure p0 = (6 F E*² / (π³ R²))^(1/3)
    (crowning radius 20 mm, steel on steel)."""
    bodies = tuple(dataclasses.replace(b, unbalance=0.0) for b in tc_ball.rotor.bodies)
    model = dataclasses.replace(tc_ball, rotor=dataclasses.replace(tc_ball.rotor, bodies=bodies))
    w = 40000 * RPM
    system = AssembledSystem(model, SpeedProfile.constant(w, 1.0))
    r = simulate(system, 0.0005, rtol=1e-5, sample_rate=100e3, progress=None)
    thrust = float(tc_ball.axial_load.table(w))
    assert r["bearings/axial_load/thrust"] == pytest.approx(np.full(len(r.time), thrust), rel=1e-12)
    balls = r["bearings/turbine/axial.force"] + r["bearings/compressor/axial.force"]
    assert balls == pytest.approx(np.full(len(r.time), -thrust), rel=0.01)
    stops = r["bearings/turbine/cartridge.axial_contact_force"] - r["bearings/compressor/cartridge.axial_contact_force"]
    assert stops == pytest.approx(np.full(len(r.time), thrust), rel=0.01)
    e_star = 208e9 / (2.0 * (1.0 - 0.3**2))
    for b in ("turbine", "compressor"):
        f = r[f"bearings/{b}/cartridge.axial_contact_force"][-1]
        assert f > 0.0
        delta = (9.0 * f**2 / (16.0 * e_star**2 * 0.02)) ** (1.0 / 3.0)
        assert r[f"bearings/{b}/cartridge.axial_penetration"][-1] == pytest.approx(delta, rel=1e-6)
        p0 = (6.0 * f * e_star**2 / (math.pi**3 * 0.02**2)) ** (1.0 / 3.0)
        assert r[f"bearings/{b}/cartridge.axial_contact_pressure"][-1] == pytest.approx(p0, rel=1e-9)
    # the thrust (+z) loads the turbine-side bearing (thrust_direction +z) and unloads the compressor side
    assert r["bearings/turbine/cartridge.axial_contact_force"][-1] > r["bearings/compressor/cartridge.axial_contact_force"][-1] + 0.9 * thrust
