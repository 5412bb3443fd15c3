"""The rotor as a co-simulation component: bearing forces in, journal and output-point motion out.

The rotor is ``AssembledSystem(model, external_bearings=True)``: the Craig–Bampton reduced rotor standing
on ``InputForceBearing``s. Each step writes, per bearing station, the force the bearing FMU reported at
the communication point and its linearised stiffness and damping into the input-force bearing
(``set_coupling``), linearised about the journal's own position and velocity at the communication
point; the compiled integrator then takes the rotor across the step with F = F0 − K (r − r0) − C (v − v0).
With K = C = 0 (coefficients not connected) that is the plain zero-order hold of the force.

For the interface coupling the rotor also gives, per station, the journal as its bearing sees the rotor
(``<station>.interface.*``, ``interface_model.interface_signals``), computed when read: it then holds the
bearings' step-mean forces (``force_mean.*`` connected to ``<station>.force.*``), and predicts its own
motion over its last step with the forces held (on a separate integrator state).

The rotor's axial coordinate (where the model has axial bearings or an axial load): per station acting
on it (the axial bearings and the radial kinds that carry axial load) ``<station>.journal.z``/``.vz`` out,
``<station>.force.z`` with its ``stiffness.zz``/``damping.zz`` in (the same linearisation), the axial
bearings' ``friction_torque`` in; the model's ``[axial_load]`` is computed inside (its results channels
are outputs ``axial_load.*``) and ``axial_load.force`` adds a host's thrust to it.

The speed programme (``operation.*``) and drive (prescribed speed or speed controller) are the model
file's; ``drive.torque`` adds an external torque (e.g. turbine minus compressor torque) to the shaft,
and the bearings' friction torques act on it through ``<station>.friction_torque``. The initial state is
the monolithic model's (``AssembledSystem(model).initial_state()``: journals at the bearings' steady
operating points, the rotor in static equilibrium), so a co-simulation starts where the monolithic
reference starts.
"""

from __future__ import annotations

import tomllib

import numpy as np

from turbobearing.bearings import coupling as C
from turbobearing.bearings.axial_load import P_INPUT, AxialLoad
from turbobearing.cosim import interface_model as IM
from turbobearing.cosim import modelparams as mp
from turbobearing.cosim.stepping import advance, max_steps_var, new_jac_clock
from turbobearing.cosim.bearing import output_description
from turbobearing.cosim.component import Component, Var, fmi_unit
from turbobearing.model.loader import parse_model
from turbobearing.system import integrators as I
from turbobearing.system.assembly import DEFAULT_MODES, AssembledSystem
from turbobearing.system import rhs as R
from turbobearing.system.rhs import sample

_COEF = ("stiffness.xx", "stiffness.xy", "stiffness.yx", "stiffness.yy",
         "damping.xx", "damping.xy", "damping.yx", "damping.yy")


class RotorComponent(Component):
    state_attributes = ("y", "h_int", "work", "h_last", "jac_clock")
    restore_attributes = ("y", "h_int", "h_last", "jac_clock")
    outputs_in_init = True  # the bearings' start state is built from the shaft speed a host hands on

    def __init__(self, model_source: str):
        super().__init__()
        self.source = model_source
        data = tomllib.loads(model_source)
        self.model_params = mp.with_ranges(mp.rotor_parameters(data), model_source)
        model = parse_model(model_source, "<embedded model>")
        self.stations = [b.name for b in model.bearings]
        self.points = [p.name for p in model.outputs]
        # the bearings acting on the rotor's axial coordinate: the axial ones (after the radial ones, as in
        # the packed system) and the radial kinds that carry axial load; the axial load stays inside
        proto = AssembledSystem(model, n_modes=None, external_bearings=True)
        self.axial_stations = [b.name for b in model.axial_bearings]
        self.z_stations = [b.name for b in proto.bearings[:len(self.stations) + len(self.axial_stations)]
                           if b.axial or b.carries_axial]
        inner = [b.name for b in proto.bearings[len(self.stations) + len(self.axial_stations):]]
        for p in self.model_params:
            self.add(Var.parameter(p))
        self.add(Var("solver.n_modes", "parameter", "1", "fixed-interface modes kept by the Craig-Bampton reduction",
                     DEFAULT_MODES, type="Integer", lo=0, hi=200))
        self.add(max_steps_var())
        self.add(Var("solver.rtol", "parameter", "1", "relative tolerance of the rotor's internal integration",
                     1e-4, lo=1e-10, hi=1e-1))
        self.add(Var("solver.integrator", "parameter", "1",
                     "internal integrator: 0 Rosenbrock-W (rosw, stiff), 1 Dormand-Prince (dopri5, explicit)",
                     0, type="Integer", lo=0, hi=1))
        self.in_vrs = {}
        for s in self.stations:
            vrs = [self.add(Var(f"{s}.force.x", "input", "N", f"bearing force on the {s} journal, x", 0.0, required=True)),
                   self.add(Var(f"{s}.force.y", "input", "N", f"bearing force on the {s} journal, y", 0.0, required=True))]
            for n in _COEF:
                kind, ij = n.split(".")
                vrs.append(self.add(Var(f"{s}.{n}", "input", "N/m" if kind == "stiffness" else "N.s/m",
                                        f"linearised {kind} {ij} of the {s} bearing (0: force held over the step)", 0.0)))
            vrs.append(self.add(Var(f"{s}.friction_torque", "input", "N.m", f"friction torque of the {s} bearing on the shaft", 0.0)))
            self.in_vrs[s] = np.array(vrs)
        self.z_in_vrs = {}
        for s in self.z_stations:
            vrs = [self.add(Var(f"{s}.force.z", "input", "N", f"axial force of the {s} bearing on the journal", 0.0,
                                required=True))]
            for n, u in (("stiffness.zz", "N/m"), ("damping.zz", "N.s/m")):
                vrs.append(self.add(Var(f"{s}.{n}", "input", u, f"linearised axial {n.split('.')[0]} of the {s} bearing "
                                        "(0: axial force held over the step)", 0.0)))
            if s in self.axial_stations:
                vrs.append(self.add(Var(f"{s}.friction_torque", "input", "N.m",
                                        f"friction torque of the {s} bearing on the shaft", 0.0)))
            self.z_in_vrs[s] = np.array(vrs)
        self.vr_drive_torque = self.add(Var("drive.torque", "input", "N.m", "external torque on the shaft about +z", 0.0))
        self.vr_axial_load = None
        if model.axial_load is not None:  # a host's thrust (e.g. from compressor and turbine maps) on top
            self.vr_axial_load = self.add(Var("axial_load.force", "input", "N",
                                              "axial force on the rotor (+z) added to the model's [axial_load], held "
                                              "over the step", 0.0))
        # outputs: no feedthrough (positions and velocities are states); filled from rhs.sample's row
        self._row_map = []  # (output vr, channel name)
        # outputs are initial="calculated": computed from the parameters in initialisation mode, so no start
        # state is solved here (that would cost every FMU instantiation, and the build, the bearings' steady
        # operating points); before the initialisation mode they hold the speed programme's start
        w0 = model.operation.speed_start
        init = {"rotor/set_speed": w0, "rotor/speed": w0}
        for name, unit, desc in [("shaft.set_speed", "rad/s", "set speed of the drive"),
                                 ("shaft.speed", "rad/s", "shaft spin speed about +z"), ("shaft.angle", "rad", "shaft rotation angle about +z")]:
            ch = {"shaft.set_speed": "rotor/set_speed", "shaft.speed": "rotor/speed", "shaft.angle": "rotor/angle"}[name]
            self._row_map.append((self.add(Var(name, "output", unit, desc, init.get(ch, 0.0))), ch))
        for s in self.stations:
            for q, unit in (("x", "m"), ("y", "m"), ("vx", "m/s"), ("vy", "m/s")):
                ch = f"bearings/{s}/journal.{q}"
                what = "displacement" if unit == "m" else "velocity"
                self._row_map.append((self.add(Var(f"{s}.journal.{q}", "output", unit, f"{s} journal {what} {q[-1]}",
                                                   init.get(ch, 0.0))), ch))
        self.z_out_vrs = np.array([self.add(Var(f"{s}.journal.{q}", "output", unit, f"{s} journal axial {what}", 0.0))
                                   for s in self.z_stations
                                   for q, unit, what in (("z", "m", "displacement z"), ("vz", "m/s", "velocity z"))],
                                  dtype=np.int64)
        for p in self.points:
            for q, unit in (("x", "m"), ("y", "m"), ("vx", "m/s"), ("vy", "m/s")):
                ch = f"outputs/{p}/{q}"
                what = "displacement" if unit == "m" else "velocity"
                self._row_map.append((self.add(Var(f"{p}.{q}", "output", unit, f"output point {p}: {what} {q[-1]}",
                                                   init.get(ch, 0.0))), ch))
        # the axial load computed inside: its channels of the monolithic results
        for ch, unit in proto.channels():
            parts = ch.split("/")
            if parts[0] == "bearings" and parts[1] in inner:
                self._row_map.append((self.add(Var(f"{parts[1]}.{parts[2]}", "output", fmi_unit(unit),
                                                   f"{parts[1]} (inside the rotor): {output_description(parts[2])}",
                                                   0.0)), ch))
        # the rotor as each bearing sees it (interface coupling): computed only when read, from the state and
        # the inputs held over the last step (the prediction), so they depend on every input
        inputs = tuple(v.name for v in self.vars if v.causality == "input")
        self.g_if = self.new_group()
        self.if_vrs = [np.array([self.add(Var(f"{s}.{n}", "output", u, f"{s} journal: {d}", 0.0, depends_on=inputs,
                                              group=self.g_if))
                                 for n, u, d in zip(IM.NAMES, IM.UNITS, IM.DESCRIPTIONS)])
                       for s in self.stations]
        self.finish_declaration()
        self.y = np.zeros(0)
        self.h_int = 1e-6

    def _initialize(self) -> None:
        values = {p.name: self.v[self.index[p.name]] for p in self.model_params}
        text = mp.model_text(self.source, self.model_params, values)
        model = parse_model(text, "rotor parameters")
        self.model = model
        n_modes = int(self.v[self.index["solver.n_modes"]])
        self.system = AssembledSystem(model, n_modes=n_modes, external_bearings=True)
        sysm = self.system
        n = sysm.n
        self.y = AssembledSystem(model, n_modes=n_modes).initial_state()[:2 * n + 2].copy()
        self.rtol = float(self.v[self.index["solver.rtol"]])
        self.max_steps = float(self.v[self.index["solver.max_steps"]])
        self.atol = sysm.atol(self.rtol)
        rot = sysm.rotor
        self.jdof = [(rot.dof(b.node, "x"), rot.dof(b.node, "y")) for b in sysm.bearings if not b.axial]
        bdof = sysm.S[3]
        self.zdof = {b.name: int(bdof[i, R.BDOF_Z]) for i, b in enumerate(sysm.bearings) if b.name in self.z_stations}
        self.z_src = np.array([j for s in self.z_stations for j in (self.zdof[s], n + self.zdof[s])], dtype=np.int64)
        self._index_maps()
        self.bout = np.zeros(sysm.bout_size)
        self.dy = np.zeros_like(self.y)
        names = [c for c, _ in sysm.channels()]
        self.row = np.zeros(len(names))
        self.row_vrs = np.array([vr for vr, _ in self._row_map])
        self.row_cols = np.array([names.index(ch) for _, ch in self._row_map])
        self.stats = I.new_stats()
        self.h_int = 1e-6
        # rosw keeps its Jacobian and factors across communication steps; they shape the next steps,
        # so they belong to the FMU state (exact rollback)
        self.work = I.new_rosw_work(self.y.size)
        self.jac_clock = new_jac_clock()
        self.use_rosw = int(self.v[self.index["solver.integrator"]]) == 0
        # the interface signals' prediction: the rotor over its last step with the forces held, on a copy
        # of the run's integrator state (so it is a function of the FMU state, however often it is read)
        self.h_last = 0.0
        self.y_pred = np.zeros_like(self.y)
        self.work_pred = I.new_rosw_work(self.y.size)
        self.stats_pred = I.new_stats()
        self.sig = np.zeros((len(self.stations), IM.N_SIGNALS))
        self.if_vr_flat = np.concatenate(self.if_vrs)
        self._outputs(self.time)

    def _outputs(self, t: float) -> None:
        sample(t, self.y, self.system.S, self.dy, self.bout, self.row)
        self.v[self.row_vrs] = self.row[self.row_cols]
        self.v[self.z_out_vrs] = self.y[self.z_src]

    def _index_maps(self) -> None:
        """Flat index maps of ``_hold_inputs``: which packed parameter (of ``InputForceBearing.set_coupling``'s
        layout) takes which input (times a sign) and which journal state."""
        sysm = self.system
        n = sysm.n
        poff = sysm.S[R.S_P + 1]  # offsets of each bearing's parameters in S[S_P]
        dst, src, sign, dst_y, src_y = [], [], [], [], []
        for b, s in enumerate(self.stations):
            o = int(poff[b])
            u = self.in_vrs[s]
            # force, coefficients, friction torque; the housing takes the held force with opposite sign
            for k, (c, i, sg) in enumerate([(C.C_FX, 0, 1.0), (C.C_FY, 1, 1.0)]
                                           + [(C.C_KXX + j, 2 + j, 1.0) for j in range(8)]
                                           + [(C.C_TZ, 10, 1.0), (C.C_HFX, 0, -1.0), (C.C_HFY, 1, -1.0)]):
                dst.append(o + c)
                src.append(int(u[i]))
                sign.append(sg)
            ix, iy = self.jdof[b]
            dst_y += [o + C.C_X0, o + C.C_Y0, o + C.C_VX0, o + C.C_VY0]
            src_y += [ix, iy, n + ix, n + iy]
            sysm.S[R.S_P][o + C.C_HTZ] = 0.0
        for b, s in enumerate(self.stations + self.axial_stations):
            if s not in self.z_in_vrs:
                continue
            o = int(poff[b])
            u = self.z_in_vrs[s]
            for c, i, sg in ([(C.C_FZ, 0, 1.0), (C.C_KZZ, 1, 1.0), (C.C_CZZ, 2, 1.0), (C.C_HFZ, 0, -1.0)]
                             + ([(C.C_TZ, 3, 1.0)] if s in self.axial_stations else [])):
                dst.append(o + c)
                src.append(int(u[i]))
                sign.append(sg)
            iz = self.zdof[s]
            dst_y += [o + C.C_Z0, o + C.C_VZ0]
            src_y += [iz, n + iz]
        if self.vr_axial_load is not None:
            i = next(i for i, b in enumerate(sysm.bearings) if isinstance(b, AxialLoad))
            dst.append(int(poff[i]) + P_INPUT)
            src.append(self.vr_axial_load)
            sign.append(1.0)
        self._p_dst, self._p_src, self._p_sign = np.array(dst), np.array(src), np.array(sign)
        self._p_dst_y, self._p_src_y = np.array(dst_y), np.array(src_y)
        self._p_torque = int(poff[0]) + C.C_TZ  # the external torque enters once, at the first station

    def _hold_inputs(self) -> None:
        """Write the bearing inputs into the input-force bearings, linearised about the journals' current
        position and velocity (``InputForceBearing.set_coupling``'s layout, written in place through the
        index maps: the inputs are checked finite by the component, and its array building costs 10 µs a call)."""
        P = self.system.S[R.S_P]
        P[self._p_dst] = self.v[self._p_src] * self._p_sign
        P[self._p_dst_y] = self.y[self._p_src_y]
        P[self._p_torque] += self.v[self.vr_drive_torque]

    def _step(self, t: float, h: float) -> None:
        y = self.y
        self._hold_inputs()
        self.h_int = advance(y, t, h, self.h_int, self.system.S, self.atol, self.rtol, self.bout, self.stats,
                             self.work if self.use_rosw else None, "rotor", "", self.max_steps, self.jac_clock)
        self.h_last = h
        self._outputs(t + h)

    def _refresh(self, group: int) -> None:
        # g_if: the interface signals at the current state, with the forces the bearings last reported
        self._hold_inputs()
        t, h = self.time, self.h_last
        y_end = None
        if h > 0.0:
            y_end = self.y_pred
            y_end[:] = self.y
            for a, b in zip(self.work_pred, self.work):
                a[...] = b
            advance(y_end, t, h, self.h_int, self.system.S, self.atol, self.rtol, self.bout, self.stats_pred,
                    self.work_pred if self.use_rosw else None, "rotor (interface prediction)", "", self.max_steps)
        IM.interface_signals(self.system, t, self.y, self.bout, self.sig, h, y_end)
        self.v[self.if_vr_flat] = self.sig.ravel()
