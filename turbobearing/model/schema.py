"""Reading TOML tables with checked keys, types, ranges and edge units.

Every user mistake becomes a ModelFileError that names the file, the key path, the value and the allowed
range; keys a table does not know are reported too (a typo must not be silently ignored).
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from typing import Any

from turbobearing.errors import ModelFileError, interval

_REQUIRED = object()

# the ranges checked while ``recorded_ranges()`` is active: {(table path, key): (lo, hi, lo_inclusive, hi_inclusive)}
_RANGES: dict | None = None


@contextmanager
def recorded_ranges():
    """Record every range a parser checks (the FMUs publish them as min/max: one source of truth)."""
    global _RANGES
    saved, _RANGES = _RANGES, {}
    try:
        yield _RANGES
    finally:
        _RANGES = saved


class Table:
    """A view of one TOML table that remembers which keys were read, so leftovers can be reported."""

    def __init__(self, data: Any, where: str, source: str):
        if not isinstance(data, dict):
            raise ModelFileError(f"{source}: [{where}] must be a table, got {type(data).__name__} {data!r}")
        self.data = data
        self.where = where
        self.source = source
        self._used: set[str] = set()
        self._asked: list[str] = []  # every key a parser looked for: the allowed keys of this table

    # -- error helpers -------------------------------------------------------------------------------
    def error(self, key: str, msg: str) -> ModelFileError:
        loc = f"{self.where}.{key}" if self.where else key
        return ModelFileError(f"{self.source}: {loc} {msg}")

    def has(self, key: str) -> bool:
        return key in self.data

    def _ask(self, key: str) -> None:
        if key not in self._asked:
            self._asked.append(key)

    def _raw(self, key: str, default):
        self._ask(key)
        if key not in self.data:
            if default is _REQUIRED:
                where = f"[{self.where}]" if self.where else "the top level"
                raise ModelFileError(f"{self.source}: {where} is missing the required key '{key}'")
            return default
        self._used.add(key)
        return self.data[key]

    # -- typed getters -------------------------------------------------------------------------------
    def _record(self, key, lo, hi, lo_inclusive=True, hi_inclusive=True) -> None:
        if _RANGES is not None and (lo is not None or hi is not None):
            _RANGES[(self.where, key)] = (lo, hi, lo_inclusive, hi_inclusive)

    def number(self, key, default=_REQUIRED, lo=None, hi=None, lo_inclusive=True, hi_inclusive=True) -> float:
        self._record(key, lo, hi, lo_inclusive, hi_inclusive)
        v = self._raw(key, default)
        if v is default and key not in self.data:
            return v
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.error(key, f"= {v!r} must be a number")
        v = float(v)
        ok = math.isfinite(v)
        if ok and lo is not None:
            ok = v >= lo if lo_inclusive else v > lo
        if ok and hi is not None:
            ok = v <= hi if hi_inclusive else v < hi
        if not ok:
            raise self.error(key, f"= {v:g} is outside the allowed range {interval(lo, hi, lo_inclusive, hi_inclusive)}")
        return v

    def positive(self, key, default=_REQUIRED) -> float:
        return self.number(key, default, lo=0.0, lo_inclusive=False)

    def nonnegative(self, key, default=_REQUIRED) -> float:
        return self.number(key, default, lo=0.0)

    def integer(self, key, default=_REQUIRED, lo=None, hi=None) -> int:
        self._record(key, lo, hi)
        v = self._raw(key, default)
        if v is default and key not in self.data:
            return v
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.error(key, f"= {v!r} must be an integer")
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            raise self.error(key, f"= {v} is outside the allowed range {interval(lo, hi)}")
        return v

    def string(self, key, default=_REQUIRED, choices=None) -> str:
        v = self._raw(key, default)
        if v is default and key not in self.data:
            return v
        if not isinstance(v, str):
            raise self.error(key, f"= {v!r} must be a string")
        if choices is not None and v not in choices:
            raise self.error(key, f"= {v!r} is not one of {', '.join(repr(c) for c in choices)}")
        return v

    def boolean(self, key, default=_REQUIRED) -> bool:
        v = self._raw(key, default)
        if v is default and key not in self.data:
            return v
        if not isinstance(v, bool):
            raise self.error(key, f"= {v!r} must be true or false")
        return v

    def numbers(self, key, default=_REQUIRED, length=None, lo=None, hi=None, lo_inclusive=True) -> list[float]:
        v = self._raw(key, default)
        if v is default and key not in self.data:
            return v
        if not isinstance(v, list):
            raise self.error(key, f"= {v!r} must be a list of numbers")
        if length is not None and len(v) != length:
            raise self.error(key, f"must have {length} entries, got {len(v)}")
        out = []
        for i, x in enumerate(v):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise self.error(f"{key}[{i}]", f"= {x!r} must be a finite number")
            if lo is not None and (x < lo if lo_inclusive else x <= lo):
                raise self.error(f"{key}[{i}]", f"= {x:g} is outside the allowed range {interval(lo, hi, lo_inclusive)}")
            if hi is not None and x > hi:
                raise self.error(f"{key}[{i}]", f"= {x:g} is outside the allowed range {interval(lo, hi, lo_inclusive)}")
            out.append(float(x))
        return out

    def table(self, key, required=True) -> "Table | None":
        self._ask(key)
        if key not in self.data:
            if required:
                return Table(self._raw(key, _REQUIRED), key, self.source)
            return None
        self._used.add(key)
        return Table(self.data[key], self._child(key), self.source)

    def tables(self, key) -> list["Table"]:
        """An array of tables (``[[key]]``); missing means empty."""
        self._ask(key)
        if key not in self.data:
            return []
        self._used.add(key)
        v = self.data[key]
        if isinstance(v, dict):
            v = [v]
        if not isinstance(v, list):
            raise self.error(key, f"must be an array of tables ([[{self._child(key)}]]), got {v!r}")
        return [Table(item, f"{self._child(key)}[{i}]", self.source) for i, item in enumerate(v)]

    def _child(self, key):
        return f"{self.where}.{key}" if self.where else key

    def finish(self) -> None:
        """Raise for keys nobody read: they are typos or unsupported options."""
        unknown = [k for k in self.data if k not in self._used]
        if unknown:
            where = f"[{self.where}]" if self.where else "the top level"
            raise ModelFileError(
                f"{self.source}: unknown key '{unknown[0]}' in {where}"
                + (f" (allowed: {', '.join(self._asked)})" if self._asked else "")
            )
