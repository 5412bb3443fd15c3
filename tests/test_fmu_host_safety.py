"""Nothing a host can do crashes it (issue 11, Build 1).

The issue's bad-input table through FMPy's raw FMI functions: each row checks the status (Error for a
broken calling rule or a failed initialisation, Discard for a step the inputs make impossible), the log
line naming the variable and value, that outputs keep their last good values, and that the host goes on:
after setting the FMU state back, a good step gives exactly the step of an undisturbed run. Then the
same FMUs in a host written in C (``tests/hosts/fmi2_host.c``: dlopen, no Python, no LD_PRELOAD of
libpython), compiled here, running the table, an input fuzz and the FMU-state functions to a clean exit.
"""

from __future__ import annotations

import math
import os
import random
import shutil
import site
import subprocess
import zipfile
from pathlib import Path

import pytest

OK, DISCARD, ERROR = 0, 2, 3
W = 20000 * math.pi / 30
KIN = ("journal.x", "journal.y", "journal.vx", "journal.vy", "shaft.speed")
GOOD: dict = {}  # good inputs: the journal at the bearing's steady start (filled by _good_inputs)
OUTS = ("force.x", "force.y", "ring.speed", "inner.temperature", "friction_torque")
H = 1e-5


@pytest.fixture(scope="module", autouse=True)
def _good_inputs(steady_journal):
    GOOD.update(zip(KIN, (*steady_journal(), 0.0, 0.0, W)))


@pytest.fixture(scope="module")
def bearing(fmus, fmi2_instance):
    """An initialised bearing: its state before the first step, after one good step, and the outputs of
    the good second step (the reference every row's recovery must give)."""
    b = fmi2_instance(fmus / "FloatingRingBearing.fmu", "turbine")
    assert b.init() == OK
    s0 = b.f.getFMUstate()
    assert b.set(GOOD) == OK and b.step(0.0, H) == OK
    s1 = b.f.getFMUstate()
    assert b.set(GOOD) == OK and b.step(H, H) == OK
    ref = b.get(OUTS)
    assert ref[0] == OK and all(map(math.isfinite, ref[1]))
    yield b, s0, s1, ref[1]
    b.free()


def _recovers(b, s1, ref):
    """The host goes on: back to the state after the first step, a good step equals the reference."""
    b.f.setFMUstate(s1)
    assert b.set(GOOD) == OK and b.step(H, H) == OK, b.last()
    st, out = b.get(OUTS)
    assert st == OK and out == ref


ROWS = [  # (label, inputs set before the call, call, status, message)
    ("nan input", {"housing.vx": math.nan}, "step", DISCARD, "input housing.vx = nan is not finite"),
    ("inf input", {"journal.x": math.inf}, "step", DISCARD, "input journal.x = inf is not finite"),
    ("outputs after a nan input", {"journal.vy": math.nan}, "get", ERROR, "input journal.vy = nan is not finite"),
    ("journal outside the clearance", {"journal.x": 60e-6}, "step", DISCARD, "outside the inner clearance"),
    ("step size 0", {}, ("step", H, 0.0), ERROR, "step size h = 0.0 s must be a positive"),
    ("negative step size", {}, ("step", H, -H), ERROR, "must be a positive finite number"),
    ("nan step size", {}, ("step", H, math.nan), ERROR, "must be a positive finite number"),
    ("nan communication point", {}, ("step", math.nan, H), ERROR, "communication point t = nan s is not finite"),
    ("unknown value reference, get", {}, ("get", 99999), ERROR, "no variable has value reference 99999"),
    ("unknown value reference, set", {}, ("set", {99999: 1.0}), ERROR, "no variable has value reference 99999"),
    ("an output set", {}, ("set", {"force.x": 1.0}), ERROR, "force.x is an output"),
    ("a fixed parameter set after initialisation", {}, ("set", {"inner.clearance_um": 10.0}), ERROR,
     "parameter inner.clearance_um is fixed after the initialisation mode"),
    ("an Integer set as Real", {}, ("set", {"init.steady": 0.0}), ERROR, "init.steady is an Integer variable"),
]


@pytest.mark.parametrize("label,inputs,call,status,message", ROWS, ids=[r[0] for r in ROWS])
def test_bearing_bad_input_table(bearing, label, inputs, call, status, message):
    b, s0, s1, ref = bearing
    b.f.setFMUstate(s1)
    assert b.set(GOOD) == OK
    st, before = b.get(OUTS)
    assert st == OK
    assert b.set(inputs) == OK  # setting a non-finite or impossible input is allowed; using it is not
    call = (call,) if isinstance(call, str) else call
    if call[0] == "step":
        got = b.step(*(call[1:] or (H, H)))
    elif call[0] == "get":
        got, values = b.get(OUTS if len(call) == 1 else [call[1]])
        if len(call) == 1:
            assert values == before  # the last good values
    else:
        got = b.set(call[1])
    assert got == status, b.last()
    assert message in b.last() and b.messages[-1][0] == status
    if call[0] != "get":  # a refused call leaves the outputs as they were
        b.set({**{k: 0.0 for k in inputs}, **GOOD})
        assert b.get(OUTS) == (OK, before)
    _recovers(b, s1, ref)


def test_bearing_start_does_not_depend_on_when_the_host_reads(bearing):
    """Outputs read after exitInitializationMode but before the inputs are set (zero speed) do not fix
    the start: the first step is the one of a host that set the inputs first."""
    b, s0, s1, ref = bearing
    b.f.setFMUstate(s0)
    assert b.get(OUTS)[0] == OK  # at zero inputs
    assert b.set(GOOD) == OK and b.step(0.0, H) == OK
    early = b.get(OUTS)
    b.f.setFMUstate(s0)
    assert b.set(GOOD) == OK and b.step(0.0, H) == OK
    assert b.get(OUTS) == early
    _recovers(b, s1, ref)


def test_bearing_creeping_start_rests_on_its_asperities(bearing, steady_journal):
    # first shaft.speed 0.1 rad/s: no steady operating point exists there, the bearing starts resting on
    # its films' asperities (Bearing.start_state) and steps with the journal where it rests
    b, s0, s1, ref = bearing
    b.f.setFMUstate(s0)
    x, y = steady_journal(rpm=0.1 * 30 / math.pi)
    b.set({**GOOD, "journal.x": x, "journal.y": y, "shaft.speed": 0.1})
    st, out = b.get(OUTS)
    assert st == OK and all(map(math.isfinite, out))
    assert b.step(0.0, H) == OK
    _recovers(b, s1, ref)


def test_a_start_deeper_than_the_clearance_is_refused_naming_the_start(fmus, fmi2_instance):
    """init.load 1000 N at a creeping first speed: the films carry nothing, the rest start sinks the ring
    into the outer film's asperities beyond its clearance (eccentricity ratio 1.007, measured), with the
    journal exactly where the start puts it. The refusal names the start and its parameters, not the
    inputs (it blamed housing.x/y before)."""
    from turbobearing.bearings.factory import build_bearings
    from turbobearing.model.loader import load_model

    load = (0.0, -1000.0)
    journal = build_bearings(load_model("tc-ffrb"))[1].start_state(load, 0.1)[1]
    b = fmi2_instance(fmus / "FloatingRingBearing.fmu", "compressor")
    try:
        assert b.init({"bearing.index": 1, "init.load.x": load[0], "init.load.y": load[1]}) == OK
        assert b.set({**GOOD, "journal.x": journal[0], "journal.y": journal[1], "shaft.speed": 0.1}) == OK
        assert b.step(0.0, H) == DISCARD
        msg = b.last()
        assert "the start state puts the ring outside the outer clearance (eccentricity ratio 1.007" in msg, msg
        assert "init.steady = 1 at shaft.speed = 0.1 rad/s" in msg and "init.load = (0, -1000) N" in msg, msg
        assert "housing.x" not in msg and "journal.x" not in msg, msg
        # the same inputs with the centred start are fine
        assert b.dll.fmi2Reset(b.c) == OK
        assert b.init({"bearing.index": 1, "init.load.y": load[1], "init.steady": 0}) == OK
        assert b.set({**GOOD, "journal.x": 0.0, "journal.y": 0.0, "shaft.speed": 0.1}) == OK
        assert b.step(0.0, H) == OK, b.last()
    finally:
        b.free()


def test_a_step_that_would_take_too_long_is_refused_with_the_reason(bearing):
    """Bounded step cost: a journal at 1 km/s needs an absurdly fine integration; the step stops at the
    work limit (solver.max_steps, default 500 internal steps) and is refused, naming it."""
    b, s0, s1, ref = bearing
    b.f.setFMUstate(s1)
    b.set({**GOOD, "journal.vx": 1000.0})
    assert b.step(H, H) == DISCARD
    assert "needed more than 500 internal steps" in b.last() and "solver.max_steps = 500" in b.last()
    _recovers(b, s1, ref)


def test_failed_initialisation_is_an_error_and_reset_recovers(fmus, fmi2_instance):
    b = fmi2_instance(fmus / "FloatingRingBearing.fmu", "compressor")
    try:
        assert b.init({"inner.clearance_um": -5.0}) == ERROR
        assert "parameter inner.clearance_um = -5 um is outside the allowed range > 0" in b.last()
        b.set(GOOD)
        assert b.step(0.0, H) == ERROR and "not initialised: exitInitializationMode failed" in b.last()
        assert b.dll.fmi2Reset(b.c) == OK
        # a creeping first speed (no steady operating point) and smooth films (no asperities to rest on):
        # the start is refused when read and at the step (at 0.1 rad/s the inner π-film, holding tension
        # at creeping speeds since its cavitation onset, carries the load: 1e-3 rad/s)
        smooth = {f"{film}.roughness_{side}_um": 0.0 for film in ("inner", "outer") for side in ("inner", "outer")}
        assert b.init(smooth) == OK
        b.set({**GOOD, "shaft.speed": 1e-3})
        assert b.get(OUTS)[0] == ERROR and "no steady operating point found at 0 rpm" in b.last()
        assert b.step(0.0, H) == DISCARD
        assert b.dll.fmi2Reset(b.c) == OK
        # a host that never sets the required inputs: Error at the first step, not a silent stop
        assert b.init() == OK
        assert b.set({"journal.y": -5e-6}) == OK
        assert b.step(0.0, H) == ERROR and "required input journal.x was never set by the host" in b.last()
        assert b.set(GOOD) == OK and b.step(0.0, H) == OK
    finally:
        b.free()


def test_rotor_interface_outputs_after_a_nan_force_keep_their_last_values(fmus, fmi2_instance):
    r = fmi2_instance(fmus / "BeamRotor.fmu", "rotor")
    try:
        assert r.init() == OK
        inputs = {f"{s}.force.{q}": 0.0 for s in ("turbine", "compressor") for q in "xy"}
        inputs["thrust.force.z"] = 0.0  # the thrust bearing on the rotor's axial coordinate
        interface = [n for n in r.vr if n.startswith("turbine.interface.")]
        assert r.step(0.0, H) == ERROR and "required input" in r.last()
        assert r.set(inputs) == OK and r.step(0.0, H) == OK
        st, good = r.get(interface)
        assert st == OK
        s = r.f.getFMUstate()
        assert r.set({"turbine.force.x": math.nan}) == OK
        st, values = r.get(interface)
        assert st == ERROR and "input turbine.force.x = nan is not finite" in r.last()
        assert values == good  # the last good values
        assert r.step(H, H) == DISCARD
        r.f.setFMUstate(s)
        assert r.get(interface) == (OK, good)
        assert r.set(inputs) == OK and r.step(H, H) == OK
    finally:
        r.free()


# ------------------------------------------------------------------------------------------ the C host
def _c_host(tmp: Path) -> Path:
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler")
    exe = tmp / "fmi2_host"
    src = Path(__file__).with_name("hosts") / "fmi2_host.c"
    subprocess.run([cc, "-O1", "-o", str(exe), str(src), "-ldl"], check=True, capture_output=True)
    return exe


def _unpack(fmu: Path, dest: Path):
    import fmpy
    with zipfile.ZipFile(fmu) as z:
        z.extractall(dest)
    md = fmpy.read_model_description(str(fmu))
    return (dest / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so", (dest / "resources").as_uri(),
            md.guid, {v.name: v.valueReference for v in md.modelVariables})


def _fuzz_values(rng, n, scale):
    special = [math.nan, math.inf, -math.inf, 1e300, -1e300, 0.0, 5e-324]
    return [rng.choice(special) if rng.random() < 0.3 else rng.gauss(0.0, 1.0) * s for s, _ in zip(scale, range(n))]


def test_c_host_survives_the_table_and_a_fuzz_and_exits_cleanly(fmus, tmp_path):
    exe = _c_host(tmp_path)
    b_so, b_res, b_guid, bv = _unpack(fmus / "FloatingRingBearing.fmu", tmp_path / "b")
    r_so, r_res, r_guid, rv = _unpack(fmus / "BeamRotor.fmu", tmp_path / "r")
    rng = random.Random(11)
    cmds, expect = [], []

    def do(line, status=None):
        cmds.append(line)
        expect.append(status)

    do(f"load 0 {b_so} {b_res} {b_guid}")
    do(f"load 1 {r_so} {r_res} {r_guid}")
    for k, name in ((0, "turbine"), (1, "rotor")):
        for c in (f"{k} inst {name} 0", f"{k} setup 0", f"{k} enter", f"{k} exit"):
            do(c, OK)
    good_b = " ".join(f"{bv[n]} {v!r}" for n, v in GOOD.items())
    rotor_in = [rv[f"{s}.force.{q}"] for s in ("turbine", "compressor") for q in "xy"] + [rv["thrust.force.z"]]
    good_r = " ".join(f"{vr} 0.0" for vr in rotor_in)
    outs_b = " ".join(str(bv[n]) for n in OUTS)
    outs_r = " ".join(str(rv[n]) for n in ("compressor_nose.x", "turbine.journal.x", "turbine.interface.acceleration.x"))
    do(f"0 setr {good_b}", OK), do("0 step 0 1e-5", OK), do(f"1 setr {good_r}", OK), do("1 step 0 1e-5", OK)
    do("0 gets 0", OK), do("1 gets 0", OK), do("0 ser 0", OK)
    # the table, in C
    do("0 getr 99999", ERROR), do("0 setr 99999 1", ERROR), do(f"0 setr {bv['force.x']} 1", ERROR)
    do(f"0 seti {bv['init.steady']} 0", ERROR), do("0 getb 0", ERROR), do("0 step 1e-5 0", ERROR)
    do("0 step 1e-5 -1e-5", ERROR), do(f"0 setr {bv['housing.vx']} nan", OK), do("0 step 1e-5 1e-5", DISCARD)
    do(f"0 getr {outs_b}", ERROR), do("0 deserbad 3", ERROR), do("0 sets 3", ERROR)
    do(f"1 setr {rv['turbine.force.x']} nan", OK), do(f"1 getr {outs_r}", ERROR), do("1 step 1e-5 1e-5", DISCARD)
    # the fuzz: every input of both FMUs at once, each vector from the saved state
    b_inputs = [v.valueReference for v in _md_inputs(fmus / "FloatingRingBearing.fmu")]
    r_inputs = [v.valueReference for v in _md_inputs(fmus / "BeamRotor.fmu")]
    for _ in range(12):
        for k, vrs, scale in ((0, b_inputs, [1e-6] * len(b_inputs)), (1, r_inputs, [10.0] * len(r_inputs))):
            do(f"{k} sets 0", OK)
            vals = _fuzz_values(rng, len(vrs), scale)
            do(f"{k} setr " + " ".join(f"{vr} {v!r}" for vr, v in zip(vrs, vals)), OK)
            do(f"{k} step 1e-5 1e-5", "any")
            do(f"{k} getr " + (outs_b if k == 0 else outs_r), "any")
    # recovery: from the serialised state, the good step equals the one before the fuzz
    for k, good in ((0, good_b), (1, good_r)):
        do(f"{k} sets 0", OK), do(f"{k} setr {good}", OK), do(f"{k} step 1e-5 1e-5", OK)
        do(f"{k} getr " + (outs_b if k == 0 else outs_r), OK)
    do("0 deser 0", OK), do("0 sets 0", OK), do(f"0 setr {good_b}", OK), do("0 step 1e-5 1e-5", OK), do(f"0 getr {outs_b}", OK)
    # a second bearing instance whose initialisation fails, freed while the others live
    do(f"load 2 {b_so} {b_res} {b_guid}")
    for c, st in (("2 inst compressor 0", OK), ("2 setup 0", OK), ("2 enter", OK),
                  (f"2 setr {bv['inner.clearance_um']} -5", OK), ("2 exit", ERROR), ("2 step 0 1e-5", ERROR), ("2 free", None)):
        do(c, st)
    for k in (0, 1):
        do(f"{k} term", OK), do(f"{k} free", None)
    # numpy, scipy, numba for the interpreter the FMU's front loads, and the checkout's turbobearing (an
    # editable install is a .pth file, which PYTHONPATH does not read): the FMUs run on it, being of the
    # same code, and numba's cache of this session serves them
    import turbobearing
    root = str(Path(turbobearing.__file__).resolve().parents[1])
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([*site.getsitepackages(), root]))
    env.pop("LD_PRELOAD", None)
    r = subprocess.run([str(exe)], input="\n".join(cmds) + "\n", capture_output=True, text=True, env=env, timeout=600)
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"  # no SIGSEGV at exit
    lines = [x for x in r.stdout.splitlines() if not x.startswith("LOG ")]
    logs = [x for x in r.stdout.splitlines() if x.startswith("LOG ")]
    assert len(lines) == len(cmds), r.stdout[-3000:]
    results = {}
    for cmd, want, got in zip(cmds, expect, lines):
        parts = got.split()
        c = cmd.split()
        assert parts[:2] == (c[:2] if c[0] != "load" else [c[1], "load"]), (cmd, got)
        status = int(parts[2]) if len(parts) > 2 else None
        if want == "any":
            assert status in (OK, DISCARD, ERROR), (cmd, got)
            if status == OK and parts[1] == "getr":
                assert all(math.isfinite(float(x)) for x in parts[3:]), (cmd, got)  # no OK output is NaN
        elif want is not None:
            assert status == want, (cmd, got, logs[-3:])
        if parts[1] == "getr" and status == OK:
            results.setdefault(parts[0], []).append(parts[3:])
    # the first good step's outputs were never read; the recovery steps agree with each other
    assert results["0"][-1] == results["0"][-2]
    assert any("no variable has value reference 99999" in x for x in logs)
    assert any("input housing.vx = nan is not finite" in x for x in logs)
    assert any("inner.clearance_um = -5" in x for x in logs)


def _md_inputs(fmu):
    import fmpy
    return [v for v in fmpy.read_model_description(str(fmu)).modelVariables if v.causality == "input"]
