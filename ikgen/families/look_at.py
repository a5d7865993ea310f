"""Pointing a tool axis at a target: a pan-tilt head."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..model import Robot
from ..plan import PlanBuilder, equation
from ..subproblems.prismatic_length import solve_prismatic_length
from ..subproblems.sp2 import sp2_rotate_onto
from .base import Family, NoDecomposition, PoseSymbols, sub_chain
from .chain import vec


@dataclass(frozen=True)
class LookAt:
    """The meeting point c of the pan and tilt axes, the lens offset e = t₀ − c and the sight line
    u₀ = R_tool·d, at q = 0."""

    robot: Robot
    centre: np.ndarray
    lens: np.ndarray
    sight: np.ndarray


def match(robot: Robot, tol: float) -> LookAt:
    """lookat3d on a pan-tilt head: two revolute axes meeting at c; the frame's origin sits at
    e = t₀ − c from c and looks along u₀ = R_tool·d (both at q = 0).

    With R = rot1·rot2 the frame is at c + R·e and looks along R·u₀, so the target t is seen when
    t − c = R·(e + s·u₀) for a distance s > 0:

        |e + s·u₀|² = |t − c|²  (the distance s, two roots),   rot1·rot2·v = t − c,  v = e + s·u₀,

    the second by subproblem 2: h1ᵀ·rot2·v = h1·(t − c) fixes q2 (SP4), then q1 by SP1. A root
    with s < 0 looks away from the target and fails the acceptance test.
    """
    c_task = robot.task.constraints[0]
    if robot.dof != 2 or not all(j.revolute for j in robot.joints):
        raise NoDecomposition("lookat3d closed forms need two revolute joints (a pan-tilt head)")
    ch = sub_chain(robot, [0, 1], None, robot.tool_point())
    if not ch.intersect(0, 1, tol):
        raise NoDecomposition("lookat3d closed forms need the pan and tilt axes to meet")
    centre = ch.intersection(0, 1)
    e = robot.tool_point() - centre
    u0 = robot.R_tool @ np.array(c_task.direction)
    return LookAt(robot, centre, e, u0)


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: LookAt) -> None:
    """The distance s from |e + s·u₀| = |t − c|, then rot1·rot2·(e + s·u₀) = t − c by subproblem 2."""
    robot, (h1, h2) = m.robot, m.robot.H
    w = plan.let_vector("sight", pose.p - vec(m.centre))
    plan.explain("the target seen from the meeting point of the axes", equation("w", w))
    s = plan.fresh("distance")
    solve_prismatic_length(
        plan,
        s,
        m.sight,
        vec(m.lens),
        w.dot(w),
        scale=robot.length_scale(),
        what="distance from the lens to the target",
    )
    v = plan.let_vector("v", vec(m.lens) + vec(m.sight) * s)
    # rot1·rot2·v = w: the tilt by projection on the pan axis, then the pan (subproblem 2)
    sp2_rotate_onto(
        plan,
        q[0],
        q[1],
        h1,
        h2,
        v,
        w,
        scale=robot.length_scale(),
        what=("pan", "tilt: h1·rot2·v = h1·w"),
    )


def describe(m: LookAt) -> tuple[str, list[str]]:
    return "look-at: pan-tilt head (distance, then subproblem 2)", [
        "the distance s to the target from |e + s·u₀| = |t − c|",
        "rot1·rot2·(e + s·u₀) = t − c: tilt by projection on the pan axis (SP4), pan by SP1",
    ]


LOOK_AT = Family("look-at", match, derive, describe)
