"""The chain read from the tool to the base: a family that fits the reversed chain solves T⁻¹."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import sympy as sp

from ..model import Robot
from ..plan import PlanBuilder, ensure_trig, equation, trig_names
from .base import Decomposition, Family, NoDecomposition, PoseSymbols


def reversed_robot(robot: Robot) -> Robot:
    """The chain read from the tool to the base, in the tool frame at q = 0.

    With T(q) = e^[S₁]q₁ ⋯ e^[Sₙ]qₙ·M, the inverse is T(q)⁻¹ = e^[S′₁]q′₁ ⋯ e^[S′ₙ]q′ₙ·M⁻¹ with
    S′ᵢ = Ad(M⁻¹)·Sₙ₊₁₋ᵢ and q′ᵢ = −qₙ₊₁₋ᵢ: axes h′ = R_toolᵀ·h, points o′ = R_toolᵀ·(o − t₀), tool
    point −R_toolᵀ·t₀ and tool rotation R_toolᵀ. Limits are negated and swapped.
    """
    Rt, t0 = robot.R_tool, robot.tool_point()
    H = (Rt.T @ robot.H[::-1].T).T
    O = (Rt.T @ (robot.joint_points()[::-1] - t0).T).T
    tool = -Rt.T @ t0
    P = np.vstack([O[:1], np.diff(O, axis=0), (tool - O[-1])[None, :]])
    joints = tuple(
        replace(j, limits=None if j.limits is None else (-j.limits[1], -j.limits[0]))
        for j in robot.joints[::-1]
    )
    return replace(robot, H=H, P=P, joints=joints, R_tool=Rt.T.copy())


def reversed_decomposition(robot: Robot, inner: Decomposition) -> Decomposition:
    """Solve T⁻¹ with the reversed chain's derivation, then qₙ₊₁₋ᵢ = −q′ᵢ."""
    n = robot.dof

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        inverse = PoseSymbols(pose.R.T, plan.let_vector("p_inv", -(pose.R.T * pose.p)))
        plan.explain(
            "reversed chain: solve T⁻¹ = (Rᵀ, −Rᵀp) from the tool to the base, then qₙ₊₁₋ᵢ = −q′ᵢ",
            equation("p_inv", inverse.p),
        )
        q_rev = [plan.fresh(f"qr{i + 1}") for i in range(n)]
        with plan.renumbered(lambda i: n - 1 - i):  # reversed joint i is joint n - 1 - i
            inner.derive(plan, inverse, q_rev)
        revolute = [j.revolute for j in robot.joints[::-1]]
        names = [trig_names(qr) if r else (None, None) for qr, r in zip(q_rev, revolute, strict=True)]
        plan.steps = ensure_trig(plan.steps, q_rev, names)
        for i, (qr, (s, c)) in enumerate(zip(q_rev, names, strict=True)):
            if s is None:
                plan.assign(q[n - 1 - i], -qr)
            else:
                plan.assign(q[n - 1 - i], -qr, -s, c)

    return Decomposition(
        pattern=f"reversed chain: {inner.pattern}",
        summary=["the chain read from the tool to the base (joint i′ = joint n + 1 − i, angle negated)"]
        + [line.replace("joint", "reversed joint") for line in inner.summary],
        derive=derive,
    )


def first_fit(robot: Robot, tol: float, families: list[Family], reversible: bool = True) -> Decomposition:
    """The first family that fits the chain, else (``reversible``) the first that fits it read from
    the tool to the base.

    Every refusal is kept, so the message says what each family looked for.
    """
    refusals = []
    for family in families:
        try:
            return family.decomposition(robot, tol)
        except NoDecomposition as exc:
            refusals.append(str(exc))
    if not reversible:
        raise NoDecomposition("; ".join(refusals))
    reverse = reversed_robot(robot)
    for family in families:
        try:
            return reversed_decomposition(robot, family.decomposition(reverse, tol))
        except NoDecomposition as exc:
            refusals.append(f"read from the tool (its joint k is joint {robot.dof + 1}−k): {exc}")
    raise NoDecomposition("; ".join(refusals))
