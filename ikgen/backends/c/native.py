"""Native solvers (``ikgen.compile``): the generated C solver, built with the system compiler and loaded."""

from __future__ import annotations

import contextlib
import functools
import hashlib
import importlib.metadata
import importlib.util
import os
import pickle
import re
import sys
import tempfile
import types
from pathlib import Path

from ...analysis import DEFAULT_TOL
from ...check import fail_on, self_check
from ...codegen.templates import template_dir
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
    hash of its source under ``cache_dir()``, and a robot built before is not derived again
    (``generated_folder``). With ``check`` the loaded solver is verified on seeded
    random configurations (as ``ikgen generate`` does) before it is returned.
    """
    if lang != "c":
        raise ValueError(f"lang: only 'c' is compiled, got {lang!r}")
    robot = spec if isinstance(spec, Robot) else load_spec(spec)
    solver = load_compiled(generated_folder(robot, tol, method), robot.name)
    if check:
        fail_on(robot, self_check(robot, solver))
    return solver


_FOLDER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*-[0-9a-f]{16}")  # <robot name>-<source hash>


def generated_folder(robot: Robot, tol: float, method: str) -> Path:
    """The build cache's folder of the robot's generated C files, named by the hash of their text.

    A robot compiled before is found through the cache's index (``derived/<key>``, the key a hash of
    the robot, the options and the generator itself, ``generator_fingerprint``) without deriving it
    again: a script's ``ikgen.compile(spec)`` costs its derivation once, not at every start. Anything
    else (no entry, an entry naming no such folder) derives and renders, writes the folder and the
    entry."""
    try:
        key = hashlib.sha256(pickle.dumps((robot, float(tol), method)) + generator_fingerprint().encode())
    except (pickle.PicklingError, TypeError, AttributeError):
        key = None
    entry = cache_dir() / "derived" / key.hexdigest()[:32] if key else None
    try:
        name = entry.read_text(encoding="utf-8").strip() if entry else ""
    except (OSError, UnicodeDecodeError):
        name = ""
    known = _FOLDER.fullmatch(name) and name.startswith(f"{robot.name}-")
    if known and (cache_dir() / name / f"{robot.name}_ik_c.py").is_file():
        return cache_dir() / name
    files = build(robot, lang="c", tol=tol, check=False, method=method).files
    digest = hashlib.sha256("".join(files[k] for k in sorted(files)).encode()).hexdigest()[:16]
    folder = cache_dir() / f"{robot.name}-{digest}"
    if not (folder / f"{robot.name}_ik_c.py").exists():
        write_files(files, folder)
    if entry is not None:  # a cache one may read but not write: the next compile derives again
        with contextlib.suppress(OSError):
            write_files({entry.name: folder.name + "\n"}, entry.parent)
    return folder


@functools.cache
def generator_fingerprint() -> str:
    """A hash of what a solver's text depends on besides the robot and the options: ikgen's sources
    and templates, and the sympy and Python versions (another sympy may print the same plan another
    way). Read once a process."""
    digest = hashlib.sha256(f"{importlib.metadata.version('sympy')} {sys.version}".encode())
    for root in (Path(__file__).resolve().parents[2], template_dir()):  # the ikgen package, templates/
        for path in sorted(root.rglob("*")):
            if path.suffix in (".py", ".j2", ".c", ".h") and path.is_file():
                digest.update(str(path.relative_to(root)).encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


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
