"""Shared fixtures: the FMUs of the current code (``fmus``), built once per code version.

The FMUs are built into a temporary folder named by the code tag, so every test file and every later
test run of the same code use them; numba's cache and the FMUs' stable package copy live in the
turbobearing cache (``TURBOBEARING_CACHE`` or ``~/.cache/turbobearing``), so a second run compiles nothing.
"""

from __future__ import annotations

import functools
import math
import tempfile
from pathlib import Path

import pytest

try:
    import fcntl
except ImportError:  # Windows: no lock, at worst two workers build the same FMUs
    fcntl = None

REPO = Path(__file__).resolve().parents[1]


def _built_fmus(model="tc-ffrb") -> Path:
    from turbobearing.fmu import build
    from turbobearing.model.loader import load_model

    suffix = "" if model == "tc-ffrb" else f"-{model}"
    dest = Path(tempfile.gettempdir()) / f"turbobearing-test-fmus-{build.code_tag()}{suffix}"
    names = build.fmus_for(load_model(model))
    # pytest-xdist workers share the folder: the first builds while the others wait on the lock, then find
    # the FMUs there (a build writes each FMU atomically, so an unlocked race would only build twice).
    with open(f"{dest}.lock", "w") as lock:
        if fcntl is not None:
            fcntl.flock(lock, fcntl.LOCK_EX)
        if not all((dest / f"{n}.fmu").is_file() for n in names):
            build.build_all(dest, model=model, check=False)
    return dest


@functools.lru_cache(maxsize=None)
def _steady_journal(model="tc-ffrb", index=0, rpm=20000.0) -> tuple[float, float]:
    """Where a bearing FMU's steady start puts the journal of bearing ``index`` at ``rpm`` (the library's
    start state under the rotor's static load, what the FMU starts from): tests place journals relative to
    it, not at fixed points (a fed full outer film carries the load sideways: tc-ffrb's turbine ring starts
    24 µm off centre at 20 krpm, beyond the 15 µm inner clearance from the housing centre)."""
    from turbobearing.bearings.factory import build_bearings
    from turbobearing.model.loader import load_model
    from turbobearing.system.assembly import AssembledSystem

    m = load_model(model)
    load = AssembledSystem(m, n_modes=None).static_loads()[index]
    journal = build_bearings(m)[index].start_state(load, rpm * math.pi / 30)[1]
    return float(journal[0]), float(journal[1])


@pytest.fixture(scope="session")
def ffrb_reference():
    """The co-simulation tests' monolithic reference: tc-ffrb without its axial kinds (the decomposed system
    has none yet) at a constant 20 krpm for 20 ms, rosw at rtol 1e-6, sampled at 200 kHz; returns
    (rpm, duration, record)."""
    import dataclasses

    from turbobearing.model.loader import load_model
    from turbobearing.system.assembly import AssembledSystem
    from turbobearing.system.simulate import simulate

    rpm, duration = 20000.0, 0.02
    model = load_model("tc-ffrb")
    w = rpm * math.pi / 30
    prof = dataclasses.replace(model.operation, speed_start=w, speed_end=w, duration=1.0)
    return rpm, duration, simulate(AssembledSystem(model.without_axial(), prof), duration, rtol=1e-6, sample_rate=200e3)


@pytest.fixture(scope="session")
def steady_journal():
    """``steady_journal(model="tc-ffrb", index=0, rpm=20000.0)`` -> (x, y) of that bearing's journal at
    its FMU's steady start."""
    return _steady_journal


@pytest.fixture(scope="session")
def fmus() -> Path:
    """Folder with the FMUs (BeamRotor, FloatingRingBearing, TurbochargerSystem) of the tc-ffrb model."""
    pytest.importorskip("pythonfmu")
    pytest.importorskip("fmpy")
    return _built_fmus()


@pytest.fixture(scope="session")
def fmus_tc_ball() -> Path:
    """Folder with the FMUs (BeamRotor, BallBearingSFD, TurbochargerSystem) of the tc-ball model."""
    pytest.importorskip("pythonfmu")
    pytest.importorskip("fmpy")
    return _built_fmus("tc-ball")


class Fmi2Instance:
    """One FMU instance through FMPy's raw FMI functions: every call returns its fmi2Status (FMPy's
    wrappers raise above Warning and lose the values), log messages collected (loggingOn=False: errors
    must reach the host all the same)."""

    def __init__(self, path, name="x"):
        import fmpy
        from fmpy.fmi2 import FMU2Slave, defaultCallbacks, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

        self.md = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages: list[tuple[int, str]] = []
        self.f = FMU2Slave(guid=self.md.guid, unzipDirectory=fmpy.extract(str(path)),
                           modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self._cb = fmi2CallbackFunctions()
        self._cb.logger = fmi2CallbackLoggerTYPE(lambda e, i, s, c, m: self.messages.append((s, m.decode())))
        self._cb.allocateMemory = defaultCallbacks.allocateMemory
        self._cb.freeMemory = defaultCallbacks.freeMemory
        self.f.instantiate(callbacks=self._cb, loggingOn=False)
        self.dll, self.c = self.f.dll, self.f.component

    def last(self) -> str:
        return self.messages[-1][1] if self.messages else ""

    def _vrs(self, names):
        import ctypes
        vrs = [self.vr[n] if isinstance(n, str) else n for n in names]
        return (ctypes.c_uint * len(vrs))(*vrs), len(vrs)

    def set(self, values: dict) -> int:
        import ctypes
        arr, n = self._vrs(values)
        return self.dll.fmi2SetReal(self.c, arr, n, (ctypes.c_double * n)(*[float(v) for v in values.values()]))

    def get(self, names) -> tuple[int, list[float]]:
        import ctypes
        arr, n = self._vrs(names)
        out = (ctypes.c_double * n)()
        return self.dll.fmi2GetReal(self.c, arr, n, out), list(out)

    def step(self, t, h) -> int:
        return self.dll.fmi2DoStep(self.c, float(t), float(h), 1)

    def set_integer(self, values: dict) -> int:
        import ctypes
        arr, n = self._vrs(values)
        return self.dll.fmi2SetInteger(self.c, arr, n, (ctypes.c_int * n)(*[int(v) for v in values.values()]))

    def init(self, params: dict | None = None) -> int:
        """Initialise with ``params`` set in initialisation mode (Integer parameters by fmi2SetInteger)."""
        self.dll.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0)
        self.dll.fmi2EnterInitializationMode(self.c)
        if params:
            types = {v.name: v.type for v in self.md.modelVariables}
            ints = {k: v for k, v in params.items() if types.get(k) == "Integer"}
            reals = {k: v for k, v in params.items() if k not in ints}
            assert not reals or self.set(reals) == 0
            assert not ints or self.set_integer(ints) == 0
        return self.dll.fmi2ExitInitializationMode(self.c)

    def free(self):
        self.dll.fmi2Terminate(self.c)
        self.dll.fmi2FreeInstance(self.c)
        self.f.freeLibrary()


@pytest.fixture(scope="session")
def fmi2_instance():
    """The Fmi2Instance class (a factory: ``fmi2_instance(path, name)``)."""
    return Fmi2Instance


@pytest.fixture(scope="session")
def console_script() -> Path:
    """The installed ``turbobearing`` command (what ``pip install .`` puts beside the interpreter), to be
    run from outside the checkout: the tests of the README's commands use it, not ``python -m``."""
    import shutil
    import sys

    exe = Path(sys.executable).parent / "turbobearing"
    if not exe.is_file():
        found = shutil.which("turbobearing")
        if found is None:
            pytest.skip("turbobearing is not installed (pip install .)")
        exe = Path(found)
    return exe


def _exact_hertz(load, rx, ry, e_eff):
    """Hertz's solution with the complete elliptic integrals: eccentricity e from
    Ry/Rx = (E(e)/(1 − e²) − K(e)) / (K(e) − E(e)) (Ry ≥ Rx), then the same closed forms with E(e), K(e)."""
    from scipy.optimize import brentq
    from scipy.special import ellipe, ellipk

    ratio = ry / rx

    def f(m):  # m = e²
        return (ellipe(m) / (1.0 - m) - ellipk(m)) / (ellipk(m) - ellipe(m)) - ratio

    m = brentq(f, 1e-12, 1.0 - 1e-15, xtol=1e-15)
    k = 1.0 / math.sqrt(1.0 - m)
    big_e, big_k = ellipe(m), ellipk(m)
    r = 1.0 / (1.0 / rx + 1.0 / ry)
    a = (6.0 * k * k * big_e * load * r / (math.pi * e_eff)) ** (1 / 3)
    b = (6.0 * big_e * load * r / (math.pi * k * e_eff)) ** (1 / 3)
    delta = big_k * (9.0 / (2.0 * big_e * r) * (load / (math.pi * k * e_eff)) ** 2) ** (1 / 3)
    return k, a, b, delta, 3.0 * load / (2.0 * math.pi * a * b)


@pytest.fixture(scope="session")
def exact_hertz():
    """Hertz's point contact with the complete elliptic integrals (the reference for the Hamrock–Brewe
    fits): ``exact_hertz(load, rx, ry, e_eff)`` → (k, a, b, δ, p_max), E' Hamrock's effective modulus."""
    return _exact_hertz
