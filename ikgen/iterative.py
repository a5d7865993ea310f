"""The two textbook iterative IK methods, each keeping its convergence trace (``ikgen converge``).

**Cyclic coordinate descent (CCD)** (Wang and Chen 1991) moves one joint at a time, from the tip
to the base, to the value that best matches a set of tool points a_k(q) to their targets b_k. The
tool frame is matched by four points: its origin and the ends of its three axes scaled by s (a
fifth of the arm's length), so position and orientation are weighed in metres. For a revolute
joint with axis ω through o, turning the points about ω by θ maximises Σ b_k·Rot(ω, θ)a_k (with
a_k, b_k taken from o and their ω components removed) at

    θ* = atan2(Σ ω·(a_k × b_k), Σ a_k·b_k),

and a slide along ω moves by the mean of ω·(b_k − a_k). Each step is the best move of its joint
inside the limits, so the points' squared distance never grows; convergence is linear and slows
in a long valley.

**Newton–Raphson** (Lynch and Park, Modern Robotics §6.2) solves the task rows e(q) = 0 with
J(q)·Δq = e: Δq = J⁺e (the pseudo-inverse, the least-squares step for a redundant or a deficient
J), q ← q + Δq; convergence is quadratic near a regular solution.

Both record, per iteration, the position and rotation errors of ``kinematics.pose_error``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from .kinematics import NumberAlgebra, frame_of, pose_error, task_error, walk
from .model import Robot
from .tasks import TOOL


@dataclass
class Trace:
    """One method's run: the errors after each iteration (the start is iteration 0)."""

    method: str
    q: np.ndarray
    position: list[float] = field(default_factory=list)
    rotation: list[float] = field(default_factory=list)
    history: list[np.ndarray] = field(default_factory=list)  # q after each iteration

    @property
    def iterations(self) -> int:
        return len(self.position) - 1

    def record(self, robot: Robot, q: np.ndarray, pose) -> None:
        p, r = pose_error(robot, q, pose)
        self.q = q.copy()
        self.history.append(self.q)
        self.position.append(p)
        self.rotation.append(r)

    def converged(self, tol: float) -> bool:
        return self.position[-1] <= tol and self.rotation[-1] <= tol


def ccd(robot: Robot, pose, q0: Sequence[float], iterations: int = 100, tol: float = 1e-12) -> Trace:
    """Cyclic coordinate descent on a full tool pose (module docstring); one iteration is one sweep
    from the last joint to the first."""
    if robot.task.kind != "transform6d":
        raise ValueError(f"{robot.name}: CCD here matches full tool poses, not {robot.task.kind}")
    T = np.asarray(pose, float).reshape(4, 4)
    s = 0.2 * robot.length_scale()
    targets = _tool_points(T[:3, :3], T[:3, 3], s)
    lo, hi = np.array(robot.limits_or_default(), float).T
    q = np.clip(np.asarray(q0, float), lo, hi)
    trace = Trace("CCD", q)
    trace.record(robot, q, T)
    for _ in range(iterations):
        for i in reversed(range(robot.dof)):
            w = walk(robot, q, NumberAlgebra)
            R, p = frame_of(robot, w, TOOL, (0.0, 0.0, 0.0), NumberAlgebra)
            a = _tool_points(R, p, s)
            q[i] = np.clip(q[i] + _best_move(robot, w, i, a, targets), lo[i], hi[i])
        trace.record(robot, q, T)
        if trace.converged(tol):
            break
    return trace


def newton(robot: Robot, pose, q0: Sequence[float], iterations: int = 30, tol: float = 1e-12) -> Trace:
    """Newton–Raphson on the task rows, Δq = J⁺e (module docstring), without limits."""
    q = np.asarray(q0, float).copy()
    trace = Trace("Newton–Raphson", q)
    trace.record(robot, q, pose)
    for _ in range(iterations):
        e, J = task_error(robot, q, pose)
        q = q + np.linalg.lstsq(J, e, rcond=None)[0]
        if not np.all(np.isfinite(q)):
            break
        trace.record(robot, q, pose)
        if trace.converged(tol):
            break
    return trace


def _tool_points(R: np.ndarray, p: np.ndarray, s: float) -> np.ndarray:
    """The frame's origin and the ends of its axes scaled by s, (4, 3)."""
    return np.vstack([p, p + s * R.T])


def _best_move(robot: Robot, w, i: int, a: np.ndarray, b: np.ndarray) -> float:
    """Joint i's best move bringing the points a onto b (module docstring)."""
    axis = np.asarray(w.axes[i], float)
    if not robot.joints[i].revolute:
        return float(np.mean((b - a) @ axis))
    o = np.asarray(w.points[i], float)
    da, db = a - o, b - o
    da -= np.outer(da @ axis, axis)
    db -= np.outer(db @ axis, axis)
    return math.atan2(float(np.sum(np.cross(da, db) @ axis)), float(np.sum(da * db)))
