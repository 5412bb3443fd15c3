"""The one interface every bearing kind offers to the system model and to the FMUs.

A bearing sits between a journal (a rotor node) and a housing. Its compiled kernel has the signature ::

    kernel(p, ws, state, kin, dstate, out) -> None

``p``      float64 parameters packed once by the bearing object (never modified)
``ws``     float64 workspace (warm starts of iterative film solvers); may be empty
``state``  the bearing's own states (ring motion and spin, film temperatures, ...), SI
``kin``    journal and housing kinematics and shaft speed, laid out by the KIN_* indices below
``dstate`` written: time derivatives of ``state``
``out``    written: forces in the OUT_* layout below, then the kind's diagnostics

A kind may also offer its partial derivatives (``dispatch.bearing_partials``) ::

    partials(p, ws, state, kin, dstate, out, jac) -> None

the kernel's call plus ``jac`` (ns + N_FORCE, N_KIN + ns): jac[r, c] = ∂(dstate, out[:N_FORCE])_r / ∂(kin, state)_c.
The system's Jacobian uses them in place of differencing the kernel once per journal coordinate and state.

All vectors are inertial x (horizontal), y (vertical, gravity along −y), z the rotor axis. Forces and
torques are those acting ON the journal and ON the housing. Every kernel writes every OUT_* entry (a radial
bearing writes 0 to the axial ones, an axial bearing 0 to the lateral ones).
"""

from __future__ import annotations

import numpy as np

from turbobearing.errors import ParameterError

# kinematic inputs (the axial ones appended: radial bearings and their FMUs use the first N_KIN_RADIAL)
(KIN_JX, KIN_JY, KIN_JVX, KIN_JVY, KIN_OMEGA, KIN_HX, KIN_HY, KIN_HVX, KIN_HVY,
 KIN_JZ, KIN_JVZ, KIN_HZ, KIN_HVZ, N_KIN) = range(14)
N_KIN_RADIAL = KIN_HVY + 1
KIN_NAMES = ("journal.x", "journal.y", "journal.vx", "journal.vy", "shaft.speed",
             "housing.x", "housing.y", "housing.vx", "housing.vy",
             "journal.z", "journal.vz", "housing.z", "housing.vz")

# force outputs: the common head of every kernel's ``out``
OUT_FX, OUT_FY, OUT_MX, OUT_MY, OUT_TZ, OUT_HFX, OUT_HFY, OUT_HTZ, OUT_FZ, OUT_HFZ, N_FORCE = range(11)
FORCE_NAMES = ("force.x", "force.y", "moment.x", "moment.y", "friction_torque",
               "housing_force.x", "housing_force.y", "housing_torque", "force.z", "housing_force.z")
FORCE_UNITS = ("N", "N", "N*m", "N*m", "N*m", "N", "N", "N*m", "N", "N")

# kind ids used by the compiled dispatcher (the axial kinds from FIRST_AXIAL on)
LINEAR, FLOATING_RING, BALL_SFD, INPUT_FORCE = 0, 1, 2, 3
FIRST_AXIAL = 10
THRUST, AXIAL_LINEAR, AXIAL_LOAD = FIRST_AXIAL, FIRST_AXIAL + 1, FIRST_AXIAL + 2
INPUT_FORCE_AXIAL = FIRST_AXIAL + 3  # an axial bearing computed elsewhere (``coupling.InputForceBearing``)


def kinematics(journal=(0.0, 0.0, 0.0, 0.0), speed=0.0, housing=(0.0, 0.0, 0.0, 0.0),
               axial=(0.0, 0.0, 0.0, 0.0)) -> np.ndarray:
    """Pack (x, y, vx, vy) of journal and housing, the shaft speed and the axial (z_j, vz_j, z_h, vz_h)
    into a KIN vector, checked finite."""
    kin = np.array([*journal[:4], speed, *housing[:4], *axial[:4]], dtype=np.float64)
    if kin.shape != (N_KIN,):
        raise ParameterError("journal and housing kinematics need (x, y, vx, vy) each, the axial ones (z_j, vz_j, z_h, vz_h)")
    bad = [KIN_NAMES[i] for i in np.flatnonzero(~np.isfinite(kin))]
    if bad:
        raise ParameterError(f"bearing input {bad[0]} is not finite ({kin[KIN_NAMES.index(bad[0])]})")
    return kin


class SteadyState:
    """A bearing's steady operating point under a constant journal load, as its kind's ``steady_state``
    solved it: the bearing's states, the kinematics (journal position, speed, housing) and the outputs
    there. (For a ball bearing on its damper the cartridge rests on the damper's asperity contact,
    flagged: a squeeze film carries no static load.)"""

    def __init__(self, bearing, state, kin, out, load):
        self.bearing = bearing
        self.state = state
        self.kinematics = kin
        self.out = out
        self.load = load

    @property
    def journal(self):
        return self.kinematics[KIN_JX], self.kinematics[KIN_JY]

    def outputs(self) -> dict[str, float]:
        return self.bearing.outputs_dict(self.out)


class Bearing:
    """Base of the bearing objects: packed parameters, states, a Python-level call of the kernel.

    Subclasses set ``kind_id``, ``kernel``, ``state_names`` with ``state_units``, ``diag_names`` with
    ``diag_units``, and build ``params``.
    """

    kind_id: int
    kernel = None
    axial = False  # True for the kinds that carry axial force (they act on the journal's z DOF only)
    state_names: tuple[str, ...] = ()
    state_units: tuple[str, ...] = ()
    diag_names: tuple[str, ...] = ()
    diag_units: tuple[str, ...] = ()

    def __init__(self, name: str, node: int):
        self.name = name
        self.node = node
        self.params = np.zeros(0)

    @property
    def n_states(self) -> int:
        return len(self.state_names)

    @property
    def out_names(self) -> tuple[str, ...]:
        return FORCE_NAMES + self.diag_names

    @property
    def out_units(self) -> tuple[str, ...]:
        return FORCE_UNITS + self.diag_units

    @property
    def n_out(self) -> int:
        return N_FORCE + len(self.diag_names)

    def workspace(self) -> np.ndarray:
        return np.zeros(0)

    def initial_state(self) -> np.ndarray:
        return np.zeros(self.n_states)

    def start_state(self, load, speed, housing=(0.0, 0.0)):
        """Where a time simulation starts this bearing: ``(states, (journal x, journal y))`` with the
        journal carrying the static ``load`` (N, (Wx, Wy), the force the rotor puts on it) at shaft
        ``speed`` (rad/s), the housing centre at ``housing`` (m). The system assembly calls this for
        every bearing (no kind-specific code there); kinds with their own equilibrium override it.
        Default: ``initial_state()`` with the journal at the housing centre."""
        return self.initial_state(), (float(housing[0]), float(housing[1]))

    def evaluate(self, state, kin, ws=None):
        """(dstate, out) for one state and kinematics; for scripts, tests and steady-state solvers."""
        state = np.ascontiguousarray(state, dtype=np.float64)
        if state.shape != (self.n_states,):
            raise ParameterError(f"bearing {self.name!r} has {self.n_states} states, got {state.shape}")
        dstate = np.zeros(self.n_states)
        out = np.zeros(self.n_out)
        self.kernel(self.params, self.workspace() if ws is None else ws, state, np.asarray(kin, dtype=np.float64), dstate, out)
        return dstate, out

    def outputs_dict(self, out) -> dict[str, float]:
        return {k: float(v) for k, v in zip(self.out_names, out)}

    def journal_coefficients(self, state, kin, ws=None, rel_step=1e-4):
        """Instantaneous stiffness K and damping C (2×2) of the force on the journal, states frozen.

        K = −∂F/∂(x, y), C = −∂F/∂(vx, vy) by central differences, steps ``rel_step`` times the bearing's
        own length and velocity scales (``coefficient_scales``). This is what a rotor sees within one
        communication step, so a co-simulation master can treat the bearing force implicitly.
        """
        from turbobearing.bearings.linearisation import journal_coefficients  # compiled; imports every kernel

        k = np.zeros((2, 2))
        c = np.zeros((2, 2))
        journal_coefficients(self, np.ascontiguousarray(state, dtype=np.float64), np.asarray(kin, dtype=np.float64),
                             self.workspace() if ws is None else ws, k, c, np.zeros(self.n_out), np.zeros(self.n_states),
                             rel_step)
        return k, c

    def coefficient_scales(self, kin) -> tuple[float, float]:
        """(length, velocity) scales for finite differences; subclasses refine."""
        return 1e-6, 1e-3
