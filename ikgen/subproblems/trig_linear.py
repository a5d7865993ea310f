"""Trig-linear equation: a·sin θ + b·cos θ + c = 0.

Problem: find every θ with a sin θ + b cos θ + c = 0 for known a, b, c.

Derivation: write (a, b) = r·(sin φ, cos φ) with r = √(a² + b²), φ = atan2(a, b). The equation
becomes r·cos(θ − φ) = −c, so cos(θ − φ) = −c/r and sin(θ − φ) = ±√(r² − c²)/r:

    θ = atan2(a, b) ± atan2(√(a² + b² − c²), −c)

Cases: a² + b² − c² < 0: no solution; = 0: one (the two branches meet: a singular pose);
> 0: two. When r = 0 the equation reads c = 0: every θ solves it if c = 0 (θ is free: an infinite
family, the representative value is used), none if c ≠ 0.

Paden–Kahan subproblems 3 (distance) and 4 (projection) reduce to this equation; so do the planar
2R law of cosines (a = 0) and the shoulder and wrist angles of most arms.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

from ..plan import PlanBuilder, ratio
from . import TANGENT_TOL


@dataclass
class Roots:
    """The two roots θ = φ ± γ, each with its sine and cosine (expressions in emitted names)."""

    angles: list[sp.Basic]
    sines: list[sp.Basic]
    cosines: list[sp.Basic]


def solve_trig_linear(
    plan: PlanBuilder,
    theta: sp.Symbol,
    a: sp.Basic,
    b: sp.Basic,
    c: sp.Basic,
    *,
    scale: float,
    free_value: float | sp.Basic | tuple | None = None,
    joint_index: int | None = None,
    what: str = "",
    squares: sp.Basic | None = None,
    factors: list[tuple[sp.Basic, sp.Basic]] | None = None,
    tangent_roots: tuple[sp.Basic, sp.Basic] | None = None,
) -> None:
    """Emit the steps that branch ``theta`` over the roots of a·sin θ + b·cos θ + c = 0.

    ``scale`` is the typical size of a, b and c (used for the relative tolerances). ``squares``, when
    the caller knows one, is a sum of squares equal to a² + b² − c² on valid inputs: it has no
    cancellation, so a root near the tangent keeps all its digits (instead of √ε of them).
    ``factors``, when the caller knows them, are pairs (f, size) with a² + b² − c² = Π f, each f
    computed with a rounding error of about ε·size: the discriminant is zero (a tangent) where one
    factor is, and each factor is judged against its own noise (see ``sp3_distance``).
    ``tangent_roots`` (with ``factors``), when the caller knows them, are the roots to take at a
    tangent where c < 0 and where c > 0 instead of 0 (the least bend a later step needs, see
    ``least_bend_roots``).
    """
    roots = trig_linear_roots(
        plan,
        theta,
        a,
        b,
        c,
        scale=scale,
        free_value=free_value,
        joint_index=joint_index,
        what=what,
        squares=squares,
        factors=factors,
        tangent_roots=tangent_roots,
    )
    plan.branch(theta, roots.angles, roots.sines, roots.cosines)


def trig_linear_roots(
    plan: PlanBuilder,
    theta: sp.Symbol,
    a: sp.Basic,
    b: sp.Basic,
    c: sp.Basic,
    *,
    scale: float,
    free_value: float | sp.Basic | tuple | None = None,
    joint_index: int | None = None,
    what: str = "",
    squares: sp.Basic | None = None,
    factors: list[tuple[sp.Basic, sp.Basic]] | None = None,
    tangent_roots: tuple[sp.Basic, sp.Basic] | None = None,
) -> Roots:
    """Emit the steps up to the roots of a·sin θ + b·cos θ + c = 0 (guards, flags) and return them,
    for a caller that branches itself (see ``solve_trig_linear``). ``joint_index`` and ``free_value``
    default to the plan's registration of ``theta``; a symbolic ``free_value`` is one the caller
    derived (a free angle that keeps the arm in reach, ``keep_in_reach``), a tuple one per root."""
    if joint_index is None:
        joint_index, free_value = plan.joint_of(theta)
    name = str(theta)
    plan.explain(
        f"{name}: {what or 'trig-linear equation'}",
        sp.Eq(a * sp.sin(theta) + b * sp.cos(theta) + c, 0),
        _closed_form(theta, a, b, c),
    )
    a = plan.let(f"a_{name}", a)
    b = plan.let(f"b_{name}", b)
    c = plan.let(f"c_{name}", c)
    r2 = plan.let(f"r2_{name}", a**2 + b**2)
    zero = (plan.degenerate_tol * scale) ** 2
    free = plan.let_flag(f"free_{name}", r2 <= zero)
    if free is not sp.false:
        plan.mark_free(joint_index, free)
        # r = 0: the equation is c = 0; a non-zero c leaves no solution on this branch.
        plan.guard(sp.Or(sp.Not(free), sp.Abs(c) <= plan.degenerate_tol * scale))
    if factors is not None:
        # Π f with each factor named: the discriminant is as accurate as its factors, and a factor
        # within its own rounding noise of zero is a tangent (two branches meet), set to exactly zero
        named = [(plan.let(f"disc_{name}", f), size) for f, size in factors]
        tol = plan.tangent_tol
        inside = sp.And(*[f >= -PROBE * tol * size for f, size in named])
        plan.guard(sp.Or(free, inside) if free is not sp.false else inside)
        tight = plan.let_flag(
            f"tangent_{name}",
            sp.And(sp.Not(free), sp.Or(*[sp.Abs(f) <= tol * size for f, size in named])),
        )
        plan.singular_flags.append(tight)
        # followed below the band (PROBE): flagged, so the runtime recovers it on the true model
        below = sp.Or(*[f < -tol * size for f, size in named])
        probe = plan.let_flag(f"probe_{name}", below)
        plan.singular_flags.append(probe)
        product = sp.Mul(*[sp.Max(f, 0) for f, _ in named])
        root, near = _root(plan, tight, sp.sqrt(product)), sp.false
        if tangent_roots is not None and plan.tangent_tol <= TANGENT_TOL:
            # next to a tangent the distance gives the root only to √(its noise), while a later step
            # needs at least the caller's least one: that one at the tangent, and the larger near it
            least = sp.Piecewise((tangent_roots[0], c < 0), (tangent_roots[1], True))
            near = plan.let_flag(f"near_{name}", sp.Or(*[f <= NEAR * tol * size for f, size in named]))
            root = sp.Piecewise(
                (least, tight), (sp.Max(sp.sqrt(product), least), near), (sp.sqrt(product), True)
            )
        root = plan.let(f"root_{name}", root)
    else:
        if squares is None:
            disc = plan.let(f"disc_{name}", r2 - c**2)
            # relative to the terms the difference is taken of (their rounding noise is ε·(r² + c²)),
            # not to the robot's size: a shoulder next to its singular family has r² ≪ scale², and two
            # genuine roots
            tangent = plan.tangent_tol * (r2 + c**2)
            if plan.tangent_tol > TANGENT_TOL:
                # a snapped model: its poses are off by about the band, which moves c (and a, b) by
                # that much, so the discriminant by the band times sqrt(r² + c²), not times r² + c²
                tangent = sp.Max(tangent, plan.tangent_tol * scale * sp.sqrt(r2 + c**2))
        else:
            disc = plan.let(f"disc_{name}", squares)
            tangent = (plan.degenerate_tol * scale) ** 2
        wide = tangent if squares is not None else PROBE * tangent  # (a sum of squares is never below 0)
        plan.guard(sp.Or(free, disc >= -wide) if free is not sp.false else disc >= -wide)
        tight = plan.let_flag(f"tangent_{name}", sp.And(sp.Not(free), sp.Abs(disc) <= tangent))
        plan.singular_flags.append(tight)
        probe = near = sp.false
        if squares is None:  # followed below the band (PROBE): flagged, so the runtime recovers it
            probe = plan.let_flag(f"probe_{name}", disc < -tangent)
            plan.singular_flags.append(probe)
        root = plan.let(f"root_{name}", _root(plan, tight, sp.sqrt(sp.Max(disc, 0))))
    phi = plan.let(f"phi_{name}", sp.atan2(a, b))
    # with c ≡ 0 (a projection with no offset) γ = atan2(root, 0) = π/2 wherever root > 0
    gamma = plan.let(f"gamma_{name}", sp.Float(math.pi / 2) if c == 0 else sp.atan2(root, -c))
    # sin/cos of θ = φ ± γ without trigonometric calls: sin φ = a/r, cos φ = b/r, cos γ = −c/r,
    # sin γ = root/r, so sin θ = (−a·c ± b·root)/r², cos θ = (−b·c ∓ a·root)/r².
    inv = 1 / sp.Max(r2, 1e-300)
    if not r2.is_Number or tangent_roots is not None:
        # Where the root was set (at a tangent, below the band, or to a caller's least root)
        # root² + c² is not r²: dividing by r·√(root² + c²) there keeps sin² + cos² = 1 and
        # θ = φ ± γ exactly. It matters next to a small amplitude: a projection with almost none
        # would get a rotation that is not one, and an elbow set to its least bend a rotation whose
        # error (the band, times the arm's length) is a large part of the little the bend moves the
        # next axis.
        # (+1e-300: no division by zero where r, root and c all vanish; nothing changes elsewhere)
        normalised = 1 / sp.sqrt(r2 * (root**2 + c**2) + sp.Float(1e-300))
        if r2.is_Number:
            normalised = sp.Float(1 / math.sqrt(max(float(r2), 1e-300))) / sp.sqrt(
                root**2 + c**2 + sp.Float(1e-300)
            )
        inv = sp.Piecewise((normalised, sp.Or(tight, probe, near)), (inv, True))
    inv = plan.let(f"inv_r2_{name}", inv)
    options = [phi + gamma, phi - gamma]
    sines = [(-a * c + b * root) * inv, (-a * c - b * root) * inv]
    cosines = [(-b * c - a * root) * inv, (-b * c + a * root) * inv]
    if free is not sp.false:
        # one value for both branches, or (a caller's derived values) one per branch
        values = list(free_value) if isinstance(free_value, tuple) else [free_value, free_value]
        on_family = [_free_member(v) for v in values]
        options = [
            sp.Piecewise((fv, free), (o, True)) for (fv, _, _), o in zip(on_family, options, strict=True)
        ]
        sines = [sp.Piecewise((s, free), (v, True)) for (_, s, _), v in zip(on_family, sines, strict=True)]
        cosines = [
            sp.Piecewise((c, free), (v, True)) for (_, _, c), v in zip(on_family, cosines, strict=True)
        ]
    return Roots(options, sines, cosines)


def _free_member(value: float | sp.Basic) -> tuple:
    """(θ, sin θ, cos θ) of a free joint's value: a number, or an expression the caller derived."""
    if isinstance(value, sp.Basic) and not value.is_Number:
        return value, sp.sin(value), sp.cos(value)
    fv = float(value)
    return fv, math.sin(fv), math.cos(fv)


# How many tangent bands below zero a discriminant is still followed (flagged singular). A root pair
# can come out complex by more than the band where the discriminant's inputs carry more than their
# own rounding: on a snapped model its error, amplified by a later step next to a singularity; on an
# exact one the rounding of the steps before (a wrist whose fold meets the arm's angles: 1e-14 of
# the terms' size exceeded 1.3 times over). The candidate at the tangent is then polished
# (recovered) on the true model, or fails its residual and is dropped.
PROBE = 100.0

# How many tangent bands above zero a discriminant's root is still read as a caller's least root
# where that is larger (see ``tangent_roots``): there the root has under half its digits (1e-10 of
# the terms' size: a bend under about 1e-5 rad).
NEAR = 1e4


def _root(plan: PlanBuilder, tight: sp.Basic, root: sp.Basic) -> sp.Basic:
    """The root's half-angle term: 0 at a tangent. On an exact model a discriminant within its
    rounding of zero is the double root; on a snapped model the band is the model's error, and a
    positive discriminant in it keeps its two roots (two true solutions a fold apart, which the
    tangent would merge into one candidate between them), only a negative one is taken at the tangent.
    """
    if plan.tangent_tol > TANGENT_TOL:
        return root
    return sp.Piecewise((0, tight), (root, True))


def _closed_form(theta: sp.Symbol, a: sp.Basic, b: sp.Basic, c: sp.Basic) -> sp.Basic:
    """The closed form as a reader expects it: ±acos(−c/b) when a ≡ 0, π/2 ± acos(−c/a) when b ≡ 0."""
    pm = sp.Symbol("±")
    if a == 0:
        return sp.Eq(theta, pm * sp.acos(ratio(-c, b)))
    if b == 0:
        return sp.Eq(theta, sp.pi / 2 + pm * sp.acos(ratio(-c, a)))
    return sp.Eq(theta, sp.atan2(a, b) + pm * sp.atan2(sp.sqrt(a**2 + b**2 - c**2), -c))
