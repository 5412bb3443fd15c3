"""Spectra over speed: one steady-state amplitude spectrum per constant speed, drawn as a waterfall
(seed 003 Fig. 3: FFT of the steady-state response at 50, 60, ... 150 krpm)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from turbobearing.post.csvout import write_csv
from turbobearing.post.display import column, shown
from turbobearing.post.plotting import axes


@dataclass
class SpeedSpectra:
    name: str
    unit: str
    speed_rpm: np.ndarray  # (n,) ascending
    frequency_hz: list  # n arrays (forward whirl: >= 0)
    amplitude: list  # n arrays, SI

    def to_csv(self, path):
        """Long form: one row per speed and frequency bin."""
        sp = np.concatenate([np.full(f.size, s) for s, f in zip(self.speed_rpm, self.frequency_hz)]) if self.frequency_hz else np.zeros(0)
        f = np.concatenate(self.frequency_hz) if self.frequency_hz else np.zeros(0)
        a = np.concatenate(self.amplitude) if self.amplitude else np.zeros(0)
        return write_csv(path, [("speed_rpm", sp), ("frequency_Hz", f), (column("amplitude", self.unit), shown(self.unit)(a))])

    def plot(self, ax=None, orders=(1.0,)):
        """Each spectrum as a line at its speed, its largest peak over all speeds spanning 1.5 speed steps."""
        ax = axes(ax, figsize=(8, 6))
        sh = shown(self.unit)
        top = max((np.nanmax(sh(a)) for a in self.amplitude if a.size), default=1.0) or 1.0
        step = np.min(np.diff(self.speed_rpm)) if self.speed_rpm.size > 1 else max(self.speed_rpm[0], 1.0) * 0.1
        k = 1.5 * step / top
        for s, f, a in zip(self.speed_rpm, self.frequency_hz, self.amplitude):
            ax.fill_between(f, s, s + k * sh(a), color="white", zorder=2)
            ax.plot(f, s + k * sh(a), "k-", lw=0.8, zorder=3)
        for r in orders:
            ax.plot(r * self.speed_rpm / 60.0, self.speed_rpm, "r--", lw=0.8, label=f"{r:g}x")
        ax.set_xlabel("frequency (Hz), forward whirl")
        ax.set_ylabel(f"speed (rpm); line height: amplitude, {top:.3g} {sh.label} = {1.5 * step:.0f} rpm")
        ax.set_title(f"{self.name}: steady-state spectra over speed", fontsize="medium")
        ax.legend(fontsize="small", loc="upper left")
        return ax


def speed_spectra(speed_rpm, waterfalls, name="", unit="m") -> SpeedSpectra:
    """From one single-window whirl ``Waterfall`` per speed: the forward half of each spectrum."""
    order = np.argsort(np.asarray(speed_rpm, float))
    fs, amps = [], []
    for i in order:
        w = waterfalls[i]
        keep = w.frequency_hz >= 0
        fs.append(np.asarray(w.frequency_hz[keep], float))
        amps.append(np.asarray(w.amplitude[0, keep], float))
    return SpeedSpectra(name, unit, np.asarray(speed_rpm, float)[order], fs, amps)
