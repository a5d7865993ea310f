"""Numeric IK with the TRAC-IK protocol: ikgen's numeric solvers beside roboticstoolbox's ik_LM.

For each robot (default: the redundant Panda and iiwa 14 specs and every shipped 6R arm), draw N
targets from configurations uniform within the joint limits, start every solver at mid-range, and
count a success when a solution within the tolerance comes back within the time budget (5 ms):

* ikgen C Newton: ``ikgen.compile(robot, method="numeric")``, damped Newton with restarts, in C;
* ikgen C Newton, database seed: the same from the stored configurations of the poses nearest the
  target in an IK database of 20 000 samples (``ikgen.database``; other configurations than the
  targets'), until one converges;
* ikgen Python Newton: the generated numeric module (``build(robot, method="numeric")``);
* ikgen IPOPT: ``ikgen.numeric.IpoptSolver`` (CasADi), restarted from random starts until solved;
* ikgen C free joint / ikgen Python free joint (redundant arms with a closed form at each value of
  an end joint): ``solve(T, seed=mid)``, along the seed's branch (landed on the pose by Newton, slid
  along the self-motion to the point nearest the seed, then every closed-form solution at that free
  value), in C or in the generated module;
* ikgen C free joint, global: ``solve(T, seed=mid, search="global")``, the search over the free
  joint's range, every evaluation a closed-form solve (an SRS arm's arm angle: the same search);
* rtb ik_LM: roboticstoolbox-python's C++ Levenberg–Marquardt with restarts (``ETS.ik_LM``) on the
  same kinematics (the chain written as an ETS: per joint a fixed SE3 and Rz).

Tolerance variants: TRAC-IK's 1e-5 per axis (position in metres, rotation-vector components in
radians) and a strict 1e-10. ikgen's solvers always stop at 1e-10 (their acceptance level), so the
strict figures are theirs in both rows. Time per target: mean, median and 95th percentile (ms).
TRAC-IK's published success rates (5 ms, 1e-5): UR5 99.17 %, iiwa 14 99.92 %, Panda 99.88 %.
Run ``python bench/numeric.py -h``.
"""

from __future__ import annotations

import argparse
import glob
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

import ikgen
from ikgen import database, numeric
from ikgen import kinematics as kin
from ikgen.database import IKDatabase
from ikgen.generate import build
from ikgen.model import Robot
from ikgen.spec import load_spec

SPEC_DIR = Path(__file__).resolve().parent.parent / "specs"
BUDGET = 5e-3  # seconds per target
TOLERANCES = (1e-5, 1e-10)


def robots(spec_paths: Sequence[str] | None) -> list[Robot]:
    paths = spec_paths or sorted(glob.glob(str(SPEC_DIR / "*.yaml")))
    out = []
    for path in paths:
        robot = load_spec(path)
        if robot.task.kind == "transform6d" and robot.dof >= 6 and robot.serial and not robot.couplings:
            out.append(robot)
    return out


def within(robot: Robot, q, T: np.ndarray, tol: float) -> bool:
    """Every position axis and every rotation-vector component within tol."""
    if q is None:
        return False
    e = numeric.task_error(robot, q, T)
    return bool(np.all(np.abs(e) <= tol))


def rtb_ets(robot: Robot):
    """The chain as a roboticstoolbox ETS: per joint a fixed SE3 into a frame whose z is the axis,
    then Rz(q) (limits as qlim), then the tool. FK equals ikgen's (checked by the caller)."""
    import roboticstoolbox as rtb

    def frame(z: np.ndarray, origin: np.ndarray) -> np.ndarray:
        x = np.cross(z, [1.0, 0, 0]) if abs(z[0]) < 0.9 else np.cross(z, [0, 1.0, 0])
        x /= np.linalg.norm(x)
        F = np.eye(4)
        F[:3, :3] = np.column_stack([x, np.cross(z, x), z])
        F[:3, 3] = origin
        return F

    ets, previous = rtb.ETS(), np.eye(4)
    for h, o, joint, lim in zip(
        robot.H, robot.joint_points(), robot.joints, robot.limits_or_default(), strict=True
    ):
        F = frame(h, o)
        ets *= rtb.ET.SE3(np.linalg.inv(previous) @ F)
        ets *= rtb.ET.Rz(qlim=list(lim)) if joint.revolute else rtb.ET.tz(qlim=list(lim))
        previous = F
    tool = np.eye(4)
    tool[:3, :3], tool[:3, 3] = robot.R_tool, robot.tool_point()
    return ets * rtb.ET.SE3(np.linalg.inv(previous) @ tool)


def timed(solve: Callable[[np.ndarray], object], T: np.ndarray) -> tuple[object, float]:
    t0 = time.perf_counter()
    q = solve(T)
    return q, time.perf_counter() - t0


DATABASE_SAMPLES = 20_000  # (pose, configuration) pairs of the IK database that seeds one Newton row


def first(solutions):
    """The first joint vector of a solve() result (a list, or the compiled solver's array), or None."""
    return solutions[0] if len(solutions) else None


def run_robot(robot: Robot, n: int, seed: int, console: Console) -> list[tuple]:
    rng = np.random.default_rng(seed)
    targets = [kin.fk(robot, kin.random_configuration(robot, rng)) for _ in range(n)]
    mid = numeric.mid_range(robot)
    solvers: dict[str, Callable] = {}
    c = ikgen.compile(robot, method="numeric", check=False)
    solvers["ikgen C Newton"] = lambda T: first(c.solve(T, seed=list(mid)))
    table = IKDatabase.build(robot, DATABASE_SAMPLES, seed=seed + 1)  # other configurations than the targets'
    solvers["ikgen C Newton, database seed"] = lambda T: first(database.solve(c, T, table).solutions)
    py = build(robot, method="numeric", check=False).module
    solvers["ikgen Python Newton"] = lambda T: first(py.solve(T.tolist(), seed=list(mid)))
    closed = build(robot, check=False)
    if closed.plan.free_joints:  # a redundant arm in closed form at each value of its free joint
        compiled = ikgen.compile(robot, check=False)
        solvers["ikgen C free joint"] = lambda T: first(compiled.solve(T, seed=list(mid)))
        solvers["ikgen C free joint, global"] = lambda T: first(
            compiled.solve(T, seed=list(mid), search="global")
        )
        solvers["ikgen Python free joint"] = lambda T: first(closed.module.solve(T.tolist(), seed=list(mid)))
    ipopt = numeric.IpoptSolver(robot)

    def ipopt_solve(T):
        start, deadline = mid, time.perf_counter() + BUDGET
        while time.perf_counter() < deadline:
            result = ipopt.solve(T, start)
            if result.converged:
                return result.q
            start = kin.random_configuration(robot, rng)
        return None

    solvers["ikgen IPOPT"] = ipopt_solve
    try:
        ets = rtb_ets(robot)
        q_check = kin.random_configuration(robot, rng)
        if np.abs(ets.eval(q_check) - kin.fk(robot, q_check)).max() > 1e-9:
            raise RuntimeError("the ETS model's fk differs from ikgen's")
        for tol in TOLERANCES:
            # ik_LM stops on E = ½ eᵀe ≤ tol: ask for (tol/2)² so each axis lands within tol
            solvers[f"rtb ik_LM (tol {tol:g})"] = lambda T, t=tol: _rtb(ets, T, mid, t)
    except ImportError:
        console.print('[dim]roboticstoolbox-python is not installed: pip install ".[bench]"[/dim]')
    rows = []
    for name, solve in solvers.items():
        solve(targets[0])  # warm-up (builds, caches)
        results = [timed(solve, T) for T in targets]
        times = np.array([t for _, t in results]) * 1e3
        for tol in TOLERANCES:
            if name.startswith("rtb") and f"tol {tol:g}" not in name:
                continue
            ok = sum(
                within(robot, q, T, tol) and t <= BUDGET for (q, t), T in zip(results, targets, strict=True)
            )
            rows.append(
                (
                    robot.name,
                    name,
                    tol,
                    100.0 * ok / n,
                    times.mean(),
                    np.median(times),
                    np.percentile(times, 95),
                )
            )
    return rows


def _rtb(ets, T: np.ndarray, q0: np.ndarray, tol: float):
    solution = ets.ik_LM(T, q0=q0, ilimit=30, slimit=1000, tol=(tol / 2) ** 2, joint_limits=True)
    return solution.q if solution.success else None


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=200, help="targets per robot (default 200)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the target configurations")
    parser.add_argument(
        "--spec",
        action="append",
        help="a spec file (repeatable; default: every serial full-pose arm, n >= 6)",
    )
    args = parser.parse_args(argv)
    console = Console(width=160)
    table = Table(
        title=f"Numeric IK, TRAC-IK protocol: {args.n} targets, seed at mid-range, {BUDGET * 1e3:g} ms budget"
    )
    for col in ("robot", "solver", "tol", "success", "mean ms", "median ms", "p95 ms"):
        table.add_column(col, justify="left" if col in ("robot", "solver") else "right")
    t0 = time.perf_counter()
    for robot in robots(args.spec):
        console.print(f"[dim]{robot.name}…[/dim]")
        for k, (name, solver, tol, rate, mean, median, p95) in enumerate(
            run_robot(robot, args.n, args.seed, console)
        ):
            table.add_row(
                name if k == 0 else "",
                solver,
                f"{tol:g}",
                f"{rate:.2f} %",
                f"{mean:.3f}",
                f"{median:.3f}",
                f"{p95:.3f}",
            )
        table.add_section()
    console.print(table)
    console.print(f"[dim]total {time.perf_counter() - t0:.1f} s[/dim]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
