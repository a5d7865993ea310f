"""The C solver's build, the same in every loader (generated/NAME_ik_c.py): find the system C compiler,
compile the solver once per hash of its sources and flags into the build cache, and load the build.

A loader compiles NAME_ik_py.c (the CPython extension module, which includes NAME_ik.c) where Python's
headers are installed, else NAME_ik.c alone as a shared library called through ctypes. The build's
folder is NAME_ik-<hash>: sha256 of the sources, the interpreter, the headers found and the flags,
so a changed source, another Python or other $IKGEN_CFLAGS builds anew; the build is written to a
scratch folder and renamed into place, so a build cut short is never loaded.
"""

import contextlib
import hashlib
import importlib.machinery
import importlib.util
import os
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

from loader_stand_in import _BINDING, _EXTENSION, _LIBRARY, _MODULE, _SOURCE, CFLAGS, _Library

# ---- runtime ----


class CompilerNotFound(RuntimeError):
    """No C compiler: set $CC or install cc, gcc or clang."""


def find_compiler():
    """$CC, else the first of cc, gcc, clang on the PATH (None when there is none)."""
    for candidate in (os.environ.get("CC"), "cc", "gcc", "clang"):
        if candidate and shutil.which(candidate.split()[0]):
            return candidate
    return None


def cache_dir():
    root = os.environ.get("IKGEN_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "ikgen"
    )
    return Path(root)


def _python_headers():
    """The folder of Python.h, or None where the headers are not installed."""
    include = sysconfig.get_paths().get("include")
    return include if include and os.path.isfile(os.path.join(include, "Python.h")) else None


def _numpy_headers():
    """(numpy's C headers folder, its version), or None where numpy is not installed."""
    try:
        import numpy as np
    except ImportError:
        return None
    include = np.get_include()
    return (
        (include, np.__version__) if os.path.isfile(os.path.join(include, "numpy", "arrayobject.h")) else None
    )


def compiler_flags():
    """CFLAGS, with $IKGEN_CFLAGS in place of the optimisation flags where it is set."""
    chosen = os.environ.get("IKGEN_CFLAGS")
    if chosen is None:
        return CFLAGS
    try:
        return (CFLAGS[0], *shlex.split(chosen), CFLAGS[-1])
    except ValueError as exc:  # an unclosed quote
        raise RuntimeError(f"IKGEN_CFLAGS: {exc}") from None


def _build_key(source):
    headers = (_python_headers(), _numpy_headers())
    tag = " ".join(
        (sysconfig.get_config_var("EXT_SUFFIX") or "", sys.version, str(headers), *compiler_flags())
    )
    parts = (source, source.with_suffix(".h"), source.parent / _BINDING)
    text = b"".join(part.read_bytes() for part in parts if part.is_file())
    return hashlib.sha256(text + tag.encode()).hexdigest()[:16]


def build(source=_SOURCE, folder=None):
    """Compile `source` once per hash into `folder`; returns (the native calls, path of the build)."""
    source = Path(source)
    target = (Path(folder) if folder is not None else cache_dir()) / f"{_MODULE}-{_build_key(source)}"
    try:
        return _load_build(target)
    except (ImportError, OSError):  # a damaged build (a truncated .so, say): build it again
        shutil.rmtree(target, ignore_errors=True)
    compiler = find_compiler()
    if compiler is None:
        raise CompilerNotFound("no C compiler found: set $CC or install cc, gcc or clang")
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        scratch = Path(tempfile.mkdtemp(dir=target.parent, prefix=".build-"))
    except OSError as exc:
        raise PermissionError(
            f"{target.parent}: cannot write the build cache ({exc.strerror or exc}); "
            "set IKGEN_CACHE to a writable folder"
        ) from None
    try:
        headers, binding = _python_headers(), source.parent / _BINDING
        if headers is not None and binding.is_file():
            suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
            numpy_headers = _numpy_headers()
            extra = ["-I", headers] + (
                [] if numpy_headers is None else ["-DIK_NUMPY", "-I", numpy_headers[0]]
            )
            _compile(compiler, binding, scratch / (_EXTENSION + suffix), extra)
        else:
            _compile(compiler, source, scratch / _LIBRARY, [])
        with contextlib.suppress(OSError):  # another process finished the same build first
            os.replace(scratch, target)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    try:
        return _load_build(target)
    except (ImportError, OSError) as exc:  # the compiler ran but wrote nothing that loads (-E, say)
        shutil.rmtree(target, ignore_errors=True)
        raise RuntimeError(f"{source.name}: the C compiler's output does not load ({exc})") from None


def _compile(compiler, source, library, extra):
    """The shared library (or extension module) `library` from `source`, with the system compiler."""
    link = ["-undefined", "dynamic_lookup"] if sys.platform == "darwin" else []
    command = [
        *compiler.split(),
        *compiler_flags(),
        *extra,
        "-shared",
        *link,
        "-I",
        str(source.parent),
        "-o",
        str(library),
    ]
    done = subprocess.run([*command, str(source), "-lm"], capture_output=True, text=True)
    if done.returncode != 0:
        said = done.stderr.strip() or done.stdout.strip()
        why = f":\n{said}" if said else f" ({compiler} exited with status {done.returncode}, saying nothing)"
        raise RuntimeError(f"{source.name}: the C compiler failed{why}")


def _load_build(target):
    """(native calls, path) of the build in `target`; FileNotFoundError when there is none."""
    for built in sorted(target.glob(_EXTENSION + "*")) if target.is_dir() else ():
        loader = importlib.machinery.ExtensionFileLoader(_EXTENSION, str(built))
        module = importlib.util.module_from_spec(
            importlib.util.spec_from_file_location(_EXTENSION, built, loader=loader)
        )
        loader.exec_module(module)
        return module, built
    if (target / _LIBRARY).is_file():
        return _Library(target / _LIBRARY), target / _LIBRARY
    raise FileNotFoundError(target)
