"""Varied inputs of a Monte Carlo study: ``PATH=DISTRIBUTION(args)`` and reproducible draws.

Distributions (arguments in the edge unit of the key, e.g. µm for ``depth_um``):

==================================  ==================================================
``uniform(lo, hi)``                 uniform on [lo, hi]
``loguniform(lo, hi)``              log-uniform on [lo, hi], 0 < lo
``triangular(lo, mode, hi)``        triangular
``normal(mean, sd)``                normal
``truncnormal(mean, sd, lo, hi)``   normal truncated to [lo, hi]
==================================  ==================================================

Draws come from ``numpy.random.default_rng(seed)`` as unit-cube points (``random``: independent;
``lhs``: a Latin hypercube, scipy.stats.qmc) mapped through each distribution's inverse CDF, one
column per independent input, so a seed gives the same samples on any machine.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from turbobearing.errors import ParameterError

_SPEC = re.compile(r"^\s*([^=\s]+)\s*=\s*([a-z]+)\s*\(([^()]*)\)\s*$")
_ARGS = {"uniform": 2, "loguniform": 2, "triangular": 3, "normal": 2, "truncnormal": 4}
SAMPLING = ("random", "lhs")
_TAIL = 1e-3  # unbounded distributions are checked at their 0.1 % and 99.9 % points


@dataclass(frozen=True)
class Vary:
    """One varied input: a parameter key path and a named distribution."""

    path: str
    dist: str
    args: tuple[float, ...]

    @classmethod
    def parse(cls, text: str) -> Vary:
        m = _SPEC.match(text)
        if not m:
            raise ParameterError(f"--vary {text!r} must read PATH=DISTRIBUTION(args), e.g. "
                                 f"\"inner.axial_groove.depth_um=uniform(2,16)\" ({', '.join(_ARGS)})")
        path, dist, raw = m.groups()
        if dist not in _ARGS:
            raise ParameterError(f"--vary {text!r}: unknown distribution {dist!r} (known: {', '.join(_ARGS)})")
        try:
            args = tuple(float(a) for a in raw.split(",")) if raw.strip() else ()
        except ValueError:
            raise ParameterError(f"--vary {text!r}: the arguments of {dist} must be numbers") from None
        v = cls(path, dist, args)
        v.check()
        return v

    def __str__(self):
        return f"{self.path}={self.dist}({', '.join(f'{a:g}' for a in self.args)})"

    def check(self) -> None:
        a, n = self.args, _ARGS[self.dist]
        bad = None
        if len(a) != n:
            bad = f"{self.dist} takes {n} arguments, got {len(a)}"
        elif not all(math.isfinite(x) for x in a):
            bad = "arguments must be finite"
        elif self.dist in ("uniform", "loguniform") and not a[0] < a[1]:
            bad = f"needs lo < hi, got lo = {a[0]:g}, hi = {a[1]:g}"
        elif self.dist == "loguniform" and a[0] <= 0:
            bad = f"needs lo > 0, got {a[0]:g}"
        elif self.dist == "triangular" and not (a[0] <= a[1] <= a[2] and a[0] < a[2]):
            bad = f"needs lo <= mode <= hi and lo < hi, got {a[0]:g}, {a[1]:g}, {a[2]:g}"
        elif self.dist in ("normal", "truncnormal") and a[1] <= 0:
            bad = f"needs sd > 0, got {a[1]:g}"
        elif self.dist == "truncnormal" and not a[2] < a[3]:
            bad = f"needs lo < hi, got lo = {a[2]:g}, hi = {a[3]:g}"
        if bad:
            raise ParameterError(f"--vary {self}: {bad}")

    def frozen(self):
        """The scipy.stats distribution."""
        from scipy import stats

        a = self.args
        if self.dist == "uniform":
            return stats.uniform(loc=a[0], scale=a[1] - a[0])
        if self.dist == "loguniform":
            return stats.loguniform(a[0], a[1])
        if self.dist == "triangular":
            return stats.triang((a[1] - a[0]) / (a[2] - a[0]), loc=a[0], scale=a[2] - a[0])
        if self.dist == "normal":
            return stats.norm(loc=a[0], scale=a[1])
        return stats.truncnorm((a[2] - a[0]) / a[1], (a[3] - a[0]) / a[1], loc=a[0], scale=a[1])

    def extremes(self) -> tuple[float, float]:
        """The bounds of the support (0.1 % / 99.9 % points of an unbounded one): checked before any run."""
        d = self.frozen()
        return float(d.ppf(0.0 if self.dist != "normal" else _TAIL)), float(d.ppf(1.0 if self.dist != "normal" else 1 - _TAIL))


def draw(varies: list[Vary], dims: list[int], samples: int, seed: int, sampling: str = "random") -> list[np.ndarray]:
    """Per Vary a (samples, dims[k]) array of values: ``dims[k]`` independent draws per sample."""
    if sampling not in SAMPLING:
        raise ParameterError(f"sampling = {sampling!r} is not one of {', '.join(SAMPLING)}")
    if samples < 1:
        raise ParameterError(f"--samples {samples} must be >= 1")
    rng = np.random.default_rng(seed)
    d = int(sum(dims))
    if sampling == "lhs":
        from scipy.stats import qmc

        u = qmc.LatinHypercube(d=d, seed=rng).random(samples)
    else:
        u = rng.random((samples, d))
    out, j = [], 0
    for v, k in zip(varies, dims):
        out.append(np.asarray(v.frozen().ppf(u[:, j:j + k]), dtype=float))
        j += k
    return out
