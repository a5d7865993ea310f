"""Position tasks: one position family places the tool point (in space, or in the plane of a planar
chain)."""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..model import Robot
from ..plan import PlanBuilder, equation
from .base import Family, NoDecomposition, PoseSymbols, is_planar_xy, need_position_family, sub_chain
from .position import PositionFamily


@dataclass(frozen=True)
class PositionTask:
    """The position family that places the tool point with every joint; planar: in the plane z = t₀_z."""

    robot: Robot
    position: PositionFamily
    planar: bool


def match_spatial(robot: Robot, tol: float) -> PositionTask:
    """translation3d: a position family for the whole chain."""
    joints = list(range(robot.dof))
    fam = need_position_family(sub_chain(robot, joints, None, robot.tool_point()), tol, "position")
    return PositionTask(robot, fam, planar=False)


def match_planar(robot: Robot, tol: float) -> PositionTask:
    """translation_xy2d: a planar chain (revolute axes along z, slides in xy) and its position family."""
    if not is_planar_xy(robot, tol):
        raise NoDecomposition("translation_xy2d needs a planar chain: revolute axes along z, slides in xy")
    joints = list(range(robot.dof))
    fam = need_position_family(sub_chain(robot, joints, None, robot.tool_point()), tol, "position")
    return PositionTask(robot, fam, planar=True)


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: PositionTask) -> None:
    """The position family at the target point (planar: the target's z replaced by the plane's)."""
    t0 = m.robot.tool_point()
    target = pose.p
    if m.planar:  # the tool stays in the plane z = t0_z; the target's z is not constrained
        target = sp.Matrix([pose.p[0], pose.p[1], sp.Float(float(t0[2]))])
        plan.explain("planar task: the target's z is ignored", equation("p_z", target[2]))
    m.position.derive(plan, sub_chain(m.robot, list(range(m.robot.dof)), q, t0), target)


def describe(m: PositionTask) -> tuple[str, list[str]]:
    return f"position: {m.position.name}", [f"joints 1–{m.robot.dof}: {m.position.name}"]


SPATIAL_POSITION = Family("position", match_spatial, derive, describe)
PLANAR_POSITION = Family("planar position", match_planar, derive, describe)
