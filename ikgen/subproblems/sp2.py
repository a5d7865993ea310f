"""Subproblem 2: rotate a vector onto a vector about two axes in turn.

Problem: find θ₁, θ₂ with rot(k₁, θ₁)·rot(k₂, θ₂)·v = w (k₁, k₂ unit axes, not parallel).

Derivation: rot(k₁, θ₁) keeps the component along k₁, so k₁ᵀ·rot(k₂, θ₂)·v = k₁·w: a projection
(subproblem 4) with up to two roots θ₂. Each fixes u = rot(k₂, θ₂)·v, and rot(k₁, θ₁)·u = w is
subproblem 1. A root of θ₂ that leaves |u| and |w| unequal about k₁ has no exact θ₁: the
acceptance test on the returned vector refuses it.

The discriminant is written in the form that keeps its digits next to a tangent (the tool next to
its singular direction): it needs |v| = |w|, which solutions need anyway (``accurate_discriminant``).

Used for pan-tilt heads (the sight line onto the target) and two-axis wrists (the tool direction).
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from ..plan import PlanBuilder
from .rotation import axis_matrix, rot
from .sp1 import sp1_rotate_onto
from .sp4 import accurate_discriminant, sp4_projection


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
    accurate = accurate_discriminant(k1, k2, v, w, scale=scale)
    sp4_projection(plan, second, k1, k2, v, axis_matrix(k1).dot(w), what=what[1], scale=scale, **accurate)
    sp1_rotate_onto(
        plan,
        first,
        k1,
        rot(k2, second) * v,
        w,
        what=what[0],
        scale=scale,
    )
