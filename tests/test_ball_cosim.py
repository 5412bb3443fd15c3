"""The ball bearing as an FMU (BallBearingSFD.fmu) and tc-ball co-simulated against its monolithic run.

References: the monolithic model (rosw, rtol 1e-6) on the same constant-speed run, through the rotor and
bearing FMUs (interface coupling, the master's default; the rotor's axial coordinate coupled to the ball
bearings' z inputs) and through the whole-system FMU."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pythonfmu")
fmpy = pytest.importorskip("fmpy")

from turbobearing.cosim.run import cosimulate, operation_values  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402
from turbobearing.speed_profile import SpeedProfile  # noqa: E402
from turbobearing.system.assembly import AssembledSystem  # noqa: E402
from turbobearing.system.simulate import simulate  # noqa: E402

RPM, T = 30000.0, 0.006
NOSE = "outputs/compressor_nose/x"
HERTZ = "bearings/compressor/inner.p_max"


def _monolithic(model):
    return simulate(AssembledSystem(model, SpeedProfile.constant(RPM * math.pi / 30, 1.0)), T, rtol=1e-6,
                    sample_rate=200e3, progress=None)


@pytest.fixture(scope="module")
def setup(fmus_tc_ball):
    model = load_model("tc-ball")
    return model, fmus_tc_ball, _monolithic(model)


def _err(rec, ref, ch, after=0.002):
    sel = rec.time > after
    r = np.interp(rec.time[sel], ref.time, ref[ch])
    return float(np.max(np.abs(rec[ch][sel] - r)) / np.max(np.abs(r)))


def test_ball_bearing_fmu_validates_and_lists_its_variables(setup):
    from fmpy.validation import validate_fmu

    _, fmus, _ = setup
    f = fmus / "BallBearingSFD.fmu"
    assert validate_fmu(str(f)) == []
    names = {v.name for v in fmpy.read_model_description(str(f)).modelVariables}
    for n in ("journal.x", "shaft.speed", "force.x", "force_mean.y", "stiffness.xx", "inner.p_max", "outer.h_min",
              "inner.srr", "damper.eps", "axial.force", "balls.diameter_mm", "damper.clearance_um", "init.load.y"):
        assert n in names, n


def test_cosim_matches_monolithic(setup):
    model, fmus, ref = setup
    rec = cosimulate(model, fmus, T, 5e-6, "interface", operation_values(RPM, RPM, 1.0), inprocess=True)
    assert [ch for ch, _ in rec.channels] == [ch for ch, _ in ref.channels]  # the monolithic layout
    assert _err(rec, ref, NOSE) < 0.02
    assert _err(rec, ref, HERTZ) < 0.02


def test_whole_system_fmu_matches_monolithic(setup):
    model, fmus, ref = setup
    rec = cosimulate(model, fmus, T, 1e-4, operation=operation_values(RPM, RPM, 1.0), whole=True)
    assert _err(rec, ref, NOSE) < 0.01
    assert _err(rec, ref, HERTZ) < 0.01
