"""Three parallel axes h2 ∥ h3 ∥ h4 (Universal Robots and their clones), any wrist axes 5 and 6.

Let k = h2 (= ±h3 = ±h4) and R_f = R·R_toolᵀ the flange rotation rot1·…·rot6. Rotations about k
keep k, so rot2·rot3·rot4 = rot(k, θ) with kᵀ·rot(k, θ) = kᵀ. Let x be a point on axis 6 (x₀ at
q = 0; where axes 5 and 6 meet, when they do): x = p − R_f·(t₀ − x₀) is known from the pose, and
joints 2–4 keep its component along k. Two rows of the pose are thus free of q2, q3, q4:

    kᵀ·rot1ᵀ·(x − o1) = kᵀ·(o5 − o1) + kᵀ·rot5·(x₀ − o5),     kᵀ·rot1ᵀ·R_f·h6 = kᵀ·rot5·h6.

* Axes 5 and 6 meet (x₀ on axis 5, rot5 keeps x₀ − o5): the first row is q1 alone, by projection
  (SP4, 2 solutions); then the second gives q5 by projection (SP4, 2 solutions).
* Axes 5 and 6 skew: both rows are two projections of y = rot5ᵀ·k, onto x₀ − o5 and onto h6
  (subproblem ``two_projections``); their condition is a trig quadric in q1 (up to 4 roots), and
  then rot5·y = k gives q5 by subproblem 1.

The rest is common:

1. rot(h6, q6)·(R_fᵀ·rot1·k) = rot5ᵀ·k (the second row the other way): q6 by SP1, free when h6 ∥ k
   (the wrist singularity: q6 and θ then move together).
2. Axis 4 passes through o4 = x − R_f·rot6ᵀ·(rot5ᵀ·(o5 − o4₀) + (x₀ − o5)); in the frame of joint 1
   the planar 2R problem rot2·(p23 + rot3·p34) = rot1ᵀ·(o4 − o1) − p12 gives q3 by distance (SP3,
   2 solutions) and q2 by SP1.
3. rot(h4, q4)·z = (rot1·rot2·rot3)ᵀ·R_f·rot6ᵀ·rot5ᵀ·z for a fixed z ⟂ h4: q4 by SP1.

At most 2·2·2 = 8 solutions, or 4·2 = 8 with skew wrist axes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..model import Robot
from ..plan import PlanBuilder, equation, trig_names
from ..subproblems.keep_in_reach import angle_keeping_reach, planar_reach
from ..subproblems.rotation import constant, rot, trig_coefficients
from ..subproblems.sp1 import sp1_rotate_onto
from ..subproblems.sp3 import sp3_distance
from ..subproblems.sp4 import accurate_discriminant, sp4_projection
from ..subproblems.trig_quadric import solve_trig_quadric, trig_quadric_coefficients
from ..subproblems.two_projections import two_projections_condition, two_projections_target
from .base import Family, NoDecomposition, PoseSymbols, sub_chain
from .chain import SubChain, vec
from .wrists import perpendicular


def is_three_parallel(ch: SubChain, tol: float) -> bool:
    """Six revolute joints, h2 ∥ h3 ∥ h4, h1 ∦ h2, h4 ∦ h5 and h5 ∦ h6."""
    return (
        ch.signature == "RRRRRR"
        and ch.parallel(1, 2, tol)
        and ch.parallel(2, 3, tol)
        and not ch.parallel(0, 1, tol)
        and not ch.parallel(3, 4, tol)
        and not ch.parallel(4, 5, tol)
    )


def wrist_point(ch: SubChain, tol: float) -> np.ndarray:
    """x₀: where axes 5 and 6 meet, or the point of axis 6 nearest axis 5 when they are skew."""
    if ch.intersect(4, 5, tol):
        return ch.intersection(4, 5)
    return ch.intersection(5, 4)


def _q6_on_the_family(plan: PlanBuilder, ch: SubChain, q6, q6_row, R_f, x, arm) -> None:
    """q6 as subproblem 1 gave it, except on the wrist-singular family (h6 ∥ k: the row leaves q6
    free). There q6 moves axis 4 on a circle, and a fixed representative could put it out of the
    planar 2R's reach (a stretched arm): ``angle_keeping_reach`` on
    |v(q6)|² = α + β·cos q6 + γ·sin q6, with v = rot1ᵀ(x − R_f·rot6ᵀ·arm − o1) − p12.
    """
    free = plan.free_flags.get(ch.indices[5])
    if free is None:
        plan.assign(q6, q6_row, *trig_names(q6_row))
        return
    q1 = ch.q[0]
    h1, h2, h6 = ch.H[0], ch.H[1], ch.H[5]
    o1, o2, o3, o4 = ch.O[:4]
    theta = sp.Dummy("theta")
    u0 = plan.let_vector("u0", rot(h1, -q1) * (x - vec(o1)) - vec(o2 - o1))
    g = plan.let_vector("g6", R_f.T * (rot(h1, q1) * u0))
    arm = plan.let_vector("arm", arm)
    # |v|² = |u0|² + |arm|² − 2·gᵀ·rot(h6, −θ)·arm
    beta_sin, beta_cos, _ = trig_coefficients(-2 * g.dot(rot(h6, -theta) * arm), theta)
    alpha = u0.dot(u0) + arm.dot(arm) - 2 * g.dot(vec(h6)) * vec(h6).dot(arm)
    reach = planar_reach(h2, o3 - o2, o4 - o3)
    family = angle_keeping_reach(
        plan, "q6", alpha, beta_cos, beta_sin, reach, ch.free_values[5], ch.limits[5]
    )
    plan.assign(q6, sp.Piecewise((family, free), (q6_row, True)))


def three_parallel(plan: PlanBuilder, ch: SubChain, R_f: sp.Matrix, x: sp.Matrix, tol: float) -> None:
    """Derive all six joints; ``x`` is the pose's point on axis 6 (``wrist_point`` at q = 0)."""
    q1, q2, q3, q4, q5, q6 = ch.q
    h1, h2, h3, h4, h5, h6 = ch.H
    o1, o2, o3, o4, o5 = ch.O[:5]
    x0 = wrist_point(ch, tol)
    L = ch.scale
    k = vec(h2)

    def kw(i: int, scale: float) -> dict:
        return {"scale": scale}

    d = plan.let_vector("d", x - vec(o1))
    if ch.intersect(4, 5, tol):
        base = "base angle: k·rot1ᵀ(x − o1) is fixed"
        sp4_projection(plan, q1, d, h1, k, float(h2 @ (x0 - o1)), what=base, **kw(0, L))
        g = plan.let_vector("g", rot(h1, -q1) * (R_f * vec(h6)))
        bend = "wrist bend: kᵀ rot5 h6 = kᵀ rot1ᵀ R_f h6"
        # the discriminant with |k × g| (|k × g|² where h5 ⟂ k and h5 ⟂ h6, every UR): q5 keeps its
        # digits next to the wrist singularity q5 = 0
        accurate = accurate_discriminant(h2, h5, vec(h6), g, scale=1.0)
        sp4_projection(plan, q5, k, h5, vec(h6), k.dot(g), what=bend, **accurate, **kw(4, 1.0))
    else:
        # y = rot5ᵀ k has the projections b1 on x₀ − o5 and b2 on h6; rot(h5, −q5)·k = y
        b1 = k.dot(rot(h1, -q1) * d) - float(h2 @ (o5 - o1))
        b2 = k.dot(rot(h1, -q1) * (R_f * vec(h6)))
        condition = two_projections_condition(h5, k, x0 - o5, h6, b1, b2)
        plan.explain(
            "skew wrist axes: y = rot5ᵀ·k has two known projections",
            sp.Eq(sp.Symbol("yᵀ(x₀ − o5)"), b1, evaluate=False),
            sp.Eq(sp.Symbol("yᵀh6"), b2, evaluate=False),
        )
        coefficients = trig_quadric_coefficients(condition, q1)
        solve_trig_quadric(plan, q1, coefficients, what="base angle: both projections of rot5ᵀ·k are met")
        y = plan.let_vector("y5", two_projections_target(h5, k, x0 - o5, h6, b1, b2))
        sp1_rotate_onto(plan, q5, h5, y, k, what="wrist bend: rot5·y = k", **kw(4, 1.0))
    u = plan.let_vector("k1", rot(h1, q1) * k)
    last = "last wrist angle: kᵀ rot1ᵀ R_f = kᵀ rot5 rot6"
    q6_row = plan.fresh_joint(f"{q6}_row", q6)
    sp1_rotate_onto(plan, q6_row, h6, R_f.T * u, rot(h5, -q5) * k, what=last, **kw(5, 1.0))
    arm = rot(h5, -q5) * vec(o5 - o4) + vec(x0 - o5)  # from axis 4 to x, in the frame after joint 6
    _q6_on_the_family(plan, ch, q6, q6_row, R_f, x, arm)
    lever = R_f * (rot(h6, -q6) * arm)
    lever = plan.let_vector("lever", lever)
    plan.explain("a point on axis 4", equation("o_4", x - lever))
    v = plan.let_vector("v", rot(h1, -q1) * (x - lever - vec(o1)) - vec(o2 - o1))
    p23, p34 = vec(o3 - o2), vec(o4 - o3)
    sp3_distance(plan, q3, h3, p34, -p23, v.dot(v), what="elbow by distance (planar 2R)", **kw(2, L**2))
    sp1_rotate_onto(plan, q2, h2, p23 + rot(h3, q3) * p34, v, what="shoulder", **kw(1, L))
    z = perpendicular(h4)
    y = plan.let_vector("z", R_f * (rot(h6, -q6) * (rot(h5, -q5) * vec(z))))
    for j, (h, qj) in enumerate(((h1, q1), (h2, q2), (h3, q3))):
        y = plan.let_vector(f"z{j + 1}_", rot(h, -qj) * y)
    sp1_rotate_onto(plan, q4, h4, vec(z), y, what="wrist 1 takes up the rest of the rotation", **kw(3, 1.0))


@dataclass(frozen=True)
class ThreeParallel:
    """The point x₀ of axis 6 nearest axis 5 (where they meet, if they do), the lever from it to the
    tool point in the tool frame, and whether axes 5 and 6 meet."""

    robot: Robot
    tol: float
    point: np.ndarray
    lever: np.ndarray
    meeting: bool


def match(robot: Robot, tol: float) -> ThreeParallel:
    """Six revolute joints, axes 2, 3, 4 parallel and 1, 5, 6 not parallel to them (UR-type arms)."""
    chain = sub_chain(robot, list(range(robot.dof)), None, robot.tool_point())
    if not is_three_parallel(chain, tol):
        raise NoDecomposition("no three parallel axes: joints 2, 3, 4 must be parallel (1, 5 and 6 not)")
    x0 = wrist_point(chain, tol)
    lever = robot.R_tool.T @ (robot.tool_point() - x0)
    return ThreeParallel(robot, tol, x0, lever, bool(chain.intersect(4, 5, tol)))


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: ThreeParallel) -> None:
    """The flange rotation R_f = R·R_toolᵀ and the point x = p − R_f·(t₀ − x₀) of axis 6, then the
    three-parallel solution."""
    robot = m.robot
    flange = plan.let_matrix(
        "Rf", sp.expand(pose.R * sp.Matrix(3, 3, [constant(x) for x in robot.R_tool.T.flat]))
    )
    x = plan.let_vector("x", pose.p - pose.R * vec(m.lever))
    plan.explain(
        "flange rotation R_f = R·R_toolᵀ and a point of axis 6: x = p − R_f·(t₀ − x₀)",
        equation("x", pose.p - pose.R * vec(m.lever)),
    )
    three_parallel(plan, sub_chain(robot, list(range(6)), q, robot.tool_point()), flange, x, m.tol)


def describe(m: ThreeParallel) -> tuple[str, list[str]]:
    x0 = m.point
    where = "meet at" if m.meeting else "are skew; axis 6 passes nearest axis 5 at"
    first = (
        ["q1 by projection on the parallel axes (SP4)", "q5 by projection (SP4), q6 by subproblem 1"]
        if m.meeting
        else [
            "q1 by a trig quadric: two projections of rot5ᵀ·k are known (up to 4 roots)",
            "q5 and q6 by subproblem 1",
        ]
    )
    pattern = "three parallel axes 2 ∥ 3 ∥ 4, " + (
        "axes 5 and 6 meeting" if m.meeting else "skew axes 5 and 6"
    )
    return pattern, [
        f"axes 5 and 6 {where} x₀ = ({x0[0]:.6g}, {x0[1]:.6g}, {x0[2]:.6g})",
        *first,
        "q3 by distance, q2 by subproblem 1 (planar 2R in the plane of the parallel axes)",
        "q4 takes up the rest of the rotation (subproblem 1)",
    ]


THREE_PARALLEL = Family("three parallel axes", match, derive, describe)
