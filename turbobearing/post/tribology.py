"""Bearing tribology against speed (seed 000 § 5.2, seed 003 § 4, seed 004 Figure 3): per window of shaft
revolutions the mean, minimum and maximum of every floating-ring, ball-bearing or thrust-bearing diagnostic the file holds.

The figures show what each quantity is judged by: eccentricities ε (max; beyond ~0.9 the rigid-film
picture fails), h_min and h_min/σ (Eq. 25; min: wear), p_max (max: the film pressure of a floating
ring, the Hertz pressure of a ball-race contact), film temperatures (max, °C), power loss (mean), ring
speed ratio ω_R/Ω (mean, with its min–max band), oil flows (mean); for ball bearings per race the
central film h_c and Λ (min), the slide-to-roll ratio and the flash temperature (max), the ball load
(max), the contact angle (mean with its band), the cage speed ratio and the damper's eccentricity.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from turbobearing.post.csvout import write_csv
from turbobearing.post.display import column, shown
from turbobearing.post.plotting import axes, speed_or_time_axis
from turbobearing.post.windows import Windows, window_max, window_mean, window_min

# diagnostics treated as tribology, in display order
QUANTITIES = (
    "inner.eps", "outer.eps", "inner.h_min", "outer.h_min", "inner.h_min_sigma", "outer.h_min_sigma",
    "inner.p_max", "outer.p_max", "inner.temperature", "outer.temperature", "inner.viscosity", "outer.viscosity",
    "inner.power_loss", "outer.power_loss", "power_loss", "ring.speed", "ring.speed_ratio",
    "inner.side_flow", "outer.side_flow", "oil_flow", "inner.clearance", "outer.clearance",
    "inner.supply_pressure", "inner.cavitated_fraction", "outer.cavitated_fraction",
    "inner.contact", "outer.contact", "feed_starved", "friction_torque",
    # thrust bearings (bearings/thrust.py): each collar face
    "plus_z.h_min", "minus_z.h_min", "plus_z.p_max", "minus_z.p_max", "plus_z.temperature", "minus_z.temperature",
    "plus_z.power_loss", "minus_z.power_loss", "plus_z.oil_flow", "minus_z.oil_flow", "contact", "displacement",
    # ball bearings (bearings.ball_sfd)
    "inner.h_central", "outer.h_central", "inner.lambda", "outer.lambda", "inner.srr", "outer.srr",
    "inner.flash_temperature", "outer.flash_temperature", "inner.load", "outer.load",
    "inner.contact_angle", "outer.contact_angle", "cage.speed_ratio", "damper.eps", "damper.contact",
    "axial.force", "balls.power_loss", "damper.power_loss",
)

# panel -> (quantities, statistic shown, y label)
PANELS = {
    "eps": (("inner.eps", "outer.eps"), "max", "eccentricity ratio ε (max)"),
    "h_min": (("inner.h_min", "outer.h_min", "plus_z.h_min", "minus_z.h_min"), "min", "h_min (min)"),
    "h_min_sigma": (("inner.h_min_sigma", "outer.h_min_sigma"), "min", "h_min / σ (min, Eq. 25)"),
    "p_max": (("inner.p_max", "outer.p_max", "plus_z.p_max", "minus_z.p_max"), "max", "p_max (max)"),
    "temperature": (("inner.temperature", "outer.temperature", "plus_z.temperature", "minus_z.temperature"), "max",
                    "film temperature (max)"),
    "power_loss": (("inner.power_loss", "outer.power_loss", "plus_z.power_loss", "minus_z.power_loss", "power_loss"),
                   "mean", "power loss (mean)"),
    "ring_speed_ratio": (("ring.speed_ratio",), "mean", "ring speed ratio ω_R/Ω (mean)"),
    "oil_flow": (("inner.side_flow", "outer.side_flow", "plus_z.oil_flow", "minus_z.oil_flow", "oil_flow"), "mean",
                 "oil flow (mean)"),
    "h_central": (("inner.h_central", "outer.h_central"), "min", "central film h_c (min)"),
    "lambda": (("inner.lambda", "outer.lambda"), "min", "film parameter Λ (min)"),
    "srr": (("inner.srr", "outer.srr"), "max", "slide-to-roll ratio (max)"),
    "flash_temperature": (("inner.flash_temperature", "outer.flash_temperature"), "max", "oil in the contact (max)"),
    "ball_load": (("inner.load", "outer.load"), "max", "ball load (max)"),
    "contact_angle": (("inner.contact_angle", "outer.contact_angle"), "mean", "contact angle (mean)"),
    "cage_speed_ratio": (("cage.speed_ratio",), "mean", "cage speed ratio ω_c/Ω (mean)"),
    "damper_eps": (("damper.eps",), "max", "damper eccentricity ε (max)"),
    "ball_power_loss": (("balls.power_loss", "damper.power_loss"), "mean", "power loss (mean)"),
}
BANDS = ("ring_speed_ratio", "contact_angle", "cage_speed_ratio")  # drawn with their min–max band


@dataclass
class Tribology:
    bearing: str
    time: np.ndarray
    speed_rpm: np.ndarray
    revolutions: float
    stats: dict = field(default_factory=dict)  # quantity -> {"mean", "min", "max"}: arrays (SI)
    units: dict = field(default_factory=dict)  # quantity -> SI unit

    @property
    def quantities(self):
        return list(self.stats)

    def __getitem__(self, key):
        return self.stats[key]

    def panels(self):
        return [p for p, (qs, _, _) in PANELS.items() if any(q in self.stats for q in qs)]

    def to_csv(self, path):
        cols = [("time_s", self.time), ("speed_rpm", self.speed_rpm)]
        for q, st in self.stats.items():
            sh = shown(self.units[q])
            cols += [(column(f"{q}_{s}", self.units[q]), sh(st[s])) for s in ("mean", "min", "max")]
        return write_csv(path, cols)

    def plot(self, ax=None, panels=None):
        """Panels (default all with data; see ``PANELS``) on a new grid, or one panel on ``ax``."""
        names = list(panels) if panels is not None else self.panels()
        if ax is not None:
            for p in names[:1]:
                self._panel(ax, p)
            return ax
        ncol = 2
        nrow = max(1, -(-len(names) // ncol))
        grid = axes(None, nrow, ncol, figsize=(11, 2.8 * nrow), sharex=True)
        flat = np.atleast_1d(grid).ravel()
        for a, p in zip(flat, names):
            self._panel(a, p)
        for a in flat[len(names):]:
            a.set_visible(False)
        flat[0].figure.suptitle(f"bearing {self.bearing}: tribology per {self.revolutions:g} revolutions")
        return grid

    def _panel(self, ax, panel):
        qs, stat, label = PANELS[panel]
        xs, xl = speed_or_time_axis(self.speed_rpm, self.time)
        unit = None
        for q in qs:
            if q not in self.stats:
                continue
            sh = shown(self.units[q])
            unit = sh.label
            line, = ax.plot(xs, sh(self.stats[q][stat]), label=q)
            if panel in BANDS:
                ax.fill_between(xs, sh(self.stats[q]["min"]), sh(self.stats[q]["max"]), color=line.get_color(), alpha=0.25, lw=0)
        ax.set_ylabel(label + (f" ({unit})" if unit and unit != "-" else ""))
        ax.set_xlabel(xl)
        ax.legend(fontsize="small")
        ax.grid(True, alpha=0.3)
        return ax


def tribology(t, win: Windows, channels: dict, bearing="") -> Tribology:
    """``channels``: quantity -> (values, SI unit) for the quantities present; others are ignored."""
    stats, units = {}, {}
    for q in QUANTITIES:
        if q in channels:
            v, u = channels[q]
            stats[q] = {"mean": window_mean(t, v, win), "min": window_min(v, win), "max": window_max(v, win)}
            units[q] = u
    return Tribology(bearing, win.time, win.speed_rpm, win.revolutions, stats, units)
