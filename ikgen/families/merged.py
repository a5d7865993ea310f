"""Joints that only move together (coaxial revolute joints, parallel slides, joints the task does not
see): the chain without them is solved, and each dropped joint is held at its free value.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import sympy as sp

from ..analysis import Degeneracy, Merge, without_joints
from ..model import Robot
from ..plan import PlanBuilder, ensure_trig, equation, trig_names
from ..subproblems.rotation import constant
from ..tasks import TOOL
from .base import Decomposition, NoDecomposition, PoseSymbols, free_value


def merged_decomposition(
    robot: Robot,
    merges: list[Merge],
    deg: Degeneracy,
    tol: float,
    choose: Callable[[Robot, float], Decomposition],
) -> Decomposition:
    """Solve the chain without the merged joints, then split: each dropped joint j takes its free value
    v (0, or mid-range when 0 is outside its limits), and its keeper i the rest, q_i = q′_i − s·v
    (q′_i the reduced chain's joint, s = ±1 the sense of h_j against h_i). Joints the task does not
    see are dropped with no keeper. ``choose`` picks the reduced chain's decomposition (the registry's
    choose_decomposition)."""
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
    head = f"degenerate chain: {deg.describe()}" if deg.degenerate else deg.describe()
    if not joints:  # every joint dropped: none moves the task (coaxial joints at the tool point)
        raise NoDecomposition(f"{head}; no joint moves the task")
    try:
        inner = choose(reduced, tol)
    except NoDecomposition as exc:
        raise NoDecomposition(f"{head}; without joint(s) {_joint_list(sorted(held))}: {exc}") from None
    keepers = {mg.keep: mg for mg in merges if mg.keep is not None}

    def derive(plan: PlanBuilder, pose: PoseSymbols, q: list[sp.Symbol]) -> None:
        q_red = [plan.fresh(f"{q[k]}_sum") if k in keepers else q[k] for k in kept]
        with plan.renumbered(kept.__getitem__):  # the reduced chain's joint i is joint kept[i]
            inner.derive(plan, pose, q_red)
        merged = [q_red[kept.index(k)] for k in keepers]
        names = [
            trig_names(s) if robot.joints[k].revolute else (None, None)
            for s, k in zip(merged, keepers, strict=True)
        ]
        plan.steps = ensure_trig(plan.steps, merged, names)
        for (k, mg), s_sum, (sn, cs) in zip(keepers.items(), merged, names, strict=True):
            _split(plan, robot, q, k, mg, held[mg.drop], s_sum, sn, cs)
        for j, v in held.items():
            plan.mark_free(j, sp.true)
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
    plan.mark_free(k, sp.true)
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
