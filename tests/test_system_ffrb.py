"""The monolithic rotor in floating-ring bearings: integrator against scipy's Radau, tolerance
convergence, the whirl sequence of a Jeffcott rotor, the turbocharger's constant tone, results files."""

import math

import numpy as np
import pytest

from turbobearing.model.loader import load_model
from turbobearing.results import Results
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system.assembly import AssembledSystem
from turbobearing.system.run import run_to_file
from turbobearing.system.simulate import simulate

RPM = math.pi / 30


def system(name, rpm, duration=1.0):
    return AssembledSystem(load_model(name), profile=SpeedProfile.constant(rpm * RPM, duration, drive="prescribed"))


def spectrum_peaks(t, x, y, n_peaks=4, min_sep_hz=20.0):
    """Largest peaks (frequency Hz, amplitude m) of the complex whirl spectrum x + i y (forward > 0)."""
    z = (x - x.mean()) + 1j * (y - y.mean())
    w = np.hanning(z.size)
    Z = np.fft.fft(z * w) / w.sum() * 1.0
    f = np.fft.fftfreq(z.size, t[1] - t[0])
    peaks = []
    for i in np.argsort(-np.abs(Z)):
        if all(abs(f[i] - p) > min_sep_hz for p, _ in peaks):
            peaks.append((f[i], abs(Z[i])))
        if len(peaks) == n_peaks:
            break
    return peaks


@pytest.fixture(scope="module")
def tc_limit_cycle():
    """tc-ffrb at 60 krpm after 0.25 s: on its limit cycle."""
    s = system("tc-ffrb", 60000)
    return s, simulate(s, 0.25, rtol=1e-4)


def test_rosw_matches_scipy_radau_on_the_whirling_turbocharger(tc_limit_cycle):
    s, r = tc_limit_cycle
    y0 = r.final_state
    ref = simulate(s, 0.002, integrator="radau", rtol=1e-8, y0=y0)
    got = simulate(s, 0.002, integrator="rosw", rtol=1e-6, y0=y0)
    for ch in ("outputs/compressor_nose/x", "outputs/compressor_nose/y", "bearings/turbine/ring.x",
               "bearings/compressor/ring.y", "bearings/turbine/ring.speed"):
        err = np.abs(got[ch] - ref[ch]).max() / np.abs(ref[ch]).max()
        assert err < 1e-3, (ch, err)


def test_constant_tone_of_the_turbocharger(tc_limit_cycle):
    """Seed 003 Fig. 3: two sub-synchronous whirls, the outer-film whirl (sub1) near half a ring's speed,
    largest in the mass-produced bearings, and the inner-film whirl (sub2) near half the sum of shaft and
    ring speed, seed 000's 'constant tone' between 200 and 1000 Hz."""
    s, r = tc_limit_cycle
    sel = r.time > 0.1
    t = r.time[sel]
    peaks = spectrum_peaks(t, r["outputs/compressor_nose/x"][sel], r["outputs/compressor_nose/y"][sel], n_peaks=6)
    sub = [(f, a) for f, a in peaks if 0 < f < 0.95 * 1000.0]
    assert sub, peaks
    rings = [r[f"bearings/{b}/ring.speed"][sel].mean() / (2 * math.pi) for b in ("turbine", "compressor")]
    f_sub, a_sub = max(sub, key=lambda p: p[1])
    assert min(abs(f_sub - 0.5 * w) / (0.5 * w) for w in rings) < 0.1, (f_sub, rings)  # sub1
    assert a_sub > 1e-6  # a whirl of micrometres, not numerical noise
    inner = [0.5 * (1000.0 + w) for w in rings]
    tone = [(f, a) for f, a in sub if 200.0 < f < 1000.0 and min(abs(f - w) / w for w in inner) < 0.1]
    assert tone and max(a for _, a in tone) > 1e-6, (sub, inner)  # sub2
    assert r["bearings/turbine/inner.eps"][sel].max() < 0.95


@pytest.fixture(scope="module")
def jeffcott_runs():
    """jeffcott-ffrb at three constant speeds, 0.35 s each (its whirls are developed after 0.2 s)."""
    runs = {}
    for rpm in (30000, 60000, 90000):
        s = system("jeffcott-ffrb", rpm)
        runs[rpm] = (s, simulate(s, 0.35, rtol=1e-4))
    return runs


def whirl_frequency(t, x, y, f_max, pad=8):
    """Frequency (Hz) of the largest forward peak of x + i y in (20 Hz, f_max): Hann window, zero padding,
    Gaussian (log-parabolic) interpolation between bins."""
    z = (x - x.mean()) + 1j * (y - y.mean())
    n = pad * z.size
    Z = np.abs(np.fft.fft(z * np.hanning(z.size), n))
    f = np.fft.fftfreq(n, t[1] - t[0])
    cand = np.flatnonzero((f > 20.0) & (f < f_max))
    k = cand[np.argmax(Z[cand])]
    a, b, c = np.log(Z[k - 1:k + 2])
    return (k + 0.5 * (a - c) / (a - 2 * b + c)) * (f[1] - f[0])


def amplitude_at(t, x, y, f):
    """Amplitude (m) of the forward whirl component at frequency f (Hann-weighted Fourier sum)."""
    w = np.hanning(t.size)
    z = (x - x.mean()) + 1j * (y - y.mean())
    return abs(np.sum(w * z * np.exp(-2j * math.pi * f * t))) / w.sum()


def linear_modes(s):
    """Eigenvalues and eigenvectors of the system linearised at its steady operating point (central
    differences of the compiled right-hand side)."""
    from turbobearing.system.rhs import rhs

    y0 = s.initial_state()
    n = y0.size
    scale = s.state_scales()
    bout = np.zeros(s.bout_size)
    J = np.zeros((n, n))
    fp, fm = np.zeros(n), np.zeros(n)
    for j in range(n):
        d = 1e-4 * scale[j]
        yp, ym = y0.copy(), y0.copy()
        yp[j] += d
        ym[j] -= d
        rhs(0.0, yp, s.S, fp, bout)
        rhs(0.0, ym, s.S, fm, bout)
        J[:, j] = (fp - fm) / (2 * d)
    lam, V = np.linalg.eig(J)
    return y0, lam, V


def test_jeffcott_ring_speed_and_inner_film_whirl(jeffcott_runs):
    ratios = []
    whirl = None
    for rpm, (s, r) in jeffcott_runs.items():
        sel = r.time > 0.2
        w_ring = r["bearings/left/ring.speed"][sel].mean()
        ratios.append(w_ring / (rpm * RPM))
        if rpm == 30000:
            peaks = spectrum_peaks(r.time[sel], r["outputs/disc/x"][sel], r["outputs/disc/y"][sel])
            sub = [(f, a) for f, a in peaks if 0 < f < 0.95 * rpm / 60]
            whirl = (max(sub, key=lambda p: p[1])[0], 0.5 * (rpm * RPM + w_ring) / (2 * math.pi))
    assert all(rt < 0.45 for rt in ratios) and ratios[0] > ratios[1] > ratios[2], ratios
    f_sub, inner = whirl
    assert f_sub == pytest.approx(inner, rel=0.1)


def test_jeffcott_outer_film_whirl_at_half_the_ring_speed(jeffcott_runs):
    """From ~57 krpm rotor and rings whirl together on the outer films (seed 003's sub1) at half the
    ring speed.  What identifies it: the ring's orbit at the whirl frequency is large (µm) while the
    inner film hardly deforms at that frequency (journal - ring < 5 % of the ring's motion); and the
    linearisation of the same equations at the steady operating point has an unstable in-phase mode
    there (journal and ring moving together), at 0.7-1.0 of half the ring speed - the only unstable
    mode at 90 krpm, where the inner-film whirl is stable.  The linear mode sits below 0.5 ω_R (the
    rotor's mass pulls it down while the film is weak, near the centre: 23 % below at 90 krpm with the
    films at their heat-path temperatures, 6-7 % with the former side-flow balance); in the limit cycle the
    outer film runs at ε ≈ 0.3-0.55, its forces stiffen as (1 - ε²)⁻², and the whirl locks onto the
    mean velocity of the oil, half the ring speed: measured within 0.5 %, asserted within 3 % (the ring
    speed itself varies by ~1 % over the whirl)."""
    for rpm in (60000, 90000):
        s, r = jeffcott_runs[rpm]
        sel = r.time > 0.2
        t = r.time[sel]
        rx, ry = r["bearings/left/ring.x"][sel], r["bearings/left/ring.y"][sel]
        jx, jy = r["bearings/left/journal.x"][sel], r["bearings/left/journal.y"][sel]
        f_shaft = rpm / 60
        f1 = whirl_frequency(t, rx, ry, 0.95 * f_shaft)
        half_ring = 0.5 * r["bearings/left/ring.speed"][sel].mean() / (2 * math.pi)
        ring_amp = amplitude_at(t, rx, ry, f1)
        inner_amp = amplitude_at(t, jx - rx, jy - ry, f1)
        assert ring_amp > 2e-6 and inner_amp < 0.05 * ring_amp, (rpm, ring_amp, inner_amp)
        # the same whirl dominates the disc's sub-synchronous motion
        assert whirl_frequency(t, r["outputs/disc/x"][sel], r["outputs/disc/y"][sel], 0.95 * f_shaft) == pytest.approx(f1, rel=1e-3)
        assert f1 == pytest.approx(half_ring, rel=0.03), (rpm, f1, half_ring)
        # independent reference: the linearised in-phase mode at the steady operating point
        y0, lam, V = linear_modes(s)
        ring = s.state_slice(0).start
        ix, iy = s.rotor.dof(0, "x"), s.rotor.dof(0, "y")
        half_ring0 = 0.5 * y0[ring + 4] / (2 * math.pi)
        in_phase, others = [], []
        for l, v in zip(lam, V.T):
            if l.imag <= 0:
                continue
            vr, vj = v[[ring, ring + 1]], v[[ix, iy]]
            together = np.linalg.norm(vj - vr) < 0.3 * np.linalg.norm(vr)
            (in_phase if together and 0.5 < l.imag / (2 * math.pi) / half_ring0 < 1.5 else others).append(l)
        mode = max(in_phase, key=lambda l: l.real)
        assert mode.real > 0 and 0.7 < mode.imag / (2 * math.pi) / half_ring0 < 1.0, (rpm, mode, half_ring0)
        if rpm == 90000:
            assert max(l.real for l in others) < 0, others


def test_tolerance_convergence_of_orbit_and_ring_speed():
    """Halving the error (rtol/10) changes the peak-to-peak orbit and the ring speed by < 1 % (on the
    outer-film whirl's limit cycle)."""
    out = []
    for rtol in (1e-4, 1e-5):
        s = system("jeffcott-ffrb", 90000)
        r = simulate(s, 0.3, rtol=rtol)
        sel = r.time > 0.2
        x, y = r["outputs/disc/x"][sel], r["outputs/disc/y"][sel]
        p2p = 2 * math.hypot(0.5 * np.ptp(x), 0.5 * np.ptp(y))  # seed 000 Eq. 24
        out.append((p2p, r["bearings/left/ring.speed"][sel].mean()))
    assert out[1][0] == pytest.approx(out[0][0], rel=0.01)
    assert out[1][1] == pytest.approx(out[0][1], rel=0.01)


def test_results_file_and_interrupted_run(tmp_path):
    s = system("jeffcott-ffrb", 40000, duration=0.02)
    path, stats = run_to_file(s, tmp_path / "ok", progress=False)
    res = Results(path)
    assert res.complete and res.points == ["disc"] and set(res.bearings) == {"left", "right"}
    assert res.n_samples == pytest.approx(0.02 * stats["simulated_s"] / 0.02 * 24 * 40000 / 60, rel=0.02)
    assert "jeffcott" in res.model_source and res.unit("bearings/left/inner.temperature") == "K"

    class Stop:
        calls = 0

        def __call__(self, t, speed):
            Stop.calls += 1
            if Stop.calls == 3:
                raise KeyboardInterrupt

    from turbobearing.results import ResultWriter
    from turbobearing.system.simulate import simulate as sim

    w = ResultWriter(tmp_path / "partial.h5", s.channels(), model_source=s.model.source)
    rec = sim(s, 0.02, sink=w.append, progress=Stop(), chunk=0.002)
    w.close(complete=rec.stats["complete"])
    part = Results(tmp_path / "partial.h5")
    assert not part.complete and 0 < part.time[-1] < 0.02
