"""Campbell diagram: damped frequencies over spin speed, branches tracked by mode shape; critical speeds.

Branches start as the lowest ``n_modes`` modes at the first speed.  From one speed to the next, modes are
assigned to branches by solving the assignment problem on the cost ``(1 − MAC) + |Δf|/f`` between the
previous and the new complex physical mode shapes, so that branches keep their identity through
crossings (a forward mode rising through a backward one).  Critical speeds are the speeds where a branch
crosses the excitation line ``f = h·Ω/2π`` (h = 1 for unbalance), linearly interpolated between samples;
by default only forward lateral branches count (unbalance excites forward whirl in isotropic bearings).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import linear_sum_assignment

from turbobearing.errors import ParameterError, check_range
from turbobearing.rotor.modes import MAX_DAMPING_RATIO, RIGID_TOL_HZ, mac, modal_analysis
from turbobearing.units import RPM



@dataclass
class CriticalSpeed:
    speed: float  # rad/s
    frequency_hz: float
    branch: int
    whirl: str
    kind: str
    harmonic: float

    @property
    def speed_rpm(self) -> float:
        return self.speed / RPM

    def to_dict(self) -> dict:
        return {"speed_rad_per_s": float(self.speed), "speed_rpm": float(self.speed_rpm),
                "frequency_hz": float(self.frequency_hz), "branch": int(self.branch), "whirl": self.whirl,
                "kind": self.kind, "harmonic": float(self.harmonic)}


def _json_float(v):
    return None if not np.isfinite(v) else float(v)


@dataclass
class CampbellResult:
    """Branch data: arrays of shape (n_speeds, n_branches); NaN / '' where a branch was lost."""

    speeds: np.ndarray  # rad/s
    frequency_hz: np.ndarray
    log_dec: np.ndarray
    whirl: np.ndarray  # str
    kind: np.ndarray  # str
    critical_speeds: list[CriticalSpeed] = field(default_factory=list)
    harmonic: float = 1.0

    @property
    def speeds_rpm(self) -> np.ndarray:
        return self.speeds / RPM

    @property
    def n_branches(self) -> int:
        return self.frequency_hz.shape[1]

    def branch_whirl(self, j: int) -> str:
        """Most frequent whirl label of branch j over the speed range."""
        labels = [w for w in self.whirl[:, j] if w]
        return max(set(labels), key=labels.count) if labels else ""

    def to_dict(self) -> dict:
        return {
            "speeds_rad_per_s": self.speeds.tolist(),
            "speeds_rpm": self.speeds_rpm.tolist(),
            "harmonic": float(self.harmonic),
            "branches": [
                {
                    "frequency_hz": [_json_float(v) for v in self.frequency_hz[:, j]],
                    "log_dec": [_json_float(v) for v in self.log_dec[:, j]],
                    "whirl": [str(w) for w in self.whirl[:, j]],
                    "kind": [str(k) for k in self.kind[:, j]],
                }
                for j in range(self.n_branches)
            ],
            "critical_speeds": [c.to_dict() for c in self.critical_speeds],
        }

    def plot(self, ax=None, rpm: bool = True):
        """Campbell diagram on ``ax`` (a new figure if None): forward branches solid, backward dashed,
        axial/torsional/planar dotted, the excitation line and critical speeds marked.  Returns ax."""
        import matplotlib.pyplot as plt  # lazily: physics code must not pull in plotting

        if ax is None:
            _, ax = plt.subplots()
        x = self.speeds_rpm if rpm else self.speeds
        style = {"forward": "-", "backward": "--"}
        for j in range(self.n_branches):
            w = self.branch_whirl(j)
            ax.plot(x, self.frequency_hz[:, j], style.get(w, ":"), label=f"{j}: {w or '?'}")
        ax.plot(x, self.harmonic * self.speeds / (2 * np.pi), "k-", lw=0.8, label=f"{self.harmonic:g}x")
        for c in self.critical_speeds:
            ax.plot(c.speed_rpm if rpm else c.speed, c.frequency_hz, "ko", mfc="none")
        ax.set_xlabel("speed (rpm)" if rpm else "speed (rad/s)")
        ax.set_ylabel("damped frequency (Hz)")
        top = np.nanmax(self.frequency_hz) if np.isfinite(self.frequency_hz).any() else 1.0
        ax.set_ylim(0, 1.05 * top)
        ax.legend(fontsize="small")
        ax.set_title("Campbell diagram")
        return ax


def campbell(model, speeds, supports=(), *, free=False, fixed=(), n_modes=6, harmonic=1.0,
             critical_whirl=("forward",), rigid_tol_hz=RIGID_TOL_HZ,
             max_damping_ratio=MAX_DAMPING_RATIO) -> CampbellResult:
    """Campbell diagram of ``model`` over ``speeds`` (rad/s, ascending) on ``supports`` (a list, or a
    function speed -> list for supports that depend on speed).

    ``n_modes`` branches are tracked (each speed solves for more candidates, so a branch survives crossings);
    ``critical_whirl`` selects which branches give critical speeds ('forward', 'backward', 'none').
    """
    speeds = np.asarray(speeds, float).ravel()
    if speeds.size < 1 or not np.all(np.isfinite(speeds)):
        raise ParameterError(f"speeds must be a non-empty array of finite speeds, got {speeds!r}")
    if np.any(np.diff(speeds) <= 0):
        raise ParameterError("speeds must be strictly ascending")
    n_modes = int(check_range("n_modes", n_modes, 1))
    harmonic = check_range("harmonic", harmonic, 0.0, lo_inclusive=False)
    n_cand = 2 * n_modes + 4
    ns = len(speeds)
    f = np.full((ns, n_modes), np.nan)
    ld = np.full((ns, n_modes), np.nan)
    wh = np.full((ns, n_modes), "", dtype=object)
    kd = np.full((ns, n_modes), "", dtype=object)
    prev_shapes = [None] * n_modes
    prev_f = np.full(n_modes, np.nan)
    for i, om in enumerate(speeds):
        sup = supports(om) if callable(supports) else supports
        res = modal_analysis(model, om, sup, free=free, fixed=fixed, n_modes=n_cand,
                             rigid_tol_hz=rigid_tol_hz, max_damping_ratio=max_damping_ratio)
        cand = res.modes
        if i == 0 or all(s is None for s in prev_shapes):
            assign = {j: j for j in range(min(n_modes, len(cand)))}
        else:
            live = [j for j in range(n_modes) if prev_shapes[j] is not None]
            cost = np.empty((len(live), len(cand)))
            for a, j in enumerate(live):
                for b, m in enumerate(cand):
                    cost[a, b] = (1.0 - mac(prev_shapes[j], m.shape)) + abs(m.frequency_hz - prev_f[j]) / prev_f[j]
            r, c = linear_sum_assignment(cost)
            assign = {live[a]: b for a, b in zip(r, c)}
        for j, b in assign.items():
            m = cand[b]
            f[i, j], ld[i, j], wh[i, j], kd[i, j] = m.frequency_hz, m.log_dec, m.whirl, m.kind
            prev_shapes[j] = m.shape
            prev_f[j] = m.frequency_hz
    result = CampbellResult(speeds, f, ld, wh, kd, harmonic=harmonic)
    result.critical_speeds = critical_speeds(result, whirl=critical_whirl, harmonic=harmonic)
    return result


def critical_speeds(result: CampbellResult, whirl=("forward",), harmonic=None, kinds=("lateral",)) -> list[CriticalSpeed]:
    """Crossings of branches with f = h·Ω/2π, linearly interpolated, sorted by speed.

    Only samples whose whirl is in ``whirl`` and kind in ``kinds`` count (the label of the sample nearer
    to the crossing decides).  ``harmonic`` defaults to the one the diagram was made for.
    """
    h = result.harmonic if harmonic is None else check_range("harmonic", harmonic, 0.0, lo_inclusive=False)
    om = result.speeds
    out = []
    for j in range(result.n_branches):
        g = result.frequency_hz[:, j] - h * om / (2 * np.pi)
        for i in range(len(om) - 1):
            g0, g1 = g[i], g[i + 1]
            if not (np.isfinite(g0) and np.isfinite(g1)) or g0 == g1 or g0 * g1 > 0:
                continue
            if g1 == 0.0 and i + 2 < len(om):
                continue  # an exact zero at an inner sample is counted once, in the interval it starts
            t = g0 / (g0 - g1)
            near = i if t < 0.5 else i + 1
            if result.whirl[near, j] not in whirl or result.kind[near, j] not in kinds:
                continue
            oc = om[i] + t * (om[i + 1] - om[i])
            out.append(CriticalSpeed(float(oc), float(h * oc / (2 * np.pi)), j, str(result.whirl[near, j]),
                                     str(result.kind[near, j]), float(h)))
    return sorted(out, key=lambda c: c.speed)
