"""A SystemModel turned into the arrays of the compiled right-hand side (see ``system.rhs``).

The beam rotor is reduced by Craig–Bampton with the bearing nodes kept physical; output points are
recovered from the reduced coordinates, so they need not be boundary nodes. A Jeffcott rotor is used as
it is (it is small).
"""

from __future__ import annotations

import math

import numpy as np

from turbobearing.bearings.axial import axial_equilibrium
from turbobearing.bearings.coupling import InputForceBearing
from turbobearing.bearings.factory import axial_elements, build_bearings
from turbobearing.bearings.specs import BallSFDSpec
from turbobearing.errors import ParameterError
from turbobearing.model.system_model import SystemModel
from turbobearing.rotor import BeamRotor, build_rotor, craig_bampton
from turbobearing.rotor.axial import RigidAxialRotor
from turbobearing.rotor.components import BeamRotorSpec
from turbobearing.rotor.statics import bearing_reactions
from turbobearing.speed_profile import SpeedProfile
from turbobearing.system import rhs as R_

DEFAULT_MODES = 8


def rotor_polar_inertia(spec) -> float:
    """Polar moment of inertia about the spin axis (kg m²): bodies plus, for a beam rotor, the shaft."""
    ip = sum(b.polar_inertia for b in spec.bodies)
    if isinstance(spec, BeamRotorSpec):
        ip += sum(e.material.density * math.pi * (e.outer_diameter**4 - e.inner_diameter**4) / 32.0 * e.length
                  for e in spec.elements)
    return ip


class AssembledSystem:
    """Rotor (reduced), bearing objects, state layout and the packed arrays ``S`` of the compiled model.

    ``film`` overrides every film model ('short', 'database', 'reynolds'); ``n_modes`` is the number of
    fixed-interface modes kept by the Craig–Bampton reduction (None: no reduction). ``external_bearings``
    replaces every bearing, radial and axial, by an ``InputForceBearing`` whose linearised force a host
    writes each communication step (the rotor of a co-simulation; the axial load stays in the system; its
    rosw keeps the embedded error estimate alone, see ``pack_system``).
    """

    def __init__(self, model: SystemModel, profile: SpeedProfile | None = None, film: str | None = None,
                 n_modes: int | None = DEFAULT_MODES, external_bearings: bool = False):
        self.model = model
        self.profile = profile or model.operation
        self.film = film
        full = build_rotor(model.rotor)
        self.full_rotor = full
        nodes = sorted({b.node for b in model.bearings})
        if not nodes:
            raise ParameterError(f"model {model.name!r} has no bearings: a time simulation needs a supported rotor")
        axial = axial_elements(model, full.total_mass)
        balls = model.axial and isinstance(full, BeamRotor) and any(isinstance(s, BallSFDSpec) for s in model.bearings)
        if axial and not isinstance(full, BeamRotor):
            raise ParameterError(f"model {model.name!r}: axial bearings and loads need a beam rotor")
        if axial and full.layout.has("z"):  # the axial beam DOF at the axial nodes stay physical
            nodes = sorted(set(nodes) | {b.node for b in axial})
        if isinstance(full, BeamRotor) and n_modes is not None:
            self.rotor = craig_bampton(full, nodes, n_modes)
        else:
            self.rotor = full
        if (axial or balls) and not full.layout.has("z"):  # the ball bearings act on it too
            self.rotor = RigidAxialRotor(self.rotor)
        self.external = external_bearings
        if external_bearings:  # the axial bearings too (the axial load stays: it is no bearing)
            self.bearings = [InputForceBearing(s.name, s.node, carries_axial=balls and isinstance(s, BallSFDSpec))
                             for s in model.bearings]
            axial = ([InputForceBearing(s.name, s.node, axial=True) for s in model.axial_bearings]
                     + axial[len(model.axial_bearings):])
        else:
            self.bearings = build_bearings(model, film)
        self.bearings += axial  # after the radial ones: static_loads()[i] belongs to bearing i
        self.polar_inertia = rotor_polar_inertia(model.rotor)
        if self.profile.drive == "controller" and self.polar_inertia <= 0.0:
            raise ParameterError("a speed controller drive needs a rotor with polar inertia (bodies with polar_inertia_kgm2)")
        self._pack()

    # ---------------------------------------------------------------- layout
    @property
    def n(self) -> int:
        return self.rotor.n_dof

    @property
    def n_states(self) -> int:
        return 2 * self.n + 2 + sum(b.n_states for b in self.bearings)

    def state_slice(self, b: int) -> slice:
        return slice(int(self.soff[b]), int(self.soff[b + 1]))

    def params_slice(self, b: int) -> np.ndarray:
        """A writable view of bearing b's packed parameters inside S (for InputForceBearing.set_coupling)."""
        poff = self.S[6]
        return self.S[R_.S_P][int(poff[b]):int(poff[b + 1])]

    def _pack(self):
        rows = [self.rotor._displacement_rows(p.node, p.offset) for p in self.model.outputs]
        self.S, self.soff, self.ooff = pack_system(self.rotor, self.bearings, rows, self.profile, self.polar_inertia,
                                                   self.model.gravity, rates=not self.external)
        self.ext = self.S[R_.S_EXT]
        self.bout_size = int(self.ooff[-1])

    def speed_now(self, t, y) -> float:
        """Rotor speed (rad/s) at time t in state y."""
        return float(y[2 * self.n + 1]) if self.profile.drive == "controller" else float(self.profile.speed(t))

    # ---------------------------------------------------------------- channels
    def channels(self) -> list[tuple[str, str]]:
        ch = [("rotor/set_speed", "rad/s"), ("rotor/speed", "rad/s"), ("rotor/angle", "rad")]
        for p in self.model.outputs:
            ch += [(f"outputs/{p.name}/x", "m"), (f"outputs/{p.name}/y", "m"),
                   (f"outputs/{p.name}/vx", "m/s"), (f"outputs/{p.name}/vy", "m/s")]
        for b in self.bearings:
            base = f"bearings/{b.name}/"
            if b.axial:
                ch += [(base + "journal.z", "m"), (base + "journal.vz", "m/s"), (base + "housing.z", "m"), (base + "housing.vz", "m/s")]
            else:
                ch += [(base + "journal.x", "m"), (base + "journal.y", "m"), (base + "journal.vx", "m/s"), (base + "journal.vy", "m/s")]
            ch += list(zip((base + name for name in b.out_names), b.out_units))
        return ch

    # ---------------------------------------------------------------- initial state and scales
    def initial_state(self) -> np.ndarray:
        """Bearings at their steady operating points under the static load, the rotor in static
        equilibrium with its journals at the steady journal positions (so the start transient is small)."""
        n = self.n
        y = np.zeros(self.n_states)
        w0 = self.profile.speed_start
        y[2 * n + 1] = w0
        loads = self.static_loads()
        rot = self.rotor
        fixed = {}
        bdof = self.S[3]
        axial = [b for i, b in enumerate(self.bearings) if bdof[i, R_.BDOF_Z] >= 0]  # with the ball bearings
        z0 = axial_equilibrium(axial, w0) if axial else 0.0
        for b in axial:
            fixed[rot.dof(b.node, "z")] = z0
        for i, b in enumerate(self.bearings):
            if b.axial:
                y[self.state_slice(i)] = b.axial_start_state(z0, w0)
                continue
            if bdof[i, R_.BDOF_Z] >= 0:
                st, jpos = b.start_state(loads[i], w0, z=z0)
            else:
                st, jpos = b.start_state(loads[i], w0)
            y[self.state_slice(i)] = st
            fixed[rot.dof(b.node, "x")] = jpos[0]
            fixed[rot.dof(b.node, "y")] = jpos[1]
        # K_ff q_f = f_f − K_fb q_b with the journal DOF prescribed (two bearings: statically determinate,
        # so the reactions equal the static loads the bearings were solved for)
        fb = np.array(sorted(fixed))
        free = np.setdiff1d(np.arange(n), fb)
        qb = np.array([fixed[i] for i in fb])
        f = rot.gravity_force(self.model.gravity)
        q = np.zeros(n)
        q[fb] = qb
        q[free] = np.linalg.solve(rot.K[np.ix_(free, free)], f[free] - rot.K[np.ix_(free, fb)] @ qb)
        y[:n] = q
        if isinstance(rot, RigidAxialRotor) and any(getattr(b, "carries_axial", False) for b in self.bearings):
            self._settle_axially(y)
        return y

    def _settle_axially(self, y) -> None:
        """The rotor's axial coordinate and the ball bearings' cartridges where their axial forces balance
        with the journals where the radial start put them (the start solve had them centred; their
        radial deflection changes the balls' axial forces)."""
        from scipy.optimize import root

        iz = self.rotor.z_index
        cols = [iz] + [int(self.soff[i]) + b.state_names.index("cartridge.z")
                       for i, b in enumerate(self.bearings) if getattr(b, "carries_axial", False)]
        rows = [self.n + iz] + [c + 1 for c in cols[1:]]  # their accelerations
        x0 = y[cols].copy()
        dy = np.zeros_like(y)
        bout = np.zeros(self.bout_size)

        def residual(u):
            y[cols] = x0 + 1e-6 * u
            R_.rhs(0.0, y, self.S, dy, bout)
            return dy[rows] * 1e-3  # m/s² scaled

        sol = root(residual, np.zeros(len(cols)), method="hybr", tol=1e-12)
        y[cols] = x0 + 1e-6 * sol.x

    def static_loads(self) -> list[tuple[float, float]]:
        """Force (N) the rotor's weight puts on each journal (full rotor on rigid point supports)."""
        return bearing_reactions(self.full_rotor, [b.node for b in self.bearings if not b.axial], self.model.gravity)

    def state_scales(self) -> np.ndarray:
        """Typical magnitude of each state; absolute tolerances are rtol × these.

        Lengths 1 µm (unbalance orbits and film eccentricities are µm), tilts 1 µm over 10 mm, modal
        coordinates 1 µm × √(rotor mass) (mass-normalised shapes), velocities those at 2 kHz.
        """
        n = self.n
        rot = self.rotor
        sc = np.full(self.n_states, 1.0)
        length = 1e-6
        w_ref = 2 * math.pi * 2000.0
        sc[:n] = length
        if rot is not self.full_rotor:
            sc[rot.modal_slice] = length * math.sqrt(self.full_rotor.total_mass)
        for node in {b.node for b in self.bearings}:
            for name in ("rx", "ry"):
                i = rot.dof(node, name)
                if i >= 0:
                    sc[i] = length / 0.01
        sc[n:2 * n] = sc[:n] * w_ref
        sc[2 * n] = 1.0
        sc[2 * n + 1] = 1.0
        for i, b in enumerate(self.bearings):
            sc[self.state_slice(i)] = state_scales(b)
        return sc

    def atol(self, rtol: float) -> np.ndarray:
        return rtol * self.state_scales()


def pack_system(rotor, bearings, output_rows, profile, polar_inertia, gravity, rates=False):
    """The tuple S of ``system.rhs`` with its state and output offsets; ``rotor=None`` packs a bearing
    on its own (no rotor DOF: journal motion prescribed through ``ext``). ``rates``: name the states that
    are rates of others (``vq``, ``rate_pairs``), so that rosw checks where those velocities end a step
    and weighs them in the force units they drive; without it (the co-simulation's decomposed components:
    bearing, interface and rotor steps, not yet verified with it) every entry is −1 and rosw's error norm is the embedded estimate alone."""
    if rotor is None:
        n = 0
        Minv = np.zeros((0, 0))
        A = np.zeros((4, 0, 0))
        V = np.zeros((3, 0))
    else:
        n = rotor.n_dof
        Minv = np.linalg.inv(rotor.M)
        A = np.stack([Minv @ rotor.K, Minv @ rotor.C, Minv @ rotor.G, Minv @ rotor.K_spin])
        P = rotor.unbalance_force(0.0, 1.0, 0.0)  # Re(z) = 1, Im(z) = 0
        Q = rotor.unbalance_force(0.5 * math.pi, 1.0, 0.0)  # Re(z) = 0, Im(z) = 1
        V = np.stack([Minv @ rotor.gravity_force(gravity), Minv @ P, Minv @ Q])
    nb = len(bearings)
    bdof = np.full((nb, R_.N_BDOF), -1, dtype=np.int64)
    if rotor is not None:
        for i, b in enumerate(bearings):
            names = ("z",) if b.axial else ("x", "y", "rx", "ry")  # the coordinates the kind acts on
            if getattr(b, "carries_axial", False):
                names += ("z",)  # where the rotor has it
            for name in names:
                bdof[i, _BDOF[name]] = rotor.dof(b.node, name)
            if b.axial and bdof[i, R_.BDOF_Z] < 0:
                raise ParameterError(f"axial bearing {b.name!r}: the rotor has no axial DOF at node {b.node}")
    bkind = np.array([b.kind_id for b in bearings], dtype=np.int64)
    poff = np.cumsum([0] + [b.params.size for b in bearings]).astype(np.int64)
    ws = [b.workspace() for b in bearings]
    wsoff = np.cumsum([0] + [w.size for w in ws]).astype(np.int64)
    soff = np.cumsum([2 * n + 2] + [b.n_states for b in bearings]).astype(np.int64)
    ooff = np.cumsum([0] + [b.n_out for b in bearings]).astype(np.int64)
    Rm = np.concatenate(output_rows, axis=0) if output_rows else np.zeros((0, n))
    scal = np.zeros(R_.N_SCAL)
    scal[R_.SC_N] = n
    scal[R_.SC_DRIVE] = R_.DRIVE_CONTROLLER if profile.drive == "controller" else R_.DRIVE_PRESCRIBED
    scal[R_.SC_KR] = profile.drive_stiffness
    scal[R_.SC_DR] = profile.drive_damping
    scal[R_.SC_IP] = polar_inertia
    scal[R_.SC_W0] = profile.speed_start
    scal[R_.SC_W1] = profile.speed_end
    scal[R_.SC_T] = profile.duration
    scal[R_.SC_NB] = nb
    scal[R_.SC_NP] = len(output_rows)
    P_all = np.concatenate([b.params for b in bearings]) if nb else np.zeros(0)
    WS_all = np.concatenate(ws) if ws else np.zeros(0)
    ext = np.zeros((nb, R_.N_EXT))  # housings at rest unless a host moves them (FMUs, engine block)
    vq = rate_pairs(n, bearings) if rates else np.full(int(soff[-1]), -1, dtype=np.int64)
    S = (np.ascontiguousarray(A), np.ascontiguousarray(Minv), np.ascontiguousarray(V), bdof, bkind,
         P_all, poff, WS_all, wsoff, soff, ooff, np.ascontiguousarray(Rm), scal, ext, vq)
    return S, soff, ooff


def rate_pairs(n, bearings) -> np.ndarray:
    """``vq`` of ``system.rhs``: for each state that is the rate of a coordinate, that coordinate's index
    (rotor velocities q̇_i of q_i; bearing states named 'body.vK' of 'body.K', e.g. ring.vx of ring.x),
    else −1."""
    vq = np.full(2 * n + 2 + sum(b.n_states for b in bearings), -1, dtype=np.int64)
    vq[n:2 * n] = np.arange(n)
    off = 2 * n + 2
    for b in bearings:
        names = list(b.state_names)
        for i, name in enumerate(names):
            body, _, var = name.rpartition(".")
            if var.startswith("v") and f"{body}.{var[1:]}" in names:
                vq[off + i] = off + names.index(f"{body}.{var[1:]}")
        off += b.n_states
    return vq


_BDOF = {"x": R_.BDOF_X, "y": R_.BDOF_Y, "rx": R_.BDOF_RX, "ry": R_.BDOF_RY, "z": R_.BDOF_Z}


_STATE_SCALE = {"m": 1e-6, "m/s": 1e-6 * 2 * math.pi * 2000.0, "rad/s": 10.0, "K": 1.0}


def state_scales(b) -> np.ndarray:
    """Typical magnitudes of a bearing's states by their units (1 µm, 1 µm at 2 kHz, 10 rad/s, 1 K)."""
    return np.array([_STATE_SCALE.get(u, 1.0) for u in b.state_units])
