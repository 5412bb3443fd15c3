"""The ball bearing with squeeze film damper (``bearings.ball_sfd``) against independent references:
Stribeck's load sharing, the kinematics of pure rolling, force balance and rotation, the pair's axial
force balance under the thrust, seed 004's centrifugal asymmetry of the races, flags instead of NaN."""

import dataclasses
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from turbobearing.bearings import ball_sfd as B
from turbobearing.bearings.factory import build_bearing, build_bearings
from turbobearing.bearings.interface import N_FORCE, OUT_FX, OUT_FY, kinematics
from turbobearing.errors import ModelFileError
from turbobearing.model.loader import load_model, parse_model, read_model_text
from turbobearing.units import RPM


@pytest.fixture(scope="module")
def tc_ball():
    return load_model("tc-ball")


@pytest.fixture(scope="module")
def pair(tc_ball):
    return build_bearings(tc_ball)


def radial_bearing(spec, z=12, per_ball=True):
    """A radially loaded ball bearing: no clearance, no preload, a 0.5° contact angle (Stribeck's case)."""
    return build_bearing(dataclasses.replace(spec, ball_count=z, contact_angle=math.radians(0.5), radial_clearance=0.0,
                                             preload=0.0, per_ball_outputs=per_ball))


def test_static_load_sharing_follows_stribeck(tc_ball):
    b = radial_bearing(tc_ball.bearings[0])
    z = b.spec.ball_count
    load = 400.0
    state = b.initial_state()

    def fx(ex):
        return b.evaluate(state, kinematics((ex, 0.0, 0.0, 0.0), 0.0))[1][OUT_FX] + load

    ex = brentq(fx, 0.0, 50e-6, xtol=1e-16)
    out = b.outputs(state, kinematics((ex, 0.0, 0.0, 0.0), 0.0))
    psi = 2 * math.pi * np.arange(z) / z
    q = np.array([out[f"ball{j}.inner.load"] for j in range(z)])
    # Hertz δ^1.5 with δ_j = δ_r cos ψ_j (rigid rings, zero clearance): Q_j = Q_max cos^1.5 ψ_j,
    # F_r = Σ Q_j cos ψ_j, so Q_max = F_r / Σ cos^2.5 ψ_j over the loaded half; Z Q_max / F_r = 4.37 (Stribeck)
    c = np.clip(np.cos(psi), 0.0, None)
    q_max = load / np.sum(c**2.5)
    assert q == pytest.approx(q_max * c**1.5, rel=2e-3, abs=1e-6 * q_max)
    assert z * q.max() / load == pytest.approx(4.37, rel=3e-3)
    assert out["inner.loaded_balls"] == np.count_nonzero(c > 1e-12) and out["unloaded_balls"] == z - out["inner.loaded_balls"]


def test_pure_rolling_kinematics_of_equal_contact_angles():
    d, dm, a, w = 5.556e-3, 24e-3, math.radians(15.0), 4000.0
    s, c = math.sin(a), math.cos(a)
    for outer in (True, False):
        wc, u_i, u_o, ws_i, ws_o = B.race_control_kinematics(w, s, c, s, c, d, dm, outer)
        assert wc == pytest.approx(0.5 * w * (1 - d * c / dm), rel=1e-12)  # the textbook cage speed
        assert u_i == pytest.approx(u_o, rel=1e-12)  # the ball rolls on both races at one speed
        # spin Ω sin α at the race that does not control, none at the one that does
        assert (ws_i, ws_o) == pytest.approx((w * s, 0.0) if outer else (0.0, w * s), rel=1e-12, abs=1e-9)


def test_ball_forces_balance_and_turn_with_the_cage(pair):
    b = pair[0]
    m = b.spec.cartridge_mass
    state = b.initial_state()
    kin = kinematics((3e-6, -4e-6, 0.0, 0.0), 30000 * RPM)
    ds, out = b.evaluate(state, kin)
    # massless balls whose centrifugal forces cancel round the pitch circle: what the balls push on the
    # shaft they push back on the cartridge (centred, at rest: no damper force)
    assert m * ds[B.S_VX] == pytest.approx(-out[OUT_FX], rel=1e-9)
    assert m * (ds[B.S_VY] + b.params[B.P_G]) == pytest.approx(-out[OUT_FY], rel=1e-9)
    # displacement and cage turned together by one ball pitch: the force turns with them
    z = b.spec.ball_count
    t = 2 * math.pi / z
    rot = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
    e2 = rot @ np.array([3e-6, -4e-6])
    st2 = state.copy()
    st2[B.S_CAGE] = t
    _, out2 = b.evaluate(st2, kinematics((e2[0], e2[1], 0.0, 0.0), 30000 * RPM))
    assert out2[[OUT_FX, OUT_FY]] == pytest.approx(rot @ out[[OUT_FX, OUT_FY]], rel=1e-9)
    assert out2[B.D["inner.p_max"]] == pytest.approx(out[B.D["inner.p_max"]], rel=1e-9)


def test_pair_carries_the_thrust_and_the_compressor_bearing_is_unloaded(tc_ball, pair):
    from turbobearing.bearings.ball_axial import axial_position
    from turbobearing.bearings.factory import axial_elements
    from turbobearing.rotor import build_rotor

    load = axial_elements(tc_ball, build_rotor(tc_ball.rotor).total_mass)
    thrust = tc_ball.axial_load.table
    axial = {}
    for rpm in (0.0, 10000.0, 15000.0, 25000.0, 37000.0, 50000.0):
        w = rpm * RPM
        z = axial_position(pair + load, w)
        outs = [b.outputs(b.axial_start_state(z, w), kinematics((0.0, 0.0, 0.0, 0.0), w, axial=(z, 0.0, 0.0, 0.0)))
                for b in pair]
        # the balls' axial forces on the shaft balance the rotor's thrust (seed 004 Table 1 spline), and the
        # cartridges' stops, signed by the bearings' thrust directions, carry it to the housing
        assert -sum(o["axial.force"] for o in outs) == pytest.approx(float(thrust(w)), rel=1e-6)
        assert sum(b.spec.thrust_direction * o["cartridge.axial_contact_force"] for b, o in zip(pair, outs)) == \
            pytest.approx(float(thrust(w)), rel=1e-6)
        axial[rpm] = [abs(o["axial.force"]) for o in outs]
    # standstill: each bearing its 50 N preload plus/minus its share of the 100 N thrust
    assert axial[0.0][0] - axial[0.0][1] == pytest.approx(100.0, rel=1e-6)
    # the thrust takes most of the compressor-side bearing's preload (seed 004: it runs nearly loose)...
    assert axial[15000.0][1] < 0.5 * pair[1].spec.preload
    # ...and under the rigid preload the centrifugal wedging of the balls raises both loads at speed
    assert axial[50000.0][1] > axial[25000.0][1] and axial[50000.0][0] > axial[25000.0][0] + 30.0


def test_outer_race_carries_the_centrifugal_load_and_its_film_varies_less(tc_ball):
    # seed 004 § 4.3: the outer race is more loaded at speed and its film oscillates less ball to ball
    b = build_bearing(dataclasses.replace(tc_ball.bearings[0], per_ball_outputs=True))
    z = b.spec.ball_count
    state = b.initial_state()
    ratios = []
    for rpm in (10000.0, 50000.0):
        out = b.outputs(state, kinematics((0.0, -4e-6, 0.0, 0.0), rpm * RPM))
        qi = np.array([out[f"ball{j}.inner.load"] for j in range(z)])
        qo = np.array([out[f"ball{j}.outer.load"] for j in range(z)])
        assert np.all(qo > qi)
        ratios.append(out["outer.load"] / out["inner.load"])
        hi = np.array([out[f"ball{j}.inner.h_min"] for j in range(z)])
        ho = np.array([out[f"ball{j}.outer.h_min"] for j in range(z)])
        assert np.ptp(ho) / ho.mean() < np.ptp(hi) / hi.mean()
        # Jones: centrifugal force opens the inner contact angle and closes the outer one
        assert out["inner.contact_angle"] > out["outer.contact_angle"]
    assert ratios[1] > ratios[0] > 1.0


def test_lost_contact_gives_zero_force_and_flags_never_nan(tc_ball):
    b = build_bearing(tc_ball.bearings[1])
    state = b.initial_state()
    # journal pulled 80 µm off the balls on one side: those balls leave the inner race, counted
    out = b.outputs(state, kinematics((-80e-6, 0.0, 0.0, 0.0), 20000 * RPM))
    assert all(math.isfinite(v) for v in out.values())
    assert 0 < out["unloaded_balls"] < b.spec.ball_count
    # cartridge pushed against the damper wall: contact force and flag, finite
    st = state.copy()
    st[B.S_Y] = -1.02 * b.spec.damper.clearance
    ds, o = b.evaluate(st, kinematics((0.0, st[B.S_Y], 0.0, 0.0), 20000 * RPM))
    assert o[B.D_DCONTACT] == 1.0 and np.all(np.isfinite(o)) and ds[B.S_VY] > 0.0
    # standstill: no film, no NaN
    assert np.all(np.isfinite(b.evaluate(state, kinematics((0.0, -2e-6, 0.0, 0.0), 0.0))[1]))


def test_analytic_partials_match_central_differences_of_the_kernel(pair):
    """``ball_sfd_partials`` (the system Jacobian's ball-bearing block) against central differences of
    the kernel, in an off-centre, moving, axially shifted state at 30 krpm: each entry to 1 % or to 1 %
    of the row's largest effect of a typical change (1 µm, 1 cm/s, 1 rad). What it leaves out (the
    dashpots' change with load, the cage speed, the friction torque) is small beside that."""
    from turbobearing.bearings.interface import FORCE_NAMES, N_FORCE, N_KIN, OUT_FX, OUT_FY, OUT_FZ

    w = 30000 * RPM
    for b in pair:
        ns = b.n_states
        st = b.axial_start_state(0.0, w)
        st[[B.S_X, B.S_Y, B.S_VX, B.S_VY, B.S_CAGE, B.S_VZ]] = 3e-6, -20e-6, 0.01, -0.02, 0.3, 0.005
        kin = kinematics((5e-6, -22e-6, 0.02, 0.01), w, axial=(2e-6, 0.003, 0.0, 0.0))
        ws = b.workspace()
        jac = np.zeros((ns + N_FORCE, N_KIN + ns))
        ds, out = np.zeros(ns), np.zeros(b.n_out)
        B.ball_sfd_partials(b.params, ws, st, kin, ds, out, jac)
        ds_k, out_k = b.evaluate(st, kin, ws)
        assert np.array_equal(ds, ds_k) and np.array_equal(out, out_k)
        cols = [0, 1, 2, 3, 9, 10] + [N_KIN + k for k in range(ns)]  # journal x, y, vx, vy, z, vz; states
        names = ["journal.x", "journal.y", "journal.vx", "journal.vy", "journal.z", "journal.vz", *b.state_names]
        typical = np.array([1.0 if n == "cage.angle" else 1e-2 if ".v" in n else 1e-6 for n in names])
        rows = [B.S_X, B.S_Y, B.S_VX, B.S_VY, B.S_Z, B.S_VZ] + [ns + k for k in (OUT_FX, OUT_FY, OUT_FZ)]
        diff = np.zeros((ns + N_FORCE, len(cols)))
        for i, c in enumerate(cols):
            h = 1e-3 * typical[i] if names[i] == "cage.angle" else 1e-6 * typical[i]
            for sign in (1.0, -1.0):
                s2, k2 = st.copy(), kin.copy()
                if c >= N_KIN:
                    s2[c - N_KIN] += sign * h
                else:
                    k2[c] += sign * h
                d2, o2 = b.evaluate(s2, k2, ws)
                diff[:, i] += sign * np.concatenate([d2, o2[:N_FORCE]]) / (2 * h)
        for r in rows:
            effect = np.abs(diff[r] * typical).max()
            for i, c in enumerate(cols):
                label = f"{b.name}: d({(b.state_names + FORCE_NAMES)[r]})/d({names[i]})"
                assert jac[r, c] == pytest.approx(diff[r, i], rel=1e-2, abs=1e-2 * effect / typical[i]), label


def test_steady_state_carries_the_load_and_seats_the_cartridge(pair):
    b = pair[0]
    ss = B.steady_state(b, (0.0, -30.0), 30000 * RPM)
    o = ss.outputs()
    assert o["force.y"] == pytest.approx(30.0, rel=1e-6) and abs(o["force.x"]) < 1e-5
    # no static squeeze-film force: the cartridge rests on the damper's asperities, flagged
    assert o["damper.contact"] == 1.0 and o["damper.eps"] > 0.99 and ss.state[B.S_Y] < 0.0


def caged(spec, clearance=20e-6, mass=4e-3):
    """The bearing with ball–cage contacts ([bearing.cage])."""
    from turbobearing.bearings.specs import CageSpec

    return build_bearing(dataclasses.replace(spec, cage=CageSpec(pocket_clearance=clearance, mass=mass)))


def test_cage_pocket_contact_is_hertz_and_acts_on_ball_and_cage_alike(tc_ball, exact_hertz):
    """A ball pressed δ into its pocket (a radial cylinder of radius D/2 + c, seed 004 § 3.1/3.4) carries
    the exact Hertz load of a sphere in a concave cylinder (complete elliptic integrals; the Hamrock–Brewe
    fits within 4 %, Q ∝ δ^1.5 exactly), and the cage feels it: J ω̇ = r_m F; the ball gives way against
    its race traction at the rate the creep law sets."""
    from turbobearing.bearings.ball_contact import effective_modulus

    spec = tc_ball.bearings[0]
    c = 100e-6  # Ry/Rx = 29 (the fits hold to ~50; a 20 µm play conforms to 140: +8 % in K)
    b = caged(spec, clearance=c)
    assert b.state_names[B.S_WCAGE] == "cage.speed" and b.n_states == 8 + spec.ball_count
    w = 30000 * RPM
    st = b.axial_start_state(0.0, w)
    r_m, d = 0.5 * spec.pitch_diameter, spec.ball_diameter
    e_eff = effective_modulus(spec.elastic_modulus, spec.poisson_ratio, 208e9, 0.3)
    kin = kinematics(speed=w)
    forces = []
    for delta in (2e-6, 4e-6):
        st[B.S_POCKET + 3] = c + delta  # ball 3 runs ahead of its pocket's centre
        ds, out = b.evaluate(st, kin)
        o = b.outputs_dict(out)
        f = o["cage.pocket_force"]
        forces.append(f)
        rx, ry = 1.0 / (2.0 / d - 1.0 / (0.5 * d + c)), 0.5 * d
        unit = exact_hertz(1.0, *sorted((rx, ry)), e_eff)[3]  # exact approach under 1 N
        assert f == pytest.approx((delta / unit) ** 1.5, rel=0.04)
        assert o["cage.pocket_contacts"] == 1 and o["cage.pocket_pressure"] > 0.0
        assert ds[B.S_WCAGE] == pytest.approx(r_m * f / (4e-3 * r_m**2), rel=1e-12)
        # the other balls follow their kinematic speed relative to the cage; ball 3 is held back
        assert ds[B.S_POCKET + 3] < ds[B.S_POCKET + 4]
        assert o["cage.drive_power"] > 0.0 and o["cage.power_loss"] > 0.0
    assert forces[1] / forces[0] == pytest.approx(2.0**1.5, rel=1e-9)


def test_cage_contacts_conserve_energy(tc_ball):
    """Integrating one caged bearing (journal held 8 µm off centre at 30 krpm: the balls' speeds differ
    around the load zone and they run into their pockets): the power the balls put into the pockets goes
    into the cage's kinetic energy, the pockets' elastic energy and the creep loss, to 1e-6."""
    from scipy.integrate import solve_ivp

    spec = tc_ball.bearings[0]
    b = caged(spec, clearance=5e-6, mass=2e-3)
    w = 30000 * RPM
    kin = kinematics((0.0, -8e-6, 0.0, 0.0), w)
    ws = b.workspace()
    st0 = b.axial_start_state(0.0, w)
    st0[B.S_Y] = -2e-6
    j_cage = 2e-3 * (0.5 * spec.pitch_diameter) ** 2

    o = N_FORCE + b.diag_names.index("cage.drive_power")

    def rhs(t, y):
        ds, out = b.evaluate(y[:-2], kin, ws)
        return np.concatenate([ds, [out[o], out[o + 1]]])  # drive power, creep loss

    sol = solve_ivp(rhs, (0.0, 1.5e-3), np.concatenate([st0, [0.0, 0.0]]), method="Radau", rtol=1e-9, atol=1e-13)
    assert sol.success
    y0, y1 = sol.y[:, 0], sol.y[:, -1]
    energy = [b.outputs(y[:-2], kin)["cage.pocket_energy"] + 0.5 * j_cage * y[B.S_WCAGE] ** 2 for y in (y0, y1)]
    drive, loss = y1[-2], y1[-1]
    assert drive > 0.0 and loss > 0.0 and max(b.outputs(y[:-2], kin)["cage.pocket_contacts"] for y in sol.y.T) >= 1
    assert energy[1] - energy[0] + loss == pytest.approx(drive, rel=1e-6)  # 1e-11 measured


def _tc_ball_with(old, new):
    text = read_model_text("tc-ball")[0]
    assert old in text
    return text.replace(old, new, 1)


@pytest.mark.parametrize("old, new, key", [
    ("contact_angle_deg = 15.0", "contact_angle_deg = 0.0", "contact_angle_deg"),
    ("contact_angle_deg = 15.0", "contact_angle_deg = 90.0", "contact_angle_deg"),
    ("radial_clearance_um = 5.0", "radial_clearance_um = 300.0", "radial_clearance"),
    ("axial_preload_N = 50.0", "axial_preload_N = -5.0", "axial_preload_N"),
    ("clearance_um = 60.0", "clearance_um = 0.0", "clearance_um"),
    ("pitch_diameter_mm = 24.0", "inner_raceway_diameter_mm = 18.4\nouter_raceway_diameter_mm = 29.5", "diameter_mm"),
    ("speed_rpm = [10000.0, 20000.0,", "speed_rpm = [10000.0, 10000.0,", "speed_rpm"),
    ('thrust_direction = "-z"', 'thrust_direction = "up"', "thrust_direction"),
    ("[bearing.damper]", "[bearing.cage]\npocket_clearance_um = 1200.0\nmass_g = 4.0\n[bearing.damper]", "cage.pocket_clearance"),
    ("[bearing.damper]", "[bearing.cage]\npocket_clearance_um = 50.0\n[bearing.damper]", "mass_g"),
])
def test_bad_ball_bearing_input_names_the_key(old, new, key):
    with pytest.raises(ModelFileError, match=key):
        parse_model(_tc_ball_with(old, new), "bad")


def test_raceway_diameters_give_pitch_and_clearance():
    races = "inner_raceway_diameter_mm = 18.434\nouter_raceway_diameter_mm = 29.576\n"
    text = _tc_ball_with("pitch_diameter_mm = 24.0\n", races).replace("radial_clearance_um = 5.0\n", "", 1)
    s = parse_model(text, "races").bearings[0]
    assert s.pitch_diameter == pytest.approx(24.005e-3) and s.radial_clearance == pytest.approx(15e-6, rel=1e-9)
    with pytest.raises(ModelFileError, match="radial_clearance_um = 5 is inconsistent"):
        parse_model(_tc_ball_with("pitch_diameter_mm = 24.0\n", races), "races")
