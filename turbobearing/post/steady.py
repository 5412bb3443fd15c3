"""The steady-state part of a constant-speed run and its summary row (one per bearing) for a study table.

``SteadyResults(path, settle)`` is a results file whose records start ``settle`` seconds after its
first sample (the transient from the initial state dropped, as seed 003 drops it), so every analysis
of ``Results`` applies to the steady state alone. ``steady_rows`` reads the numbers of
``post.summary`` (nose peak-to-peak and 1×, ε, h_min, temperatures, mean power loss), the
sub-synchronous components of ``post.subsync`` over the whole steady record (one spectral window:
the finest resolution the record allows) at the main output point and at each journal, the time-mean
ring speed ratio and the contact flags.

Row keys (edge units in the names; None where a quantity is undefined or the file lacks it)::

    bearing, record_s, revolutions, point, p2p_um, sync_1x_um,
    sub1_um, sub1_hz, sub1_ratio, sub2_um, sub2_hz, sub2_ratio       at ``point``
    journal_sub1_um, journal_sub1_hz, journal_sub2_um, journal_sub2_hz   at the bearing's journal
    max_eps_inner, max_eps_outer, min_h_min_inner_um, min_h_min_outer_um,
    max_T_inner_C, max_T_outer_C, power_loss_W, power_loss_inner_W, power_loss_outer_W,
    ring_speed_ratio, contact_inner, contact_outer
"""

from __future__ import annotations

import math

import numpy as np

from turbobearing.errors import ParameterError
from turbobearing.results import TIME, Results


class SteadyResults(Results):
    """A results file seen from ``settle`` seconds after its first sample on."""

    def __init__(self, path, settle=0.0):
        super().__init__(path)
        if not settle >= 0.0:
            raise ParameterError(f"settle = {settle!r} s must be >= 0")
        t = np.asarray(self._f[TIME][: self._n], dtype=float)
        self.settle = float(settle)
        self._k0 = int(np.searchsorted(t, t[0] + settle)) if t.size else 0
        if self._k0 >= self._n - 1:
            raise ParameterError(f"{self.path}: the record ({t[-1] - t[0] if t.size else 0:.4g} s) ends before the "
                                 f"settling time {settle:g} s: nothing steady to analyse")

    @property
    def n_samples(self) -> int:
        return self._n - self._k0

    def _load(self, name):
        v = self._cache.get(name)
        if v is None:
            v = np.asarray(self._f[name][self._k0: self._n], dtype=np.float64)
            v.flags.writeable = False
            self._cache[name] = v
        return v


def _num(v):
    return None if v is None or not math.isfinite(float(v)) else float(v)


def _component(c: dict, key: str) -> tuple:
    """(amplitude µm, frequency Hz, frequency ratio) of a ``Subsynchronous.component`` dict."""
    if not c or not c.get("windows"):
        return None, None, None
    return (_num(c.get(key)), _num(np.mean(c["frequency_range_hz"])), _num(np.mean(c["frequency_ratio_range"])))


def _flag(res, channel):
    return bool(np.nanmax(res.channel(channel)) > 0.0) if res.has(channel) else None


def steady_rows(res: SteadyResults, revolutions=10.0) -> list[dict]:
    """One summary row per bearing of the steady record (keys in the module docstring); peak-to-peak
    and 1x over windows of ``revolutions`` (fewer if the record holds fewer, at least one)."""
    record = float(res.time[-1] - res.time[0])
    turns = float(res.angle[-1] - res.angle[0]) / (2 * math.pi)
    revolutions = max(1.0, min(revolutions, math.floor(turns)))
    window = 0.999 * record  # the sub-synchronous window: all of it (a hair less, so it fits)
    s = res.summary(revolutions=revolutions, sub_duration=window)
    point = s.get("point")
    head = {"record_s": record, "revolutions": turns, "point": point, "p2p_um": _num(s.get("max_p2p_um")),
            "sync_1x_um": _num(s.get("points", {}).get(point, {}).get("max_1x_um")) if point else None}
    sub = s.get("subsynchronous") or {}
    for k in ("sub1", "sub2"):
        head[f"{k}_um"], head[f"{k}_hz"], head[f"{k}_ratio"] = _component(sub.get(k), "max_amplitude_um")
    rows = []
    for b in res.bearings:
        row = {"bearing": b, **head}
        journal = res.subsynchronous(b, duration=window, bearing=b) if b in res.bearings and res.has(f"bearings/{b}/journal.x") else None
        for k in ("sub1", "sub2"):
            amp, hz, _ = _component(journal.component(k) if journal is not None else None, "max_amplitude_um")
            row[f"journal_{k}_um"], row[f"journal_{k}_hz"] = amp, hz
        for film in ("inner", "outer"):
            row[f"max_eps_{film}"] = _num(s.get("max_eps", {}).get(b, {}).get(film))
            row[f"min_h_min_{film}_um"] = _num(s.get("min_h_min_um", {}).get(b, {}).get(film))
            row[f"max_T_{film}_C"] = _num(s.get("max_temperature_C", {}).get(b, {}).get(film))
        loss = s.get("mean_power_loss_W", {}).get(b, {})
        row["power_loss_W"] = _num(loss.get("total"))
        row["power_loss_inner_W"] = _num(loss.get("inner"))
        row["power_loss_outer_W"] = _num(loss.get("outer"))
        ch = f"bearings/{b}/ring.speed_ratio"
        row["ring_speed_ratio"] = _num(np.mean(res.channel(ch))) if res.has(ch) else None
        row["contact_inner"] = _flag(res, f"bearings/{b}/inner.contact")
        row["contact_outer"] = _flag(res, f"bearings/{b}/outer.contact")
        rows.append(row)
    return rows


def steady_spectrum(res: SteadyResults, point=None):
    """The whirl spectrum (``post.spectrum.Waterfall`` of one window) of the steady record at ``point``."""
    from turbobearing.post.summary import main_point

    point = point or main_point(res.points)
    record = float(res.time[-1] - res.time[0])
    return res.whirl_waterfall(point, duration=0.999 * record, overlap=0.5)
