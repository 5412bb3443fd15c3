"""Where numba keeps its compiled cache: a directory per exact source state of the package.

numba invalidates a cached function when its own file changes, not when a function it calls (and has
compiled into itself) changes in another file; a stale cache then runs old code. Keying the cache
directory by a hash of every source file of the package makes any change start a fresh cache. The
directory is persistent and writable (so FMUs, which are unpacked to new temporary folders on each
load, still find yesterday's compilation). ``TURBOBEARING_CACHE`` overrides the root.

numba's own locator names a file's cache folder by the file's absolute path and checks its freshness by
modification time, so two copies of the same sources (a checkout that pytest imports and the installed
copy its console script and FMUs import) compiled everything twice. The package's functions are located
by their path inside the package and stamped by their file's content instead: every copy of the same
sources shares one compilation.
"""

from __future__ import annotations

import functools
import hashlib
import os
import shutil
from pathlib import Path

# Generations kept: those used in the last few days, at most KEEP (~15 MB each). Counting alone (4 before)
# let two checkouts of different sources on one machine evict each other's compilation on every import.
KEEP = 12
MAX_AGE_S = 3 * 24 * 3600.0


def cache_root() -> Path:
    env = os.environ.get("TURBOBEARING_CACHE")
    if env:
        return Path(env)
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "turbobearing"


def source_hash(package_dir: Path) -> str:
    h = hashlib.sha1()
    for p in sorted(package_dir.rglob("*.py")):
        h.update(str(p.relative_to(package_dir)).encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


def configure() -> Path | None:
    """Point numba's cache at root/numba/<hash>; returns the directory (None if it cannot be made)."""
    import numba

    package = Path(__file__).resolve().parent
    user_dir = os.environ.get("NUMBA_CACHE_DIR")
    root = Path(user_dir) / "turbobearing" if user_dir else cache_root() / "numba"
    target = root / source_hash(package)
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None  # numba falls back to __pycache__ next to the sources
    if not user_dir:  # the user's own folder is theirs to prune
        numba.config.CACHE_DIR = str(target)
        _prune(root, target)
    _locate_package_functions(package, target)
    return target


@functools.lru_cache(maxsize=None)
def _content_stamp(py_file: str) -> str:
    with open(py_file, "rb") as f:
        return hashlib.sha1(f.read()).hexdigest()


def _locate_package_functions(package: Path, target: Path) -> None:
    """Cache the package's compiled functions under ``target``/<folder inside the package>, fresh while
    the file's content is unchanged (numba's locator interface; without it numba's own locators apply)."""
    try:
        from numba.core import caching

        locators = caching.CacheImpl._locator_classes
        bases = (caching._SourceFileBackedLocatorMixin, caching._CacheLocator)
    except (ImportError, AttributeError):
        return
    inside = str(package) + os.sep

    class PackageLocator(*bases):
        def __init__(self, py_func, py_file):
            self._py_file = py_file
            self._lineno = py_func.__code__.co_firstlineno
            folder = os.path.relpath(os.path.dirname(os.path.realpath(py_file)), package)
            self._cache_path = str(target / (package.name if folder == "." else folder.replace(os.sep, ".")))

        def get_cache_path(self):
            return self._cache_path

        def get_source_stamp(self):
            return _content_stamp(self._py_file)

        @classmethod
        def from_function(cls, py_func, py_file):
            if not os.path.realpath(py_file).startswith(inside):
                return None
            return super().from_function(py_func, py_file)

    locators.insert(0, PackageLocator)


def _prune(root: Path, keep: Path) -> None:
    """Mark ``keep`` as used now; remove generations unused for MAX_AGE_S and all but the KEEP newest."""
    try:
        os.utime(keep)
        now = keep.stat().st_mtime
        gens = sorted((d for d in root.iterdir() if d.is_dir() and d != keep), key=lambda d: d.stat().st_mtime, reverse=True)
        for i, d in enumerate(gens):
            if i >= KEEP - 1 or now - d.stat().st_mtime > MAX_AGE_S:
                shutil.rmtree(d, ignore_errors=True)
    except OSError:
        pass
