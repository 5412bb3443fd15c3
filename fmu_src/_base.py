"""Shared base of every turbobearing FMU slave: a ``turbobearing.cosim`` component behind FMI 2.0.

A thin slave class names the component it exposes (``make_component``); this base registers the
component's variables with pythonfmu and forwards the FMI calls:

* the model file is the resource ``model.toml``; parameter start values come from the model built from it;
* ``get_real``/``set_real`` (and Integer) go straight to the component's value array (pythonfmu's
  default does an isinstance check and a getter call per value reference); they must return lists;
* ``to_xml`` adds what pythonfmu 0.7 does not write: units (UnitDefinitions with SI base units, factors
  and offsets), output dependencies (direct feedthrough) in ModelStructure;
* the FMU state is the component's state (deep copies; JSON for serialisation): exact rollback;
* errors: a ``TurbobearingError`` in ``do_step`` is logged as one fmi2Error line and the step returns
  fmi2Discard; any other exception is logged with its traceback and also returns discard. Nothing
  escapes a pythonfmu callback: in pythonfmu 0.7 an exception (fmi2Fatal) double-DECREFs the instance's
  Python objects and corrupts memory later. Initialisation errors (exitInitializationMode has no status
  return in pythonfmu) are logged at once and reported again by the first ``do_step``.
"""

from __future__ import annotations

import traceback
from pathlib import Path

import numpy as np
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from pythonfmu.enums import Fmi2Initial, Fmi2Status

from turbobearing.cosim.modelparams import UNITS
from turbobearing.cosim.pythonfmu_exit import guard_pythonfmu_exit
from turbobearing.errors import TurbobearingError


def _guard_pythonfmu_exit(resources, model_identifier):
    """pythonfmu 0.7's exit crash (turbobearing.cosim.pythonfmu_exit), guarded from inside the FMU so that
    any Python host is covered, not only our master."""
    if resources:
        guard_pythonfmu_exit(Path(resources).parent / "binaries" / "linux64" / f"{model_identifier}.so")


def read_model_source(resources) -> str:
    """The embedded model file (resources/model.toml)."""
    if resources:
        f = Path(resources) / "model.toml"
        if f.is_file():
            return f.read_text(encoding="utf-8")
    raise TurbobearingError(f"the FMU has no resources/model.toml (resources = {resources!r})")


class TbSlave(Fmi2Slave):
    """Base of the turbobearing slaves; a subclass sets ``description`` and ``make_component``."""

    author = "turbobearing developers"
    license = "MIT"
    version = "0.1.0"

    def make_component(self, model_source: str):
        raise NotImplementedError

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._init_error = None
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
        _guard_pythonfmu_exit(self.resources, self.modelName)

    # ---------------------------------------------------------------- values (fast paths; lists!)
    def get_real(self, vrs):
        return self.component.get(vrs)

    def set_real(self, vrs, values):
        self.component.set(vrs, values)

    def get_integer(self, vrs):
        return [int(x) for x in self.component.get(vrs)]

    def set_integer(self, vrs, values):
        self.component.set(vrs, [float(x) for x in values])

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
    def setup_experiment(self, start_time, stop_time, tolerance):
        self.component.time = float(start_time)

    def enter_initialization_mode(self):
        self.component.enter_init()

    def exit_initialization_mode(self):
        try:
            self.component.initialize(self.component.time)
        except TurbobearingError as e:
            self._init_error = f"{type(e).__name__}: {e}"
            self.log(f"initialization failed: {self._init_error}", Fmi2Status.error)
        except Exception:
            self._init_error = f"internal error\n{traceback.format_exc()}"
            self.log(f"initialization failed: {self._init_error}", Fmi2Status.error)

    def do_step(self, current_time, step_size):
        if self._init_error is not None:
            self.log(f"t={current_time:.9g}: not initialized: {self._init_error}", Fmi2Status.error)
            return False
        try:
            self.component.step(current_time, step_size)
        except TurbobearingError as e:
            self.log(f"t={current_time:.9g}: {type(e).__name__}: {e}", Fmi2Status.error)
            return False  # pythonfmu -> fmi2Discard
        except Exception:
            self.log(f"t={current_time:.9g}: internal error\n{traceback.format_exc()}", Fmi2Status.error)
            return False
        return True

    # ---------------------------------------------------------------- FMU state
    def _get_fmu_state(self):
        return self.component.get_state()

    def _set_fmu_state(self, state):
        self.component.set_state(state)

    @staticmethod
    def _fmu_state_to_bytes(state):
        import json

        def conv(o):
            if isinstance(o, np.ndarray):
                return {"__ndarray__": o.tolist(), "dtype": str(o.dtype)}
            if isinstance(o, np.generic):
                return o.item()
            raise TypeError(f"cannot serialise {type(o)}")
        return json.dumps(state, default=conv).encode("utf-8")

    @staticmethod
    def _fmu_state_from_bytes(data):
        import json

        def hook(d):
            if "__ndarray__" in d:
                return np.array(d["__ndarray__"], dtype=d["dtype"])
            return d
        return json.loads(data.decode("utf-8"), object_hook=hook)
