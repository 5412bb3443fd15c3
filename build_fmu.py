"""Build the turbobearing FMUs from a checkout: ``python build_fmu.py [--out DIR] [--model M] ...``.

A thin entry to ``turbobearing.fmu.build`` (the installed ``turbobearing fmu build``); see its docstring.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))  # this checkout's turbobearing and fmu_src

from turbobearing.fmu.build import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
