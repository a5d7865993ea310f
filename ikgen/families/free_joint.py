"""A redundant arm, n = m + 1 joints: an end joint held at a free value v, the other joints in
closed form (every value of the free joint, the self-motion, the solutions nearest a seed); for
n = m + 2 (an arm on a track, a 6R on a gantry) an end joint of the arm left is held the same way.

With T(q) = E₁(q₁)⋯Eₙ(qₙ)·M (product of exponentials, M the tool frame at q = 0):

* the last joint at v: E₁⋯Eₙ₋₁·M = T·(M⁻¹·Eₙ(v)·M)⁻¹ = T·E′(−v), where E′ turns about axis n
  written in the tool frame at q = 0 (axis h′ = R_Mᵀ·hₙ through o′ = R_Mᵀ·(oₙ − t_M)):
  R′ = R·rot(h′, −v),  p′ = p + R·(o′ − rot(h′, −v)·o′).
  Only a full-pose task can do this: T′ needs the target's rotation.
* the first joint at v: E₂⋯Eₙ·M = E₁(−v)·T:  R′ = rot(h₁, −v)·R,  p′ = o₁ + rot(h₁, −v)·(p − o₁),
  for any single-target task (a turn of the base moves every feature of the target alike).
* a slide (a linear track under an arm, or a last joint that slides): E(−v) is the shift by −v·h,
  R′ = R and p′ = p − v·h₁ (the first joint), or p′ = p − v·R·h′ (the last, h′ in the tool frame).
  A shift moves every point of the target alike and no direction, so any single-target task can
  hold a first slide; the slide needs limits (the search covers its range).

The arm without that joint (the joint at 0: its tool stays where it was, or its base offset joins the
next one's) must have a closed form of its own; it solves T′. The free value is an input of the
closed form (``FREE_JOINTS``); the runtime searches over it for ``seed=`` and the self-motion.
A 7R arm with a spherical shoulder (Franka Panda, KUKA iiwa) is solved with q7 free; one with a
spherical wrist and no spherical shoulder with q1 free; a 6R arm on a linear track with the track free;
a Panda on a track with the track and its q7 free.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import sympy as sp

from ..analysis import is_parallel
from ..model import Robot
from ..plan import PlanBuilder, equation
from ..subproblems.rotation import constant, rot
from ..tasks import AXES, TOOL
from .base import Decomposition, NoDecomposition, PoseSymbols, free_value

PLANE_AXES = {"translation_xy2d": "z", "translation_xy_orientation3d": "z"}  # tasks on the x-y plane
ANGLE_TASKS = {"translation_axis_angle4d"}  # an angle about the constraint's world axis


def without_joint(robot: Robot, index: int) -> Robot:
    """The arm with joint ``index`` (the first or the last) held at 0 and removed."""
    n = robot.dof
    keep = [i for i in range(n) if i != index]
    P = robot.P.copy()
    if index == n - 1:
        P = np.vstack([P[: n - 1], (P[n - 1] + P[n])[None, :]])
    else:
        P = np.vstack([(P[0] + P[1])[None, :], P[2:]])
    frames = None if robot.link_frames is None else robot.link_frames[keep]
    return replace(
        robot,
        H=robot.H[keep].copy(),
        P=P,
        joints=tuple(robot.joints[i] for i in keep),
        link_frames=frames,
    )


def free_end_joint(robot: Robot, tol: float, choose, general: bool = True) -> Decomposition:
    """The decomposition with the last joint free (a full-pose task), else the first, and for
    n = m + 2 one more end joint of the arm left; ``choose`` finds the closed form of the arm without
    them, the general 6R eliminant only when ``general``. NoDecomposition says what each try found."""
    holds, inner = _holds_and_inner(robot, tol, choose, general)
    return _decomposition(robot, holds, inner)


def _holds_and_inner(robot: Robot, tol: float, choose, general: bool) -> tuple[list[int], Decomposition]:
    """(the end joints held, each an index of the arm the ones before it left; the closed form of the
    arm without them)."""
    constraints = robot.task.constraints
    if len(constraints) != 1 or constraints[0].link != TOOL or robot.couplings or not robot.serial:
        raise NoDecomposition("a free joint needs a serial arm with one constraint on the tool frame")
    if any(constraints[0].local_point):
        raise NoDecomposition("a free joint needs the task on the tool frame's origin")
    n, tries, kind = robot.dof, [], constraints[0].kind
    # the base turned back must move every feature the task reads alike: a task on the x-y plane or
    # an angle about a world axis keeps its meaning only under a turn about that axis (a shift moves
    # every point alike and no direction)
    axis = PLANE_AXES.get(kind) or (constraints[0].axis or "z" if kind in ANGLE_TASKS else None)
    first = robot.joints[0]
    base = not first.revolute or axis is None or is_parallel(robot.H[0], np.array(AXES[axis]), tol)
    ends = ([n - 1] if kind == "transform6d" else []) + ([0] if base else [])
    if not ends:
        raise NoDecomposition(f"a free joint: the task {kind} is not moved alike by a turn of joint 1")
    ends = [i for i in ends if _holdable(robot, i)]
    if not ends:
        raise NoDecomposition("a free joint: neither end joint is a revolute one or a slide with limits")
    for eliminant in (False, True) if general else (False,):  # a special family at either end first
        for index in ends:
            arm = without_joint(robot, index)
            try:
                if arm.dof > arm.task_dimension:  # n = m + 2: an end of the arm left held too
                    rest, inner = _holds_and_inner(arm, tol, choose, eliminant)
                else:
                    rest, inner = [], choose(arm, tol, general=eliminant)
            except NoDecomposition as exc:
                if eliminant == general:
                    tries.append(f"with joint {index + 1} free: {exc}")
                continue
            return [index, *rest], inner
    raise NoDecomposition(f"{n} joints for a {robot.task_dimension}-dimensional task; " + "; ".join(tries))


def _holdable(robot: Robot, index: int) -> bool:
    """A revolute joint, or a slide with limits (its range is searched), that is not a passive one
    and whose limits allow more than one value (else it is no parameter)."""
    joint = robot.joints[index]
    limits = joint.limits
    return (
        joint.mimic is None
        and (joint.revolute or limits is not None)
        and (limits is None or limits[1] > limits[0])
    )


def _decomposition(robot: Robot, holds: list[int], inner: Decomposition) -> Decomposition:
    """The end joints ``holds`` held in turn (each an index of the arm the ones before it left), then
    ``inner`` on the arm left."""
    arms, numbers = [robot], [list(range(robot.dof))]
    for index in holds:
        arms.append(without_joint(arms[-1], index))
        numbers.append([k for i, k in enumerate(numbers[-1]) if i != index])
    joints = [numbers[k][index] for k, index in enumerate(holds)]  # each held joint's index in robot
    derive = inner.derive
    for arm, index, joint in reversed(list(zip(arms, holds, joints, strict=False))):
        derive = _holding(arm, index, joint + 1, derive)
    names = " and ".join(str(j + 1) for j in sorted(joints))
    which = f"joint {names}" if len(joints) == 1 else f"joints {names}"
    return Decomposition(
        pattern=f"{which} free: {inner.pattern}",
        summary=[
            f"joint {names} is the free parameter v (an input: solve(T, free=[v]); seed= and the self-motion "
            "search over it)"
            if len(joints) == 1
            else f"joints {names} are the free parameters (inputs: solve(T, free=[v, w]) in joint order; "
            "seed= and the self-motion search over the plane of them)",
            *[
                f"joint {joint + 1} held at v: "
                + (
                    "T·E′(−v), moved back in the tool frame"
                    if index == arm.dof - 1
                    else "E(−v)·T, the base moved back"
                )
                for arm, index, joint in zip(arms, holds, joints, strict=False)
            ],
            f"the arm without {which} solves the target moved back",
            *inner.summary,
        ],
        derive=derive,
    )


def _holding(robot: Robot, index: int, number: int, inner):
    """The derivation with end joint ``index`` of ``robot`` (joint ``number`` of the whole arm) held at
    its free value v, then ``inner`` on the arm without it."""
    n = robot.dof
    last = index == n - 1
    O = robot.joint_points()

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        plan.joint(q[index], index, free_value(robot, index))
        v = plan.free_input(index)
        if not robot.joints[index].revolute:
            _shift_back(plan, pose, q, v)
            return
        s, c = plan.let("sin_free", sp.sin(v)), plan.let("cos_free", sp.cos(v))
        axis = robot.H[index] if not last else robot.R_tool.T @ robot.H[index]
        undo = rot(axis, -v).subs({sp.sin(v): s, sp.cos(v): c})  # rot(h, −v), its sine and cosine named once
        if last:
            point = sp.Matrix([constant(x) for x in robot.R_tool.T @ (O[index] - robot.tool_point())])
            R = plan.let_matrix("Rv", sp.expand(pose.R * undo))
            p = plan.let_vector("pv", sp.expand(pose.p + pose.R * (point - undo * point)))
            title = f"joint {number} held at v: T′ = T·E′(−v), the turn about axis {number} in the tool frame"
        else:
            o1 = sp.Matrix([constant(x) for x in O[0]])
            R = plan.let_matrix("Rv", sp.expand(undo * pose.R))
            p = plan.let_vector("pv", sp.expand(o1 + undo * (pose.p - o1)))
            title = f"joint {number} held at v: T′ = E(−v)·T, the base turned back"
        plan.explain(title, equation("p′", p))
        inner_q = [qk for k, qk in enumerate(q) if k != index]
        with plan.renumbered(lambda i: i if last else i + 1):
            inner(plan, PoseSymbols(R, p), inner_q)
        plan.assign(q[index], v, s, c)

    def _shift_back(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol], v: sp.Symbol) -> None:
        if last:  # the shift along h′ = R_Mᵀ·hₙ in the tool frame, turned into the base frame by R
            axis = sp.Matrix([constant(x) for x in robot.R_tool.T @ robot.H[index]])
            p = plan.let_vector("pv", sp.expand(pose.p - v * (pose.R * axis)))
            title = (
                f"slide {number} held at v: p′ = p − v·R·h′, the shift along axis {number} in the tool frame"
            )
        else:
            p = plan.let_vector("pv", sp.expand(pose.p - v * sp.Matrix([constant(x) for x in robot.H[0]])))
            title = f"slide {number} held at v: p′ = p − v·h, the base shifted back"
        plan.explain(title, equation("p′", p))
        inner_q = [qk for k, qk in enumerate(q) if k != index]
        with plan.renumbered(lambda i: i if last else i + 1):
            inner(plan, PoseSymbols(pose.R, p), inner_q)
        plan.assign(q[index], v)

    return derive
