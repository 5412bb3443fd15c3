"""The master's own bookkeeping: communication points t0 + k·h, and a state that includes them."""

from __future__ import annotations


import numpy as np
import pytest

pytest.importorskip("fmpy")

from turbobearing.cosim.master import Master  # noqa: E402
from turbobearing.cosim.model_system import system_for_model  # noqa: E402
from turbobearing.cosim.run import operation_values  # noqa: E402
from turbobearing.model.loader import load_model  # noqa: E402

H = 1e-5
RECORD = ["rotor.compressor_nose.x", "turbine.ring.speed"]


@pytest.fixture(scope="module")
def system(fmus):
    return system_for_model(load_model("tc-ffrb"), fmus, H, "jacobi", operation_values(30000, 30000, 1.0))


def test_communication_points_are_counted_not_summed(system):
    with Master(system, inprocess=True) as m:
        t, _ = m.run(100 * H, RECORD)
    # a running sum of 1e-5 is off by rounding after a few steps (np.cumsum shows it); t0 + k*h is not
    assert np.array_equal(t, np.arange(101) * H)
    assert not np.array_equal(np.concatenate([[0.0], np.cumsum(np.full(100, H))]), t)


def test_state_rollback_restores_time_and_run(system):
    with Master(system, inprocess=True) as m:
        m.run(20 * H)
        saved = m.get_state()
        a = m.run(40 * H, RECORD)
        m.set_state(saved)
        assert m.time == 20 * H
        b = m.run(40 * H, RECORD)
        m.free_state(saved)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.allclose(a[1][0], a[1][-1])  # the steps did something


def test_a_loop_of_declared_feedthrough_is_an_algebraic_loop(system):
    """The master cuts a feedthrough loop only before an FMU that declares no dependencies (see the
    powertrain test); our bearings declare theirs, so bearing -> bearing -> bearing is refused."""
    from turbobearing.cosim.slaves import CosimError
    from turbobearing.cosim.system import System

    loop = System(step=H, method="jacobi")
    for b in ("turbine", "compressor"):
        loop.add_component(b, system.components[b].source, **system.components[b].start_values)
    loop.connect("turbine.force.x", "compressor.journal.x")
    loop.connect("compressor.force.x", "turbine.journal.x")
    with pytest.raises(CosimError, match="algebraic loop between feedthrough components turbine, compressor"):
        Master(loop, inprocess=True)


def test_rotor_outputs_follow_its_parameters_in_initialisation_mode():
    """A host may read the rotor's outputs in initialisation mode and hand them to the bearings (libcosim
    does): they must already be those of the parameters set, not the start values of the model file."""
    from turbobearing.cosim.rotor import RotorComponent

    model = load_model("tc-ffrb")
    c = RotorComponent(model.source)
    speed = c.vr("shaft.speed")
    default = c.get([speed])[0]
    c.set([c.vr("operation.from_rpm")], [30000.0])
    c.enter_init()
    in_init = c.get([speed])[0]
    c.initialize(0.0)
    after = c.get([speed])[0]
    assert abs(default - model.operation.speed_start) < 1e-9 * default
    assert abs(in_init - 30000 * np.pi / 30) < 1e-9 * in_init
    assert in_init == after


def test_a_wiring_error_closes_the_fmus_already_loaded(monkeypatch, fmus):
    from turbobearing.cosim import master as M
    from turbobearing.cosim.slaves import CosimError

    closed = []
    orig = M.FmuSlave.close
    monkeypatch.setattr(M.FmuSlave, "close", lambda self: (closed.append(self.name), orig(self)))
    system = system_for_model(load_model("tc-ffrb"), fmus, H, "jacobi")
    system.connect("rotor.shaft.speed", "turbine.no.such.input")
    with pytest.raises(CosimError, match="no.such.input"):
        Master(system)
    assert sorted(closed) == ["compressor", "rotor", "thrust", "turbine"]
