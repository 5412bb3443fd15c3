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
        if scale == 0.0:
            assert np.abs(a).max() == 0.0, name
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


@pytest.mark.parametrize("rpm", [0.0, 1e-6])
def test_runup_from_rest_or_crawl(rpm):
    """From rest and from a crawling shaft the run-up starts balanced on the asperities and runs: the
    recorded forces stay near the load (14.8 N; medians over the first 2 ms 14.52–14.81 N, a short
    transient in the left ring's outer film reaches 70.5 N at 0.8 ms from 1e-6 rpm, measured after the
    heat paths and fed lands: 44 N before), the ring is dragged along by the journal."""
    s = AssembledSystem(load_model("jeffcott-heavy"), profile=SpeedProfile.runup(rpm * RPM, 6000 * RPM, 0.5))
    r = simulate(s, 0.002, sample_rate=20000.0)
    assert r.stats["complete"]
    w_ring = r["bearings/left/ring.speed"]
    assert np.all(np.isfinite(w_ring)) and w_ring[-1] > 0.0
    for b in ("left", "right"):
        for q in ("force", "housing_force"):
            f = np.hypot(r[f"bearings/{b}/{q}.x"], r[f"bearings/{b}/{q}.y"])
            load = 14.76 if q == "force" else 14.82  # half the rotor's weight (+ the ring's)
            assert f[0] == pytest.approx(load, rel=0.01), (b, q, f[0])  # the start is balanced
            assert np.median(f) == pytest.approx(load, rel=0.03) and f.max() < 6 * load, (b, q, np.median(f), f.max())
