"""The least bend of a stretched or folded elbow that the next projection allows.

Problem: an elbow found by distance, |p23 + rot(h3, θ)·p3t| = |d|, followed by a projection on
axis 1 about axis 2, h1ᵀ·rot(h2, θ₂)·w = h1·d with w = p23 + rot(h3, θ)·p3t (an arm whose axes 1
and 2 meet). Where the target's distance lies within the rounding band of the elbow's extreme
(stretched or folded), the elbow is taken at its tangent θ*. If w* = w(θ*) lies along h2 (an SRS
arm's straight elbow, or a KUKA iiwa's held last joint), the projection then has no amplitude and
asks h1·d = (h2·w*)(h1·h2) of the target exactly; a target 1e-8 rad of bend from straight misses
that by more than its tolerance and was given no solution. Which bend does the target allow?

Equation: for θ = θ* ± δ, w's part off axis 2 grows as |h2 × w| = g·δ + O(δ²) with
g = |h2 × (h3 × rot(h3, θ*)·p3t)| (its part along h2 moves only at O(δ²), since |w| is extreme at
θ*). The projection's amplitude is √(1 − s²)·|h2 × w| (s = h1·h2) and must reach its offset
c₂ = (h2·w*)·s − h1·d, so

    δ_min = |c₂| / (√(1 − s²)·g),    root = r·δ_min·(1 + K·δ_min),

r = √(a² + b²) of the elbow's a·sin θ + b·cos θ + c = 0 (whose roots θ* ± γ have γ ≈ root/r next
to the tangent). K bounds the second-order terms twice over, so that the amplitude reaches c₂ on
both branches θ* ± γ: with e₁ = h3 × a, e₂ = h3 × e₁ (a = rot(h3, θ*)·p3t), |h2 × w| =
g·δ·(1 ± κδ/2) with κ = (h2 × e₁)·(h2 × e₂)/g², and c₂ moves by s·(h2·e₂)·δ²/2, so
K = |κ| + |s·(h2·e₂)|/(g·√(1 − s²)). A bend a little past the least only splits the projection's
double root; the projection still holds exactly there.

The elbow is taken that far off its tangent: the distance it then misses is of the order of the
band (the true bend is at least δ_min and is itself within the band), and the projection next is
at its own tangent, so the candidate is exact to the band's rounding.
"""

from __future__ import annotations

import math

import numpy as np
import sympy as sp

from ..kinematics import rot as rot_numeric
from .rotation import axis_matrix, constant
from .sp3 import distance_coefficients


def least_bend_roots(
    h1: np.ndarray,
    h2: np.ndarray,
    h3: np.ndarray,
    p23: np.ndarray,
    p3t: np.ndarray,
    d: sp.Matrix,
    *,
    tol: float,
    margin: float,
) -> tuple[sp.Basic, sp.Basic] | None:
    """The elbow's root at its tangent (see the module), for the stretched tangent (c < 0) and the
    folded one (c > 0) of the elbow's trig-linear equation: 0 where w* does not lie along h2 (the
    projection keeps its amplitude there), None where neither does. ``tol`` is a length; ``margin``, a
    length added to |c₂| (the amplitude then clears c₂ by more than the rounding of both)."""
    h1, h2, h3, p23, p3t = (np.asarray(x, dtype=float) for x in (h1, h2, h3, p23, p3t))
    # the elbow's equation, subproblem 3's with p1 = p3t, p2 = −p23 (robot numbers: a and b are too)
    a, b, _ = distance_coefficients(axis_matrix(h3), axis_matrix(p3t), axis_matrix(-p23), 0)
    a, b = float(a), float(b)
    r = math.hypot(a, b)
    s = float(h1 @ h2)
    phi = math.atan2(a, b)
    roots = []
    for tangent in (phi, phi + math.pi):  # θ = φ + atan2(0, −c): c < 0, then c > 0
        arm = rot_numeric(h3, tangent) @ p3t
        w = p23 + arm
        e1 = np.cross(h3, arm)
        e2 = np.cross(h3, e1)
        g = float(np.linalg.norm(np.cross(h2, e1)))
        if np.linalg.norm(np.cross(h2, w)) > tol or np.linalg.norm(w) <= tol or g <= tol or r <= tol**2:
            roots.append(sp.Integer(0))
            continue
        across = math.sqrt(1.0 - s * s) * g
        kappa = float(np.cross(h2, e1) @ np.cross(h2, e2)) / g**2
        second = abs(kappa) + abs(s * float(h2 @ e2)) / across
        offset = sp.Abs(sp.expand(constant(float(h2 @ w) * s) - axis_matrix(h1).dot(d))) + sp.Float(margin)
        roots.append(constant(r / across) * offset * (1 + constant(second / across) * offset))
    return None if all(x == 0 for x in roots) else (roots[0], roots[1])
