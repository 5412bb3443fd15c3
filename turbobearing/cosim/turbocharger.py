"""The whole rotor–bearing system of a model file as one co-simulation component: housings in, motion,
housing forces and every bearing diagnostic out.

Why: a powertrain co-simulation wants the turbocharger as one block on its engine block. Coupled from
the rotor and bearing components, each communication step pays three integrations and the coupling error
of the journal interfaces; this component is the monolithic model (``AssembledSystem`` with the model's
films and speed programme), whose only co-simulation interfaces are the housings. With housings at rest
it is the monolithic run.

Variables: parameters are the rotor component's (``rotor.*``, ``body[i].*``, ``operation.*``, ...) plus
each bearing's, prefixed with its name (``turbine.inner.clearance_um``); inputs ``<bearing>.housing.x``,
``.y``, ``.vx``, ``.vy`` (linear in time over a step, like a bearing component's) and, for a model with an
``[axial_load]``, ``axial_load.force`` (held over a step, added to it); outputs are the
channels of the monolithic results file: ``shaft.set_speed``, ``shaft.speed``, ``shaft.angle``,
``<point>.x`` … ``.vy``, ``<bearing>.journal.x`` … ``.vy`` and ``<bearing>.<output>`` for every bearing
output (``turbine.housing_force.x``, ``compressor.ring.speed``, …).
"""

from __future__ import annotations

import tomllib

import numpy as np

from turbobearing.cosim import modelparams as mp
from turbobearing.cosim.stepping import advance, max_steps_var
from turbobearing.cosim.component import Component, Var, fmi_unit
from turbobearing.model.loader import parse_model
from turbobearing.system import integrators as I
from turbobearing.system import rhs as R
from turbobearing.system.assembly import DEFAULT_MODES, AssembledSystem

_HOUSING = (("x", "m", "displacement x"), ("y", "m", "displacement y"),
            ("vx", "m/s", "velocity x"), ("vy", "m/s", "velocity y"))


def output_name(channel: str) -> str:
    """Results-file channel -> variable name ("bearings/turbine/force.x" -> "turbine.force.x")."""
    parts = channel.split("/")
    if parts[0] == "rotor":
        return {"set_speed": "shaft.set_speed", "speed": "shaft.speed", "angle": "shaft.angle"}[parts[1]]
    return ".".join(parts[1:])


def _description(channel: str) -> str:
    """What a results channel holds, in words (the variable's description)."""
    from turbobearing.cosim.bearing import output_description

    parts = channel.split("/")
    what = {"x": "displacement x", "y": "displacement y", "vx": "velocity x", "vy": "velocity y"}
    if parts[0] == "rotor":
        return {"set_speed": "set speed of the drive", "speed": "shaft spin speed about +z",
                "angle": "shaft rotation angle about +z"}.get(parts[1], parts[1])
    if parts[0] == "outputs":
        return f"output point {parts[1]}: {what.get(parts[2], parts[2])}"
    name, out = parts[1], parts[2]
    if out.startswith("journal."):
        return f"{name} journal {what.get(out.split('.')[1], out)}"
    return f"{name} bearing: {output_description(out)}"


class TurbochargerComponent(Component):
    state_attributes = ("y", "h_int", "work")
    restore_attributes = ("y", "h_int")
    outputs_in_init = True  # a host may read them before the first step

    def __init__(self, model_source: str):
        super().__init__()
        self.source = model_source
        data = tomllib.loads(model_source)
        model = parse_model(model_source, "<embedded model>")
        self.rotor_params = mp.with_ranges(mp.rotor_parameters(data), model_source)
        for p in self.rotor_params:
            self.add(Var.parameter(p))
        self.bearing_params = []
        for i, b in enumerate(model.bearings):
            # gravity and the model's name are the rotor's (model.*): not repeated per bearing
            params = [p for p in mp.with_ranges(mp.bearing_parameters(data, i), model_source)
                      if not p.name.startswith("model.")]
            self.bearing_params.append((b.name, params))
            for p in params:
                self.add(Var.parameter(p, f"{b.name}.{p.name}", f"{b.name} {p.description}"))
        self.add(Var("solver.n_modes", "parameter", "1", "fixed-interface modes kept by the Craig-Bampton reduction",
                     DEFAULT_MODES, type="Integer", lo=0, hi=200))
        self.add(max_steps_var())
        self.add(Var("solver.rtol", "parameter", "1", "relative tolerance of the internal integration",
                     1e-4, lo=1e-10, hi=1e-1))
        self.housing_vrs = [np.array([self.add(Var(f"{b.name}.housing.{q}", "input", u,
                                                   f"{b.name} housing {d} (unconnected: rigid, at rest)", 0.0))
                                      for q, u, d in _HOUSING]) for b in model.bearings]
        self.vr_axial_load = None
        if model.axial_load is not None:  # a host's thrust (e.g. from compressor and turbine maps) on top
            self.vr_axial_load = self.add(Var("axial_load.force", "input", "N",
                                              "axial force on the rotor (+z) added to the model's [axial_load], held "
                                              "over the step", 0.0))
        # outputs are initial="calculated" (computed in initialisation mode): no start state solved here
        system = AssembledSystem(model, n_modes=None)
        self.out_vrs = np.array([self.add(Var(output_name(ch), "output", fmi_unit(u), _description(ch), 0.0))
                                 for ch, u in system.channels()])
        self.finish_declaration()
        self.y = np.zeros(0)
        self.h_int = 1e-6

    def _initialize(self) -> None:
        values = {p.name: self.v[self.index[p.name]] for p in self.rotor_params}
        data = mp.apply_parameters(tomllib.loads(self.source), self.rotor_params, values)
        for i, (name, params) in enumerate(self.bearing_params):
            values = {p.name: self.v[self.index[f"{name}.{p.name}"]] for p in params}
            data = mp.apply_parameters(data, params, values, i)
        model = parse_model(mp.dumps(data), "turbocharger parameters")
        self.system = AssembledSystem(model, n_modes=int(self.v[self.index["solver.n_modes"]]))
        self.y = self.system.initial_state()
        self.rtol = float(self.v[self.index["solver.rtol"]])
        self.max_steps = float(self.v[self.index["solver.max_steps"]])
        self.atol = self.system.atol(self.rtol)
        self.bout = np.zeros(self.system.bout_size)
        self.dy = np.zeros_like(self.y)
        self.row = np.zeros(len(self.system.channels()))
        self.stats = I.new_stats()
        self.h_int = 1e-6
        self.work = I.new_rosw_work(self.y.size)
        self.load_params = None
        if self.vr_axial_load is not None:
            from turbobearing.bearings.axial_load import AxialLoad

            i = next(i for i, b in enumerate(self.system.bearings) if isinstance(b, AxialLoad))
            self.load_params = self.system.params_slice(i)
        self._outputs(self.time)

    def _outputs(self, t: float) -> None:
        R.sample(t, self.y, self.system.S, self.dy, self.bout, self.row)
        self.v[self.out_vrs] = self.row

    def _step(self, t: float, h: float) -> None:
        ext = self.system.ext
        for b, vrs in enumerate(self.housing_vrs):
            ext[b, 4:8] = self.v[vrs]
            ext[b, 8] = t
        if self.load_params is not None:
            from turbobearing.bearings.axial_load import P_INPUT

            self.load_params[P_INPUT] = self.v[self.vr_axial_load]
        self.h_int = advance(self.y, t, h, self.h_int, self.system.S, self.atol, self.rtol, self.bout, self.stats,
                             self.work, "turbocharger", "; a bearing may be in hard contact", self.max_steps)
        self._outputs(t + h)

    def _refresh(self, group: int) -> None:  # every output is a state or follows from one: no lazy groups
        pass
