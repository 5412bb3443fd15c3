"""Correlation matrix of study inputs and outputs (seed 003 Figs. 5-8): histograms on the diagonal,
scatter plots with Pearson's r below it, r coloured above it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from turbobearing.post.csvout import write_csv
from turbobearing.post.plotting import axes


def pearson(x, y) -> float:
    """Pearson's correlation coefficient over the pairs where both are finite (NaN if < 3 or constant)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 3 or np.ptp(x[ok]) == 0 or np.ptp(y[ok]) == 0:
        return float("nan")
    return float(np.corrcoef(x[ok], y[ok])[0, 1])


@dataclass
class Correlation:
    title: str
    names: list  # k variable names
    values: np.ndarray  # (n, k) samples, NaN where absent

    @property
    def r(self) -> np.ndarray:
        k = len(self.names)
        return np.array([[pearson(self.values[:, i], self.values[:, j]) for j in range(k)] for i in range(k)])

    def to_csv(self, path):
        """The coefficient matrix: one row per variable."""
        r = self.r
        return write_csv(path, [("variable", np.array(self.names))] + [(n, r[:, j]) for j, n in enumerate(self.names)])

    def plot(self, ax=None):
        """A k x k grid of axes (``ax``: such a grid to draw into)."""
        k = len(self.names)
        grid = axes(ax, k, k, figsize=(1.6 * k, 1.6 * k), squeeze=False)
        r = self.r
        for i in range(k):
            for j in range(k):
                a = grid[i][j]
                xi, xj = self.values[:, i], self.values[:, j]
                if i == j:
                    a.hist(xi[np.isfinite(xi)], bins="auto", color="0.6")
                elif i > j:
                    a.plot(xj, xi, ".", ms=3)
                    a.set_title(f"r = {r[i, j]:.2f}", fontsize="x-small", pad=2)
                else:
                    a.text(0.5, 0.5, "-" if not np.isfinite(r[i, j]) else f"{r[i, j]:.2f}", ha="center", va="center",
                           transform=a.transAxes, color="C3" if abs(r[i, j]) >= 0.7 else "k", fontsize="medium")
                    a.set_xticks([])
                    a.set_yticks([])
                if i == k - 1:
                    a.set_xlabel(self.names[j], fontsize="x-small")
                if j == 0:
                    a.set_ylabel(self.names[i], fontsize="x-small")
                a.tick_params(labelsize="xx-small")
                a.locator_params(nbins=3)
        grid[0][0].figure.suptitle(self.title, fontsize="medium")
        return grid


def correlation(columns: dict, title="") -> Correlation:
    """From {name: (n,) array}."""
    names = list(columns)
    return Correlation(title, names, np.column_stack([np.asarray(columns[n], float) for n in names]))
