"""Orientation families: the last joints turn the tool into a known rotation.

Spherical wrist (three revolute axes h4, h5, h6 through one point, h4 ∦ h5 ∦ h6): the target is
R_w = rot4·rot5·rot6, known once the arm joints are.

1. h4ᵀ R_w h6 = h4ᵀ rot5 h6 (rot4 keeps h4, rot6 keeps h6): q5 by projection (SP4), 2 solutions.
   For a ZYZ/XYX wrist (h4 ∥ h6 ⟂ h5) this is cos q5 = h4ᵀ R_w h6. The discriminant is written
   with |h4 × R_w h6| (``accurate_discriminant``; for an orthogonal wrist, h5 ⟂ h4 and h5 ⟂ h6, the
   sum of squares |h4 × R_w h6|²), so q5 keeps its digits next to the singularity q5 = 0, on a
   wrist whose axes are a little off square too.
2. rot4·(rot5 h6) = R_w h6: q4 by SP1. Free when rot5 h6 ∥ h4 (q5 = 0 on a ZYZ wrist).
3. rot6·x = rot5ᵀ rot4ᵀ R_w x for a fixed x ⟂ h6: q6 by SP1 (never degenerate), so on the singular
   family q6 follows the representative q4 and the pair still reproduces the pose.

Single axis (the last joint of a planar arm): rot_n·x = R_w x for x ⟂ h_n, by SP1.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..plan import PlanBuilder, trig_names
from ..subproblems.rotation import rot
from ..subproblems.sp1 import sp1_rotate_onto
from ..subproblems.sp4 import accurate_discriminant, projection_coefficients, sp4_projection
from ..subproblems.trig_linear import trig_linear_roots
from .chain import SubChain, vec


def perpendicular(h: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to h: the base axis least aligned with h, crossed with it."""
    e = np.eye(3)[int(np.argmin(np.abs(h)))]
    x = np.cross(h, e)
    return x / np.linalg.norm(x)


def is_spherical_wrist(ch: SubChain, tol: float) -> bool:
    from ..analysis import common_point

    if ch.signature != "RRR":
        return False
    if ch.parallel(0, 1, tol) or ch.parallel(1, 2, tol):
        return False
    _, worst = common_point(ch.O, ch.H)
    return worst <= tol


def spherical_wrist(plan: PlanBuilder, ch: SubChain, R_w: sp.Matrix) -> None:
    q4, q5, q6 = ch.q
    h4, h5, h6 = ch.H
    kw = [{"scale": 1.0} for i in range(3)]
    target_h6 = R_w * vec(h6)
    accurate = accurate_discriminant(h4, h5, vec(h6), target_h6, scale=1.0)
    if flips(ch):
        _flipping_wrist(plan, ch, R_w, target_h6, accurate, kw)
        return
    sp4_projection(
        plan,
        q5,
        h4,
        h5,
        vec(h6),
        vec(h4).dot(target_h6),
        what="middle wrist angle: h4ᵀ R h6 = h4ᵀ rot5 h6",
        **accurate,
        **kw[1],
    )
    _outer_angles(plan, ch, R_w, q4, q5, q6, kw)


def flips(ch: SubChain) -> bool:
    """h4 ∥ h6 ⟂ h5 (a ZYZ/XYX-type wrist): the second wrist solution is the flip of the first,
    (q4 + π, q5′, q6 + π), because rot(h4, π)·rot(h5, θ)·rot(h4, π) = rot(h5, −θ) for h5 ⟂ h4."""
    h4, h5, h6 = ch.H
    return abs(h5 @ h4) < 1e-12 and abs(abs(h4 @ h6) - 1.0) < 1e-12


def _outer_angles(plan: PlanBuilder, ch: SubChain, R_w: sp.Matrix, q4, q5, q6, kw) -> None:
    """q4 from rot4·(rot5 h6) = R_w h6, then q6 from rot6·x = rot5ᵀ rot4ᵀ R_w x (both subproblem 1)."""
    h4, h5, h6 = ch.H
    sp1_rotate_onto(plan, q4, h4, rot(h5, q5) * vec(h6), R_w * vec(h6), what="first wrist angle", **kw[0])
    x = perpendicular(h6)
    lhs = rot(h5, -q5) * rot(h4, -q4) * (R_w * vec(x))
    sp1_rotate_onto(plan, q6, h6, vec(x), lhs, what="last wrist angle", **kw[2])


def _flipping_wrist(plan: PlanBuilder, ch: SubChain, R_w: sp.Matrix, target_h6, accurate, kw) -> None:
    """Solve the first wrist branch, and get the second by the flip (one SP1 pair, not two)."""
    q4, q5, q6 = ch.q
    h4, h5, h6 = ch.H
    roots = trig_linear_roots(
        plan,
        q5,
        *projection_coefficients(h4, h5, vec(h6), vec(h4).dot(target_h6)),
        what="middle wrist angle: h4ᵀ R h6 = h4ᵀ rot5 h6",
        **accurate,
        **kw[1],
    )
    first = [plan.fresh_joint(f"{q}_a", q) for q in ch.q]
    plan.assign(first[1], roots.angles[0], roots.sines[0], roots.cosines[0])
    _outer_angles(plan, ch, R_w, first[0], first[1], first[2], kw)
    plan.explain(
        "second wrist solution by the flip (h4 ∥ h6 ⟂ h5): (q4 + π, the other q5, q6 + π)",
    )
    companions = {}
    for q, a in ((q4, first[0]), (q6, first[2])):
        sa, ca = trig_names(a)
        s, c = trig_names(q)
        companions.update({q: [a, a + sp.pi], s: [sa, -sa], c: [ca, -ca]})
    s5, c5 = trig_names(q5)
    s5a, c5a = trig_names(first[1])
    companions.update({s5: [s5a, roots.sines[1]], c5: [c5a, roots.cosines[1]]})
    free_q4 = plan.free_flags.get(ch.indices[0], sp.false)
    if free_q4 is not sp.false:  # where q4 is free, the flip is a member of the same family: list it once
        flipped = plan.fresh(f"flipped_{q5}")
        companions[flipped] = [sp.Integer(0), sp.Integer(1)]
    plan.branch_together(q5, [first[1], roots.angles[1]], companions)
    if free_q4 is not sp.false:
        plan.guard(sp.Or(sp.Not(free_q4), flipped < sp.Rational(1, 2)))


def single_axis(plan: PlanBuilder, ch: SubChain, R_w: sp.Matrix) -> None:
    (q,) = ch.q
    x = perpendicular(ch.H[0])
    sp1_rotate_onto(
        plan,
        q,
        ch.H[0],
        vec(x),
        R_w * vec(x),
        what="last joint from the heading",
        scale=1.0,
    )
