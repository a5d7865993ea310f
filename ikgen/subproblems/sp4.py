"""Subproblem 4: a rotated point with a given projection on a direction.

Problem: find θ with hᵀ·rot(k, θ)·p = δ (k a unit axis; h and p vectors, either may depend on
the pose).

Derivation: by Rodrigues, hᵀ rot(k, θ) p = sin θ·hᵀ(k × p) + cos θ·hᵀ(p − (k·p)k) + (k·p)(h·k),
so the trig-linear equation with

    a = hᵀ(k × p),   b = hᵀp − (k·p)(h·k),   c = (k·p)(h·k) − δ.

Used for the shoulder of arms whose next two axes are parallel (the component along them is
invariant) and for the middle wrist angle (hᵀ R h′ fixes it).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import sympy as sp

from ..plan import PlanBuilder
from .rotation import axis_matrix, constant
from .trig_linear import solve_trig_linear


def projection_coefficients(
    h: Sequence[float] | sp.Matrix, k: Sequence[float], p: sp.Matrix, delta: sp.Basic
) -> tuple[sp.Basic, sp.Basic, sp.Basic]:
    """(a, b, c) of hᵀ·rot(k, θ)·p = δ written as a·sin θ + b·cos θ + c = 0."""
    hv = h if isinstance(h, sp.MatrixBase) else axis_matrix(h)
    kv = axis_matrix(k)
    kp = kv.dot(p)
    hk = hv.dot(kv)
    return sp.expand(hv.dot(kv.cross(p))), sp.expand(hv.dot(p) - kp * hk), sp.expand(kp * hk - delta)


def accurate_discriminant(
    h: Sequence[float], k: Sequence[float], p: sp.Matrix, w: sp.Matrix, *, scale: float
) -> dict:
    """The discriminant of hᵀ·rot(k, θ)·p = hᵀ·w where |p| = |w| (h, k unit axes, not parallel), in
    the form that keeps its digits, as ``squares`` or ``factors`` for ``solve_trig_linear``.

    With s = h·k, α = k·p and β = h·w, a² + b² − c² = (1 − s²)(|p|² − α²) − (α·s − β)². Next to a
    tangent (a wrist next to its singular direction, where β² is nearly |w|²) that difference of
    near-equal numbers loses half its digits. With |p| = |w| it is

        (1 − s²)·|h × w|² − (α − s·β)² = (F − G)(F + G),   F = √(1 − s²)·|h × w|,   G = α − s·β,

    whose factors are each computed to the rounding of their terms; a sum of squares where G ≡ 0
    (h ⟂ k ⟂ p: the usual wrist)."""
    hv, kv = axis_matrix(h), axis_matrix(k)
    s = constant(float(np.dot(h, k)))
    across = (1 - s**2) * sum(sp.expand(e) ** 2 for e in hv.cross(w))  # F², a sum of squares (kept so)
    G = sp.expand(kv.dot(p) - s * hv.dot(w))
    G = G.xreplace({x: 0 for x in G.atoms(sp.Float) if abs(x) < 1e-12})  # axes square to rounding
    if G == 0:
        return {"squares": across}
    F = sp.sqrt(across)
    return {"factors": [(F - G, scale), (F + G, scale)]}


def sp4_projection(
    plan: PlanBuilder,
    theta: sp.Symbol,
    h: Sequence[float] | sp.Matrix,
    k: Sequence[float],
    p: sp.Matrix,
    delta: sp.Basic,
    *,
    scale: float,
    free_value: float | sp.Basic | tuple | None = None,
    joint_index: int | None = None,
    what: str = "",
    squares: sp.Basic | None = None,
    factors: list[tuple[sp.Basic, sp.Basic]] | None = None,
) -> None:
    """Branch θ over the solutions of hᵀ·rot(k, θ)·p = δ (``squares``, ``factors``: a caller's better
    form of the discriminant, see ``solve_trig_linear``)."""
    a, b, c = projection_coefficients(h, k, p, delta)
    solve_trig_linear(
        plan,
        theta,
        a,
        b,
        c,
        scale=scale,
        free_value=free_value,
        joint_index=joint_index,
        what=what or "projection hᵀ·rot(k, θ)·p = δ (subproblem 4)",
        squares=squares,
        factors=factors,
    )
