"""Position and a tool direction on five joints whose last two axes meet on the tool's line."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..model import Robot
from ..plan import PlanBuilder, equation
from ..subproblems.rotation import constant, rot
from ..subproblems.sp1 import sp1_rotate_onto
from ..subproblems.sp2 import sp2_rotate_onto
from .base import Family, NoDecomposition, PoseSymbols, need_position_family, sub_chain
from .chain import vec
from .position import PositionFamily


@dataclass(frozen=True)
class DirectionWrist:
    """The wrist centre c₀ where axes 4 and 5 meet, the tool direction u₀ = R_tool·d and the reach L
    from c along it to the tool point (all at q = 0), whether joint 5 rolls about u₀, and the position
    family of joints 1–3."""

    robot: Robot
    centre: np.ndarray
    sight: np.ndarray
    reach: float
    rolls: bool
    position: PositionFamily


def match(robot: Robot, tol: float) -> DirectionWrist:
    """translation_direction5d on five joints whose last two axes meet at the wrist centre c, with the
    tool point on the line through c along the tool direction u₀ = R_tool·d (at q = 0).

    Axes 4 and 5 turn the line about c, so c = p − L·u (L = u₀·(t₀ − c₀)) is known from the target:
    joints 1–3 place it (a position family). Then rot4·rot5·u₀ = R₀₃ᵀ·u = w: h4ᵀ·rot5·u₀ = h4·w
    fixes q5 (SP4) and q4 follows by SP1 (subproblem 2).
    """
    c_task = robot.task.constraints[0]
    if robot.dof != 5 or not all(j.revolute for j in robot.joints[3:]):
        raise NoDecomposition("translation_direction5d closed forms need five joints, the last two revolute")
    wrist = sub_chain(robot, [3, 4], None, robot.tool_point())
    if not wrist.intersect(0, 1, tol):
        raise NoDecomposition("translation_direction5d closed forms need axes 4 and 5 to meet")
    c0 = wrist.intersection(0, 1)
    t0 = robot.tool_point()
    u0 = robot.R_tool @ np.array(c_task.direction)
    lever = t0 - c0
    if np.linalg.norm(np.cross(lever, u0)) > tol * robot.length_scale():
        raise NoDecomposition(
            "translation_direction5d closed forms need the tool point on the wrist centre's line"
        )
    # a roll axis along the tool direction (a youBot-type pitch-roll wrist) cannot turn it: q5 is
    # then free, and the pitch alone must turn u₀ onto w (targets off that set have no solution)
    rolls = bool(np.linalg.norm(np.cross(robot.H[4], u0)) < tol)
    L = float(u0 @ lever)
    fam = need_position_family(sub_chain(robot, [0, 1, 2], None, c0), tol, "wrist centre")
    return DirectionWrist(robot, c0, u0, L, rolls, fam)


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: DirectionWrist) -> None:
    """c = p − L·u, joints 1–3 place c, then joints 4 and 5 turn u₀ onto R₀₃ᵀ·u."""
    robot, c0, u0, L, rolls, fam = m.robot, m.centre, m.sight, m.reach, m.rolls, m.position
    c_task = robot.task.constraints[0]
    h4, h5 = robot.H[3], robot.H[4]
    u = plan.let_vector("u", pose.R * vec(c_task.direction))
    centre = plan.let_vector("c", pose.p - constant(L) * u)
    plan.explain("wrist centre: c = p − L·u", equation("c", centre), equation("L", sp.Float(L)))
    fam.derive(plan, sub_chain(robot, [0, 1, 2], q, c0), centre)
    w = u
    for i in range(3):  # w = R₀₃ᵀ·u, one joint at a time
        if robot.joints[i].revolute:
            w = plan.let_vector(f"w{i + 1}_", sp.expand(rot(robot.H[i], -q[i]) * w))
    if not rolls:  # rot4·rot5·u₀ = w: the pitch by projection on axis 4, then the roll (subproblem 2)
        sp2_rotate_onto(
            plan,
            q[3],
            q[4],
            h4,
            h5,
            vec(u0),
            w,
            scale=1.0,
            what=("wrist roll", "wrist: h4·rot5·u₀ = h4·w"),
        )
        return
    # the roll keeps u₀: free (subproblem 1 with the point on its axis); the pitch alone turns u₀ onto w
    sp1_rotate_onto(
        plan,
        q[4],
        h5,
        vec(u0),
        vec(u0),
        what="roll (free: it keeps the tool direction)",
        scale=1.0,
    )
    sp1_rotate_onto(
        plan,
        q[3],
        h4,
        rot(h5, q[4]) * vec(u0),
        w,
        what="wrist roll",
        scale=1.0,
    )


def describe(m: DirectionWrist) -> tuple[str, list[str]]:
    name = m.position.name
    wrist_name = "pitch, roll free (it keeps the tool direction)" if m.rolls else "two-axis wrist"
    return f"direction wrist split: {name} + {wrist_name}", [
        "the wrist centre c = p − L·u is known from the target",
        f"joints 1–3 place it: {name}",
        "joint 4 turns u₀ onto R₀₃ᵀ·u (subproblem 1); joint 5 turns about u itself: free"
        if m.rolls
        else "joints 4 and 5 turn u₀ onto R₀₃ᵀ·u: subproblem 2 (SP4, then SP1)",
    ]


DIRECTION_WRIST = Family("direction wrist split", match, derive, describe)
