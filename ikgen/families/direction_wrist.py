"""Position and a tool direction on five joints whose last two axes meet on the tool's line."""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..model import Robot
from ..plan import PlanBuilder, equation
from ..subproblems.rotation import constant, rot
from ..subproblems.sp1 import sp1_rotate_onto
from ..subproblems.sp4 import sp4_projection
from .base import Decomposition, NoDecomposition, PoseSymbols, free_value, need_position_family, sub_chain
from .chain import vec


def direction_wrist_split(robot: Robot, tol: float) -> Decomposition:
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
    h4, h5 = robot.H[3], robot.H[4]

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        u = plan.let_vector("u", pose.R * vec(c_task.direction))
        centre = plan.let_vector("c", pose.p - constant(L) * u)
        plan.explain("wrist centre: c = p − L·u", equation("c", centre), equation("L", sp.Float(L)))
        fam.derive(plan, sub_chain(robot, [0, 1, 2], q, c0), centre)
        w = u
        for i in range(3):  # w = R₀₃ᵀ·u, one joint at a time
            if robot.joints[i].revolute:
                w = plan.let_vector(f"w{i + 1}_", sp.expand(rot(robot.H[i], -q[i]) * w))
        if rolls:  # the roll keeps u₀: free (subproblem 1 with the point on its axis)
            sp1_rotate_onto(
                plan,
                q[4],
                h5,
                vec(u0),
                vec(u0),
                what="roll (free: it keeps the tool direction)",
                scale=1.0,
                free_value=free_value(robot, 4),
                joint_index=4,
            )
        else:
            sp4_projection(
                plan,
                q[4],
                vec(h4),
                h5,
                vec(u0),
                vec(h4).dot(w),
                what="wrist: h4·rot5·u₀ = h4·w",
                scale=1.0,
                free_value=free_value(robot, 4),
                joint_index=4,
            )
        sp1_rotate_onto(
            plan,
            q[3],
            h4,
            rot(h5, q[4]) * vec(u0),
            w,
            what="wrist roll",
            scale=1.0,
            free_value=free_value(robot, 3),
            joint_index=3,
        )

    wrist_name = "pitch, roll free (it keeps the tool direction)" if rolls else "two-axis wrist"
    return Decomposition(
        pattern=f"direction wrist split: {fam.name} + {wrist_name}",
        summary=[
            "the wrist centre c = p − L·u is known from the target",
            f"joints 1–3 place it: {fam.name}",
            "joint 4 turns u₀ onto R₀₃ᵀ·u (subproblem 1); joint 5 turns about u itself: free"
            if rolls
            else "joints 4 and 5 turn u₀ onto R₀₃ᵀ·u: subproblem 2 (SP4, then SP1)",
        ],
        derive=derive,
    )
