"""Position families: place one point of a 2- or 3-joint chain at a target.

Each family is a short composition of subproblems. Notation: d = target − o1, p_ij = o_j − o_i,
p_it = point − o_i (all at q = 0), rot_i = rot(h_i, q_i).

| family        | geometry                 | steps                                           | count |
|---------------|--------------------------|-------------------------------------------------|-------|
| RR ∥          | h1 ∥ h2                  | q2 by distance (SP3), q1 by SP1                  | 2     |
| RP            | revolute, then slide     | slide length by distance, q1 by SP1              | 2     |
| RRR 2∥3       | h2 ∥ h3, h1 ∦ h2         | q1 by projection on h2 (SP4), q3 by SP3, q2 SP1  | 4     |
| RRR 1∥2       | h1 ∥ h2, h3 ∦ h1         | q3 by projection on h1 (SP4), q2 by SP3, q1 SP1  | 4     |
| RRR 1×2       | h1, h2 meet              | q3 by distance (SP3), q2 by SP4, q1 by SP1       | 4     |
| RRP 1×2       | h1, h2 meet              | slide length by distance, q2 by SP4, q1 by SP1   | 4     |
| RRR general   | h1, h2 skew              | q3 by the trig quadric (Pieper's quartic), q2 by | 4     |
|               |                          | two projections + SP1, q1 by SP1                 |       |
| P…P           | slides only              | linear equations                                  | 1     |
| SCARA         | RR ∥ plus a slide ∥ them | slide by projection on the axes, then RR ∥       | 2     |
|               | (RRP, RPR, PRR)          |                                                   |       |
| PR            | slide, then revolute     | slide by distance to the axis, then SP1           | 2     |
| RPP, PPR      | one revolute, two slides | slides: a line from the projection on h, a point | 2     |
|               | (a cylindrical robot)    | on it by the distance; then the angle by SP1     |       |
| PRP           | slide, revolute, slide   | slides: a line from the projection on h2, a      | 2     |
|               |                          | point on it by the lengths (quadratic); then SP1 |       |
| RRP 1∥2       | h1 ∥ h2, slide across    | slide by projection on h1, q2 by distance (SP3), | 2     |
|               | them (not ⟂ them)        | q1 by SP1                                         |       |
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..plan import PlanBuilder, equation
from ..subproblems.least_bend import least_bend_roots
from ..subproblems.linear import solve_linear_joints
from ..subproblems.prismatic_length import solve_prismatic_length
from ..subproblems.quadratic import solve_quadratic
from ..subproblems.rotation import constant, rot
from ..subproblems.sp1 import sp1_rotate_onto
from ..subproblems.sp3 import sp3_distance
from ..subproblems.sp4 import sp4_projection
from ..subproblems.trig_quadric import solve_trig_quadric, trig_quadric_coefficients
from ..subproblems.two_projections import two_projections_condition, two_projections_target
from .chain import SubChain, vec


@dataclass(frozen=True)
class PositionFamily:
    name: str
    signature: str  # joint kinds, e.g. "RRR"
    solutions: int
    match: Callable[[SubChain, float], bool]
    derive: Callable[[PlanBuilder, SubChain, sp.Matrix], None]


def _offset(plan: PlanBuilder, target: sp.Matrix, origin) -> sp.Matrix:
    """d = target − origin, named, with its equation in the derivation."""
    plan.explain("target relative to the first axis", equation("d", target - vec(origin)))
    return plan.let_vector("d", target - vec(origin))


def _kw(chain: SubChain, i: int, scale: float) -> dict:
    return {"scale": scale}


def rrr_parallel_23_carrying(carried):
    """The RRR 2 ∥ 3 family with a vector carried by joint 1 alone (see ``_rrr_parallel_23``)."""
    return lambda plan, ch, target: _rrr_parallel_23(plan, ch, target, carried)


def _rr_parallel(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """|d| = |p12 + rot2·p2t| fixes q2; then rot1·(p12 + rot2·p2t) = d fixes q1."""
    q1, q2 = ch.q
    d = _offset(plan, target, ch.O[0])
    p12, p2t = vec(ch.O[1] - ch.O[0]), vec(ch.point - ch.O[1])
    L = ch.scale
    sp3_distance(plan, q2, ch.H[1], p2t, -p12, d.dot(d), what="elbow by distance", **_kw(ch, 1, L**2))
    reach = p12 + rot(ch.H[1], q2) * p2t
    sp1_rotate_onto(plan, q1, ch.H[0], reach, d, what="base angle", **_kw(ch, 0, L))


def _rp(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """|d| = |p1t + h2·q2| fixes the slide; then rot1·(p1t + h2·q2) = d fixes q1."""
    q1, q2 = ch.q
    d = _offset(plan, target, ch.O[0])
    p1t = vec(ch.point - ch.O[0])
    solve_prismatic_length(plan, q2, ch.H[1], p1t, d.dot(d), scale=ch.scale, what="slide by distance")
    reach = p1t + vec(ch.H[1]) * q2
    sp1_rotate_onto(plan, q1, ch.H[0], reach, d, what="base angle", **_kw(ch, 0, ch.scale))


def _rrr_parallel_23(plan: PlanBuilder, ch: SubChain, target: sp.Matrix, carried=None) -> None:
    """Rotations about h2 ∥ h3 keep the component along h2: h2ᵀ rot1ᵀ d = h2ᵀ(p12 + p23 + p3t).

    ``carried``: a constant vector e that joint 1 turns but joints 2 and 3 do not (the level link of
    a palletiser, after a passive joint undoes q2 + q3): rot1ᵀ d = p12 + rot2·(p23 + rot3·p3t) + e.
    """
    q1, q2, q3 = ch.q
    h1, h2, h3 = ch.H
    L = ch.scale
    d = _offset(plan, target, ch.O[0])
    p12, p23, p3t = vec(ch.O[1] - ch.O[0]), vec(ch.O[2] - ch.O[1]), vec(ch.point - ch.O[2])
    e = vec(carried) if carried is not None else sp.zeros(3, 1)
    p12 = p12 + e  # e is carried like the shoulder offset: turned by joint 1 only
    offset = vec(h2).dot(p12 + p23 + p3t)
    # h2ᵀ rot(h1, −q1) d = dᵀ rot(h1, q1) h2
    sp4_projection(plan, q1, d, h1, vec(h2), offset, what="shoulder by projection on axis 2", **_kw(ch, 0, L))
    plan.explain(
        "with q1 known: v = rot(h1, −q1)·d − p12 = rot2·(p23 + rot3·p3t)",
        equation("v", rot(h1, -q1) * d - p12),
    )
    v = plan.let_vector("v", rot(h1, -q1) * d - p12)
    sp3_distance(plan, q3, h3, p3t, -p23, v.dot(v), what="elbow by distance", **_kw(ch, 2, L**2))
    w = p23 + rot(h3, q3) * p3t
    sp1_rotate_onto(plan, q2, h2, w, v, what="upper arm", **_kw(ch, 1, L))


def _rrr_parallel_12(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """Rotations about h1 ∥ h2 keep the component along h1: h1ᵀ d = h1ᵀ(p12 + p23 + rot3·p3t)."""
    q1, q2, q3 = ch.q
    h1, h2, h3 = ch.H
    L = ch.scale
    d = _offset(plan, target, ch.O[0])
    p12, p23, p3t = vec(ch.O[1] - ch.O[0]), vec(ch.O[2] - ch.O[1]), vec(ch.point - ch.O[2])
    height = vec(h1).dot(d) - vec(h1).dot(p12 + p23)
    sp4_projection(plan, q3, h1, h3, p3t, height, what="joint 3 by projection on axis 1", **_kw(ch, 2, L))
    w = plan.let_vector("w", p23 + rot(h3, q3) * p3t)
    sp3_distance(plan, q2, h2, w, -p12, d.dot(d), what="joint 2 by distance", **_kw(ch, 1, L**2))
    reach = p12 + rot(h2, q2) * w
    sp1_rotate_onto(plan, q1, h1, reach, d, what="base angle", **_kw(ch, 0, L))


def _rrr_intersecting_12(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """With o1 = o2 = the meeting point c, |d| = |p23 + rot3·p3t| fixes q3 (rot1, rot2 keep lengths)."""
    q1, q2, q3 = ch.q
    h1, h2, h3 = ch.H
    L = ch.scale
    c = ch.intersection(0, 1)
    d = _offset(plan, target, c)
    p23, p3t = vec(ch.O[2] - c), vec(ch.point - ch.O[2])
    # a straight elbow along axis 2 leaves the projection next no amplitude: the least bend instead
    lean = least_bend_roots(
        h1,
        h2,
        h3,
        ch.O[2] - c,
        ch.point - ch.O[2],
        d,
        tol=plan.degenerate_tol * L,
        margin=plan.tangent_tol * L,
    )
    sp3_distance(
        plan, q3, h3, p3t, -p23, d.dot(d), what="elbow by distance", tangent_roots=lean, **_kw(ch, 2, L**2)
    )
    w = plan.let_vector("w", p23 + rot(h3, q3) * p3t)
    _joint_2_by_projection(plan, ch, w, d)
    sp1_rotate_onto(plan, q1, h1, rot(h2, q2) * w, d, what="base angle", **_kw(ch, 0, L))


def _joint_2_by_projection(plan: PlanBuilder, ch: SubChain, u: sp.Matrix, d: sp.Matrix) -> None:
    """q2 from h1ᵀ·rot2·u = h1·d (axes 1 and 2 meeting), with the cancellation-free discriminant."""
    h1, h2 = ch.H[0], ch.H[1]
    L = ch.scale
    sp4_projection(
        plan,
        ch.q[1],
        h1,
        h2,
        u,
        vec(h1).dot(d),
        what="joint 2 by projection on axis 1",
        factors=_meeting_shoulder_discriminant(plan, h1, h2, u, d, L),
        **_kw(ch, 1, L),
    )


def _meeting_shoulder_discriminant(plan: PlanBuilder, h1, h2, u: sp.Matrix, d: sp.Matrix, L: float):
    """The discriminant of h1ᵀ·rot2·u = h1·d (axes 1 and 2 meeting, h1 ⟂ h2, |u| = |d| by the step
    before) in a form without cancellation: a² + b² − c² = |h2 × u|² − (h1·d)² = |h1 × d|² − (h2·u)².

    |h1 × d|² is the squared distance of the target from axis 1, a sum of squares; written as
    |h2 × u|² − (h1·d)² it would carry ε·L² of noise, more than the discriminant itself for a target
    within 1e-7·L of axis 1 (a spherical arm reaching up along its base axis), whose roots were then
    taken at the tangent and lost. Each term is rounded to ε times itself (and the target to ε·L).
    None (the generic difference) for axes that are not perpendicular.
    """
    if abs(float(np.dot(h1, h2))) > 1e-12:
        return None
    off_axis = plan.let("off_axis_sq", sum(sp.expand(e) ** 2 for e in vec(h1).cross(d)))
    along = plan.let("along_sq", sp.expand(vec(h2).dot(u)) ** 2)
    size = off_axis + along + (sp.sqrt(off_axis) + sp.sqrt(along)) * L
    return [(off_axis - along, size)]


def _rrp_intersecting_12(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """With o1 = o2 = the meeting point c, |d| = |p2t + h3·q3| fixes the slide."""
    q1, q2, q3 = ch.q
    h1, h2, h3 = ch.H
    L = ch.scale
    c = ch.intersection(0, 1)
    d = _offset(plan, target, c)
    p2t = vec(ch.point - c)
    solve_prismatic_length(plan, q3, h3, p2t, d.dot(d), scale=L, what="slide by distance")
    u = plan.let_vector("u", p2t + vec(h3) * q3)
    _joint_2_by_projection(plan, ch, u, d)
    sp1_rotate_onto(plan, q1, h1, rot(h2, q2) * u, d, what="base angle", **_kw(ch, 0, L))


def _rrr_general(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """Rotations about h1 keep |d| and h1·d. With w = p23 + rot3·p3t and u = p12 + rot2·w = rot1ᵀ·d:

        p12ᵀ·rot2·w = (|d|² − |p12|² − |w|²)/2,    h1ᵀ·rot2·w = h1·d − h1·p12,

    two projections of w rotated about h2 (subproblem ``two_projections``); their condition is a
    trig quadric in q3 (Pieper's quartic), then q2 by subproblem 1, then q1 by subproblem 1.
    """
    q1, q2, q3 = ch.q
    h1, h2, h3 = ch.H
    L = ch.scale
    d = _offset(plan, target, ch.O[0])
    reach_sq = plan.let("rho", d.dot(d))
    height = plan.let("zeta", vec(h1).dot(d))
    p12 = ch.O[1] - ch.O[0]
    p23, p3t = vec(ch.O[2] - ch.O[1]), vec(ch.point - ch.O[2])
    w = p23 + rot(h3, q3) * p3t
    w_sq = p23.dot(p23) + p3t.dot(p3t) + 2 * p23.dot(rot(h3, q3) * p3t)  # |w|², linear in cos q3, sin q3
    b1 = (reach_sq - float(p12 @ p12) - w_sq) / 2
    b2 = height - float(h1 @ p12)
    condition = two_projections_condition(h2, w, p12, h1, b1, b2)
    plan.explain(
        "position of a general 3R arm: |d|² and h1·d do not depend on q1",
        sp.Eq(sp.Symbol("p12ᵀ·rot2·w"), b1, evaluate=False),
        sp.Eq(sp.Symbol("h1ᵀ·rot2·w"), b2, evaluate=False),
    )
    solve_trig_quadric(
        plan,
        q3,
        trig_quadric_coefficients(condition, q3),
        what="elbow: both projections are met (Pieper's quartic)",
    )
    w = plan.let_vector("w", p23 + rot(h3, q3) * p3t)
    b1 = (reach_sq - float(p12 @ p12) - w.dot(w)) / 2
    target_w = two_projections_target(h2, w, p12, h1, b1, b2)
    sp1_rotate_onto(plan, q2, h2, w, target_w, what="shoulder from the two projections", **_kw(ch, 1, L))
    sp1_rotate_onto(plan, q1, h1, vec(p12) + rot(h2, q2) * w, d, what="base angle", **_kw(ch, 0, L))


def _skew_12(ch: SubChain, tol: float) -> bool:
    """Axes 1 and 2 neither parallel nor meeting (else a simpler family applies)."""
    return not ch.parallel(0, 1, tol) and not ch.intersect(0, 1, tol) and _nonzero_lever(ch, 2, tol)


def _scara(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """Two revolute axes ∥ a and a slide h ∥ a, in any order. Rotations about axes ∥ a keep both the
    a-component of every vector and the slide's direction, so

        a·(target − point) = (a·h)·q_slide,    then    RR ∥ places point + h·q_slide at target.
    """
    slide = ch.kinds.index("prismatic")
    revolute = [i for i in range(3) if i != slide]
    a, h = ch.H[revolute[0]], ch.H[slide]
    q_slide = ch.q[slide]
    value = vec(a).dot(target - vec(ch.point)) / float(a @ h)
    plan.explain(
        f"slide {ch.indices[slide] + 1} by projection on the parallel axes: a·(p − p₀) = (a·h)·q",
        equation(str(q_slide), value),
    )
    plan.assign(q_slide, plan.let("slide", value))
    shifted = plan.let_vector("planar_target", target - vec(h) * q_slide)
    planar = SubChain(
        indices=[ch.indices[i] for i in revolute],
        kinds=["revolute", "revolute"],
        H=ch.H[revolute],
        O=ch.O[revolute],
        point=ch.point,
        q=[ch.q[i] for i in revolute],
        free_values=[ch.free_values[i] for i in revolute],
        scale=ch.scale,
        limits=[ch.limits[i] for i in revolute] if ch.limits else [],
    )
    _rr_parallel(plan, planar, shifted)


def _is_scara(ch: SubChain, tol: float) -> bool:
    """One slide and two revolute joints, all three axes parallel."""
    if sorted(ch.kinds) != ["prismatic", "revolute", "revolute"]:
        return False
    return ch.parallel(0, 1, tol) and ch.parallel(1, 2, tol)


def _pr(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """The slide moves the revolute axis: |d − h1·q1| = |p2t| with d = target − o2 fixes the slide
    (``prismatic_length`` on −d), then rot2·p2t = d − h1·q1 fixes the angle (SP1)."""
    q1, q2 = ch.q
    d = _offset(plan, target, ch.O[1])
    p2t = vec(ch.point - ch.O[1])
    solve_prismatic_length(
        plan, q1, ch.H[0], -d, p2t.dot(p2t), scale=ch.scale, what="slide by distance to the axis"
    )
    sp1_rotate_onto(plan, q2, ch.H[1], p2t, d - vec(ch.H[0]) * q1, what="the turn", **_kw(ch, 1, ch.scale))


def _r_pp(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """One revolute joint (axis h through o) and two slides A = [h_a h_b], both after it (RPP) or
    both before it (PPR). With d = target − o and v₀ = point − o, a turn about h keeps the component
    along h and the length:

        RPP: h·(v₀ + A·s) = h·d,  |v₀ + A·s| = |d|;      PPR: h·(d − A·s) = h·v₀,  |d − A·s| = |v₀|.

    The first is a line s = s_p + t·n in the slides' plane (n ⊥ hᵀA), the second a distance along
    it (two roots, ``prismatic_length``), then rot(h, θ) takes one side onto the other (SP1).
    """
    r = ch.kinds.index("revolute")
    slides = [i for i in range(3) if i != r]
    h, o = ch.H[r], ch.O[r]
    A = ch.H[slides].T  # 3×2
    c = h @ A
    n = np.array([-c[1], c[0]]) / np.linalg.norm(c)
    g = A @ n
    scale = float(np.linalg.norm(g))
    before = r == 2  # PPR: the slides move the axis
    d = _offset(plan, target, o)
    v0 = vec(ch.point - o)
    rhs = vec(h).dot(d) - vec(h).dot(v0)  # both cases: (hᵀA)·s = h·d − h·v₀
    s_p = [constant(ck / float(c @ c)) * rhs for ck in c]
    base = vec(A[:, 0]) * s_p[0] + vec(A[:, 1]) * s_p[1]
    t = plan.fresh("along")
    if before:
        u, rho2 = plan.let_vector("u", d - base), v0.dot(v0)
        direction = -g / scale  # d − A(s_p + n t) = u − g t
    else:
        u, rho2 = plan.let_vector("u", v0 + base), d.dot(d)
        direction = g / scale
    plan.explain(
        "slides: the component along the axis fixes a line of slide values, the distance a point on it",
        equation("c·s", rhs),
    )
    solve_prismatic_length(plan, t, direction, u, rho2, scale=ch.scale, what="slides along their line")
    for k, i in enumerate(slides):
        plan.assign(ch.q[i], sp.expand(s_p[k] + constant(n[k] / scale) * t))
    moved = vec(A[:, 0]) * ch.q[slides[0]] + vec(A[:, 1]) * ch.q[slides[1]]
    if before:
        sp1_rotate_onto(plan, ch.q[r], h, v0, d - moved, what="the turn", **_kw(ch, r, ch.scale))
    else:
        sp1_rotate_onto(plan, ch.q[r], h, v0 + moved, d, what="the turn", **_kw(ch, r, ch.scale))


def _is_r_pp(ch: SubChain, tol: float) -> bool:
    """RPP or PPR with independent slides, not both perpendicular to the revolute axis."""
    import numpy as np

    r = ch.kinds.index("revolute")
    if ch.signature not in ("RPP", "PPR"):
        return False
    A = ch.H[[i for i in range(3) if i != r]].T
    return bool(np.linalg.svd(A, compute_uv=False).min() > tol and np.linalg.norm(ch.H[r] @ A) > tol)


def _prp(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """Slide, revolute, slide. With d = target − o2 and v₀ = point − o2 (at q = 0) the turn takes
    v₀ + h3·q3 onto d − h1·q1, so it keeps the component along h2 and the length:

        (h2·h1)·q1 + (h2·h3)·q3 = h2·d − h2·v₀,      |d − h1·q1|² = |v₀ + h3·q3|².

    The first is a line (q1, q3) = s + n·t of slide values (n ⟂ (h2·h1, h2·h3)); on it the second is
    (n1² − n3²)·t² − 2(n1·h1·e1 + n3·h3·e3)·t + |e1|² − |e3|² = 0 with e1 = d − h1·s1 and
    e3 = v₀ + h3·s3 (two roots, ``solve_quadratic``); then rot2·(v₀ + h3·q3) = d − h1·q1 (SP1).
    """
    q1, q2, q3 = ch.q
    h1, h2, h3 = ch.H
    L = ch.scale
    a = np.array([h2 @ h1, h2 @ h3])
    size = float(np.linalg.norm(a))
    n = np.array([-a[1], a[0]]) / size
    d = _offset(plan, target, ch.O[1])
    v0 = vec(ch.point - ch.O[1])
    rhs = plan.let("along_axis", vec(h2).dot(d) - vec(h2).dot(v0))
    if min(abs(a[0]), abs(a[1])) <= 1e-12:  # one slide across the axis: the other is fixed, then a length
        _prp_one_slide_across(plan, ch, d, v0, rhs, a)
        return
    s1, s3 = (constant(ak / size**2) * rhs for ak in a)
    plan.explain(
        "slides: the component along the axis fixes a line of slide values, the lengths a point on it",
        equation("(h2·h1)·q1 + (h2·h3)·q3", rhs),
    )
    e1 = plan.let_vector("e1", d - vec(h1) * s1)
    e3 = plan.let_vector("e3", v0 + vec(h3) * s3)
    t = plan.fresh("along")
    lead = float(n[0] ** 2 - n[1] ** 2)
    middle = -2 * (constant(n[0]) * vec(h1).dot(e1) + constant(n[1]) * vec(h3).dot(e3))
    lengths = e1.dot(e1) + e3.dot(e3)  # the sizes of the terms: c is their difference
    sizes = (2 * sp.sqrt(lengths), lengths)
    what = "slides along their line"
    solve_quadratic(plan, t, lead, middle, e1.dot(e1) - e3.dot(e3), scale=L, what=what, sizes=sizes)

    plan.assign(q1, s1 + constant(n[0]) * t)
    plan.assign(q3, s3 + constant(n[1]) * t)
    sp1_rotate_onto(plan, q2, h2, v0 + vec(h3) * q3, d - vec(h1) * q1, what="the turn", scale=L)


def _prp_one_slide_across(plan: PlanBuilder, ch: SubChain, d: sp.Matrix, v0: sp.Matrix, rhs, a) -> None:
    """PRP with one slide perpendicular to the axis (the usual cylindrical robot: a lift along the
    axis, a radial reach across it). The other slide is fixed by the projection on the axis, and the
    one across it by a distance (``prismatic_length``, whose discriminant is a difference of a sum of
    squares and a constant: a target next to the axis keeps its two roots), then the turn (SP1)."""
    q1, q2, q3 = ch.q
    h1, h2, h3 = ch.H
    L = ch.scale
    k = vec(h2)
    # the components along the axis are equal once the first slide is set: lengths across it only
    # (|k × x|², a sum of squares), so a target next to the axis keeps all its digits
    if abs(a[1]) <= 1e-12:  # slide 3 across: (h2·h1)·q1 = h2·d − h2·v₀, then |v₀ + h3·q3| = |d − h1·q1|
        plan.assign(q1, plan.let("lift", rhs / float(a[0])))
        reach = plan.let_vector("reach", k.cross(d - vec(h1) * q1))
        across = v0 - k * k.dot(v0)
        what = "slide across the axis by distance"
        solve_prismatic_length(plan, q3, h3, across, reach.dot(reach), scale=L, what=what)
    else:  # slide 1 across: (h2·h3)·q3 = h2·d − h2·v₀, then |d − h1·q1| = |v₀ + h3·q3|
        plan.assign(q3, plan.let("lift", rhs / float(a[1])))
        arm = plan.let_vector("arm", k.cross(v0 + vec(h3) * q3))
        across = plan.let_vector("across", d - k * k.dot(d))
        what = "slide across the axis by distance"
        solve_prismatic_length(plan, q1, -h1, across, arm.dot(arm), scale=L, what=what)
    sp1_rotate_onto(plan, q2, h2, v0 + vec(h3) * q3, d - vec(h1) * q1, what="the turn", scale=L)


def _is_prp(ch: SubChain, tol: float) -> bool:
    """PRP whose slides are not both perpendicular to the axis (else the tool moves in a plane) and
    not equally inclined to it (n1² = n3²: the quadratic drops to a line, not covered here)."""
    h1, h2, h3 = ch.H
    a = np.array([h2 @ h1, h2 @ h3])
    if np.linalg.norm(a) <= tol:
        return False
    n = np.array([-a[1], a[0]]) / np.linalg.norm(a)
    return bool(abs(n[0] ** 2 - n[1] ** 2) > tol)


def _rrp_parallel_12(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """h1 ∥ h2, a slide h3 across them: rotations about h1 ∥ h2 keep the component along h1, which
    only the slide changes: h1·d = h1·(point − o1) + (h1·h3)·q3 with d = target − o1. Then with
    w = point − o2 + h3·q3, |d| = |p12 + rot2·w| fixes q2 (SP3) and rot1·(p12 + rot2·w) = d fixes q1."""
    q1, q2, q3 = ch.q
    h1, h2, h3 = ch.H
    L = ch.scale
    d = _offset(plan, target, ch.O[0])
    value = (vec(h1).dot(d) - float(h1 @ (ch.point - ch.O[0]))) / float(h1 @ h3)
    plan.explain(
        "the slide by projection on the parallel axes: h1·d = h1·(p₀ − o1) + (h1·h3)·q3",
        equation(str(q3), value),
    )
    plan.assign(q3, plan.let("slide", value))
    p12 = vec(ch.O[1] - ch.O[0])
    w = plan.let_vector("w", vec(ch.point - ch.O[1]) + vec(h3) * q3)
    sp3_distance(plan, q2, h2, w, -p12, d.dot(d), what="joint 2 by distance", scale=L**2)
    sp1_rotate_onto(plan, q1, h1, p12 + rot(h2, q2) * w, d, what="base angle", scale=L)


def _is_rrp_parallel_12(ch: SubChain, tol: float) -> bool:
    """RRP with h1 ∥ h2 and a slide neither along them (a SCARA) nor perpendicular to them (a plane)."""
    return ch.parallel(0, 1, tol) and not ch.parallel(0, 2, tol) and abs(float(ch.H[0] @ ch.H[2])) > tol


def _slides(plan: PlanBuilder, ch: SubChain, target: sp.Matrix) -> None:
    """point + Σ h_i·q_i = target: linear in the slide displacements."""
    solve_linear_joints(plan, ch.q, ch.H, target - vec(ch.point), what="slides: Σ h_i·q_i = target − point")


def _independent_slides(ch: SubChain, tol: float) -> bool:
    """The slide directions are linearly independent (else the solution set is a family, or empty)."""
    import numpy as np

    return bool(np.linalg.svd(ch.H, compute_uv=False).min() > tol)


def _nonzero_lever(ch: SubChain, i: int, tol: float) -> bool:
    """The point does not sit on axis i, so rotating about it moves the point."""
    import numpy as np

    r = ch.point - ch.O[i]
    return float(np.linalg.norm(r - (r @ ch.H[i]) * ch.H[i])) > tol


POSITION_FAMILIES: list[PositionFamily] = [
    PositionFamily(
        "RR with parallel axes (planar 2R: law of cosines)",
        "RR",
        2,
        lambda ch, tol: ch.parallel(0, 1, tol),
        _rr_parallel,
    ),
    PositionFamily("RP (revolute, then slide)", "RP", 2, lambda ch, tol: True, _rp),
    PositionFamily("PR (slide, then revolute)", "PR", 2, lambda ch, tol: True, _pr),
    PositionFamily("slides (linear)", "PP", 1, _independent_slides, _slides),
    PositionFamily(
        "RRR with axes 2 ∥ 3 (shoulder by projection, elbow by distance)",
        "RRR",
        4,
        lambda ch, tol: ch.parallel(1, 2, tol) and not ch.parallel(0, 1, tol) and _nonzero_lever(ch, 2, tol),
        _rrr_parallel_23,
    ),
    PositionFamily(
        "RRR with axes 1 ∥ 2 (joint 3 by projection, elbow by distance)",
        "RRR",
        4,
        lambda ch, tol: ch.parallel(0, 1, tol) and not ch.parallel(1, 2, tol) and _nonzero_lever(ch, 2, tol),
        _rrr_parallel_12,
    ),
    PositionFamily(
        "RRR with axes 1 and 2 meeting (elbow by distance, spherical shoulder)",
        "RRR",
        4,
        lambda ch, tol: ch.intersect(0, 1, tol) and _nonzero_lever(ch, 2, tol),
        _rrr_intersecting_12,
    ),
    PositionFamily(
        "RRP with axes 1 and 2 meeting (slide by distance, spherical shoulder)",
        "RRP",
        4,
        lambda ch, tol: ch.intersect(0, 1, tol),
        _rrp_intersecting_12,
    ),
    PositionFamily("slides (linear)", "PPP", 1, _independent_slides, _slides),
    *[
        PositionFamily("SCARA: slide along the parallel axes, then planar 2R", sig, 2, _is_scara, _scara)
        for sig in ("RRP", "RPR", "PRR")
    ],
    *[
        PositionFamily(
            "one revolute and two slides (a line of slides, a distance, then the turn)",
            sig,
            2,
            _is_r_pp,
            _r_pp,
        )
        for sig in ("RPP", "PPR")
    ],
    PositionFamily(
        "PRP (a line of slide values, a point on it by the lengths, then the turn)", "PRP", 2, _is_prp, _prp
    ),
    PositionFamily(
        "RRP with axes 1 ∥ 2 and a slide across them (slide by projection, then planar 2R)",
        "RRP",
        2,
        _is_rrp_parallel_12,
        _rrp_parallel_12,
    ),
    PositionFamily(
        "RRR with axes 1 and 2 skew (elbow by Pieper's quartic, two projections)",
        "RRR",
        4,
        _skew_12,
        _rrr_general,
    ),
]


def find_position_family(ch: SubChain, tol: float) -> PositionFamily | None:
    for fam in POSITION_FAMILIES:
        if fam.signature == ch.signature and fam.match(ch, tol):
            return fam
    return None
