"""The run summary of ``turbobearing report``: a JSON-ready dict of the numbers an engineer checks first.

Keys carry their units; a quantity the file does not hold is left out, one that is undefined (no
window) is null. Layout::

    file, complete, end_reason, model, duration_s, samples, speed_range_rpm: [lo, hi],
    revolutions_per_window
    point                         the output point the top-level vibration keys refer to
    max_p2p_um, max_p2p_speed_rpm Eq. 24 peak-to-peak at ``point``: largest window value and its speed
    points: {<point>: {max_p2p_um, max_p2p_speed_rpm, max_1x_um, max_1x_speed_rpm}}   (1× forward whirl)
    subsynchronous: {point, classified_by: "ring speed" | "frequency order",
                     sub1: {windows, frequency_ratio_range: [lo, hi], frequency_range_hz: [lo, hi],
                            max_amplitude_um, max_amplitude_speed_rpm, speed_range_rpm: [lo, hi]},
                     sub2: {...}}     ranges over the windows where the component was found
    per bearing, {<bearing>: {"inner": v, "outer": v}} over all windows:
        max_eps, min_h_min_um, min_h_min_sigma, max_p_max_MPa, max_temperature_C
    mean_power_loss_W: {<bearing>: {inner, outer, total}}     time mean over the whole record
    mean_oil_flow_l_per_min: {<bearing>: v}
    ring_speed_ratio_range: {<bearing>: [lo, hi]}              of the window means
    max_journal_velocity_mm_per_s: {<bearing>: v}              largest window velocity amplitude
    max_housing_force_N: {<bearing>: v}                        largest |F| incl. the static load
    max_housing_force_amplitude_N: {<bearing>: v}              largest excursion from the window mean
    stats: the integrator statistics of the file
"""

from __future__ import annotations

import math

import numpy as np

from turbobearing.post.display import shown
from turbobearing.units import RPM


def _f(v):
    v = float(v)
    return v if math.isfinite(v) else None


def _peak(values, speed_rpm, scale=1.0):
    v = np.asarray(values, float)
    if not np.isfinite(v).any():
        return None, None
    k = int(np.nanargmax(v))
    return _f(scale * v[k]), _f(speed_rpm[k])


def _nan_extreme(fn, v):
    v = np.asarray(v, float)
    return _f(fn(v)) if np.isfinite(v).any() else None


def main_point(points):
    return "compressor_nose" if "compressor_nose" in points else (points[0] if points else None)


def summarize(res, p2p: dict, sync: dict, sub=None, tribology: dict | None = None, velocity: dict | None = None,
              housing: dict | None = None, revolutions=10.0, point=None) -> dict:
    """Summary from analyses already made: ``p2p``/``sync`` {point: VectorAmplitude/Synchronous},
    ``sub`` a Subsynchronous of ``point``, ``tribology``/``velocity``/``housing`` {bearing: result}."""
    sp = res.speed
    out = {"file": str(res.path), "complete": res.complete, "end_reason": res.end_reason, "model": res.attrs.get("model"),
           "duration_s": _f(res.duration), "samples": int(res.n_samples),
           "speed_range_rpm": [_nan_extreme(np.nanmin, sp / RPM), _nan_extreme(np.nanmax, sp / RPM)],
           "revolutions_per_window": revolutions}
    point = point or main_point(list(p2p))
    if point is not None and point in p2p:
        out["point"] = point
        out["max_p2p_um"], out["max_p2p_speed_rpm"] = _peak(p2p[point].p2p, p2p[point].speed_rpm, 1e6)
    pts = {}
    for p, a in p2p.items():
        d = dict(zip(("max_p2p_um", "max_p2p_speed_rpm"), _peak(a.p2p, a.speed_rpm, 1e6)))
        if p in sync:
            d.update(zip(("max_1x_um", "max_1x_speed_rpm"), _peak(np.abs(sync[p].forward), sync[p].speed_rpm, 1e6)))
        pts[p] = d
    if pts:
        out["points"] = pts
    if sub is not None:
        out["subsynchronous"] = {"point": point, "classified_by": sub.classified_by,
                                 "sub1": sub.component("sub1"), "sub2": sub.component("sub2")}
    tribology = tribology or {}

    def per_film(key, q, stat, fn):
        d = {}
        for b, tr in tribology.items():
            e = {}
            for film in ("inner", "outer"):
                name = f"{film}.{q}"
                if name in tr.stats:
                    e[film] = _nan_extreme(fn, shown(tr.units[name])(tr.stats[name][stat]))
            if e:
                d[b] = e
        if d:
            out[key] = d

    per_film("max_eps", "eps", "max", np.nanmax)
    per_film("min_h_min_um", "h_min", "min", np.nanmin)
    per_film("min_h_min_sigma", "h_min_sigma", "min", np.nanmin)
    per_film("max_p_max_MPa", "p_max", "max", np.nanmax)
    per_film("max_temperature_C", "temperature", "max", np.nanmax)
    # ball bearings: per race (inner, outer); max_p_max_MPa and min_h_min_um above are the Hertz
    # pressure and the minimum EHL film there
    per_film("min_h_central_um", "h_central", "min", np.nanmin)
    per_film("min_lambda", "lambda", "min", np.nanmin)
    per_film("max_srr", "srr", "max", np.nanmax)
    per_film("max_flash_temperature_C", "flash_temperature", "max", np.nanmax)
    per_film("max_ball_load_N", "load", "max", np.nanmax)
    loss, flow, ratio = {}, {}, {}
    t = res.time
    for b in tribology:
        e = {}
        for key, q in (("inner", "inner.power_loss"), ("outer", "outer.power_loss"), ("total", "power_loss")):
            ch = f"bearings/{b}/{q}"
            if res.has(ch):
                e[key] = _time_mean(t, res.channel(ch))
        if e:
            loss[b] = e
        if res.has(f"bearings/{b}/oil_flow"):
            flow[b] = _f(6e4 * _time_mean(t, res.channel(f"bearings/{b}/oil_flow")))
        tr = tribology[b]
        if "ring.speed_ratio" in tr.stats:
            m = tr.stats["ring.speed_ratio"]["mean"]
            ratio[b] = [_nan_extreme(np.nanmin, m), _nan_extreme(np.nanmax, m)]
    for key, d in (("mean_power_loss_W", loss), ("mean_oil_flow_l_per_min", flow), ("ring_speed_ratio_range", ratio)):
        if d:
            out[key] = d
    if velocity:
        out["max_journal_velocity_mm_per_s"] = {b: _peak(v.radial, v.speed_rpm, 1e3)[0] for b, v in velocity.items()}
    if housing:
        out["max_housing_force_N"] = {b: _peak(h.max_abs, h.speed_rpm)[0] for b, h in housing.items()}
        out["max_housing_force_amplitude_N"] = {b: _peak(h.radial, h.speed_rpm)[0] for b, h in housing.items()}
    out["stats"] = res.stats
    return out


def _time_mean(t, v):
    ok = np.isfinite(v)
    if ok.sum() < 2:
        return _f(np.nanmean(v)) if ok.any() else None
    from scipy.integrate import trapezoid

    return _f(trapezoid(v[ok], t[ok]) / (t[ok][-1] - t[ok][0]))


def analyse(res, points=None, revolutions=10.0, sub_duration=0.05):
    """Every analysis the report needs, each once: a dict of results keyed like ``summarize``'s args."""
    points = list(points) if points else res.points
    p2p = {p: res.p2p_vs_speed(p, revolutions) for p in points}
    sync = {p: res.synchronous(p, revolutions) for p in points}
    point = main_point(points)
    sub = res.subsynchronous(point, duration=sub_duration) if point is not None else None
    tribo = {b: res.tribology_vs_speed(b, revolutions) for b in res.bearings}
    vel = {b: res.velocity_vs_speed(b, revolutions) for b in res.bearings if res.has(f"bearings/{b}/journal.vx") and res.has(f"bearings/{b}/journal.vy")}
    hous = {b: res.housing_force_vs_speed(b, revolutions) for b in res.bearings
            if res.has(f"bearings/{b}/housing_force.x") and res.has(f"bearings/{b}/housing_force.y")}
    return {"p2p": p2p, "sync": sync, "sub": sub, "tribology": tribo, "velocity": vel, "housing": hous, "point": point}


def summary(res, points=None, revolutions=10.0, sub_duration=0.05) -> dict:
    a = analyse(res, points, revolutions, sub_duration)
    return summarize(res, a["p2p"], a["sync"], a["sub"], a["tribology"], a["velocity"], a["housing"], revolutions, a["point"])


def format_summary(s: dict) -> str:
    """A few lines for the terminal."""
    def r(v, fmt="{:.3g}"):
        return "-" if v is None else fmt.format(v)

    lines = [f"{s['file']}: {s.get('model') or 'model ?'}, {r(s['duration_s'])} s, {s['samples']} samples, "
             f"{r(s['speed_range_rpm'][0], '{:.0f}')} ... {r(s['speed_range_rpm'][1], '{:.0f}')} rpm"
             + ("" if s["complete"] else "  (INCOMPLETE)")]
    for p, d in s.get("points", {}).items():
        lines.append(f"  {p}: p2p max {r(d.get('max_p2p_um'))} µm at {r(d.get('max_p2p_speed_rpm'), '{:.0f}')} rpm; "
                     f"1x max {r(d.get('max_1x_um'))} µm at {r(d.get('max_1x_speed_rpm'), '{:.0f}')} rpm")
    sub = s.get("subsynchronous")
    if sub:
        for k in ("sub1", "sub2"):
            c = sub[k]
            if c["windows"]:
                lo, hi = c["frequency_ratio_range"]
                lines.append(f"  {k} at {sub['point']} ({sub['classified_by']}): {lo:.3f} ... {hi:.3f} x shaft, "
                             f"max {r(c['max_amplitude_um'])} µm at {r(c['max_amplitude_speed_rpm'], '{:.0f}')} rpm ({c['windows']} windows)")
            else:
                lines.append(f"  {k} at {sub['point']}: not found")
    for b in sorted(set().union(*(s.get(k, {}) for k in ("max_eps", "min_h_min_um", "max_temperature_C", "mean_power_loss_W")))):
        eps = s.get("max_eps", {}).get(b, {})
        hm = s.get("min_h_min_um", {}).get(b, {})
        tc = s.get("max_temperature_C", {}).get(b, {})
        pl = s.get("mean_power_loss_W", {}).get(b, {})
        rr = s.get("ring_speed_ratio_range", {}).get(b)
        lam = s.get("min_lambda", {}).get(b)
        if lam:  # a ball bearing: its races' Hertz pressure, EHL film, Λ and slide-to-roll ratio
            pm = s.get("max_p_max_MPa", {}).get(b, {})
            srr = s.get("max_srr", {}).get(b, {})
            gpa = {k: None if v is None else 1e-3 * v for k, v in pm.items()}
            lines.append(f"  bearing {b}: Hertz p_max max {r(gpa.get('inner'))}/{r(gpa.get('outer'))} GPa, "
                         f"h_min min {r(hm.get('inner'))}/{r(hm.get('outer'))} µm, Λ min {r(lam.get('inner'))}/"
                         f"{r(lam.get('outer'))}, SRR max {r(srr.get('inner'))}/{r(srr.get('outer'))} (inner/outer race), "
                         f"power loss {r(pl.get('total'))} W")
            continue
        lines.append(f"  bearing {b}: eps max {r(eps.get('inner'))}/{r(eps.get('outer'))}, h_min min {r(hm.get('inner'))}/{r(hm.get('outer'))} µm, "
                     f"T max {r(tc.get('inner'), '{:.1f}')}/{r(tc.get('outer'), '{:.1f}')} °C (inner/outer), "
                     f"power loss {r(pl.get('total'))} W"
                     + (f", ring speed ratio {r(rr[0])} ... {r(rr[1])}" if rr else ""))
    return "\n".join(lines)
