"""One case of a study: a model file, overrides by key path and a constant-speed operation, run to a
results file by the ordinary run (``system.run.run_to_file``).

A case directory ``cases/<name>/`` holds::

    model.toml    the case's full model file (overrides, film and constant speed written in): its exact inputs
    results.h5    the ordinary results file; run attributes study_case, study_sample, study_seed,
                  study_overrides (JSON), study_settle_s
    case.json     status ("completed" or "failed"), reason, inputs, overrides, operation, host, wall time,
                  integrator statistics and the summary rows (``post.steady.steady_rows``)
    log.txt       what the run said (start, end, warnings, a traceback if it failed)

It is written in a hidden ``cases/.<name>.partial-*`` directory and renamed into place when done, so a
case directory exists only complete; a killed run leaves a partial directory that the next run of the
study removes. A case whose directory exists is not run again: a rerun picks up where a study stopped,
and a case that two workers ran (a worker declared lost that was still running) is kept once.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import time
import traceback
import uuid
import warnings
from dataclasses import asdict, dataclass, field
from pathlib import Path

from turbobearing.errors import ParameterError, TurbobearingError
from turbobearing.studies.overrides import CaseModel

CASES = "cases"
RECORD = "case.json"
MODEL = "model.toml"
LOG = "log.txt"
PARTIAL = ".partial-"
STATUSES = ("completed", "failed")


@dataclass(frozen=True)
class Operation:
    """Constant speed: ``settle_s`` of transient simulated and dropped, then ``duration_s`` analysed."""

    speed_rpm: float
    duration_s: float
    settle_s: float = 0.0
    integrator: str = "rosw"
    rtol: float = 1e-4
    n_modes: int = 8

    @property
    def total_s(self) -> float:
        return self.settle_s + self.duration_s


@dataclass(frozen=True)
class Case:
    """A case: the study's model text, overrides (full parameter name -> value, edge units) and operation.

    ``inputs`` are the varied values under the names the study's table shows; ``sample``/``seed`` tie
    a Monte Carlo case to its draw.
    """

    name: str
    model_text: str
    operation: Operation
    overrides: dict = field(default_factory=dict)
    film: str | None = None
    per_groove: bool = False
    inputs: dict = field(default_factory=dict)
    sample: int | None = None
    seed: int | None = None

    def case_model(self) -> CaseModel:
        op = self.operation
        return CaseModel(self.model_text, dict(self.overrides), op.speed_rpm, op.total_s, self.film, self.per_groove)

    def model_file(self) -> str:
        """The full model file of the case (the ordinary loader checks it when the case is built)."""
        return self.case_model().text()

    def system(self, text: str | None = None, origin: str | None = None):
        """The assembled system of the case (its model file parsed and checked)."""
        from turbobearing.model.loader import parse_model
        from turbobearing.system.assembly import AssembledSystem

        model = parse_model(self.model_file() if text is None else text, origin or f"{CASES}/{self.name}/{MODEL}")
        return AssembledSystem(model, n_modes=self.operation.n_modes)

    def describe(self) -> dict:
        return {"name": self.name, "speed_rpm": self.operation.speed_rpm, "sample": self.sample, "seed": self.seed,
                "inputs": dict(self.inputs), "overrides": dict(self.overrides), "film": self.film,
                "operation": asdict(self.operation)}


def case_dir(root, name) -> Path:
    return Path(root) / CASES / name


def read_record(root, name) -> dict | None:
    """The record of a finished case, None if it has not finished."""
    p = case_dir(root, name) / RECORD
    return json.loads(p.read_text()) if p.exists() else None


def finished(root) -> list[str]:
    """Names of the cases with a record under ``root``."""
    d = Path(root) / CASES
    return sorted(p.parent.name for p in d.glob(f"*/{RECORD}")) if d.exists() else []


def remove_partials(root) -> int:
    """Remove what killed runs left (``cases/.<name>.partial-*``); returns how many."""
    d = Path(root) / CASES
    gone = 0
    for p in (d.glob(f".*{PARTIAL}*") if d.exists() else ()):
        shutil.rmtree(p, ignore_errors=True)
        gone += 1
    return gone


def _attrs(case: Case) -> dict:
    return {"study_case": case.name, "study_sample": -1 if case.sample is None else int(case.sample),
            "study_seed": -1 if case.seed is None else int(case.seed),
            "study_overrides": json.dumps(case.overrides, sort_keys=True), "study_settle_s": case.operation.settle_s}


def run_case(case: Case, root) -> dict:
    """Run ``case`` into ``root/cases/<name>/`` (skipped if it finished before); returns its record.

    A user-level error (invalid model, integration failure, e.g. hard contact) makes a failed case
    with its reason, kept like a completed one. A KeyboardInterrupt leaves no case directory.
    """
    final = case_dir(root, case.name)
    done = read_record(root, case.name)
    if done is not None:
        return done
    tmp = final.parent / f".{case.name}{PARTIAL}{socket.gethostname()}-{os.getpid()}-{uuid.uuid4().hex[:8]}"
    tmp.mkdir(parents=True)
    record = {**case.describe(), "status": "failed", "reason": None, "host": socket.gethostname(), "pid": os.getpid(),
              "started": time.strftime("%Y-%m-%dT%H:%M:%S"), "wall_s": None, "stats": {}, "rows": []}
    t0 = time.perf_counter()
    log = [f"{record['started']} case {case.name} on {record['host']} pid {record['pid']}"]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            text = case.model_file()
            (tmp / MODEL).write_text(text)
            system = case.system(text)
            from turbobearing.system.run import run_to_file

            op = case.operation
            path, stats = run_to_file(system, tmp, integrator=op.integrator, rtol=op.rtol, attrs=_attrs(case), progress=False)
            record["stats"] = stats
            if not stats["complete"]:
                raise KeyboardInterrupt
            from turbobearing.post.steady import SteadyResults, steady_rows

            with SteadyResults(path, op.settle_s) as res:
                record["rows"] = steady_rows(res)
            record["status"] = "completed"
        except KeyboardInterrupt:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        except TurbobearingError as exc:
            record["reason"] = str(exc)
        except Exception as exc:  # a bug is a failed case too: the study goes on and says so
            record["reason"] = f"{type(exc).__name__}: {exc}"
            log.append(traceback.format_exc())
    record["wall_s"] = time.perf_counter() - t0
    log += [f"warning: {w.category.__name__}: {w.message}" for w in caught]
    log.append(f"{time.strftime('%Y-%m-%dT%H:%M:%S')} {record['status']}" + (f": {record['reason']}" if record["reason"] else "")
               + f" ({record['wall_s']:.1f} s)")
    (tmp / LOG).write_text("\n".join(log) + "\n")
    (tmp / RECORD).write_text(json.dumps(record, indent=1, default=_json_default))
    try:
        os.rename(tmp, final)
    except OSError:  # another worker finished the same case first: keep its directory
        shutil.rmtree(tmp, ignore_errors=True)
        done = read_record(root, case.name)
        if done is None:
            raise
        return done
    return json.loads((final / RECORD).read_text())


def progress_line(k, n, rec, elapsed) -> str:
    """``[k/n] name: status in 12.3 s - reason  (elapsed 40 s)``"""
    wall = rec.get("wall_s")
    return (f"[{k}/{n}] {rec['name']}: {rec['status']}" + (f" in {wall:.1f} s" if wall is not None else "")
            + (f" - {rec['reason']}" if rec.get("reason") else "") + f"  (elapsed {elapsed:.0f} s)")


def _json_default(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        raise ParameterError(f"cannot store {v!r} in {RECORD}") from None
