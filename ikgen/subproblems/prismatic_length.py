"""Prismatic length: a slide whose tip must lie at a given distance from a point.

Problem: find d with |u + d·h|² = ρ² (h a unit slide direction, u the slide's tip at d = 0
relative to the centre).

Derivation: d² + 2(h·u)·d + |u|² − ρ² = 0, so

    d = −(h·u) ± √((h·u)² − |u|² + ρ²)

No solution when the discriminant is negative (the sphere of radius ρ misses the slide's line); one
when it is zero (the line touches the sphere: singular).

The discriminant is (h·u)² − |u|² + ρ² = ρ² − |h × u|² (h a unit vector), computed in that form:
|h × u|² is the squared distance of the line from the centre, a sum of squares (a number for a
constant u), and ρ² is read from the target. Each is accurate to ε times itself, so the test for the
tangent is relative to them (and to the rounding of the target, ε·L in ρ): a target near the
centre with the line through it (a spherical arm's wrist at its shoulder) keeps its two roots ±ρ,
where a tolerance relative to the robot's size took it at the tangent and lost it for ρ ≲ 1e-7·L.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from ..plan import PlanBuilder
from .rotation import axis_matrix, cross3


def solve_prismatic_length(
    plan: PlanBuilder,
    d: sp.Symbol,
    h: Sequence[float],
    u: sp.Matrix,
    rho_squared: sp.Basic,
    *,
    scale: float,
    what: str = "",
) -> None:
    """Branch d over the solutions of |u + d·h|² = ρ²."""
    name = str(d)
    hv = axis_matrix(h)
    hu = sp.expand(hv.dot(u))
    disc_expr = sp.expand(hu**2 - u.dot(u) + rho_squared)
    pm = sp.Symbol("±")
    plan.explain(
        f"{name}: {what or 'slide length from a distance'}",
        sp.Eq(sp.expand((u + sp.Symbol(name) * hv).dot(u + sp.Symbol(name) * hv)), rho_squared),
        sp.Eq(d, -hu + pm * sp.sqrt(disc_expr)),
    )
    hu = plan.let(f"hu_{name}", hu)
    if all(e.is_Number for e in u):
        hf = [float(e) for e in hv]
        uf = [float(e) for e in u]
        w2 = sp.Float(sum(x * x for x in cross3(hf, uf)))
    else:
        w2 = plan.let(f"w2_{name}", sum(e**2 for e in hv.cross(u)))
    rho2 = plan.let(f"rho2_{name}", rho_squared)
    disc = plan.let(f"disc_{name}", rho2 - w2)
    # rounding noise of the difference: ε·(ρ² + w²), and 2ρ·ε·L from the target's own rounding
    tangent = plan.let(f"tangent_tol_{name}", plan.tangent_tol * (rho2 + w2 + sp.sqrt(rho2) * scale))
    plan.guard(disc >= -tangent)
    tight = plan.let_flag(f"tangent_{name}", sp.Abs(disc) <= tangent)
    plan.singular_flags.append(tight)
    root = plan.let(f"root_{name}", sp.Piecewise((0, tight), (sp.sqrt(sp.Max(disc, 0)), True)))
    plan.branch(d, [-hu + root, -hu - root])
