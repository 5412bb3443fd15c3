"""The study's summary table, rebuilt from the case records that exist (``cases/*/case.json``).

One row per case and bearing (a failed case without results: one row with an empty bearing), columns::

    case, sample, seed, speed_rpm, status, reason, <varied inputs by their --vary path>, bearing,
    <the post.steady row keys>, wall_s

Written as ``summary.parquet`` (types kept) and ``summary.csv``.
"""

from __future__ import annotations

import json
from pathlib import Path

from turbobearing.studies.case import CASES, RECORD

SUMMARY = "summary"
_HEAD = ("case", "sample", "seed", "speed_rpm", "status", "reason")


def records(root) -> list[dict]:
    d = Path(root) / CASES
    return [json.loads(p.read_text()) for p in sorted(d.glob(f"*/{RECORD}"))] if d.exists() else []


def summary_table(root):
    """The summary as a pandas DataFrame, sorted by sample, speed and bearing order."""
    import pandas as pd

    rows, inputs = [], []
    for rec in records(root):
        for k in rec.get("inputs", {}):
            if k not in inputs:
                inputs.append(k)
        head = {"case": rec["name"], "sample": rec.get("sample"), "seed": rec.get("seed"), "speed_rpm": rec.get("speed_rpm"),
                "status": rec["status"], "reason": rec.get("reason"), **rec.get("inputs", {})}
        for i, r in enumerate(rec.get("rows") or [{"bearing": None}]):
            rows.append({**head, **r, "bearing_index": i, "wall_s": rec.get("wall_s")})
    df = pd.DataFrame(rows)
    if df.empty:
        return df
    df = df.sort_values(["sample", "speed_rpm", "bearing_index"], na_position="first", kind="stable").drop(columns="bearing_index")
    first = [c for c in (*_HEAD, *inputs, "bearing") if c in df.columns]
    df = df[first + [c for c in df.columns if c not in first]].reset_index(drop=True)
    for c in ("sample", "seed"):
        df[c] = df[c].astype("Int64")
    return df


def write_summary(root):
    """(DataFrame, [written paths]): ``summary.parquet`` and ``summary.csv`` under ``root``."""
    df = summary_table(root)
    root = Path(root)
    paths = [root / f"{SUMMARY}.parquet", root / f"{SUMMARY}.csv"]
    if not df.empty:
        for c in df.columns:  # parquet wants one type per column; None-only columns become float NaN
            if df[c].isna().all():
                df[c] = df[c].astype(float)
        df.to_parquet(paths[0], index=False)
        df.to_csv(paths[1], index=False)
    return df, paths if not df.empty else []
