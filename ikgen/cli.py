"""The ``ikgen`` command line: generate, import, analyze, explain, solve, show, converge, reach, verify,
fk, path."""

from __future__ import annotations

import json
import math
import re
import sys
import time
import warnings
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.markup import escape
from rich.table import Table

from .analysis import DEFAULT_TOL, JOINT_COLUMNS, axis_relations, degeneracy, joint_table
from .check import GenerationError, fail_on
from .cli_common import (
    LangOpt,
    MethodOpt,
    PlotOpt,
    PoseOpt,
    RpyOpt,
    SpecArg,
    TolOpt,
    XyzOpt,
    build_folder_errors,
    build_or_fail,
    err,
    load_robot,
    load_solver,
    out,
    positive_bound,
    solve_all_or_fail,
)
from .cli_io import (
    UserError,
    figure_path,
    numbers,
    output_path,
    parse_pose,
    read_poses,
    rigid_pose,
    rpy_angles,
    write_figure,
    write_path,
)
from .cli_view import solutions_figure, view_app, write_report
from .errors import LANGUAGES, CompileFailed, CompilerNotFound, NoDecomposition
from .model import Robot
from .snap import snap_axes
from .spec import SpecError

app = typer.Typer(
    add_completion=False,
    pretty_exceptions_enable=False,
    no_args_is_help=True,
    help="Symbolic analytic inverse kinematics: robot spec in, closed-form solver out.",
)
app.add_typer(view_app)  # show, converge, reach


def _write(files: dict[str, str], output: Path) -> list[Path]:
    """`write_files` into `output`, creating it; on failure no folder made here is left behind."""
    from .generate import write_files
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
    robot = load_robot(spec)
    from .backends.c.native import check_c  # (after the spec: its errors come before the derivation's import)
    from .backends.ikfast.native import check_ikfast
    from .backends.ikfast.printer import NoIkType

    start = time.perf_counter()
    try:
        result = build_or_fail(spec, robot, lang=lang, tol=tol, method=method)
    except NoIkType as exc:
        raise UserError(f"{spec}: --lang ikfast: {exc}") from None
    note = ""
    if lang in ("c", "ikfast") and check:
        try:
            with build_folder_errors():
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
        out.print(f"wrote {p}", markup=False)
    plan = result.plan
    if plan.method == "numeric":
        family = plan.family_dimension or plan.free_flags  # held joints, or a degenerate chain
        status = "'infinite' (one member of each family)" if family else "'numeric'"
        out.print(
            f"{plan.derivation[0].title}; solutions carry status {status}{note}; {elapsed:.2f} s",
            markup=False,
        )
    else:
        out.print(
            f"pattern: {plan.pattern}; at most {plan.max_solutions} solutions{note}; {elapsed:.2f} s",
            markup=False,
        )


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
        out.print(f"wrote {output}: {spec['name']}, {joints} joints from {base} to {tip}", markup=False)


@app.command()
def analyze(spec: SpecArg, tol: TolOpt = DEFAULT_TOL) -> None:
    """Joint-axis relations, the counting rule and the decomposition chosen."""
    robot = load_robot(spec)
    # names, file names and every derived text go through escape(): a "[" in them is not rich markup
    name, source = escape(robot.name), escape(str(robot.source))
    out.print(f"[bold]{name}[/bold] ({source}): {robot.dof} joints, task {robot.task.kind}")
    out.print(f"geometric tolerance: {tol:g} (radians for angles, metres for distances)")
    joints = Table(title="joints at q = 0 (base frame)")
    for col in JOINT_COLUMNS:
        joints.add_column(col)
    for row in joint_table(robot):
        joints.add_row(*row)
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
            out.print(f"  - {m.describe()}", markup=False)
    from .families import choose_decomposition
    from .families.arm_angle import ARM_ANGLE_SUMMARY, srs_geometry

    try:
        dec = choose_decomposition(ideal, tol)
    except NoDecomposition as exc:
        out.print(f"decomposition: none fits: {exc}", markup=False)
        if robot.dof >= robot.task_dimension:
            out.print("generate will write a numeric solver (damped Newton with restarts, status 'numeric')")
        return
    out.print(f"decomposition: [bold]{escape(dec.pattern)}[/bold]")
    for line in dec.summary:
        out.print(f"  - {line}", markup=False)
    if robot.dof > robot.task_dimension and srs_geometry(ideal, tol) is not None:
        out.print(f"  - {ARM_ANGLE_SUMMARY}", markup=False)


@app.command()
def explain(
    spec: SpecArg,
    latex: Annotated[bool, typer.Option("--latex", help="Print the equations as LaTeX.")] = False,
    html: Annotated[bool, typer.Option("--html", help="Write the derivation as an HTML report.")] = False,
    pdf: Annotated[bool, typer.Option("--pdf", help="Write it as PDF (needs chromium).")] = False,
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Report file (default: SPEC's name, .html/.pdf).")
    ] = None,
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """The derivation, step by step, with every closed form as an equation; --html or --pdf writes
    it as a report with the equations typeset and a figure of the robot."""
    if html and pdf:
        raise UserError("--html: give --html or --pdf, not both")
    if output is not None and not (html or pdf):
        raise UserError("-o: the report's file: give --html or --pdf with it")
    robot = load_robot(spec)
    plan = build_or_fail(spec, robot, tol=tol, check=False, method=method).plan
    import sympy as sp  # (the derivation imported it; a spec error comes before either)

    if html or pdf:
        write_report(spec, robot, plan, tol, output, pdf)
        return
    out.print(f"[bold]{escape(robot.name)}[/bold]: {escape(plan.pattern)}")  # "[" in the text is not markup
    out.print(f"at most {plan.max_solutions} solutions\n")
    for k, step in enumerate(plan.derivation, 1):
        out.print(f"[bold]{k}. {escape(step.title)}[/bold]")
        for eq in step.equations:
            text = sp.latex(eq) if latex else sp.pretty(eq, use_unicode=True, wrap_line=False)
            out.print(text, markup=False)
        if step.note:
            out.print(step.note, markup=False)
        out.print()


@app.command()
def solve(
    spec: SpecArg,
    pose: PoseOpt = None,
    xyz: XyzOpt = None,
    rpy: RpyOpt = None,
    all_turns: Annotated[
        bool, typer.Option("--all-turns", help="List every 2π turn inside the limits.")
    ] = False,
    ignore_limits: Annotated[
        bool, typer.Option("--ignore-limits", help="Every branch, wrapped to [−π, π], limits or not.")
    ] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON.")] = False,
    plot: PlotOpt = None,
    lang: LangOpt = "python",
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """Every IK solution of a pose, as a table; --plot draws them (a planar arm over the number of
    solutions at every point of its plane)."""
    from .kinematics import pose_error

    robot = load_robot(spec)
    figure_path(plot)
    T = parse_pose(pose, xyz, rpy, len(robot.task.targets))
    solver = load_solver(spec, robot, lang, tol, method)
    result = solve_all_or_fail(solver, T, all_turns=all_turns, ignore_limits=ignore_limits)
    if plot is not None:
        write_figure(solutions_figure(robot, solver, result.solutions, T, ignore_limits), plot)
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
    robot = load_robot(spec)
    solver = load_solver(spec, robot, lang, tol, method)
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

    robot = load_robot(spec)
    values = numbers(q, "--q")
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
        r, p, y = rpy_angles(T[:3, :3])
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
            callback=positive_bound,
        ),
    ] = 1e-3,
    max_rotation: Annotated[
        float,
        typer.Option(
            "--max-rotation",
            help="Radians off the Cartesian path between waypoints.",
            callback=positive_bound,
        ),
    ] = 1e-3,
    max_joint_step: Annotated[
        float,
        typer.Option(
            "--max-joint-step", help="Largest joint move between output rows.", callback=positive_bound
        ),
    ] = 0.05,
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Write q to .csv, .json or .npz.")
    ] = None,
    plot: PlotOpt = None,
    lang: LangOpt = "python",
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """Follow a Cartesian path (a file of poses, or the straight line between two) on one branch,
    never jumping: where the branch does not go on (out of reach, a singularity, a joint limit) the
    path stops there with the reason."""
    from rich.progress import Progress

    from . import motion

    robot = load_robot(spec)
    if robot.task.kind != "transform6d":
        raise UserError(f"{spec}: task: path follows full tool poses (transform6d), not {robot.task.kind}")
    if output is not None and output.suffix not in (".csv", ".json", ".npz"):
        raise UserError(f"-o: {output}: write .csv, .json or .npz")
    output_path(output, "-o", (".csv", ".json", ".npz"))
    figure_path(plot)
    if (poses is None) == (start is None and end is None):
        raise UserError("--poses: give either --poses FILE or --from POSE --to POSE")
    if poses is None:
        if start is None or end is None:
            raise UserError(f"--{'to' if end is None else 'from'}: give both --from and --to")
        targets = motion.straight_line(rigid_pose(start, "--from"), rigid_pose(end, "--to"), steps)
    else:
        targets = read_poses(poses)
    lo, hi = np.array(robot.limits_or_default()).T
    q_start = (lo + hi) / 2 if q0 is None else np.array(numbers(q0, "--q0"))
    if len(q_start) != robot.dof:
        raise UserError(f"--q0: expected {robot.dof} joint values, got {len(q_start)}")
    solver = load_solver(spec, robot, lang, tol, method)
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
    if plot is not None:
        from .view.figures import path_trace

        title = f"{robot.name}: {result.poses_reached} of {len(targets)} poses followed"
        write_figure(path_trace(robot, result.q, result.events, title), plot)
    if not result.ok:
        drawn = f" (the path up to there drawn in {plot})" if plot is not None else ""
        raise UserError(f"{spec}: path: {result.events[0].kind}: {result.events[0].message}{drawn}")
    if output is not None:
        write_path(output, robot, result)
    step = float(np.abs(np.diff(result.q, axis=0)).max()) if len(result.q) > 1 else 0.0
    out.print(
        f"{robot.name}: {result.poses_reached} poses followed in {len(result.q)} configurations, "
        f"largest joint step {step:.4f}" + (f", written to {output}" if output is not None else "")
    )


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
