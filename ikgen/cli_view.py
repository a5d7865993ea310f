"""The commands that draw: ``show`` (the 3D view), ``converge`` and ``reach`` (figures), and the
report and figures that ``explain --html`` and ``solve --plot`` write."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.table import Table

from .analysis import DEFAULT_TOL
from .cli_common import (
    LangOpt,
    MethodOpt,
    PlotOpt,
    SpecArg,
    TolOpt,
    load_robot,
    load_solver,
    out,
    solve_all_or_fail,
)
from .cli_io import UserError, figure_path, numbers, parse_pose, write_atomic, write_figure, write_text
from .model import Robot

view_app = typer.Typer()


def write_report(spec: Path, robot: Robot, plan, tol: float, output: Path | None, pdf: bool) -> None:
    from .view.report import NoConverter, explain_page, to_pdf

    suffix = ".pdf" if pdf else ".html"
    output = output or Path(spec.stem + "_report" + suffix)
    if output.suffix.lower() != suffix:
        raise UserError(f"-o: {output}: a {suffix} file for --{suffix[1:]}")
    page = explain_page(robot, plan, tol)
    if not pdf:
        write_text(output, "-o", page)
    else:
        try:
            write_atomic(output, "-o", lambda handle: to_pdf(page, handle))
        except NoConverter as exc:
            raise UserError(f"--pdf: {exc}") from None
    out.print(f"{robot.name}: report written to {output}")


def solutions_figure(robot: Robot, solver, solutions, T: np.ndarray, ignore_limits: bool):
    from .reachability import planar_region
    from .view import figures
    from .view.scene import is_planar

    if not is_planar(robot) or len(robot.task.targets) > 1:
        return figures.robot_3d(robot, solutions, T, f"{robot.name}: {len(solutions)} solution(s)")
    region = planar_region(robot, lambda pose: solver.solve_all(pose, ignore_limits=ignore_limits), T)
    return figures.planar_solutions(robot, region, solutions, T)


@view_app.command()
def show(
    spec: SpecArg,
    pose: Annotated[str | None, typer.Option("--pose", help="16 numbers row-major, or a JSON 4×4.")] = None,
    xyz: Annotated[tuple[str, str, str] | None, typer.Option("--xyz", help="Target position.")] = None,
    rpy: Annotated[
        tuple[str, str, str] | None, typer.Option("--rpy", help="Target roll, pitch, yaw (URDF).")
    ] = None,
    q: Annotated[str | None, typer.Option("--q", help="Show this configuration (and its pose).")] = None,
    ignore_limits: Annotated[
        bool, typer.Option("--ignore-limits", help="Every branch, limits or not.")
    ] = False,
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="Write the view to this .html file.")
    ] = None,
    lang: LangOpt = "python",
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """The robot in every solution of a pose, in an interactive 3D view: one HTML file that opens
    without a server (-o), or served on localhost and opened in the browser."""
    from .kinematics import task_frames
    from .view.browser import ViewerMissing, show_page

    if output is not None and output.suffix.lower() not in (".html", ".htm"):
        raise UserError(f"-o: {output}: write an .html file")
    robot = load_robot(spec)
    if q is not None and (pose is not None or xyz is not None):
        raise UserError("--q: give either a configuration (--q) or a pose (--pose, --xyz), not both")
    if q is not None or (pose is None and xyz is None):
        values = numbers(q, "--q") if q is not None else [0.0] * robot.dof
        if len(values) != robot.dof:
            raise UserError(f"--q: expected {robot.dof} joint values, got {len(values)}")
        T, solutions = task_frames(robot, values), [values]
    else:
        T = parse_pose(pose, xyz, rpy, len(robot.task.targets))
        solver = load_solver(spec, robot, lang, tol, method)
        solutions = solve_all_or_fail(solver, T, ignore_limits=ignore_limits).solutions
    try:
        page = show_page(robot, solutions, T)
    except ViewerMissing as exc:
        raise UserError(f"show: {exc}") from None
    if output is not None:
        write_text(output, "-o", page)
        out.print(f"{robot.name}: {len(solutions)} solution(s), view written to {output}")
        return
    from .view.serve import serve

    serve(page, lambda url: out.print(f"{robot.name}: {len(solutions)} solution(s) at {url} (Ctrl-C stops)"))


@view_app.command()
def converge(
    spec: SpecArg,
    pose: Annotated[str | None, typer.Option("--pose", help="16 numbers row-major, or a JSON 4×4.")] = None,
    xyz: Annotated[tuple[str, str, str] | None, typer.Option("--xyz", help="Target position.")] = None,
    rpy: Annotated[
        tuple[str, str, str] | None, typer.Option("--rpy", help="Target roll, pitch, yaw (URDF).")
    ] = None,
    q0: Annotated[str | None, typer.Option("--q0", help="Start (default: mid-range).")] = None,
    iterations: Annotated[int, typer.Option("--iterations", help="Most iterations a method.", min=1)] = 100,
    plot: PlotOpt = None,
) -> None:
    """CCD and Newton–Raphson from one start to a tool pose: how each converges (the textbook
    comparison; ikgen's solvers need neither)."""
    from . import iterative

    robot = load_robot(spec)
    if robot.task.kind != "transform6d":
        raise UserError(
            f"{spec}: task: converge compares the methods on full tool poses, not {robot.task.kind}"
        )
    figure_path(plot)
    T = parse_pose(pose, xyz, rpy)
    lo, hi = np.array(robot.limits_or_default()).T
    start = (lo + hi) / 2 if q0 is None else np.array(numbers(q0, "--q0"))
    if len(start) != robot.dof:
        raise UserError(f"--q0: expected {robot.dof} joint values, got {len(start)}")
    traces = [iterative.ccd(robot, T, start, iterations), iterative.newton(robot, T, start, iterations)]
    table = Table(title=f"{robot.name}: from q0 to the pose")
    for col in ("method", "iterations", "position error (m)", "rotation error (rad)"):
        table.add_column(col)
    for t in traces:
        table.add_row(t.method, str(t.iterations), f"{t.position[-1]:.2e}", f"{t.rotation[-1]:.2e}")
    out.print(table)
    if plot is not None:
        from .view.figures import convergence

        write_figure(convergence(traces, f"{robot.name}: convergence from one start"), plot)


@view_app.command()
def reach(
    spec: SpecArg,
    grid: Annotated[int, typer.Option("--grid", help="Cells along each side of a slice.", min=2)] = 31,
    orientations: Annotated[
        int, typer.Option("--orientations", help="Orientations sampled a cell (full-pose tasks).", min=1)
    ] = 16,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the orientations.")] = 0,
    plot: PlotOpt = None,
    lang: LangOpt = "python",
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """Reachability on three slices through the first joint: per cell, the fraction of sampled
    orientations the solver solves inside the limits (for a position task: reached or not)."""
    from .reachability import reach_slices

    robot = load_robot(spec)
    if len(robot.task.targets) > 1:
        raise UserError(
            f"{spec}: task: reach samples one target frame; this task reads {len(robot.task.targets)}"
        )
    figure_path(plot)
    solver = load_solver(spec, robot, lang, tol, method)
    orients = any(c.position_rows < c.dimension for c in robot.task.constraints)
    slices = reach_slices(robot, solver.solve_all, grid, orientations, seed, orients)
    table = Table(title=f"{robot.name}: reachability, {grid}×{grid} cells a slice")
    for col in ("slice", "cells reached", "mean reachability"):
        table.add_column(col)
    for sl in slices:
        table.add_row(sl.name, f"{np.mean(sl.fraction > 0):.1%}", f"{np.mean(sl.fraction):.3f}")
    out.print(table)
    if plot is not None:
        from .view.figures import reach_slices as reach_figure

        write_figure(reach_figure(robot, slices, f"{robot.name}: reachability"), plot)
