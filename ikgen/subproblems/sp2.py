"""Subproblem 2: rotate a vector onto a vector about two axes in turn.

Problem: find θ₁, θ₂ with rot(k₁, θ₁)·rot(k₂, θ₂)·v = w (k₁, k₂ unit axes, not parallel).

Derivation: rot(k₁, θ₁) keeps the component along k₁, so k₁ᵀ·rot(k₂, θ₂)·v = k₁·w: a projection
(subproblem 4) with up to two roots θ₂. Each fixes u = rot(k₂, θ₂)·v, and rot(k₁, θ₁)·u = w is
subproblem 1. A root of θ₂ that leaves |u| and |w| unequal about k₁ has no exact θ₁: the
acceptance test on the returned vector refuses it.

The discriminant. With s = k₁·k₂, α = k₂·v and β = k₁·w, subproblem 4's a² + b² − c² is
(1 − s²)(|v|² − α²) − (α·s − β)². Written so, a small angle θ₂ (the tool next to its singular
direction, where β² is nearly |w|²) loses half its digits: 1 − cos²θ₂ of a cosine rounded to 1.
Solutions need |v| = |w|, and with it the discriminant is

    (1 − s²)·|k₁ × w|² − (α − s·β)² = (F − G)(F + G),   F = √(1 − s²)·|k₁ × w|,   G = α − s·β,

whose factors are each computed to the rounding of their terms (a sum of squares where G ≡ 0, as
in a wrist with the tool direction across its second axis).

Used for pan-tilt heads (the sight line onto the target) and two-axis wrists (the tool direction).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import sympy as sp

from ..plan import PlanBuilder
from .rotation import axis_matrix, constant, rot
from .sp1 import sp1_rotate_onto
from .sp4 import sp4_projection


def sp2_rotate_onto(
    plan: PlanBuilder,
    first: sp.Symbol,
    second: sp.Symbol,
    k1: Sequence[float],
    k2: Sequence[float],
    v: sp.Matrix,
    w: sp.Matrix,
    *,
    scale: float,
    what: tuple[str, str],
) -> None:
    """Branch θ₂ (``second``) over k₁ᵀ·rot(k₂, θ₂)·v = k₁·w, then θ₁ (``first``) by subproblem 1."""
    axis1, axis2 = axis_matrix(k1), axis_matrix(k2)
    s = constant(float(np.dot(k1, k2)))
    beta = axis1.dot(w)
    across = sp.expand((1 - s**2) * sum(e**2 for e in axis1.cross(w)))  # F²
    G = sp.expand(axis2.dot(v) - s * beta)
    F = sp.sqrt(across)
    accurate = {"squares": across} if G == 0 else {"factors": [(F - G, scale), (F + G, scale)]}
    sp4_projection(plan, second, axis1, k2, v, beta, what=what[1], scale=scale, **accurate)
    sp1_rotate_onto(
        plan,
        first,
        k1,
        rot(k2, second) * v,
        w,
        what=what[0],
        scale=scale,
    )
