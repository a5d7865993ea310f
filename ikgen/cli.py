"""The ``ikgen`` command line: generate, import, analyze, explain, solve, verify, fk, path."""

from __future__ import annotations

import contextlib
import json
import math
import re
import sys
import time
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Annotated

import numpy as np
import sympy as sp
import typer
from rich.console import Console
from rich.table import Table

from .analysis import DEFAULT_TOL, axis_relations, degeneracy
from .backends.c.native import CompileFailed, CompilerNotFound, check_c
from .backends.ikfast.native import check_ikfast
from .backends.ikfast.printer import NoIkType
from .check import GenerationError, fail_on
from .derive import METHODS
from .families import NoDecomposition, choose_decomposition
from .generate import LANGUAGES, build, write_files
from .model import Robot
from .snap import snap_axes
from .spec import SpecError, load_spec

app = typer.Typer(
    add_completion=False,
    pretty_exceptions_enable=False,
    no_args_is_help=True,
    help="Symbolic analytic inverse kinematics: robot spec in, closed-form solver out.",
)
# Piped output (files, CI logs) gets a wide console so tables are never cut.
out = Console(highlight=False, soft_wrap=True, width=None if sys.stdout.isatty() else 200)
err = Console(stderr=True, highlight=False, soft_wrap=True)

SpecArg = Annotated[Path, typer.Argument(help="Robot spec (YAML).", show_default=False)]


def _positive_tol(value: float) -> float:
    if not (math.isfinite(value) and value > 0):
        raise UserError(f"--tol: must be a positive finite number, got {value}")
    return value


TolOpt = Annotated[
    float, typer.Option("--tol", help="Geometric tolerance (radians and metres).", callback=_positive_tol)
]


class UserError(Exception):
    """A problem the user can fix; printed as one line, exit status 2."""


def _positive_bound(ctx: typer.Context, param: typer.CallbackParam, value: float) -> float:
    """A path bound: a positive, finite number (zero would halve the path without end)."""
    if not (value > 0 and math.isfinite(value)):
        raise UserError(f"{param.opts[0]}: must be a positive finite number, got {value}")
    return value


def _load(spec: Path) -> Robot:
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


def _build(spec: Path, robot: Robot, **options):
    """Derive and render, turning "no family fits" into a user error that names the spec."""
    try:
        return build(robot, **options)
    except NoDecomposition as exc:
        raise UserError(f"{spec}: no closed-form decomposition fits: {exc}") from None


def _solver(spec: Path, robot: Robot, lang: str, tol: float, method: str):
    """The loaded solver of ``robot``: the Python module, or the compiled C solver (unchecked)."""
    from .backends.c.native import compile as compile_c

    if lang not in LANGUAGES:
        raise UserError(f"--lang: unknown language {lang!r}; choose from {', '.join(SOLVER_LANGUAGES)}")
    if lang not in SOLVER_LANGUAGES:
        raise UserError(f"--lang: {lang!r} cannot be run here; choose from {', '.join(SOLVER_LANGUAGES)}")
    if lang == "python":
        return _build(spec, robot, tol=tol, check=False, method=method).module
    try:
        with _build_folder_errors():
            return compile_c(robot, tol=tol, check=False, method=method)
    except NoDecomposition as exc:
        raise UserError(f"{spec}: no closed-form decomposition fits: {exc}") from None


@contextlib.contextmanager
def _build_folder_errors() -> Iterator[None]:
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


def _write(files: dict[str, str], output: Path) -> list[Path]:
    """`write_files` into `output`, creating it; on failure no folder made here is left behind."""
    from .urdf import missing_folders, remove_empty

    made = missing_folders(output.absolute())
    try:
        return write_files(files, output)
    except OSError as exc:
        remove_empty(made)
        raise UserError(f"-o: cannot write to {output}: {exc.strerror or exc}") from None


@app.command()
def generate(
    spec: SpecArg,
    lang: Annotated[str, typer.Option("--lang", help=f"Output language: {', '.join(LANGUAGES)}.")] = "python",
    output: Annotated[Path, typer.Option("-o", "--output", help="Output folder.")] = Path("generated"),
    tol: TolOpt = DEFAULT_TOL,
    check: Annotated[
        bool, typer.Option("--check/--no-check", help="Compile and test a C solver before writing it.")
    ] = True,
    method: MethodOpt = "auto",
) -> None:
    """Write the closed-form solver of SPEC: DIR/<name>_ik.py, or with --lang c DIR/<name>_ik.{h,c},
    its Python binding DIR/<name>_ik_py.c and the Python loader DIR/<name>_ik_c.py."""
    if lang not in LANGUAGES:
        raise UserError(f"--lang: unknown language {lang!r}; choose from {', '.join(LANGUAGES)}")
    robot = _load(spec)
    start = time.perf_counter()
    try:
        result = _build(spec, robot, lang=lang, tol=tol, method=method)
    except NoIkType as exc:
        raise UserError(f"{spec}: --lang ikfast: {exc}") from None
    note = ""
    if lang in ("c", "ikfast") and check:
        try:
            with _build_folder_errors():
                if lang == "c":
                    fail_on(robot, check_c(robot, result.files))
                    note = "; compiled and checked"
                else:
                    fail_on(robot, check_ikfast(result.files))
                    note = "; compiled (C++11, warnings as errors)"
        except CompilerNotFound as exc:
            raise UserError(f"{exc} (or pass --no-check to write the files unchecked)") from None
    paths = _write(result.files, output)
    elapsed = time.perf_counter() - start
    for p in paths:
        out.print(f"wrote {p}")
    plan = result.plan
    if plan.method == "numeric":
        family = plan.family_dimension or plan.free_flags  # held joints, or a degenerate chain
        status = "'infinite' (one member of each family)" if family else "'numeric'"
        out.print(f"{plan.derivation[0].title}; solutions carry status {status}{note}; {elapsed:.2f} s")
    else:
        out.print(f"pattern: {plan.pattern}; at most {plan.max_solutions} solutions{note}; {elapsed:.2f} s")


@app.command("import")
def import_urdf(
    urdf: Annotated[Path, typer.Argument(help="Robot description (URDF).", show_default=False)],
    base: Annotated[str, typer.Option("--base", help="Link the chain starts from.", show_default=False)],
    tip: Annotated[str, typer.Option("--tip", help="Link the chain ends at (the tool).", show_default=False)],
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Spec file to write (default: print it).")
    ] = None,
    name: Annotated[str | None, typer.Option("--name", help="Robot name (default: the URDF's).")] = None,
    task: Annotated[str, typer.Option("--task", help="Task of the spec.")] = "transform6d",
) -> None:
    """Write a chain spec of the URDF's joints from BASE to TIP (fixed joints folded in)."""
    from .urdf import urdf_to_spec, write_spec

    spec = urdf_to_spec(urdf, base, tip, name=name, task=task)
    try:
        text = write_spec(spec, output)
    except OSError as exc:
        raise UserError(f"-o: cannot write {output}: {exc.strerror or exc}") from None
    if output is None:
        out.print(text, markup=False, end="")
    else:
        joints = len(spec["chain"])
        out.print(f"wrote {output}: {spec['name']}, {joints} joints from {base} to {tip}")


@app.command()
def analyze(spec: SpecArg, tol: TolOpt = DEFAULT_TOL) -> None:
    """Joint-axis relations, the counting rule and the decomposition chosen."""
    robot = _load(spec)
    out.print(f"[bold]{robot.name}[/bold] ({robot.source}): {robot.dof} joints, task {robot.task.kind}")
    out.print(f"geometric tolerance: {tol:g} (radians for angles, metres for distances)")
    joints = Table(title="joints at q = 0 (base frame)")
    for col in ("#", "name", "type", "axis h", "point o", "limits"):
        joints.add_column(col)
    for i, (j, h, o) in enumerate(zip(robot.joints, robot.H, robot.joint_points(), strict=True)):
        lim = "continuous" if j.limits is None else f"[{j.limits[0]:g}, {j.limits[1]:g}]"
        joints.add_row(str(i + 1), j.name, j.kind, _vec(h), _vec(o) if j.revolute else "-", lim)
    out.print(joints)
    rel = Table(title="axis relations")
    for col in ("joints", "relation", "angle (deg)", "distance (m)"):
        rel.add_column(col)
    for r in axis_relations(robot, tol):
        dist = "-" if r.distance is None else f"{r.distance:.6g}"
        rel.add_row(f"{r.i + 1}–{r.j + 1}", r.describe(), f"{math.degrees(r.angle):.6g}", dist)
    out.print(rel)
    tasks = Table(title="task constraints (stacked)")
    for col in ("#", "constraint", "m", "target pose"):
        tasks.add_column(col)
    for k, c in enumerate(robot.task.constraints, 1):
        tasks.add_row(str(k), c.describe(), str(c.dimension), str(robot.task.target_of(c) + 1))
    out.print(tasks)
    out.print(f"n = {robot.dof} joints against m = {robot.task_dimension} task dimensions")
    out.print(f"counting rule: {degeneracy(robot, tol).describe()}")  # with the generic rank
    ideal, moves = snap_axes(robot, tol)
    if moves:
        out.print("snapped to the exact model (the generated solver polishes on the true fk):")
        for m in moves:
            out.print(f"  - {m.describe()}")
    try:
        dec = choose_decomposition(ideal, tol)
    except NoDecomposition as exc:
        out.print(f"decomposition: none fits: {exc}")
        if robot.dof >= robot.task_dimension:
            out.print("generate will write a numeric solver (damped Newton with restarts, status 'numeric')")
        return
    out.print(f"decomposition: [bold]{dec.pattern}[/bold]")
    for line in dec.summary:
        out.print(f"  - {line}")


@app.command()
def explain(
    spec: SpecArg,
    latex: Annotated[bool, typer.Option("--latex", help="Print the equations as LaTeX.")] = False,
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """The derivation, step by step, with every closed form as an equation."""
    robot = _load(spec)
    plan = _build(spec, robot, tol=tol, check=False, method=method).plan
    out.print(f"[bold]{robot.name}[/bold]: {plan.pattern}")
    out.print(f"at most {plan.max_solutions} solutions\n")
    for k, step in enumerate(plan.derivation, 1):
        out.print(f"[bold]{k}. {step.title}[/bold]")
        for eq in step.equations:
            text = sp.latex(eq) if latex else sp.pretty(eq, use_unicode=True, wrap_line=False)
            out.print(text, markup=False)
        if step.note:
            out.print(step.note)
        out.print()


@app.command()
def solve(
    spec: SpecArg,
    pose: Annotated[str | None, typer.Option("--pose", help="16 numbers row-major, or a JSON 4×4.")] = None,
    xyz: Annotated[tuple[str, str, str] | None, typer.Option("--xyz", help="Target position.")] = None,
    rpy: Annotated[
        tuple[str, str, str] | None, typer.Option("--rpy", help="Target roll, pitch, yaw (URDF).")
    ] = None,
    all_turns: Annotated[
        bool, typer.Option("--all-turns", help="List every 2π turn inside the limits.")
    ] = False,
    ignore_limits: Annotated[
        bool, typer.Option("--ignore-limits", help="Every branch, wrapped to [−π, π], limits or not.")
    ] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON.")] = False,
    lang: LangOpt = "python",
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """Every IK solution of a pose, as a table."""
    from .kinematics import pose_error

    robot = _load(spec)
    T = _parse_pose(pose, xyz, rpy, len(robot.task.targets))
    solver = _solver(spec, robot, lang, tol, method)
    try:
        result = solver.solve_all(T.tolist(), all_turns=all_turns, ignore_limits=ignore_limits)
    except ValueError as exc:
        raise UserError(f"--pose: {str(exc).removeprefix('pose: ')}") from None
    if as_json:
        out.print_json(
            json.dumps(
                {
                    "status": result.status,
                    "singular": result.singular,
                    "free_joints": result.free_joints,
                    "solutions": result.solutions,
                }
            )
        )
        return
    table = Table(title=f"{robot.name}: {len(result.solutions)} solution(s), status {result.status}")
    table.add_column("#")
    for name in robot.joint_names:
        table.add_column(name, justify="right")
    table.add_column("pos. error (m)", justify="right")
    rotates = any(c.position_rows < c.dimension for c in robot.task.constraints)
    if rotates:
        table.add_column("rot. error (rad)", justify="right")
    for k, q in enumerate(result.solutions, 1):
        ep, er = pose_error(robot, q, T)
        table.add_row(str(k), *[f"{v:.9f}" for v in q], f"{ep:.1e}", *([f"{er:.1e}"] if rotates else []))
    out.print(table)
    notes = []
    if result.singular:
        notes.append("singular pose")
    if result.status == "infinite":
        names = ", ".join(robot.joint_names[j] for j in result.free_joints)
        notes.append(f"infinitely many solutions: {names} free (representative shown)")
    if result.status == "numeric":
        notes.append("found by the numeric solver: other solutions may exist")
    if result.status == "none":
        notes.append("no solution: the pose is unreachable or outside the joint limits")
    for n in notes:
        out.print(n)


@app.command()
def verify(
    spec: SpecArg,
    samples: Annotated[int, typer.Option("--samples", help="Random configurations to check.", min=1)] = 20,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the configurations.")] = 0,
    starts: Annotated[int, typer.Option("--starts", help="IPOPT starts per pose (completeness).", min=0)] = 4,
    lang: LangOpt = "python",
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
    skip: Annotated[
        list[str] | None,
        typer.Option(
            "--skip", help="Skip a check (repeatable): residual, found, recovery, completeness, special."
        ),
    ] = None,
) -> None:
    """Check the solver of SPEC: residuals, recovery, completeness against IPOPT, special poses.
    A check with nothing to judge (e.g. casadi missing) is "not run" and fails unless skipped."""
    from .verify import CHECKS
    from .verify import verify as run_verify

    unknown = sorted(set(skip or ()) - CHECKS.keys())
    if unknown:
        raise UserError(f"--skip: unknown check {', '.join(unknown)}; choose from {', '.join(CHECKS)}")
    robot = _load(spec)
    solver = _solver(spec, robot, lang, tol, method)
    report = run_verify(robot, solver, samples=samples, seed=seed, starts=starts, skip=set(skip or ()))
    table = Table(title=f"{robot.name} ({report.method}, {lang}): {samples} configurations, seed {seed}")
    for col in ("check", "result", "detail"):
        table.add_column(col)
    styles = {"FAIL": "[bold red]FAIL[/bold red]", "not run": "[bold red]not run[/bold red]"}
    for check in report.checks:
        table.add_row(check.name, styles.get(check.result, check.result), check.detail)
    out.print(table)
    for miss in report.misses:
        out.print(f"miss: {miss}", markup=False)
    if not report.passed:
        raise typer.Exit(1)


@app.command()
def fk(
    spec: SpecArg,
    q: Annotated[str, typer.Option("--q", help="Joint values, comma or space separated.")],
    as_json: Annotated[
        bool, typer.Option("--json", help="Print the pose(s) as JSON, as `ikgen solve --pose` reads them.")
    ] = False,
) -> None:
    """Forward kinematics of one configuration: the pose of each frame the task reads (the tool, or
    a link, moved to the task's local point), so `ikgen solve` of the printed pose finds q again."""
    from .kinematics import task_frames

    robot = _load(spec)
    values = _numbers(q, "--q")
    if len(values) != robot.dof:
        raise UserError(f"--q: expected {robot.dof} joint values, got {len(values)}")
    frames = task_frames(robot, values)
    if as_json:
        out.print(json.dumps(frames[0].tolist() if len(frames) == 1 else frames.tolist()), markup=False)
        return
    for (link, local), T in zip(robot.task.targets, frames, strict=True):
        table = Table(title=f"{robot.name}: {_frame_name(robot, link, local)} pose")
        for col in ("", "x", "y", "z", "p"):
            table.add_column(col, justify="right")
        for i, label in enumerate(("x", "y", "z", "")):
            table.add_row(label, *[f"{v:.9f}" for v in T[i]])
        out.print(table)
        r, p, y = _rpy(T[:3, :3])
        out.print(f"xyz: {_vec(T[:3, 3])}  rpy: ({r:.9f}, {p:.9f}, {y:.9f})")


def _frame_name(robot: Robot, link: int, local: tuple[float, float, float]) -> str:
    """'tool', or 'link NAME', plus ' at local point (x, y, z)' when the task reads a point on it."""
    from .tasks import TOOL

    name = "tool" if link == TOOL else f"link {robot.joint_names[link]}"
    return name if not any(local) else f"{name} at local point {_vec(local)}"


def _vec(v) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in v) + ")"


@app.command()
def path(
    spec: SpecArg,
    poses: Annotated[
        Path | None,
        typer.Option(
            "--poses", help="Tool poses: .npy (K, 4, 4), .json (a list of 4×4), .csv (16 numbers a row)."
        ),
    ] = None,
    start: Annotated[
        str | None, typer.Option("--from", help="Start pose: 16 numbers row-major, or a JSON 4×4.")
    ] = None,
    end: Annotated[str | None, typer.Option("--to", help="End pose, as --from.")] = None,
    steps: Annotated[
        int, typer.Option("--steps", help="Segments of the straight line --from → --to.", min=1)
    ] = 20,
    q0: Annotated[
        str | None, typer.Option("--q0", help="Start configuration (default: nearest mid-range).")
    ] = None,
    max_deviation: Annotated[
        float,
        typer.Option(
            "--max-deviation",
            help="Metres off the Cartesian path between waypoints.",
            callback=_positive_bound,
        ),
    ] = 1e-3,
    max_rotation: Annotated[
        float,
        typer.Option(
            "--max-rotation",
            help="Radians off the Cartesian path between waypoints.",
            callback=_positive_bound,
        ),
    ] = 1e-3,
    max_joint_step: Annotated[
        float,
        typer.Option(
            "--max-joint-step", help="Largest joint move between output rows.", callback=_positive_bound
        ),
    ] = 0.05,
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Write q to .csv, .json or .npz.")
    ] = None,
    lang: LangOpt = "python",
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """Follow a Cartesian path (a file of poses, or the straight line between two) on one branch,
    never jumping: where the branch does not go on (out of reach, a singularity, a joint limit) the
    path stops there with the reason."""
    from rich.progress import Progress

    from . import motion

    robot = _load(spec)
    if robot.task.kind != "transform6d":
        raise UserError(f"{spec}: task: path follows full tool poses (transform6d), not {robot.task.kind}")
    if output is not None and output.suffix not in (".csv", ".json", ".npz"):
        raise UserError(f"-o: {output}: write .csv, .json or .npz")
    if (poses is None) == (start is None and end is None):
        raise UserError("--poses: give either --poses FILE or --from POSE --to POSE")
    if poses is None:
        if start is None or end is None:
            raise UserError(f"--{'to' if end is None else 'from'}: give both --from and --to")
        targets = motion.straight_line(_rigid_pose(start, "--from"), _rigid_pose(end, "--to"), steps)
    else:
        targets = _read_poses(poses)
    lo, hi = np.array(robot.limits_or_default()).T
    q_start = (lo + hi) / 2 if q0 is None else np.array(_numbers(q0, "--q0"))
    if len(q_start) != robot.dof:
        raise UserError(f"--q0: expected {robot.dof} joint values, got {len(q_start)}")
    solver = _solver(spec, robot, lang, tol, method)
    with Progress(console=err, transient=True, disable=len(targets) < 100) as bar:
        task = bar.add_task("following", total=len(targets))
        result = motion.follow(
            solver,
            targets,
            q_start,
            max_deviation=max_deviation,
            max_rotation=max_rotation,
            max_joint_step=max_joint_step,
            progress=lambda k: bar.update(task, completed=k + 1),
        )
    if not result.ok:
        raise UserError(f"{spec}: path: {result.events[0].kind}: {result.events[0].message}")
    if output is not None:
        _write_path(output, robot, result)
    step = float(np.abs(np.diff(result.q, axis=0)).max()) if len(result.q) > 1 else 0.0
    out.print(
        f"{robot.name}: {result.poses_reached} poses followed in {len(result.q)} configurations, "
        f"largest joint step {step:.4f}" + (f", written to {output}" if output is not None else "")
    )


def _read_poses(path: Path) -> list[np.ndarray]:
    """The poses of a --poses file (.npy, .json or .csv), each a 4×4 rigid transform."""
    try:
        if path.suffix == ".npy":
            data = np.load(path, allow_pickle=False)
        elif path.suffix == ".json":
            data = np.array(json.loads(path.read_text(encoding="utf-8")), dtype=float)
        elif path.suffix == ".csv":
            data = np.loadtxt(path, delimiter=",", ndmin=2)
        else:
            raise UserError(f"--poses: {path}: read .npy, .json or .csv")
    except (ValueError, TypeError, RecursionError, OverflowError) as exc:
        raise UserError(f"--poses: {path}: not a list of poses ({str(exc)[:60]})") from None
    shape_ok = isinstance(data, np.ndarray) and (
        data.shape == (4, 4) or (data.ndim in (2, 3) and data.shape[1:] in ((16,), (4, 4)))
    )
    if not shape_ok or data.dtype.kind not in "iuf" or data.size == 0 or not np.all(np.isfinite(data)):
        raise UserError(f"--poses: {path}: expected finite 4×4 poses ((K, 4, 4), or 16 numbers a row)")
    poses = list(np.asarray(data, dtype=float).reshape(-1, 4, 4))
    for k, T in enumerate(poses):
        if not _is_rigid(T):
            raise UserError(f"--poses: {path}: pose {k} is not a rigid transform")
    return poses


def _rigid_pose(text: str, option: str) -> np.ndarray:
    """A 4×4 rigid transform from an option (16 numbers row-major, 12 without the last row, or JSON)."""
    values = _numbers(text, option)
    if len(values) == 12:
        values += [0.0, 0.0, 0.0, 1.0]
    if len(values) != 16:
        raise UserError(f"{option}: expected 16 numbers (a 4×4 matrix, row-major), got {len(values)}")
    T = np.array(values).reshape(4, 4)
    if not _is_rigid(T):
        raise UserError(f"{option}: not a rigid transform (an orthonormal rotation, last row 0 0 0 1)")
    return T


def _is_rigid(T: np.ndarray) -> bool:
    R = T[:3, :3]
    orthonormal = np.abs(R.T @ R - np.eye(3)).max() <= 1e-6 and abs(np.linalg.det(R) - 1) <= 1e-6
    return bool(orthonormal and not np.abs(T[3] - [0, 0, 0, 1]).max())


def _write_path(output: Path, robot: Robot, result) -> None:
    """The path's configurations into -o (written whole or not at all)."""
    import os
    import tempfile

    folder = output.absolute().parent
    if not folder.is_dir():
        raise UserError(f"-o: {output}: no folder {folder}")
    try:
        with tempfile.NamedTemporaryFile("wb", dir=folder, suffix=output.suffix, delete=False) as handle:
            if output.suffix == ".npz":
                np.savez(handle, q=result.q, waypoints=np.array(result.waypoints))
            elif output.suffix == ".json":
                data = {
                    "joints": list(robot.joint_names),
                    "q": result.q.tolist(),
                    "waypoints": result.waypoints,
                }
                handle.write(json.dumps(data).encode())
            else:
                header = ",".join(_csv_name(n) for n in robot.joint_names)
                rows = "\n".join(",".join(repr(float(v)) for v in row) for row in result.q)
                handle.write(f"{header}\n{rows}\n".encode())
        os.chmod(handle.name, 0o666 & ~_umask())  # as a file written by open() (the temporary's is 0600)
        os.replace(handle.name, output)
    except OSError as exc:
        with contextlib.suppress(OSError, UnboundLocalError):
            os.unlink(handle.name)
        raise UserError(f"-o: cannot write {output}: {exc.strerror or exc}") from None


def _umask() -> int:
    import os

    mask = os.umask(0)
    os.umask(mask)
    return mask


def _csv_name(name: str) -> str:
    """A joint name as a CSV header field: quoted, its quotes doubled (any text a spec allows)."""
    return '"' + name.replace('"', '""') + '"'


def _numbers(text: str, option: str) -> list[float]:
    """The finite numbers in `text`: JSON (a number, or lists of them nested in any shape) or numbers
    separated by commas or spaces. JSON nested too deeply, numbers too large for a float and anything
    else are one-line errors."""
    try:
        data = json.loads(text)
    except RecursionError:
        raise UserError(f"{option}: JSON nested too deeply") from None
    except ValueError:  # not JSON (or an integer of thousands of digits): numbers separated by , or spaces
        data = text.replace(",", " ").split()
    try:
        values = [_number(v) for v in _flatten(data)]
    except (TypeError, ValueError, OverflowError):
        shown = text if len(text) <= 40 else text[:37] + "..."
        raise UserError(f"{option}: expected numbers, got {shown!r}") from None
    if not all(math.isfinite(v) for v in values):
        raise UserError(f"{option}: values must be finite")
    return values


def _number(v: object) -> float:
    """A JSON number or a numeric string as a float (true, null and mappings are not numbers)."""
    if isinstance(v, bool) or not isinstance(v, (int, float, str)):
        raise TypeError(f"not a number: {v!r}")
    return float(v)


def _flatten(data: object) -> list:
    """The leaves of nested lists, in order, without recursion."""
    leaves, stack = [], [data]
    while stack:
        item = stack.pop()
        if isinstance(item, list):
            stack.extend(reversed(item))
        else:
            leaves.append(item)
    return leaves


def _parse_pose(pose: str | None, xyz, rpy, targets: int = 1) -> np.ndarray:
    """The target: a 4×4 from --pose (16 numbers, or 12 without the last row) or --xyz/--rpy; for a
    task with k target frames, --pose holds k such matrices one after the other (k, 4, 4)."""
    from .kinematics import rpy_matrix

    if pose is not None:
        if xyz is not None or rpy is not None:
            raise UserError("--pose: give either --pose or --xyz/--rpy, not both")
        values = _numbers(pose, "--pose")
        if targets == 1 and len(values) == 12:
            values += [0.0, 0.0, 0.0, 1.0]
        if len(values) != 16 * targets:
            what = "a 4×4 matrix" if targets == 1 else f"{targets} 4×4 matrices, one per target frame"
            raise UserError(f"--pose: expected {16 * targets} numbers ({what}, row-major), got {len(values)}")
        return np.array(values).reshape(4, 4) if targets == 1 else np.array(values).reshape(targets, 4, 4)
    if targets != 1:
        raise UserError(f"--pose: this task reads {targets} target poses; give them all with --pose")
    if xyz is None:
        raise UserError("--pose: give the target as --pose or as --xyz (and --rpy)")
    T = np.eye(4)
    T[:3, 3] = _numbers(" ".join(xyz), "--xyz")
    if rpy is not None:
        T[:3, :3] = rpy_matrix(*_numbers(" ".join(rpy), "--rpy"))
    return T


def _rpy(R: np.ndarray) -> tuple[float, float, float]:
    """URDF roll, pitch, yaw of R = Rz(y)·Ry(p)·Rx(r)."""
    p = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    return math.atan2(R[2, 1], R[2, 2]), p, math.atan2(R[1, 0], R[0, 0])


def main() -> None:
    """Entry point: user errors are one line on stderr and exit status 2, never a traceback, and
    no warning is printed before them (numpy's floating-point warnings are off, and Python warnings
    too unless asked for with -W or PYTHONWARNINGS).

    Usage errors (unknown option, missing argument) are click's: usage, the error, exit status 2.
    """
    if not sys.warnoptions:
        warnings.simplefilter("ignore")
    try:
        with np.errstate(all="ignore"):
            app()
    except (SpecError, NoDecomposition, UserError, CompilerNotFound, CompileFailed) as exc:
        _fail(str(exc), 2)
    except GenerationError as exc:
        _fail(str(exc), 1)
    except OSError as exc:  # a file or folder the commands above do not name themselves
        _fail(f"{exc.filename}: {exc.strerror or exc}" if exc.filename else str(exc.strerror or exc), 2)


LINE_BREAKS = re.compile("[\n\r\x0b\x0c\x1c-\x1e\x85\u2028\u2029]")  # what str.splitlines splits on


def _fail(message: str, status: int) -> None:
    """Print ``error: message`` as one line (a line break in a file name is written as an escape)."""
    one_line = LINE_BREAKS.sub(lambda m: repr(m.group())[1:-1], message)
    err.print(f"error: {one_line}", markup=False)
    sys.exit(status)


if __name__ == "__main__":
    main()
