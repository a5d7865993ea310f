"""Cartesian path following: joint configurations along a sequence of tool poses, one branch held.

Problem: poses T_0, …, T_K of the tool (a straight line, or any sampled path) and a start q0; find
configurations q along them such that the motion between consecutive ones, each joint interpolated
linearly, stays close to the Cartesian path between their poses, and no joint moves much at once.

Method (the textbook's path following, with the closed form as the step): from the configuration
reached at T_a, the solution of T_b nearest it (``solve_all(T_b, seed=q_a)``, each continuous joint's
turn nearest too) continues the branch. The step is kept when every joint moves at most
``max_joint_step`` and, at t = ¼, ½, ¾, the fk of q_a + t·(q_b − q_a) is within ``max_deviation``
(metres) and ``max_rotation`` (radians) of the pose interpolated on SE(3) (position linearly,
rotation along the geodesic R_a·exp(t·log(R_aᵀR_b))); else the segment is halved (T_m = the pose
interpolated at ½) and each half tried, down to segments of 1e-9. Where even the shortest segment
fails, the branch does not continue there: the path stops with an event, never a jump:

* ``unreachable``: T_b has no solution (out of reach, or outside the joint limits);
* ``singular``: the Jacobian at the last configuration is rank-deficient (branches merge there:
  its smallest singular value below 1e-3 of its largest);
* ``limit``: a joint is at its limit (within 1e-3 rad or m), so the branch goes on outside them;
* ``jump``: none of these, the nearest solution still lies across a gap (a fold of the branch);
* ``rows``: the bounds would need more than ``max_rows`` configurations.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial.transform import Rotation

SHORTEST = 1e-9  # metres and radians: a segment this short is not halved again
SINGULAR = 1e-3  # smallest over largest singular value of the Jacobian at a singular configuration
AT_LIMIT = 1e-3  # radians or metres from a joint limit
CHECKS = (0.25, 0.5, 0.75)  # where on a segment the joint-interpolated motion is compared


@dataclass(frozen=True)
class PathEvent:
    """Where and why the path stops: ``waypoint`` is the index of the pose not reached."""

    waypoint: int
    kind: str  # unreachable, singular, limit or jump
    message: str


@dataclass
class PathResult:
    """``q``: (M, n) configurations, the start first, M ≥ the poses reached (the halvings add rows);
    ``waypoints``: the row of q at each pose reached; ``poses_reached``: how many of the poses;
    ``events``: why it stopped (empty when it did not); ``ok``: every pose reached."""

    q: np.ndarray
    waypoints: list[int]
    poses_reached: int
    events: list[PathEvent] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.events


def follow(
    solver,
    poses: Sequence,
    q0: Sequence[float],
    *,
    max_deviation: float = 1e-3,
    max_rotation: float = 1e-3,
    max_joint_step: float = 0.05,
    progress: Callable[[int], None] | None = None,
    max_rows: int = 1_000_000,
) -> PathResult:
    """Follow ``poses`` ((K, 4, 4) tool poses) from ``q0`` with ``solver`` (a generated module or a
    compiled solver of a full-pose task: ``solve_all(T, seed=)`` and ``fk(q)``); see the module
    docstring. The start is q0 where it meets poses[0] (to 1e-9), else the solution of poses[0]
    nearest it. ``progress(k)`` is called as pose k is reached."""
    bounds = (max_deviation, max_rotation, max_joint_step)
    for name, bound in zip(("max_deviation", "max_rotation", "max_joint_step"), bounds, strict=True):
        if not (bound > 0 and math.isfinite(bound)):
            raise ValueError(f"{name}: a positive number, got {bound}")
    task = getattr(solver, "TASK", "transform6d")
    if task != "transform6d":  # the bounds compare whole poses; a partial task leaves some of it free
        raise ValueError(
            f"follow: the solver's task is {task}; paths are followed on full poses (transform6d)"
        )
    poses = [np.asarray(T, dtype=float).reshape(4, 4) for T in poses]
    q0 = np.asarray(q0, dtype=float)
    if not poses:
        return PathResult(q0[None, :], [0], 0)
    limits = [getattr(solver, "LIMITS", [None] * len(q0))[j] for j in range(len(q0))]
    start = q0 if _meets(solver, q0, poses[0]) else _nearest(solver, poses[0], q0)
    if start is None:
        event = PathEvent(0, "unreachable", "the first pose has no solution")
        return PathResult(np.empty((0, len(q0))), [], 0, [event])
    rows, waypoints = [start], [0]
    if progress:
        progress(0)
    for k in range(1, len(poses)):
        event = _segment(solver, poses[k - 1], poses[k], rows, k, limits, bounds, max_rows)
        if event is not None:
            return PathResult(np.array(rows), waypoints, k, [event])
        waypoints.append(len(rows) - 1)
        if progress:
            progress(k)
    return PathResult(np.array(rows), waypoints, len(poses))


def straight_line(start: np.ndarray, end: np.ndarray, steps: int) -> list[np.ndarray]:
    """``steps`` + 1 poses from start to end, interpolated on SE(3)."""
    return [interpolate(start, end, k / steps) for k in range(steps + 1)]


def interpolate(Ta: np.ndarray, Tb: np.ndarray, t: float) -> np.ndarray:
    """The pose a fraction t along the path from Ta to Tb: p = p_a + t(p_b − p_a) and
    R = R_a·exp(t·log(R_aᵀR_b)) (the rotation along its geodesic)."""
    T = np.eye(4)
    T[:3, 3] = Ta[:3, 3] + t * (Tb[:3, 3] - Ta[:3, 3])
    turn = Rotation.from_matrix(Ta[:3, :3].T @ Tb[:3, :3]).as_rotvec()
    T[:3, :3] = Ta[:3, :3] @ Rotation.from_rotvec(t * turn).as_matrix()
    return T


def deviation(Ta: np.ndarray, Tb: np.ndarray) -> tuple[float, float]:
    """(‖p_a − p_b‖, the angle of R_aᵀR_b)."""
    return float(np.linalg.norm(Ta[:3, 3] - Tb[:3, 3])), float(
        Rotation.from_matrix(Ta[:3, :3].T @ Tb[:3, :3]).magnitude()
    )


def _segment(solver, Ta, Tb, rows, k, limits, bounds, max_rows) -> PathEvent | None:
    """Rows appended from rows[-1] (at Ta) to a configuration at Tb, halving where a step is too
    long; the event where the branch does not continue, else None."""
    pending = [(Ta, Tb)]  # segments still to go, the next last
    while pending:
        if len(rows) >= max_rows:
            return PathEvent(
                k, "rows", f"the bounds need more than {max_rows} configurations before pose {k}"
            )
        a, b = pending.pop()
        qa = rows[-1]
        qb = _nearest(solver, b, qa)
        if qb is None:
            return PathEvent(k, "unreachable", f"pose {k} of the path has no solution near the branch")
        if _smooth(solver, qa, qb, a, b, *bounds):
            rows.append(qb)
            continue
        if max(deviation(a, b)) <= SHORTEST:
            return _stopped(solver, qa, k, limits)
        middle = interpolate(a, b, 0.5)
        pending += [(middle, b), (a, middle)]
    return None


def _smooth(solver, qa, qb, Ta, Tb, max_deviation, max_rotation, max_joint_step) -> bool:
    """Every joint moves at most max_joint_step, and the joint-interpolated motion stays within the
    bounds of the interpolated path at the CHECKS."""
    if not np.max(np.abs(qb - qa)) <= max_joint_step:
        return False
    for t in CHECKS:
        position, rotation = deviation(_pose(solver, qa + t * (qb - qa)), interpolate(Ta, Tb, t))
        if not (position <= max_deviation and rotation <= max_rotation):
            return False
    return True


def _stopped(solver, q, k, limits) -> PathEvent:
    """Why the branch does not continue past q: a singular configuration, a joint limit, or a gap."""
    s = np.linalg.svd(_jacobian(solver, q), compute_uv=False)
    if not s[-1] > SINGULAR * s[0]:
        return PathEvent(
            k,
            "singular",
            f"a singular configuration before pose {k}: branches merge (σ ratio {s[-1] / s[0]:.1e})",
        )
    for j, lim in enumerate(limits):
        if lim is not None and min(abs(q[j] - lim[0]), abs(q[j] - lim[1])) <= AT_LIMIT:
            return PathEvent(k, "limit", f"joint {j + 1} at its limit before pose {k}")
    return PathEvent(
        k, "jump", f"the branch does not continue before pose {k}: the nearest solution is across a gap"
    )


def _nearest(solver, T: np.ndarray, seed: np.ndarray) -> np.ndarray | None:
    solutions = solver.solve_all(T.tolist(), seed=[float(v) for v in seed]).solutions
    return np.asarray(solutions[0], dtype=float) if len(solutions) else None


def _meets(solver, q: np.ndarray, T: np.ndarray) -> bool:
    position, rotation = deviation(_pose(solver, q), T)
    return position <= 1e-9 * max(1.0, float(np.linalg.norm(T[:3, 3]))) and rotation <= 1e-9


def _pose(solver, q: np.ndarray) -> np.ndarray:
    return np.asarray(solver.fk([float(v) for v in q]), dtype=float).reshape(4, 4)


def _jacobian(solver, q: np.ndarray, h: float = 1e-6) -> np.ndarray:
    """The 6 × n Jacobian of the tool pose by central differences of the solver's own fk (rotation
    part as the rotation vector of R(q)ᵀ·R(q + h e_j) over h)."""
    columns = []
    for j in range(len(q)):
        step = np.zeros(len(q))
        step[j] = h
        A, B = _pose(solver, q - step), _pose(solver, q + step)
        turn = Rotation.from_matrix(A[:3, :3].T @ B[:3, :3]).as_rotvec()
        columns.append(np.concatenate([(B[:3, 3] - A[:3, 3]) / (2 * h), A[:3, :3] @ turn / (2 * h)]))
    return np.array(columns).T
