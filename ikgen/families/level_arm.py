"""A palletiser: passive joints keep the tool level while the arm moves."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..analysis import is_parallel
from ..model import Robot
from ..plan import PlanBuilder, equation
from ..subproblems.rotation import constant
from ..tasks import AXES, TOOL
from .base import Family, NoDecomposition, PoseSymbols, sub_chain, undo_chain_rotation
from .chain import vec
from .heading import turn_about_axis
from .position import rrr_parallel_23_carrying
from .wrists import single_axis


@dataclass(frozen=True)
class LevelArm:
    """The task's world axis a (b the zero of the angle), the angle ψ₀ of the measured direction at
    q = 0, the point o on the last axis and the passive joints' common point, the joints 1–3 arm that
    places o (an RRR 2 ∥ 3 carrying the level link), and the joint groups."""

    robot: Robot
    constraint: object
    a_name: str
    a: np.ndarray
    b: np.ndarray
    psi0: float
    last_point: np.ndarray
    passive_point: np.ndarray
    position: Callable
    arm: tuple[int, ...]
    group: tuple[int, ...]
    passive: tuple[int, ...]


def match(robot: Robot, tol: float) -> LevelArm:
    """A palletiser: position plus the angle about a world axis a (translation_axis_angle4d), with
    passive joints that keep the flange level.

    Axes: joint 1 ∥ a; then a group of joints with parallel axes h (two active, then passive ones
    at one point) whose angles add up to zero through the couplings, so the group only translates;
    the last joint ∥ a. The chain then turns by θ = s₁q₁ + sₙqₙ about a, the point on the last axis
    is o = p − rot(a, θ)·(t₀ − o₀), and joints 1–3 place it as an RRR 2 ∥ 3 arm that carries the
    level link e (from the passive axis to the last one) with joint 1 alone. The passive joints take
    their coupled values and the last joint the rest of θ.
    """
    c = robot.task.constraints[0] if len(robot.task.constraints) == 1 else None
    if c is None or c.kind != "translation_axis_angle4d" or c.link != TOOL or any(c.local_point):
        raise NoDecomposition("passive joints: closed forms only for a palletiser's translation_axis_angle4d")
    a_name, b_name = c.angle_axes
    a, b = np.array(AXES[a_name]), np.array(AXES[b_name])
    n_vec = np.cross(a, b)
    n = robot.dof
    passive = [k for k, _, _ in robot.couplings]
    active_group = [i for i in range(1, n - 1) if i not in passive]
    refuse = NoDecomposition(
        "passive joints: the palletiser closed form needs joint 1 and the last joint along the task axis, "
        "between them two active joints and their passive ones, all on parallel axes, whose angles cancel"
    )
    if (
        not all(j.revolute for j in robot.joints)
        or len(active_group) != 2
        or passive != list(range(3, n - 1))
    ):
        raise refuse
    group = [*active_group, *passive]
    h = robot.H[group[0]]
    if not (is_parallel(robot.H[0], a, tol) and is_parallel(robot.H[-1], a, tol)):
        raise refuse
    if any(not is_parallel(robot.H[i], h, tol) for i in group) or is_parallel(h, a, tol):
        raise refuse
    # the group's net turn Σ sᵢ·qᵢ must vanish identically once the passive joints are substituted
    net = np.zeros(n)
    shift = 0.0
    for i in group:
        sign = float(np.sign(robot.H[i] @ h))
        j = robot.joints[i]
        if j.mimic is None:
            net[i] += sign
        else:
            for src, m in j.mimic:
                net[src] += sign * m
            shift += sign * j.mimic_offset
    if np.abs(net).max() > 1e-12 or abs(shift) > 1e-12:
        raise refuse
    O = robot.joint_points()
    if any(np.linalg.norm(O[i] - O[passive[0]]) > tol for i in passive):
        raise refuse
    u0 = robot.R_tool @ np.array(c.direction)
    if math.hypot(b @ u0, n_vec @ u0) < 1e-6:
        raise NoDecomposition(f"the measured direction is along {a_name} at q = 0, so its angle is undefined")
    psi0 = math.atan2(n_vec @ u0, b @ u0)
    o_last = O[-1]
    carried = o_last - O[passive[0]]
    position = rrr_parallel_23_carrying(carried)
    arm = [0, *active_group]
    probe = sub_chain(robot, arm, None, O[passive[0]])
    if not (probe.parallel(1, 2, tol) and not probe.parallel(0, 1, tol)):
        raise refuse
    return LevelArm(
        robot,
        c,
        a_name,
        a,
        b,
        psi0,
        o_last,
        O[passive[0]],
        position,
        tuple(arm),
        tuple(group),
        tuple(passive),
    )


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: LevelArm) -> None:
    """The chain's turn θ about a, the point on the last axis, joints 1–3 for it, the passive joints
    by their couplings and the last joint for the rest of θ."""
    robot, n = m.robot, m.robot.dof
    t0 = robot.tool_point()
    R_chain = turn_about_axis(plan, pose, m.constraint, m.a, m.b, m.psi0)
    plan.explain(
        f"level flange: the chain turns by θ = ψ − ψ₀ about {m.a_name} only (the passive joints undo the "
        "arm's turn)",
        equation("ψ₀", sp.Float(m.psi0)),
    )
    point = plan.let_vector("axis_point", pose.p - R_chain * vec(t0 - m.last_point))
    plan.explain(f"point on axis {n}: o = p − rot(a, θ)·(t₀ − o₀)", equation("o", point))
    m.position(plan, sub_chain(robot, list(m.arm), q, m.passive_point), point)
    for k, sources, offset in robot.couplings:
        value = sum((constant(f) * q[j] for j, f in sources), sp.Integer(0)) + constant(offset)
        plan.explain(f"passive joint {k + 1} follows its coupling", equation(str(q[k]), value))
        plan.assign(q[k], sp.expand(value))
    # joint n takes up the rest of θ: sₙ·qₙ = θ − s₁·q₁, by subproblem 1 on the chain's turn
    R_w = undo_chain_rotation(plan, robot, q, n - 1, R_chain)
    single_axis(plan, sub_chain(robot, [n - 1], q, t0), R_w)


def describe(m: LevelArm) -> tuple[str, list[str]]:
    n = m.robot.dof
    return "level-flange palletiser: RRR 2 ∥ 3 carrying the level link + passive joints + last joint", [
        f"joints {', '.join(str(i + 1) for i in m.group)} turn about parallel axes and cancel: "
        "the flange stays level",
        f"the angle about {m.a_name} fixes the point on axis {n}",
        "joints 1–3 place it (RRR 2 ∥ 3, the level link carried by joint 1)",
        f"passive joints {', '.join(str(k + 1) for k in m.passive)} by their couplings; "
        f"joint {n} takes the angle",
    ]


LEVEL_ARM = Family("level-flange palletiser", match, derive, describe)
