"""The general 6R: any six revolute joints with a full-pose task, by Raghavan and Roth's eliminant.

Let R_f = R·R_toolᵀ and G the flange motion, G·x = R_f·(x − t₀) + p, so E1·…·E6 = G. Leave out a
joint j; a point o_j on its axis and its direction h_j do not move with it, which gives a
three-joint side (outer, middle, inner) equal to a two-joint side with the pose:

* joint 2 left out:  E5⁻¹·E4⁻¹·E3⁻¹·o2 − o5 = E6·G⁻¹·E1·o2 − o5   (joints 6 and 1 with the pose
  between them: a generic two-joint side on every arm, tried first);
* joint 6 left out:  E3·E4·E5·o6 − o3 = E2⁻¹·E1⁻¹·G·o6 − o3   (and R3·R4·R5·h6 = R2ᵀ·R1ᵀ·R_f·h6);
* joint 3 left out:  E6⁻¹·E5⁻¹·E4⁻¹·o3 − o6 = G⁻¹·E1·E2·o3 − o6   (and R6ᵀ·R5ᵀ·R4ᵀ·h3 = R_fᵀ·R1·R2·h3).

1. The fourteen loop equations of each side (``subproblems.loop_equations``):
   A(θo)·m(θm, θi) − c = B·m(θa, θb), A numbers, B and c from the pose.
2. The runtime eliminates θa, θb (the left null space of B) and θm, θi (a 12 × 12 matrix quadratic
   in tan(θo/2)), divides out its eight spurious roots tan(θo/2) = ±i (with the basis of
   ``spurious_basis``): θo at the real eigenvalues of a 16 × 16 matrix, θm and θi from the null
   vector (``general_6r`` in templates/*/runtime). Up to 16 real solutions; 24 slots.
3. Joint 2 left out: |E1·o2 − G·o6| = |E5⁻¹·E4⁻¹·E3⁻¹·o2 − o6| gives θ1 (SP3), then θ6 and θ2 by SP1.
   Otherwise joints 1 and 2 bring the point carried by the three found joints to its target: θ2 by
   projection on axis 1 (SP4; by distance, SP3, where axes 1 and 2 are parallel), θ1 by SP1, and the
   joint left out by SP1 on the rotation that remains.

Which joint to leave out (and whether to read the chain from the tool) is chosen at generation time:
each split is tried on sampled configurations of the robot through the same runtime, and the first
that is regular with simple roots and gives back all of them is kept (else the best, if it is good
enough). Degenerate geometry (parallel or meeting axes, zero offsets) makes B rank-deficient (its rank
is measured, and the extra equations are mixed down to twelve), M(x) singular for every x, or the
solutions pair up on one value of the outer joint: such a split is passed over.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import sympy as sp

from ..analysis import is_parallel
from ..codegen.runtime import python_runtime
from ..model import Robot
from ..plan import PlanBuilder, Roots, equation, is_finite
from ..subproblems import loop_equations as loop
from ..subproblems.rotation import axis_matrix, constant, rot
from ..subproblems.sp1 import sp1_rotate_onto
from ..subproblems.sp3 import sp3_distance
from ..subproblems.sp4 import sp4_projection
from .base import Decomposition, Family, NoDecomposition, PoseSymbols, undo_chain_rotation
from .chain import vec
from .reversal import reversed_decomposition, reversed_robot
from .wrists import perpendicular

SAMPLES = 12  # configurations a split is tried on at generation time
SPURIOUS = 4  # null vectors of the eliminant at xo = i: det M(x) has the factor (1 + x²)⁴
# the largest condition number of the basis T the runtime divides the spurious roots out with: a pair
# a ± i·b with |b| ≪ |a| (an arm near one whose null vectors are real) makes two columns of the reduced
# pencil nearly dependent, and its roots lose about cond(T)²·1e-17 (1e-7 at 6e4, from 1e-14; a
# helper's review); past this the runtime solves the 24 × 24 problem, as accurate as ever
SPURIOUS_CONDITION = 100.0
RECOVERY = 0.9  # the least share of them a split must give back
ROOT_SLOTS = 24


@dataclass(frozen=True)
class Split:
    """Where the loop is cut: the joint left out, the three-joint side (outer, middle, inner) with the
    sign of their turn (−1: inverse rotations), and the two joints placed by the completion."""

    left_out: int
    outer: int
    middle: int
    inner: int
    sign: float
    name: str


TIP = Split(5, 2, 3, 4, 1.0, "joint 6 left out: joints 3, 4, 5 against 1, 2")
MIDDLE = Split(2, 5, 4, 3, -1.0, "joint 3 left out: joints 6, 5, 4 against 1, 2")
ACROSS = Split(1, 4, 3, 2, -1.0, "joint 2 left out: joints 5, 4, 3 against 6, 1 across the pose")
SPLITS = (ACROSS, TIP, MIDDLE)  # the first: the two-joint side is generic (the pose lies between)


@dataclass(frozen=True)
class General6R:
    """The split chosen, the runtime's table (rank of B, A, the basis of the spurious roots, the mixing
    weights), the pose terms B and c over ``placeholders`` (named from the pose by ``derive``), and the
    share of samples recovered."""

    robot: Robot
    split: Split
    table: tuple[float, ...]
    terms: tuple[sp.Basic, ...]  # B row-major (14 × 8), then c (14), over the placeholders
    placeholders: tuple[sp.Symbol, ...]  # the pose's numbers the terms read ...
    stage: tuple[sp.Basic, ...]  # ... each a polynomial in the base symbols
    base: tuple[sp.Symbol, ...]  # x, l (joint 6 left out) or e, R_f (see _base_terms)
    rank: int
    recovered: float
    regular: float  # the share of them whose pencil is regular as it stands (no nudge needed)

    @property
    def eigenproblem(self) -> int:
        """The size of the runtime's eigenproblem: 16 with the spurious roots divided out, else 24."""
        basis = runtime_module()._G6R_BASIS
        return 24 - 2 * int(self.table[basis] + self.table[basis + 1])

    @property
    def score(self) -> float:
        """How well the split serves the arm: a split must be regular and give back configurations."""
        return min(self.recovered, self.regular)


def _placeholder_vector(stem: str) -> sp.Matrix:
    return sp.Matrix([sp.Symbol(f"{stem}_{a}", real=True) for a in "xyz"])


def _flange_symbols() -> sp.Matrix:
    return sp.Matrix(3, 3, [sp.Symbol(f"Rf_{i}{j}", real=True) for i in range(3) for j in range(3)])


def _symbolic_start(x: sp.Matrix, b: sp.Matrix) -> list[sp.Basic]:
    """The fourteen invariants of a symbolic point and direction."""
    xx, xb = x.dot(x), x.dot(b)
    return [*x, *b, xx, xb, *x.cross(b), *(xx * b - 2 * xb * x)]


def _sides(robot: Robot, split: Split):
    """(A, the two-joint terms over the named pose numbers, the names, their values over the base
    symbols, the base symbols)."""
    H, O = robot.H, robot.joint_points()
    e, Rf = _placeholder_vector("e"), _flange_symbols()
    if split is TIP:
        # E3·E4·E5·o6 − o3 = R3(R4(R5(o6 − o5) + o5 − o4) + o4 − o3)
        three = loop.starting_invariants(O[5] - O[4], H[5])
        steps = [(4, O[4] - O[3]), (3, O[3] - O[2]), (2, None)]
        # E2⁻¹·E1⁻¹·G·o6 − o3 = R2ᵀ(R1ᵀ(x) + o1 − o2) + o2 − o3 from the invariants of x = G·o6 − o1, l
        x, b = _placeholder_vector("x"), _placeholder_vector("l")
        names = [sp.Symbol(f"I{k}", real=True) for k in range(14)]
        values, base = _symbolic_start(x, b), (*x, *b)
        two = loop.shift(loop.turn(loop.named_start(14), H[0], -1.0), O[0] - O[1])
        two = loop.shift(loop.turn(two, H[1], -1.0), O[1] - O[2])
    elif split is ACROSS:
        # E5⁻¹·E4⁻¹·E3⁻¹·o2 − o5 = R5ᵀ(R4ᵀ(R3ᵀ(o2 − o3) + o3 − o4) + o4 − o5)
        three = loop.starting_invariants(O[1] - O[2], H[1])
        steps = [(2, O[2] - O[3]), (3, O[3] - O[4]), (4, None)]
        # E6·G⁻¹·E1·o2 − o5 = R6(R_fᵀ(R1(o2 − o1) + o1 − p) + t₀ − o6) + o6 − o5, e = o1 − p
        two = loop.turn(loop.starting_invariants(O[1] - O[0], H[1]), H[0])
        two, names, values = loop.pose_stage(two, loop.rotation_map(Rf.T) * loop.shift_map(e))
        two = loop.shift(loop.turn(loop.shift(two, robot.tool_point() - O[5]), H[5]), O[5] - O[4])
        base = (*e, *Rf)
    else:
        # E6⁻¹·E5⁻¹·E4⁻¹·o3 − o6 = R6ᵀ(R5ᵀ(R4ᵀ(o3 − o4) + o4 − o5) + o5 − o6)
        three = loop.starting_invariants(O[2] - O[3], H[2])
        steps = [(3, O[3] - O[4]), (4, O[4] - O[5]), (5, None)]
        # G⁻¹·E1·E2·o3 − o6 = R_fᵀ(R1(R2(o3 − o2) + o2 − o1) + e), e = o1 − G·o6
        two = loop.shift(loop.turn(loop.starting_invariants(O[2] - O[1], H[2]), H[1]), O[1] - O[0])
        two, names, values = loop.pose_stage(
            loop.turn(two, H[0]), loop.rotation_map(Rf.T) * loop.shift_map(e)
        )
        base = (*e, *Rf)
    for joint, d in steps:
        three = loop.turn(three, H[joint], split.sign)
        if d is not None:
            three = loop.shift(three, d)
    B, c = loop.two_joint_terms(two, names)
    return loop.three_joint_table(three), [x for row in B for x in row] + c, tuple(names), tuple(values), base


def _base_terms(robot: Robot, split: Split, flange: sp.Matrix, w: sp.Matrix, p: sp.Matrix) -> list[sp.Basic]:
    """The base symbols' expressions, from R_f, w = G·o6 and p: x = w − o1 and l = R_f·h6 (joint 6 left
    out), else e (o1 − p across the pose, o1 − w) and R_f. ``derive`` names them; the trial of a split
    evaluates them."""
    H, O = robot.H, robot.joint_points()
    if split is TIP:
        return [*(w - vec(O[0])), *(flange * vec(H[5]))]
    return [*(vec(O[0]) - (p if split is ACROSS else w)), *flange]


def _pose_parts(robot: Robot, pose: PoseSymbols) -> tuple[sp.Matrix, sp.Matrix]:
    """R_f = R·R_toolᵀ and w = G·o6 = p + R_f·(o6 − t₀)."""
    flange = sp.expand(pose.R * sp.Matrix(3, 3, [constant(v) for v in robot.R_tool.T.flat]))
    return flange, sp.expand(pose.p + flange * vec(robot.joint_points()[5] - robot.tool_point()))


def base_function(robot: Robot, split: Split):
    """(R, p) -> the base symbols' values at that pose (``_base_terms`` evaluated)."""
    pose = PoseSymbols.make()
    flange, w = _pose_parts(robot, pose)
    f = sp.lambdify(pose.all, _base_terms(robot, split, flange, w, pose.p), "math")
    return lambda R, p: [
        float(v) for v in f(*np.asarray(R, dtype=float).ravel(), *np.asarray(p, dtype=float))
    ]


def runtime_module():
    """The Python runtime's root finder, the code the generated solvers carry."""
    return python_runtime("general_6r.py")


def _poe_pose(robot: Robot, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    from ..kinematics import fk

    T = fk(robot, q)
    return T[:3, :3], T[:3, 3]


def pose_terms(placeholders, terms, stage, base):
    """A function from the base symbols' values to the runtime's pose terms (B, then c)."""
    staged = sp.lambdify(base, list(stage), "math")
    final = sp.lambdify(placeholders, list(terms), "math")
    return lambda values: [float(v) for v in final(*staged(*values))]


def _pencil_at(M, x: float) -> list[list[float]]:
    """M0 + x·M1 + x²·M2."""
    M0, M1, M2 = M
    return [
        [a + x * (b + x * c) for a, b, c in zip(*rows, strict=True)] for rows in zip(M0, M1, M2, strict=True)
    ]


def spurious_basis(A: np.ndarray) -> tuple[int, int, np.ndarray]:
    """(r, p, T) for the runtime's step 3: the null vectors at xo = i of all fourteen equations A and of
    them times xm, which every pose's M(i) shares (the pose drops out at xo = ±i). r of them are real
    (M1·n = 0, M0·n = M2·n), p pairs a ± i·b (each turned by a phase that makes a ⟂ b); T is
    [the real ones | the a's | the b's | an orthonormal complement], 12 × 12. (0, 0, I) where A has
    not four of them or they make a basis worse conditioned than SPURIOUS_CONDITION: the runtime then
    solves the whole 24 × 24 problem."""
    F0, F1, F2 = (np.array(F) for F in runtime_module()._g6r_stacked(A.reshape(14, 27).tolist()))
    S = F0 + 1j * F1 - F2
    _, s, Vh = np.linalg.svd(S)
    null = Vh[np.sum(s > 1e-9 * s[0]) :].conj().T
    _, s_real, Vh_real = np.linalg.svd(np.vstack([S.real, S.imag]))
    real = Vh_real[np.sum(s_real > 1e-9 * s_real[0]) :].T
    if null.shape[1] != SPURIOUS or real.shape[1] > SPURIOUS:
        return 0, 0, np.eye(12)
    U, _, _ = np.linalg.svd(null - real @ (real.T @ null))  # the complex ones, apart from the real
    pairs = U[:, : SPURIOUS - real.shape[1]]
    a, b = pairs.real, pairs.imag
    phase = 0.5 * np.arctan2(-2.0 * np.sum(a * b, axis=0), np.sum(a * a - b * b, axis=0))
    turned = pairs * np.exp(1j * phase)
    L = np.hstack([real, turned.real, turned.imag])
    Q = np.linalg.qr(L, mode="complete")[0]
    T = np.hstack([L, Q[:, L.shape[1] :]])
    if not np.linalg.cond(T) <= SPURIOUS_CONDITION:
        return 0, 0, np.eye(12)
    return real.shape[1], pairs.shape[1], T


def _invertible(M, x: float) -> bool:
    return runtime_module()._g6r_lu(_pencil_at(M, x))[2] > 1e-10


def _try_split(robot: Robot, split: Split, rng: np.random.Generator) -> General6R:
    A, terms, placeholders, stage, base = _sides(robot, split)
    evaluate = pose_terms(placeholders, terms, stage, base)
    configs = rng.uniform(-math.pi, math.pi, size=(SAMPLES, 6))
    base_of = base_function(robot, split)
    values = [evaluate(base_of(*_poe_pose(robot, q))) for q in configs]
    B = [np.array(v[:112]).reshape(14, 8) for v in values]
    rank = max(
        int(np.sum(s > 1e-9 * s[0])) if s[0] > 0 else 0
        for s in (np.linalg.svd(b, compute_uv=False) for b in B)
    )
    rows = 2 * (14 - rank)
    weights = np.zeros(0)
    if rows > 12:  # more equations than the twelve the pencil needs: fixed orthonormal mixtures of them
        weights = np.linalg.qr(np.random.default_rng(6).normal(size=(rows, 12)))[0].T
    r, p, T = spurious_basis(A)
    basis = (float(r), float(p), *T.ravel().tolist())
    table = (float(rank), *A.ravel().tolist(), *basis, *weights.ravel().tolist())
    runtime = runtime_module()
    found = regular = 0
    for q, v in zip(configs, values, strict=True):
        # regular: M(x) invertible away from the roots, and the true root simple (a one-dimensional null
        # space): an arm whose solutions pair up on one value of the outer joint is better served by
        # another split
        M = runtime._g6r_pencil(table, runtime._g6r_equations(table, v))
        regular += (
            _invertible(M, runtime._G6R_SHIFTS[0])
            and len(runtime._g6r_null_space(_pencil_at(M, math.tan(q[split.outer] / 2.0)))) == 1
        )
        roots = runtime._general_6r_roots(table, v)
        want = (q[split.outer], q[split.middle], q[split.inner])
        for k in range(ROOT_SLOTS):
            got = (roots[k], roots[ROOT_SLOTS + k], roots[2 * ROOT_SLOTS + k])
            if all(
                math.isfinite(g) and abs(math.remainder(g - w, 2 * math.pi)) < 1e-6
                for g, w in zip(got, want, strict=True)
            ):
                found += 1
                break
    return General6R(
        robot, split, table, tuple(terms), placeholders, stage, base, rank, found / SAMPLES, regular / SAMPLES
    )


def _slid(robot: Robot, split: Split) -> Robot:
    """The same robot with the point on the left-out axis slid along it, off the axis of joint 1 (the
    completion measures its distance from there): FK unchanged, P[j] and P[j + 1] moved."""
    j = split.left_out
    O = robot.joint_points().copy()
    L = robot.length_scale()

    def off_axis_1(x: np.ndarray) -> float:
        r = x - O[0]
        return float(np.linalg.norm(r - (r @ robot.H[0]) * robot.H[0]))

    O[j] = max((O[j] + t * L * robot.H[j] for t in (0.0, 0.5, -0.5)), key=lambda x: off_axis_1(x) > 0.1 * L)
    P = np.vstack([O[:1], np.diff(O, axis=0), (robot.tool_point() - O[-1])[None, :]])
    return replace(robot, P=P)


def match(robot: Robot, tol: float) -> General6R:
    """Six revolute joints in a serial chain: the split that gives back the most sampled configurations
    (refused below ``RECOVERY``)."""
    if robot.dof != 6 or not all(j.revolute for j in robot.joints) or not robot.serial:
        raise NoDecomposition("general 6R: needs six revolute joints in a serial chain")
    tried = []
    for split in SPLITS:
        tried.append(_try_split(_slid(robot, split), split, np.random.default_rng(11)))
        if tried[-1].score == 1.0:
            break
    best = max(tried, key=lambda m: m.score)
    if best.score < RECOVERY:
        raise NoDecomposition(
            f"general 6R: the eliminant is degenerate here (at best {best.recovered:.0%} of sampled "
            f"configurations recovered and {best.regular:.0%} regular, {best.split.name})"
        )
    return best


def _place_by_two(plan: PlanBuilder, robot: Robot, q: list[sp.Symbol], x: sp.Matrix, y: sp.Matrix) -> None:
    """Joints 1 and 2 carry the point x (at q = 0 of joints 1, 2) to y: E1·E2·x = y."""
    H, O = robot.H, robot.joint_points()
    L = robot.length_scale()
    lever = plan.let_vector("x2", sp.expand(x - vec(O[1])))
    d = plan.let_vector("d1", sp.expand(y - vec(O[0])))
    if is_parallel(H[0], H[1], 1e-9):
        # |E2·x − o1| = |y − o1|: q2 by distance (SP3)
        sp3_distance(
            plan, q[1], H[1], lever, vec(O[0] - O[1]), d.dot(d), what="joint 2 by distance", scale=L**2
        )
    else:
        # h1·(E2·x − o1) = h1·(y − o1): q2 by projection on axis 1 (SP4)
        h1 = axis_matrix(H[0])
        sp4_projection(
            plan,
            q[1],
            H[0],
            H[1],
            lever,
            h1.dot(d) - h1.dot(vec(O[1] - O[0])),
            what="joint 2: axis 1 keeps the component along it",
            scale=L,
        )
    carried = sp.expand(rot(H[1], q[1]) * lever + vec(O[1] - O[0]))
    sp1_rotate_onto(
        plan, q[0], H[0], carried, d, what="joint 1 turns the carried point onto its target", scale=L
    )


def _carried(plan: PlanBuilder, robot: Robot, q: list[sp.Symbol], joints, point, sign: float) -> sp.Matrix:
    """E_a^±·E_b^±·…·point − o_a (joints listed outermost first), one rotation and one named vector a
    step, so no entry multiplies out into a long sum."""
    H, O = robot.H, robot.joint_points()
    x = vec(point - O[joints[-1]])
    for k, joint in enumerate(reversed(joints)):
        x = rot(H[joint], sign * q[joint]) * x
        outer = joints[-2 - k] if k + 1 < len(joints) else None
        x = plan.let_vector(f"v{joint + 1}", sp.expand(x if outer is None else x + vec(O[joint] - O[outer])))
    return x


def _turned(
    plan: PlanBuilder, robot: Robot, q: list[sp.Symbol], M: sp.Matrix, joints, sign: float
) -> sp.Matrix:
    """M·R_a^±·R_b^±·… (joints in that order), one named matrix a step."""
    for joint in joints:
        M = plan.let_matrix(f"M{joint + 1}r", sp.expand(M * rot(robot.H[joint], sign * q[joint])))
    return M


def _named_sum(plan: PlanBuilder, expr: sp.Basic, size: int = 6) -> sp.Basic:
    """A long sum as a sum of named partial sums of at most ``size`` terms (short printed lines)."""
    expr = sp.expand(expr)
    while expr.is_Add and len(expr.args) > size:
        terms = expr.args
        expr = sp.Add(*[plan.let("part", sp.Add(*terms[k : k + size])) for k in range(0, len(terms), size)])
    return expr


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: General6R) -> None:
    robot, split = m.robot, m.split
    H, O = robot.H, robot.joint_points()
    t0 = robot.tool_point()
    flange = plan.let_matrix("Rf", _pose_parts(robot, pose)[0])
    w = plan.let_vector("w", sp.expand(pose.p + flange * vec(O[5] - t0)))  # G·o6 over the named R_f
    plan.explain(
        "flange rotation R_f = R·R_toolᵀ and the point on axis 6: w = G·o6",
        equation("w", pose.p + flange * vec(O[5] - t0)),
    )
    terms = _base_terms(robot, split, flange, w, pose.p)
    if split is TIP:
        base = [*plan.let_vector("x", sp.Matrix(terms[:3])), *plan.let_vector("l", sp.Matrix(terms[3:]))]
    else:
        base = [*plan.let_vector("e", sp.Matrix(terms[:3])), *terms[3:]]
    named = dict(zip(m.base, base, strict=True))
    stage = {
        k: plan.let("K", sp.expand(v.xreplace(named))) for k, v in zip(m.placeholders, m.stage, strict=True)
    }
    args = [_named_sum(plan, t.xreplace(stage)) for t in m.terms]
    roots = [plan.fresh(f"root_{k}") for k in range(3 * ROOT_SLOTS)]
    plan.steps.append(Roots(roots, "general_6r", args, table=m.table))
    plan.explain(
        f"the loop equations ({split.name}): A(θ{split.outer + 1})·m(θ{split.middle + 1}, "
        f"θ{split.inner + 1}) − c = B·m(θ{6 if split is ACROSS else 1}, θ{1 if split is ACROSS else 2}); "
        f"B (rank {m.rank}) and c from the pose; θ{split.outer + 1} "
        f"at the real eigenvalues of a {m.eigenproblem} × {m.eigenproblem} matrix (the spurious roots "
        "tan(θ/2) = ±i divided out), the other two from the null vector",
        note=f"{m.recovered:.0%} of sampled configurations recovered at generation time",
    )
    middle, inner = plan.fresh("root_middle"), plan.fresh("root_inner")
    o, mi, i = split.outer, split.middle, split.inner
    plan.branch_together(
        q[o], roots[:ROOT_SLOTS], {middle: roots[ROOT_SLOTS : 2 * ROOT_SLOTS], inner: roots[2 * ROOT_SLOTS :]}
    )
    plan.guard(is_finite(q[o]))
    plan.assign(q[mi], middle)
    plan.assign(q[i], inner)
    if split is ACROSS:
        _complete_across(plan, robot, q, pose, flange, w)
    elif split is TIP:
        # the point o6 carried by joints 3, 4, 5, to be brought to w by joints 1, 2
        carried = _carried(plan, robot, q, [2, 3, 4], O[5], 1.0) + vec(O[2])
        _place_by_two(plan, robot, q, carried, w)
        # rot6 = (R1⋯R5)ᵀ·R_f
        remaining = undo_chain_rotation(plan, robot, q, 5, flange)
        z = perpendicular(H[5])
        sp1_rotate_onto(
            plan, q[5], H[5], vec(z), remaining * vec(z), what="rot6·z = (R1⋯R5)ᵀ·R_f·z", scale=1.0
        )
    else:
        # o3 is carried to G·(E6⁻¹·E5⁻¹·E4⁻¹·o3) by joints 1, 2
        back = _carried(plan, robot, q, [5, 4, 3], O[2], -1.0) + vec(O[5] - t0)
        target = plan.let_vector("y", sp.expand(pose.p + flange * back))
        _place_by_two(plan, robot, q, vec(O[2]), target)
        # rot3 = (R1·R2)ᵀ·R_f·(R4·R5·R6)ᵀ
        remaining = undo_chain_rotation(plan, robot, q, 2, _turned(plan, robot, q, flange, [5, 4, 3], -1.0))
        z = perpendicular(H[2])
        sp1_rotate_onto(
            plan,
            q[2],
            H[2],
            vec(z),
            remaining * vec(z),
            what="rot3·z = (R1·R2)ᵀ·R_f·(R4·R5·R6)ᵀ·z",
            scale=1.0,
        )


def _complete_across(
    plan: PlanBuilder, robot: Robot, q: list[sp.Symbol], pose: PoseSymbols, flange: sp.Matrix, w: sp.Matrix
) -> None:
    """Joints 1, 6, 2 once 3, 4, 5 are known, from G⁻¹·E1·o2 = E6⁻¹·y with y = E5⁻¹·E4⁻¹·E3⁻¹·o2."""
    H, O = robot.H, robot.joint_points()
    L = robot.length_scale()
    t0 = robot.tool_point()
    y = plan.let_vector("y", _carried(plan, robot, q, [4, 3, 2], O[1], -1.0) + vec(O[4] - O[5]))  # y − o6
    # joint 1: E6 keeps the distance to o6, G keeps distances: |E1·o2 − G·o6| = |y − o6|
    sp3_distance(
        plan, q[0], H[0], vec(O[1] - O[0]), w - vec(O[0]), y.dot(y), what="joint 1 by distance", scale=L**2
    )
    # joint 6: rot6·(G⁻¹·E1·o2 − o6) = y − o6
    carried = rot(H[0], q[0]) * vec(O[1] - O[0]) + vec(O[0])
    z = plan.let_vector("z", sp.expand(flange.T * (carried - pose.p) + vec(t0 - O[5])))
    sp1_rotate_onto(plan, q[5], H[5], z, y, what="joint 6 turns G⁻¹·E1·o2 onto E5⁻¹·E4⁻¹·E3⁻¹·o2", scale=L)
    # joint 2: rot2 = R1ᵀ·R_f·(R3·R4·R5·R6)ᵀ
    remaining = undo_chain_rotation(plan, robot, q, 1, _turned(plan, robot, q, flange, [5, 4, 3, 2], -1.0))
    axis = perpendicular(H[1])
    sp1_rotate_onto(
        plan, q[1], H[1], vec(axis), remaining * vec(axis), what="rot2 = R1ᵀ·R_f·(R3⋯R6)ᵀ", scale=1.0
    )


def describe(m: General6R) -> tuple[str, list[str]]:
    o, mi, i = (k + 1 for k in (m.split.outer, m.split.middle, m.split.inner))
    j = m.split.left_out + 1
    a, b = (6, 1) if m.split is ACROSS else (1, 2)  # the two-joint side
    return f"general 6R: loop eliminant ({m.split.name})", [
        f"joint {j} left out: the fourteen loop equations of joints {o}, {mi}, {i} against joints {a}, {b} "
        "and the pose",
        f"θ{a}, θ{b} eliminated (left null space of B, rank {m.rank}); θ{o} from a 12 × 12 matrix quadratic "
        f"(the real eigenvalues of a {m.eigenproblem} × {m.eigenproblem} matrix, the spurious roots "
        "divided out), "
        f"θ{mi}, θ{i} from its null vector",
        *(
            ["q1 by distance (SP3), q6 and q2 by subproblem 1"]
            if m.split is ACROSS
            else ["q2 by projection on axis 1 (or distance), q1 by subproblem 1", f"q{j} by subproblem 1"]
        ),
        "every candidate polished and accepted on the true fk",
        f"{m.recovered:.0%} of {SAMPLES} sampled configurations recovered at generation time",
    ]


GENERAL_6R = Family("general 6R", match, derive, describe)


def general_6r_decomposition(robot: Robot, tol: float) -> Decomposition:
    """The general 6R on the chain as given or read from the tool, whichever gives back more sampled
    configurations (the chain as given where it gives back all of them)."""
    refusals, found = [], []
    for reverse in (False, True):
        try:
            found.append((match(reversed_robot(robot) if reverse else robot, tol), reverse))
        except NoDecomposition as exc:
            refusals.append(f"{'read from the tool: ' if reverse else ''}{exc}")
        if found and found[0][0].score == 1.0:
            break
    if not found:
        raise NoDecomposition("; ".join(refusals))
    best, reverse = max(found, key=lambda f: f[0].score)
    decomposition = GENERAL_6R.decomposition_of(best.robot, best)
    return reversed_decomposition(robot, decomposition) if reverse else decomposition
