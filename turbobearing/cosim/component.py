"""The co-simulation component: named variables in one array, a step, an exact state – no FMI, no physics.

A component adapts library objects (bearing, rotor system, integrators) to co-simulation variables.
The FMU slave classes in ``fmu_src/`` expose a component through FMI (pythonfmu); the master's
in-process mode calls components directly. Both share this class, so checks, errors and states are the
same with and without FMI.

* ``Var``: name, causality (parameter, input, output), unit (FMI unit name), description, start;
  outputs name the inputs they depend on directly (feedthrough), inputs whether the host must set them.
* Values live in ``self.v`` (float64, indexed by value reference). Integer variables are stored there
  too (small integers are exact in a float).
* Outputs are grouped; a group is recomputed lazily when read after an input changed (feedthrough), so
  the host pays for the linearised coefficients only if it reads them.
* ``initialize()`` (exit of the initialisation mode) builds the library objects from the parameters;
  ``step(t, h)`` checks the step and the inputs, then calls ``_step``. Every user-caused problem is a
  ``TurbobearingError`` whose message names the variable.
* Host access is checked per value reference, as an FMU must (Reference-FMUs' ``setFloat64``): an
  unknown value reference, writing an output, writing a fixed parameter after initialisation, or a
  Real/Integer mix-up is a ``CosimUsageError`` and changes nothing. A failed step leaves the values and
  the ``restore_attributes`` as they were before it (outputs keep their last good values); a failed
  refresh of a lazy output group leaves its outputs as they were.
* ``CosimUsageError`` (the host broke the calling rules: nothing to retry) and ``CosimInputError`` (the
  inputs or parameters cannot be used) tell the FMU which status to return (Error or Discard).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from turbobearing.errors import ParameterError, TurbobearingError, interval


class CosimInputError(TurbobearingError):
    """A host gave a component an input it cannot use (not finite, outside the geometry)."""


class CosimUsageError(CosimInputError):
    """A host broke the calling rules (unknown value reference, an output or a fixed parameter written,
    a required input never set, a step before initialisation or of size <= 0): retrying cannot help."""


class _Access(NamedTuple):
    """What a list of value references touches (cached per list: hosts ask for the same lists)."""

    vrs: np.ndarray
    sel: object  # vrs as a slice where they are a run (``selector``), else vrs
    groups: tuple[int, ...]  # lazily refreshed output groups among them
    any_input: bool
    first_output: int  # first output among them, -1 if none
    first_parameter: int
    first_integer: int
    first_real: int


@dataclass
class Var:
    name: str
    causality: str  # "parameter" | "input" | "output"
    unit: str = "1"
    description: str = ""
    start: float = 0.0
    type: str = "Real"  # "Real" | "Integer"
    depends_on: tuple[str, ...] = ()  # outputs: inputs with direct feedthrough
    required: bool = False  # inputs: the host must set it (connect it) before the first step
    group: int = -1  # outputs: lazily refreshed group
    lo: float | None = None  # parameters: allowed range (checked at initialisation; FMI min/max)
    hi: float | None = None
    lo_inclusive: bool = True
    hi_inclusive: bool = True
    nominal: float | None = None  # FMI nominal (default: NOMINAL_LENGTH for lengths in m)

    @classmethod
    def parameter(cls, p, name: str | None = None, description: str | None = None) -> "Var":
        """The variable of a model-file parameter (``modelparams.ModelParameter``), with its checked range."""
        return cls(name or p.name, "parameter", p.unit, description or p.description, p.start, lo=p.lo, hi=p.hi,
                   lo_inclusive=p.lo_inclusive, hi_inclusive=p.hi_inclusive)

    def range_text(self) -> str:
        return interval(self.lo, self.hi, self.lo_inclusive, self.hi_inclusive)


#: journal, ring, housing and output-point displacements are µm-scale: FMI nominal of variables in m
NOMINAL_LENGTH = 1e-5


def selector(index):
    """``index`` (value references) as a slice if it is a run of consecutive ones: reading ``v[slice]`` is a
    view and costs a fifth of a fancy index, and the per-step paths do it dozens of times."""
    idx = np.asarray(index, dtype=np.int64)
    if idx.size and np.array_equal(idx, np.arange(idx[0], idx[0] + idx.size)):
        return slice(int(idx[0]), int(idx[0]) + idx.size)
    return idx


class Component:
    """Base of the co-simulation components (see module docstring). Subclasses declare variables in
    ``__init__`` and implement ``_initialize``, ``_step`` and ``_refresh(group)``."""

    #: attributes (besides ``v``) that make up the component's state, deep-copied by get_state
    state_attributes: tuple[str, ...] = ()
    #: output groups refreshed (and checked finite) after every step; the others only when read
    checked_groups: tuple[int, ...] = ()
    #: outputs follow the parameters already in initialisation mode: a host may read them there and pass
    #: them on before the first step (libcosim does; the bearings build their start state from them)
    outputs_in_init: bool = False
    #: attributes (arrays or numbers) a failed step puts back as they were before it, besides ``v``
    restore_attributes: tuple[str, ...] = ()

    def __init__(self):
        self.vars: list[Var] = []
        self.index: dict[str, int] = {}
        self.v = np.zeros(0)
        self._starts: list[float] = []
        self._n_groups = 0
        self.stale: list[bool] = []
        self.was_set: np.ndarray = np.zeros(0, dtype=bool)
        self.initialized = False
        self.in_init = False
        self._built_with = None  # parameter values of a build made in initialisation mode
        self.time = 0.0

    # ------------------------------------------------------------------ declaration
    def add(self, var: Var) -> int:
        if var.name in self.index:
            raise ValueError(f"variable {var.name!r} declared twice")
        vr = len(self.vars)
        self.vars.append(var)
        self.index[var.name] = vr
        self._starts.append(float(var.start))
        return vr

    def new_group(self) -> int:
        self._n_groups += 1
        self.stale.append(True)
        return self._n_groups - 1

    def finish_declaration(self) -> None:
        """Allocate the value array once all variables are declared."""
        for x in self.vars:
            if x.nominal is None and x.unit == "m" and x.causality != "parameter":
                x.nominal = NOMINAL_LENGTH
        self.v = np.array(self._starts, dtype=np.float64)
        self.was_set = np.zeros(len(self.vars), dtype=bool)
        self._access_cache = {}
        self.group_of = np.array([x.group for x in self.vars], dtype=np.int64)
        self.is_input = np.array([x.causality == "input" for x in self.vars])
        self.required_inputs = np.array([i for i, x in enumerate(self.vars) if x.causality == "input" and x.required],
                                        dtype=np.int64)
        self.input_vrs = np.array([i for i, x in enumerate(self.vars) if x.causality == "input"], dtype=np.int64)
        self.output_vrs = np.array([i for i, x in enumerate(self.vars) if x.causality == "output"], dtype=np.int64)
        self.param_vrs = np.array([i for i, x in enumerate(self.vars) if x.causality == "parameter"], dtype=np.int64)
        self.is_output = np.array([x.causality == "output" for x in self.vars])
        self.is_parameter = np.array([x.causality == "parameter" for x in self.vars])
        self.is_integer = np.array([x.type == "Integer" for x in self.vars])
        # outputs checked finite after a step: those outside groups and those of the checked groups
        self._checked_outputs = np.array([i for i in self.output_vrs
                                          if self.group_of[i] < 0 or self.group_of[i] in self.checked_groups],
                                         dtype=np.int64)
        self._checked_sel = selector(self._checked_outputs)
        self._input_sel = selector(self.input_vrs)
        self._required_sel = selector(self.required_inputs)

    def vr(self, name: str) -> int:
        try:
            return self.index[name]
        except KeyError:
            raise ParameterError(f"no variable named {name!r}") from None

    def values(self, names) -> dict[str, float]:
        return {n: float(self.v[self.index[n]]) for n in names}

    # ------------------------------------------------------------------ host access
    def set(self, vrs, values, type_name: str | None = None) -> None:
        """Host write: every value reference checked first (nothing is written if one is refused)."""
        acc = self.access(vrs, type_name)
        if acc.first_output >= 0:
            raise CosimUsageError(f"{self.vars[acc.first_output].name} is an output: a host cannot set it")
        if acc.first_parameter >= 0 and self.initialized:
            raise CosimUsageError(f"parameter {self.vars[acc.first_parameter].name} is fixed after the "
                                  "initialisation mode: set it before exitInitializationMode")
        self.write(acc.sel, values, acc.any_input)

    def access(self, vrs, type_name: str | None = None) -> _Access:
        """What ``vrs`` touch, kept per list of value references (an FMI host asks for the same lists
        every communication step). ``type_name`` "Real"/"Integer": the FMI function's type, checked."""
        key = tuple(vrs)
        acc = self._access_cache.get(key)
        if acc is None:
            n = len(self.vars)
            bad = [vr for vr in key if not (isinstance(vr, (int, np.integer)) and 0 <= vr < n)]
            if bad:
                raise CosimUsageError(f"no variable has value reference {bad[0]} (value references are 0 ... {n - 1})")
            if len(self._access_cache) > 256:  # a host that asks for ever new lists
                self._access_cache.clear()
            arr = np.asarray(key, dtype=np.int64)

            def first(mask):
                hit = np.flatnonzero(mask[arr])
                return int(arr[hit[0]]) if hit.size else -1
            acc = self._access_cache[key] = _Access(arr, selector(arr), self.groups_of(arr), bool(self.is_input[arr].any()),
                                                    first(self.is_output), first(self.is_parameter),
                                                    first(self.is_integer), first(~self.is_integer))
        if type_name == "Real" and acc.first_integer >= 0:
            raise CosimUsageError(f"{self.vars[acc.first_integer].name} is an Integer variable (use the Integer functions)")
        if type_name == "Integer" and acc.first_real >= 0:
            raise CosimUsageError(f"{self.vars[acc.first_real].name} is a Real variable (use the Real functions)")
        return acc

    def write(self, vrs, values, any_input: bool) -> None:
        """``set`` with the value references (an array or a ``selector``) and whether one of them is an input known."""
        self.v[vrs] = values
        self.was_set[vrs] = True
        if any_input:
            self._inputs_changed()

    def _inputs_changed(self) -> None:
        """A host wrote an input: every lazy output group is stale (subclasses also take the inputs in)."""
        self._state_changed()

    def _state_changed(self) -> None:
        """The state moved (a step, a rollback): every lazy output group is stale."""
        for g in range(self._n_groups):
            self.stale[g] = True

    def get(self, vrs, type_name: str | None = None) -> list[float]:
        acc = self.access(vrs, type_name)
        return self.read(acc.sel, acc.groups).tolist()

    def groups_of(self, vrs: np.ndarray) -> tuple[int, ...]:
        """The lazily refreshed output groups among ``vrs`` (a reader computes them once)."""
        return tuple(int(g) for g in np.unique(self.group_of[vrs]) if g >= 0)

    def read(self, vrs, groups: tuple[int, ...]) -> np.ndarray:
        """Values of ``vrs`` (an array or a ``selector``; ``groups``: their ``groups_of``), stale groups
        refreshed first."""
        if not self.initialized and self.in_init and self.outputs_in_init:
            self._build_in_init()
        if self.initialized:
            for g in groups:
                if self.stale[g]:
                    self._check_finite_inputs()
                    self._refresh(g)
                    self.stale[g] = False
        return self.v[vrs]

    def _check_finite_inputs(self) -> None:
        vals = self.v[self.input_vrs]
        if not math.isfinite(vals.sum()) and not np.isfinite(vals).all():
            i = self.input_vrs[np.argmax(~np.isfinite(vals))]
            raise CosimInputError(f"input {self.vars[i].name} = {self.v[i]} is not finite")

    # ------------------------------------------------------------------ lifecycle
    def check_parameters(self) -> None:
        for x in self.vars:
            if x.causality != "parameter":
                continue
            val = self.v[self.index[x.name]]
            if not math.isfinite(val):
                raise ParameterError(f"parameter {x.name} = {val} must be finite")
            if x.type == "Integer" and val != round(val):
                raise ParameterError(f"parameter {x.name} = {val} must be an integer")
            low = x.lo is not None and (val < x.lo if x.lo_inclusive else val <= x.lo)
            high = x.hi is not None and (val > x.hi if x.hi_inclusive else val >= x.hi)
            if low or high:
                raise ParameterError(f"parameter {x.name} = {val:g} {x.unit} is outside the allowed range {x.range_text()}")

    def enter_init(self) -> None:
        self.in_init = True

    def _build_in_init(self) -> None:
        """Build from the current parameters (once per set of values) so that outputs read in
        initialisation mode are those of the run; a bad parameter is reported at initialize()."""
        params = self.v[self.param_vrs]
        if self._built_with is not None and np.array_equal(params, self._built_with):
            return
        self._built_with = None
        try:
            self.check_parameters()
            self._initialize()
        except TurbobearingError:
            return
        self._built_with = params.copy()

    def initialize(self, start_time: float = 0.0) -> None:
        self.time = float(start_time)
        if self._built_with is None or not np.array_equal(self.v[self.param_vrs], self._built_with):
            self.check_parameters()
            self._initialize()
        self._built_with = None
        self.in_init = False
        self.initialized = True
        self._inputs_changed()

    def check_inputs(self) -> None:
        # this runs every communication step: a sum is finite unless some input is not (or it overflows,
        # which the exact test then tells apart)
        if not self.was_set[self._required_sel].all():
            unset = ~self.was_set[self.required_inputs]
            i = self.required_inputs[np.argmax(unset)]
            raise CosimUsageError(f"required input {self.vars[i].name} was never set by the host (is it connected?)")
        if not math.isfinite(self.v[self._input_sel].sum()):
            self._check_finite_inputs()

    def step(self, t: float, h: float) -> None:
        if not self.initialized:
            raise CosimUsageError("the component is not initialised (exitInitializationMode was not called or failed)")
        if not (h > 0.0) or not math.isfinite(h):
            raise CosimUsageError(f"communication step size h = {h} s must be a positive finite number")
        if not math.isfinite(t):
            raise CosimUsageError(f"communication point t = {t} s is not finite")
        self.check_inputs()
        saved = self._save_for_step()
        try:
            fresh = self._step(float(t), float(h)) or ()
            # outputs must be finite: refresh the cheap groups now (the rest is checked when read)
            for g in self.checked_groups:
                self._refresh(g)
            vals = self.v[self._checked_sel]
            if not math.isfinite(vals.sum()) and not np.isfinite(vals).all():
                i = self._checked_outputs[np.argmax(~np.isfinite(vals))]
                raise TurbobearingError(f"output {self.vars[i].name} became {self.v[i]} at t = {t + h:.9g} s")
        except BaseException:
            self._restore_after_step(saved)
            raise
        self.time = t + h
        self._state_changed()
        for g in self.checked_groups:
            self.stale[g] = False
        for g in fresh:  # groups the step itself left at the end of the step
            self.stale[g] = False

    def _save_for_step(self):
        out = [self.v.copy()]
        for n in self.restore_attributes:
            x = getattr(self, n)
            out.append(x.copy() if isinstance(x, np.ndarray) else x)
        return out

    def _restore_after_step(self, saved) -> None:
        self.v[:] = saved[0]
        for n, x in zip(self.restore_attributes, saved[1:]):
            cur = getattr(self, n)
            if isinstance(cur, np.ndarray) and isinstance(x, np.ndarray) and cur.shape == x.shape:
                cur[...] = x  # in place: packed systems hold views of some arrays
            else:
                setattr(self, n, x)
        self._state_changed()

    # ------------------------------------------------------------------ state
    def layout(self) -> list:
        """What a state must have been taken from: this class with these variables."""
        return [type(self).__name__, len(self.vars), len(self.stale)]

    def get_state(self) -> dict:
        return {"layout": self.layout(), "v": self.v.copy(), "was_set": self.was_set.copy(), "time": self.time,
                "initialized": self.initialized, "stale": list(self.stale),
                "attrs": {n: copy.deepcopy(getattr(self, n)) for n in self.state_attributes}}

    def check_state(self, state) -> None:
        """Raise CosimUsageError unless ``state`` is one this component's get_state made (checked before
        anything is changed: a refused state leaves the component as it was)."""
        ok = (isinstance(state, dict) and list(state.get("layout", ())) == self.layout()
              and np.shape(state.get("v")) == self.v.shape and np.shape(state.get("was_set")) == self.v.shape
              and isinstance(state.get("attrs"), dict) and set(state["attrs"]) == set(self.state_attributes))
        if not ok:
            raise CosimUsageError(f"not an FMU state of this {type(self).__name__} (another FMU's, or damaged)")

    def set_state(self, state: dict) -> None:
        self.check_state(state)
        self.v[:] = state["v"]
        self.was_set[:] = state["was_set"]
        self.time = state["time"]
        self.initialized = state["initialized"]
        self.stale[:] = state["stale"]
        for n, x in state["attrs"].items():
            cur = getattr(self, n, None)
            if isinstance(cur, np.ndarray) and np.shape(x) == cur.shape:
                cur[...] = np.asarray(x)  # in place: packed systems hold views of some arrays
            else:
                setattr(self, n, copy.deepcopy(x))

    # ------------------------------------------------------------------ subclass hooks
    def _initialize(self) -> None:
        raise NotImplementedError

    def _step(self, t: float, h: float):
        """Advance from t to t + h; may return the lazy output groups it left at the end of the step."""
        raise NotImplementedError

    def _refresh(self, group: int) -> None:
        raise NotImplementedError


def fmi_unit(unit: str) -> str:
    """The library's unit strings ("N*m", "-", "m^3/s", "Pa*s") as FMI unit names of modelparams.UNITS."""
    return {"N*m": "N.m", "-": "1", "m^3/s": "m3/s", "Pa*s": "Pa.s", "": "1"}.get(unit, unit)
