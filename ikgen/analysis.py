"""Structural analysis: how the joint axes of a chain relate, and what the counting rule says.

Axis i is the line through o_i (the joint point at q = 0) along h_i. Two axes are *parallel* when
|h_i × h_j| ≤ tol, *orthogonal* when |h_i · h_j| ≤ tol, and *intersecting* when they are not parallel
and the distance between the lines is at most tol (metres):

    dist = |(o_j − o_i) · (h_i × h_j)| / |h_i × h_j|

For parallel axes the distance is that of the two lines, |(o_j − o_i) × h_i|. A prismatic joint has a
direction but no line; only parallelism and orthogonality are reported for it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .model import Robot

DEFAULT_TOL = 1e-5


@dataclass(frozen=True)
class AxisRelation:
    i: int
    j: int
    angle: float  # radians between the directions, folded into [0, π/2]
    distance: float | None  # metres between the lines (None when a joint is prismatic)
    parallel: bool
    orthogonal: bool
    intersecting: bool

    def describe(self) -> str:
        words = []
        if self.parallel:
            words.append("parallel")
        if self.intersecting:
            words.append("intersecting")
        if self.orthogonal:
            words.append("orthogonal")
        return ", ".join(words) or "skew"


JOINT_COLUMNS = ("#", "name", "type", "axis h", "point o", "limits")


def joint_table(robot: Robot) -> list[tuple[str, ...]]:
    """One row a joint (JOINT_COLUMNS): its number, name, kind, axis h_i and point o_i at q = 0 (a
    slide has no point), and limits ("continuous" for none), as `analyze` and the report print them."""
    vec = lambda v: "(" + ", ".join(f"{x:.6g}" for x in v) + ")"  # noqa: E731
    rows = []
    for i, (j, h, o) in enumerate(zip(robot.joints, robot.H, robot.joint_points(), strict=True)):
        limits = "continuous" if j.limits is None else f"[{j.limits[0]:g}, {j.limits[1]:g}]"
        rows.append((str(i + 1), j.name, j.kind, vec(h), vec(o) if j.revolute else "-", limits))
    return rows


def line_distance(o1: np.ndarray, h1: np.ndarray, o2: np.ndarray, h2: np.ndarray) -> float:
    """Distance between the lines o1 + s·h1 and o2 + t·h2 (unit directions)."""
    n = np.cross(h1, h2)
    sin = np.linalg.norm(n)
    d = o2 - o1
    if sin < 1e-12:
        return float(np.linalg.norm(np.cross(d, h1)))
    return float(abs(d @ n) / sin)


def is_parallel(h1: np.ndarray, h2: np.ndarray, tol: float = DEFAULT_TOL) -> bool:
    return float(np.linalg.norm(np.cross(h1, h2))) <= tol


def lines_intersect(o1, h1, o2, h2, tol: float = DEFAULT_TOL) -> bool:
    """True when the two axis lines are not parallel and meet within tol."""
    return not is_parallel(h1, h2, tol) and line_distance(o1, h1, o2, h2) <= tol


def common_point(points: np.ndarray, dirs: np.ndarray) -> tuple[np.ndarray, float]:
    """The point closest to all lines o_k + t·h_k (least squares) and its largest distance to them.

    Minimises Σ |(I − h hᵀ)(x − o)|², i.e. solves Σ (I − h hᵀ) x = Σ (I − h hᵀ) o.
    """
    A = np.zeros((3, 3))
    b = np.zeros(3)
    for o, h in zip(points, dirs, strict=True):
        M = np.eye(3) - np.outer(h, h)
        A += M
        b += M @ o
    x = np.linalg.lstsq(A, b, rcond=None)[0]
    worst = max(
        float(np.linalg.norm((np.eye(3) - np.outer(h, h)) @ (x - o)))
        for o, h in zip(points, dirs, strict=True)
    )
    return x, worst


def axis_relations(robot: Robot, tol: float = DEFAULT_TOL) -> list[AxisRelation]:
    """Every pair of joints i < j with the measured angle and line distance."""
    O = robot.joint_points()
    out = []
    for i in range(robot.dof):
        for j in range(i + 1, robot.dof):
            hi, hj = robot.H[i], robot.H[j]
            cos = float(np.clip(abs(hi @ hj), 0.0, 1.0))
            angle = float(np.arccos(cos))
            both_revolute = robot.joints[i].revolute and robot.joints[j].revolute
            parallel = is_parallel(hi, hj, tol)
            dist = line_distance(O[i], hi, O[j], hj) if both_revolute else None
            out.append(
                AxisRelation(
                    i=i,
                    j=j,
                    angle=angle,
                    distance=dist,
                    parallel=parallel,
                    orthogonal=abs(float(hi @ hj)) <= tol,
                    intersecting=both_revolute and not parallel and dist is not None and dist <= tol,
                )
            )
    return out


def counting_rule(n: int, m: int, rank: int | None = None, causes: tuple[str, ...] | list[str] = ()) -> str:
    """The generic solution count from the number of joints n and task dimensions m, and (when given)
    the generic rank r of the task Jacobian: r < min(n, m) is a degenerate arm, whatever n is. The
    ``causes`` (the geometry behind the rank, or joints that move together) are appended."""
    why = "".join(f"; {c}" for c in causes)
    if rank is not None and rank < min(n, m):
        family = f", each reached by a {n - rank}-D family" if n > rank else ""
        return (
            f"n = {n} joints, generic Jacobian rank {rank} < m = {m}: the arm cannot reach a {m}-D set of "
            f"poses (they form a {rank}-D set{family}){why}"
        )
    if n < m:
        return f"n = {n} < m = {m}: over-constrained, no solutions in general{why}"
    if n == m:
        return f"n = m = {n}: finitely many solutions in general{why}"
    return f"n = {n} > m = {m}: redundant, self-motion manifold of dimension {n - m}{why}"


# --- generic rank and degenerate chains -------------------------------------------------------------
#
# The counting rule compares n with m, which presumes the task Jacobian J (m rows of the task's Newton
# rows, n columns) has full rank r = min(n, m) at a generic configuration. Some chains never do:
# two coaxial revolute joints (a Puma whose joint 2 is turned onto joint 1's axis) act only through
# q_i + q_j, so their columns are equal everywhere; a spherical shoulder with a spherical wrist whose
# centre is the tool point moves the tool point on a sphere (2-D) and turns it (3-D): r = 5 < 6. The
# generic rank is the largest rank of J over a few seeded random configurations (a singular pose
# only lowers it), counted by the SVD with a relative tolerance on rows scaled to the robot's size.

RANK_SAMPLES = 8
RANK_RTOL = 1e-9  # σ_k counts when σ_k > RANK_RTOL·σ_max (exactly dependent columns give about 1e-16)


def _targets_at(robot: Robot, q: np.ndarray) -> np.ndarray:
    """The task frames at q, with a look-at target moved out along its line of sight (at the frame's
    own point the direction to it is undefined)."""
    from . import kinematics as kin

    frames = kin.task_frames(robot, q)
    for c in robot.task.constraints:
        if c.kind == "lookat3d":
            T = frames[robot.task.target_of(c)]
            T[:3, 3] = T[:3, 3] + robot.length_scale() * (T[:3, :3] @ np.array(c.direction))
    return frames


def scaled_task_jacobians(robot: Robot, samples: int = RANK_SAMPLES, seed: int = 0) -> list[np.ndarray]:
    """The task Jacobian at seeded random configurations, rows in metres divided by the length scale
    and slide columns multiplied by it (so that every entry is dimensionless)."""
    from . import kinematics as kin

    rng = np.random.default_rng(seed)
    rows = robot.row_scale()
    cols = np.array([1.0 if j.revolute else robot.length_scale() for j in robot.joints])
    out = []
    for _ in range(samples):
        q = kin.random_configuration(robot, rng)
        J = kin.task_error(robot, q, _targets_at(robot, q))[1]
        out.append(rows[:, None] * J * cols[None, :])
    return out


def _rank(J: np.ndarray, rtol: float = RANK_RTOL) -> int:
    s = np.linalg.svd(J, compute_uv=False)
    if not s.size or s[0] == 0.0:
        return 0
    return int((s > rtol * s[0]).sum())


def generic_rank(robot: Robot, samples: int = RANK_SAMPLES, seed: int = 0, rtol: float = RANK_RTOL) -> int:
    """The rank of the task Jacobian at a generic configuration: the largest over seeded samples."""
    return max(_rank(J, rtol) for J in scaled_task_jacobians(robot, samples, seed))


@dataclass(frozen=True)
class Merge:
    """Joint ``drop`` moves only together with joint ``keep`` (q_keep + sign·q_drop is all the task
    sees), or (``keep`` None) not at all as far as the task is concerned."""

    drop: int
    keep: int | None
    sign: float
    why: str  # "coaxial", "parallel slides", "idle"

    def describe(self) -> str:
        if self.keep is None:
            return f"joint {self.drop + 1} does not move what the task constrains"
        what = "are coaxial" if self.why == "coaxial" else "slide along parallel directions"
        return f"joints {self.keep + 1} and {self.drop + 1} {what} and move together"


def _commutes(robot: Robot, k: int, h: np.ndarray, revolute: bool, tol: float) -> bool:
    """Joint k between a pair along h leaves the pair's action a sum: a slide along h between two
    coaxial revolute joints, a slide or a revolute axis ∥ h between two parallel slides."""
    jk = robot.joints[k]
    if revolute:
        return not jk.revolute and is_parallel(robot.H[k], h, tol)
    return not jk.revolute or is_parallel(robot.H[k], h, tol)


def joint_merges(robot: Robot, tol: float = DEFAULT_TOL, idle: bool = True) -> list[Merge]:
    """Joints that act only through a sum with an earlier one (coaxial revolute joints, parallel slides,
    with nothing between them that changes the line or direction), and (``idle``) joints whose task
    Jacobian column vanishes at every sample. Only for serial chains without passive joints."""
    if not robot.serial or robot.couplings:
        return []
    O = robot.joint_points()
    merges: list[Merge] = []
    dropped: set[int] = set()
    for j in range(robot.dof):
        for i in range(j - 1, -1, -1):
            if i in dropped:
                continue
            ji, jj = robot.joints[i], robot.joints[j]
            if ji.kind != jj.kind or not is_parallel(robot.H[i], robot.H[j], tol):
                continue
            if ji.revolute and line_distance(O[i], robot.H[i], O[j], robot.H[j]) > tol:
                continue
            between = [k for k in range(i + 1, j) if k not in dropped]
            if all(_commutes(robot, k, robot.H[i], ji.revolute, tol) for k in between):
                sign = 1.0 if robot.H[i] @ robot.H[j] > 0 else -1.0
                merges.append(Merge(j, i, sign, "coaxial" if ji.revolute else "parallel slides"))
                dropped.add(j)
                break
    if idle:
        Js = scaled_task_jacobians(robot)
        biggest = max(float(np.abs(J).max()) for J in Js) or 1.0
        for k in range(robot.dof):
            if k not in dropped and all(np.abs(J[:, k]).max() <= 1e-12 * biggest for J in Js):
                merges.append(Merge(k, None, 0.0, "idle"))
                dropped.add(k)
    return sorted(merges, key=lambda m: m.drop)


def meeting_groups(robot: Robot, tol: float = DEFAULT_TOL) -> list[list[int]]:
    """Maximal runs of three or more consecutive revolute axes through one point (spherical groups)."""
    O = robot.joint_points()
    out: list[list[int]] = []
    i = 0
    while i < robot.dof:
        j = i
        while (
            j + 1 < robot.dof
            and all(robot.joints[k].revolute for k in range(i, j + 2))
            and common_point(O[i : j + 2], robot.H[i : j + 2])[1] <= tol
            and all(not is_parallel(robot.H[k], robot.H[k + 1], tol) for k in range(i, j + 1))
        ):
            j += 1
        if j - i + 1 >= 3:
            out.append(list(range(i, j + 1)))
            i = j + 1
        else:
            i += 1
    return out


@dataclass(frozen=True)
class Degeneracy:
    """The generic rank of the task Jacobian against n and m, and what explains a shortfall."""

    n: int
    m: int
    rank: int
    merges: tuple[Merge, ...]
    causes: tuple[str, ...]  # the geometry behind a rank below min(n, m), in words

    @property
    def degenerate(self) -> bool:
        """The reachable set is lower-dimensional than the task: r < m (n ≥ m) or r < n."""
        return self.rank < min(self.n, self.m)

    @property
    def free(self) -> list[int]:
        """The joints held at their free values when the merged chain is solved (0-based)."""
        return [mg.drop for mg in self.merges]

    def describe(self) -> str:
        return counting_rule(self.n, self.m, self.rank, self.causes)


def degeneracy(robot: Robot, tol: float = DEFAULT_TOL) -> Degeneracy:
    """The generic rank r and the merges; causes name coaxial pairs, parallel slides, idle joints and
    spherical groups (axes through one point, through the tool point when the tool sits there)."""
    n, m = robot.dof, robot.task_dimension
    r = generic_rank(robot)
    merges = tuple(joint_merges(robot, tol))
    causes = [mg.describe() for mg in merges]
    if min(n, m) - r > len(merges):  # more than the merged joints explain: look for meeting axes
        tool = robot.tool_point()
        for g in meeting_groups(robot, tol):
            c, _ = common_point(robot.joint_points()[g], robot.H[g])
            names = ", ".join(str(k + 1) for k in g)
            if np.linalg.norm(c - tool) <= tol and g[-1] == robot.dof - 1 and robot.serial:
                causes.append(f"axes {names} meet at the tool point: they only turn the tool")
            else:
                causes.append(f"axes {names} meet in one point")
    return Degeneracy(n, m, r, merges, tuple(causes))


def without_joints(robot: Robot, merges: list[Merge] | tuple[Merge, ...]) -> tuple[Robot, list[int]]:
    """The serial robot with every merged joint removed (held at 0: T(q) = T′(q′) with
    q′_keep = q_keep + sign·q_drop), and the full index of each remaining joint.

    In product-of-exponentials form a joint at 0 is the identity, so its offsets join:
    P′ = P with P[j] + P[j + 1] for the removed joint j. The keeper's limits shift by sign·v (v the
    dropped joint's value when it is held), which the caller applies; here they are left as given.
    """
    from dataclasses import replace

    drop = sorted(mg.drop for mg in merges)
    P = [np.array(p, dtype=float) for p in robot.P]
    for j in reversed(drop):
        P[j + 1] = P[j] + P[j + 1]
        del P[j]
    kept = [k for k in range(robot.dof) if k not in drop]
    frames = None if robot.link_frames is None else robot.link_frames[kept]
    reduced = replace(
        robot,
        H=robot.H[kept],
        P=np.array(P),
        joints=tuple(robot.joints[k] for k in kept),
        link_frames=frames,
        parents=None,
    )
    return reduced, kept
