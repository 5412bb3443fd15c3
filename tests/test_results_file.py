"""Results file: round trip, layout, validation, and partial files left by interrupted or killed runs."""

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

import turbobearing
from turbobearing.errors import ParameterError, TurbobearingError
from turbobearing.results import ResultWriter, Results, ResultsFileError

ROOT = Path(__file__).resolve().parents[1]
CHANNELS = [("rotor/speed", "rad/s"), ("rotor/angle", "rad"), ("outputs/compressor_nose/x", "m"), ("outputs/compressor_nose/y", "m"),
            ("bearings/turbine/force.x", "N"), ("bearings/turbine/ring.speed", "rad/s"), ("bearings/turbine/inner.eps", "-"),
            ("bearings/turbine/inner.temperature", "K")]
TOML = '[model]\nname = "x"\n# ünïcode survives\n'


def block(t):
    return np.column_stack([1000.0 + t, 1000.0 * t + 0.5 * t ** 2, 1e-5 * np.cos(t), 1e-5 * np.sin(t), 3.0 + t, 300.0 + t, 0.5 + 0 * t, 373.15 + t])


def write(path, blocks=3, n=500, close=True):
    w = ResultWriter(path, CHANNELS, model_source=TOML, attrs={"model": "tc-ffrb", "integrator": "rosw", "rtol": 1e-6, "speeds": [1.0, 2.0]})
    for k in range(blocks):
        t = (k * n + np.arange(n)) * 1e-4
        w.append(t, block(t))
    w.set_stats({"steps": 1234, "rejected": 5, "solver": "rosw"})
    if close:
        w.close()
    return w


def test_round_trip(tmp_path):
    p = tmp_path / "run" / "results.h5"  # parent directory is created
    write(p)
    with Results(p.parent) as r:
        assert r.complete and r.end_reason == "completed"
        assert r.n_samples == 1500 and r.time[0] == 0.0 and r.time[-1] == pytest.approx(0.1499)
        assert r.channels == [c for c, _ in CHANNELS]
        assert [r.unit(c) for c, _ in CHANNELS] == [u for _, u in CHANNELS]
        t = r.time
        ref = block(t)
        for j, (c, _) in enumerate(CHANNELS):
            assert np.allclose(r.channel(c), ref[:, j], rtol=1e-7, atol=0), c
        # angle and speed are float64 (exact), the rest float32
        assert np.array_equal(r.channel("rotor/angle"), ref[:, 1])
        assert r.points == ["compressor_nose"] and r.bearings == ["turbine"]
        assert r.attrs == {"model": "tc-ffrb", "integrator": "rosw", "rtol": 1e-6, "speeds": [1.0, 2.0]}
        assert r.stats == {"steps": 1234, "rejected": 5, "solver": "rosw"}
        assert r.model_source == TOML
        assert r.package_version == turbobearing.__version__ and r.format_version == 1
        assert r.created.endswith("+00:00")
        assert "complete" in repr(r)
    with h5py.File(p, "r") as f:  # the layout other tools see
        assert f.attrs["format"] == "turbobearing-results"
        assert f["rotor/angle"].dtype == np.float64 and f["time"].dtype == np.float64
        assert f["outputs/compressor_nose/x"].dtype == np.float32
        assert f["bearings/turbine/inner.eps"].attrs["unit"] == "-"
        assert f["outputs/compressor_nose/x"].compression == "gzip" and f["outputs/compressor_nose/x"].maxshape == (None,)
        assert f["run"].attrs["model"] == "tc-ffrb"


def test_explicit_dtype_and_lzf(tmp_path):
    w = ResultWriter(tmp_path / "r.h5", [("outputs/p/x", "m", "float64"), ("outputs/p/y", "m")], compression="lzf")
    w.append([0.0, 1.0], [[1.0 + 1e-12, 2.0], [3.0, 4.0]])
    w.append(2.0, [5.0, 6.0])  # a single sample
    w.close()
    with Results(tmp_path / "r.h5") as r:
        assert r.channel("outputs/p/x")[0] == 1.0 + 1e-12 and r.n_samples == 3
        assert list(r.channel("outputs/p/y")) == [2.0, 4.0, 6.0]


@pytest.mark.parametrize("channels, msg", [
    ([("time", "s")], "reserved"), ([("run/x", "-")], "reserved"), ([("a b", "m")], "segments"), ([("a//b", "m")], "segments"),
    ([("a/x", "m"), ("a/x", "m")], "twice"), ([("a", "m"), ("a/x", "m")], "group"), ([], "at least one"), ([("a/x",)], "name, unit"),
    ([("a/x", "m", "int32")], "float32 or float64"),
])
def test_bad_channels(tmp_path, channels, msg):
    with pytest.raises(ParameterError, match=msg):
        ResultWriter(tmp_path / "r.h5", channels)


def test_bad_appends(tmp_path):
    with ResultWriter(tmp_path / "r.h5", CHANNELS[:2]) as w:
        with pytest.raises(ParameterError, match="shape"):
            w.append([0.0, 1.0], np.zeros((2, 3)))
        w.append([0.0, 1.0], np.zeros((2, 2)))
        with pytest.raises(ParameterError, match="increase strictly"):
            w.append([1.0, 2.0], np.zeros((2, 2)))
        with pytest.raises(ParameterError, match="increase strictly"):
            w.append([3.0, 2.5], np.zeros((2, 2)))
        with pytest.raises(ParameterError, match="non-finite"):
            w.append([np.nan], np.zeros((1, 2)))
        with pytest.raises(ParameterError, match="only numbers"):
            w.set_stats({"bad": {"nested": 1}})
        w.append([2.0], [[np.nan, 1.0]])  # NaN data is data
    with Results(tmp_path / "r.h5") as r:
        assert r.n_samples == 3 and np.isnan(r.channel("rotor/speed")[2])
    with pytest.raises(ParameterError, match="closed"):
        w.append([5.0], [[0.0, 0.0]])


def test_exception_in_with_block_leaves_incomplete_file(tmp_path):
    p = tmp_path / "r.h5"
    with pytest.raises(KeyboardInterrupt):
        with ResultWriter(p, CHANNELS, attrs={"model": "m"}) as w:
            t = np.arange(100) * 1e-3
            w.append(t, block(t))
            w.set_stats({"steps": 7})
            raise KeyboardInterrupt
    with Results(p) as r:
        assert not r.complete and r.end_reason == "KeyboardInterrupt"
        assert r.n_samples == 100 and r.stats == {"steps": 7}
        assert "INCOMPLETE" in repr(r)


CHILD = textwrap.dedent("""
    import sys, time
    import numpy as np
    sys.path.insert(0, {root!r})
    from turbobearing.results import ResultWriter
    sys.path.insert(0, {tests!r})
    from test_results_file import CHANNELS, block
    mode = sys.argv[2]
    with ResultWriter(sys.argv[1], CHANNELS, attrs={{"model": "m"}}) as w:
        k = 0
        while True:
            t = (k * 500 + np.arange(500)) * 1e-4
            w.append(t, block(t))
            k += 1
            print("appended", w.n_samples, flush=True)
            if mode == "stop" and k == 3:
                time.sleep(60)  # killed here, in the middle of a run
            time.sleep(0.01)
""")


def child(path, mode):
    code = CHILD.format(root=str(ROOT), tests=str(ROOT / "tests"))
    return subprocess.Popen([sys.executable, "-c", code, str(path), mode], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def test_killed_run_leaves_readable_partial_file_and_can_be_read_while_running(tmp_path):
    p = tmp_path / "results.h5"
    proc = child(p, "stop")
    try:
        for _ in range(3):
            line = proc.stdout.readline()
        assert line.split() == ["appended", "1500"], proc.stderr.read() if proc.poll() is not None else line
        with Results(p) as live:  # the writer is still running: SWMR read
            assert not live.complete and live.end_reason == "running" and live.n_samples == 1500
    finally:
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    assert proc.returncode == -signal.SIGKILL
    with Results(p) as r:
        assert not r.complete and r.end_reason == "running" and r.n_samples == 1500
        ref = block(r.time)
        assert np.allclose(r.channel("bearings/turbine/force.x"), ref[:, 4], rtol=1e-7)
        assert r.time[-1] == pytest.approx(0.1499)


def test_ctrl_c_closes_the_file_as_incomplete(tmp_path):
    p = tmp_path / "results.h5"
    proc = child(p, "run")
    try:
        for _ in range(5):
            proc.stdout.readline()
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=60)  # a loaded 2-core CI machine: the child's close and exit may take a while
    finally:
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait()
    assert "KeyboardInterrupt" in proc.stderr.read()
    with Results(p) as r:
        assert not r.complete and r.end_reason == "KeyboardInterrupt"
        assert r.n_samples >= 2500 and r.n_samples % 500 == 0
        assert np.allclose(r.channel("rotor/speed"), 1000.0 + r.time)


def test_refresh_sees_new_samples(tmp_path):
    p = tmp_path / "results.h5"
    w = write(p, blocks=1, close=False)
    with Results(p) as r:
        assert r.n_samples == 500
        t = (500 + np.arange(500)) * 1e-4
        w.append(t, block(t))
        assert r.refresh() == 1000 and r.time.size == 1000
    w.close()


def test_not_a_results_file(tmp_path):
    with pytest.raises(ResultsFileError, match="no results file"):
        Results(tmp_path / "nothing.h5")
    with pytest.raises(ResultsFileError, match="no results file"):
        Results(tmp_path)  # a directory without results.h5
    junk = tmp_path / "junk.h5"
    junk.write_bytes(b"not hdf5 at all" * 100)
    with pytest.raises(ResultsFileError, match="not a readable HDF5"):
        Results(junk)
    other = tmp_path / "other.h5"
    with h5py.File(other, "w") as f:
        f["time"] = np.arange(3.0)
    with pytest.raises(ResultsFileError, match="not a turbobearing results file"):
        Results(other)
    assert issubclass(ResultsFileError, TurbobearingError)


def test_newer_format_is_refused(tmp_path):
    p = tmp_path / "r.h5"
    write(p, blocks=1)
    with h5py.File(p, "r+") as f:
        f.attrs["format_version"] = 99
    with pytest.raises(ResultsFileError, match="version 99"):
        Results(p)


def test_unknown_channel_names_suggestions(tmp_path):
    p = tmp_path / "r.h5"
    write(p, blocks=1)
    with Results(p) as r:
        with pytest.raises(ParameterError, match="did you mean bearings/turbine/inner.eps"):
            r.channel("bearings/turbine/inner.epss")


def test_append_speed_and_size(tmp_path):
    """100 channels, 0.1 s blocks of 5000 samples: writing must stay a small part of a run's cost."""
    chans = [("rotor/speed", "rad/s"), ("rotor/angle", "rad")] + [(f"bearings/b{i // 40}/c{i}", "m") for i in range(98)]
    t0 = time.perf_counter()
    with ResultWriter(tmp_path / "r.h5", chans) as w:
        for k in range(10):
            t = (k * 5000 + np.arange(5000)) / 50_000
            w.append(t, np.sin(t[:, None] * (1 + np.arange(100))[None, :]))
    assert time.perf_counter() - t0 < 10.0
    assert (tmp_path / "r.h5").stat().st_size < 1.3 * 50_000 * (2 * 8 + 98 * 4 + 8)
