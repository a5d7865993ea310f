"""``ikgen verify``: check a generated solver against the model and an independent numeric solver.

For seeded random configurations q within the limits and their poses T = fk(q):

1. residual: the worst task error (position, orientation) of every returned solution;
2. recovery: how often q itself is among the solutions (closed forms; at non-singular q);
3. completeness: from K random starts per pose, IPOPT (``ikgen.numeric.IpoptSolver``) finds
   solutions on its own; each one within the limits must be among the returned ones, or it is a
   miss (printed with its pose and configuration) — a missed branch cannot hide;
4. special poses: every joint at 0, ±π/2 or π where its limits allow (where arms meet their
   singular families: a stretched elbow, aligned wrist axes, a wrist centre on the base axis): no
   NaN, a status, and every solution on the pose.

A numeric solver (status ``numeric``) is checked for 1 and 4 and for finding a solution at all.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import kinematics as kin
from .model import Robot
from .numeric import IpoptSolver, reachable_target

SPECIAL_ANGLES = (0.0, math.pi / 2, -math.pi / 2, math.pi)
RESIDUAL_TOL = 1e-9  # relative to the robot's length scale for positions


@dataclass
class Check:
    name: str
    passed: bool
    detail: str


@dataclass
class Report:
    robot: str
    method: str
    checks: list[Check] = field(default_factory=list)
    misses: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)


def _inside(robot: Robot, q: np.ndarray) -> bool:
    for v, j in zip(q, robot.joints, strict=True):
        if j.limits is not None and not (j.limits[0] - 1e-9 <= v <= j.limits[1] + 1e-9):
            return False
    return True


def _listed(robot: Robot, q, solutions, free_joints=()) -> bool:
    """q is among the solutions (an infinite family's free joints not compared)."""
    return any(kin.same_configuration(robot, s, q, free=free_joints) for s in solutions)


def verify(robot: Robot, module, *, samples: int = 20, seed: int = 0, starts: int = 4) -> Report:
    """Run the four checks on the loaded solver ``module`` (a generated module or compiled solver)."""
    numeric = getattr(module, "METHOD", "closed form") == "numeric"
    report = Report(robot.name, "numeric" if numeric else "closed form")
    rng = np.random.default_rng(seed)
    L = robot.length_scale()
    worst, found, generic, recovered, compared, tried = 0.0, 0, 0, 0, 0, 0
    ipopt = None if numeric else _ipopt(robot, report)
    for _ in range(samples):
        # a configuration the task's fixed parameters (a plane's height) exclude is moved onto them
        reached = reachable_target(robot, kin.random_configuration(robot, rng))
        if reached is None:
            continue
        q, T = reached
        tried += 1
        result = module.solve_all(T.tolist())
        found += bool(result.solutions)
        for s in result.solutions:
            ep, er = kin.pose_error(robot, s, T)
            worst = max(worst, ep / L, er)
        if numeric:
            continue
        if not kin.is_singular(robot, q, 1e-6):
            generic += 1
            recovered += _listed(robot, q, result.solutions)
        if ipopt is not None:
            for _k in range(starts):
                other = ipopt.solve(T, kin.random_configuration(robot, rng))
                if other.converged and _inside(robot, other.q):
                    compared += 1
                    if not _listed(robot, other.q, result.solutions, result.free_joints):
                        report.misses.append(
                            f"IPOPT found q = {np.round(other.q, 6).tolist()} for the pose of "
                            f"q = {np.round(q, 6).tolist()}, not among the {len(result.solutions)} returned"
                        )
    report.checks.append(
        Check("worst residual", worst <= RESIDUAL_TOL, f"{worst:.2e} (relative; limit {RESIDUAL_TOL:g})")
    )
    if numeric:
        skipped = (
            f" ({samples - tried} configurations could not be put on the task)" if tried < samples else ""
        )
        report.checks.append(Check("found", found == tried, f"{found}/{tried} poses solved{skipped}"))
    else:
        rate = recovered / generic if generic else 1.0
        report.checks.append(Check("recovery", rate == 1.0, f"{recovered}/{generic} generic configurations"))
        if ipopt is not None:
            report.checks.append(
                Check(
                    "completeness vs IPOPT",
                    not report.misses,
                    f"{compared - len(report.misses)}/{compared} IPOPT solutions listed "
                    f"({starts} starts a pose)",
                )
            )
    report.checks.append(_special_poses(robot, module, rng, numeric))
    return report


def _ipopt(robot: Robot, report: Report):
    try:
        return IpoptSolver(robot)
    except ImportError:
        report.checks.append(Check("completeness vs IPOPT", True, "skipped: casadi is not installed"))
        return None


def _special_poses(robot: Robot, module, rng: np.random.Generator, numeric: bool) -> Check:
    """Every joint at 0, ±π/2 or π (the zero configuration and random picks of those angles)."""
    configurations = [np.zeros(robot.dof)]
    for _ in range(24):
        q = np.array([rng.choice(SPECIAL_ANGLES) if j.revolute else 0.0 for j in robot.joints])
        configurations.append(q)
    problems, tried = [], 0
    for q in configurations:
        # a special angle outside a joint's limits is replaced by a random value inside them
        q = np.array([_inside_or_random(robot, i, v, rng) for i, v in enumerate(q)])
        reached = reachable_target(robot, q)
        if reached is None:
            continue
        q, T = reached
        tried += 1
        result = module.solve_all(T.tolist(), ignore_limits=True)
        limited = module.solve_all(T.tolist())  # q is inside the limits: some solution must be too
        if any(not math.isfinite(v) for s in result.solutions + limited.solutions for v in s):
            problems.append(f"NaN in a solution at q = {q.tolist()}")
        expected = ("numeric",) if numeric else ("finite", "infinite")
        if result.status not in expected or limited.status not in expected:
            problems.append(
                f"status {result.status!r} ({limited.status!r} within the limits) at "
                f"q = {np.round(q, 6).tolist()} (reachable)"
            )
        for s in result.solutions:
            ep, er = kin.pose_error(robot, s, T)
            if max(ep / robot.length_scale(), er) > RESIDUAL_TOL:
                problems.append(
                    f"a solution misses the pose of q = {np.round(q, 6).tolist()} by {max(ep, er):.1e}"
                )
    detail = f"{tried} poses at 0, ±π/2, π" + (f": {problems[0]}" if problems else "")
    return Check("special poses", not problems, detail)


def _inside_or_random(robot: Robot, i: int, v: float, rng: np.random.Generator) -> float:
    lim = robot.joints[i].limits
    if lim is None or lim[0] <= v <= lim[1]:
        return v
    return float(rng.uniform(lim[0], lim[1]))
