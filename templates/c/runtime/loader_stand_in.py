"""Stand-ins for the names a C solver's loader (generated/NAME_ik_c.py) defines before its runtime
native_build.py: a solver `stand_in_ik`, whose source the unit tests (tests/test_native_build.py)
write into a folder of their own. No marker line: nothing here reaches a loader."""

import ctypes
from pathlib import Path

_MODULE = "stand_in_ik"
_SOURCE = Path(__file__).resolve().parent / f"{_MODULE}.c"
_BINDING = f"{_MODULE}_py.c"
_EXTENSION = f"_{_MODULE}_ext"
_LIBRARY = f"lib{_MODULE}.so"
CFLAGS = ("-std=c99", "-O3", "-fno-math-errno", "-fPIC")


class _Library:
    """The plain shared library's calls (ctypes): here the library itself, as `lib`."""

    def __init__(self, path):
        self.lib = ctypes.CDLL(str(path))
