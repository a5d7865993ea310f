"""Native solvers (``ikgen.compile``): the generated C solver, built with the system compiler and loaded."""

from __future__ import annotations

import hashlib
import importlib.util
import os
import tempfile
import types
from pathlib import Path

from ...analysis import DEFAULT_TOL
from ...check import fail_on, self_check
from ...errors import CompileFailed, CompilerNotFound
from ...generate import build, write_files
from ...model import Robot
from ...spec import load_spec


def cache_dir() -> Path:
    """$IKGEN_CACHE, else $XDG_CACHE_HOME/ikgen, else ~/.cache/ikgen."""
    root = os.environ.get("IKGEN_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "ikgen"
    )
    return Path(root)


def load_loader(folder: Path, name: str) -> types.ModuleType:
    """Import ``folder/<name>_ik_c.py`` (the generated loader) as a module."""
    path = Path(folder) / f"{name}_ik_c.py"
    spec = importlib.util.spec_from_file_location(f"{name}_ik_c_{abs(hash(str(path)))}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def compile(  # noqa: A001 - the API name
    spec: str | os.PathLike | Robot,
    lang: str = "c",
    tol: float = DEFAULT_TOL,
    check: bool = True,
    method: str = "auto",
):
    """Build the C solver of ``spec`` (a path or a Robot) and return it, loaded.

    The result has ``solve``, ``solve_all`` and ``fk`` like the Python module, plus
    ``solve_batch(poses)`` for (N, 4, 4) arrays. The build (a CPython extension module) is cached by the
    hash of its source under ``cache_dir()``. With ``check`` the loaded solver is verified on seeded
    random configurations (as ``ikgen generate`` does) before it is returned.
    """
    if lang != "c":
        raise ValueError(f"lang: only 'c' is compiled, got {lang!r}")
    robot = spec if isinstance(spec, Robot) else load_spec(spec)
    files = build(robot, lang="c", tol=tol, check=False, method=method).files
    digest = hashlib.sha256("".join(files[k] for k in sorted(files)).encode()).hexdigest()[:16]
    folder = cache_dir() / f"{robot.name}-{digest}"
    if not (folder / f"{robot.name}_ik_c.py").exists():
        write_files(files, folder)
    solver = load_compiled(folder, robot.name)
    if check:
        fail_on(robot, self_check(robot, solver))
    return solver


def load_compiled(folder: Path, name: str):
    """Build (once) and load the C solver whose generated files are in ``folder``."""
    loader = load_loader(folder, name)
    try:
        return loader.load(folder)
    except loader.CompilerNotFound as exc:
        raise CompilerNotFound(str(exc)) from None
    except RuntimeError as exc:
        lines = [line for line in str(exc).splitlines() if line.strip()]
        raise CompileFailed(" ".join(lines[:2])) from None


def check_c(robot: Robot, files: dict[str, str]) -> list[str]:
    """Compile the C files in a scratch folder and run the self-check on the compiled solver."""
    with tempfile.TemporaryDirectory() as tmp:
        write_files(files, tmp)
        return self_check(robot, load_compiled(Path(tmp), robot.name))
