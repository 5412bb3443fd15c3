"""The compiled-code cache keeps recent generations (several checkouts on one machine) and drops old ones."""

import os
import time

from turbobearing import _numba_cache as nc


def test_prune_keeps_recent_generations_and_drops_old_or_surplus_ones(tmp_path):
    now = time.time()
    ages = {"current": 0.0, "recent1": 3600.0, "recent2": 86400.0, "stale": nc.MAX_AGE_S + 3600.0}
    ages.update({f"many{i:02d}": 60.0 * (i + 2) for i in range(nc.KEEP)})  # more recent ones than KEEP
    for name, age in ages.items():
        d = tmp_path / name
        d.mkdir()
        os.utime(d, (now - age, now - age))
    nc._prune(tmp_path, tmp_path / "current")
    left = {d.name for d in tmp_path.iterdir()}
    assert "current" in left and "stale" not in left
    assert len(left) == nc.KEEP
    # the newest survive: current plus the KEEP - 1 most recently used others
    newest = sorted((n for n in ages if n != "current"), key=ages.get)[:nc.KEEP - 1]
    assert left == {"current", *newest}



def test_a_copy_of_the_same_sources_finds_their_compilation(tmp_path):
    """The checkout pytest imports and the installed copy a console script or FMU imports are the same
    sources at two paths: the copy loads what this process compiled (numba's own locator would compile
    everything again, keyed by the absolute path and stamped by modification time)."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    from turbobearing.lubricant import walther_nu

    walther_nu(0.8, 3.5, 350.0)  # compiled or loaded here, so in this sources' cache either way
    copy = tmp_path / "copy"
    shutil.copytree(Path(nc.__file__).resolve().parent, copy / "turbobearing", ignore=shutil.ignore_patterns("__pycache__"))
    probe = ("import turbobearing; from turbobearing.lubricant import walther_nu; walther_nu(0.8, 3.5, 350.0); "
             "print(turbobearing.__file__, sum(walther_nu.stats.cache_hits.values()), sum(walther_nu.stats.cache_misses.values()))")
    out = subprocess.run([sys.executable, "-c", probe], cwd=copy, env=dict(os.environ, PYTHONPATH=str(copy)),
                         capture_output=True, text=True, check=True).stdout.split()
    assert out[0].startswith(str(copy))
    assert out[1:] == ["1", "0"]  # loaded, not compiled
