"""Recorded outputs of the time simulation and the start from rest.

Every recorded channel (positions, velocities, forces, p_max, power loss ...) of a rosw run against
scipy's Radau on the same right-hand side; recorded velocities against the time derivative of the
recorded positions; a run-up from rest for the floating-ring bearing (journal and ring resting on
their films' asperities)."""

import math

import numpy as np
import pytest

from turbobearing.bearings.floating_ring import rest_state
from turbobearing.bearings.interface import OUT_FX, OUT_FY, OUT_HFX, OUT_HFY, kinematics
from turbobearing.errors import ParameterError
from turbobearing.model.loader import load_model, parse_model, read_model_text
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system.assembly import AssembledSystem
from turbobearing.system.simulate import simulate

RPM = math.pi / 30


@pytest.fixture(scope="module")
def whirl_window():
    """tc-ffrb at 55 krpm on its combined whirl (after 0.25 s from the steady start), 5 ms recorded at
    the default run-up's 40 kHz: rosw at the default rtol and Radau at rtol 1e-8 from the same state.
    With cubic Hermite interpolation between step ends this window's recorded compressor journal force
    reached 146 N against Radau's 21.5 N (inner p_max 4.1 times off): the one-sample spikes of the
    default run-up."""
    s = AssembledSystem(load_model("tc-ffrb"), profile=SpeedProfile.constant(55000 * RPM, 1.0, drive="prescribed"))
    y0 = simulate(s, 0.25, sample_rate=2000.0).final_state
    got = simulate(s, 0.005, y0=y0, sample_rate=40000.0)
    ref = simulate(s, 0.005, y0=y0, sample_rate=40000.0, integrator="radau", rtol=1e-8)
    return s, got, ref


def test_every_recorded_channel_matches_radau(whirl_window):
    """Forces, p_max, power losses, flows, velocities: every channel within 10 % of its largest value
    (measured at most 5 %, the journal forces at rtol 1e-4; Hermite: 5.4 times the largest value)."""
    s, got, ref = whirl_window
    assert got.time.size == ref.time.size and np.allclose(got.time, ref.time)
    bad = []
    for name, _ in s.channels():
        a, b = got[name], ref[name]
        if not np.all(np.isfinite(b)):
            continue  # h_min/sigma of a smooth film is inf in both
        scale = np.abs(b).max()
        if scale < 1e-10:  # zero to rounding in SI (e.g. the thrust collar's journal.vz ~1e-14 m/s here)
            assert np.abs(a).max() < 1e-10, name
            continue
        err = np.abs(a - b).max() / scale
        if err > 0.1:
            bad.append((name, err))
    assert not bad, bad


def test_recorded_velocities_are_the_derivatives_of_recorded_positions(whirl_window):
    s, got, _ = whirl_window
    t = got.time
    for b in ("turbine", "compressor"):
        for ax in ("x", "y"):
            x, v = got[f"bearings/{b}/journal.{ax}"], got[f"bearings/{b}/journal.v{ax}"]
            dxdt = np.gradient(x, t, edge_order=2)
            assert np.abs(v - dxdt)[2:-2].max() < 0.02 * np.abs(v).max(), (b, ax)


def test_rest_state_rests_journal_and_ring_on_the_asperities():
    m = load_model("jeffcott-heavy")
    s = AssembledSystem(m, profile=SpeedProfile.runup(0.0, 20000 * RPM, 1.0))
    b = s.bearings[0]
    load = s.static_loads()[0]
    st, jour = rest_state(b, load)
    ds, out = b.evaluate(st, kinematics((jour[0], jour[1], 0.0, 0.0), 0.0))
    assert out[OUT_FX] == pytest.approx(-load[0], abs=1e-9) and out[OUT_FY] == pytest.approx(-load[1], rel=1e-9)
    ring_weight = b.spec.ring_mass * m.gravity
    assert out[OUT_HFY] == pytest.approx(load[1] - ring_weight, rel=1e-9) and abs(out[OUT_HFX]) < 1e-9
    o = b.outputs_dict(out)
    assert o["inner.contact"] == 1.0 and o["outer.contact"] == 1.0 and o["ring.speed"] == 0.0
    assert 0.9 < o["inner.eps"] and 0.9 < o["outer.eps"]
    # the assembled start: every acceleration of the system zero at rest
    y = s.initial_state()
    from turbobearing.system.rhs import rhs

    dy = np.zeros_like(y)
    rhs(0.0, y, s.S, dy, np.zeros(s.bout_size))
    n = s.n
    assert np.abs(dy[n:2 * n]).max() < 1e-4 * m.gravity
    assert np.abs(dy[s.state_slice(0)]).max() < 1e-5 * m.gravity


def test_rest_needs_roughness():
    text, origin = read_model_text("jeffcott-heavy")
    text = text.replace("[bearing.inner]\n", "[bearing.inner]\nroughness_inner_um = 0.0\nroughness_outer_um = 0.0\n", 1)
    s = AssembledSystem(parse_model(text, origin), profile=SpeedProfile.runup(0.0, 1000 * RPM, 1.0))
    with pytest.raises(ParameterError, match="roughness"):
        s.initial_state()


def test_creeping_start_carries_its_load_at_its_own_velocities():
    """At 20 rpm the inner film's wedge pressure carries part of the load at the resting position (it put
    52.5 N on a 14.76 N journal in the t = 0 sample): the start moves the journal sideways to where contact
    and film together carry the load, so every acceleration of the rotor and of the rings is zero."""
    m = load_model("jeffcott-heavy")
    s = AssembledSystem(m, profile=SpeedProfile.runup(20 * RPM, 6000 * RPM, 0.5))
    load = s.static_loads()[0]
    b = s.bearings[0]
    st, jour = b.start_state(load, 20 * RPM)
    _, out = b.evaluate(st, kinematics((jour[0], jour[1], 0.0, 0.0), 20 * RPM))
    assert out[OUT_FX] == pytest.approx(-load[0], abs=1e-8) and out[OUT_FY] == pytest.approx(-load[1], rel=1e-9)
    o = b.outputs_dict(out)
    assert o["inner.contact"] == 1.0 and o["ring.speed"] == 0.0
    assert abs(math.atan2(jour[0] - st[0], -(jour[1] - st[1]))) > math.radians(10)  # pushed sideways by the wedge
    from turbobearing.system.rhs import rhs

    y = s.initial_state()
    dy = np.zeros_like(y)
    rhs(0.0, y, s.S, dy, np.zeros(s.bout_size))
    n = s.n
    assert np.abs(dy[n:2 * n]).max() < 1e-4 * m.gravity
    for i in range(len(s.bearings)):
        ring = dy[s.state_slice(i)][2:4]  # ring accelerations
        assert np.abs(ring).max() < 1e-4 * m.gravity


@pytest.mark.parametrize("rpm", [0.0, 1e-6, 20.0])
def test_runup_from_rest_or_crawl(rpm):
    """From rest and from a crawling shaft the run-up starts balanced on the asperities and runs in the
    steps of full films: 2 ms took 11–12 steps (before the π-films' cavitation onset: 179 889 from rest,
    3 778 from 20 rpm; full films 12). The recorded forces stay at the load (14.76 N on the journals):
    measured 14.764 N at t = 0, medians 14.767–14.781 N, at most 14.845 N (the π films' switch gave
    52.5 N at t = 0 from 20 rpm and a 70.5 N transient in the left ring's outer film from 1e-6 rpm);
    the ring is dragged along by the journal."""
    s = AssembledSystem(load_model("jeffcott-heavy"), profile=SpeedProfile.runup(rpm * RPM, 6000 * RPM, 0.5))
    r = simulate(s, 0.002, sample_rate=20000.0)
    assert r.stats["complete"] and r.stats["steps"] < 40
    w_ring = r["bearings/left/ring.speed"]
    assert np.all(np.isfinite(w_ring)) and w_ring[-1] > 0.0
    for b in ("left", "right"):
        for q in ("force", "housing_force"):
            f = np.hypot(r[f"bearings/{b}/{q}.x"], r[f"bearings/{b}/{q}.y"])
            load = 14.764 if q == "force" else 14.821  # half the rotor's weight (+ the ring's)
            assert f[0] == pytest.approx(load, rel=1e-4), (b, q, f[0])  # the start is balanced
            assert np.median(f) == pytest.approx(load, rel=0.003) and f.max() < 1.01 * load, (b, q, np.median(f), f.max())


def test_rest_start_journal_forces_match_radau_at_the_default_rtol():
    """From rest the steps grow to milliseconds while the journals' velocities stay slaved to their squeeze
    films (c ~ 4.6e7 N s/m at ε 0.97 on a 5 g journal): a velocity error of 5e-8 m/s is 2 N of recorded
    journal force. The filtered embedded estimate does not see it; the step end's defect, with velocity
    tolerances in the force units they drive (``integrators.force_tolerances``), does. Before: 3.4–27.7 N
    recorded against Radau's 14.764–14.776 N over these 50 ms at rtol 1e-4 (83 steps)."""
    s = AssembledSystem(load_model("jeffcott-heavy"), profile=SpeedProfile.runup(0.0, 6000 * RPM, 0.5))
    got = simulate(s, 0.05, sample_rate=20000.0)
    ref = simulate(s, 0.05, sample_rate=20000.0, integrator="radau", rtol=1e-7)
    assert got.stats["complete"] and got.stats["steps"] < 200, got.stats
    m = min(got.time.size, ref.time.size)  # the last sample time may round either way
    assert m >= 1000 and np.allclose(got.time[:m], ref.time[:m])
    for b in ("left", "right"):
        f, fr = (np.hypot(r[f"bearings/{b}/force.x"], r[f"bearings/{b}/force.y"])[:m] for r in (got, ref))
        assert np.abs(f / fr - 1.0).max() < 0.01, (b, f.min(), f.max(), fr.min(), fr.max())
