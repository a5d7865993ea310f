"""Orientation families: the last joints turn the tool into a known rotation.

Spherical wrist (three revolute axes h4, h5, h6 through one point, h4 ∦ h5 ∦ h6): the target is
R_w = rot4·rot5·rot6, known once the arm joints are.

1. h4ᵀ R_w h6 = h4ᵀ rot5 h6 (rot4 keeps h4, rot6 keeps h6): q5 by projection (SP4), 2 solutions.
   For a ZYZ/XYX wrist (h4 ∥ h6 ⟂ h5) this is cos q5 = h4ᵀ R_w h6. When h5 ⟂ h4 and h5 ⟂ h6
   (every orthogonal wrist) a² + b² = 1 and the discriminant 1 − (h4ᵀ v)², v = R_w h6, equals
   |h4 × v|²: a sum of squares, so q5 keeps its digits next to the singularity q5 = 0.
2. rot4·(rot5 h6) = R_w h6: q4 by SP1. Free when rot5 h6 ∥ h4 (q5 = 0 on a ZYZ wrist).
3. rot6·x = rot5ᵀ rot4ᵀ R_w x for a fixed x ⟂ h6: q6 by SP1 (never degenerate), so on the singular
   family q6 follows the representative q4 and the pair still reproduces the pose.

Single axis (the last joint of a planar arm): rot_n·x = R_w x for x ⟂ h_n, by SP1.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..plan import PlanBuilder
from ..subproblems.rotation import rot
from ..subproblems.sp1 import sp1_rotate_onto
from ..subproblems.sp4 import sp4_projection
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
    kw = [{"scale": 1.0, "free_value": ch.free_values[i], "joint_index": ch.indices[i]} for i in range(3)]
    target_h6 = R_w * vec(h6)
    squares = None
    if abs(h5 @ h4) < 1e-12 and abs(h5 @ h6) < 1e-12:
        squares = sum(e**2 for e in vec(h4).cross(target_h6))
    sp4_projection(
        plan,
        q5,
        h4,
        h5,
        vec(h6),
        vec(h4).dot(target_h6),
        what="middle wrist angle: h4ᵀ R h6 = h4ᵀ rot5 h6",
        squares=squares,
        **kw[1],
    )
    sp1_rotate_onto(plan, q4, h4, rot(h5, q5) * vec(h6), target_h6, what="first wrist angle", **kw[0])
    x = perpendicular(h6)
    lhs = rot(h5, -q5) * rot(h4, -q4) * (R_w * vec(x))
    sp1_rotate_onto(plan, q6, h6, vec(x), lhs, what="last wrist angle", **kw[2])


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
        free_value=ch.free_values[0],
        joint_index=ch.indices[0],
    )
