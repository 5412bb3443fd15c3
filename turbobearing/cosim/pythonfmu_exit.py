"""Work around pythonfmu 0.7's use-after-free at process exit (Linux, Python hosts), for any pythonfmu FMU.

pythonfmu's binary keeps a global ``std::shared_ptr<PyState>``. At exit the C++ static destructors destroy
it, then the ELF destructor ``onLibraryUnload`` -> ``finalizePythonInterpreter()`` assigns to it again:
heap corruption, SIGABRT at exit in 30-50 % of runs once numba has compiled something in the process.
Calling the exported ``finalizePythonInterpreter`` from Python's ``atexit`` (which runs before the C exit
handlers) empties it first; a second call finds it empty and does nothing.

Each loaded FMU binary has its own copy of that global, so every binary needs its own guard: our FMUs
install it themselves (``fmu_src/_base.py``, so any Python host is covered), the master installs it for
every FMU it loads (third-party pythonfmu FMUs included). Only where a Python host owns the interpreter
(``sys.argv[0]`` non-empty; pythonfmu's own embedded interpreter has ``['']``).
``TURBOBEARING_FMU_EXIT_GUARD=0`` disables it.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

_GUARDED: dict[str, object] = {}


def guard_pythonfmu_exit(library) -> bool:
    """Register ``finalizePythonInterpreter`` of the FMU binary ``library`` (a path) with atexit if it is a
    pythonfmu binary; True if guarded (now or before)."""
    if not sys.platform.startswith("linux") or os.environ.get("TURBOBEARING_FMU_EXIT_GUARD", "1") == "0":
        return False
    if not (sys.argv and sys.argv[0]):
        return False
    key = str(Path(library).resolve())
    if key in _GUARDED:
        return True
    if not Path(key).is_file():
        return False
    import atexit
    import ctypes
    try:
        # a handle of our own also keeps the library mapped until exit, when the host has long freed it
        handle = ctypes.CDLL(key)
        fn = handle.finalizePythonInterpreter
    except (OSError, AttributeError):  # not loadable here, or not a pythonfmu binary
        return False
    fn.restype = None
    _GUARDED[key] = handle
    atexit.register(fn)
    return True
