"""An output over two study inputs (seed 003 Fig. 4): filled contours of scattered samples
(Delaunay triangulation), the samples on top and failed cases marked."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from turbobearing.post.csvout import write_csv
from turbobearing.post.plotting import axes


@dataclass
class Contour:
    x_name: str
    y_name: str
    z_name: str
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray  # NaN where the case gave no value
    failed_x: np.ndarray  # inputs of failed cases
    failed_y: np.ndarray

    def to_csv(self, path):
        return write_csv(path, [(self.x_name, self.x), (self.y_name, self.y), (self.z_name, self.z)])

    def plot(self, ax=None, levels=12):
        ax = axes(ax)
        ok = np.isfinite(self.x) & np.isfinite(self.y) & np.isfinite(self.z)
        if ok.sum() >= 4 and np.ptp(self.x[ok]) > 0 and np.ptp(self.y[ok]) > 0:
            try:
                cs = ax.tricontourf(self.x[ok], self.y[ok], self.z[ok], levels=levels, cmap="viridis")
                ax.figure.colorbar(cs, ax=ax, label=self.z_name)
            except (ValueError, RuntimeError):  # collinear samples: no triangulation, the points stay
                pass
        ax.plot(self.x[ok], self.y[ok], "k.", ms=3)
        if self.failed_x.size:
            ax.plot(self.failed_x, self.failed_y, "rx", ms=6, label="failed")
            ax.legend(fontsize="x-small")
        ax.set_xlabel(self.x_name)
        ax.set_ylabel(self.y_name)
        ax.set_title(self.z_name, fontsize="small")
        return ax


def contour(x, y, z, names, failed=None) -> Contour:
    """``names`` = (x name, y name, z name); ``failed`` = (x, y) arrays of failed cases."""
    fx, fy = failed if failed is not None else (np.zeros(0), np.zeros(0))
    return Contour(*names, np.asarray(x, float), np.asarray(y, float), np.asarray(z, float),
                   np.asarray(fx, float), np.asarray(fy, float))
