"""Studies at scale: constant-speed sweeps and Monte Carlo over model parameters, one case per Dask
task, resumable.

    from turbobearing.studies import sweep, montecarlo
    df = sweep("tc-ffrb", range(50000, 150001, 10000), out="sweep", duration=0.15, settle=0.05)
    df = montecarlo("tc-ffrb-grooved", samples=60, seed=1, speeds_rpm=[60000, 130000], out="mc",
                    vary=["inner.axial_groove.depth_um=uniform(2,16)", "inner.axial_groove.arc_deg=uniform(10,40)"],
                    duration=0.15, settle=0.05)

A case (``case.Case``: model text, overrides by key path, constant-speed operation) is run by
``case.run_case`` through the ordinary run to its own results file; ``api`` builds and checks the
cases, ``engine`` (the only module importing dask) runs them on a cluster, ``table`` rebuilds the
summary from the case records, ``figures`` draws them. Dask, pandas and pyarrow are the optional extra
``studies``; nothing here imports them until a study runs. Names are imported on first use.
"""

import importlib

_EXPORTS = {
    "sweep": "api", "montecarlo": "api", "run_cases": "api",
    "Case": "case", "Operation": "case", "run_case": "case",
    "Vary": "sampling",
    "summary_table": "table",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"turbobearing.studies.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module 'turbobearing.studies' has no attribute {name!r}")
