"""Cases on Dask distributed: the one module of the package that imports dask.

An embedded ``LocalCluster`` (one single-threaded worker process per core, or ``workers``) unless a
scheduler address is given: any Dask cluster (dask-jobqueue, Kubernetes, ``dask scheduler`` plus
``dask worker`` by hand) runs the same cases. The workers must import the same turbobearing and see
the study directory and the numba cache (``TURBOBEARING_CACHE``) on a shared disk.

Before the fan-out every worker imports what a case needs (at once), then one worker runs a very short
simulation of the first case, which compiles the numba kernels into the cache once; the other workers
then load them instead of each compiling the same code at the same time. A case whose worker dies (killed, out of memory) is rescheduled by the
scheduler on another worker (``distributed.scheduler.allowed-failures`` times), an exception in the
task machinery is retried ``retries`` times; ``run_case`` itself turns model and integration errors
into failed cases, so those are not retried.
"""

from __future__ import annotations

import os
import tempfile
import time

try:
    import dask  # noqa: F401
    from distributed import Client, LocalCluster, as_completed
except ImportError as exc:  # the optional extra
    from turbobearing.errors import TurbobearingError

    raise TurbobearingError("studies on Dask need the optional extra: pip install 'turbobearing[studies]' "
                            f"(dask[distributed], bokeh, pandas, pyarrow); or run the cases in this process with workers=0 ({exc})") from None

from turbobearing.studies.case import Case, progress_line, run_case


def warm_cache(case: Case) -> float:
    """Simulate ``case`` for a few steps in a scratch directory (compiles its kernels into the cache)."""
    import dataclasses

    from turbobearing.system.run import run_to_file

    t0 = time.perf_counter()
    system = dataclasses.replace(case, operation=dataclasses.replace(case.operation, settle_s=0.0, duration_s=1e-5)).system()
    with tempfile.TemporaryDirectory() as d:
        run_to_file(system, d, integrator=case.operation.integrator, rtol=case.operation.rtol, progress=False)
    return time.perf_counter() - t0


def import_case_modules() -> None:
    """What a case imports (rotor, bearings, films, integrators, post-processing): on every worker at
    once, before the cases, so no case waits for its worker's imports."""
    from turbobearing.post import steady  # noqa: F401
    from turbobearing.system import assembly, run  # noqa: F401


def _client(scheduler, workers, say):
    if scheduler:
        client = Client(scheduler)
        cluster = None
    else:
        n = workers or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0")
        client = Client(cluster)
    link = getattr(client, "dashboard_link", None)
    where = f"scheduler {scheduler}" if scheduler else f"local cluster of {len(client.scheduler_info()['workers'])} workers"
    say(f"dask: {where}" + (f", dashboard {link}" if link else ""))
    return client, cluster


def run_distributed(cases: list[Case], root, scheduler=None, workers=None, retries=2, say=print) -> list[dict]:
    """Records of ``cases`` run on Dask, in the order of ``cases``."""
    client, cluster = _client(scheduler, workers, say)
    try:
        if cases:
            client.run(import_case_modules)
            try:
                # every worker loads the compiled kernels before the cases (a cold cache compiles once per
                # worker, concurrently); a worker left cold loads them inside its first case, seconds the
                # other worker spends on cases
                warm = [client.submit(warm_cache, cases[0], workers=[w], allow_other_workers=False, pure=False)
                        for w in client.scheduler_info()["workers"]]
                walls = client.gather(warm)
                say(f"numba cache warm ({max(walls):.1f} s on {len(walls)} workers)")
            except Exception as exc:  # e.g. the first case is invalid: it fails as a case below, with its reason
                say(f"numba cache warm-up skipped ({type(exc).__name__}: {exc}); the workers compile as they go")
        futures = {client.submit(run_case, c, str(root), key=f"case-{c.name}-{os.urandom(4).hex()}", pure=False,
                                 retries=retries): c for c in cases}
        records = {}
        t0 = time.perf_counter()
        for k, fut in enumerate(as_completed(futures), 1):
            case = futures[fut]
            try:
                rec = fut.result()
            except Exception as exc:  # the worker died more often than allowed, or the task machinery broke
                rec = {**case.describe(), "status": "lost", "reason": f"{type(exc).__name__}: {exc}", "rows": []}
            records[case.name] = rec
            say(progress_line(k, len(cases), rec, time.perf_counter() - t0))
        return [records[c.name] for c in cases]
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
