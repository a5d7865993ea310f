"""Numeric inverse kinematics: Levenberg–Marquardt Newton, cyclic coordinate descent, CasADi/IPOPT,
restarts.

``newton`` adapts its damping by the gain ratio, caps each step (at most π/2 by default) and wraps
continuous joints, so that a singular start (a stretched planar arm) neither stalls nor throws
the joints hundreds of radians; ``weights`` are joint weights (a heavy joint moves less).

These serve robots and tasks no closed form covers, and check the closed forms for completeness
(``ikgen verify``). All of them stop on the same rule: the task's position error ≤ ``tol_position``
(metres) and orientation error ≤ ``tol_rotation`` (radians), 1e-10 by default, after a final Newton
polish.

Task error e (target − current) in the Newton rows of each constraint (``ikgen.tasks``), with
J = ``kinematics.task_error``'s task Jacobian so that J·Δq ≈ e, for example:

* position: p_d − p;
* orientation (transform6d): the rotation vector ω with R_d = exp([ω]×)·R, i.e. ω = log(R_d·Rᵀ)
  (its rows are J_ω: exact at the target, where Newton converges);
* angles about an axis: the angle from the current one to the target's, wrapped to (−π, π].
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from . import kinematics as kin
from .model import Robot
from .tasks import casadi_ops

TOL = 1e-10


@dataclass
class NumericResult:
    """One numeric solve: the joint vector reached and whether it meets the tolerances."""

    q: np.ndarray
    converged: bool
    iterations: int
    position_error: float
    rotation_error: float
    method: str


@dataclass
class RestartReport:
    """Distinct solutions found from a budget of starts, and what happened to the budget."""

    solutions: list[np.ndarray]
    attempts: int
    budget: int
    message: str = ""
    results: list[NumericResult] = field(default_factory=list)

    @property
    def found(self) -> bool:
        return bool(self.solutions)


def rotation_vector(R: np.ndarray) -> np.ndarray:
    """log(R) as a vector ω (|ω| = angle ≤ π): ω = θ/(2 sin θ)·vee(R − Rᵀ), with the π case by the
    symmetric part (R + I)/2 = n nᵀ."""
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    s, c = np.linalg.norm(v) / 2.0, (np.trace(R) - 1.0) / 2.0
    theta = math.atan2(s, c)
    if theta < 1e-8:
        return v / 2.0
    if math.pi - theta > 1e-6:
        return theta / (2.0 * s) * v
    M = (R + np.eye(3)) / 2.0
    n = M[:, int(np.argmax(np.diag(M)))]
    n = n / np.linalg.norm(n)
    if v @ n < 0:
        n = -n
    return theta * n


def task_error(robot: Robot, q: Sequence[float], target: np.ndarray) -> np.ndarray:
    """e(q) = target − current in the task's Newton rows (see the module docstring)."""
    return kin.task_error(robot, q, target)[0]


def _split_error(robot: Robot, q: np.ndarray, target: np.ndarray) -> tuple[float, float]:
    """(position error, orientation error): the largest |row| of the task's residual rows, the
    acceptance rule of the generated solvers."""
    pos, rot_rows = kin.task_residual(robot, q, target)
    return (float(np.abs(pos).max()) if pos.size else 0.0), (
        float(np.abs(rot_rows).max()) if rot_rows.size else 0.0
    )


def _bounds(robot: Robot) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = np.array(robot.limits_or_default(), dtype=float).T
    for i, j in enumerate(robot.joints):
        if j.limits is None and j.revolute:  # continuous: no bound (wrapped afterwards)
            lo[i], hi[i] = -np.inf, np.inf
    return lo, hi


def _scaled_norm(robot: Robot, e: np.ndarray) -> float:
    """|e| with positions divided by the robot's length scale, so metres and radians weigh alike."""
    return float(np.linalg.norm(e * robot.row_scale()))


def damped_pinv_step(J: np.ndarray, e: np.ndarray, damping: float) -> np.ndarray:
    """Δq = J⁺_λ·e with the damped pseudo-inverse by SVD: J⁺_λ = V·diag(σ/(σ² + λ²))·Uᵀ."""
    U, s, Vt = np.linalg.svd(J, full_matrices=False)
    return Vt.T @ ((s / (s**2 + damping**2)) * (U.T @ e))


def weighted_damped_step(J: np.ndarray, e: np.ndarray, damping: float, weights: np.ndarray) -> np.ndarray:
    """The textbook's weighted damped least squares, Δq = W⁻¹Jᵀ(J·W⁻¹·Jᵀ + λ²I)⁻¹·e with W = diag(w):
    the minimiser of |e − J·Δq|² + λ²·Δqᵀ·W·Δq. With J̃ = J·W^(−½) it is W^(−½)·J̃⁺_λ·e
    (``damped_pinv_step``), so a heavily weighted joint moves less."""
    root = 1.0 / np.sqrt(weights)
    return root * damped_pinv_step(J * root, e, damping)


def _joint_weights(robot: Robot, weights: Sequence[float] | None) -> np.ndarray:
    """w (n,), all positive: the weights of the joints (1 each by default)."""
    if weights is None:
        return np.ones(robot.dof)
    w = np.asarray(weights, dtype=float).reshape(-1)
    if w.shape != (robot.dof,) or not np.all(np.isfinite(w) & (w > 0)):
        raise ValueError(f"{robot.name}: weights must be {robot.dof} positive joint weights, got {list(w)}")
    return w


def _joint_scale(robot: Robot) -> np.ndarray:
    """1 for a revolute joint, 1/L for a prismatic one: step lengths in radians and length scales."""
    L = robot.length_scale()
    return np.array([1.0 if j.revolute else 1.0 / L for j in robot.joints])


def cap_step(dq: np.ndarray, scale: np.ndarray, max_step: float) -> np.ndarray:
    """Δq shortened (same direction) so that |D·Δq| ≤ max_step, D = diag(scale): the trust region
    that keeps a near-singular step from throwing the joints around."""
    length = float(np.linalg.norm(scale * dq))
    return dq if length <= max_step else dq * (max_step / length)


def _gain_ratio(cost: float, cost_trial: float, es: np.ndarray, Js: np.ndarray, dq: np.ndarray) -> float:
    """ρ = (F(q) − F(q + Δq)) / (L(0) − L(Δq)), F = ½|e_s|², L(Δq) = ½|e_s − J_s·Δq|² its model:
    near 1 where the linear model holds, ≤ 0 where the step did not help."""
    predicted = cost - 0.5 * float(np.sum((es - Js @ dq) ** 2))
    return (cost - cost_trial) / predicted if predicted > 0 else -1.0


def _next_damping(mu: float, rho: float) -> float:
    """Nielsen's update after an accepted step: μ·max(1/3, 1 − (2ρ − 1)³) (smaller when the model
    held, larger when it barely did)."""
    return mu * max(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3)


def newton(
    robot: Robot,
    target: np.ndarray,
    q0: Sequence[float],
    *,
    tol_position: float = TOL,
    tol_rotation: float = TOL,
    damping: float = 1e-6,
    max_iterations: int = 100,
    weights: Sequence[float] | None = None,
    preference: Callable[[np.ndarray], np.ndarray] | None = None,
    null_gain: float = 0.5,
    max_step: float = math.pi / 2,
) -> NumericResult:
    """Levenberg–Marquardt (damped Newton with an adaptive damping) within the joint limits.

    On the scaled rows e_s = S·e, J_s = S·J (positions over the length scale): joints pinned at a
    limit (and pushed outwards by the error) get a zero column; the step is the weighted damped
    least squares Δq = W⁻¹J_sᵀ(J_s·W⁻¹·J_sᵀ + μI)⁻¹·e_s (``weighted_damped_step``, W the joint
    ``weights``), plus on redundant arms the null-space term −W^(−½)(I − J̃⁺J̃)W^(−½)·k·∇g(q) for
    the soft preference ∇g = ``preference(q)``; it is capped to |Δq| ≤ ``max_step`` (``cap_step``)
    and projected onto the limits. The gain ratio ρ (``_gain_ratio``) judges it: accepted when the
    error falls (μ then shrinks, ``_next_damping``, to no less than ``damping``²), else μ grows
    ×2, ×4, … and the null-space term halves, and the step is tried again. Near a singularity the
    undamped step would be huge and fail, so μ grows exactly there. Continuous joints are wrapped
    to [−π, π] after every step. Stops when both errors are within tolerance, or when no step helps.
    """
    lo, hi = _bounds(robot)
    w, dscale = _joint_weights(robot, weights), _joint_scale(robot)
    q = wrap_solution(robot, np.clip(np.asarray(q0, dtype=float), lo, hi))
    S = robot.row_scale()
    e, J = kin.task_error(robot, q, target)
    cost, mu, mu_min = 0.5 * float(np.sum((S * e) ** 2)), damping**2, damping**2
    it = -1
    for it in range(max_iterations):
        ep, er = _split_error(robot, q, target)
        if ep <= tol_position and er <= tol_rotation:
            return NumericResult(q, True, it, ep, er, "newton")
        if it:
            J = kin.task_error(robot, q, target)[1]
        gradient_sign = J.T @ e  # the direction each joint would move to lower the error
        pinned = ((q <= lo) & (gradient_sign < 0)) | ((q >= hi) & (gradient_sign > 0))
        J[:, pinned] = 0.0
        Js, es = S[:, None] * J, S * e
        null = _null_step(robot, Js, w, preference, q, null_gain)
        nu, accepted = 2.0, False
        for _ in range(20):
            dq = cap_step(weighted_damped_step(Js, es, math.sqrt(mu), w) + null, dscale, max_step)
            trial = np.clip(q + dq, lo, hi)
            e_trial = task_error(robot, trial, target)
            cost_trial = 0.5 * float(np.sum((S * e_trial) ** 2))
            rho = _gain_ratio(cost, cost_trial, es, Js, trial - q)
            if cost_trial < cost and rho > 0:
                q, e, cost, accepted = wrap_solution(robot, trial), e_trial, cost_trial, True
                mu = max(_next_damping(mu, rho), mu_min)
                break
            mu, nu, null = mu * nu, 2.0 * nu, null / 2.0
        if not accepted:
            break
    ep, er = _split_error(robot, q, target)
    return NumericResult(q, ep <= tol_position and er <= tol_rotation, it + 1, ep, er, "newton")


def _null_step(
    robot: Robot, Js: np.ndarray, w: np.ndarray, preference, q: np.ndarray, gain: float
) -> np.ndarray:
    """−W^(−½)·(I − J̃⁺J̃)·W^(−½)·k·∇g, J̃ = J·W^(−½): the preference's gradient step in the weighted
    metric, projected onto the task's null space (zero unless the arm is redundant and ∇g given)."""
    if preference is None or robot.dof <= Js.shape[0]:
        return np.zeros(robot.dof)
    root = 1.0 / np.sqrt(w)
    Jt = Js * root
    null = np.eye(robot.dof) - np.linalg.pinv(Jt) @ Jt
    return -root * (null @ (root * gain * np.asarray(preference(q), dtype=float)))


def ccd_unsupported(robot: Robot) -> str | None:
    """Why ``ccd`` cannot run on the robot's task, or None when it can: CCD moves one point of one
    constraint onto its goal (``ccd_goal``), so the task must be a single constraint that places a
    point (not rotation3d, direction3d or lookat3d, which place none)."""
    c = robot.task.single
    if c is None:
        count = len(robot.task.constraints)
        return f"CCD moves one point; the task {robot.task.kind} stacks {count} constraints"
    if c.position_rows == 0:
        return f"CCD moves a point; the task {c.kind} places none"
    return None


def ccd_goal(c, p: np.ndarray, T: np.ndarray) -> np.ndarray:
    """The point nearest p that meets the position rows of constraint c against target T:
    p_d for a full position; (x_d, y_d, p_z) for translation_xy2d and translation_xy_orientation3d;
    p + (h − n·p)·n for a plane (normal n, height h); p_d + ((p − p_d)·u_d)·u_d for a ray4d line
    (direction u_d = R_d·d)."""
    pd = T[:3, 3]
    if c.kind in ("translation_xy2d", "translation_xy_orientation3d"):
        return np.array([pd[0], pd[1], p[2]])
    if c.kind == "plane":
        n = np.array(c.plane_normal)
        h = n @ pd if c.height is None else float(c.height)
        return p + (h - n @ p) * n
    if c.kind == "ray4d":
        u = T[:3, :3] @ np.array(c.direction)
        return pd + ((p - pd) @ u) * u
    return pd


def ccd(
    robot: Robot, target: np.ndarray, q0: Sequence[float], *, sweeps: int = 50, tol: float = 1e-6
) -> np.ndarray:
    """Cyclic coordinate descent of the task's point onto its goal (``ccd_goal``: the target point,
    its xy for planar tasks, the plane, the ray), over the joints that move it, last to first.

    Revolute joint i (axis ω through point o): the closed-form best angle is subproblem 1 on the
    parts perpendicular to ω, θ = atan2(ω·(a × b), a·b − (ω·a)(ω·b)) with a = p − o, b = g − o;
    prismatic joint: Δq = ω·(g − p). A move is clipped to the limits and kept only if the gap
    |g − p| does not grow (the goal of a planar task moves with p when ω is not along z); passive
    joints follow their sources. Stops when the gap ≤ tol·L. A first phase before Newton; raises
    ValueError on a task it cannot serve (``ccd_unsupported``).
    """
    reason = ccd_unsupported(robot)
    if reason is not None:
        raise ValueError(f"{robot.name}: {reason}")
    c = robot.task.single
    T = kin.as_targets(robot, target)[0]
    lo, hi = _bounds(robot)
    q = robot.coupled(np.clip(np.asarray(q0, dtype=float), lo, hi))
    movers = [i for i in reversed(robot.ancestors(c.link)) if robot.joints[i].mimic is None]
    gap = _ccd_gap(robot, c, q, T)[0]
    for _ in range(sweeps):
        for i in movers:
            walk = kin._walk(robot, q)
            p = kin._frame_of(robot, walk, c.link, c.local_point)[1]
            g, w, o = ccd_goal(c, p, T), walk.axes[i], walk.points[i]
            if robot.joints[i].revolute:
                a, b = p - o, g - o
                dq = math.atan2(w @ np.cross(a, b), a @ b - (w @ a) * (w @ b))
            else:
                dq = float(w @ (g - p))
            trial = q.copy()
            trial[i] = np.clip(q[i] + dq, lo[i], hi[i])
            trial = robot.coupled(trial)
            trial_gap = _ccd_gap(robot, c, trial, T)[0]
            if trial_gap <= gap:
                q, gap = trial, trial_gap
        if gap <= tol * robot.length_scale():
            break
    return q


def _ccd_gap(robot: Robot, c, q: np.ndarray, T: np.ndarray) -> tuple[float, np.ndarray]:
    """(|g − p|, p): how far the constraint's point p is from its goal g = ``ccd_goal`` at q."""
    p = kin._frame_of(robot, kin._walk(robot, q), c.link, c.local_point)[1]
    return float(np.linalg.norm(ccd_goal(c, p, T) - p)), p


def reachable_target(robot: Robot, q: Sequence[float]) -> tuple[np.ndarray, np.ndarray] | None:
    """(q′, T): a target T that q′ meets, in the form solve() reads (4×4, or (k, 4, 4)), with q′ = q
    unless the task fixes something no pose gives (a plane's height): q is then moved onto it by
    Newton (None when that fails). A look-at target is the point one length scale along the line
    of sight."""
    q = robot.coupled(q)  # passive joints where their sources put them
    fixed = any(c.kind == "plane" and c.height is not None for c in robot.task.constraints)
    frames = _seen(robot, q)
    if fixed:
        report = solve_with_restarts(robot, frames, budget=8, first=q)
        if not report.found:
            return None
        q = report.solutions[0]
        frames = _seen(robot, q)
    return q, frames[0] if len(frames) == 1 else frames


def _seen(robot: Robot, q: np.ndarray) -> np.ndarray:
    """The task frames at q, with each look-at target moved out along its line of sight."""
    frames = kin.task_frames(robot, q)
    for c in robot.task.constraints:
        if c.kind == "lookat3d":
            T = frames[robot.task.target_of(c)]
            T[:3, 3] = T[:3, 3] + robot.length_scale() * (T[:3, :3] @ np.array(c.direction))
    return frames


def mid_range(robot: Robot) -> np.ndarray:
    """The middle of every joint's range (0 for a continuous joint): the usual cold-start seed."""
    return np.array([0.0 if j.limits is None else 0.5 * (j.limits[0] + j.limits[1]) for j in robot.joints])


def wrap_solution(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Continuous revolute joints wrapped to [−π, π]; limited joints are left where they are."""
    q = np.array(q, dtype=float)
    for i, j in enumerate(robot.joints):
        if j.revolute and j.limits is None:
            q[i] = math.remainder(q[i], 2 * math.pi)
    return q


def solve_with_restarts(
    robot: Robot,
    target: np.ndarray,
    *,
    budget: int = 20,
    seed: int = 0,
    first: Sequence[float] | None = None,
    method: str = "newton",
    stop_at_first: bool = True,
    **options,
) -> RestartReport:
    """Run ``method`` ("newton", "ccd+newton" or "ipopt") from ``first`` (default mid-range), then
    from uniformly random starts within the limits, until one converges (``stop_at_first``) or the
    budget of starts is spent. Distinct converged solutions are collected; an infeasible target costs
    the whole budget, and the report says so. "ccd+newton" on a task CCD cannot serve
    (``ccd_unsupported``) and an unknown method raise ValueError rather than fall back silently."""
    if method not in ("newton", "ccd+newton", "ipopt"):
        raise ValueError(f"unknown method {method!r}; choose newton, ccd+newton or ipopt")
    reason = ccd_unsupported(robot) if method == "ccd+newton" else None
    if reason is not None:
        raise ValueError(f"{robot.name}: ccd+newton: {reason}")
    rng = np.random.default_rng(seed)
    starts = [np.asarray(first, dtype=float) if first is not None else mid_range(robot)]
    solver = IpoptSolver(robot) if method == "ipopt" else None
    report = RestartReport([], 0, budget)
    for k in range(budget):
        q0 = starts[0] if k == 0 else kin.random_configuration(robot, rng)
        if method == "ccd+newton":
            q0 = ccd(robot, target, q0, sweeps=5)
        result = solver.solve(target, q0, **options) if solver else newton(robot, target, q0, **options)
        report.attempts += 1
        report.results.append(result)
        if result.converged:
            q = wrap_solution(robot, result.q)
            if not any(kin.same_configuration(robot, q, s) for s in report.solutions):
                report.solutions.append(q)
            if stop_at_first:
                break
    if not report.solutions:
        report.message = (
            f"no solution from {report.attempts} starts (the whole budget): the target is probably "
            "out of reach or outside the joint limits"
        )
    return report


class IpoptSolver:
    """CasADi + IPOPT, built once per robot with the target (and the reference posture) as parameters.

    Phase 1, a loose least-squares solve from a cold start: min ½|W·r(q)|² within the joint bounds,
    with r the position error and the Frobenius residual R(q) − R_d (smooth everywhere). Phase 2,
    the polish: min g(q) = ½|q − q_ref|² subject to c(q) = 0 and the bounds, where c is the position
    error and ½·vee(R_dᵀR − RᵀR_d) (three independent equations, zero at R = R_d near phase 1's
    answer). A final damped Newton brings both errors under the common tolerance.
    """

    def __init__(self, robot: Robot, weights: Sequence[float] | None = None):
        import casadi as ca

        self.robot = robot
        n = robot.dof
        q = ca.SX.sym("q", n)
        target = ca.SX.sym("T", 4, 4)
        q_ref = ca.SX.sym("q_ref", n)
        frames = _casadi_frames(robot, q)
        targets = [ca.SX.sym(f"T{k}", 4, 4) for k in range(len(robot.task.targets))]
        L = robot.length_scale()
        residual, equality = [], []
        independent = True  # do the Newton rows make independent equations (for phase 2)?
        ops = casadi_ops()
        for c in robot.task.constraints:
            R, p = frames[c.frame]
            T = targets[robot.task.target_of(c)]
            Rd, pd = T[:3, :3], T[:3, 3]
            pos_rows, rot_rows = c.residual(R, p, Rd, pd, ops)
            residual += [r / L for r in pos_rows] + list(rot_rows)
            if c.kind in ("transform6d", "translation_local_global6d", "rotation3d"):
                residual += [(R[i, 2] - Rd[i, 2]) for i in range(3)]  # the full Frobenius residual
                skew = Rd.T @ R - R.T @ Rd
                spin = [skew[2, 1] / 2, skew[0, 2] / 2, skew[1, 0] / 2]
                equality += (list(pos_rows) if c.kind != "rotation3d" else []) + spin
            else:
                equality += list(pos_rows) + list(rot_rows)
                independent = independent and len(pos_rows) + len(rot_rows) == c.dimension
        for k, sources, offset in robot.couplings:  # passive joints: linear equations
            row = q[k] - sum(m * q[j] for j, m in sources) - offset
            if robot.joints[k].revolute:  # a 2π turn of the passive joint is the same position
                row = ca.atan2(ca.sin(row), ca.cos(row))
            residual.append(row)
            equality.append(row)
        residual, equality = ca.vertcat(*residual), ca.vertcat(*equality)
        target = ca.vertcat(*[ca.reshape(T, 16, 1) for T in targets])
        if weights is not None:
            residual = residual * ca.DM(list(weights) + [1.0] * (residual.shape[0] - len(weights)))
        quiet = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes"}
        params = ca.vertcat(target, q_ref)
        self._fit = ca.nlpsol(
            "fit",
            "ipopt",
            {"x": q, "p": params, "f": 0.5 * ca.dot(residual, residual)},
            {**quiet, "ipopt.tol": 1e-8, "ipopt.max_iter": 60},
        )
        self._polish = ca.nlpsol(
            "polish",
            "ipopt",
            {"x": q, "p": params, "f": 0.5 * ca.dot(q - q_ref, q - q_ref), "g": equality},
            {**quiet, "ipopt.tol": 1e-10, "ipopt.max_iter": 60},
        )
        self._m = equality.shape[0]
        self._independent = independent
        lo, hi = _bounds(robot)
        self._lo, self._hi = np.where(np.isinf(lo), -1e20, lo), np.where(np.isinf(hi), 1e20, hi)

    def solve(self, target: np.ndarray, q0: Sequence[float], q_ref: Sequence[float] | None = None, **options):
        target = kin.as_targets(self.robot, target)
        q_ref = mid_range(self.robot) if q_ref is None else np.asarray(q_ref, dtype=float)
        params = np.concatenate([T.reshape(-1, order="F") for T in target] + [q_ref])
        bounds = {"lbx": self._lo, "ubx": self._hi}
        fit = self._fit(x0=np.asarray(q0, dtype=float), p=params, **bounds)
        q = np.asarray(fit["x"]).ravel()
        if self._independent:
            polished = self._polish(x0=q, p=params, lbg=np.zeros(self._m), ubg=np.zeros(self._m), **bounds)
            q_polish = np.asarray(polished["x"]).ravel()
            if np.all(np.isfinite(q_polish)):
                q = q_polish
        result = newton(self.robot, target, q, **options)
        result.method = "ipopt"
        return result


class CasadiAlgebra(kin.NumberAlgebra):
    """The kinematics walk in CasADi symbols (for IPOPT)."""

    @staticmethod
    def identity():
        import casadi as ca

        return ca.SX.eye(3)

    @staticmethod
    def origin():
        import casadi as ca

        return ca.SX.zeros(3, 1)

    @staticmethod
    def times(R, v):
        import casadi as ca

        return R @ ca.SX(np.asarray(v, dtype=float).tolist())

    @staticmethod
    def composed(R, M):
        import casadi as ca

        return R @ ca.SX(np.asarray(M, dtype=float).tolist())

    @staticmethod
    def scaled(v, s):
        return v * s

    @staticmethod
    def turned(R, h, angle):
        import casadi as ca

        K = ca.SX(kin.skew(h).tolist())
        return R @ (ca.SX.eye(3) + ca.sin(angle) * K + (1 - ca.cos(angle)) * (K @ K))


def _casadi_frames(robot: Robot, q) -> dict:
    """{(link, local point): (R, p)} of the task's frames as CasADi expressions: ``kinematics.walk``
    and ``kinematics.frame_of`` in CasADi's arithmetic."""
    steps = kin.walk(robot, q, CasadiAlgebra)
    return {(link, l): kin.frame_of(robot, steps, link, l, CasadiAlgebra) for link, l in robot.task.targets}
