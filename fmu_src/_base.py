"""Shared base of every turbobearing FMU slave: a ``turbobearing.cosim`` component behind FMI 2.0.

A thin slave class names the component it exposes (``make_component``); this base registers the
component's variables with pythonfmu and forwards the FMI calls:

* the model file is the resource ``model.toml``; parameter start values come from the model built from it;
* ``get_real``/``set_real`` (and Integer) go straight to the component's value array (pythonfmu's
  default does an isinstance check and a getter call per value reference); they must return lists;
* ``to_xml`` adds what pythonfmu 0.7 does not write: units (UnitDefinitions with SI base units, factors
  and offsets), output dependencies (direct feedthrough) in ModelStructure;
* the FMU state is the component's state (deep copies; JSON for serialisation): exact rollback;
* errors: every callback pythonfmu calls is wrapped by ``fmi_callback`` (the Reference FMUs'
  BEGIN_FUNCTION/END_FUNCTION): nothing raises out of it. In pythonfmu 0.7 an exception returns fmi2Fatal
  after releasing the instance's Python objects, and the host crashes at a later call. A failure is one
  log line naming the variable and the value, and a status: Discard for a step the inputs make
  impossible (``CosimInputError`` or any ``TurbobearingError`` in ``do_step``), Error for everything
  else (calling-rule breaches ``CosimUsageError``, a failed initialisation, internal errors, with the
  traceback). pythonfmu itself can return neither from most calls: the FMU's C front
  (``turbobearing/fmu/fmi2_front.c``, the binary the host loads) takes the status from
  ``_report`` while the call runs and logs the message. Getters that fail return the last good
  values; a failed ``__init__`` makes fmi2Instantiate return NULL.
"""

from __future__ import annotations

import ctypes
import functools
import traceback
from pathlib import Path

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from pythonfmu.enums import Fmi2Initial, Fmi2Status

from turbobearing.cosim.component import CosimUsageError
from turbobearing.cosim.modelparams import UNITS
from turbobearing.cosim.pythonfmu_exit import guard_pythonfmu_exit
from turbobearing.errors import TurbobearingError

_STATUS = {Fmi2Status.discard: 2, Fmi2Status.error: 3}


def _binary(resources, model_identifier) -> Path | None:
    return Path(resources).parent / "binaries" / "linux64" / f"{model_identifier}.so" if resources else None


_FRONTS: dict[str, object] = {}


def _front_report(resources, model_identifier):
    """``turbobearing_report(status, message)`` of the FMU's C front, or None (pythonfmu's own binary:
    an FMU built without a C compiler, or not on Linux). Per binary file: a host that unpacks an FMU
    once per instance loads one front per instance."""
    path = _binary(resources, model_identifier)
    if path is None:
        return None
    key = str(path)
    if key not in _FRONTS:
        fn = None
        if path.is_file():
            try:
                fn = ctypes.CDLL(key).turbobearing_report  # the handle of the library the host loaded
                fn.argtypes = (ctypes.c_int, ctypes.c_char_p)
                fn.restype = None
            except (OSError, AttributeError):
                fn = None
        _FRONTS[key] = fn
    return _FRONTS[key]


def _send(front, status: Fmi2Status, message: str) -> None:
    front(_STATUS.get(status, 3), message.replace("%", " percent").encode("utf-8", "replace"))


def read_model_source(resources) -> str:
    """The embedded model file (resources/model.toml)."""
    if resources:
        f = Path(resources) / "model.toml"
        if f.is_file():
            return f.read_text(encoding="utf-8")
    raise TurbobearingError(f"the FMU has no resources/model.toml (resources = {resources!r})")


def _failure(what: str, e: BaseException, step: bool) -> tuple[Fmi2Status, str]:
    """Status and message of an exception caught in callback ``what``."""
    if isinstance(e, CosimUsageError) or (isinstance(e, TurbobearingError) and not step):
        return Fmi2Status.error, f"{what}: {e}"
    if isinstance(e, TurbobearingError):  # the step cannot be made with these inputs: the host may retry
        return Fmi2Status.discard, f"{what}: {type(e).__name__}: {e}"
    return Fmi2Status.error, f"{what}: internal error {type(e).__name__}: {e}\n{traceback.format_exc()}"


def fmi_callback(fmi_name: str, on_failure):
    """Decorator of a pythonfmu callback: no exception leaves it (module docstring). ``on_failure(self,
    *args)`` gives the return value after a failure (pythonfmu reads it: getters must return lists of the
    requested length)."""
    def deco(fn):
        @functools.wraps(fn)
        def wrapper(self, *args):
            try:
                if self._broken is not None:
                    raise CosimUsageError(f"the instance could not be created: {self._broken}")
                return fn(self, *args)
            except BaseException as e:  # noqa: BLE001 - nothing may reach pythonfmu
                what = fmi_name if fmi_name != "fmi2DoStep" else f"fmi2DoStep(t = {args[0]:.9g} s, h = {args[1]:.6g} s)"
                status, msg = _failure(what, e, fmi_name == "fmi2DoStep")
                self._report(status, msg)
                try:
                    return on_failure(self, *args)
                except BaseException:  # noqa: BLE001
                    return None
        return wrapper
    return deco


def _last_values(self, vrs):
    """After a failed getter: the values as they are (no refresh), NaN for an unknown value reference."""
    c = self.component
    n = 0 if c is None else len(c.vars)
    return [float(c.v[vr]) if 0 <= vr < n else float("nan") for vr in vrs]


def _last_integers(self, vrs):
    return [int(x) if np.isfinite(x) else 0 for x in _last_values(self, vrs)]


def _nothing(self, *args):
    return None


class TbSlave(Fmi2Slave):
    """Base of the turbobearing slaves; a subclass sets ``description`` and ``make_component``."""

    author = "turbobearing developers"
    license = "MIT"
    version = "0.1.0"

    def make_component(self, model_source: str):
        raise NotImplementedError

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._broken = None
        self._init_error = None
        self.component = None
        self._front = _front_report(self.resources, self.modelName)
        if self._front is not None:
            # pythonfmu calls the state (de)serialisation on the class: it reports to every front of the
            # class (a front not in a call ignores it: each call starts with a clean status)
            fronts = type(self).__dict__.get("_class_fronts")
            if fronts is None:
                fronts = type(self)._class_fronts = []
            if self._front not in fronts:
                fronts.append(self._front)
        try:
            self._declare()
        except BaseException as e:  # noqa: BLE001 - nothing may reach pythonfmu
            status, msg = _failure("fmi2Instantiate", e, False)
            self._broken = msg
            self._report(status, msg)

    def _declare(self):
        self.component = self.make_component(read_model_source(self.resources))
        c = self.component
        for i, var in enumerate(c.vars):
            if var.causality == "parameter":
                kw = dict(causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed, initial=Fmi2Initial.exact)
            elif var.causality == "input":
                kw = dict(causality=Fmi2Causality.input, variability=Fmi2Variability.continuous)
            else:
                kw = dict(causality=Fmi2Causality.output, variability=Fmi2Variability.continuous, initial=Fmi2Initial.exact)
            cls = Integer if var.type == "Integer" else Real
            conv = int if var.type == "Integer" else float
            sv = cls(var.name, description=var.description or None,
                     getter=lambda i=i, conv=conv: conv(c.v[i]), setter=lambda x, i=i: c.set((i,), (x,)), **kw)
            self.register_variable(sv, nested=False)
            assert sv.value_reference == i
        if self.resources:
            guard_pythonfmu_exit(_binary(self.resources, self.modelName))

    def _report(self, status: Fmi2Status, message: str) -> None:
        """The status the current FMI call must return, with its message (one log line)."""
        if self._front is not None:
            _send(self._front, status, message)
        else:
            self.log(message, status)

    # ---------------------------------------------------------------- values (fast paths; lists!)
    @fmi_callback("fmi2GetReal", _last_values)
    def get_real(self, vrs):
        return self.component.get(vrs, "Real")

    @fmi_callback("fmi2SetReal", _nothing)
    def set_real(self, vrs, values):
        self.component.set(vrs, values, "Real")

    @fmi_callback("fmi2GetInteger", _last_integers)
    def get_integer(self, vrs):
        return [int(x) for x in self.component.get(vrs, "Integer")]

    @fmi_callback("fmi2SetInteger", _nothing)
    def set_integer(self, vrs, values):
        self.component.set(vrs, [float(x) for x in values], "Integer")

    @fmi_callback("fmi2GetBoolean", lambda self, vrs: [False] * len(vrs))
    def get_boolean(self, vrs):
        raise CosimUsageError(f"this FMU has no Boolean variables (value reference {vrs[0]})")

    @fmi_callback("fmi2SetBoolean", _nothing)
    def set_boolean(self, vrs, values):
        raise CosimUsageError(f"this FMU has no Boolean variables (value reference {vrs[0]})")

    @fmi_callback("fmi2GetString", lambda self, vrs: [""] * len(vrs))
    def get_string(self, vrs):
        raise CosimUsageError(f"this FMU has no String variables (value reference {vrs[0]})")

    @fmi_callback("fmi2SetString", _nothing)
    def set_string(self, vrs, values):
        raise CosimUsageError(f"this FMU has no String variables (value reference {vrs[0]})")

    # ---------------------------------------------------------------- modelDescription additions
    def to_xml(self, model_options=dict()):
        root = super().to_xml(model_options)
        from xml.etree.ElementTree import Element, SubElement

        c = self.component
        used = sorted({v.unit for v in c.vars if v.unit})
        ud = Element("UnitDefinitions")
        for u in used:
            base, factor, offset = UNITS[u]
            ue = SubElement(ud, "Unit", {"name": u})
            attrs = {k: str(e) for k, e in base.items()}
            if factor != 1.0:
                attrs["factor"] = repr(factor)
            if offset != 0.0:
                attrs["offset"] = repr(offset)
            SubElement(ue, "BaseUnit", attrs)
        root.insert(list(root).index(root.find("CoSimulation")) + 1, ud)
        for sv, var in zip(root.find("ModelVariables"), c.vars):
            if var.unit and var.type == "Real":
                sv.find("Real").set("unit", var.unit)
        index = {v.name: i + 1 for i, v in enumerate(c.vars)}  # FMI indices are 1-based
        outputs = root.find("ModelStructure/Outputs")
        if outputs is not None:
            for unk in outputs:
                var = c.vars[int(unk.get("index")) - 1]
                unk.set("dependencies", " ".join(str(index[d]) for d in var.depends_on))
                unk.set("dependenciesKind", " ".join("dependent" for _ in var.depends_on))
        return root

    # ---------------------------------------------------------------- lifecycle
    @fmi_callback("fmi2SetupExperiment", _nothing)
    def setup_experiment(self, start_time, stop_time, tolerance):
        if not np.isfinite(start_time):
            raise CosimUsageError(f"startTime = {start_time} s is not finite")
        self.component.time = float(start_time)

    @fmi_callback("fmi2EnterInitializationMode", _nothing)
    def enter_initialization_mode(self):
        self.component.enter_init()

    @fmi_callback("fmi2ExitInitializationMode", _nothing)
    def exit_initialization_mode(self):
        try:
            self.component.initialize(self.component.time)
        except BaseException as e:
            self._init_error = f"{type(e).__name__}: {e}"
            raise

    @fmi_callback("fmi2DoStep", lambda self, t, h: False)
    def do_step(self, current_time, step_size):
        if self._init_error is not None:
            raise CosimUsageError(f"not initialised: exitInitializationMode failed ({self._init_error})")
        self.component.step(current_time, step_size)
        return True

    @fmi_callback("fmi2Terminate", _nothing)
    def terminate(self):
        pass

    # ---------------------------------------------------------------- FMU state
    @fmi_callback("fmi2GetFMUstate", _nothing)
    def _get_fmu_state(self):
        return self.component.get_state()

    @fmi_callback("fmi2SetFMUstate", _nothing)
    def _set_fmu_state(self, state):
        self.component.set_state(state)

    # pythonfmu calls these two on the class (no instance): the status goes to the class's front
    @classmethod
    def _fmu_state_to_bytes(cls, state):
        import json

        def conv(o):
            if isinstance(o, np.ndarray):
                return {"__ndarray__": o.tolist(), "dtype": str(o.dtype)}
            if isinstance(o, np.generic):
                return o.item()
            raise TypeError(f"cannot serialise {type(o)}")
        try:
            if not isinstance(state, dict):
                raise CosimUsageError("not an FMU state of this FMU")
            return json.dumps(state, default=conv).encode("utf-8")
        except BaseException as e:  # noqa: BLE001 - nothing may reach pythonfmu
            cls._class_report(*_failure("fmi2SerializeFMUstate", e, False))
            return b""

    @classmethod
    def _fmu_state_from_bytes(cls, data):
        import json

        def hook(d):
            if "__ndarray__" in d:
                return np.array(d["__ndarray__"], dtype=d["dtype"])
            return d
        try:
            return json.loads(bytes(data).decode("utf-8"), object_hook=hook)
        except BaseException as e:  # noqa: BLE001 - nothing may reach pythonfmu
            cls._class_report(Fmi2Status.error, f"fmi2DeSerializeFMUstate: the bytes are no serialised FMU state ({e})")
            return None

    @classmethod
    def _class_report(cls, status, message):
        for front in cls.__dict__.get("_class_fronts", ()):
            _send(front, status, message)
