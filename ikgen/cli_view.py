"""The commands that draw: ``show`` (the 3D view), ``converge`` (convergence traces), ``reach`` (the
reachability map on Dask, and its slices), and the report and figures that ``explain --html`` and
``solve --plot`` write."""

from __future__ import annotations

import contextlib
import time
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from rich.progress import Progress
from rich.table import Table

from .analysis import DEFAULT_TOL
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
    solver_language,
)
from .cli_io import (
    UserError,
    figure_path,
    is_rigid,
    numbers,
    output_path,
    parse_pose,
    write_atomic,
    write_figure,
    write_text,
)
from .model import Robot

view_app = typer.Typer()


def write_report(spec: Path, robot: Robot, plan, tol: float, output: Path | None, pdf: bool) -> None:
    from .view.report import NoConverter, explain_page, to_pdf

    suffixes = (".pdf",) if pdf else (".html", ".htm")
    output = output or Path(spec.stem + "_report" + suffixes[0])
    if output.suffix.lower() not in suffixes:
        raise UserError(f"-o: {output}: a {suffixes[0]} file for --{suffixes[0][1:]}")
    output_path(output, "-o", suffixes)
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
    pose: PoseOpt = None,
    xyz: XyzOpt = None,
    rpy: RpyOpt = None,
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
    output_path(output, "-o", (".html", ".htm"))
    robot = load_robot(spec)
    asked_pose = pose is not None or xyz is not None or rpy is not None
    if q is not None and asked_pose:
        raise UserError("--q: give either a configuration (--q) or a pose (--pose, --xyz, --rpy), not both")
    if not asked_pose:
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

    def announce(url: str) -> None:
        out.print(f"{robot.name}: {len(solutions)} solution(s) at {url} (Ctrl-C stops)")
        out.file.flush()  # the address is read at once (a pipe would hold it back)

    serve(page, announce)


@view_app.command()
def converge(
    spec: SpecArg,
    pose: PoseOpt = None,
    xyz: XyzOpt = None,
    rpy: RpyOpt = None,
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
    if not (np.isfinite(T).all() and is_rigid(T)):
        raise UserError("--pose: not a rigid transform (a rotation and a translation, last row 0 0 0 1)")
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
    resolution: Annotated[
        float, typer.Option("--resolution", help="Voxel size (m).", callback=positive_bound)
    ] = 0.05,
    orientations: Annotated[
        int,
        typer.Option("--orientations", help="Orientations a voxel (full-pose tasks).", min=1, max=100_000),
    ] = 16,
    seed: Annotated[int, typer.Option("--seed", help="Seed of the orientations.", min=0, max=2**32 - 1)] = 0,
    workers: Annotated[
        int | None, typer.Option("--workers", help="Local Dask workers (default: one a core).", min=1)
    ] = None,
    scheduler: Annotated[
        str | None, typer.Option("--scheduler", help="A running Dask scheduler, tcp://HOST:PORT.")
    ] = None,
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Write the map (.npz).")] = None,
    plot: PlotOpt = None,
    lang: LangOpt = "c",
    tol: TolOpt = DEFAULT_TOL,
    method: MethodOpt = "auto",
) -> None:
    """A reachability map over a voxel grid of the workspace: per voxel, the fraction of K seeded
    orientations solved inside the limits, their mean solution count and the best manipulability,
    solved with the C batch solver in chunks on Dask (the same map on any number of workers)."""
    from . import reachability

    if workers is not None and scheduler is not None:
        raise UserError("--workers: give --workers (a local cluster) or --scheduler, not both")
    output_path(output, "-o", (".npz",))
    figure_path(plot)
    robot = load_robot(spec)
    if len(robot.task.targets) > 1:
        raise UserError(
            f"{spec}: task: reach samples one target frame; this task reads {len(robot.task.targets)}"
        )
    if [c.position_rows for c in robot.task.constraints] != [3]:
        planar = " (a planar arm: see solve --plot)" if robot.task.kind.startswith("translation_xy") else ""
        raise UserError(
            f"{spec}: task: reach maps where the tool point goes (a task that reads its position in 3D), "
            f"not {robot.task.kind}{planar}"
        )
    voxels = reachability.grid_size(robot, resolution) ** 3
    if voxels > MAX_VOXELS or voxels * (orientations if _orients(robot) else 1) > 2e9:
        raise UserError(
            f"--resolution: {resolution:g} m gives {_count(voxels)} voxels (at most {MAX_VOXELS:.0e}, "
            "and 2e9 poses); choose a coarser grid"
        )
    files = build_or_fail(spec, robot, lang=solver_language(lang), tol=tol, check=False, method=method).files
    job = reachability.plan_map(robot, files, lang, resolution, orientations, seed, _orients(robot))
    with build_folder_errors():
        reachability.prepare(job)  # the C solver compiled into the cache here, once, before the workers
    started = time.perf_counter()
    with _cluster(workers, scheduler) as client, Progress(console=err, transient=True) as bar:
        task = bar.add_task(f"{voxels:,} voxels", total=1.0)
        result = reachability.reach_map(job, client, progress=lambda k, n: bar.update(task, completed=k / n))
    seconds = time.perf_counter() - started
    poses = voxels * len(job.orientations)
    table = Table(
        title=f"{robot.name}: reachability map, {'×'.join(map(str, job.shape))} voxels of {resolution:g} m"
    )
    for col in ("voxels reached", "fully dexterous", "best manipulability", "poses", "poses/s"):
        table.add_column(col, justify="right")
    table.add_row(
        f"{np.mean(result.reachable > 0):.1%}",
        f"{np.mean(result.reachable == 1):.1%}",
        f"{result.manipulability.max():.4g}",
        f"{poses:,}",
        f"{poses / seconds:,.0f}",
    )
    out.print(table)
    if output is not None:
        write_atomic(output, "-o", result.save)
    if plot is not None:
        from .view.figures import reach_slices

        slices = result.slices(result.centroid())
        write_figure(reach_slices(robot, slices, f"{robot.name}: reachability"), plot)


def _count(n: int) -> str:
    """A count for a message: 1.23e+08, or about 1e<digits> where it is too large for a float."""
    return f"{n:.3g}" if n < 1e300 else f"about 1e{len(str(n)) - 1}"


MAX_VOXELS = 50_000_000  # the map's arrays are 24 bytes a voxel (1.2 GB at most), its chunks ~25 000 tasks


@contextlib.contextmanager
def _remote_client(address: str, timeout: float = 10.0):
    """A client of the Dask scheduler at ``address``, connected within ``timeout`` seconds (the
    handshake included: a server that is no scheduler does not hold the command up); anything
    that stops it is one line."""
    import threading

    if not address.startswith("tcp://"):
        raise UserError(f"--scheduler: {address}: give a tcp://HOST:PORT address")
    made: dict[str, object] = {}

    def connect() -> None:
        from dask.distributed import Client

        try:
            made["client"] = Client(address, timeout=timeout)
        except Exception as exc:  # noqa: BLE001 - whatever the address answered, one line
            made["error"] = exc

    worker = threading.Thread(target=connect, daemon=True)
    worker.start()
    worker.join(timeout + 1.0)
    if "client" not in made:
        reason = str(made.get("error") or f"no Dask scheduler answered in {timeout:g} s")
        first = reason.splitlines()[0] if reason else type(made["error"]).__name__
        raise UserError(f"--scheduler: cannot reach {address}: {first}")
    with made["client"] as client:
        yield client


def _orients(robot: Robot) -> bool:
    return any(c.position_rows < c.dimension for c in robot.task.constraints)


@contextlib.contextmanager
def _cluster(workers: int | None, scheduler: str | None):
    """A Dask client: of the remote ``scheduler``, or of a local cluster of ``workers`` processes
    (one a core by default), closed quietly afterwards."""
    import logging
    import os

    from dask.distributed import Client, LocalCluster

    logging.getLogger("distributed").setLevel(logging.CRITICAL)
    if scheduler is not None:
        with _remote_client(scheduler) as client:
            yield client
        return
    size = workers or os.cpu_count() or 1
    with (
        LocalCluster(
            n_workers=size,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            silence_logs=logging.CRITICAL,
        ) as cluster,
        Client(cluster) as client,
    ):
        yield client
