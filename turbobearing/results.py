"""Results files: one HDF5 file per simulation run, written while the run goes, readable at any time.

Writing (the simulation)::

    from turbobearing.results import ResultWriter
    with ResultWriter(path, channels, model_source=toml_text, attrs={"model": "tc-ffrb", ...}) as w:
        w.append(t_block, data_block)   # (n,), (n, n_channels); flushed: a killed run keeps it
        w.set_stats({"steps": 1234, "rejected": 5})

Reading and analysing::

    from turbobearing.results import Results
    r = Results("run/results.h5")          # or Results("run")
    r.time, r.channel("rotor/speed"), r.unit("rotor/speed"), r.points, r.bearings, r.complete
    r.p2p_vs_speed("compressor_nose").plot()

Layout (format "turbobearing-results", version 1)::

    /                       attributes:
                              format = "turbobearing-results", format_version = 1
                              package_version   turbobearing version that wrote the file
                              created, closed   ISO 8601 UTC ("" while running / if killed)
                              complete          True only after a clean close
                              end_reason        "running" (still running or killed), "completed",
                                                or the exception that ended the run ("KeyboardInterrupt")
                              channels          channel names in the writer's column order
    /time                   float64 (n,), unit "s", strictly increasing
    /model_source           string: the model file (TOML) the run was made from
    /run                    group; attributes: the run description given as attrs=
                            (model, integrator, film, tolerances, ...)
    /stats                  group; attributes: integrator statistics (set_stats), written at close
    /rotor/speed            float64 (n,) rad/s      shaft speed
    /rotor/angle            float64 (n,) rad        shaft angle, unwrapped (grows without bound)
    /rotor/set_speed        float64 (n,) rad/s      speed the drive is asked for
    /outputs/<point>/x, y   float32 (n,) m          motion of a named output point (model [[output]])
    /outputs/<point>/vx, vy float32 (n,) m/s
    /bearings/<bearing>/<quantity>   float32 (n,)   bearing forces and diagnostics, e.g.
        force.x force.y moment.x moment.y friction_torque        N, N·m   (on the journal)
        housing_force.x housing_force.y housing_torque           N, N·m   (on the housing)
        journal.x journal.y journal.vx journal.vy                m, m/s
        ring.speed ring.speed_ratio ring.x ring.y                rad/s, -, m
        inner.|outer. eps h_min h_min_sigma p_max temperature viscosity power_loss side_flow
                      clearance cavitated_fraction contact       -, m, -, Pa, K, Pa·s, W, m³/s, m, -, -
        inner.supply_pressure power_loss oil_flow feed_starved  Pa, W, m³/s, -

Every channel dataset has a ``unit`` attribute holding its SI unit as a string ("m", "m/s", "rad",
"rad/s", "N", "N*m", "W", "K", "Pa", "Pa*s", "m^3/s", "-"). Channels under ``rotor/`` and angles are
float64, the rest float32 (7 digits: 1e-12 m on a 10 µm orbit). Datasets are chunked (4096 samples),
gzip-compressed (level 4, shuffle) and resizable; a file may hold any subset of the channels above and
others besides. The file is written in HDF5 SWMR mode (HDF5 >= 1.10): after each append every dataset
has the appended samples on disk, channels before time, so a reader takes the shortest dataset's length
as the sample count. A killed run leaves ``complete = False`` and ``end_reason = "running"``; open it
with ``Results`` or ``h5py.File(path, "r", swmr=True)`` (without ``swmr=True`` HDF5 refuses a file whose
writer did not close it).

Writing is done in HDF5's single-writer/multiple-reader (SWMR) mode: every append is flushed in an
order that keeps the file consistent on disk, so a run that is killed (SIGKILL, a crash of the process)
leaves a file holding every sample appended before, and ``turbobearing report`` can read the file while
the run is still going. SWMR forbids creating objects once started, so all datasets exist before the
first append, and what is only known at the end (``complete``, statistics, end time) is written by
reopening the file normally after the SWMR session is closed. (A power cut of the machine is not
covered: what the operating system had not yet written is lost, as for any file.)

``Results(path)`` opens the file read-only in SWMR mode where possible; the sample count is that of
the shortest dataset, i.e. every sample whose append finished. Channels are loaded on first use
(float64) and cached. The analyses offered as methods (``p2p_vs_speed``, ``orbit``, ``waterfall``,
``subsynchronous``, ``tribology_vs_speed`` ...) are defined in ``turbobearing.post.analyses``.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import difflib
import math
import re
import signal
from pathlib import Path

import numpy as np

from turbobearing.errors import ParameterError, TurbobearingError
from turbobearing.post.analyses import ResultsAnalyses

FORMAT = "turbobearing-results"
FORMAT_VERSION = 1

TIME = "time"  # dataset of sample times (s), float64
MODEL_SOURCE = "model_source"  # scalar string dataset: the model TOML text
RUN = "run"  # group whose attributes are the caller's run description (model, integrator, ...)
STATS = "stats"  # group whose attributes are the integrator statistics, written at close
RESERVED = {TIME, MODEL_SOURCE, RUN, STATS}

# Samples per chunk. Each append rewrites at most one partly filled chunk per channel, and a rewritten
# compressed chunk gets new file space: small chunks keep that waste small when appends are small, large
# chunks compress faster. The simulation appends blocks of up to 16384 samples (system/run.BlockSink);
# writing tc-ffrb's 200 001 x 178 samples so took 1.96 s CPU with 4096-sample chunks against 3.12 s with
# 1024 (gzip 4, file 50 against 56 MB; 8192: 1.86 s, 16384: 1.99 s).
CHUNK_SAMPLES = 4096

# Group prefixes whose channels are stored as float64: shaft angle grows to 1e5 rad in a run-up, where
# float32 would lose the phase (and with it every order analysis); speeds are kept with it.
FLOAT64_PREFIXES = ("rotor/",)
FLOAT64_UNITS = {"rad"}

_SEGMENT = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.\-]*$")


class ResultsFileError(TurbobearingError):
    """A results file is missing, unreadable, or not a turbobearing results file."""


def check_channel_name(name: str) -> str:
    """Channel names are HDF5 paths relative to the root, e.g. ``bearings/turbine/inner.eps``.

    Segments are letters, digits, ``_ . -``; the first segment must not be a reserved name, so a
    channel can never shadow the time axis or the metadata.
    """
    if not isinstance(name, str) or not name:
        raise ParameterError(f"channel name must be a non-empty string, got {name!r}")
    parts = name.split("/")
    if any(not _SEGMENT.match(p) for p in parts):
        raise ParameterError(f"channel name {name!r}: segments may hold letters, digits, '_', '.', '-' and are separated by single '/'")
    if parts[0] in RESERVED:
        raise ParameterError(f"channel name {name!r}: {parts[0]!r} is reserved ({', '.join(sorted(RESERVED))})")
    return name


def check_channel_set(names) -> None:
    """No duplicates, and no channel that is also the group of another (``a/b`` and ``a/b/c``)."""
    seen = set()
    for n in names:
        if n in seen:
            raise ParameterError(f"channel {n!r} is listed twice")
        seen.add(n)
    for n in names:
        parts = n.split("/")
        for k in range(1, len(parts)):
            if "/".join(parts[:k]) in seen:
                raise ParameterError(f"channel {'/'.join(parts[:k])!r} is also the group of channel {n!r}")


def storage_dtype(name: str, unit: str, requested=None) -> np.dtype:
    """float64 for angles and rotor channels (or when asked), float32 for the rest.

    float32 keeps 7 significant digits: 1e-12 m on a 10 µm orbit, 3e-5 K on 370 K -- far below what
    any diagnostic resolves, at half the file size.
    """
    if requested is not None:
        dt = np.dtype(requested)
        if dt not in (np.dtype("float32"), np.dtype("float64")):
            raise ParameterError(f"channel {name!r}: dtype {requested!r} must be float32 or float64")
        return dt
    if name.startswith(FLOAT64_PREFIXES) or unit in FLOAT64_UNITS:
        return np.dtype("float64")
    return np.dtype("float32")


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _attr_value(key, value):
    """Attribute values h5py stores faithfully: numbers, bools, strings, flat sequences of those."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, float, np.integer, np.floating, str)):
        return value
    if isinstance(value, (list, tuple, np.ndarray)):
        arr = np.asarray(value)
        if arr.ndim == 1 and (arr.dtype.kind in "biuf" or arr.dtype.kind == "U"):
            return arr.astype(object) if arr.dtype.kind == "U" else arr
    raise ParameterError(f"attribute {key!r} = {value!r}: only numbers, strings, booleans and flat lists of them can be stored")


def _write_attrs(obj, attrs: dict):
    import h5py

    for k, v in attrs.items():
        if not isinstance(k, str) or not k:
            raise ParameterError(f"attribute names must be non-empty strings, got {k!r}")
        v = _attr_value(k, v)
        if isinstance(v, np.ndarray) and v.dtype == object:
            obj.attrs.create(k, v, dtype=h5py.string_dtype())
        else:
            obj.attrs[k] = v


@contextlib.contextmanager
def _interrupts_held():
    """Hold Ctrl-C (SIGINT) back while HDF5 writes: a KeyboardInterrupt raised inside h5py mid-write can
    leave its lock held, and the run then hangs in close() instead of ending with a partial file. The
    held signal arrives as soon as the block is written."""
    if not hasattr(signal, "pthread_sigmask"):  # Windows: no signal masks
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


class ResultWriter:
    """Write one run to ``path`` (HDF5); use as a context manager.

    ``channels``: sequence of ``(name, unit)`` or ``(name, unit, dtype)``; names are paths such as
    ``outputs/compressor_nose/x`` (see ``turbobearing.results`` for the layout and units). The column
    order of every ``append`` data block is the order of ``channels``.

    ``model_source``: the model TOML text, embedded verbatim. ``attrs``: flat dict describing the run
    (model name, integrator, film model, tolerances ...), stored as attributes of ``/run``.
    ``compression``: "gzip" (level 4, readable by every HDF5 tool) or "lzf" (faster, h5py only).
    """

    def __init__(self, path, channels, model_source: str = "", attrs: dict | None = None,
                 compression: str = "gzip", chunk_samples: int = CHUNK_SAMPLES):
        import h5py  # only runs that write results need h5py at import time

        import turbobearing

        if compression not in ("gzip", "lzf"):
            raise ParameterError(f"compression {compression!r} must be 'gzip' or 'lzf'")
        chunk_samples = int(chunk_samples)
        if chunk_samples < 16:
            raise ParameterError(f"chunk_samples = {chunk_samples} is outside the allowed range >= 16")
        specs = []
        for ch in channels:
            if isinstance(ch, str) or len(ch) not in (2, 3):
                raise ParameterError(f"channel {ch!r} must be (name, unit) or (name, unit, dtype)")
            name, unit = check_channel_name(ch[0]), ch[1]
            if not isinstance(unit, str):
                raise ParameterError(f"channel {name!r}: unit must be a string, got {unit!r}")
            specs.append((name, unit, storage_dtype(name, unit, ch[2] if len(ch) == 3 else None)))
        if not specs:
            raise ParameterError("a results file needs at least one channel")
        check_channel_set([s[0] for s in specs])
        if not isinstance(model_source, str):
            raise ParameterError("model_source must be the model file's text (str)")

        self.path = Path(path)
        self.channels = [s[0] for s in specs]
        self.units = {s[0]: s[1] for s in specs}
        self._n = 0
        self._t_last = -math.inf
        self._stats: dict = {}
        self._closed = False
        self.path.parent.mkdir(parents=True, exist_ok=True)

        comp = dict(compression="gzip", compression_opts=4, shuffle=True) if compression == "gzip" else dict(compression="lzf", shuffle=True)
        f = h5py.File(self.path, "w", libver="latest")  # SWMR needs the newest file format
        try:
            f.attrs["format"] = FORMAT
            f.attrs["format_version"] = FORMAT_VERSION
            f.attrs["package_version"] = turbobearing.__version__
            f.attrs["created"] = _now()
            f.attrs["closed"] = ""
            f.attrs["complete"] = False
            f.attrs["end_reason"] = "running"
            f.attrs.create("channels", np.array(self.channels, dtype=object), dtype=h5py.string_dtype())
            f.create_dataset(MODEL_SOURCE, data=model_source, dtype=h5py.string_dtype())
            _write_attrs(f.create_group(RUN), dict(attrs or {}))
            f.create_group(STATS)
            t = f.create_dataset(TIME, shape=(0,), maxshape=(None,), dtype="f8", chunks=(chunk_samples,), **comp)
            t.attrs["unit"] = "s"
            self._ds = []
            for name, unit, dtype in specs:
                d = f.create_dataset(name, shape=(0,), maxshape=(None,), dtype=dtype, chunks=(chunk_samples,),
                                     fillvalue=np.nan, **comp)
                d.attrs["unit"] = unit
                self._ds.append(d)
            self._t = t
            f.swmr_mode = True
            f.flush()
        except BaseException:
            f.close()
            raise
        self._f = f

    # -- streaming -----------------------------------------------------------------------------------

    @property
    def n_samples(self) -> int:
        return self._n

    def append(self, t_block, data_block) -> None:
        """Append ``n`` samples: ``t_block`` (n,) strictly increasing times after the previous block,
        ``data_block`` (n, n_channels). NaN values are stored as they are (a diverging run is data)."""
        if self._closed:
            raise ParameterError(f"results file {self.path} is closed")
        t = np.asarray(t_block, dtype=np.float64).reshape(-1)
        data = np.asarray(data_block, dtype=np.float64)
        if data.ndim == 1 and t.size == 1:
            data = data.reshape(1, -1)
        n, m = t.size, len(self._ds)
        if data.shape != (n, m):
            raise ParameterError(f"data block has shape {data.shape}, expected ({n}, {m}) for {n} times and {m} channels")
        if n == 0:
            return
        if not np.all(np.isfinite(t)):
            raise ParameterError("time block holds non-finite values")
        if t[0] <= self._t_last or np.any(np.diff(t) <= 0):
            raise ParameterError(f"times must increase strictly across appends (block starts at {t[0]:.9g} s, previous sample {self._t_last:.9g} s)")
        a, b = self._n, self._n + n
        # Channels first, time last: a reader takes the shortest dataset as the sample count, so a
        # kill between two resizes can never expose a time without its data.
        with _interrupts_held():
            for j, d in enumerate(self._ds):
                d.resize((b,))
                d[a:b] = data[:, j]
            self._t.resize((b,))
            self._t[a:b] = t
            self._f.flush()
        self._n = b
        self._t_last = float(t[-1])

    def set_stats(self, stats: dict) -> None:
        """Integrator statistics (flat dict of numbers/strings), merged and stored as ``/stats`` attributes
        when the file is closed (also on an interrupted close)."""
        if self._closed:
            raise ParameterError(f"results file {self.path} is closed")
        for k, v in dict(stats).items():
            self._stats[k] = _attr_value(k, v)

    # -- closing -------------------------------------------------------------------------------------

    def close(self, complete: bool = True, reason: str | None = None) -> None:
        """Close the file; ``complete`` marks a run that ended as planned (the context manager passes
        False, with the exception's name as ``reason``, when the block is left by an exception)."""
        if self._closed:
            return
        import h5py

        self._closed = True
        with _interrupts_held():  # a second Ctrl-C must not leave the file without its end marks
            self._f.close()
            with h5py.File(self.path, "r+") as f:
                _write_attrs(f[STATS], self._stats)
                f.attrs["closed"] = _now()
                f.attrs["end_reason"] = reason or ("completed" if complete else "closed incomplete")
                f.attrs["complete"] = bool(complete)

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is None:
            self.close(complete=True)
        else:
            self.close(complete=False, reason=exc_type.__name__)
        return False


RESULTS_NAME = "results.h5"


def _open(path: Path):
    import h5py

    try:
        return h5py.File(path, "r", swmr=True)  # files written by ResultWriter, also while running
    except OSError:
        pass
    try:
        return h5py.File(path, "r")
    except OSError as exc:
        msg = str(exc).split("(", 1)[-1].rstrip(")") if "(" in str(exc) else str(exc)
        raise ResultsFileError(f"{path} is not a readable HDF5 results file ({msg})") from None


def _plain(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray):
        return [_plain(x) for x in v.tolist()] if v.dtype == object else v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    return v


class Results(ResultsAnalyses):
    """One run's results file. ``path`` may be the file or the run directory holding ``results.h5``."""

    def __init__(self, path):
        p = Path(path)
        if p.is_dir():
            p = p / RESULTS_NAME
        if not p.exists():
            raise ResultsFileError(f"no results file {p}")
        if not p.is_file():
            raise ResultsFileError(f"{p} is not a file")
        self.path = p
        self._f = _open(p)
        try:
            self._check_format()
            self._index()
        except BaseException:
            self._f.close()
            raise
        self._cache: dict[str, np.ndarray] = {}

    @classmethod
    def open(cls, path) -> Results:
        return cls(path)

    def _check_format(self):
        a = self._f.attrs
        if _plain(a.get("format")) != FORMAT or TIME not in self._f:
            raise ResultsFileError(f"{self.path} is not a turbobearing results file (no '{FORMAT}' format tag)")
        v = int(a.get("format_version", 0))
        if v > FORMAT_VERSION:
            raise ResultsFileError(f"{self.path} has results format version {v}; this turbobearing reads up to {FORMAT_VERSION}")

    def _index(self):
        import h5py

        f = self._f
        names = _plain(f.attrs.get("channels", None))
        if names is None:  # a file put together by another tool: every dataset with a unit
            names = []
            f.visititems(lambda k, o: names.append(k) if isinstance(o, h5py.Dataset) and "unit" in o.attrs and k not in RESERVED else None)
        self._names = [n for n in names if n in f]
        self._n = min([f[TIME].shape[0]] + [f[n].shape[0] for n in self._names])

    def refresh(self) -> int:
        """Re-read the sample count of a file still being written (SWMR); returns it."""
        for n in [TIME, *self._names]:
            try:
                self._f[n].refresh()
            except Exception:  # not opened in SWMR mode: nothing can have changed
                break
        self._n = min([self._f[TIME].shape[0]] + [self._f[n].shape[0] for n in self._names])
        self._cache.clear()
        return self._n

    def close(self):
        if self._f:
            self._f.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        state = "complete" if self.complete else "INCOMPLETE"
        return f"<Results {self.path} {state}: {self.n_samples} samples, {self.duration:.4g} s, {len(self._names)} channels>"

    # -- metadata ------------------------------------------------------------------------------------

    @property
    def complete(self) -> bool:
        return bool(self._f.attrs.get("complete", False))

    @property
    def end_reason(self) -> str:
        return str(_plain(self._f.attrs.get("end_reason", "")))

    @property
    def package_version(self) -> str:
        return str(_plain(self._f.attrs.get("package_version", "")))

    @property
    def created(self) -> str:
        return str(_plain(self._f.attrs.get("created", "")))

    @property
    def format_version(self) -> int:
        return int(self._f.attrs.get("format_version", 0))

    @property
    def attrs(self) -> dict:
        g = self._f.get(RUN)
        return {k: _plain(v) for k, v in g.attrs.items()} if g is not None else {}

    @property
    def stats(self) -> dict:
        g = self._f.get(STATS)
        return {k: _plain(v) for k, v in g.attrs.items()} if g is not None else {}

    @property
    def model_source(self) -> str:
        if MODEL_SOURCE not in self._f:
            return ""
        v = self._f[MODEL_SOURCE][()]
        return v.decode() if isinstance(v, bytes) else str(v)

    # -- data ----------------------------------------------------------------------------------------

    @property
    def n_samples(self) -> int:
        return self._n

    @property
    def time(self) -> np.ndarray:
        return self._load(TIME)

    @property
    def duration(self) -> float:
        t = self.time
        return float(t[-1] - t[0]) if t.size else 0.0

    @property
    def channels(self) -> list[str]:
        return list(self._names)

    def has(self, name) -> bool:
        return name in self._names

    def unit(self, name) -> str:
        self._need(name)
        return str(_plain(self._f[name].attrs.get("unit", "")))

    def channel(self, name) -> np.ndarray:
        """Samples of channel ``name`` as float64 (read once, then cached; do not modify)."""
        self._need(name)
        return self._load(name)

    def _need(self, name):
        if name not in self._names and name != TIME:
            near = difflib.get_close_matches(name, self._names, n=3)
            raise ParameterError(f"{self.path.name} has no channel {name!r}" + (f" (did you mean {', '.join(near)}?)" if near else ""))

    def _load(self, name):
        v = self._cache.get(name)
        if v is None:
            v = np.asarray(self._f[name][: self._n], dtype=np.float64)
            v.flags.writeable = False
            self._cache[name] = v
        return v

    def _group_names(self, top):
        seen = []
        for n in self._names:
            parts = n.split("/")
            if len(parts) >= 3 and parts[0] == top and parts[1] not in seen:
                seen.append(parts[1])
        return seen

    @property
    def points(self) -> list[str]:
        """Output points (``outputs/<point>/x`` ...)."""
        return self._group_names("outputs")

    @property
    def bearings(self) -> list[str]:
        """Bearings with diagnostics (``bearings/<name>/...``)."""
        return self._group_names("bearings")

    def bearing_channel(self, bearing, quantity) -> str:
        return f"bearings/{bearing}/{quantity}"

    def bearing_quantities(self, bearing) -> list[str]:
        pre = f"bearings/{bearing}/"
        return [n[len(pre):] for n in self._names if n.startswith(pre)]
