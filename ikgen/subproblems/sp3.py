"""Subproblem 3: a rotated point at a given distance from a point.

Problem: find θ with |rot(k, θ)·p1 − p2|² = δ².

Derivation: expanding the square, |p1|² + |p2|² − 2·p2ᵀ rot(k, θ) p1 = δ². By Rodrigues,
p2ᵀ rot(k, θ) p1 = sin θ·k·(p1 × p2) + cos θ·(p1·p2 − (k·p1)(k·p2)) + (k·p1)(k·p2), which is
linear in sin θ and cos θ: the trig-linear equation with

    a = −2 k·(p1 × p2),   b = −2 (p1·p2 − (k·p1)(k·p2)),
    c = |p1|² + |p2|² − 2 (k·p1)(k·p2) − δ².

This is the elbow of every arm (the law of cosines) and the planar 2R closed form.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from ..plan import PlanBuilder
from .rotation import axis_matrix
from .trig_linear import solve_trig_linear


def sp3_distance(
    plan: PlanBuilder,
    theta: sp.Symbol,
    k: Sequence[float],
    p1: sp.Matrix,
    p2: sp.Matrix,
    delta_squared: sp.Basic,
    *,
    scale: float,
    free_value: float,
    joint_index: int,
    what: str = "",
) -> None:
    """Branch θ over the solutions of |rot(k, θ)·p1 − p2|² = δ²."""
    kv = axis_matrix(k)
    kp1, kp2 = kv.dot(p1), kv.dot(p2)
    a = -2 * kv.dot(p1.cross(p2))
    b = -2 * (p1.dot(p2) - kp1 * kp2)
    c = p1.dot(p1) + p2.dot(p2) - 2 * kp1 * kp2 - delta_squared
    solve_trig_linear(
        plan,
        theta,
        sp.expand(a),
        sp.expand(b),
        sp.expand(c),
        scale=scale,
        free_value=free_value,
        joint_index=joint_index,
        what=what or "distance |rot(h, θ)·p1 − p2| = δ (subproblem 3)",
    )
