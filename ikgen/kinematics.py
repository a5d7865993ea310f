"""Numeric forward kinematics of a `Robot` in product-of-exponentials form.

Conventions follow Modern Robotics (Lynch & Park): all axes and offsets are in the base frame at
q = 0, and the pose is built left to right as

    T(q) = Trans(P0) · J1(q1) · Trans(P1) · … · Jn(qn) · Trans(Pn) · Rot(R_tool),

with Ji = Rot(H_i, q_i) for a revolute joint and Ji = Trans(H_i q_i) for a prismatic one. Walking
the product keeps a running rotation R and position p: a revolute joint updates R ← R·Rot(H_i, q_i),
a prismatic one p ← p + R·H_i q_i, and every offset p ← p + R·P_i. The same walk in sympy (one
algebra more) is ``ikgen.symbolic_kinematics``; this module imports no sympy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ikgen.model import Robot
from ikgen.tasks import TOOL, NumberOps


def skew(v: Sequence[float]) -> np.ndarray:
    """The cross-product matrix [v]× with [v]× w = v × w."""
    x, y, z = (float(c) for c in v)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def rot(axis: Sequence[float], angle) -> np.ndarray:
    """Rodrigues: R = I + sinθ [k]× + (1 − cosθ) [k]×², with k = axis / |axis|; [k]×² = k·kᵀ − I, so
    entry by entry R = I + s·[k]× + v·(k·kᵀ − I), s = sinθ, v = 1 − cosθ. For an array of N angles,
    the (N, 3, 3) rotations. One angle is worked in floats (a walk turns one rotation a joint, and
    numpy's small-array calls cost more than the arithmetic)."""
    x, y, z = (float(c) for c in axis)
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / n, y / n, z / n
    batch = bool(np.ndim(angle))
    if batch:
        s, v = np.sin(angle), 1.0 - np.cos(angle)
    else:
        s, v = math.sin(angle), 1.0 - math.cos(angle)
    xy, xz, yz = x * y * v, x * z * v, y * z * v
    R = [
        [1.0 - v * (y * y + z * z), xy - s * z, xz + s * y],
        [xy + s * z, 1.0 - v * (x * x + z * z), yz - s * x],
        [xz - s * y, yz + s * x, 1.0 - v * (x * x + y * y)],
    ]
    return np.moveaxis(np.array(R), (0, 1), (-2, -1)) if batch else np.array(R)


def rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    """URDF roll-pitch-yaw: R = Rz(y) · Ry(p) · Rx(r)."""
    return rot((0, 0, 1), y) @ rot((0, 1, 0), p) @ rot((1, 0, 0), r)


def _as_q(robot: Robot, q: Sequence[float]) -> np.ndarray:
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.shape != (robot.dof,):
        raise ValueError(f"{robot.name}: expected {robot.dof} joint values, got {q.size}")
    return q


@dataclass
class Walk:
    """Per joint at q: axis ω_i, a point o_i on it, and the frame after it (rotation R_i, origin)."""

    axes: list
    points: list
    rotations: list
    origins: list


def walk(robot: Robot, q, algebra) -> Walk:
    """The one kinematics walk, in the arithmetic of ``algebra`` (numbers, batches, sympy, a plan's
    named steps, CasADi: ``NumberAlgebra``, ``SymbolAlgebra``, ``derive.PlanAlgebra``,
    ``numeric.CasadiAlgebra``).

    ω_i = R_parent·H_i and o_i = origin_parent + R_parent·P[i], where R_parent is the product of the
    rotations of the joints before i (its parent's chain); a prismatic joint moves the origin on by
    ω_i·q_i, a revolute one turns R_i = R_parent·Rot(H_i, q_i).
    """
    out = Walk([], [], [], [])
    for i, joint in enumerate(robot.joints):
        k = robot.parent(i)
        R, p = (out.rotations[k], out.origins[k]) if k >= 0 else (algebra.identity(), algebra.origin())
        w = algebra.name_axis(i, algebra.times(R, robot.H[i]))
        o = algebra.name_point(i, algebra.plus(p, algebra.times(R, robot.P[i])))
        out.axes.append(w)
        out.points.append(o)
        if joint.revolute:
            out.rotations.append(algebra.name_rotation(i, algebra.turned(R, robot.H[i], q[i])))
            out.origins.append(o)
        else:
            out.rotations.append(R)
            out.origins.append(algebra.plus(o, algebra.scaled(w, q[i])))
    return out


def frame_of(robot: Robot, w: Walk, link: int, local_point, algebra, index: int = 0) -> tuple:
    """(R, p) of a link's frame moved to a local point: the tool (R_n·R_tool, o_n + R_n·P[n]) or
    joint k's frame (R_k·R_link,k, its origin on the joint's axis), then p += R·l. ``index`` names
    the frame's position (the task's frame number) in a plan."""
    if link == TOOL:
        R = algebra.composed(w.rotations[-1], robot.R_tool)
        p = algebra.plus(w.origins[-1], algebra.times(w.rotations[-1], robot.P[-1]))
    else:
        R, p = algebra.composed(w.rotations[link], robot.link_rotation(link)), w.origins[link]
    return R, algebra.name_frame_point(
        index, algebra.plus(p, algebra.times(R, np.asarray(local_point, float)))
    )


def jacobian_columns(robot: Robot, w: Walk, link: int, p, algebra) -> list[list]:
    """The geometric Jacobian's columns (6 entries each, [v; ω]) of a link frame at p: revolute
    [ω_i × (p − o_i); ω_i], prismatic [ω_i; 0], zero for the joints that do not move the link."""
    moving = set(robot.ancestors(link))
    columns = []
    for i, joint in enumerate(robot.joints):
        if i not in moving:
            columns.append([algebra.zero] * 6)
        elif joint.revolute:
            columns.append(list(algebra.cross(w.axes[i], algebra.minus(p, w.points[i]))) + list(w.axes[i]))
        else:
            columns.append(list(w.axes[i]) + [algebra.zero] * 3)
    return columns


class NumberAlgebra:
    """The walk in numpy: one configuration, or a batch (q_i an array of N values: every vector then
    has shape (N, 3) and every rotation (N, 3, 3))."""

    zero = 0.0

    @staticmethod
    def identity():
        return np.eye(3)

    @staticmethod
    def origin():
        return np.zeros(3)

    @staticmethod
    def times(R, v):
        return R @ np.asarray(v, dtype=float)

    @staticmethod
    def composed(R, M):
        return R @ np.asarray(M, dtype=float)

    @staticmethod
    def plus(a, b):
        return a + b

    @staticmethod
    def minus(a, b):
        return a - b

    @staticmethod
    def scaled(v, s):
        return v * np.asarray(s, dtype=float)[..., None]

    @staticmethod
    def cross(a, b):
        if np.ndim(a) == 1 and np.ndim(b) == 1:  # one configuration: np.cross costs more than the sum
            (a0, a1, a2), (b0, b1, b2) = np.asarray(a, float).tolist(), np.asarray(b, float).tolist()
            return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])
        return np.cross(a, b)

    @staticmethod
    def turned(R, h, angle):
        """R·Rot(h, angle) (``rot``: batched in the angle)."""
        return R @ rot(h, angle)

    @staticmethod
    def name_axis(i, v):
        return v

    name_point = name_rotation = name_frame_point = name_axis


def _walk(robot: Robot, q: np.ndarray) -> Walk:
    return walk(robot, q, NumberAlgebra)


def _frame_of(robot: Robot, w: Walk, link: int, local_point=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    return frame_of(robot, w, link, local_point, NumberAlgebra)


def fk(robot: Robot, q: Sequence[float]) -> np.ndarray:
    """Tool pose T(q) (4×4) from the product of exponentials in the module docstring."""
    R, p = _frame_of(robot, _walk(robot, _as_q(robot, q)), TOOL)
    return _pose(R, p)


def _pose(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


def task_frames(robot: Robot, q: Sequence[float]) -> np.ndarray:
    """The poses of the task's target frames at q, shape (k, 4, 4): what a solver of the task reads."""
    steps = _walk(robot, _as_q(robot, q))
    return np.array([_pose(*_frame_of(robot, steps, link, l)) for link, l in robot.task.targets])


def as_targets(robot: Robot, pose) -> np.ndarray:
    """A target (4×4) or the task's k targets ((k, 4, 4)) as an array (k, 4, 4)."""
    T = np.asarray(pose, dtype=float)
    k = len(robot.task.targets)
    T = T.reshape(-1, 4, 4)
    if T.shape[0] != k:
        raise ValueError(f"{robot.name}: expected {k} target pose{'s' if k > 1 else ''}, got {T.shape[0]}")
    return T


def fk_batch(robot: Robot, Q: np.ndarray) -> np.ndarray:
    """T(q) for every row of Q (N, n) -> (N, 4, 4): the same walk, vectorised over the N poses."""
    Q = np.atleast_2d(np.asarray(Q, dtype=float))
    if Q.shape[1] != robot.dof:
        raise ValueError(f"{robot.name}: expected {robot.dof} joint values per row, got {Q.shape[1]}")
    w = walk(robot, Q.T, NumberAlgebra)
    R, p = frame_of(robot, w, TOOL, (0.0, 0.0, 0.0), NumberAlgebra)
    T = np.broadcast_to(np.eye(4), (Q.shape[0], 4, 4)).copy()
    T[:, :3, :3] = R
    T[:, :3, 3] = p
    return T


def jacobian_batch(robot: Robot, Q: np.ndarray) -> np.ndarray:
    """The tool's geometric Jacobian (`frame_jacobian`) for every row of Q (N, n) -> (N, 6, n)."""
    Q = np.atleast_2d(np.asarray(Q, dtype=float))
    w = walk(robot, Q.T, NumberAlgebra)
    _, p = frame_of(robot, w, TOOL, (0.0, 0.0, 0.0), NumberAlgebra)
    moving = set(robot.ancestors(TOOL))
    J = np.zeros((Q.shape[0], 6, robot.dof))
    for i, joint in enumerate(robot.joints):
        if i not in moving:
            continue
        axis = np.broadcast_to(w.axes[i], (Q.shape[0], 3))
        if joint.revolute:
            J[:, :3, i] = np.cross(axis, p - w.points[i])
            J[:, 3:, i] = axis
        else:
            J[:, :3, i] = axis
    return J


def frame_jacobian(
    robot: Robot, q: Sequence[float], link: int = TOOL, local_point=(0.0, 0.0, 0.0)
) -> np.ndarray:
    """Geometric Jacobian (6, n) of a link frame at a local point, base frame, rows [v; ω].

    Column of a joint that moves the link: revolute [ω_i × (p − o_i); ω_i], prismatic [ω_i; 0], where
    ω_i is the joint axis and o_i a point on it at configuration q; other joints' columns are zero.
    """
    w = _walk(robot, _as_q(robot, q))
    return _walked_jacobian(robot, w, link, _frame_of(robot, w, link, local_point)[1])


def _walked_jacobian(robot: Robot, w: Walk, link: int, p: np.ndarray) -> np.ndarray:
    return np.array(jacobian_columns(robot, w, link, p, NumberAlgebra), dtype=float).T


def jacobian(robot: Robot, q: Sequence[float]) -> np.ndarray:
    """Geometric Jacobian (6, n) of the tool frame (see `frame_jacobian`)."""
    return frame_jacobian(robot, q)


def task_error(robot: Robot, q: Sequence[float], pose) -> tuple[np.ndarray, np.ndarray]:
    """(e, J): the task's Newton rows e = target − current, stacked over its constraints, and
    J_task = A_v·J_v + A_ω·J_ω (`ikgen.tasks`), so that J·Δq ≈ e."""
    targets = as_targets(robot, pose)
    steps = _walk(robot, _as_q(robot, q))
    rows, jac = [], []
    for c, (R, p, J) in zip(robot.task.constraints, _constraint_frames(robot, steps), strict=True):
        T = targets[robot.task.target_of(c)]
        e, Av, Aw = c.newton(R, p, T[:3, :3], T[:3, 3], NumberOps)
        rows.extend(float(x) for x in e)
        jac.append(np.asarray(Av, dtype=float) @ J[:3] + np.asarray(Aw, dtype=float) @ J[3:])
    for e, row in _coupling_rows(robot, q):
        rows.append(-e)
        jac.append(row[None, :])
    return np.array(rows), np.vstack(jac)


def _coupling_rows(robot: Robot, q) -> list[tuple[float, np.ndarray]]:
    """(r, ∂r/∂q) of each passive joint's equation r = q_k − Σ m·q_s − offset (r wrapped to (−π, π]
    for a revolute joint)."""
    q = np.asarray(q, dtype=float)
    out = []
    for k, sources, offset in robot.couplings:
        row = np.zeros(robot.dof)
        row[k] = 1.0
        for j, m in sources:
            row[j] -= m
        r = float(row @ q - offset)
        out.append((math.remainder(r, 2 * math.pi) if robot.joints[k].revolute else r, row))
    return out


def _constraint_frames(robot: Robot, steps: Walk):
    for c in robot.task.constraints:
        R, p = _frame_of(robot, steps, c.link, c.local_point)
        yield R, p, _walked_jacobian(robot, steps, c.link, p)


def task_residual(robot: Robot, q: Sequence[float], pose) -> tuple[np.ndarray, np.ndarray]:
    """(position rows [m], rotation rows) of the task's constraints at q against its targets."""
    targets = as_targets(robot, pose)
    steps = _walk(robot, _as_q(robot, q))
    pos, rot_rows = [], []
    for c in robot.task.constraints:
        R, p = _frame_of(robot, steps, c.link, c.local_point)
        T = targets[robot.task.target_of(c)]
        a, b = c.residual(R, p, T[:3, :3], T[:3, 3], NumberOps)
        pos.extend(float(x) for x in a)
        rot_rows.extend(float(x) for x in b)
    rot_rows.extend(r for r, _ in _coupling_rows(robot, q))
    return np.array(pos), np.array(rot_rows)


def task_jacobian(robot: Robot, q: Sequence[float], pose=None) -> np.ndarray:
    """The task Jacobian (rows of `task_error`) at q; the targets default to the frames at q itself.

    transform6d: all six rows [v; ω]; translation3d: v; rotation3d: ω; other tasks map the frame
    velocity onto their rows (`ikgen.tasks`).
    """
    return task_error(robot, q, task_frames(robot, q) if pose is None else pose)[1]


def singular_values(robot: Robot, q: Sequence[float], task: bool = True) -> np.ndarray:
    """Singular values (descending) of the task Jacobian, or of the full 6×n one when task=False."""
    J = task_jacobian(robot, q) if task else jacobian(robot, q)
    return np.linalg.svd(J, compute_uv=False)


def is_singular(robot: Robot, q: Sequence[float], tol: float = 1e-6) -> bool:
    """True when σ_m / σ_max of the task Jacobian is below tol (its rank is below the task's dimension
    m; a task may have more rows than m, e.g. direction3d's three), or when n < m."""
    m = robot.task_dimension
    if robot.dof < m:
        return True
    s = singular_values(robot, q)
    return bool(s[0] == 0.0 or s[m - 1] / s[0] < tol)


def _rotation_angle(R: np.ndarray) -> float:
    """Angle of a rotation matrix: atan2(|vee(R − Rᵀ)| / 2, (tr R − 1) / 2), accurate near 0 and π."""
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return math.atan2(np.linalg.norm(v) / 2.0, (np.trace(R) - 1.0) / 2.0)


def _wrap(angle: float) -> float:
    """Angle wrapped into (−π, π]."""
    return math.pi - (math.pi - angle) % (2.0 * math.pi)


def pose_error(robot: Robot, q: Sequence[float], pose) -> tuple[float, float]:
    """(position error [m], orientation error [rad]) of T(q) against the target(s), for the task.

    Per constraint: the length of its position rows; the rotation angle of R_tᵀR for a rotation
    (transform6d, rotation3d), else the length of its rotation rows (the angle between two
    directions, to first order, or |Δψ|). The worst over the constraints.
    """
    targets = as_targets(robot, pose)
    steps = _walk(robot, _as_q(robot, q))
    position = rotation = 0.0
    for c in robot.task.constraints:
        R, p = _frame_of(robot, steps, c.link, c.local_point)
        T = targets[robot.task.target_of(c)]
        a, b = c.residual(R, p, T[:3, :3], T[:3, 3], NumberOps)
        position = max(position, float(np.linalg.norm(np.array(a, dtype=float))) if len(a) else 0.0)
        if c.kind in ("transform6d", "rotation3d", "translation_local_global6d"):
            rotation = max(rotation, _rotation_angle(T[:3, :3].T @ R))
        elif len(b):
            rotation = max(rotation, float(np.linalg.norm(np.array(b, dtype=float))))
    for r, _ in _coupling_rows(robot, q):  # a passive joint off its coupling [rad or m]
        rotation = max(rotation, abs(r))
    return position, rotation


def same_configuration(
    robot: Robot, a: Sequence[float], b: Sequence[float], tol: float = 1e-6, free: Sequence[int] = ()
) -> bool:
    """Every joint within tol, revolute joints compared modulo 2π; the joints in ``free`` (an
    infinite family's free joints, where a solver lists one member) are not compared."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    for i, j in enumerate(robot.joints):
        if j.revolute:
            d[i] = math.remainder(d[i], 2 * math.pi)
    d[list(free)] = 0.0
    return bool(np.abs(d).max() <= tol)


def random_configuration(robot: Robot, rng: np.random.Generator) -> np.ndarray:
    """A configuration drawn uniformly within `robot.limits_or_default()`, shape (n,)."""
    lo, hi = np.array(robot.limits_or_default(), dtype=float).reshape(-1, 2).T
    return robot.coupled(rng.uniform(lo, hi))  # passive joints follow their sources
