"""Powertrain assembly: the rotor-bearing system on an 'engine block' FMU built here (a third-party FMU
as far as turbobearing knows: plain pythonfmu, no output dependencies declared).

The block is the housing of both bearings: one rigid mass on elastic mounts in x and y (4 kg, 250 Hz,
5 % damping), shaken by a harmonic engine force along y (an inline engine's second-order free force,
150 Hz: 4500 rpm) and loaded by the forces both bearings put on it. Wiring (names as in the README):

    engine.housing.{x,y,vx,vy}        -> turbine.housing.*, compressor.housing.*
    turbine.housing_force.{x,y}       -> engine.load1.*
    compressor.housing_force.{x,y}    -> engine.load2.*

Measured (tc-ffrb at 30 krpm, implicit coupling, 10 µs, 20 ms; Hann-windowed amplitude at 150 Hz):
journal force y 0.447 N (turbine) and 0.257 N (compressor) with the engine shaking against 0.0034 and
0.0055 N with the housing held still; housing amplitude 1.69 µm (the mounts alone: 1.58 µm). Engine
off, the block started at its static deflection under the turbocharger: mean of both housing forces
-2.2696 N against the weight 2.2652 N, mean housing y within 1.3 % of the deflection. A block 10⁴ times
heavier and stiffer: nose and forces within 1.8e-4 of the still-housing run (the soft one: 1.7).
"""

from __future__ import annotations

import math
import subprocess
import sys
import uuid

import numpy as np
import pytest

pytest.importorskip("pythonfmu")
pytest.importorskip("fmpy")

from turbobearing.cosim.master import Master  # noqa: E402
from turbobearing.cosim.model_system import system_for_model  # noqa: E402
from turbobearing.cosim.run import operation_values  # noqa: E402
from turbobearing.cosim.slaves import FmuSlave, InprocSlave  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402

ENGINE_BLOCK = '''
"""Engine block: the housing of both bearings as one rigid mass on elastic mounts (x, y), shaken by a
harmonic engine force along y and loaded by the forces the bearings put on it. Its own weight is carried
by the mounts: the motion is about that equilibrium."""
import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

PARAMETERS = {"mass_kg": 4.0, "stiffness_N_per_m": 1.0e7, "damping_Ns_per_m": 600.0,
              "engine.amplitude_N": 0.0, "engine.frequency_Hz": 150.0, "init.y_m": 0.0}
INPUTS = ("load1.x", "load1.y", "load2.x", "load2.y")  # forces of the bearings on the block, N
OUTPUTS = ("housing.x", "housing.y", "housing.vx", "housing.vy")  # m, m/s


class EngineBlock(Fmi2Slave):
    description = "engine block on mounts, harmonic engine force along y"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.par = dict(PARAMETERS)
        self.inp = dict.fromkeys(INPUTS, 0.0)
        self.state = [0.0, 0.0, 0.0, 0.0]
        for n in self.par:
            self.register_variable(Real(n, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed,
                                        getter=lambda n=n: self.par[n], setter=lambda v, n=n: self.par.__setitem__(n, v)))
        for n in INPUTS:
            self.register_variable(Real(n, causality=Fmi2Causality.input, variability=Fmi2Variability.continuous,
                                        getter=lambda n=n: self.inp[n], setter=lambda v, n=n: self.inp.__setitem__(n, v)))
        for i, n in enumerate(OUTPUTS):
            self.register_variable(Real(n, causality=Fmi2Causality.output, variability=Fmi2Variability.continuous,
                                        getter=lambda i=i: self.state[i]))

    def exit_initialization_mode(self):
        self.state = [0.0, self.par["init.y_m"], 0.0, 0.0]

    def _rate(self, t, s):
        m, k, c = self.par["mass_kg"], self.par["stiffness_N_per_m"], self.par["damping_Ns_per_m"]
        w = 2.0 * math.pi * self.par["engine.frequency_Hz"]
        fx = self.inp["load1.x"] + self.inp["load2.x"]
        fy = self.inp["load1.y"] + self.inp["load2.y"] + self.par["engine.amplitude_N"] * math.sin(w * t)
        return [s[2], s[3], (fx - k * s[0] - c * s[2]) / m, (fy - k * s[1] - c * s[3]) / m]

    def do_step(self, current_time, step_size):
        n = max(1, math.ceil(step_size / 1e-6))  # RK4, sub-steps <= 1 us (mount period 4 ms)
        h = step_size / n
        s, t = self.state, current_time
        for _ in range(n):
            k1 = self._rate(t, s)
            k2 = self._rate(t + h / 2, [a + h / 2 * b for a, b in zip(s, k1)])
            k3 = self._rate(t + h / 2, [a + h / 2 * b for a, b in zip(s, k2)])
            k4 = self._rate(t + h, [a + h * b for a, b in zip(s, k3)])
            s = [a + h / 6 * (b1 + 2 * b2 + 2 * b3 + b4) for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4)]
            t += h
        self.state = s
        return True
'''

H, STOP = 1e-5, 20e-3  # 3 engine periods, 10 revolutions
MASS, F_MOUNT, ZETA = 4.0, 250.0, 0.05  # kg, Hz, 1
F_ENGINE, AMPLITUDE = 150.0, 10.0  # Hz, N
G = 9.81
BEARINGS = ("turbine", "compressor")
RECORD = ["turbine.force.y", "compressor.force.y", "turbine.housing_force.y", "compressor.housing_force.y",
          "rotor.compressor_nose.x", "rotor.compressor_nose.y"]


def _mounts(scale=1.0):
    """Block parameters: mass, stiffness and damping for the mount frequency and damping ratio, times scale."""
    m = MASS * scale
    k = m * (2 * math.pi * F_MOUNT) ** 2
    return {"mass_kg": m, "stiffness_N_per_m": k, "damping_Ns_per_m": 2 * ZETA * math.sqrt(k * m)}


@pytest.fixture(scope="module")
def engine_fmu(tmp_path_factory):
    d = tmp_path_factory.mktemp("engine")
    # a module name of its own: pythonfmu imports the slave module by name, and a name already imported
    # in this process (another test's FMU) would run that module's code
    script = d / f"engine_block_{uuid.uuid4().hex[:12]}.py"
    script.write_text(ENGINE_BLOCK)
    r = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", str(script), "-d", str(d)],
                       capture_output=True, text=True, cwd=d)
    assert r.returncode == 0, r.stdout + r.stderr
    return d / "EngineBlock.fmu"


def _system(fmus, engine_fmu=None, **engine):
    system = system_for_model(load_model("tc-ffrb"), fmus, H, "implicit", operation_values(30000, 30000, 1.0))
    if engine_fmu is not None:
        system.add_component("engine", engine_fmu, **engine)
        for i, b in enumerate(BEARINGS, 1):
            for q in ("x", "y", "vx", "vy"):
                system.connect(f"engine.housing.{q}", f"{b}.housing.{q}")
            for q in ("x", "y"):
                system.connect(f"{b}.housing_force.{q}", f"engine.load{i}.{q}")
    return system


def _weight(system):
    """Weight the engine block carries: the rotor's (the static loads it puts on the journals) and the rings'."""
    bearings = [system.components[b].start_values for b in BEARINGS]
    return -sum(s["init.load.y"] for s in bearings) + G * sum(s["ring.mass_kg"] for s in bearings)


def _run(system, record):
    with Master(system, inprocess=True) as m:
        kinds = {n: type(s) for n, s in m.slaves.items()}
        t, data = m.run(STOP, record)
    return t, dict(zip(record, data.T)), kinds


@pytest.fixture(scope="module")
def runs(fmus, engine_fmu):
    out = {"still": _run(_system(fmus), RECORD)}
    with_block = RECORD + ["engine.housing.y"]
    shake = {"engine.amplitude_N": AMPLITUDE, "engine.frequency_Hz": F_ENGINE}
    out["shaken"] = _run(_system(fmus, engine_fmu, **_mounts(), **shake), with_block)
    out["heavy"] = _run(_system(fmus, engine_fmu, **_mounts(1e4), **shake), with_block)
    resting = _system(fmus, engine_fmu, **_mounts(), **{"engine.amplitude_N": 0.0})
    y0 = -_weight(resting) / _mounts()["stiffness_N_per_m"]  # static deflection under the turbocharger
    resting.components["engine"].start_values["init.y_m"] = y0
    out["resting"] = _run(resting, with_block) + (y0,)
    return out


def _amplitude(t, y, f):
    """Amplitude of the component of y at frequency f (Hann window: leakage from the 500 Hz unbalance
    response and the oil whirl stays small)."""
    w = np.hanning(len(t))
    return 2 * abs(np.sum(w * (y - y.mean()) * np.exp(-2j * np.pi * f * t))) / w.sum()


def test_housing_motion_puts_the_engine_frequency_into_the_bearing_forces(runs):
    t, shaken, kinds = runs["shaken"]
    _, still, _ = runs["still"]
    # the master ran our FMUs in process and the third-party block through FMI
    assert kinds["engine"] is FmuSlave and kinds["turbine"] is InprocSlave
    for b in BEARINGS:
        a_shaken = _amplitude(t, shaken[f"{b}.force.y"], F_ENGINE)
        a_still = _amplitude(t, still[f"{b}.force.y"], F_ENGINE)
        # the lightly loaded compressor ring whirls in its fed films on the still housing too, with content
        # near the engine frequency (measured 3.1x after the heat paths; 46x before)
        assert a_shaken > (10 if b == "turbine" else 2) * a_still, (b, a_shaken, a_still)
        assert a_shaken > 0.1  # N; the bearings carry 2.1 and 0.06 N static
    # the block moves as its mounts predict (the bearing forces on it add a little: measured 1.69 um)
    k = _mounts()["stiffness_N_per_m"]
    r = F_ENGINE / F_MOUNT
    expected = AMPLITUDE / k / abs(1 - r * r + 2j * ZETA * r)
    assert _amplitude(t, shaken["engine.housing.y"], F_ENGINE) == pytest.approx(expected, rel=0.2)


def test_engine_block_carries_the_turbocharger(fmus, runs):
    """Newton's third law through the coupling: started at its static deflection under the weight the
    bearings hand on, the block stays there (a reversed or lost housing force would move it by
    about twice the deflection), and the housing forces add up to that weight."""
    t, resting, _, y0 = runs["resting"]
    _, still, _ = runs["still"]
    system = _system(fmus)
    weight = _weight(system)
    total = resting["turbine.housing_force.y"] + resting["compressor.housing_force.y"]
    assert np.mean(total) == pytest.approx(-weight, rel=0.02)  # measured 0.2 %
    assert np.mean(resting["engine.housing.y"]) == pytest.approx(y0, rel=0.1)  # measured 1.3 %
    still_total = still["turbine.housing_force.y"] + still["compressor.housing_force.y"]
    assert np.mean(still_total) == pytest.approx(-weight, rel=0.02)


def test_a_heavy_stiff_block_tends_to_the_still_housing(runs):
    """10^4 times the mass and stiffness (same mount frequency, same engine force): the block moves 10^4
    times less and the run approaches the one on a still housing. This also shows that adding the
    third-party component leaves the rotor-bearing coupling as it was: another order of the links (the
    block closes a loop with the bearings) would change it by far more (jacobi instead of implicit
    coupling: 0.07-0.45 here)."""
    _, still, _ = runs["still"]
    _, heavy, _ = runs["heavy"]
    _, shaken, _ = runs["shaken"]

    def deviation(run):
        return max(np.max(np.abs(run[n] - still[n])) / np.max(np.abs(still[n])) for n in RECORD)
    # measured 1.3e-2 (1.1e-4 until 18 ms; then the compressor ring passes within outer eps 0.005 of its
    # film's centre, where the film force's direction is ill-conditioned, and its force differs by 2.5 mN
    # of 0.34 N; without the thrust bearing's friction torque on the shaft the run missed that: 1.8e-4)
    assert deviation(heavy) < 0.03
    assert deviation(shaken) > 0.1  # measured 1.7
    assert np.max(np.abs(heavy["engine.housing.y"])) < 1e-3 * np.max(np.abs(shaken["engine.housing.y"]))
