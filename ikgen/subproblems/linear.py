"""Linear joints: prismatic joints whose displacements enter the position linearly.

Problem: find d with A·d = b, where the columns of A are constant slide directions (a Cartesian
gantry: p = p0 + h1·d1 + h2·d2 + h3·d3).

Derivation: A is constant, so d = A⁺·b with the pseudo-inverse folded in at generation time
(the exact inverse when A is square and regular). The caller checks the residual.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..plan import PlanBuilder
from .rotation import constant


def solve_linear_joints(
    plan: PlanBuilder,
    joints: list[sp.Symbol],
    directions: np.ndarray,
    rhs: sp.Matrix,
    *,
    what: str = "",
) -> None:
    """Assign each joint of ``joints`` from A·d = rhs with A's columns = ``directions`` rows."""
    A = np.asarray(directions, dtype=float).T
    A_pinv = np.linalg.pinv(A)
    A_pinv[np.abs(A_pinv) < 1e-14] = 0.0
    rhs = plan.let_vector("e", rhs)
    solution = sp.Matrix(A_pinv.shape[0], A_pinv.shape[1], [constant(x) for x in A_pinv.flat]) * rhs
    plan.explain(
        what or "slides: linear equations A·d = p",
        sp.Eq(sp.Matrix(joints), solution),
    )
    for q, value in zip(joints, solution, strict=True):
        plan.assign(q, sp.expand(value))
