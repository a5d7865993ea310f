"""Orientation tasks: three revolute joints are a wrist, whatever their offsets."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..model import Robot
from ..plan import PlanBuilder
from ..subproblems.rotation import constant
from .base import Family, NoDecomposition, PoseSymbols, sub_chain
from .wrists import spherical_wrist


@dataclass(frozen=True)
class Orientation:
    """Three revolute joints with consecutive axes not parallel: a wrist for the rotation, whatever
    their offsets."""

    robot: Robot


def match(robot: Robot, tol: float) -> Orientation:
    """rotation3d with three revolute joints: rot1·rot2·rot3 = R·R_toolᵀ, whatever the offsets (they
    move the tool, not its rotation), so any three axes with consecutive ones not parallel are a
    wrist: the spherical-wrist derivation applies to their directions."""
    if robot.dof != 3 or not all(j.revolute for j in robot.joints):
        raise NoDecomposition("rotation3d closed forms need three revolute joints")
    chain = sub_chain(robot, [0, 1, 2], None, robot.tool_point())
    if chain.parallel(0, 1, tol) or chain.parallel(1, 2, tol):
        raise NoDecomposition("rotation3d: consecutive axes are parallel (the rotations do not span SO(3))")
    return Orientation(robot)


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: Orientation) -> None:
    """The wrist solves rot1·rot2·rot3 = R·R_toolᵀ."""
    robot = m.robot
    target = plan.let_matrix(
        "Rt", sp.expand(pose.R * sp.Matrix(3, 3, [constant(x) for x in robot.R_tool.T.flat]))
    )
    plan.explain("orientation task: rot1·rot2·rot3 = R·R_toolᵀ (offsets do not rotate the tool)")
    spherical_wrist(plan, sub_chain(robot, [0, 1, 2], q, robot.tool_point()), target)


def describe(m: Orientation) -> tuple[str, list[str]]:
    return "orientation: three-axis wrist", [
        "the offsets do not rotate the tool: rot1·rot2·rot3 = R·R_toolᵀ",
        "q2 by projection (SP4), q1 and q3 by subproblem 1",
    ]


ORIENTATION = Family("orientation wrist", match, derive, describe)
