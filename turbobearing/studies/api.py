"""``sweep`` and ``montecarlo``: the study as cases, checked before any runs, run, summarised.

Both return the summary table (``studies.table``) as a pandas DataFrame and leave in ``out``::

    study.json                  the study's definition (what the command line or call asked for)
    cases/<name>/               one directory per case (``studies.case``)
    summary.parquet, .csv       one row per case and bearing
    figures/                    sweep: spectra over speed (seed 003 Fig. 3);
                                montecarlo: correlation matrices per bearing and speed (Figs. 5-8),
                                contours of the outputs over two varied inputs (Fig. 4)

Everything a user can get wrong (an unknown key path, an impossible range, a distribution whose
bounds make the model invalid, a directory holding another study) is an error before any case runs.
``workers=0`` runs the cases one after another in this process, without Dask.
"""

from __future__ import annotations

import json
import math
import time
import tomllib
from pathlib import Path

from turbobearing.errors import ParameterError, TurbobearingError, check_range
from turbobearing.studies import overrides as ov
from turbobearing.studies.case import MODEL, Case, Operation, case_dir, progress_line, read_record, remove_partials, run_case
from turbobearing.studies.sampling import Vary, draw

STUDY = "study.json"


def _base(model):
    """(text, origin, document) of a built-in name or file path, or of a model text."""
    from turbobearing.model.loader import parse_model, read_model_text

    if isinstance(model, str) and "\n" in model:
        text, origin = model, "<model text>"
    else:
        text, origin = read_model_text(model)
    parse_model(text, origin)  # the study's model itself must be valid
    return text, origin, tomllib.loads(text)


def _document_with_film(data, film, per_groove):
    import copy

    d = ov.expand_grooves(data) if per_groove else copy.deepcopy(data)
    ov.set_film(d, film)
    return d


def _fixed(data, settings: dict | None) -> tuple[dict, dict]:
    """({full name: value}, {path: value}) of the overrides every case gets."""
    out, shown = {}, {}
    for path, value in (settings or {}).items():
        v = check_range(f"--set {path}", value)
        params = ov.resolve(data, path)
        ov.check_grooves_modelled(data, params, f"--set {path}")
        for p in params:
            out[p.name] = v
        shown[path] = v
    return out, shown


def _operation(speed, duration, revolutions, settle, integrator, rtol, n_modes) -> Operation:
    check_range("speed", speed, 0.0, lo_inclusive=False, unit=" rpm")
    if (duration is None) == (revolutions is None):
        raise ParameterError("give one of duration (s) or revolutions")
    if duration is not None:
        dur = check_range("duration", duration, 0.0, lo_inclusive=False, unit=" s")
    else:
        dur = check_range("revolutions", revolutions, 0.0, lo_inclusive=False) * 60.0 / speed
    check_range("settle", settle, 0.0, unit=" s")
    check_range("rtol", rtol, 1e-10, 1e-1)
    if int(n_modes) < 2:
        raise ParameterError(f"n_modes = {n_modes} must be >= 2")
    return Operation(float(speed), dur, float(settle), integrator, float(rtol), int(n_modes))


def speed_name(speed) -> str:
    return f"{speed:06.0f}rpm"


def _check_speeds(speeds):
    speeds = [float(s) for s in speeds]
    if not speeds:
        raise ParameterError("a study needs at least one speed")
    if len(set(speeds)) != len(speeds):
        raise ParameterError(f"speeds {speeds} repeat a speed")
    return speeds


def _check_case(case: Case, what: str) -> None:
    """Build the case's system (model file parsed and checked, films packed) or say why not."""
    try:
        case.system(origin="the case's model")
    except TurbobearingError as exc:
        raise ParameterError(f"{what}: {exc}") from None


def _check_directory(out: Path, cases: list[Case]) -> None:
    """A case directory that exists must hold this case: same model file, or the study is another one."""
    for c in cases:
        rec = read_record(out, c.name)
        if rec is None:
            continue
        stored = case_dir(out, c.name) / MODEL
        if stored.exists() and stored.read_text() != c.model_file():
            raise ParameterError(f"{out} holds another study: case {c.name} was run with other inputs "
                                 f"({stored} differs); give another --out or remove that directory")


def run_cases(cases: list[Case], out, scheduler=None, workers=None, retries=2, say=print) -> list[dict]:
    """Records of all ``cases`` (finished ones read back, the rest run): serially for ``workers=0``,
    else on Dask (``studies.engine``)."""
    out = Path(out)
    remove_partials(out)
    todo = [c for c in cases if read_record(out, c.name) is None]
    if len(todo) < len(cases):
        say(f"{len(cases) - len(todo)} of {len(cases)} cases finished before: skipped")
    if workers == 0 and scheduler is None:
        t0 = time.perf_counter()
        for k, c in enumerate(todo, 1):
            say(progress_line(k, len(todo), run_case(c, out), time.perf_counter() - t0))
    elif todo:
        from turbobearing.studies.engine import run_distributed

        run_distributed(todo, out, scheduler=scheduler, workers=workers, retries=retries, say=say)
    remove_partials(out)
    return [read_record(out, c.name) or {**c.describe(), "status": "lost", "rows": []} for c in cases]


def _finish(out: Path, definition: dict, cases, scheduler, workers, retries, figures, say, kind):
    import pandas  # noqa: F401  (the table needs the studies extra; say so before running anything)

    _check_directory(out, cases)
    out.mkdir(parents=True, exist_ok=True)
    (out / STUDY).write_text(json.dumps({**definition, "cases": [c.name for c in cases]}, indent=1))
    recs = run_cases(cases, out, scheduler, workers, retries, say)
    from turbobearing.studies.table import write_summary

    df, paths = write_summary(out)
    n_ok = sum(r["status"] == "completed" for r in recs)
    say(f"{n_ok} of {len(recs)} cases completed" + (f", {len(recs) - n_ok} failed or lost (see the reason column)" if n_ok < len(recs) else "")
        + ("; summary " + ", ".join(map(str, paths)) if paths else ""))
    if figures and not df.empty:
        from turbobearing.studies import figures as fig

        made = fig.sweep_figures(out, df) if kind == "sweep" else fig.montecarlo_figures(out, df)
        if made:
            say(f"figures in {out / fig.FIGURES}: {len(made)} files")
    return df


def _require_pandas():
    try:
        import pandas  # noqa: F401
    except ImportError:
        raise TurbobearingError("studies need the optional extra: pip install 'turbobearing[studies]' (dask[distributed], pandas, pyarrow)") from None


def sweep(model, speeds_rpm, out, duration=None, revolutions=None, settle=0.0, film=None, set=None, scheduler=None,
          workers=None, integrator="rosw", rtol=1e-4, n_modes=8, retries=2, figures=True, say=print):
    """One constant-speed case per speed; returns the summary DataFrame (see the module docstring).

    ``duration`` (s) or ``revolutions`` is the steady record analysed after ``settle`` s of transient;
    ``set`` {key path: value} overrides the model in every case; ``film`` sets every film's model.
    """
    _require_pandas()
    text, origin, data = _base(model)
    speeds = _check_speeds(speeds_rpm)
    fixed, shown = _fixed(_document_with_film(data, film, False), set)
    cases = [Case(speed_name(s), text, _operation(s, duration, revolutions, settle, integrator, rtol, n_modes), fixed, film)
             for s in speeds]
    _check_case(cases[0], "the sweep's model")
    definition = {"kind": "sweep", "model": origin, "speeds_rpm": speeds, "duration_s": duration, "revolutions": revolutions,
                  "settle_s": settle, "film": film, "set": shown, "integrator": integrator, "rtol": rtol, "n_modes": n_modes}
    return _finish(Path(out), definition, cases, scheduler, workers, retries, figures, say, "sweep")


def montecarlo(model, samples, seed, vary, speeds_rpm, out, duration=None, revolutions=None, settle=0.0, film=None,
               per_groove=False, sampling="random", set=None, scheduler=None, workers=None, integrator="rosw", rtol=1e-4,
               n_modes=8, retries=2, figures=True, say=print):
    """``samples`` draws of the ``vary`` inputs (``"PATH=DIST(args)"`` strings or ``Vary``), each run at
    every speed; returns the summary DataFrame. ``per_groove`` draws every axial groove of a bearing
    independently (seed 003 drew one depth and arc for all grooves)."""
    _require_pandas()
    text, origin, data = _base(model)
    speeds = _check_speeds(speeds_rpm)
    samples = int(check_range("--samples", samples, 1))
    seed = int(check_range("--seed", seed, 0))
    varies = [v if isinstance(v, Vary) else Vary.parse(v) for v in vary]
    if not varies:
        raise ParameterError("a Monte Carlo study needs at least one --vary")
    doc = _document_with_film(data, film, per_groove)
    fixed, shown = _fixed(doc, set)
    ops = {s: _operation(s, duration, revolutions, settle, integrator, rtol, n_modes) for s in speeds}
    groups = []  # per Vary: [(column name, [full parameter names])] of independent draws
    seen = {}
    for v in varies:
        params = ov.resolve(doc, v.path)
        ov.check_grooves_modelled(doc, params, f"--vary {v}")
        for p in params:
            if p.name in seen or p.name in fixed:
                raise ParameterError(f"--vary {v}: {p.name} is also set by {seen.get(p.name, '--set')}")
            seen[p.name] = f"--vary {v}"
        if per_groove:
            by = {}
            for p in params:
                by.setdefault(ov.groove_of(p.name) or "", []).append(p.name)
            groups.append([(f"{g}.{v.path.split('.')[-1]}" if g else v.path, names) for g, names in by.items()])
        else:
            groups.append([(v.path, [p.name for p in params])])
        for bound in v.extremes():  # the distribution's bounds must give valid models
            probe = Case("bounds", text, ops[speeds[0]], {**fixed, **{n: bound for _, ns in groups[-1] for n in ns}}, film, per_groove)
            _check_case(probe, f"--vary {v} at {bound:g}")
    values = draw(varies, [len(g) for g in groups], samples, seed, sampling)
    cases = []
    for i in range(samples):
        inputs, over = {}, dict(fixed)
        for g, vals in zip(groups, values):
            for (col, names), x in zip(g, vals[i]):
                x = float(x)
                inputs[col] = x
                over.update({n: x for n in names})
        for s in speeds:
            cases.append(Case(f"s{i:04d}_{speed_name(s)}", text, ops[s], over, film, per_groove, inputs, i, seed))
    if not all(math.isfinite(x) for c in cases for x in c.inputs.values()):
        raise ParameterError("a distribution gave a non-finite value")
    definition = {"kind": "montecarlo", "model": origin, "samples": samples, "seed": seed, "vary": [str(v) for v in varies],
                  "per_groove": per_groove, "sampling": sampling, "speeds_rpm": speeds, "duration_s": duration,
                  "revolutions": revolutions, "settle_s": settle, "film": film, "set": shown, "integrator": integrator,
                  "rtol": rtol, "n_modes": n_modes}
    return _finish(Path(out), definition, cases, scheduler, workers, retries, figures, say, "montecarlo")
