"""Studies on Dask (turbobearing.studies): a cluster gives the serial numbers, a killed worker loses
nothing, draws are reproducible, bad studies fail before any case runs, and a study resumes.

Tiny cases: jeffcott-ffrb (short-bearing films) at constant speed, 2 ms settled + 4 ms analysed.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("distributed")
pd = pytest.importorskip("pandas")

from turbobearing.errors import ParameterError, TurbobearingError  # noqa: E402
from turbobearing.studies import montecarlo, sweep  # noqa: E402
from turbobearing.studies.sampling import Vary, draw  # noqa: E402

RUN = dict(duration=0.004, settle=0.002)
SPEEDS = [50000.0, 70000.0, 90000.0]


def numbers(df):
    """The summary without what legitimately differs between runs (wall time)."""
    return df.drop(columns=["wall_s"])


@pytest.fixture(scope="module")
def cluster():
    from distributed import LocalCluster

    c = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    yield c
    c.close()


@pytest.fixture(scope="module")
def serial_sweep(tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    return out, sweep("jeffcott-ffrb", SPEEDS, out, workers=0, say=lambda s: None, figures=False, **RUN)


def test_core_runs_without_the_studies_extra():
    code = (
        "import sys\n"
        "import turbobearing.studies.api, turbobearing.cli.study\n"
        "assert not any(m.split('.')[0] in ('dask', 'distributed', 'pandas') for m in sys.modules)\n"
        "for m in ('dask', 'distributed', 'pandas', 'pyarrow'): sys.modules[m] = None\n"
        "import turbobearing.cli\n"
        "from turbobearing.model.loader import load_model\n"
        "load_model('tc-ffrb-grooved')\n"
        "turbobearing.cli.build_parser()\n"
        "from turbobearing.errors import TurbobearingError\n"
        "for call in (lambda: turbobearing.studies.sweep('jeffcott-ffrb', [5e4], 'x', duration=1e-3),\n"
        "             lambda: __import__('turbobearing.studies.engine')):\n"
        "    try:\n"
        "        call()\n"
        "    except TurbobearingError as e:\n"
        "        assert 'turbobearing[studies]' in str(e), e\n"
        "    else:\n"
        "        raise AssertionError('no error without the extra')\n"
        "print('ok')\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr


def test_sweep_on_two_workers_gives_the_serial_numbers(serial_sweep, cluster, tmp_path):
    out_s, df_s = serial_sweep
    said = []
    df_c = sweep("jeffcott-ffrb", SPEEDS, tmp_path, scheduler=cluster.scheduler_address, say=said.append, **RUN)
    assert (df_s.status == "completed").all() and len(df_s) == 2 * len(SPEEDS)  # a row per case and bearing
    pd.testing.assert_frame_equal(numbers(df_s), numbers(df_c), check_exact=True)
    hosts = {json.loads(p.read_text())["pid"] for p in (tmp_path / "cases").glob("*/case.json")}
    assert os.getpid() not in hosts  # the cases ran in the worker processes
    from turbobearing.results import Results

    for name in df_s.case.unique():
        with Results(out_s / "cases" / name) as a, Results(tmp_path / "cases" / name) as b:
            assert a.channels == b.channels
            for ch in ("outputs/disc/x", "bearings/left/inner.eps", "rotor/angle"):
                np.testing.assert_array_equal(a.channel(ch), b.channel(ch))
            assert a.attrs["study_case"] == name and json.loads(a.attrs["study_overrides"]) == {}
    assert (tmp_path / "figures" / "spectra_over_speed.png").exists()
    assert any("dashboard" in s for s in said)


def test_a_killed_worker_loses_no_case_and_duplicates_none(cluster, tmp_path):
    speeds = [40000.0, 55000.0, 70000.0, 85000.0]
    killed, said, result = [], [], {}

    def study():
        result["df"] = sweep("jeffcott-ffrb", speeds, tmp_path, duration=0.02, settle=0.0,
                             scheduler=cluster.scheduler_address, say=said.append, figures=False)

    th = threading.Thread(target=study)
    th.start()
    deadline = time.time() + 120
    while not killed and time.time() < deadline and th.is_alive():
        for p in (tmp_path / "cases").glob(".*.partial-*"):  # a case running: its worker's pid is in the name
            pid = int(p.name.split("-")[-2])
            if pid != os.getpid():
                os.kill(pid, signal.SIGKILL)
                killed.append((pid, p.name.split(".partial-")[0][1:]))
                break
        time.sleep(0.05)
    th.join(300)
    assert killed, "no case was seen running"
    df = result["df"]
    pid, name = killed[0]
    assert sorted(df.case.unique()) == sorted(f"{s:06.0f}rpm" for s in speeds)
    assert (df.status == "completed").all() and len(df) == 2 * len(speeds)
    assert sorted(p.name for p in (tmp_path / "cases").iterdir()) == sorted(df.case.unique())  # no partial left
    assert json.loads((tmp_path / "cases" / name / "case.json").read_text())["pid"] != pid  # run again elsewhere


def _diameters_study(out, seed=3, **kw):
    """Ring outer and journal diameters drawn independently: some draws leave no ring wall."""
    return montecarlo("jeffcott-ffrb", 4, seed, ["inner.diameter_mm=uniform(8,13)", "outer.diameter_mm=uniform(8.6,13.09)"],
                      [60000.0], out, workers=0, say=kw.pop("say", lambda s: None), **RUN, **kw)


def test_montecarlo_draws_are_reproducible_and_impossible_draws_are_failed_cases(tmp_path):
    a = _diameters_study(tmp_path / "a")
    b = _diameters_study(tmp_path / "b", figures=False)
    pd.testing.assert_frame_equal(numbers(a), numbers(b), check_exact=True)
    other = draw([Vary.parse("x=uniform(8,13)"), Vary.parse("y=uniform(8.6,13.09)")], [1, 1], 4, 4)
    assert not np.allclose(a.drop_duplicates("case")["inner.diameter_mm"], other[0][:, 0])
    # the draws: numpy's generator of the seed mapped onto the ranges (one column per input)
    u = np.random.default_rng(3).random((4, 2))
    cases = a.drop_duplicates("case")
    np.testing.assert_allclose(cases["inner.diameter_mm"], 8 + 5 * u[:, 0], rtol=1e-14)
    np.testing.assert_allclose(cases["outer.diameter_mm"], 8.6 + (13.09 - 8.6) * u[:, 1], rtol=1e-14)
    # a ring is possible only if its outer diameter exceeds journal + 2 inner clearances (15 um)
    possible = cases["outer.diameter_mm"].to_numpy() > cases["inner.diameter_mm"].to_numpy() + 0.03
    assert possible.any() and not possible.all()  # the seed gives both kinds
    assert ((cases.status == "completed").to_numpy() == possible).all()
    assert cases[~possible].reason.str.contains("ring outer diameter").all()
    # each case's model file holds its inputs and rebuilds its results bit for bit
    from turbobearing.model.loader import parse_model
    from turbobearing.results import Results
    from turbobearing.system.assembly import AssembledSystem
    from turbobearing.system.run import run_to_file

    row = cases[possible].iloc[0]
    d = tmp_path / "a" / "cases" / row.case
    model = parse_model((d / "model.toml").read_text())
    assert all(abs(s.inner.diameter - 1e-3 * row["inner.diameter_mm"]) < 1e-18 for s in model.bearings)
    path, _ = run_to_file(AssembledSystem(model), tmp_path / "again", progress=False)
    with Results(path) as again, Results(d) as orig:
        np.testing.assert_array_equal(again.channel("outputs/disc/y"), orig.channel("outputs/disc/y"))
    assert (tmp_path / "a" / "figures" / "correlation_left_060000rpm.png").exists()


def test_bad_studies_fail_before_any_case_runs(tmp_path):
    grooved = dict(film="reynolds", workers=0, say=lambda s: None, **RUN)
    bad = [
        (lambda: montecarlo("jeffcott-ffrb", 2, 1, ["inner.clearence_um=uniform(10,20)"], [6e4], tmp_path, workers=0, **RUN),
         "did you mean"),
        (lambda: montecarlo("jeffcott-ffrb", 2, 1, ["inner.clearance_um=uniform(20,10)"], [6e4], tmp_path, workers=0, **RUN),
         "lo < hi"),
        (lambda: montecarlo("jeffcott-ffrb", 2, 1, ["inner.clearance_um=gauss(20,10)"], [6e4], tmp_path, workers=0, **RUN),
         "unknown distribution"),
        (lambda: montecarlo("tc-ffrb-grooved", 2, 1, ["inner.axial_groove.depth_um=uniform(2,200)"], [6e4], tmp_path, **grooved),
         "depth = 200 µm is outside the allowed range (0, 150] µm"),
        (lambda: montecarlo("tc-ffrb-grooved", 2, 1, ["inner.axial_groove.depth_um=uniform(2,16)"], [6e4], tmp_path,
                            film="short", workers=0, **RUN), "grooves act only in direct Reynolds films"),
        (lambda: sweep("jeffcott-ffrb", [6e4], tmp_path, set={"operation.speed_rpm": 1.0}, workers=0, **RUN), "set by the study"),
        (lambda: sweep("jeffcott-ffrb", [6e4, 6e4], tmp_path, workers=0, **RUN), "repeat"),
        (lambda: sweep("jeffcott-ffrb", [6e4], tmp_path, workers=0, duration=0.01, revolutions=3), "one of duration"),
    ]
    for call, message in bad:
        with pytest.raises(ParameterError, match=None) as e:
            call()
        assert message in str(e.value), str(e.value)
    assert not (tmp_path / "cases").exists()


def test_a_rerun_skips_finished_cases_and_rebuilds_the_summary(serial_sweep, tmp_path):
    import shutil

    src, df0 = serial_sweep
    out = tmp_path / "study"
    shutil.copytree(src, out)
    shutil.rmtree(out / "cases" / "070000rpm")
    stamps = {p: p.stat().st_mtime_ns for p in (out / "cases").glob("*/results.h5")}  # as if the study had been stopped before it
    (out / "cases" / ".090000rpm.partial-host-1-0").mkdir()  # what a killed run leaves
    (out / "summary.parquet").unlink()
    said = []
    df = sweep("jeffcott-ffrb", SPEEDS, out, workers=0, say=said.append, figures=False, **RUN)
    assert "2 of 3 cases finished before: skipped" in said
    assert sum(s.startswith("[") for s in said) == 1  # one case ran
    pd.testing.assert_frame_equal(numbers(df), numbers(df0), check_exact=True)
    assert pd.read_parquet(out / "summary.parquet").shape == df.shape
    assert len(stamps) == 2 and all(p.stat().st_mtime_ns == t for p, t in stamps.items())  # not rewritten
    assert not list((out / "cases").glob(".*"))
    with pytest.raises(ParameterError, match="holds another study"):
        sweep("jeffcott-ffrb", SPEEDS, out, workers=0, set={"inner.clearance_um": 14.0}, **RUN)


def test_cli_sweep_and_montecarlo(tmp_path):
    from turbobearing.cli import main
    from turbobearing.cli.study import speed_range

    assert speed_range("50000:150000:10000") == [50000.0 + 10000.0 * k for k in range(11)]
    assert speed_range("60000,130000") == [60000.0, 130000.0]
    for bad in ("150000:50000:10000", "5e4:1e5:0", "a:b:c"):
        with pytest.raises(ParameterError):
            speed_range(bad)

    assert main(["sweep", "jeffcott-ffrb", "--speeds", "50000:90000:20000", "--duration", "0.004", "--settle", "0.002",
                 "--out", str(tmp_path / "s"), "--workers", "0"]) == 0
    df = pd.read_csv(tmp_path / "s" / "summary.csv")
    assert sorted(df.speed_rpm.unique()) == SPEEDS and (df.status == "completed").all()
    assert main(["montecarlo", "jeffcott-ffrb", "--samples", "3", "--seed", "5", "--vary", "disc_gmm=uniform(1,2)",
                 "--speeds", "60000", "--duration", "0.004", "--out", str(tmp_path / "m"), "--workers", "0"]) == 2
    assert main(["montecarlo", "jeffcott-ffrb", "--samples", "3", "--seed", "5", "--vary", "body[1].unbalance_gmm=uniform(0.05,0.2)",
                 "--vary", "inner.clearance_um=truncnormal(15,1,13,17)", "--sampling", "lhs",
                 "--speeds", "60000", "--duration", "0.004", "--out", str(tmp_path / "m"), "--workers", "0", "--no-figures"]) == 0
    df = pd.read_parquet(tmp_path / "m" / "summary.parquet")
    assert df.case.nunique() == 3 and df["inner.clearance_um"].between(13, 17).all()
    # a Latin hypercube puts one sample in each third of each input's range
    u = (df.drop_duplicates("case")["body[1].unbalance_gmm"].to_numpy() - 0.05) / 0.15
    assert sorted(np.floor(3 * u).astype(int)) == [0, 1, 2]
    assert not (tmp_path / "m" / "figures").exists()


def test_key_paths_and_grooves():
    import tomllib

    from turbobearing.cosim.toml_write import dumps
    from turbobearing.model.loader import parse_model, read_model_text
    from turbobearing.studies import overrides as ov

    text, _ = read_model_text("tc-ffrb-grooved")
    data = tomllib.loads(text)
    names = lambda path, d=data: [p.name for p in ov.resolve(d, path)]  # noqa: E731
    assert names("inner.axial_groove.depth_um") == ["turbine.inner.axial_groove[0].depth_um", "compressor.inner.axial_groove[0].depth_um"]
    assert names("compressor.inner.clearance_um") == ["compressor.inner.clearance_um"]
    assert names("body[2].mass_kg") == ["body[2].mass_kg"]
    assert names("thermal.ring_conductivity_W_per_mK") == ["turbine.thermal.ring_conductivity_W_per_mK", "compressor.thermal.ring_conductivity_W_per_mK"]
    # four grooves written as four tables: the same model, and each groove its own parameter
    wide = ov.expand_grooves(data)
    assert [b.inner.axial_grooves for b in parse_model(dumps(wide)).bearings] == [b.inner.axial_grooves for b in parse_model(text).bearings]
    assert len(names("turbine.inner.axial_groove.depth_um", wide)) == 4
    doc = ov.apply(wide, {"turbine.inner.axial_groove[2].depth_um": 3.5})
    grooves = parse_model(dumps(doc)).bearings[0].inner.axial_grooves
    assert [round(g.depth * 1e6, 9) for g in grooves] == [8.0, 8.0, 3.5, 8.0]
    with pytest.raises(TurbobearingError):
        ov.resolve(data, "inner.axial_groove[7].depth_um")


def test_correlation_coefficient_and_figure_data(tmp_path):
    from scipy.stats import pearsonr

    from turbobearing.post.correlation import correlation, pearson

    rng = np.random.default_rng(0)
    x = rng.random(20)
    y = 2 * x + 0.3 * rng.random(20)
    assert pearson(x, 3 * x - 1) == pytest.approx(1.0, abs=1e-14)
    assert pearson(x, y) == pytest.approx(pearsonr(x, y).statistic, rel=1e-12)
    y[3] = np.nan  # pairs with a missing value are left out
    assert pearson(x, y) == pytest.approx(pearsonr(np.delete(x, 3), np.delete(y, 3)).statistic, rel=1e-12)
    c = correlation({"x": x, "y": y}, "t")
    back = pd.read_csv(c.to_csv(tmp_path / "r.csv"))
    assert back.loc[0, "y"] == pytest.approx(pearson(x, y), rel=1e-7)
