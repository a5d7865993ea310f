"""From a robot to a solution plan: pick the decomposition, derive, add FK and the acceptance test."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import sympy as sp

from .analysis import DEFAULT_TOL, generic_rank, joint_merges
from .errors import METHODS
from .families import Decomposition, NoDecomposition, PoseSymbols, choose_decomposition
from .families.arm_angle import ARM_ANGLE_SUMMARY, srs_geometry
from .families.base import free_value
from .families.general_6r import general_6r_decomposition
from .kinematics import frame_of, jacobian_columns, task_frames, walk
from .model import Robot
from .plan import (
    Emit,
    KinematicsProgram,
    Let,
    PlanBuilder,
    RuntimeConfig,
    SolutionPlan,
    ensure_trig,
    prune,
    trig_names,
)
from .snap import model_error, snap_axes
from .subproblems import DEGENERATE_TOL, TANGENT_TOL
from .subproblems.rotation import axis_matrix, constant, rot
from .symbolic_kinematics import SymbolAlgebra, joint_symbols
from .tasks import AXES, READS_ROTATION, TOOL, sympy_ops
from .version import __version__

# A candidate is kept when its task residual, after polishing, is below these (relative to the
# robot's size for positions). Exact branches land near 1e-15. Rejected: branches that exist in the
# algebra but not in the geometry (an unreachable target's least-squares rotation), and the spurious
# member of a nearly multiple root, which polishing cannot bring to zero. Candidates within 1e6 times
# these (1e-4: the error of the snapped model) are polished first.
ACCEPT_POSITION = 1e-10
ACCEPT_ROTATION = 1e-10
# Candidates with a residual above this (relative) are polished by Gauss-Newton on the exact fk:
# near singular poses a discriminant close to zero costs half the digits (√ε), polishing wins them back.
POLISH = 1e-12


@dataclass
class KinematicsBlock:
    """Forward kinematics and the geometric Jacobian of the task frames as named steps."""

    steps: list[Let]
    pose: list[sp.Basic]  # 12 entries a frame: rotation rows then position, row-major over the top 3×4
    jacobian: list[list[list[sp.Basic]]]  # a frame: 6 rows (v_x, v_y, v_z, ω_x, ω_y, ω_z) × n joints


class PlanAlgebra(SymbolAlgebra):
    """The kinematics walk as a plan's named steps: each joint's axis, point and rotation and each
    frame's position get their own names (expanded), so the expressions grow linearly with the chain
    instead of multiplying out."""

    def __init__(self, plan: PlanBuilder) -> None:
        self.plan = plan

    @staticmethod
    def times(R, v):
        return sp.expand(R * axis_matrix(v))

    @staticmethod
    def composed(R, M):
        return sp.expand(R * sp.Matrix(3, 3, [constant(x) for x in np.asarray(M, dtype=float).flat]))

    @staticmethod
    def plus(a, b):
        return sp.expand(a + b)

    @staticmethod
    def minus(a, b):
        return a - b

    @staticmethod
    def cross(a, b):
        return sp.expand(a.cross(b))

    @staticmethod
    def turned(R, h, angle):
        return sp.expand(R * rot(h, angle))

    def name_axis(self, i, v):
        return self.plan.let_vector(f"w{i + 1}", v)

    def name_point(self, i, v):
        return self.plan.let_vector(f"o{i + 1}", v) if i and not v.is_zero_matrix else v

    def name_rotation(self, i, R):
        return self.plan.let_matrix(f"R{i + 1}_", R)

    def name_frame_point(self, t, p):
        return self.plan.let_vector(f"p{t + 1}_", p)


def kinematics_block(robot: Robot, q: list[sp.Symbol]) -> KinematicsBlock:
    """The task frames of T(q) = Trans(P0)·J1(q1)·Trans(P1)·…·Jn(qn)·Trans(Pn)·Rot(R_tool) and their
    geometric Jacobians: ``kinematics.walk`` as named steps (``PlanAlgebra``), a branching chain
    starting each joint from its parent's frame, then ``kinematics.frame_of`` and
    ``kinematics.jacobian_columns`` per task frame."""
    plan = PlanBuilder()
    plan.reserve(*q)
    algebra = PlanAlgebra(plan)
    steps_of = walk(robot, q, algebra)
    pose, jacobian = [], []
    for t, (link, l) in enumerate(robot.task.targets):
        R, p = frame_of(robot, steps_of, link, l, algebra, index=t)
        pose += list(R[0, :]) + [p[0]] + list(R[1, :]) + [p[1]] + list(R[2, :]) + [p[2]]
        columns = jacobian_columns(robot, steps_of, link, p, algebra)
        jacobian.append([[col[r] for col in columns] for r in range(6)])
    # In terms of sin_qk, cos_qk: the solver reuses the sines and cosines it already has.
    table = {}
    for joint, qk in zip(robot.joints, q, strict=True):
        if joint.revolute:
            sk, ck = trig_names(qk)
            table.update({sp.sin(qk): sk, sp.cos(qk): ck})
    steps = [Let(s.name, s.expr.xreplace(table)) for s in plan.steps if isinstance(s, Let)]
    pose = [sp.sympify(e).xreplace(table) for e in pose]
    jacobian = [[[sp.sympify(e).xreplace(table) for e in row] for row in J] for J in jacobian]
    return KinematicsBlock(steps, pose, jacobian)


def _frames(robot: Robot, symbols: list[sp.Symbol], inputs: bool = False) -> list[tuple[sp.Matrix, list]]:
    """(R, p) of each target frame from 12 symbols a frame: fk entries (row-major over the top 3×4),
    or with ``inputs`` the pose inputs (r11 … r33, then px, py, pz)."""
    out = []
    for t in range(len(robot.task.targets)):
        f = symbols[12 * t : 12 * t + 12]
        if inputs:
            out.append((sp.Matrix(3, 3, f[:9]), list(f[9:])))
        else:
            out.append(
                (
                    sp.Matrix([[f[0], f[1], f[2]], [f[4], f[5], f[6]], [f[8], f[9], f[10]]]),
                    [f[3], f[7], f[11]],
                )
            )
    return out


def target_symbols(robot: Robot) -> tuple[PoseSymbols, list[sp.Symbol]]:
    """The pose symbols of the first target (the families read it) and the inputs of all targets:
    r11 … r33, px, py, pz, then the same with suffix _2, _3, … for a task with several targets."""
    first = PoseSymbols.make()
    inputs = list(first.all)
    for t in range(2, len(robot.task.targets) + 1):
        inputs += [sp.Symbol(f"{s}_{t}", real=True) for s in first.all]
    return first, inputs


def task_rows(robot: Robot, inputs: list[sp.Symbol], f: list[sp.Symbol]):
    """(residual position rows, residual rotation rows, Newton rows e, their A_v and A_ω per frame) of
    the fk outputs f against the target inputs, from each constraint's definition in ``ikgen.tasks``."""
    ops = sympy_ops()
    current, target = _frames(robot, f), _frames(robot, inputs, inputs=True)
    res_p, res_r, error, maps = [], [], [], []
    for c in robot.task.constraints:
        t = robot.task.target_of(c)
        (R, p), (Rt, pt) = current[t], target[t]
        a, b = c.residual(R, p, Rt, pt, ops)
        res_p += [sp.sympify(x) for x in a]
        res_r += [sp.sympify(x) for x in b]
        e, Av, Aw = c.newton(R, p, Rt, pt, ops)
        error += [sp.sympify(x) for x in e]
        maps += [(t, Av[r], Aw[r]) for r in range(len(e))]
    return res_p, res_r, error, maps


def _task_jacobian(kin: KinematicsBlock, maps, f: list[sp.Symbol], plan: PlanBuilder) -> list[list[sp.Basic]]:
    """J_task rows = A_v·J_v + A_ω·J_ω of each row's frame, as named steps on `plan`."""
    rows = []
    for r, (t, av, aw) in enumerate(maps):
        J = kin.jacobian[t]
        row = []
        for i in range(len(J[0])):
            e = sum(
                (sp.sympify(av[k]) * J[k][i] + sp.sympify(aw[k]) * J[3 + k][i] for k in range(3)),
                sp.Integer(0),
            )
            row.append(e if e.is_Number or e.is_Symbol else plan.let(f"jt{r}_{i}_", e))
        rows.append(row)
    return rows


NUMERIC_RESTARTS = 64  # default budget of starts of a generated numeric solver
NUMERIC_MAX_SOLUTIONS = 16  # distinct solutions a numeric solver collects at most (first_only=False)


def derive(
    robot: Robot, tol: float = DEFAULT_TOL, method: str = "auto", reason: str | None = None
) -> SolutionPlan:
    """Derive the solver of ``robot`` as a plan.

    ``method``: "analytic" (raises NoDecomposition when no closed form fits), "numeric" (the damped
    Newton with restarts of the runtime), "auto" (a closed form where one fits, else numeric), or
    "general6r" (the general 6R eliminant, even where a special family fits; NoDecomposition where it
    is degenerate).
    The closed forms are those of the ideal robot (axis relations within tol snapped exact); fk,
    the acceptance test and the polishing steps use the robot as given. ``reason``: why a numeric
    solver was asked for (the derivation's first line says it).

    A numeric solver holds one joint of each pair that only moves together (exactly coaxial, or
    parallel slides: ``analysis.joint_merges``), and each joint the task does not see, by one more
    equation, as a passive joint's (``hold_for``: at its free value, or along the diagonal of the
    pair's limits): the damped Newton then finds one member of each such family, not many points of
    one, and the held joint is named free (``free_flags``).
    """
    if method not in METHODS:
        raise ValueError(f"method: expected one of {', '.join(METHODS)}, got {method!r}")
    ideal, moves = snap_axes(robot, tol)
    pose, inputs = target_symbols(robot)
    q = list(joint_symbols(robot))
    # On a snapped model the poses are off by about the snap: a discriminant may be negative by that
    # much at a reachable boundary pose (a stretched arm). Such roots are taken at the tangent and
    # left to the polishing on the true fk.
    # The largest move understates how far the snapped model's poses are off (3-15 times on real and
    # random arms): the bands take the measured model error too.
    snap = max([m.angle for m in moves] + [m.distance / robot.length_scale() for m in moves] + [0.0])
    snap = max(snap, model_error(robot, ideal)) if moves else snap
    plan = PlanBuilder(
        tangent_tol=max(TANGENT_TOL, 10.0 * snap), degenerate_tol=max(DEGENERATE_TOL, 10.0 * snap)
    )
    plan.reserve(*q, *inputs)
    decomposition, why = None, reason or "requested (--method numeric)"
    if method != "numeric":
        try:
            if method == "general6r":  # the eliminant even where a special family fits (to check it)
                decomposition = general_6r_decomposition(ideal, tol)
            else:
                decomposition = choose_decomposition(ideal, tol)
        except NoDecomposition as exc:
            if method in ("analytic", "general6r") or robot.dof < robot.task_dimension:
                raise
            why = f"no closed form: {exc}"
    numeric = decomposition is None
    family = 0
    model = robot  # the robot the solver's fk, residual and Jacobian are written for
    if numeric:
        moves = []  # the numeric solver works on the robot as given
        holds = [hold_for(robot, mg) for mg in joint_merges(robot, PIN_TOL)]
        model = _pinned(robot, holds)
        family = _family_dimension(robot, len(holds))
        decomposition = Decomposition(
            pattern="numeric: damped Newton with restarts"
            + (f" ({', '.join(_pin_name(h) for h in holds)})" if holds else ""),
            summary=[
                f"numeric solver ({why})",
                "damped Newton on the exact fk and Jacobian, joint limits by projection, from the seed "
                f"(or mid-range) and then up to {NUMERIC_RESTARTS - 1} pseudo-random starts; one solution "
                "a call, status 'numeric'",
                *[f"{h.text} (one more Newton row): a family is found once" for h in holds],
                *(
                    [
                        f"every solution lies on a {family}-dimensional family (the generic rank is below "
                        "min(n, m)): status 'infinite', the joints that move along it (the Jacobian's null "
                        "space at the solution) named free"
                    ]
                    if family
                    else []
                ),
            ],
            derive=lambda plan, pose, q: None,
        )
    decomposition.derive(plan, pose, q)
    if numeric:
        plan.free_flags = {h.joint: sp.true for h in holds}
    names = [trig_names(qk) if j.revolute else (None, None) for j, qk in zip(robot.joints, q, strict=True)]
    plan.steps = ensure_trig(plan.steps, q, names)
    plan.steps.append(Emit())
    flags = {s for s in plan.singular_flags if isinstance(s, sp.Symbol)} | set(plan.free_flags.values())
    steps = prune(plan.steps, set(q) | flags)
    kin = kinematics_block(model, q)
    # a passive joint's equation r = q_k − Σ m·q_s − offset rides along as one more fk entry
    # (wrapped to (−π, π] for a revolute one: its 2π turns are the same joint position)
    couplings = []
    for k, src, off in model.couplings:
        r = sp.expand(q[k] - sum((constant(m) * q[j] for j, m in src), sp.Integer(0)) - constant(off))
        couplings.append(sp.atan2(sp.sin(r), sp.cos(r)) if robot.joints[k].revolute else r)
    kin.pose = kin.pose + couplings
    fk_lets = prune(kin.steps, _symbols_of(kin.pose))
    f = [sp.Symbol(f"f{k}", real=True) for k in range(len(kin.pose))]
    res_p, res_r, error, maps = task_rows(model, inputs, f)
    extra = f[len(f) - len(couplings) :] if couplings else []
    res_r += extra
    error += [-x for x in extra]
    # the acceptance test only needs the fk entries the residuals read
    read = _symbols_of(res_p + res_r)
    check_outputs = [e if f[k] in read else sp.Integer(0) for k, e in enumerate(kin.pose)]
    # fk and the task Jacobian (which may read the fk entries f and the target) for the polish
    jac_plan = PlanBuilder()
    jac_plan.reserve(*q, *inputs, *f, *[s.name for s in kin.steps])
    jac_plan.steps = [*kin.steps, *[Let(fk, e) for fk, e in zip(f, kin.pose, strict=True)]]
    jacobian = _task_jacobian(kin, maps, f, jac_plan)
    for k, src, _ in model.couplings:  # ∂(q_k − Σ m·q_s)/∂q: a constant row
        row = [sp.Integer(0)] * robot.dof
        row[k] = sp.Integer(1)
        for j, m in src:
            row[j] = row[j] - constant(m)
        jacobian.append(row)
    fkj_steps = prune(jac_plan.steps, set(f) | _symbols_of(sum(jacobian, [])))
    # on the ideal model, whose shoulder and wrist meet exactly; the fk judges every candidate
    arm_angle = srs_geometry(ideal, tol) if plan.free_inputs and not numeric else None
    free_inputs = sorted(plan.free_inputs)  # the free values after the pose, in joint order
    return SolutionPlan(
        name=robot.name,
        pattern=decomposition.pattern,
        joint_names=robot.joint_names,
        joint_kinds=[j.kind for j in robot.joints],
        limits=[j.limits for j in robot.joints],
        task=robot.task.kind,
        spec_source=robot.source,
        spec_hash=robot.spec_hash,
        inputs=inputs + [s for _, s in free_inputs],
        joints=q,
        steps=steps,
        singular_flags=[s for s in plan.singular_flags if s is not sp.false],
        free_flags=plan.free_flags,
        free_values=[free_value(robot, i) for i in range(robot.dof)],
        kinematics=KinematicsProgram(
            fk_steps=fk_lets,
            fk_outputs=kin.pose,
            fk_symbols=f,
            check_steps=prune(kin.steps, _symbols_of(check_outputs)),
            check_outputs=check_outputs,
            fkj_steps=fkj_steps,
            fkj_outputs=f,
            jacobian_outputs=jacobian,
            newton_error=error,
            residual_position=res_p,
            residual_rotation=res_r,
        ),
        runtime=RuntimeConfig(
            accept_position=ACCEPT_POSITION * robot.length_scale(),
            accept_rotation=ACCEPT_ROTATION,
            # at most 5e-10 in the largest entry, so that every solution meets 1e-9 as a distance and
            # an angle too (up to √3 and √2 times the largest entry): a flagged candidate further off is
            # a failed polish, not the model's limit
            accept_singular=min(0.5e-9 / ACCEPT_ROTATION, max(1.0, 10.0 * snap / ACCEPT_ROTATION)),
            tangent_band=plan.tangent_tol,
            polish_position=POLISH * robot.length_scale(),
            polish_rotation=POLISH,
            # a redundant arm's free joint is an input, not a joint the recovery may turn
            end_turns=[] if numeric else [t for t in _end_turns(robot) if t[0] not in dict(free_inputs)],
            reads_rotation=any(c.kind in READS_ROTATION for c in robot.task.constraints),
            heading_checks=_heading_checks(robot, inputs),
            arm_angle=arm_angle,
        ),
        max_solutions=NUMERIC_MAX_SOLUTIONS if numeric else plan.branch_product,
        derivation=[
            *[_summary(s) for s in decomposition.summary],
            *([_summary(ARM_ANGLE_SUMMARY)] if arm_angle is not None else []),
            *[_summary(f"snapped to the exact model, {m.describe()}") for m in moves],
            *plan.derivation,
        ],
        ikgen_version=__version__,
        method="numeric" if numeric else "closed form",
        restarts=NUMERIC_RESTARTS if numeric else 0,
        family_dimension=family if numeric else 0,
        target_frames=robot.task.targets,
        constraints=tuple(robot.task.constraints),
        free_joints=[j for j, _ in free_inputs],
    )


PIN_TOL = 1e-9  # joints are held for the numeric solver only where they move together exactly


def _end_turns(robot: Robot) -> list[tuple[int, str, tuple[float, ...], tuple[float, ...]]]:
    """The end joints whose turn moves every target pose rigidly (``RuntimeConfig.end_turns``):
    fk(q + d·e₁) = E₁(d)·fk(q) for a revolute joint 1 that moves every target frame, and
    fk(q + d·eₙ) = fk(q)·Eₙ′(d) for a revolute last joint under a single full-pose tool target,
    with Eₙ′ the joint's rotation seen in the task frame at q = 0."""
    out = []
    targets = robot.task.targets
    if robot.joints[0].revolute and all(0 in robot.ancestors(link) for link, _ in targets):
        out.append((0, "base", tuple(map(float, robot.H[0])), tuple(map(float, robot.joint_points()[0]))))
    n = robot.dof - 1
    full_pose = [c.kind for c in robot.task.constraints] == ["transform6d"]
    if n > 0 and robot.joints[n].revolute and full_pose and targets[0][0] == TOOL and robot.serial:
        T0 = task_frames(robot, np.zeros(robot.dof))[0]
        R0, t0 = T0[:3, :3], T0[:3, 3]
        axis, point = R0.T @ robot.H[n], R0.T @ (robot.joint_points()[n] - t0)
        out.append((n, "tool", tuple(map(float, axis)), tuple(map(float, point))))
    return out


def _family_dimension(robot: Robot, held: int) -> int:
    """n − r − held when the generic rank r of the task Jacobian leaves min(n, m) − r − held > 0
    (a degenerate chain that no hold explains: a spherical shoulder and wrist with the tool at the
    wrist centre), else 0. The numeric solver then finds one member of each family."""
    n, m = robot.dof, robot.task_dimension
    r = generic_rank(robot)
    return n - r - held if min(n, m) - r - held > 0 else 0


@dataclass
class Hold:
    """How the numeric solver takes one member of a family of joints that move together: joint
    ``joint`` follows q = Σ m·q_source + offset (a passive joint's equation, one more Newton row)."""

    joint: int
    sources: tuple[tuple[int, float], ...]
    offset: float
    text: str


def _span(robot: Robot, i: int) -> tuple[float, float] | None:
    """A joint's limits, None where it has none, or (revolute) where they span a whole turn."""
    lim = robot.joints[i].limits
    if lim is None or robot.joints[i].revolute and lim[1] - lim[0] >= 2 * np.pi:
        return None
    return lim


def hold_for(robot: Robot, mg) -> Hold:
    """The hold of one merge: a joint the task does not see stays at its free value; of a pair that
    moves together (q_keep + s·q_drop is what counts), a joint with limits is held at its free value
    when the other has none (that one reaches every sum), and with both limited the dropped joint
    follows the keeper along the diagonal of their box, from the corner of the smallest sum to that
    of the largest, so every sum the two can make is made."""
    if mg.keep is None:
        v = free_value(robot, mg.drop)
        return Hold(mg.drop, (), v, f"{mg.describe()}: joint {mg.drop + 1} is free, held at {v:g}")
    a, b = _span(robot, mg.keep), _span(robot, mg.drop)
    if a is None or b is None:
        j = mg.drop if a is None else mg.keep
        v = free_value(robot, j)
        return Hold(j, (), v, f"{mg.describe()}: joint {j + 1} is free, held at {v:g}")
    # the keeper runs over its range; the dropped joint from u to w along it, so the sum runs over
    # (a1 − a0) + s·(w − u): the whole range of both for slides, at most one turn for revolute joints
    # (two sums a turn apart are one pose: a longer diagonal would list one family twice)
    lo, hi = b
    need = hi - lo if not robot.joints[mg.drop].revolute else min(hi - lo, 2 * np.pi - (a[1] - a[0]))
    centre = min(max(free_value(robot, mg.drop), lo + need / 2), hi - need / 2)
    u, w = centre - mg.sign * need / 2, centre + mg.sign * need / 2
    slope = (w - u) / (a[1] - a[0])
    offset = u - slope * a[0]
    return Hold(
        mg.drop,
        ((mg.keep, slope),),
        offset,
        f"{mg.describe()}: joint {mg.drop + 1} is free; the solver takes q{mg.drop + 1} = "
        f"{slope:.6g}·q{mg.keep + 1} {'−' if offset < 0 else '+'} {abs(offset):.6g}, which reaches every "
        "sum (modulo a turn) within both limits",
    )


def _pinned(robot: Robot, holds: list[Hold]) -> Robot:
    """The robot with each held joint a passive joint (its hold's equation)."""
    if not holds:
        return robot
    joints = list(robot.joints)
    for h in holds:
        joints[h.joint] = replace(joints[h.joint], mimic=h.sources, mimic_offset=h.offset)
    return replace(robot, joints=tuple(joints))


def _pin_name(h: Hold) -> str:
    return f"joint {h.joint + 1} held"


def _heading_checks(robot: Robot, inputs: list[sp.Symbol]) -> list[tuple[sp.Basic, sp.Basic]]:
    """(b·u_t, c·u_t), u_t = R_t·d, for each constraint measuring an angle about axis a from b (c = a × b)."""
    out = []
    targets = _frames(robot, inputs, inputs=True)
    for c in robot.task.constraints:
        if c.kind in ("translation_axis_angle4d", "translation_xy_orientation3d"):
            Rt = targets[robot.task.target_of(c)][0]
            a, b = c.angle_axes
            u = Rt * sp.Matrix(c.direction)
            bx = sp.Matrix(AXES[b])
            cx = sp.Matrix(AXES[a]).cross(bx)
            out.append((sp.nsimplify(bx.dot(u), rational=False), sp.nsimplify(cx.dot(u), rational=False)))
    return out


def _symbols_of(exprs: list[sp.Basic]) -> set[sp.Symbol]:
    return set().union(*(sp.sympify(e).free_symbols for e in exprs))


def _summary(text: str):
    from .plan import ExplainStep

    return ExplainStep(text)
