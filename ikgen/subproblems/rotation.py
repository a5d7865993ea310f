"""Symbolic rotations about constant axes.

Rodrigues' formula: rot(k, θ) = cos θ·I + sin θ·[k]× + (1 − cos θ)·k kᵀ, for a unit axis k.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp


def skew(k: Sequence[float]) -> sp.Matrix:
    """[k]×, the matrix with [k]× v = k × v."""
    return sp.Matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])


def constant(x: float) -> sp.Basic:
    """A robot number as sympy: tiny values become an exact 0 and whole numbers exact integers, so
    products with unit axes stay short (no ``1.0*x`` or ``0.0*y`` terms)."""
    x = float(f"{float(x):.15g}")  # 0.10000000000000009 (conversion noise) -> 0.1
    if abs(x) < 1e-14:
        return sp.Integer(0)
    if x == round(x) and abs(x) < 1e6:
        return sp.Integer(int(round(x)))
    return sp.Float(x)


def axis_matrix(k: Sequence[float]) -> sp.Matrix:
    """A constant vector (an axis, an offset) as a sympy column of ``constant`` entries."""
    return sp.Matrix([constant(c) for c in k])


def cross3(a: Sequence[float], b: Sequence[float]) -> tuple[float, float, float]:
    """a × b of two numeric 3-vectors (robot numbers folded into a constant once)."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def rot(k: Sequence[float], theta: sp.Basic) -> sp.Matrix:
    """rot(k, θ) = cos θ·I + sin θ·[k]× + (1 − cos θ)·k kᵀ."""
    kv = axis_matrix(k)
    c, s = sp.cos(theta), sp.sin(theta)
    return c * sp.eye(3) + s * skew(kv) + (1 - c) * (kv * kv.T)


def trig_coefficients(expr: sp.Basic, theta: sp.Symbol) -> tuple[sp.Basic, sp.Basic, sp.Basic]:
    """Split an expression linear in sin θ and cos θ into (a, b, c) with expr = a sin θ + b cos θ + c."""
    s, c = sp.sin(theta), sp.cos(theta)
    e = sp.expand(expr)
    a = e.coeff(s)
    b = e.coeff(c)
    rest = sp.expand(e - a * s - b * c)
    if rest.has(theta) or a.has(theta) or b.has(theta):
        raise ValueError(f"expression is not linear in sin/cos of {theta}: {expr}")
    return a, b, rest


def rot_cs(k, cos_t: sp.Basic, sin_t: sp.Basic) -> sp.Matrix:
    """rot(k, θ) from cos θ and sin θ: cos θ·I + sin θ·[k]× + (1 − cos θ)·k kᵀ."""
    kv = axis_matrix(k)
    K = skew(kv)
    return cos_t * sp.eye(3) + sin_t * K + (1 - cos_t) * (kv * kv.T)
