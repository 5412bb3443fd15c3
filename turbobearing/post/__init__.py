"""Post-processing of results files: amplitudes vs speed, order tracking, waterfalls, sub-synchronous
whirl, orbits, tribology curves, run summaries. One idea per module; every result is a small dataclass
with arrays in SI, ``to_csv(path)`` (edge units named in the headers) and ``plot(ax=None)`` (matplotlib
imported only there).

The functions take plain arrays; ``turbobearing.results.Results`` offers them as methods on a file
(``turbobearing.post.analyses``). The names below are imported on first use, so importing this package
costs nothing.
"""

import importlib

_EXPORTS = {
    "VectorAmplitude": "amplitude", "vector_amplitude": "amplitude",
    "Synchronous": "harmonic", "synchronous": "harmonic", "order_projection": "harmonic",
    "Orbit": "orbit", "orbit": "orbit",
    "Waterfall": "spectrum", "waterfall": "spectrum", "order_lines": "spectrum",
    "Subsynchronous": "subsync", "subsynchronous": "subsync",
    "Tribology": "tribology", "tribology": "tribology",
    "Windows": "windows", "revolution_windows": "windows",
    "summary": "summary", "format_summary": "summary",
    "SteadyResults": "steady", "steady_rows": "steady", "steady_spectrum": "steady",
    "SpeedSpectra": "speed_spectra", "speed_spectra": "speed_spectra",
    "Correlation": "correlation", "correlation": "correlation", "pearson": "correlation",
    "Contour": "contour", "contour": "contour",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"turbobearing.post.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module 'turbobearing.post' has no attribute {name!r}")
