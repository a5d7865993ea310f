"""The wrist-centre split: a spherical wrist's centre is fixed by the pose, a position family places it,
then the wrist solves the rest of the rotation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..analysis import common_point
from ..model import Robot
from ..plan import PlanBuilder, equation
from ..subproblems.rotation import constant
from .base import Family, NoDecomposition, PoseSymbols, need_position_family, sub_chain, undo_chain_rotation
from .chain import vec
from .position import PositionFamily
from .wrists import is_spherical_wrist, spherical_wrist


@dataclass(frozen=True)
class WristCentre:
    """The wrist centre c₀ at q = 0, the position family that places it with joints 1–3, and the
    lever from it to the tool point in the tool frame."""

    robot: Robot
    centre: np.ndarray
    position: PositionFamily
    lever: np.ndarray


def match(robot: Robot, tol: float) -> WristCentre:
    """Six joints, the last three a spherical wrist (axes meeting in one point), and a position family
    for the first three."""
    if robot.dof != 6:
        raise NoDecomposition("transform6d closed forms need 6 joints")
    wrist = sub_chain(robot, [3, 4, 5], None, robot.tool_point())
    if not is_spherical_wrist(wrist, tol):
        _, worst = common_point(wrist.O, wrist.H)
        raise NoDecomposition(
            "no spherical wrist: joints 4–6 must be revolute, consecutive axes not parallel, and meet in "
            f"one point (they miss one by {worst:.3g} m; tolerance {tol:g})"
        )
    c0, _ = common_point(wrist.O, wrist.H)
    fam = need_position_family(sub_chain(robot, [0, 1, 2], None, c0), tol, "wrist centre")
    lever = robot.R_tool.T @ (robot.tool_point() - c0)  # wrist centre → tool, in the tool frame
    return WristCentre(robot, c0, fam, lever)


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: WristCentre) -> None:
    """c = p − R·lever; joints 1–3 place c; the wrist solves R_w = R₀₃ᵀ·R·R_toolᵀ."""
    robot, c0 = m.robot, m.centre
    centre = plan.let_vector("wc", pose.p - pose.R * vec(m.lever))
    plan.explain(
        "wrist centre: c = p − R·R_toolᵀ·(t₀ − c₀)",
        equation("c", pose.p - pose.R * vec(m.lever)),
    )
    m.position.derive(plan, sub_chain(robot, [0, 1, 2], q, c0), centre)
    flange = plan.let_matrix(
        "Rt", sp.expand(pose.R * sp.Matrix(3, 3, [constant(x) for x in robot.R_tool.T.flat]))
    )
    R_w = undo_chain_rotation(plan, robot, q, 3, flange)
    plan.explain(
        "wrist target: R_w = R₀₃ᵀ·R·R_toolᵀ, applied as M₀ = R·R_toolᵀ, Mₖ = rot(hₖ, −qₖ)·Mₖ₋₁ "
        "over the revolute joints among 1–3"
    )
    spherical_wrist(plan, sub_chain(robot, [3, 4, 5], q, c0), R_w)


def describe(m: WristCentre) -> tuple[str, list[str]]:
    c0, name = m.centre, m.position.name
    return f"wrist-centre split: {name} + spherical wrist", [
        f"wrist centre c₀ = ({c0[0]:.6g}, {c0[1]:.6g}, {c0[2]:.6g}) where axes 4, 5, 6 meet",
        f"joints 1–3 place the wrist centre: {name}",
        "joints 4–6: spherical wrist (q5 by projection, q4 and q6 by subproblem 1)",
    ]


WRIST_CENTRE = Family("wrist-centre split", match, derive, describe)
