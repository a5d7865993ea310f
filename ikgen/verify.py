"""``ikgen verify``: check a generated solver against the model and an independent numeric solver.

For seeded random configurations q within the limits and their poses T = fk(q):

1. residual: the worst task error (position, orientation) of every returned solution;
2. recovery: how often q itself is among the solutions (closed forms; at q where the task Jacobian
   has its generic rank, ``generic_rank``; an infinite family's free joints not compared);
3. completeness: from K random starts per pose, IPOPT (``ikgen.numeric.IpoptSolver``) finds
   solutions on its own; each one within the limits must be among the returned ones, or it is a
   miss (printed with its pose and configuration) — a missed branch cannot hide;
4. special poses: every joint at 0, ±π/2 or π where its limits allow (where arms meet their
   singular families: a stretched elbow, aligned wrist axes, a wrist centre on the base axis): no
   NaN, a status, every solution on the pose, and, where the task Jacobian's condition is above
   1e-3, q itself among the solutions.

A numeric solver (status ``numeric``) is checked for 1 and 4 and for finding a solution at all.

No check passes vacuously: one that had nothing to judge (casadi missing or no IPOPT solution to
compare, no generic configuration, no pose tried, no solution returned) is reported "not run: why"
and fails the report, unless the caller skips it by name (``skip``, ``CHECKS``); a skipped check
is not computed and is listed as skipped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import kinematics as kin
from .model import Robot
from .numeric import IpoptSolver, reachable_target

SPECIAL_ANGLES = (0.0, math.pi / 2, -math.pi / 2, math.pi)
WELL_CONDITIONED = 1e-3  # the task Jacobian's condition above which a special pose's q must be listed
RESIDUAL_TOL = 1e-9  # relative to the robot's length scale for positions


# The checks by the name ``skip`` takes, and the name each has in the report.
CHECKS = {
    "residual": "worst residual",
    "found": "found",
    "recovery": "recovery",
    "completeness": "completeness vs IPOPT",
    "special": "special poses",
}


@dataclass
class Check:
    """One check's outcome; ``ran`` False when it had nothing to judge (then it fails) or was skipped."""

    name: str
    passed: bool
    detail: str
    ran: bool = True
    skipped: bool = False

    @property
    def result(self) -> str:
        """ "pass", "FAIL", "not run" (a failure: nothing was judged) or "skipped" (asked for)."""
        if self.skipped:
            return "skipped"
        if not self.ran:
            return "not run"
        return "pass" if self.passed else "FAIL"


def not_run(key: str, reason: str) -> Check:
    """A check that had nothing to judge: it fails, and says why."""
    return Check(CHECKS[key], False, f"not run: {reason}", ran=False)


def skipped(key: str) -> Check:
    """A check the caller asked to skip: not computed, and not a failure."""
    return Check(CHECKS[key], True, f"skipped (asked for: skip {key})", ran=False, skipped=True)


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


def verify(
    robot: Robot, module, *, samples: int = 20, seed: int = 0, starts: int = 4, skip=frozenset()
) -> Report:
    """Run the checks on the loaded solver ``module`` (a generated module or compiled solver),
    leaving out those named in ``skip`` (keys of ``CHECKS``; an unknown name is a ValueError)."""
    skip = _skip_set(skip)
    numeric = getattr(module, "METHOD", "closed form") == "numeric"
    report = Report(robot.name, "numeric" if numeric else "closed form")
    rng = np.random.default_rng(seed)
    L = robot.length_scale()
    worst, found, returned, generic, recovered, compared, tried = 0.0, 0, 0, 0, 0, 0, 0
    ipopt, ipopt_reason = (None, "") if numeric or "completeness" in skip else _ipopt(robot, starts)
    full_rank = generic_rank(robot, np.random.default_rng([seed, 1]))
    for _ in range(samples):
        # a configuration the task's fixed parameters (a plane's height) exclude is moved onto them
        reached = reachable_target(robot, kin.random_configuration(robot, rng))
        if reached is None:
            continue
        q, T = reached
        tried += 1
        result = _solve_at(module, T, q)
        found += bool(result.solutions)
        for s in result.solutions:
            ep, er = kin.pose_error(robot, s, T)
            worst, returned = max(worst, ep / L, er), returned + 1
        if numeric:
            continue
        if "recovery" not in skip and task_rank(robot, q) >= full_rank:
            generic += 1
            recovered += _listed(robot, q, result.solutions, result.free_joints)
        if ipopt is not None:
            for _k in range(starts):
                other = ipopt.solve(T, kin.random_configuration(robot, rng))
                if other.converged and _inside(robot, other.q):
                    compared += 1
                    # a redundant arm: IPOPT's solution among the closed form's at its own free values
                    listed = _solve_at(module, T, other.q) if _free_joints(module) else result
                    if not _listed(robot, other.q, listed.solutions, listed.free_joints):
                        report.misses.append(
                            f"IPOPT found q = {np.round(other.q, 6).tolist()} for the pose of "
                            f"q = {np.round(q, 6).tolist()}, not among the {len(result.solutions)} returned"
                        )
    unplaced = f"{samples - tried} of {samples} configurations could not be put on the task"
    report.checks.append(_residual_check(skip, worst, returned, tried, samples))
    if numeric:
        if "found" in skip:
            report.checks.append(skipped("found"))
        elif not tried:
            report.checks.append(not_run("found", f"no pose was tried ({unplaced})"))
        else:
            note = f" ({unplaced})" if tried < samples else ""
            report.checks.append(Check("found", found == tried, f"{found}/{tried} poses solved{note}"))
    else:
        report.checks.append(_recovery_check(skip, recovered, generic, tried))
        report.checks.append(_completeness_check(skip, ipopt_reason, report.misses, compared, starts, tried))
    if "special" in skip:
        report.checks.append(skipped("special"))
    else:
        report.checks.append(_special_poses(robot, module, rng, numeric))
    return report


def task_rank(robot: Robot, q, tol: float = 1e-6) -> int:
    """The rank of the task Jacobian at q: how many singular values σᵢ ≥ tol·σ_max."""
    s = kin.singular_values(robot, q)
    return int(np.sum(s >= tol * s[0])) if s.size and s[0] > 0 else 0


def generic_rank(robot: Robot, rng: np.random.Generator, draws: int = 8) -> int:
    """The task Jacobian's rank at a generic configuration: the largest ``task_rank`` over a few
    configurations drawn without the limits (revolute joints in [−π, π]), so that limits holding
    the arm singular do not lower it. Below m where a joint never changes the task (a roll about
    the tool direction of a point-and-direction task: an infinite family everywhere)."""
    lo, hi = np.array(robot.limits_or_default(), dtype=float).reshape(-1, 2).T
    lo = np.where([j.revolute for j in robot.joints], -math.pi, lo)
    hi = np.where([j.revolute for j in robot.joints], math.pi, hi)
    return max(task_rank(robot, robot.coupled(rng.uniform(lo, hi))) for _ in range(draws))


def _skip_set(skip) -> frozenset[str]:
    """``skip`` as a set of check keys; a name that is no check is refused (a typo skips nothing)."""
    skip = frozenset([skip] if isinstance(skip, str) else skip)
    unknown = sorted(skip - CHECKS.keys())
    if unknown:
        raise ValueError(f"unknown check {', '.join(unknown)} to skip; the checks are {', '.join(CHECKS)}")
    return skip


def _residual_check(skip, worst: float, returned: int, tried: int, samples: int) -> Check:
    """max over every returned solution of max(e_p/L, e_R) ≤ RESIDUAL_TOL; not run without one."""
    if "residual" in skip:
        return skipped("residual")
    if not returned:
        return not_run(
            "residual", f"no solution was returned at any of the {tried} poses tried ({samples} sampled)"
        )
    return Check(CHECKS["residual"], worst <= RESIDUAL_TOL, f"{worst:.2e} (relative; limit {RESIDUAL_TOL:g})")


def _recovery_check(skip, recovered: int, generic: int, tried: int) -> Check:
    """recovered/generic = 1 over the sampled configurations of generic rank (``generic_rank``; an
    infinite family's free joints not compared); not run without one."""
    if "recovery" in skip:
        return skipped("recovery")
    if not generic:
        return not_run("recovery", f"none of the {tried} configurations tried was generic (all singular)")
    return Check(CHECKS["recovery"], recovered == generic, f"{recovered}/{generic} generic configurations")


def _completeness_check(
    skip, reason: str, misses: list[str], compared: int, starts: int, tried: int
) -> Check:
    """No IPOPT solution within the limits missing from the returned ones; not run when IPOPT
    could not be built (``reason``) or gave no solution to compare."""
    if "completeness" in skip:
        return skipped("completeness")
    if reason:
        return not_run("completeness", reason)
    if not compared:
        return not_run(
            "completeness",
            f"IPOPT found no solution within the limits from {starts} starts at each of {tried} poses",
        )
    detail = f"{compared - len(misses)}/{compared} IPOPT solutions listed ({starts} starts a pose)"
    return Check(CHECKS["completeness"], not misses, detail)


def _ipopt(robot: Robot, starts: int) -> tuple[IpoptSolver | None, str]:
    """(the IPOPT solver, "") or (None, why completeness cannot be checked)."""
    if starts <= 0:
        return None, "no IPOPT starts a pose (starts = 0)"
    try:
        return IpoptSolver(robot), ""
    except ImportError:
        return None, "casadi is not installed (pip install casadi)"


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
        result = _solve_at(module, T, q, ignore_limits=True)
        limited = _solve_at(module, T, q)  # q is inside the limits: some solution must be too
        if any(not math.isfinite(v) for s in result.solutions + limited.solutions for v in s):
            problems.append(f"NaN in a solution at q = {q.tolist()}")
        # a numeric solver reports 'infinite' where every solution is one of a family (a held joint, or
        # a degenerate chain)
        expected = ("numeric", "infinite") if numeric else ("finite", "infinite")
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
        # away from singular configurations (the task Jacobian's condition above 1e-3, a redundant
        # arm's free joints held; closer in, two solutions may merge) a closed form lists q itself
        J = np.delete(kin.task_jacobian(robot, q), _free_joints(module), axis=1)
        sigma = np.linalg.svd(J, compute_uv=False)
        conditioned = sigma.size > 0 and sigma[-1] > WELL_CONDITIONED * sigma[0]
        if not numeric and conditioned and not _listed(robot, q, result.solutions, result.free_joints):
            problems.append(f"q = {np.round(q, 6).tolist()} is not among the solutions of its pose")
    if not tried:
        return not_run(
            "special", f"none of the {len(configurations)} special configurations could be put on the task"
        )
    detail = f"{tried} poses at 0, ±π/2, π" + (f": {problems[0]}" if problems else "")
    return Check(CHECKS["special"], not problems, detail)


def _inside_or_random(robot: Robot, i: int, v: float, rng: np.random.Generator) -> float:
    lim = robot.joints[i].limits
    if lim is None or lim[0] <= v <= lim[1]:
        return v
    return float(rng.uniform(lim[0], lim[1]))


def _free_joints(module) -> list[int]:
    """A redundant arm's free joints (the closed form's inputs after the pose), else []."""
    return list(getattr(module, "FREE_JOINTS", ()))


def _solve_at(module, T: np.ndarray, q, **options):
    """solve_all of T; a redundant arm's at q's values of its free joints (every branch there)."""
    free = [float(q[j]) for j in _free_joints(module)]
    if free:
        options["free"] = free
    return module.solve_all(T.tolist(), **options)
