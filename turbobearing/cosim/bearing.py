"""A bearing as a co-simulation component: kinematics in, forces, diagnostics and coefficients out.

The bearing's own states (for a floating ring: ring motion and spin, film temperatures) are integrated
inside ``step`` by the library's compiled integrators on the bearing packed on its own
(``assembly.pack_system(None, [bearing], ...)``, n = 0): the journal and housing motion is prescribed
through ``ext``, linear in time from the communication point with the velocities given (the inputs at t
hold over the step as a first-order hold), and the shaft speed is held (``SC_W0 = SC_W1``). The
integrator's step size is carried from one communication step to the next, so sub-stepping costs only
what the bearing's stiffness asks for.

With the rotor's ``interface.*`` signals connected (interface coupling, ``interface_model``) the step
instead integrates the journal too, on the rotor's local journal model with the bearing's own films, and
``force_mean.*`` is the mean journal force of the step, which the rotor then holds.

Outputs are the kernel's outputs (forces on journal and housing, friction torques, diagnostics) at the
current state and kinematics: after a step the kinematics extrapolated to its end, after the host sets
new inputs those inputs (direct feedthrough). ``stiffness.*`` and ``damping.*`` are the instantaneous
``Bearing.journal_coefficients`` (computed only when read).

One class per bearing kind; each says which model-file kind it adapts and how its states start.
"""

from __future__ import annotations

import tomllib

import numpy as np

from turbobearing.bearings.factory import build_bearing, build_bearings
from turbobearing.bearings import interface as BI
from turbobearing.bearings.interface import KIN_NAMES, N_KIN, N_KIN_RADIAL
from turbobearing.bearings.linearisation import axial_coefficients, journal_coefficients
from turbobearing.bearings import floating_ring as FR
from turbobearing.cosim.stepping import advance, check_status, max_steps_var, new_jac_clock
from turbobearing.cosim.component import Component, CosimInputError, Var, fmi_unit, selector
from turbobearing.cosim import interface_model as IM
from turbobearing.cosim import modelparams as mp
from turbobearing.errors import TurbobearingError
from turbobearing.model.loader import parse_model
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system import integrators as I
from turbobearing.system import rhs as R
from turbobearing.system.assembly import pack_system, state_scales

COEF_NAMES = ("stiffness.xx", "stiffness.xy", "stiffness.yx", "stiffness.yy",
              "damping.xx", "damping.xy", "damping.yx", "damping.yy")
COEF_UNITS = ("N/m",) * 4 + ("N.s/m",) * 4
AXIAL_COEF_NAMES = ("stiffness.zz", "damping.zz")
AXIAL_COEF_UNITS = ("N/m", "N.s/m")
_KIN_UNITS = ("m", "m", "m/s", "m/s", "rad/s", "m", "m", "m/s", "m/s", "m", "m/s", "m", "m/s")
_KIN_DESC = ("journal displacement x", "journal displacement y", "journal velocity x", "journal velocity y",
             "shaft (journal) speed", "housing displacement x", "housing displacement y",
             "housing velocity x", "housing velocity y", "journal (collar) axial displacement z",
             "journal (collar) axial velocity z", "housing axial displacement z", "housing axial velocity z")
# journal and speed must come from a rotor; a housing left unconnected is rigid and at rest
_KIN_REQUIRED = (True, True, True, True, True, False, False, False, False, True, True, False, False)
RADIAL_INPUTS = tuple(range(N_KIN_RADIAL))
AXIAL_INPUTS = (BI.KIN_JZ, BI.KIN_JVZ, BI.KIN_OMEGA, BI.KIN_HZ, BI.KIN_HVZ)
# where each kinematic input goes in the prescribed motion ``ext`` of the bearing packed alone
_EXT_OF_KIN = {BI.KIN_JX: R.EXT_JX, BI.KIN_JY: R.EXT_JY, BI.KIN_JVX: R.EXT_JVX, BI.KIN_JVY: R.EXT_JVY,
               BI.KIN_HX: R.EXT_HX, BI.KIN_HY: R.EXT_HY, BI.KIN_HVX: R.EXT_HVX, BI.KIN_HVY: R.EXT_HVY,
               BI.KIN_JZ: R.EXT_JZ, BI.KIN_JVZ: R.EXT_JVZ, BI.KIN_HZ: R.EXT_HZ, BI.KIN_HVZ: R.EXT_HVZ}
_MOTION = ((BI.KIN_JX, BI.KIN_JVX), (BI.KIN_JY, BI.KIN_JVY), (BI.KIN_HX, BI.KIN_HVX), (BI.KIN_HY, BI.KIN_HVY),
           (BI.KIN_JZ, BI.KIN_JVZ), (BI.KIN_HZ, BI.KIN_HVZ))

_FORCE_DESC = {
    "force.x": "force of the bearing on the journal, x", "force.y": "force of the bearing on the journal, y",
    "moment.x": "moment of the bearing on the journal about x (film tilt)",
    "moment.y": "moment of the bearing on the journal about y (film tilt)",
    "friction_torque": "friction torque of the bearing on the journal (about +z)",
    "housing_force.x": "force of the bearing on the housing, x", "housing_force.y": "force of the bearing on the housing, y",
    "housing_torque": "friction torque of the bearing on the housing (about +z)",
    "force.z": "axial force of the bearing on the journal (0 for a radial bearing)",
    "housing_force.z": "axial force of the bearing on the housing (0 for a radial bearing)",
}
# diagnostics: what a name's last part means, and whose it is (a bearing kind's outputs are named so)
_DIAG_DESC = {
    "speed": "spin speed", "speed_ratio": "spin speed / shaft speed", "x": "displacement x in the housing",
    "y": "displacement y in the housing", "eps": "eccentricity ratio (1: surfaces touch)",
    "h_min": "minimum film thickness", "h_min_sigma": "minimum film thickness / combined surface roughness",
    "p_max": "peak film pressure (gauge)", "temperature": "effective film temperature",
    "viscosity": "effective film viscosity", "power_loss": "friction power loss", "side_flow": "oil side flow out of the film",
    "oil_flow": "oil flow through the bearing", "clearance": "radial clearance at the operating temperatures",
    "supply_pressure": "oil pressure at the film's feed", "cavitated_fraction": "cavitated fraction of the film area",
    "contact": "1 while the surfaces are in asperity contact, else 0",
    "feed_starved": "1 while the supply cannot feed the films' side flow, else 0",
}
# floating-ring part temperatures of the heat-path network (bearings/ffrb_thermal.py), by full name
_PART_DESC = {
    "ring.temperature": "floating ring: temperature at the mean radius of its wall",
    "shaft.temperature": "shaft: given boundary temperature (the inner film's if the model file omits it)",
    "shaft.journal_temperature": "shaft: journal surface under the inner film (the given shaft temperature unless the shaft's axial conduction is modelled)",
    "housing.temperature": "housing: given boundary temperature (the outer film's if the model file omits it)",
}
_OWNER = {"inner": "inner film (journal-ring)", "outer": "outer film (ring-housing)", "ring": "floating ring",
          "damper": "squeeze film damper"}


def output_description(name: str) -> str:
    """Description of a bearing output from its name (``inner.h_min``: "inner film (journal-ring):
    minimum film thickness")."""
    if name in _FORCE_DESC:
        return _FORCE_DESC[name]
    if name in _PART_DESC:
        return _PART_DESC[name]
    owner, _, what = name.rpartition(".")
    text = _DIAG_DESC.get(what, what.replace("_", " "))
    if not owner:
        return f"bearing total: {text}" if what in ("power_loss",) else f"bearing: {text}"
    return f"{_OWNER.get(owner, owner)}: {text}"


class BearingComponent(Component):
    """Shared adapter of every bearing kind (subclasses: ``kind``, ``fmu_name``, the start descriptions
    ``steady_start`` and ``rest_start``, ``_geometry_check``; the kind's FMU class in ``fmu_src/<kind>.py``
    names the component); the start state is the bearing's ``start_state`` hook.

    A radial bearing (``[[bearing]]``) takes the journal's and housing's x, y motion and the shaft speed
    and offers the step-mean force, the linearised coefficients and the interface coupling; an axial one
    (``table = "axial_bearing"``, ``inputs = AXIAL_INPUTS``) the axial motion z, vz and the shaft speed."""

    kind = ""  # model-file bearing kind this component adapts
    fmu_name = ""  # its FMU's class (and file) name
    table = "bearing"  # the model file's table of its kind
    inputs = RADIAL_INPUTS  # the KIN entries it takes as inputs
    optional = ()  # of those, KIN entries a host may leave unconnected although _KIN_REQUIRED says otherwise
    state_attributes = ("y", "h_int", "kin_eval", "state_ready", "start_kin", "work", "h_if", "work_if", "mean",
                        "jac_clock", "jac_clock_if")
    restore_attributes = ("y", "h_int", "h_if", "kin_eval", "mean", "state_ready", "start_kin", "jac_clock",
                          "jac_clock_if")

    def __init__(self, model_source: str, bearing_name: str | None = None):
        super().__init__()
        self.source = model_source
        data = tomllib.loads(model_source)
        self.radial = self.table == "bearing"
        self.bearing_index = mp.bearing_index(data, bearing_name, self.kind, self.table)
        if data[self.table][self.bearing_index].get("kind") != self.kind:
            raise TurbobearingError(f"bearing {bearing_name!r} is not of kind {self.kind!r}")
        self.model_params = mp.with_ranges(mp.bearing_parameters(data, self.bearing_index, self.table), model_source)
        model = parse_model(model_source, "<embedded model>")
        proto = self._build(model)  # names and units of outputs and states only
        for p in self.model_params:
            self.add(Var.parameter(p))
        self.n_bearings = len(data[self.table])
        self.add(Var("bearing.index", "parameter", "1",
                     f"which [[{self.table}]] of the embedded model file this instance is (0-based; the parameters "
                     "above are that table's keys); default the first of its kind", float(self.bearing_index),
                     type="Integer", lo=0, hi=self.n_bearings - 1))
        self._declare_extra_parameters(model)
        self.add(max_steps_var())
        self.add(Var("solver.rtol", "parameter", "1", "relative tolerance of the bearing's internal integration",
                     1e-4, lo=1e-10, hi=1e-1))
        self.inputs = np.array(self.inputs, dtype=np.int64)
        self.has_z = bool(np.isin(BI.KIN_JZ, self.inputs))  # takes the journal's z: offers k_zz, c_zz
        self.i_speed = int(np.flatnonzero(self.inputs == BI.KIN_OMEGA)[0])
        names = tuple(KIN_NAMES[i] for i in self.inputs)
        self.kin_vrs = np.array([self.add(Var(KIN_NAMES[i], "input", _KIN_UNITS[i], _KIN_DESC[i], 0.0,
                                              required=_KIN_REQUIRED[i] and i not in self.optional))
                                 for i in self.inputs])
        if self.radial:
            self.if_vrs = np.array([self.add(Var(n, "input", u, d, 0.0))
                                    for n, u, d in zip(IM.NAMES, IM.UNITS, IM.DESCRIPTIONS)])
        self.g_out = self.new_group()
        self.g_coef = self.new_group()
        self.g_mean = self.new_group()
        if self.radial:
            # before the first step force_mean is the force at the inputs: it depends on them
            self.mean_vrs = np.array([self.add(Var(f"force_mean.{q}", "output", "N",
                                                   f"mean force on the journal over the last step (impulse / step) with "
                                                   f"the interface signals connected, {q}; otherwise (and before the first "
                                                   "step) the force at the inputs", 0.0, depends_on=names,
                                                   group=self.g_mean))
                                      for q in "xy"])
        self.out_vrs = np.array([
            self.add(Var(n, "output", fmi_unit(u), output_description(n), 0.0, depends_on=names, group=self.g_out))
            for n, u in zip(proto.out_names, proto.out_units)])
        if self.radial:
            self.coef_vrs = np.array([
                self.add(Var(n, "output", u, f"linearised journal {n.split('.')[0]} {n.split('.')[1]} (K = -dF/dr, "
                             "C = -dF/dv)", 0.0, depends_on=names, group=self.g_coef))
                for n, u in zip(COEF_NAMES, COEF_UNITS)])
        self.axial_coef_vrs = np.array([
            self.add(Var(n, "output", u, f"linearised axial {n.split('.')[0]} of the journal (k = -dFz/dz, "
                         "c = -dFz/dvz)", 0.0, depends_on=names, group=self.g_coef))
            for n, u in zip(AXIAL_COEF_NAMES, AXIAL_COEF_UNITS)] if self.has_z else [], dtype=np.int64)
        self.finish_declaration()
        # the per-step paths read and write these runs of value references as slices (views)
        self.kin_vrs, self.out_vrs = selector(self.kin_vrs), selector(self.out_vrs)
        if self.radial:
            self.if_vrs, self.mean_vrs = selector(self.if_vrs), selector(self.mean_vrs)
        self.inputs_sel = selector(self.inputs)
        # the prescribed-motion columns of the inputs that are motions, once (the step copies them)
        self.ext_kins = np.array([k for k in self.inputs if k in _EXT_OF_KIN], dtype=np.int64)
        self.ext_cols = np.array([_EXT_OF_KIN[k] for k in self.ext_kins], dtype=np.int64)
        self.y = np.zeros(2 + proto.n_states)
        self.h_int = 1e-7
        self.h_if = 1e-7
        self.mean = np.full(2, np.nan)  # no step yet
        self.kin_eval = np.zeros(N_KIN)  # the inputs fill their entries; the others stay 0
        self.state_ready = False
        self.start_kin = None
        self.start_journal = None  # where the start puts the journal (init.steady = 1)
        self.at_start = False

    @classmethod
    def takes_z(cls) -> bool:
        """The kind acts on the journal's z (an axial bearing, or a radial kind that carries axial load)."""
        return BI.KIN_JZ in cls.inputs

    def _build(self, model):
        """The bearing object of this instance's table in ``model``."""
        return build_bearings(model)[self.bearing_index]

    def _full(self, kin) -> np.ndarray:
        """The KIN vector of the inputs ``kin`` (the entries not taken as inputs 0)."""
        k = np.zeros(N_KIN)
        k[self.inputs] = kin
        return k

    # what init.steady = 1 and 0 start from (the parameter's description)
    steady_start = ""
    rest_start = ""

    def _declare_extra_parameters(self, model) -> None:
        """The start parameters: the steady operating point under a static load (``Bearing.start_state``)
        or the kind's rest state."""
        self.add(Var("init.steady", "parameter", "1",
                     f"1: start at the steady operating point under init.load{self.steady_start}; 0: {self.rest_start}",
                     1.0, type="Integer", lo=0, hi=1))
        load = _static_load(model, self.bearing_index)
        self.add(Var("init.load.x", "parameter", "N", "static load the rotor puts on the journal at the start, x", load[0]))
        self.add(Var("init.load.y", "parameter", "N", "static load the rotor puts on the journal at the start, y", load[1]))

    # ------------------------------------------------------------------ initialisation
    def _select_bearing(self) -> None:
        """Point the parameters at the [[bearing]] table ``bearing.index`` names (a model's bearings of one
        kind share one FMU; the structural entries of its own table, e.g. a ball bearing's thrust
        direction, and its partner in the axial load path then come from the right table)."""
        idx = int(self.v[self.index["bearing.index"]])
        if idx == self.bearing_index:
            return
        data = tomllib.loads(self.source)
        kind = data[self.table][idx].get("kind")
        if kind != self.kind:
            raise CosimInputError(f"parameter bearing.index = {idx} names a bearing of kind {kind!r}, not {self.kind!r}")
        params = mp.with_ranges(mp.bearing_parameters(data, idx, self.table), self.source)
        if [p.name for p in params] != [p.name for p in self.model_params]:
            raise CosimInputError(f"parameter bearing.index = {idx}: that bearing's table has other keys than the "
                                  f"FMU's parameters (those of bearing {self.bearing_index})")
        self.bearing_index = idx
        self.model_params = params

    def _initialize(self) -> None:
        self._select_bearing()
        values = {p.name: self.v[self.index[p.name]] for p in self.model_params}
        text = mp.model_text(self.source, self.model_params, values, self.bearing_index if self.radial else None)
        model = parse_model(text, "bearing parameters")
        self.model = model
        self.bearing = self._build(model)
        b = self.bearing
        profile = SpeedProfile.constant(0.0, 1.0)  # prescribed drive; the speed is set every step
        self.S, soff, ooff = pack_system(None, [b], [], profile, 0.0, model.gravity)
        self.scal = self.S[R.S_SCAL]
        self.ext = self.S[R.S_EXT]
        self.ws = self.S[R.S_WS]
        self.params = self.S[R.S_P]
        self.rtol = float(self.v[self.index["solver.rtol"]])
        self.max_steps = float(self.v[self.index["solver.max_steps"]])
        self.atol = self.rtol * np.concatenate([[1.0, 1.0], state_scales(b)])
        self.bout = np.zeros(b.n_out)
        self.dstate = np.zeros(b.n_states)
        self.out = np.zeros(b.n_out)
        self.out_fd = np.zeros(b.n_out)
        self.dstate_fd = np.zeros(b.n_states)
        self.k = np.zeros((2, 2))
        self.c = np.zeros((2, 2))
        self.kc = np.zeros(2)
        self.stats = I.new_stats()
        # the integrator's Jacobian and factors live across communication steps; they shape the next
        # steps, so they belong to the FMU state (exact rollback)
        self.work = I.new_rosw_work(self.y.size)
        self.jac_clock = new_jac_clock()
        self.jac_clock_if = new_jac_clock()
        # interface coupling (used when the rotor's interface signals are connected): the bearing on the
        # local journal model, its own integrator step and Jacobian
        if self.radial:
            self.jm = IM.JournalModel(b, model.gravity)
            self.atol_if = self.rtol * self.jm.state_scales()
            self.work_if = I.new_rosw_work(self.jm.y.size)
        else:
            self.jm = None
            self.work_if = I.new_rosw_work(0)
        self.mean = np.full(2, np.nan)
        self.state_ready = False
        self.start_kin = None
        self.kin_eval[self.inputs_sel] = self.v[self.kin_vrs]

    def _ensure_state(self) -> None:
        # the initial state needs the inputs at the start (shaft speed), which a host sets after leaving
        # the initialisation mode: until the first step it follows the inputs (outputs read before the
        # host set them do not fix the start), the first step fixes it
        if self.state_ready:
            return
        kin = self.v[self.kin_vrs]
        if self.start_kin is not None and np.array_equal(kin, self.start_kin):
            return
        state = self._initial_state(self._full(kin))
        self.y[0] = 0.0
        self.y[1] = kin[self.i_speed]
        self.y[2:] = state
        self.start_kin = kin.copy()

    def _initial_state(self, kin) -> np.ndarray:
        """The bearing's start states at the KIN vector ``kin`` of the start."""
        speed = float(kin[BI.KIN_OMEGA])
        self.start_journal = None
        if self.v[self.index["init.steady"]]:
            load = (self.v[self.index["init.load.x"]], self.v[self.index["init.load.y"]])
            axial = {"z": float(kin[BI.KIN_JZ] - kin[BI.KIN_HZ])} if self.has_z else {}  # a radial kind on z
            state, self.start_journal = self.bearing.start_state(load, speed, housing=(kin[BI.KIN_HX], kin[BI.KIN_HY]),
                                                                 **axial)
            return state
        return self.bearing.initial_state(speed)

    # ------------------------------------------------------------------ outputs
    def _inputs_changed(self) -> None:
        super()._inputs_changed()
        if self.initialized:
            self.kin_eval[self.inputs_sel] = self.v[self.kin_vrs]

    def _refresh(self, group: int) -> None:
        self._ensure_state()
        state = self.y[2:]
        if group == self.g_out:
            self.bearing.kernel(self.params, self.ws, state, self.kin_eval, self.dstate, self.out)
            bad = self._nonfinite(self.out)
            if bad is not None:  # finite inputs far outside the bearing's range (a fuzzing host's 1e300)
                raise TurbobearingError(f"bearing: output {bad} is not finite at the inputs "
                                        f"{dict(zip((KIN_NAMES[i] for i in self.inputs), self.kin_eval[self.inputs_sel].tolist()))}")
            self.v[self.out_vrs] = self.out
        elif group == self.g_mean:
            if np.isnan(self.mean[0]):
                self._refresh(self.g_out)
                self.v[self.mean_vrs] = self.out[:2]
            else:
                self.v[self.mean_vrs] = self.mean
        else:
            if self.radial:
                journal_coefficients(self.bearing, state, self.kin_eval, self.ws, self.k, self.c, self.out_fd,
                                     self.dstate_fd)
                self.v[self.coef_vrs[:4]] = self.k.ravel()
                self.v[self.coef_vrs[4:]] = self.c.ravel()
            if self.has_z:
                axial_coefficients(self.bearing, state, self.kin_eval, self.ws, self.kc, self.out_fd, self.dstate_fd)
                self.v[self.axial_coef_vrs] = self.kc

    # ------------------------------------------------------------------ step
    def _step(self, t: float, h: float) -> None:
        self._ensure_state()
        self.at_start = not self.state_ready  # the first step: the state is the start (geometry messages)
        self.state_ready = True
        kin = self.v[self.kin_vrs]
        if self.radial:
            signals = self.v[self.if_vrs]
            if signals[IM.I_G:IM.I_G + 4].any():
                return self._step_interface(t, h, kin, signals)
        self._geometry_check(kin)
        full = self._full(kin)
        ext = self.ext
        ext[0, self.ext_cols] = full[self.ext_kins]
        ext[0, R.EXT_T0] = t
        speed = full[BI.KIN_OMEGA]
        self.scal[R.SC_W0] = speed
        self.scal[R.SC_W1] = speed
        y = self.y
        y[1] = speed
        self.h_int = advance(y, t, h, self.h_int, self.S, self.atol, self.rtol, self.bout, self.stats, self.work,
                             "bearing", "; the ring may be in hard contact", self.max_steps, self.jac_clock)
        self.mean[:] = np.nan  # no mean force without the journal model: force_mean is the force
        # kinematics at the end of the step, as the step assumed them (the host may set new ones)
        self._end_kinematics(kin, h)
        return self._end_outputs(self.bout)

    def _step_interface(self, t, h, kin, signals) -> None:
        """The step on the rotor's local journal model (``interface_model``): journal, ring and films
        integrated together; the mean force over the step is the output the rotor holds."""
        g = signals[IM.I_G:IM.I_G + 4]
        if not (g[0] > 0.0 and g[3] > 0.0 and g[0] * g[3] - 0.25 * (g[1] + g[2]) ** 2 > 0.0):
            raise CosimInputError(f"inputs {', '.join(IM.COMPLIANCE)} = {', '.join(f'{x:.6g}' for x in g)} 1/kg are not "
                                  "an inverse mass (positive definite)")
        if signals[IM.I_HOR] < 0.0:
            raise CosimInputError(f"input {IM.HORIZON[0]} = {signals[IM.I_HOR]:.6g} s must be >= 0")
        self._race_check(kin)
        # kernel at the start inputs, journal model, integration, end state, mean force, end kinematics and
        # outputs in one compiled call (interface_model.bearing_step); the checks' messages come from here
        self.kin_eval[self.inputs_sel] = kin
        code, tt, h_next = self.jm.step(t, h, self.h_if, signals, self.params, self.ws, self.y, self.kin_eval, self.dstate,
                                        self.out, self.limit_outputs, self.atol_if, self.rtol, self.stats, self.work_if,
                                        self.jac_clock_if, self.max_steps, self.mean)
        if code in (IM.BAD_START, IM.GEOMETRY):  # nothing integrated: the outputs are those at the inputs
            self.v[self.out_vrs] = self.out
            self.stale[self.g_out] = False
            self._geometry_check(kin)  # raises naming the inputs (or the start)
            raise TurbobearingError(f"bearing: the inputs {dict(zip((KIN_NAMES[i] for i in self.inputs), kin.tolist()))} "
                                    "are outside the bearing's geometry")
        if code == IM.BAD_END:
            raise TurbobearingError(f"bearing: output {self._nonfinite(self.out)} is not finite at the end of the step")
        check_status(code, t, h, tt, self.max_steps, "bearing", "; the ring may be in hard contact")
        self.h_if = h_next
        self.v[self.out_vrs] = self.out
        return (self.g_out,)

    def _end_outputs(self, bout) -> tuple[int, ...]:
        """The outputs at the end of the step from the integrator's last evaluation (``bout``: the kernel's
        outputs at the step's end state and kinematics, which a refresh would compute again), checked
        finite; returns the group they fill."""
        out = bout[:self.out.size]
        bad = self._nonfinite(out)
        if bad is not None:
            raise TurbobearingError(f"bearing: output {bad} is not finite at the end of the step")
        self.out[:] = out
        self.v[self.out_vrs] = out
        return (self.g_out,)

    def _end_kinematics(self, kin, h) -> None:
        """The KIN vector at the end of a step: the positions moved on by their velocities."""
        k = self._full(kin)
        for q, v in _MOTION:
            k[q] += k[v] * h
        self.kin_eval[:] = k

    def _outputs_at(self, kin) -> None:
        """Kernel outputs at the step's inputs (reused if the host already read them), checked finite."""
        if self.stale[self.g_out] or not np.array_equal(self.kin_eval[self.inputs_sel], kin):
            self.kin_eval[self.inputs_sel] = kin
            self._refresh(self.g_out)  # raises naming a non-finite output
            self.stale[self.g_out] = False

    def _nonfinite(self, out) -> str | None:
        """Name of the first output in ``out`` that is not finite, or None (the sum screens all at once; a
        sum that overflows from finite outputs is not a failure)."""
        if np.isfinite(out.sum()) or np.isfinite(out).all():
            return None
        return next(n for n, x in zip(self.bearing.out_names, out) if not np.isfinite(x))

    #: outputs that must stay below 1 at a step's start inputs (eccentricity ratios; ``_geometry_check``)
    limit_outputs = np.zeros(0, dtype=np.int64)

    def _geometry_check(self, kin) -> None:
        """Raise CosimInputError naming the inputs if the kinematics are geometrically impossible."""
        self._outputs_at(kin)
        self._race_check(kin)

    def _race_check(self, kin) -> None:
        """The part of ``_geometry_check`` that needs no kernel outputs (none by default)."""


class FloatingRingComponent(BearingComponent):
    """Full-floating ring bearing (``kind = "floating_ring"``)."""

    kind = "floating_ring"
    fmu_name = "FloatingRingBearing"
    steady_start = " at the initial shaft speed"
    rest_start = "ring centred at the Petroff speed, films at supply temperature"
    limit_outputs = np.array([FR.D_EPS_I, FR.D_EPS_O], dtype=np.int64)

    def _geometry_check(self, kin) -> None:
        # inner.eps / outer.eps of the kernel at the given inputs: >= 1 means a body outside its clearance
        self._outputs_at(kin)
        e_i, e_o = self.out[FR.D_EPS_I], self.out[FR.D_EPS_O]
        if self.at_start and not (e_i < 1.0 and e_o < 1.0):
            self._check_start(kin, e_i, e_o)
        if not e_i < 1.0:
            raise CosimInputError(
                f"bearing: inputs journal.x = {kin[0]:.6g} m, journal.y = {kin[1]:.6g} m put the "
                f"journal outside the inner clearance (eccentricity ratio {e_i:.4g} >= 1 relative to the ring at "
                f"({self.y[2]:.6g}, {self.y[3]:.6g}) m)")
        if not e_o < 1.0:
            raise CosimInputError(
                f"bearing: inputs housing.x = {kin[5]:.6g} m, housing.y = {kin[6]:.6g} m put the "
                f"ring outside the outer clearance (eccentricity ratio {e_o:.4g} >= 1)")


    def _check_start(self, kin, e_i, e_o) -> None:
        """At the first step: raise naming the start if the start state itself lies outside a clearance
        (the rest start under a large init.load sinks journal and ring into their films' asperities deeper
        than the clearance: tc-ffrb's turbine bearing under 1000 N, inner eccentricity ratio 1.019 with the
        journal where the start puts it); inputs that miss a good start are left to the caller's message."""
        if self.start_journal is None:  # init.steady = 0: ring centred, films unloaded
            return
        if e_o < 1.0:  # the inner film: is it outside with the journal where the start puts it?
            k = self.kin_eval.copy()
            k[BI.KIN_JX], k[BI.KIN_JY] = self.start_journal
            self.bearing.kernel(self.params, self.ws, self.y[2:], k, self.dstate_fd, self.out_fd)
            if self.out_fd[FR.D_EPS_I] < 1.0:
                return
            what = (f"journal outside the inner clearance (eccentricity ratio {self.out_fd[FR.D_EPS_I]:.4g} >= 1 with the "
                    f"journal where the start puts it, ({self.start_journal[0]:.6g}, {self.start_journal[1]:.6g}) m)")
        else:  # the ring's position is the start's alone
            what = f"ring outside the outer clearance (eccentricity ratio {e_o:.4g} >= 1)"
        lx, ly = self.v[self.index["init.load.x"]], self.v[self.index["init.load.y"]]
        raise CosimInputError(
            f"bearing: the start state puts the {what}: with init.steady = 1 at shaft.speed = {kin[self.i_speed]:.6g} "
            f"rad/s the films do not carry init.load = ({lx:.6g}, {ly:.6g}) N, so journal and ring start resting on "
            "their films' asperities, and under this load they sink deeper than the clearance; start with a smaller "
            "init.load, a higher shaft.speed or init.steady = 0")


class BallSFDComponent(BearingComponent):
    """Angular-contact ball bearing in a squeeze-film-damped cartridge (``kind = "ball_sfd"``); the axial
    load path (preload, the model's thrust shared with the other ball bearings) comes from the embedded
    model file."""

    kind = "ball_sfd"
    fmu_name = "BallBearingSFD"
    steady_start = " (ball set deflected, cartridge seated in the damper)"
    rest_start = "cartridge centred, journal on its axis"
    # the rotor's axial coordinate (the balls carry the thrust); unconnected: the journal at z = 0
    inputs = RADIAL_INPUTS + (BI.KIN_JZ, BI.KIN_JVZ, BI.KIN_HZ, BI.KIN_HVZ)
    optional = (BI.KIN_JZ, BI.KIN_JVZ)

    def _race_check(self, kin) -> None:
        # the inner race may not move so far in the cartridge that the balls leave the grooves
        from turbobearing.bearings.ball_sfd import S_X, S_Y

        limit = self.bearing.spec.conformity_distance * np.cos(self.bearing.spec.contact_angle)
        e = float(np.hypot(kin[0] - self.y[2 + S_X], kin[1] - self.y[2 + S_Y]))
        if not e < limit:
            raise CosimInputError(
                f"bearing: inputs journal.x = {kin[0]:.6g} m, journal.y = {kin[1]:.6g} m put the inner race "
                f"{e * 1e6:.4g} µm off the cartridge axis, beyond the {limit * 1e6:.4g} µm at which the balls leave their grooves")


def _static_load(model, index) -> tuple[float, float]:
    """Static load on bearing ``index`` from the rotor's weight (start value of init.load)."""
    from turbobearing.system.assembly import AssembledSystem

    try:
        return AssembledSystem(model, n_modes=None).static_loads()[index]
    except TurbobearingError:
        return (0.0, 0.0)


class ThrustComponent(BearingComponent):
    """Fixed-geometry hydrodynamic thrust bearing (``[[axial_bearing]] kind = "thrust"``): collar axial
    position and velocity and shaft speed in; axial force, friction torque and both faces' films out; the
    face temperatures integrated inside."""

    kind = "thrust"
    fmu_name = "ThrustBearing"
    table = "axial_bearing"
    inputs = AXIAL_INPUTS
    steady_start = ""
    rest_start = "faces at the supply temperature"

    def _build(self, model):
        return build_bearing(model.axial_bearings[self.bearing_index])

    def _declare_extra_parameters(self, model) -> None:
        self.add(Var("init.steady", "parameter", "1",
                     "1: start with the face temperatures in equilibrium at the initial collar position and shaft "
                     f"speed; 0: {self.rest_start}", 1.0, type="Integer", lo=0, hi=1))

    def _initial_state(self, kin) -> np.ndarray:
        speed = float(kin[BI.KIN_OMEGA])
        if self.v[self.index["init.steady"]]:
            return self.bearing.axial_start_state(float(kin[BI.KIN_JZ] - kin[BI.KIN_HZ]), speed)
        return self.bearing.initial_state(speed)


#: bearing kind -> component: the one table the FMU names, the builder's list and the master's come from
BEARING_COMPONENTS = {c.kind: c for c in (FloatingRingComponent, BallSFDComponent, ThrustComponent)}
