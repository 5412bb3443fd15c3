"""A quantity tabulated over shaft speed (the axial thrust of seed 004 Table 1), as a cubic spline.

The spline is ``scipy.interpolate.CubicSpline`` (not-a-knot; linear through two points), built once at
the edge and packed as its piecewise polynomial coefficients for compiled kernels:

    packed = [n, x_0 … x_{n−1}, c_{3,0}, c_{2,0}, c_{1,0}, c_{0,0}, c_{3,1}, …]   (4 (n − 1) coefficients)

so that on [x_i, x_{i+1}] the value is Σ_k c_{k,i} (x − x_i)^k. Outside the table the end values hold
(no extrapolation of a cubic); ``speed_table_value`` evaluates the packed form.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from turbobearing.errors import ParameterError


@dataclass(frozen=True)
class SpeedTable:
    """``values`` at strictly increasing shaft ``speeds`` (rad/s); ``name`` is the key shown in errors."""

    speeds: tuple[float, ...]
    values: tuple[float, ...]
    name: str = "table"

    def __post_init__(self):
        x = np.asarray(self.speeds, dtype=float)
        y = np.asarray(self.values, dtype=float)
        if x.ndim != 1 or x.size < 2 or x.shape != y.shape:
            raise ParameterError(f"{self.name}: needs at least two speeds and one value per speed "
                                 f"(got {x.size} speeds and {y.size} values)")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            raise ParameterError(f"{self.name}: speeds and values must be finite numbers")
        if np.any(x < 0.0) or np.any(np.diff(x) <= 0.0):
            raise ParameterError(f"{self.name}: speeds must be >= 0 and strictly increasing")

    def spline(self):
        from scipy.interpolate import CubicSpline

        return CubicSpline(np.asarray(self.speeds, dtype=float), np.asarray(self.values, dtype=float))

    def __call__(self, speed):
        """Value at ``speed`` (rad/s; scalar or array), the end values held outside the table."""
        x = np.clip(np.asarray(speed, dtype=float), self.speeds[0], self.speeds[-1])
        return self.spline()(x)

    def pack(self) -> np.ndarray:
        return pack_spline(self.spline())


def pack_spline(spline) -> np.ndarray:
    """Packed form (module docstring) of a ``scipy.interpolate.CubicSpline``."""
    x = np.asarray(spline.x, dtype=float)
    return np.concatenate([[float(x.size)], x, np.asarray(spline.c, dtype=float).T.ravel()])


def constant_table(value: float) -> np.ndarray:
    """Packed form of a constant (two knots, zero slope)."""
    return np.array([2.0, 0.0, 1.0, 0.0, 0.0, 0.0, float(value)])


@njit(cache=True)
def speed_table_value(p, speed):
    """Value of the packed spline ``p`` at ``speed``; the end values outside the table."""
    n = int(p[0])
    x0 = p[1]
    xn = p[n]
    if speed <= x0:
        i = 0
        dx = 0.0
    elif speed >= xn:
        i = n - 2
        dx = p[n] - p[n - 1]
    else:
        lo = 0
        hi = n - 1
        while hi - lo > 1:  # bisection on the knots
            mid = (lo + hi) // 2
            if p[1 + mid] <= speed:
                lo = mid
            else:
                hi = mid
        i = lo
        dx = speed - p[1 + i]
    c = 1 + n + 4 * i
    return ((p[c] * dx + p[c + 1]) * dx + p[c + 2]) * dx + p[c + 3]
