"""What the commands share: the consoles, the options every command takes, and loading the spec, the
plan and the solver with their errors as ``UserError`` lines."""

from __future__ import annotations

import contextlib
import math
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.console import Console

from .cli_io import UserError
from .errors import LANGUAGES, METHODS, NoDecomposition
from .model import Robot
from .spec import load_spec

# Piped output (files, CI logs) gets a wide console so tables are never cut.
out = Console(highlight=False, soft_wrap=True, width=None if sys.stdout.isatty() else 200)
err = Console(stderr=True, highlight=False, soft_wrap=True)

SpecArg = Annotated[Path, typer.Argument(help="Robot spec (YAML).", show_default=False)]
PoseOpt = Annotated[str | None, typer.Option("--pose", help="16 numbers row-major, or a JSON 4×4.")]
XyzOpt = Annotated[tuple[str, str, str] | None, typer.Option("--xyz", help="Target position.")]
RpyOpt = Annotated[tuple[str, str, str] | None, typer.Option("--rpy", help="Target roll, pitch, yaw (URDF).")]
PlotOpt = Annotated[Path | None, typer.Option("--plot", help="Write a figure: .png, .svg or .pdf.")]


def _positive_tol(value: float) -> float:
    if not (math.isfinite(value) and value > 0):
        raise UserError(f"--tol: must be a positive finite number, got {value}")
    return value


TolOpt = Annotated[
    float, typer.Option("--tol", help="Geometric tolerance (radians and metres).", callback=_positive_tol)
]


def positive_bound(ctx: typer.Context, param: typer.CallbackParam, value: float) -> float:
    """A path bound: a positive, finite number (zero would halve the path without end)."""
    if not (value > 0 and math.isfinite(value)):
        raise UserError(f"{param.opts[0]}: must be a positive finite number, got {value}")
    return value


def load_robot(spec: Path) -> Robot:
    return load_spec(spec)


SOLVER_LANGUAGES = ("python", "c")  # the backends solve and verify run (ikfast is C++ for another host)
LangOpt = Annotated[str, typer.Option("--lang", help="Use the python module or the compiled c solver.")]


def _method(value: str) -> str:
    if value not in METHODS:
        raise UserError(f"--method: unknown method {value!r}; choose from {', '.join(METHODS)}")
    return value


MethodOpt = Annotated[
    str,
    typer.Option(
        "--method",
        help="auto: a closed form where one fits, else numeric; analytic: closed form or an error; numeric.",
        callback=_method,
    ),
]


def build_or_fail(spec: Path, robot: Robot, **options):
    """Derive and render, turning "no family fits" into a user error that names the spec."""
    from .generate import build

    try:
        return build(robot, **options)
    except NoDecomposition as exc:
        raise UserError(f"{spec}: no closed-form decomposition fits: {exc}") from None


def solver_language(lang: str) -> str:
    """``lang`` when solve, verify, path and reach can run it here."""
    if lang not in LANGUAGES:
        raise UserError(f"--lang: unknown language {lang!r}; choose from {', '.join(SOLVER_LANGUAGES)}")
    if lang not in SOLVER_LANGUAGES:
        raise UserError(f"--lang: {lang!r} cannot be run here; choose from {', '.join(SOLVER_LANGUAGES)}")
    return lang


def load_solver(spec: Path, robot: Robot, lang: str, tol: float, method: str):
    """The loaded solver of ``robot``: the Python module, or the compiled C solver (unchecked)."""
    from .backends.c.native import compile as compile_c

    solver_language(lang)
    if lang == "python":
        return build_or_fail(spec, robot, tol=tol, check=False, method=method).module
    try:
        with build_folder_errors():
            return compile_c(robot, tol=tol, check=False, method=method)
    except NoDecomposition as exc:
        raise UserError(f"{spec}: no closed-form decomposition fits: {exc}") from None


@contextlib.contextmanager
def build_folder_errors() -> Iterator[None]:
    """An OSError while the C solver is written and built (a read-only or missing $IKGEN_CACHE, a
    full disk) as one line naming the folder: ``IKGEN_CACHE (path): reason``."""
    from .backends.c.native import cache_dir

    try:
        yield
    except OSError as exc:
        cache = cache_dir()
        where = Path(exc.filename) if exc.filename else cache
        reason = exc.strerror or str(exc)
        if where == cache or cache in where.parents:
            raise UserError(f"IKGEN_CACHE ({cache}): {reason}") from None
        raise UserError(f"cannot build the C solver in {where}: {reason}") from None


def solve_all_or_fail(solver, T: np.ndarray, **options):
    try:
        return solver.solve_all(T.tolist(), **options)
    except ValueError as exc:
        raise UserError(f"--pose: {str(exc).removeprefix('pose: ')}") from None
