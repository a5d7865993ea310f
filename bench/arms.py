"""Every shipped 6R arm: generation time, speed, solution counts and recovery, ikgen beside EAIK.

For each ``transform6d`` spec with six revolute joints in specs/ (or the ``--spec`` files), draw N
seeded configurations within the joint limits and their poses, and report

* generation time: ``ikgen.generate.build`` (derivation, Python rendering and self-check), and the C
  path (render, compile, self-check) as ``ikgen generate --lang c`` runs it;
* µs per pose: ikgen C ``solve_batch``, ikgen Python ``solve`` per pose, EAIK ``IK`` per pose;
* mean number of solutions (EAIK: those not flagged least-squares) and the percentage of poses whose
  generating configuration is among the solutions, for ikgen and EAIK;
* the poses where ikgen returns fewer solutions than EAIK (listed under the table).

Timing and agreement helpers are those of ``bench/speed.py``. Run ``python bench/arms.py -h``.
"""

from __future__ import annotations

import importlib.metadata
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

sys.path.insert(0, str(Path(__file__).resolve().parent))
import speed  # noqa: E402 - the sibling benchmark, for its timing and statistics helpers

import ikgen  # noqa: E402
from ikgen.backends.c.native import check_c  # noqa: E402
from ikgen.families import NoDecomposition  # noqa: E402
from ikgen.generate import build  # noqa: E402
from ikgen.model import Robot  # noqa: E402

SPEC_DIR = Path(__file__).resolve().parent.parent / "specs"


@dataclass
class ArmResult:
    name: str
    pattern: str = ""
    generate_python: float | None = None  # seconds
    generate_c: float | None = None
    us_c_batch: float | None = None
    us_python: float | None = None
    us_eaik: float | None = None
    mean_ikgen: float | None = None
    mean_eaik: float | None = None
    recovered_ikgen: float | None = None
    recovered_eaik: float | None = None
    residual_ikgen: float | None = None
    fewer_than_eaik: int = 0  # poses where ikgen has fewer solutions than EAIK
    notes: list[str] = field(default_factory=list)


def bench_arm(robot: Robot, n: int, seed: int, repeats: int) -> ArmResult:
    res = ArmResult(robot.name)
    Q, poses = speed.sample(robot, n, seed)
    try:
        t0 = time.perf_counter()
        generated = build(robot)
        res.generate_python = time.perf_counter() - t0
        res.pattern = generated.plan.pattern
        t0 = time.perf_counter()
        c_files = build(robot, lang="c").files
        problems = check_c(robot, c_files)
        res.generate_c = time.perf_counter() - t0
        if problems:
            res.notes.append(f"C self-check: {problems[0]}")
    except NoDecomposition as exc:
        res.pattern = f"no closed form: {exc}"
        return res
    py = speed.time_ikgen_python(generated.module, poses, 6, repeats)
    res.us_python = py.seconds / n * 1e6
    ikgen_rows = speed.time_ikgen_c(ikgen.compile(robot, check=False), poses, 6, repeats)
    batch = next(r for r in ikgen_rows if r.solver == speed.C_BATCH)
    ours = batch.solutions if batch.solutions is not None else py.solutions
    if batch.seconds is not None:
        res.us_c_batch = batch.seconds / n * 1e6
    else:
        res.notes.append(batch.reason)
    res.mean_ikgen = float(np.mean([len(s) for s in ours]))
    res.recovered_ikgen = speed.recovered_fraction(robot, Q, ours)
    res.residual_ikgen = speed.worst_residual(robot, poses, ours)
    try:
        eaik = speed.eaik_robot(robot)
        single = speed.time_eaik(eaik, poses, 6, repeats, threads=1)[0]
        res.us_eaik = single.seconds / n * 1e6
        res.mean_eaik = float(np.mean([len(s) for s in single.solutions]))
        res.recovered_eaik = speed.recovered_fraction(robot, Q, single.solutions)
        res.fewer_than_eaik = sum(len(a) < len(b) for a, b in zip(ours, single.solutions, strict=True))
        res.notes.append(f"EAIK family {eaik.getKinematicFamily()}")
    except Exception as exc:  # EAIK refuses or disagrees: report it, keep ikgen's numbers
        res.notes.append(f"EAIK: {type(exc).__name__}: {exc}")
    return res


def _num(x: float | None, fmt: str) -> str:
    return "—" if x is None else format(x, fmt)


def render(results: list[ArmResult], n: int, console: Console) -> None:
    table = Table(title=f"Shipped arms: {n} random configurations within the limits per arm")
    for col in (
        "arm",
        "gen Py s",
        "gen C s",
        "C batch µs",
        "Python µs",
        "EAIK µs",
        "C vs EAIK",
        "sols ikgen",
        "sols EAIK",
        "recov. ikgen",
        "recov. EAIK",
        "max |ΔT|",
    ):
        table.add_column(col, justify="left" if col == "arm" else "right")
    for r in results:
        ratio = r.us_eaik / r.us_c_batch if r.us_eaik and r.us_c_batch else None
        table.add_row(
            r.name,
            _num(r.generate_python, ".2f"),
            _num(r.generate_c, ".2f"),
            _num(r.us_c_batch, ".2f"),
            _num(r.us_python, ".0f"),
            _num(r.us_eaik, ".2f"),
            "—" if ratio is None else f"{ratio:.1f}×",
            _num(r.mean_ikgen, ".3f"),
            _num(r.mean_eaik, ".3f"),
            "—" if r.recovered_ikgen is None else f"{100 * r.recovered_ikgen:.2f} %",
            "—" if r.recovered_eaik is None else f"{100 * r.recovered_eaik:.2f} %",
            _num(r.residual_ikgen, ".1e"),
        )
    console.print(table)
    for r in results:
        console.print(f"[dim]{r.name}: {r.pattern}[/dim]")
        if r.fewer_than_eaik:
            console.print(
                f"[bold]{r.name}: ikgen returns fewer solutions than EAIK on {r.fewer_than_eaik} poses[/bold]"
            )
        for note in r.notes:
            console.print(f"[dim]  {note}[/dim]")


def main(argv: Sequence[str] | None = None) -> int:
    parser = speed.common_arguments(__doc__, n=1000, repeats=3)
    args = parser.parse_args(argv)
    if args.n < 1 or args.repeats < 1:
        parser.error("--n and --repeats must be positive")
    console = Console(width=200)
    try:
        eaik_version = importlib.metadata.version("EAIK")
    except importlib.metadata.PackageNotFoundError:
        console.print('EAIK is not installed: pip install ".[bench]"')
        return 2
    console.print(
        f"ikgen {importlib.metadata.version('ikgen')}, EAIK {eaik_version}, Python {sys.version.split()[0]}, "
        f"{os.cpu_count()} CPUs; N = {args.n}, seed = {args.seed}, best of {args.repeats}"
    )
    t0 = time.perf_counter()
    results = []
    for robot in speed.bench_robots(args.spec):  # every 6R transform6d spec
        console.print(f"[dim]{robot.name}…[/dim]")
        results.append(bench_arm(robot, args.n, args.seed, args.repeats))
    render(results, args.n, console)
    console.print(f"[dim]total {time.perf_counter() - t0:.1f} s[/dim]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
