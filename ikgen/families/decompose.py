"""Choosing a decomposition: which families solve which joints, from the geometry alone.

The rules, tried in order for the robot's task:

* position tasks (translation3d with 3 joints, translation_xy2d with 2 planar joints): one
  position family places the tool point;
* transform6d with 6 joints whose last three are a spherical wrist: the *wrist-centre split*.
  The wrist centre c (where axes 4, 5, 6 meet) does not move with q4…q6, so
  c = p − R·R_toolᵀ·(t₀ − c₀) is known from the pose; a position family places it with q1…q3, then
  the wrist solves R_w = R₀₃ᵀ·R·R_toolᵀ;
* position plus an angle about a world axis a (translation_axis_angle4d, and the planar
  translation_xy_orientation3d about z), every revolute axis ∥ a: the *heading split*. The angle
  fixes the chain's rotation rot(a, θ), hence the point on the last revolute axis; the other joints
  place it (a position family: SCARAs) and the last revolute joint takes up the angle. With
  passive joints that cancel the arm's turn (a palletiser's parallelogram): the *level arm*;
* lookat3d on two revolute joints whose axes meet (a pan-tilt head): the distance to the target,
  then subproblem 2;
* translation_direction5d on five joints whose last two axes meet on the tool's line: the wrist
  centre c = p − L·u, a position family for joints 1–3, subproblem 2 for the wrist;
* a task on a local point of the tool frame: the same robot with its tool point there.

Anything else gets a ``NoDecomposition`` that says what was looked for and what was found.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import sympy as sp

from ..analysis import Degeneracy, Merge, common_point, degeneracy, is_parallel, without_joints
from ..model import Robot, Task
from ..plan import PlanBuilder, ensure_trig, equation, trig_names
from ..subproblems.prismatic_length import solve_prismatic_length
from ..subproblems.rotation import constant, rot, rot_cs
from ..subproblems.sp1 import sp1_rotate_onto
from ..subproblems.sp4 import sp4_projection
from ..tasks import AXES, TOOL
from .chain import SubChain, vec
from .position import PositionFamily, find_position_family, rrr_parallel_23_carrying
from .three_parallel import is_three_parallel, three_parallel, wrist_point
from .wrists import is_spherical_wrist, single_axis, spherical_wrist

Z = np.array([0.0, 0.0, 1.0])


class NoDecomposition(Exception):
    """No analytic family fits this robot and task; the message says why."""


@dataclass
class PoseSymbols:
    R: sp.Matrix  # r11 … r33
    p: sp.Matrix  # px, py, pz

    @classmethod
    def make(cls) -> PoseSymbols:
        R = sp.Matrix(3, 3, [sp.Symbol(f"r{i}{j}", real=True) for i in range(1, 4) for j in range(1, 4)])
        p = sp.Matrix([sp.Symbol(f"p{a}", real=True) for a in "xyz"])
        return cls(R, p)

    @property
    def all(self) -> list[sp.Symbol]:
        return list(self.R) + list(self.p)


@dataclass
class Decomposition:
    """The pattern chosen for a robot: a name, the steps in words, and the derivation."""

    pattern: str
    summary: list[str]
    derive: Callable[[PlanBuilder, PoseSymbols, list[sp.Symbol]], None]


def free_value(robot: Robot, i: int) -> float:
    """The value a free joint takes in the representative solution: 0, or mid-range if 0 is outside."""
    lim = robot.joints[i].limits
    if lim is None or lim[0] <= 0.0 <= lim[1]:
        return 0.0
    return 0.5 * (lim[0] + lim[1])


def sub_chain(robot: Robot, indices: list[int], q: list[sp.Symbol] | None, point: np.ndarray) -> SubChain:
    O = robot.joint_points()
    return SubChain(
        indices=list(indices),
        kinds=[robot.joints[i].kind for i in indices],
        H=robot.H[indices],
        O=O[indices],
        point=np.asarray(point, dtype=float),
        q=[q[i] for i in indices] if q is not None else [sp.Symbol(f"q{i + 1}") for i in indices],
        free_values=[free_value(robot, i) for i in indices],
        scale=robot.length_scale(),
        limits=[robot.joints[i].limits for i in indices],
    )


def undo_chain_rotation(
    plan: PlanBuilder, robot: Robot, q: list[sp.Symbol], upto: int, M: sp.Matrix
) -> sp.Matrix:
    """R₀ₖᵀ·M = rot(hk, −qk)·…·rot(h1, −q1)·M over the revolute joints among the first ``upto``.

    Applied one joint at a time, each product named, so no entry multiplies out into a long sum.
    """
    for i in range(upto):
        if robot.joints[i].revolute:
            M = plan.let_matrix(f"M{i + 1}_", sp.expand(rot(robot.H[i], -q[i]) * M))
    return M


def is_planar_xy(robot: Robot, tol: float) -> bool:
    """Revolute axes along ±z and slides in the xy plane: the tool moves in a plane z = const."""
    for h, j in zip(robot.H, robot.joints, strict=True):
        if j.revolute and not is_parallel(h, Z, tol):
            return False
        if not j.revolute and abs(h @ Z) > tol:
            return False
    return True


def tool_at(robot: Robot, local_point) -> Robot:
    """The robot with its tool point moved to a point given in the tool frame: P_n += R_tool·l."""
    P = robot.P.copy()
    P[-1] = P[-1] + robot.R_tool @ np.asarray(local_point, dtype=float)
    c = replace(robot.task.constraints[0], local_point=(0.0, 0.0, 0.0))
    return replace(robot, P=P, task=Task((c,)))


def choose_decomposition(robot: Robot, tol: float) -> Decomposition:
    """The decomposition of ``robot``'s task, after the degenerate chains are taken care of.

    The generic rank r of the task Jacobian comes first (``analysis.degeneracy``). Joints that act
    only through a sum with an earlier one (coaxial revolute joints, parallel slides) are merged:
    the chain without them is solved, and each dropped joint is held at its free value (status
    'infinite', the dropped joint free). A chain with r below min(n, m) and nothing to merge has no
    closed form here (the families presume a generic arm and would derive a wrong one): the message
    says so with the counting rule. Joints the task does not see at all (a roll about the direction
    the task fixes) are left to the families first, which know some of them (a youBot's roll), and
    dropped the same way when none does.
    """
    deg = degeneracy(robot, tol)
    structural = [mg for mg in deg.merges if mg.keep is not None]
    idle = [mg for mg in deg.merges if mg.keep is None]
    if structural:
        return _merged(robot, structural, deg, tol)
    if deg.degenerate and not idle:
        raise NoDecomposition(f"degenerate chain: {deg.describe()}")
    if idle:
        try:
            return _choose(robot, tol)
        except NoDecomposition as exc:
            try:
                return _merged(robot, idle, deg, tol)
            except NoDecomposition:
                if deg.degenerate:
                    raise NoDecomposition(f"degenerate chain: {deg.describe()}; {exc}") from None
                raise exc from None
    return _choose(robot, tol)


def _merged(robot: Robot, merges: list[Merge], deg: Degeneracy, tol: float) -> Decomposition:
    """Solve the chain without the merged joints, then split: each dropped joint j takes its free value
    v (0, or mid-range when 0 is outside its limits), and its keeper i the rest, q_i = q′_i − s·v
    (q′_i the reduced chain's joint, s = ±1 the sense of h_j against h_i). Joints the task does not
    see are dropped with no keeper."""
    if any(c.link != TOOL for c in robot.task.constraints):
        raise NoDecomposition(f"degenerate chain: {deg.describe()}; closed forms constrain the tool frame")
    held = {mg.drop: free_value(robot, mg.drop) for mg in merges}
    reduced, kept = without_joints(robot, merges)
    joints = list(reduced.joints)
    for mg in merges:  # the keeper's range, as the reduced chain's joint: q′ = q + s·v
        if mg.keep is not None:
            k = kept.index(mg.keep)
            lim = joints[k].limits
            if lim is not None:
                shift = mg.sign * held[mg.drop]
                joints[k] = replace(joints[k], limits=(lim[0] + shift, lim[1] + shift))
    reduced = replace(reduced, joints=tuple(joints))
    try:
        inner = choose_decomposition(reduced, tol)
    except NoDecomposition as exc:
        head = f"degenerate chain: {deg.describe()}" if deg.degenerate else deg.describe()
        raise NoDecomposition(f"{head}; without joint(s) {_joint_list(sorted(held))}: {exc}") from None
    keepers = {mg.keep: mg for mg in merges if mg.keep is not None}

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        q_red = [plan.fresh(f"{q[k]}_sum") if k in keepers else q[k] for k in kept]
        outer_flags, plan.free_flags = plan.free_flags, {}
        inner.derive(plan, pose, q_red)
        plan.free_flags = {**outer_flags, **{kept[i]: f for i, f in plan.free_flags.items()}}
        merged = [q_red[kept.index(k)] for k in keepers]
        names = [
            trig_names(s) if robot.joints[k].revolute else (None, None)
            for s, k in zip(merged, keepers, strict=True)
        ]
        plan.steps = ensure_trig(plan.steps, merged, names)
        for (k, mg), s_sum, (sn, cs) in zip(keepers.items(), merged, names, strict=True):
            _split(plan, robot, q, k, mg, held[mg.drop], s_sum, sn, cs)
        for j, v in held.items():
            plan.free_flags[j] = sp.true
            if any(mg.keep is not None and mg.drop == j for mg in merges):
                continue  # set by its keeper's split
            plan.explain(f"joint {j + 1} is free: held at its free value", equation(str(q[j]), constant(v)))
            if robot.joints[j].revolute:
                plan.assign(q[j], constant(v), constant(math.sin(v)), constant(math.cos(v)))
            else:
                plan.assign(q[j], constant(v))

    renumbered = kept != list(range(len(kept)))
    return Decomposition(
        pattern=f"merged joints ({', '.join(_merge_name(mg) for mg in merges)}): {inner.pattern}",
        summary=[
            *[f"{mg.describe()}: joint {mg.drop + 1} is free (held at {held[mg.drop]:g})" for mg in merges],
            f"the chain without joint(s) {_joint_list(sorted(held))}"
            + (f" (its joint k is joint {', '.join(str(k + 1) for k in kept)} in turn)" if renumbered else "")
            + ":",
            *inner.summary,
            *[
                f"joint {mg.keep + 1} takes the merged value S − s·q{mg.drop + 1} (s = {mg.sign:+g}) "
                f"(at its nearest limit where that is outside it, joint {mg.drop + 1} the rest): "
                f"joints {mg.keep + 1} and {mg.drop + 1} free, status 'infinite'"
                for mg in merges
                if mg.keep is not None
            ],
        ],
        derive=derive,
    )


def _split(
    plan: PlanBuilder,
    robot: Robot,
    q: list[sp.Symbol],
    k: int,
    mg: Merge,
    v: float,
    s_sum: sp.Symbol,
    sn: sp.Symbol | None,
    cs: sp.Symbol | None,
) -> None:
    """q_k + s·q_j = S (the reduced chain's value): the dropped joint j at its free value v and the
    keeper k at S − s·v, or, where that is outside the keeper's limits, the keeper at its nearest
    limit and j at s·(S − q_k). Both move along the family: both are named free."""
    j, sign = mg.drop, mg.sign
    x = s_sum - constant(sign * v)
    lim = robot.joints[k].limits
    revolute = robot.joints[k].revolute
    whole = lim is None or revolute and lim[1] - lim[0] >= 2 * math.pi
    plan.explain(
        f"joints {k + 1} and {j + 1} share S = q{k + 1} {'+' if sign > 0 else '−'} q{j + 1}: "
        f"q{j + 1} = {v:g} (its free value), q{k + 1} = S − s·q{j + 1}"
        + ("" if whole else f", else q{k + 1} at its nearest limit and q{j + 1} the rest"),
        equation(str(q[k]), x),
    )
    plan.free_flags[k] = sp.true
    if whole:
        if sn is None:
            plan.assign(q[k], x)
        else:  # sin(S − b), cos(S − b) with b a constant
            b = sign * v
            sb, cb = constant(math.sin(b)), constant(math.cos(b))
            plan.assign(q[k], x, sn * cb - cs * sb, cs * cb + sn * sb)
        if robot.joints[j].revolute:
            plan.assign(q[j], constant(v), constant(math.sin(v)), constant(math.cos(v)))
        else:
            plan.assign(q[j], constant(v))
        return
    lo, hi = constant(lim[0]), constant(lim[1])
    if revolute:  # the angle from the middle of the range, wrapped: inside when |d| ≤ half the range
        c, half = 0.5 * (lim[0] + lim[1]), 0.5 * (lim[1] - lim[0])
        b = sign * v + c
        sb, cb = constant(math.sin(b)), constant(math.cos(b))
        d = plan.let(f"d_{q[k]}", sp.atan2(sn * cb - cs * sb, cs * cb + sn * sb))
        value = sp.Piecewise((x, sp.Abs(d) <= half), (constant(c + half), d > 0), (constant(c - half), True))
    else:
        value = sp.Max(lo, sp.Min(hi, x))
    plan.assign(q[k], value)
    plan.assign(q[j], constant(sign) * (s_sum - q[k]))


def _merge_name(mg: Merge) -> str:
    if mg.keep is None:
        return f"{mg.drop + 1} idle"
    return f"{mg.keep + 1} {'=' if mg.why == 'coaxial' else '∥'} {mg.drop + 1}"


def _joint_list(indices: list[int]) -> str:
    return ", ".join(str(k + 1) for k in indices)


def _choose(robot: Robot, tol: float) -> Decomposition:
    task, n = robot.task.kind, robot.dof
    m = robot.task_dimension
    if n != m:
        raise NoDecomposition(
            f"{n} joints for a {m}-dimensional task ({task}): closed forms need n = m"
            + (" (redundant: a numeric solver serves this robot)" if n > m else "")
        )
    if not robot.serial:
        raise NoDecomposition("the chain branches: closed forms need a serial chain")
    if robot.couplings:
        return _level_arm(robot, tol)
    if len(robot.task.constraints) > 1:
        raise NoDecomposition(f"the stacked task {task} has no closed form here")
    c = robot.task.constraints[0]
    if c.link != TOOL:
        raise NoDecomposition(f"{task} on link {c.link + 1}: the closed forms constrain the tool frame")
    if any(c.local_point):  # a point of the tool frame: the same robot with its tool point there
        return choose_decomposition(tool_at(robot, c.local_point), tol)
    if task == "translation_local_global6d":
        task = "transform6d"
    if task == "lookat3d":
        return _look_at(robot, tol)
    if task == "translation_direction5d":
        return _direction_wrist_split(robot, tol)
    if task == "translation3d":
        return _position_only(robot, tol, planar=False)
    if task == "translation_xy2d":
        if not is_planar_xy(robot, tol):
            raise NoDecomposition(
                "translation_xy2d needs a planar chain: revolute axes along z, slides in xy"
            )
        return _position_only(robot, tol, planar=True)
    if task in ("translation_xy_orientation3d", "translation_axis_angle4d"):
        return _heading_split(robot, tol)
    if task == "rotation3d":
        return _orientation_only(robot, tol)
    if task == "transform6d":
        return _first_fit(robot, tol, [_wrist_centre_split, _three_parallel_split])
    raise NoDecomposition(f"no analytic family for task {task}")


def _first_fit(
    robot: Robot, tol: float, rules: list[Callable[[Robot, float], Decomposition]]
) -> Decomposition:
    """The first rule that fits the chain, else the first that fits it read from the tool to the base.

    Every refusal is kept, so the message says what each rule looked for.
    """
    refusals = []
    for rule in rules:
        try:
            return rule(robot, tol)
        except NoDecomposition as exc:
            refusals.append(str(exc))
    reverse = reversed_robot(robot)
    for rule in rules:
        try:
            return _reversed(robot, rule(reverse, tol))
        except NoDecomposition as exc:
            refusals.append(f"read from the tool (its joint k is joint {robot.dof + 1}−k): {exc}")
    raise NoDecomposition("; ".join(refusals))


def reversed_robot(robot: Robot) -> Robot:
    """The chain read from the tool to the base, in the tool frame at q = 0.

    With T(q) = e^[S₁]q₁ ⋯ e^[Sₙ]qₙ·M, the inverse is T(q)⁻¹ = e^[S′₁]q′₁ ⋯ e^[S′ₙ]q′ₙ·M⁻¹ with
    S′ᵢ = Ad(M⁻¹)·Sₙ₊₁₋ᵢ and q′ᵢ = −qₙ₊₁₋ᵢ: axes h′ = R_toolᵀ·h, points o′ = R_toolᵀ·(o − t₀), tool
    point −R_toolᵀ·t₀ and tool rotation R_toolᵀ. Limits are negated and swapped.
    """
    Rt, t0 = robot.R_tool, robot.tool_point()
    H = (Rt.T @ robot.H[::-1].T).T
    O = (Rt.T @ (robot.joint_points()[::-1] - t0).T).T
    tool = -Rt.T @ t0
    P = np.vstack([O[:1], np.diff(O, axis=0), (tool - O[-1])[None, :]])
    joints = tuple(
        replace(j, limits=None if j.limits is None else (-j.limits[1], -j.limits[0]))
        for j in robot.joints[::-1]
    )
    return replace(robot, H=H, P=P, joints=joints, R_tool=Rt.T.copy())


def _reversed(robot: Robot, inner: Decomposition) -> Decomposition:
    """Solve T⁻¹ with the reversed chain's derivation, then qₙ₊₁₋ᵢ = −q′ᵢ."""
    n = robot.dof

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        inverse = PoseSymbols(pose.R.T, plan.let_vector("p_inv", -(pose.R.T * pose.p)))
        plan.explain(
            "reversed chain: solve T⁻¹ = (Rᵀ, −Rᵀp) from the tool to the base, then qₙ₊₁₋ᵢ = −q′ᵢ",
            equation("p_inv", inverse.p),
        )
        q_rev = [plan.fresh(f"qr{i + 1}") for i in range(n)]
        outer_flags, plan.free_flags = plan.free_flags, {}
        inner.derive(plan, inverse, q_rev)
        plan.free_flags = {**outer_flags, **{n - 1 - i: f for i, f in plan.free_flags.items()}}
        revolute = [j.revolute for j in robot.joints[::-1]]
        names = [trig_names(qr) if r else (None, None) for qr, r in zip(q_rev, revolute, strict=True)]
        plan.steps = ensure_trig(plan.steps, q_rev, names)
        for i, (qr, (s, c)) in enumerate(zip(q_rev, names, strict=True)):
            if s is None:
                plan.assign(q[n - 1 - i], -qr)
            else:
                plan.assign(q[n - 1 - i], -qr, -s, c)

    return Decomposition(
        pattern=f"reversed chain: {inner.pattern}",
        summary=["the chain read from the tool to the base (joint i′ = joint n + 1 − i, angle negated)"]
        + [line.replace("joint", "reversed joint") for line in inner.summary],
        derive=derive,
    )


def _need_family(ch: SubChain, tol: float, role: str) -> PositionFamily:
    fam = find_position_family(ch, tol)
    if fam is None:
        raise NoDecomposition(
            f"{role}: no position family fits joints {[i + 1 for i in ch.indices]} ({ch.signature}); "
            "known: RR with parallel axes, RP, RRR with axes 2 ∥ 3, 1 ∥ 2 or 1 and 2 meeting, "
            "RRP with axes 1 and 2 meeting, slides"
        )
    return fam


def _position_only(robot: Robot, tol: float, planar: bool) -> Decomposition:
    t0 = robot.tool_point()
    fam = _need_family(sub_chain(robot, list(range(robot.dof)), None, t0), tol, "position")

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


def _wrist_centre_split(robot: Robot, tol: float) -> Decomposition:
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
    fam = _need_family(sub_chain(robot, [0, 1, 2], None, c0), tol, "wrist centre")
    lever = robot.R_tool.T @ (robot.tool_point() - c0)  # wrist centre → tool, in the tool frame

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        centre = plan.let_vector("wc", pose.p - pose.R * vec(lever))
        plan.explain(
            "wrist centre: c = p − R·R_toolᵀ·(t₀ − c₀)",
            equation("c", pose.p - pose.R * vec(lever)),
        )
        fam.derive(plan, sub_chain(robot, [0, 1, 2], q, c0), centre)
        flange = plan.let_matrix(
            "Rt", sp.expand(pose.R * sp.Matrix(3, 3, [constant(x) for x in robot.R_tool.T.flat]))
        )
        R_w = undo_chain_rotation(plan, robot, q, 3, flange)
        plan.explain(
            "wrist target: R_w = R₀₃ᵀ·R·R_toolᵀ, applied as M₀ = R·R_toolᵀ, Mₖ = rot(hₖ, −qₖ)·Mₖ₋₁ "
            "over the revolute joints among 1–3"
        )
        spherical_wrist(plan, sub_chain(robot, [3, 4, 5], q, c0), R_w)

    return Decomposition(
        pattern=f"wrist-centre split: {fam.name} + spherical wrist",
        summary=[
            f"wrist centre c₀ = ({c0[0]:.6g}, {c0[1]:.6g}, {c0[2]:.6g}) where axes 4, 5, 6 meet",
            f"joints 1–3 place the wrist centre: {fam.name}",
            "joints 4–6: spherical wrist (q5 by projection, q4 and q6 by subproblem 1)",
        ],
        derive=derive,
    )


def _three_parallel_split(robot: Robot, tol: float) -> Decomposition:
    chain = sub_chain(robot, list(range(robot.dof)), None, robot.tool_point())
    if not is_three_parallel(chain, tol):
        raise NoDecomposition("no three parallel axes: joints 2, 3, 4 must be parallel (1, 5 and 6 not)")
    x0 = wrist_point(chain, tol)
    lever = robot.R_tool.T @ (robot.tool_point() - x0)
    meeting = chain.intersect(4, 5, tol)

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        flange = plan.let_matrix(
            "Rf", sp.expand(pose.R * sp.Matrix(3, 3, [constant(x) for x in robot.R_tool.T.flat]))
        )
        x = plan.let_vector("x", pose.p - pose.R * vec(lever))
        plan.explain(
            "flange rotation R_f = R·R_toolᵀ and a point of axis 6: x = p − R_f·(t₀ − x₀)",
            equation("x", pose.p - pose.R * vec(lever)),
        )
        three_parallel(plan, sub_chain(robot, list(range(6)), q, robot.tool_point()), flange, x, tol)

    where = "meet at" if meeting else "are skew; axis 6 passes nearest axis 5 at"
    first = (
        ["q1 by projection on the parallel axes (SP4)", "q5 by projection (SP4), q6 by subproblem 1"]
        if meeting
        else [
            "q1 by a trig quadric: two projections of rot5ᵀ·k are known (up to 4 roots)",
            "q5 and q6 by subproblem 1",
        ]
    )
    return Decomposition(
        pattern="three parallel axes 2 ∥ 3 ∥ 4, "
        + ("axes 5 and 6 meeting" if meeting else "skew axes 5 and 6"),
        summary=[
            f"axes 5 and 6 {where} x₀ = ({x0[0]:.6g}, {x0[1]:.6g}, {x0[2]:.6g})",
            *first,
            "q3 by distance, q2 by subproblem 1 (planar 2R in the plane of the parallel axes)",
            "q4 takes up the rest of the rotation (subproblem 1)",
        ],
        derive=derive,
    )


def _orientation_only(robot: Robot, tol: float) -> Decomposition:
    """rotation3d with three revolute joints: rot1·rot2·rot3 = R·R_toolᵀ, whatever the offsets (they
    move the tool, not its rotation), so any three axes with consecutive ones not parallel are a
    wrist: the spherical-wrist derivation applies to their directions."""
    joints = [0, 1, 2]
    if robot.dof != 3 or not all(j.revolute for j in robot.joints):
        raise NoDecomposition("rotation3d closed forms need three revolute joints")
    chain = sub_chain(robot, joints, None, robot.tool_point())
    if chain.parallel(0, 1, tol) or chain.parallel(1, 2, tol):
        raise NoDecomposition("rotation3d: consecutive axes are parallel (the rotations do not span SO(3))")

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        target = plan.let_matrix(
            "Rt", sp.expand(pose.R * sp.Matrix(3, 3, [constant(x) for x in robot.R_tool.T.flat]))
        )
        plan.explain("orientation task: rot1·rot2·rot3 = R·R_toolᵀ (offsets do not rotate the tool)")
        spherical_wrist(plan, sub_chain(robot, joints, q, robot.tool_point()), target)

    return Decomposition(
        pattern="orientation: three-axis wrist",
        summary=[
            "the offsets do not rotate the tool: rot1·rot2·rot3 = R·R_toolᵀ",
            "q2 by projection (SP4), q1 and q3 by subproblem 1",
        ],
        derive=derive,
    )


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


def _heading_split(robot: Robot, tol: float) -> Decomposition:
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
    t0 = robot.tool_point()
    o_k = robot.joint_points()[k]
    others = [i for i in range(robot.dof) if i != k]
    fam = _need_family(sub_chain(robot, others, None, o_k), tol, f"point on axis {k + 1}")

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        R_chain = turn_about_axis(plan, pose, c, a, b, psi0)
        plan.explain(
            f"angle about {a_name}: the chain turns by θ = ψ − ψ₀, "
            f"ψ = atan2(({a_name}×{b_name})·u, {b_name}·u), "
            "u = R·d",
            equation("ψ₀", sp.Float(psi0)),
        )
        p = pose.p
        if planar:  # the tool stays in its plane; the target's z is not constrained
            p = sp.Matrix([pose.p[0], pose.p[1], sp.Float(float(t0[2]))])
        point = plan.let_vector("axis_point", p - R_chain * vec(t0 - o_k))
        plan.explain(f"point on axis {k + 1}: o = p − rot(a, θ)·(t₀ − o₀)", equation("o", point))
        fam.derive(plan, sub_chain(robot, others, q, o_k), point)
        R_w = undo_chain_rotation(plan, robot, q, k, R_chain)
        single_axis(plan, sub_chain(robot, [k], q, t0), R_w)

    return Decomposition(
        pattern=f"heading split about {a_name}: {fam.name} + joint {k + 1}",
        summary=[
            f"every revolute axis is parallel to {a_name}: the angle fixes the chain's turn, hence the point "
            f"on axis {k + 1}",
            f"joints {', '.join(str(i + 1) for i in others)} place that point: {fam.name}",
            f"joint {k + 1} takes up the angle (subproblem 1)",
        ],
        derive=derive,
    )


def _look_at(robot: Robot, tol: float) -> Decomposition:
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
    h1, h2 = robot.H

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        w = plan.let_vector("sight", pose.p - vec(centre))
        plan.explain("the target seen from the meeting point of the axes", equation("w", w))
        s = plan.fresh("distance")
        solve_prismatic_length(
            plan,
            s,
            u0,
            vec(e),
            w.dot(w),
            scale=robot.length_scale(),
            what="distance from the lens to the target",
        )
        v = plan.let_vector("v", vec(e) + vec(u0) * s)
        sp4_projection(
            plan,
            q[1],
            vec(h1),
            h2,
            v,
            vec(h1).dot(w),
            what="tilt: h1·rot2·v = h1·w",
            scale=robot.length_scale(),
            free_value=free_value(robot, 1),
            joint_index=1,
        )
        sp1_rotate_onto(
            plan,
            q[0],
            h1,
            rot(h2, q[1]) * v,
            w,
            what="pan",
            scale=robot.length_scale(),
            free_value=free_value(robot, 0),
            joint_index=0,
        )

    return Decomposition(
        pattern="look-at: pan-tilt head (distance, then subproblem 2)",
        summary=[
            "the distance s to the target from |e + s·u₀| = |t − c|",
            "rot1·rot2·(e + s·u₀) = t − c: tilt by projection on the pan axis (SP4), pan by SP1",
        ],
        derive=derive,
    )


def _direction_wrist_split(robot: Robot, tol: float) -> Decomposition:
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
    fam = _need_family(sub_chain(robot, [0, 1, 2], None, c0), tol, "wrist centre")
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


def _level_arm(robot: Robot, tol: float) -> Decomposition:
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
    t0, o_last = robot.tool_point(), O[-1]
    carried = o_last - O[passive[0]]
    position = rrr_parallel_23_carrying(carried)
    arm = [0, *active_group]
    probe = sub_chain(robot, arm, None, O[passive[0]])
    if not (probe.parallel(1, 2, tol) and not probe.parallel(0, 1, tol)):
        raise refuse

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        R_chain = turn_about_axis(plan, pose, c, a, b, psi0)
        plan.explain(
            f"level flange: the chain turns by θ = ψ − ψ₀ about {a_name} only (the passive joints undo the "
            "arm's turn)",
            equation("ψ₀", sp.Float(psi0)),
        )
        point = plan.let_vector("axis_point", pose.p - R_chain * vec(t0 - o_last))
        plan.explain(f"point on axis {n}: o = p − rot(a, θ)·(t₀ − o₀)", equation("o", point))
        position(plan, sub_chain(robot, arm, q, O[passive[0]]), point)
        for k, sources, offset in robot.couplings:
            value = sum((constant(m) * q[j] for j, m in sources), sp.Integer(0)) + constant(offset)
            plan.explain(f"passive joint {k + 1} follows its coupling", equation(str(q[k]), value))
            plan.assign(q[k], sp.expand(value))
        # joint n takes up the rest of θ: sₙ·qₙ = θ − s₁·q₁, by subproblem 1 on the chain's turn
        R_w = undo_chain_rotation(plan, robot, q, n - 1, R_chain)
        single_axis(plan, sub_chain(robot, [n - 1], q, t0), R_w)

    return Decomposition(
        pattern="level-flange palletiser: RRR 2 ∥ 3 carrying the level link + passive joints + last joint",
        summary=[
            f"joints {', '.join(str(i + 1) for i in group)} turn about parallel axes and cancel: "
            "the flange stays level",
            f"the angle about {a_name} fixes the point on axis {n}",
            "joints 1–3 place it (RRR 2 ∥ 3, the level link carried by joint 1)",
            f"passive joints {', '.join(str(k + 1) for k in passive)} by their couplings; "
            f"joint {n} takes the angle",
        ],
        derive=derive,
    )
