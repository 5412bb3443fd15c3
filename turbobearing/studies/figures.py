"""The study figures, each a PNG with its CSV data in ``figures/``: spectra over speed for a sweep,
correlation matrices and contour plots for a Monte Carlo study (``turbobearing.post`` does the work)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from turbobearing.studies.case import CASES

FIGURES = "figures"
# the outputs seed 003 correlates with the groove geometry (Figs. 5-8), per bearing
CORRELATED = ("journal_sub2_um", "journal_sub2_hz", "max_eps_inner", "max_eps_outer", "power_loss_W", "ring_speed_ratio")
CONTOURED = ("journal_sub2_um", "max_eps_inner", "max_eps_outer", "power_loss_W")


def _pyplot():
    """pyplot on the file backend (figures are written, never shown)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(obj, stem: Path, made: list, **kw):
    plt = _pyplot()
    stem.parent.mkdir(parents=True, exist_ok=True)
    made.append(obj.to_csv(stem.with_suffix(".csv")))
    out = obj.plot(**kw)
    fig = (out[0][0] if isinstance(out, (list, np.ndarray)) else out).figure
    fig.tight_layout()
    fig.savefig(stem.with_suffix(".png"), dpi=110)
    plt.close(fig)
    made.append(stem.with_suffix(".png"))


def sweep_figures(out, df) -> list[Path]:
    """``figures/spectra_over_speed``: the steady-state whirl spectrum at the main point per speed."""
    from turbobearing.post.speed_spectra import speed_spectra
    from turbobearing.post.steady import SteadyResults, steady_spectrum

    out = Path(out)
    done = df[df.status == "completed"].drop_duplicates("case")
    speeds, spectra, point = [], [], None
    for _, row in done.iterrows():
        rec = json.loads((out / CASES / row.case / "case.json").read_text())
        with SteadyResults(out / CASES / row.case / "results.h5", rec["operation"]["settle_s"]) as res:
            w = steady_spectrum(res)
        point = point or row.point
        speeds.append(row.speed_rpm)
        spectra.append(w)
    made: list = []
    if spectra:
        _save(speed_spectra(speeds, spectra, name=f"{point} whirl", unit="m"), out / FIGURES / "spectra_over_speed", made)
    return made


def input_columns(df) -> list[str]:
    """The varied inputs: the columns between ``reason`` and ``bearing``."""
    cols = list(df.columns)
    return cols[cols.index("reason") + 1: cols.index("bearing")] if "reason" in cols and "bearing" in cols else []


def montecarlo_figures(out, df) -> list[Path]:
    """Per bearing and speed: ``correlation_<bearing>_<speed>rpm`` and ``contour_<bearing>_<speed>rpm``."""
    from turbobearing.post.contour import contour
    from turbobearing.post.correlation import correlation

    out = Path(out)
    inputs = input_columns(df)
    made: list = []
    ok = df[df.status == "completed"]
    bad = df[df.status != "completed"]
    for speed in sorted(df.speed_rpm.dropna().unique()):
        for bearing in [b for b in ok.bearing.dropna().unique()]:
            d = ok[(ok.speed_rpm == speed) & (ok.bearing == bearing)]
            if len(d) < 2:
                continue
            tag = f"{bearing}_{speed:06.0f}rpm"
            cols = {c: d[c].to_numpy(float) for c in (*inputs, *CORRELATED) if c in d}
            cols = {c: v for c, v in cols.items() if np.isfinite(v).sum() >= 2 and np.nanmax(v) > np.nanmin(v)}  # what varies
            _save(correlation(cols, f"{bearing} bearing at {speed:.0f} rpm ({len(d)} samples)"), out / FIGURES / f"correlation_{tag}", made)
            if len(inputs) >= 2 and len(d) >= 4:
                plt = _pyplot()
                b = bad[bad.speed_rpm == speed]
                fig, axs = plt.subplots(2, 2, figsize=(10, 8))
                for a, z in zip(axs.flat, CONTOURED):
                    c = contour(d[inputs[0]], d[inputs[1]], d[z], (inputs[0], inputs[1], z),
                                (b[inputs[0]].to_numpy(float), b[inputs[1]].to_numpy(float)))
                    c.plot(ax=a)
                    made.append(c.to_csv(out / FIGURES / f"contour_{tag}_{z}.csv"))
                fig.suptitle(f"{bearing} bearing at {speed:.0f} rpm", fontsize="medium")
                fig.tight_layout()
                fig.savefig(out / FIGURES / f"contour_{tag}.png", dpi=110)
                plt.close(fig)
                made.append(out / FIGURES / f"contour_{tag}.png")
    return made
