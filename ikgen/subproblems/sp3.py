"""Subproblem 3: a rotated point at a given distance from a point.

Problem: find θ with |rot(k, θ)·p1 − p2|² = δ².

Derivation: expanding the square, |p1|² + |p2|² − 2·p2ᵀ rot(k, θ) p1 = δ². By Rodrigues,
p2ᵀ rot(k, θ) p1 = sin θ·k·(p1 × p2) + cos θ·(p1·p2 − (k·p1)(k·p2)) + (k·p1)(k·p2), which is
linear in sin θ and cos θ: the trig-linear equation with

    a = −2 k·(p1 × p2),   b = −2 (p1·p2 − (k·p1)(k·p2)),
    c = |p1|² + |p2|² − 2 (k·p1)(k·p2) − δ².

This is the elbow of every arm (the law of cosines) and the planar 2R closed form.

Discriminant: with ρᵢ = |k × pᵢ| (the distances of the points from the axis) and h = k·(p1 − p2),
a² + b² = (2ρ1ρ2)² and c = ρ1² + ρ2² + h² − δ², so

    a² + b² − c² = (δ² − m²)·(M² − δ²),    m² = h² + (ρ1 − ρ2)²,   M² = h² + (ρ1 + ρ2)²,

the distances δ = m (folded: the inner boundary) and δ = M (stretched) where the two branches meet.
Written as the difference a² + b² − c² it is rounded to ε·(a² + b² + c²): next to the singular
family δ = m = 0 (equal links, a target at the shoulder) that noise is larger than the
discriminant itself (4δ²ρ² for δ ≲ 1e-7·ρ), whose root, and the elbow angle, would be lost. Each
factor is rounded only to ε times its own terms, so the roots keep their digits at any distance.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import sympy as sp

from ..plan import PlanBuilder
from .rotation import axis_matrix, cross3
from .trig_linear import solve_trig_linear


def distance_factors(
    plan: PlanBuilder, k: sp.Matrix, p1: sp.Matrix, p2: sp.Matrix, delta_squared: sp.Basic, scale: float
) -> list[tuple[sp.Basic, sp.Basic]]:
    """The factors (δ² − m², M² − δ²) of the discriminant, each with the size of its rounding noise."""
    if all(e.is_Number for e in (*p1, *p2)):
        # robot numbers: m² and M² once, in floating point, from the same constants as a, b and c
        kf = [float(e) for e in k]
        u, v = [float(e) for e in p1], [float(e) for e in p2]
        rho1 = math.hypot(*cross3(kf, u))
        rho2 = math.hypot(*cross3(kf, v))
        h = sum(x * (y - z) for x, y, z in zip(kf, u, v, strict=True))
        m2 = sp.Float(h * h + (rho1 - rho2) ** 2)
        big = sp.Float(h * h + (rho1 + rho2) ** 2)
        inner_noise = sp.Integer(0)
    else:
        # |k × p|² as a sum of squares (no cancellation), then the distances from the axis
        rho1 = sp.sqrt(plan.let("rho1_sq", sum(e**2 for e in k.cross(p1))))
        rho2 = sp.sqrt(plan.let("rho2_sq", sum(e**2 for e in k.cross(p2))))
        h = plan.let("height", sp.expand(k.dot(p1 - p2)))
        m2 = plan.let("m_sq", h**2 + (rho1 - rho2) ** 2)
        big = plan.let("big_m_sq", h**2 + (rho1 + rho2) ** 2)
        # m² from varying points: ρ1 − ρ2 and h carry ε·ρ each, so m² carries about ε·m·M
        inner_noise = 2 * sp.sqrt(m2 * big)
    dd = plan.let("dist_sq", delta_squared)
    # δ² is read from a target that is itself rounded to about ε·L (L = √scale, the arm's size): δ²
    # carries 2δ·ε·L of it. A target that close to the boundary (outside by up to ~1e-14·L) is taken at
    # the tangent, where its residual is that distance; without it a folded target δ ≈ m ≪ L would be
    # lost for a rounding of the input that the acceptance test does not even see
    target_noise = sp.sqrt(dd * scale)
    return [(dd - m2, dd + m2 + inner_noise + target_noise), (big - dd, big + dd + target_noise)]


def distance_coefficients(
    k: sp.Matrix, p1: sp.Matrix, p2: sp.Matrix, delta_squared: sp.Basic
) -> tuple[sp.Basic, sp.Basic, sp.Basic]:
    """(a, b, c) of |rot(k, θ)·p1 − p2|² = δ² written as a·sin θ + b·cos θ + c = 0 (see the module)."""
    kp1, kp2 = k.dot(p1), k.dot(p2)
    a = -2 * k.dot(p1.cross(p2))
    b = -2 * (p1.dot(p2) - kp1 * kp2)
    c = p1.dot(p1) + p2.dot(p2) - 2 * kp1 * kp2 - delta_squared
    return sp.expand(a), sp.expand(b), sp.expand(c)


def sp3_distance(
    plan: PlanBuilder,
    theta: sp.Symbol,
    k: Sequence[float],
    p1: sp.Matrix,
    p2: sp.Matrix,
    delta_squared: sp.Basic,
    *,
    scale: float,
    free_value: float | None = None,
    joint_index: int | None = None,
    what: str = "",
    tangent_roots: tuple[sp.Basic, sp.Basic] | None = None,
) -> None:
    """Branch θ over the solutions of |rot(k, θ)·p1 − p2|² = δ² (``tangent_roots``: see
    ``solve_trig_linear``)."""
    kv = axis_matrix(k)
    a, b, c = distance_coefficients(kv, p1, p2, delta_squared)
    solve_trig_linear(
        plan,
        theta,
        a,
        b,
        c,
        scale=scale,
        free_value=free_value,
        joint_index=joint_index,
        what=what or "distance |rot(h, θ)·p1 − p2| = δ (subproblem 3)",
        factors=distance_factors(plan, kv, p1, p2, delta_squared, scale),
        tangent_roots=tangent_roots,
    )
