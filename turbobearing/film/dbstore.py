"""Storage of film databases: ``.npz`` files with a JSON header and a content hash, and the user cache;
``cached_arrays`` keeps smaller precomputed tables (a thrust pad's fields) there the same way.

A database is a dict ``{"eps": (n_eps,), "ld": (n_ld,), "tables": (n_tab, n_ld, ...), "meta": {...}}``
plus, for the combined kind, ``"beta": (n_beta,)``.  ``meta`` records the kind, format version, grid,
solver settings and table names; the SHA-256 hash over header and arrays is written with the file and
checked on loading, so a damaged or edited file is rebuilt instead of silently used.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import zipfile
from pathlib import Path

import numpy as np

from turbobearing.errors import ParameterError

_ARRAYS = ("eps", "ld", "beta", "tables")


def content_hash(db):
    h = hashlib.sha256()
    h.update(json.dumps(db["meta"], sort_keys=True).encode())
    for k in _ARRAYS:
        if k in db:
            h.update(k.encode())
            h.update(np.ascontiguousarray(db[k], dtype=np.float64).tobytes())
    return h.hexdigest()


def save_database(db, path):
    """Write atomically (a concurrent reader never sees half a file); returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    meta = dict(db["meta"], hash=content_hash(db))
    arrays = {k: np.asarray(db[k], dtype=np.float64) for k in _ARRAYS if k in db}
    buf = io.BytesIO()
    np.savez_compressed(buf, meta=np.array(json.dumps(meta)), **arrays)
    tmp = path.with_name(path.name + f".{os.getpid()}.tmp")
    tmp.write_bytes(buf.getvalue())
    os.replace(tmp, path)
    return path


def load_database(path, kind=None, fmt=None, tables=None):
    """Load and verify; ParameterError if missing, foreign, of another kind/format, or corrupted."""
    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"database file {str(path)!r} does not exist")
    try:
        with np.load(path, allow_pickle=False) as z:
            db = {k: z[k] for k in _ARRAYS if k in z.files}
            meta = json.loads(str(z["meta"]))
    except (OSError, ValueError, KeyError) as exc:
        raise ParameterError(f"{str(path)!r} is not a turbobearing film database ({exc})") from None
    stored = meta.pop("hash", None)
    db["meta"] = meta
    if kind is not None and meta.get("kind") != kind:
        raise ParameterError(f"{str(path)!r} holds a {meta.get('kind')!r} database, expected {kind!r}")
    if (fmt is not None and meta.get("format") != fmt) or (tables is not None and tuple(meta.get("tables", ())) != tuple(tables)):
        raise ParameterError(f"{str(path)!r} has database format {meta.get('format')!r}; rebuild it")
    if stored != content_hash(db):
        raise ParameterError(f"{str(path)!r}: content hash mismatch (file corrupted or edited); rebuild it")
    db["hash"] = stored
    db["path"] = str(path)
    return db


def cache_dir():
    """$TURBOBEARING_CACHE, else $XDG_CACHE_HOME/turbobearing, else ~/.cache/turbobearing."""
    env = os.environ.get("TURBOBEARING_CACHE")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "turbobearing"


def cache_path(settings):
    key = hashlib.sha256(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:16]
    return cache_dir() / f"film-db-{settings['kind']}-{key}.npz"


def cached_or_build(settings, build, kind, fmt, tables):
    """Load the cached database for ``settings`` or build it with ``build()`` and store it."""
    path = cache_path(settings)
    if path.is_file():
        try:
            return load_database(path, kind, fmt, tables)
        except ParameterError:
            pass  # stale or damaged: rebuild below
    db = build()
    save_database(db, path)
    db["hash"] = content_hash(db)
    db["path"] = str(path)
    return db


def cached_arrays(kind, settings, build):
    """The dict of float64 arrays ``build()`` returns, stored in the user cache under a hash of ``settings``
    (a JSON-able dict; put the builder's source hash in it) and loaded from there by later processes. A
    damaged file (content hash mismatch) is rebuilt."""
    path = cache_dir() / f"{kind}-{hashlib.sha256(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:16]}.npz"
    if path.is_file():
        try:
            with np.load(path, allow_pickle=False) as z:
                arrays = {k: z[k] for k in z.files if k != "hash"}
                stored = str(z["hash"])
            if stored == _arrays_hash(arrays):
                return arrays
        except (OSError, ValueError, KeyError, zipfile.BadZipFile):
            pass  # unreadable: rebuild below
    arrays = {k: np.asarray(v, dtype=np.float64) for k, v in build().items()}
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        buf = io.BytesIO()
        np.savez(buf, hash=np.array(_arrays_hash(arrays)), **arrays)
        tmp = path.with_name(path.name + f".{os.getpid()}.tmp")
        tmp.write_bytes(buf.getvalue())
        os.replace(tmp, path)  # atomic: a concurrent reader never sees half a file
    except OSError:
        pass  # a read-only cache costs the build next time, nothing else
    return arrays


def _arrays_hash(arrays):
    h = hashlib.sha256()
    for k in sorted(arrays):
        h.update(k.encode())
        h.update(np.ascontiguousarray(arrays[k], dtype=np.float64).tobytes())
    return h.hexdigest()
