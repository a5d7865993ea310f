"""Numeric and symbolic forward kinematics of a `Robot` in product-of-exponentials form.

Conventions follow Modern Robotics (Lynch & Park): all axes and offsets are in the base frame at
q = 0, and the pose is built left to right as

    T(q) = Trans(P0) · J1(q1) · Trans(P1) · … · Jn(qn) · Trans(Pn) · Rot(R_tool),

with Ji = Rot(H_i, q_i) for a revolute joint and Ji = Trans(H_i q_i) for a prismatic one. Walking
the product keeps a running rotation R and position p: a revolute joint updates R ← R·Rot(H_i, q_i),
a prismatic one p ← p + R·H_i q_i, and every offset p ← p + R·P_i.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import sympy as sp

from ikgen.model import Robot
from ikgen.tasks import TOOL, NumberOps


def skew(v: Sequence[float]) -> np.ndarray:
    """The cross-product matrix [v]× with [v]× w = v × w."""
    x, y, z = (float(c) for c in v)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def rot(axis: Sequence[float], angle: float) -> np.ndarray:
    """Rodrigues: R = I + sinθ [k]× + (1 − cosθ) [k]×², with k = axis / |axis|."""
    k = np.asarray(axis, dtype=float)
    K = skew(k / np.linalg.norm(k))
    return np.eye(3) + math.sin(angle) * K + (1.0 - math.cos(angle)) * (K @ K)


def rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    """URDF roll-pitch-yaw: R = Rz(y) · Ry(p) · Rx(r)."""
    return rot((0, 0, 1), y) @ rot((0, 1, 0), p) @ rot((1, 0, 0), r)


def _as_q(robot: Robot, q: Sequence[float]) -> np.ndarray:
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.shape != (robot.dof,):
        raise ValueError(f"{robot.name}: expected {robot.dof} joint values, got {q.size}")
    return q


def _walk(
    robot: Robot, q: np.ndarray
) -> tuple[list[np.ndarray], list[np.ndarray], list[np.ndarray], list[np.ndarray]]:
    """Per joint at q: axis ω_i, point o_i on it, and the frame after it (rotation R_i, origin).

    ω_i = R_parent·H_i and o_i = origin_parent + R_parent·P[i], where R_parent is the product of the
    rotations of the joints before i (its parent's chain); a prismatic joint moves the origin on by
    ω_i·q_i, a revolute one turns R_i = R_parent·Rot(H_i, q_i).
    """
    axes, points, rotations, origins = [], [], [], []
    for i, joint in enumerate(robot.joints):
        k = robot.parent(i)
        R, p = (rotations[k], origins[k]) if k >= 0 else (np.eye(3), np.zeros(3))
        w, o = R @ robot.H[i], p + R @ robot.P[i]
        axes.append(w)
        points.append(o)
        rotations.append(R @ rot(robot.H[i], q[i]) if joint.revolute else R)
        origins.append(o if joint.revolute else o + w * q[i])
    return axes, points, rotations, origins


def _frame_of(robot: Robot, walk, link: int, local_point=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """(R, p) of a link's frame moved to a local point: the tool (R_n·R_tool, o_n + R_n·P[n]) or
    joint k's frame (R_k·R_link,k, its origin on the joint's axis), then p += R·l."""
    _, _, rotations, origins = walk
    if link == TOOL:
        R = rotations[-1] @ robot.R_tool
        p = origins[-1] + rotations[-1] @ robot.P[-1]
    else:
        R, p = rotations[link] @ robot.link_rotation(link), origins[link]
    return R, p + R @ np.asarray(local_point, dtype=float)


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
    walk = _walk(robot, _as_q(robot, q))
    return np.array([_pose(*_frame_of(robot, walk, link, l)) for link, l in robot.task.targets])


def as_targets(robot: Robot, pose) -> np.ndarray:
    """A target (4×4) or the task's k targets ((k, 4, 4)) as an array (k, 4, 4)."""
    T = np.asarray(pose, dtype=float)
    k = len(robot.task.targets)
    T = T.reshape(-1, 4, 4)
    if T.shape[0] != k:
        raise ValueError(f"{robot.name}: expected {k} target pose{'s' if k > 1 else ''}, got {T.shape[0]}")
    return T


def fk_batch(robot: Robot, Q: np.ndarray) -> np.ndarray:
    """T(q) for every row of Q (N, n) -> (N, 4, 4); the same walk, vectorised over the N poses.

    Batched Rodrigues: R_i(q) = I + sin q [H_i]× + (1 − cos q) [H_i]×² for the whole column q.
    """
    Q = np.atleast_2d(np.asarray(Q, dtype=float))
    if Q.shape[1] != robot.dof:
        raise ValueError(f"{robot.name}: expected {robot.dof} joint values per row, got {Q.shape[1]}")
    if not robot.serial:
        return np.array([fk(robot, q) for q in Q])
    N = Q.shape[0]
    R = np.broadcast_to(np.eye(3), (N, 3, 3)).copy()
    p = np.broadcast_to(robot.P[0].astype(float), (N, 3)).copy()
    for i, joint in enumerate(robot.joints):
        qi = Q[:, i]
        if joint.revolute:
            K = skew(robot.H[i])
            Ri = np.eye(3) + np.sin(qi)[:, None, None] * K + (1.0 - np.cos(qi))[:, None, None] * (K @ K)
            R = R @ Ri
        else:
            p = p + (R @ robot.H[i]) * qi[:, None]
        p = p + R @ robot.P[i + 1]
    T = np.broadcast_to(np.eye(4), (N, 4, 4)).copy()
    T[:, :3, :3] = R @ robot.R_tool
    T[:, :3, 3] = p
    return T


def joint_symbols(robot: Robot) -> tuple[sp.Symbol, ...]:
    """The default joint symbols q1 … qn (real) used by `fk_symbolic`."""
    return tuple(sp.symbols(f"q1:{robot.dof + 1}", real=True))


def _sym(x: float) -> sp.Expr:
    """A sympy number for x: an Integer when x is a whole number (keeps 0 and ±1 exact), else a Float."""
    x = float(x)
    return sp.Integer(int(x)) if x.is_integer() else sp.Float(x)


def _sym_matrix(a: np.ndarray) -> sp.Matrix:
    return sp.Matrix(a.shape[0], a.shape[1] if a.ndim == 2 else 1, [_sym(x) for x in a.reshape(-1)])


def fk_symbolic(robot: Robot, q_symbols: Sequence[sp.Symbol] | None = None) -> sp.Matrix:
    """T(q) as a 4×4 sympy Matrix in sin/cos of the joint symbols (not simplified).

    Symbolic Rodrigues for revolute joints: Rot(k, q) = I + sin q [k]× + (1 − cos q) [k]×².
    Numbers become sympy Floats (whole numbers such as 0 and ±1 become Integers).
    """
    qs = tuple(q_symbols) if q_symbols is not None else joint_symbols(robot)
    if len(qs) != robot.dof:
        raise ValueError(f"{robot.name}: expected {robot.dof} joint symbols, got {len(qs)}")
    R, p = sp.eye(3), _sym_matrix(robot.P[0])
    for i, joint in enumerate(robot.joints):
        h = _sym_matrix(robot.H[i])
        if joint.revolute:
            K = _sym_matrix(skew(robot.H[i]))
            R = R * (sp.eye(3) + sp.sin(qs[i]) * K + (1 - sp.cos(qs[i])) * (K * K))
        else:
            p = p + R * h * qs[i]
        p = p + R * _sym_matrix(robot.P[i + 1])
    T = sp.eye(4)
    T[:3, :3] = R * _sym_matrix(robot.R_tool)
    T[:3, 3] = p
    return T


def frame_jacobian(
    robot: Robot, q: Sequence[float], link: int = TOOL, local_point=(0.0, 0.0, 0.0)
) -> np.ndarray:
    """Geometric Jacobian (6, n) of a link frame at a local point, base frame, rows [v; ω].

    Column of a joint that moves the link: revolute [ω_i × (p − o_i); ω_i], prismatic [ω_i; 0], where
    ω_i is the joint axis and o_i a point on it at configuration q; other joints' columns are zero.
    """
    walk = _walk(robot, _as_q(robot, q))
    axes, points = walk[0], walk[1]
    _, p = _frame_of(robot, walk, link, local_point)
    J = np.zeros((6, robot.dof))
    for i in robot.ancestors(link):
        if robot.joints[i].revolute:
            J[:3, i] = np.cross(axes[i], p - points[i])
            J[3:, i] = axes[i]
        else:
            J[:3, i] = axes[i]
    return J


def jacobian(robot: Robot, q: Sequence[float]) -> np.ndarray:
    """Geometric Jacobian (6, n) of the tool frame (see `frame_jacobian`)."""
    return frame_jacobian(robot, q)


def task_error(robot: Robot, q: Sequence[float], pose) -> tuple[np.ndarray, np.ndarray]:
    """(e, J): the task's Newton rows e = target − current, stacked over its constraints, and
    J_task = A_v·J_v + A_ω·J_ω (`ikgen.tasks`), so that J·Δq ≈ e."""
    targets = as_targets(robot, pose)
    walk = _walk(robot, _as_q(robot, q))
    rows, jac = [], []
    for c, (R, p, J) in zip(robot.task.constraints, _constraint_frames(robot, q, walk), strict=True):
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


def _constraint_frames(robot: Robot, q, walk):
    for c in robot.task.constraints:
        R, p = _frame_of(robot, walk, c.link, c.local_point)
        yield R, p, frame_jacobian(robot, q, c.link, c.local_point)


def task_residual(robot: Robot, q: Sequence[float], pose) -> tuple[np.ndarray, np.ndarray]:
    """(position rows [m], rotation rows) of the task's constraints at q against its targets."""
    targets = as_targets(robot, pose)
    walk = _walk(robot, _as_q(robot, q))
    pos, rot_rows = [], []
    for c in robot.task.constraints:
        R, p = _frame_of(robot, walk, c.link, c.local_point)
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
    walk = _walk(robot, _as_q(robot, q))
    position = rotation = 0.0
    for c in robot.task.constraints:
        R, p = _frame_of(robot, walk, c.link, c.local_point)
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
