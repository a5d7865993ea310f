"""Position tasks: one position family places the tool point."""

from __future__ import annotations

import sympy as sp

from ..model import Robot
from ..plan import PlanBuilder, equation
from .base import Decomposition, PoseSymbols, need_position_family, sub_chain


def position_only(robot: Robot, tol: float, planar: bool) -> Decomposition:
    t0 = robot.tool_point()
    fam = need_position_family(sub_chain(robot, list(range(robot.dof)), None, t0), tol, "position")

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        ch = sub_chain(robot, list(range(robot.dof)), q, t0)
        target = pose.p
        if planar:  # the tool stays in the plane z = t0_z; the target's z is not constrained
            target = sp.Matrix([pose.p[0], pose.p[1], sp.Float(float(t0[2]))])
            plan.explain("planar task: the target's z is ignored", equation("p_z", target[2]))
        fam.derive(plan, ch, target)

    return Decomposition(
        pattern=f"position: {fam.name}",
        summary=[f"joints 1–{robot.dof}: {fam.name}"],
        derive=derive,
    )
