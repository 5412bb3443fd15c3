"""The C front of an FMU (``fmi2_front.c``): compiled with the machine's C compiler and put in the FMU
as the binary the host loads, with pythonfmu's binary beside it (``<id>.pythonfmu.so``)."""

from __future__ import annotations

import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile
from pathlib import Path

SOURCE = Path(__file__).with_name("fmi2_front.c")


def c_compiler() -> str | None:
    for cc in (sysconfig.get_config_var("CC") or "").split()[:1] + ["cc", "gcc", "clang"]:
        if cc and shutil.which(cc):
            return cc
    return None


def libpython() -> tuple[str, str]:
    """(path, soname) of this interpreter's shared Python library ("" where Python is linked statically)."""
    if not sysconfig.get_config_var("Py_ENABLE_SHARED"):
        return "", ""
    soname = sysconfig.get_config_var("INSTSONAME") or sysconfig.get_config_var("LDLIBRARY") or ""
    path = Path(sysconfig.get_config_var("LIBDIR") or "") / soname
    return (str(path) if path.is_file() else ""), soname


def compile_front(out: Path) -> None:
    """Compile the front to ``out`` (Linux); raises RuntimeError naming the compiler's complaint."""
    cc = c_compiler()
    if cc is None:
        raise RuntimeError("no C compiler (cc, gcc or clang) found")
    path, soname = libpython()
    cmd = [cc, "-O2", "-shared", "-fPIC", "-fvisibility=hidden", f'-DTB_LIBPYTHON="{path}"',
           f'-DTB_LIBPYTHON_SONAME="{soname}"', "-o", str(out), str(SOURCE), "-ldl", "-lpthread", "-Wl,-z,nodelete"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{r.stderr}")


def install_front(fmu: Path, model_identifier: str) -> bool:
    """Put the front into ``fmu`` as binaries/linux64/<id>.so (pythonfmu's binary becomes
    <id>.pythonfmu.so). False, with a warning on stderr, if it cannot be compiled: the FMU then keeps
    pythonfmu's binary (errors reported only as log lines, non-Python hosts need LD_PRELOAD of libpython)."""
    if not sys.platform.startswith("linux"):
        return False
    binary = f"binaries/linux64/{model_identifier}.so"
    with tempfile.TemporaryDirectory() as d:
        front = Path(d) / "front.so"
        try:
            compile_front(front)
        except RuntimeError as e:
            print(f"warning: {fmu.name}: built with pythonfmu's plain binary ({e})", file=sys.stderr)
            return False
        tmp = Path(d) / fmu.name
        with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as dst:
            for item in src.infolist():
                data = src.read(item)
                if item.filename == binary:
                    dst.writestr(f"binaries/linux64/{model_identifier}.pythonfmu.so", data)
                    dst.write(front, binary)
                else:
                    dst.writestr(item, data)
        shutil.move(str(tmp), fmu)
    return True
