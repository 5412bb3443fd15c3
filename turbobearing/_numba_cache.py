"""Where numba keeps its compiled cache: a directory per exact source state of the package.

numba invalidates a cached function when its own file changes, not when a function it calls (and has
compiled into itself) changes in another file; a stale cache then runs old code. Keying the cache
directory by a hash of every source file of the package makes any change start a fresh cache. The
directory is persistent and writable (so FMUs, which are unpacked to new temporary folders on each
load, still find yesterday's compilation). ``TURBOBEARING_CACHE`` overrides the root.
"""

from __future__ import annotations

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

    if os.environ.get("NUMBA_CACHE_DIR"):
        return Path(os.environ["NUMBA_CACHE_DIR"])
    root = cache_root() / "numba"
    target = root / source_hash(Path(__file__).resolve().parent)
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None  # numba falls back to __pycache__ next to the sources
    numba.config.CACHE_DIR = str(target)
    _prune(root, target)
    return target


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
