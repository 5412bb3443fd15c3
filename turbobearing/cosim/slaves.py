"""The master's view of one component: an FMU through FMPy, or the same component in process.

Both offer ``vr(name)``, ``reader(vrs)``/``writer(vrs)`` (pre-built closures moving a float64 buffer),
``do_step``, ``get_state``/``set_state``/``free_state``, ``feedthrough`` (names of outputs that
depend directly on inputs, from the modelDescription's ModelStructure) and ``declares_feedthrough``
(False if some output gives no dependencies: FMI then means "may depend on every input", the default of
FMU generators such as pythonfmu, which need not be true).
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import shutil
import zipfile
from pathlib import Path

import numpy as np

from turbobearing.cosim.component import selector
from turbobearing.cosim.pythonfmu_exit import guard_pythonfmu_exit
from turbobearing.errors import TurbobearingError

STATUS = ["ok", "warning", "discard", "error", "fatal", "pending"]


class CosimError(TurbobearingError):
    """A component failed; the message names the component, the time and the component's own log."""


def _unzip_root() -> Path:
    env = os.environ.get("TURBOBEARING_FMU_UNZIP")
    if env:
        return Path(env)
    from turbobearing._numba_cache import cache_root
    return cache_root() / "unzipped"


def extract_once(fmu) -> Path:
    """Extract ``fmu`` into <cache>/unzipped/<name>-<sha256[:16]>/ unless it is there already."""
    fmu = Path(fmu)
    digest = hashlib.sha256(fmu.read_bytes()).hexdigest()[:16]
    target = _unzip_root() / f"{fmu.stem}-{digest}"
    if not (target / ".complete").exists():
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(f"{target}.tmp{os.getpid()}")
        shutil.rmtree(tmp, ignore_errors=True)
        with zipfile.ZipFile(fmu) as z:
            z.extractall(tmp)
        (tmp / ".complete").touch()
        try:
            os.replace(tmp, target)
        except OSError:  # a concurrent extraction won
            shutil.rmtree(tmp, ignore_errors=True)
    return target


def feedthrough_outputs(md) -> set[str]:
    """Names of the outputs of FMPy model description ``md`` that depend directly on inputs."""
    out = set()
    for u in md.outputs:
        if u.dependencies is None or len(u.dependencies) > 0:  # None: depends on everything
            out.add(u.variable.name)
    return out


class FmuSlave:
    """An FMI 2.0 co-simulation FMU through FMPy, with its log collected (loggingOn=True: pythonfmu 0.7
    forwards no message at all otherwise)."""

    def __init__(self, name, fmu, logging=True):
        from fmpy import read_model_description
        from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, defaultCallbacks

        self.name = name
        self.fmu = str(fmu)
        self.md = read_model_description(self.fmu)
        if self.md.coSimulation is None:
            raise CosimError(f"{name}: {fmu} has no co-simulation interface")
        self.unzipdir = extract_once(self.fmu)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.feedthrough = feedthrough_outputs(self.md)
        self.declares_feedthrough = all(u.dependencies is not None for u in self.md.outputs)
        self.messages: list[tuple[str, str]] = []
        self._cb = fmi2CallbackFunctions()
        self._cb.logger = fmi2CallbackLoggerTYPE(self._log)
        self._cb.allocateMemory = defaultCallbacks.allocateMemory
        self._cb.freeMemory = defaultCallbacks.freeMemory
        self.f = FMU2Slave(guid=self.md.guid, unzipDirectory=str(self.unzipdir),
                           modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.f.instantiate(callbacks=self._cb, loggingOn=logging)
        # any pythonfmu FMU (ours guard themselves; third-party ones do not) would risk pythonfmu 0.7's
        # crash at the exit of this process
        guard_pythonfmu_exit(self.f.dll._name)
        self.fatal = False
        self.time = 0.0
        # the per-step calls go to the library's functions directly (FMPy sets their argtypes; its
        # wrapper methods add a lookup, a logger test and an exception per call: ~1 us each, 11 calls a step)
        self._do_step = self.f.dll.fmi2DoStep
        self._comp = self.f.component

    def _log(self, env, instance, status, category, message):
        self.messages.append((STATUS[status] if 0 <= status < 6 else str(status),
                              (message or b"").decode(errors="replace")))

    def vr(self, name):
        try:
            return self.vars[name].valueReference
        except KeyError:
            raise CosimError(f"{self.name}: no variable {name!r}") from None

    def type_of(self, name):
        return self.vars[name].type

    def last_errors(self, n=5):
        bad = [m for m in self.messages if m[0] not in ("ok", "warning")] or self.messages
        return "\n".join(f"  [{s}] {msg}" for s, msg in bad[-n:])

    def call(self, what, fn, *args):
        from fmpy.fmi1 import FMICallException
        try:
            return fn(*args)
        except FMICallException as e:
            status = e.status
        self._failed(what, status)

    def set_start(self, values: dict):
        reals = {k: v for k, v in values.items() if self.type_of(k) == "Real"}
        ints = {k: v for k, v in values.items() if self.type_of(k) == "Integer"}
        if reals:
            self.call("setReal", self.f.setReal, [self.vr(k) for k in reals], [float(v) for v in reals.values()])
        if ints:
            self.call("setInteger", self.f.setInteger, [self.vr(k) for k in ints], [int(v) for v in ints.values()])

    def setup(self, t0, stop):
        self.time = t0
        self.call("setupExperiment", self.f.setupExperiment, None, t0, stop)

    def enter_init(self):
        self.call("enterInitializationMode", self.f.enterInitializationMode)

    def exit_init(self):
        self.call("exitInitializationMode", self.f.exitInitializationMode)

    def reader(self, vrs, buf):
        return self._transfer(self.f.dll.fmi2GetReal, "getReal", vrs, buf)

    def writer(self, vrs, buf):
        return self._transfer(self.f.dll.fmi2SetReal, "setReal", vrs, buf)

    def _transfer(self, fn, what, vrs, buf):
        """A closure moving the values of ``vrs`` between the FMU and ``buf`` (pre-built ctypes arguments,
        the library's function called directly)."""
        from fmpy.fmi2 import fmi2ValueReference
        n = len(vrs)
        arr = (fmi2ValueReference * n)(*vrs)
        ptr = buf.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
        comp = self.f.component

        def move():
            status = fn(comp, arr, n, ptr)
            if status > 1:  # above fmi2Warning
                self._failed(what, status)
        return move

    def _failed(self, what, status):
        if status >= 4:
            self.fatal = True
        name = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        raise CosimError(f"{self.name}: {what} returned {name} at t={self.time:.9g}\n{self.last_errors()}")

    def do_step(self, t, h):
        self.time = t
        status = self._do_step(self._comp, t, h, 1)
        if status > 1:
            self._failed("doStep", status)

    def get_state(self):
        return self.call("getFMUstate", self.f.getFMUstate)

    def set_state(self, s):
        self.call("setFMUstate", self.f.setFMUstate, s)

    def free_state(self, s):
        self.f.freeFMUstate(s)

    def close(self):
        if self.fatal:
            # pythonfmu 0.7 already DECREFed the instance's Python objects when it went fatal;
            # fmi2FreeInstance would do it again (heap corruption): leak the instance instead
            return
        try:
            self.f.terminate()
        except Exception:
            pass
        try:
            self.f.fmi2FreeInstance(self.f.component)
        except Exception:
            pass
        self.f.freeLibrary()


def component_classes() -> dict:
    """FMU class name -> the component it exposes (bearings from ``bearing.BEARING_COMPONENTS``)."""
    from turbobearing.cosim.bearing import BEARING_COMPONENTS
    from turbobearing.cosim.rotor import RotorComponent
    from turbobearing.cosim.turbocharger import TurbochargerComponent

    return {**{c.fmu_name: c for c in BEARING_COMPONENTS.values()}, "BeamRotor": RotorComponent,
            "TurbochargerSystem": TurbochargerComponent}


def _identity(fmu) -> dict | None:
    """resources/turbobearing.json of one of our FMUs (which FMU class, model, code), else None."""
    import json
    try:
        with zipfile.ZipFile(fmu) as z:
            names = z.namelist()
            if "resources/turbobearing.json" not in names or "resources/model.toml" not in names:
                return None
            return json.loads(z.read("resources/turbobearing.json"))
    except (OSError, zipfile.BadZipFile, ValueError):
        return None


def has_component(fmu) -> bool:
    """True if ``fmu`` is one of turbobearing's FMUs, whose component the in-process mode runs without FMI."""
    ident = _identity(fmu)
    return ident is not None and ident.get("fmu") in component_classes()


def component_for_fmu(fmu):
    """The in-process component of one of our FMUs: its class from resources/turbobearing.json, its model
    file from the FMU's resources."""
    classes = component_classes()
    ident = _identity(fmu)
    if ident is None or ident.get("fmu") not in classes:
        raise CosimError(f"{fmu}: in-process mode knows only turbobearing FMUs ({', '.join(classes)})")
    with zipfile.ZipFile(fmu) as z:
        text = z.read("resources/model.toml").decode("utf-8")
    return classes[ident["fmu"]](text)


class InprocSlave:
    """A turbobearing component called directly (no FMI): the in-process mode of the master."""

    def __init__(self, name, fmu=None, component=None):
        self.name = name
        self.c = component if component is not None else component_for_fmu(fmu)
        self.feedthrough = {v.name for v in self.c.vars if v.causality == "output" and v.depends_on}
        self.declares_feedthrough = True
        self.fatal = False
        self.time = 0.0
        self.messages = []

    def vr(self, name):
        try:
            return self.c.index[name]
        except KeyError:
            raise CosimError(f"{self.name}: no variable {name!r}") from None

    def type_of(self, name):
        return self.c.vars[self.c.index[name]].type

    def _guard(self, what, fn, *args):
        try:
            return fn(*args)
        except TurbobearingError as e:
            raise CosimError(f"{self.name}: {what} failed at t={self.time:.9g}\n  [error] {type(e).__name__}: {e}") from None

    def set_start(self, values):
        self.c.set([self.vr(k) for k in values], [float(v) for v in values.values()])

    def setup(self, t0, stop):
        self.time = t0
        self.c.time = t0

    def enter_init(self):
        self.c.enter_init()

    def exit_init(self):
        self._guard("exitInitializationMode", self.c.initialize, self.c.time)

    def reader(self, vrs, buf):
        c = self.c
        vrs = np.asarray(vrs, dtype=np.int64)
        groups = c.groups_of(vrs)
        sel = selector(vrs)

        def read():
            buf[:] = c.read(sel, groups)
        return read

    def writer(self, vrs, buf):
        c = self.c
        acc = c.access(vrs)
        if acc.first_output >= 0:
            raise CosimError(f"{self.name}: {c.vars[acc.first_output].name} is an output: it cannot be connected as an input")
        return lambda: c.write(acc.sel, buf, acc.any_input)

    def do_step(self, t, h):
        self.time = t
        self._guard("doStep", self.c.step, t, h)

    def get_state(self):
        return self.c.get_state()

    def set_state(self, s):
        self.c.set_state(s)

    def free_state(self, s):
        pass

    def close(self):
        pass
