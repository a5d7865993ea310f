"""Position plus an angle about a world axis: SCARAs and planar arms."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..analysis import is_parallel
from ..model import Robot
from ..plan import PlanBuilder, equation
from ..subproblems.rotation import rot_cs
from ..tasks import AXES
from .base import (
    Family,
    NoDecomposition,
    PoseSymbols,
    is_planar_xy,
    need_position_family,
    sub_chain,
    undo_chain_rotation,
)
from .chain import vec
from .position import PositionFamily
from .wrists import single_axis


def turn_about_axis(plan: PlanBuilder, pose: PoseSymbols, c, a, b, psi0: float) -> sp.Matrix:
    """rot(a, θ) of a chain that only turns about world axis a, θ = ψ_t − ψ₀: ψ_t is the angle about
    a, from b, of the target's measured direction u_t = R_t·d (cos ψ_t = b·u_t/ρ, sin ψ_t =
    (a×b)·u_t/ρ), ψ₀ the same at q = 0."""
    n_vec = np.cross(a, b)
    u_t = pose.R * vec(c.direction)
    ub, uc = vec(b).dot(u_t), vec(n_vec).dot(u_t)
    norm = plan.let("heading_norm", sp.sqrt(ub**2 + uc**2))
    ct, st = ub / norm, uc / norm
    c0, s0 = math.cos(psi0), math.sin(psi0)
    cos_s = plan.let("cos_turn", ct * c0 + st * s0)
    sin_s = plan.let("sin_turn", st * c0 - ct * s0)
    return rot_cs(a, cos_s, sin_s)


@dataclass(frozen=True)
class Heading:
    """The world axis a (and b, the zero of the angle about it), the angle ψ₀ of the measured direction
    at q = 0, the last revolute joint k, the other joints and the position family that places the
    point on axis k."""

    robot: Robot
    constraint: object
    a_name: str
    b_name: str
    a: np.ndarray
    b: np.ndarray
    planar: bool
    psi0: float
    joint: int
    others: tuple[int, ...]
    position: PositionFamily


def match(robot: Robot, tol: float) -> Heading:
    """Position plus the angle ψ about a world axis a (translation_axis_angle4d, and the planar
    translation_xy_orientation3d about z): SCARAs, planar arms.

    Every revolute axis ∥ a: the chain only turns about a, R(q) = rot(a, θ)·R_tool with
    θ = ψ_t − ψ₀ (ψ₀ the angle of the measured direction at q = 0). The last revolute joint k then
    carries the tool offset round by θ, so its axis point is o_k = p − rot(a, θ)·(t₀ − o_k,₀) (slides
    after it must run along a, which no turn about a changes). The other joints place o_k (a
    position family), and joint k takes up the rest of θ (subproblem 1).
    """
    c = robot.task.constraints[0]
    a_name, b_name = c.angle_axes
    a, b = np.array(AXES[a_name]), np.array(AXES[b_name])
    n_vec = np.cross(a, b)
    planar = c.kind == "translation_xy_orientation3d"
    kind_text = "translation_xy_orientation3d" if planar else f"translation_axis_angle4d about {a_name}"
    revolute = [i for i, j in enumerate(robot.joints) if j.revolute]
    if planar and not is_planar_xy(robot, tol):
        raise NoDecomposition(
            "translation_xy_orientation3d closed forms need a planar chain "
            "(revolute axes along z, slides in xy)"
        )
    if not revolute or any(not is_parallel(robot.H[i], a, tol) for i in revolute):
        raise NoDecomposition(f"{kind_text}: closed forms need every revolute axis parallel to {a_name}")
    k = revolute[-1]
    after = list(range(k + 1, robot.dof))
    if planar and after:
        raise NoDecomposition("translation_xy_orientation3d closed forms need the last joint revolute")
    if any(not is_parallel(robot.H[i], a, tol) for i in after):
        raise NoDecomposition(f"{kind_text}: slides after the last revolute joint must run along {a_name}")
    u0 = robot.R_tool @ np.array(c.direction)
    if math.hypot(b @ u0, n_vec @ u0) < 1e-6:
        raise NoDecomposition(f"the measured direction is along {a_name} at q = 0, so its angle is undefined")
    psi0 = math.atan2(n_vec @ u0, b @ u0)
    o_k = robot.joint_points()[k]
    others = tuple(i for i in range(robot.dof) if i != k)
    fam = need_position_family(sub_chain(robot, list(others), None, o_k), tol, f"point on axis {k + 1}")
    return Heading(robot, c, a_name, b_name, a, b, planar, psi0, k, others, fam)


def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], m: Heading) -> None:
    """The chain's turn θ from the angle, the point on the last revolute axis it fixes, a position
    family for that point, and the last revolute joint for the rest of θ."""
    robot, k, a_name, b_name = m.robot, m.joint, m.a_name, m.b_name
    t0, o_k = robot.tool_point(), robot.joint_points()[k]
    R_chain = turn_about_axis(plan, pose, m.constraint, m.a, m.b, m.psi0)
    plan.explain(
        f"angle about {a_name}: the chain turns by θ = ψ − ψ₀, "
        f"ψ = atan2(({a_name}×{b_name})·u, {b_name}·u), "
        "u = R·d",
        equation("ψ₀", sp.Float(m.psi0)),
    )
    p = pose.p
    if m.planar:  # the tool stays in its plane; the target's z is not constrained
        p = sp.Matrix([pose.p[0], pose.p[1], sp.Float(float(t0[2]))])
    point = plan.let_vector("axis_point", p - R_chain * vec(t0 - o_k))
    plan.explain(f"point on axis {k + 1}: o = p − rot(a, θ)·(t₀ − o₀)", equation("o", point))
    m.position.derive(plan, sub_chain(robot, list(m.others), q, o_k), point)
    R_w = undo_chain_rotation(plan, robot, q, k, R_chain)
    single_axis(plan, sub_chain(robot, [k], q, t0), R_w)


def describe(m: Heading) -> tuple[str, list[str]]:
    k, name = m.joint, m.position.name
    return f"heading split about {m.a_name}: {name} + joint {k + 1}", [
        f"every revolute axis is parallel to {m.a_name}: the angle fixes the chain's turn, hence the point "
        f"on axis {k + 1}",
        f"joints {', '.join(str(i + 1) for i in m.others)} place that point: {name}",
        f"joint {k + 1} takes up the angle (subproblem 1)",
    ]


HEADING = Family("heading split", match, derive, describe)
