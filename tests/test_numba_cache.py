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
