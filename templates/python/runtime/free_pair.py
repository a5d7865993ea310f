"""The refinement of a seed search over two free joints (n = m + 2): the solution nearest the seed
next to the nearest sample, by Gauss-Newton over the plane of the free values v = (v₁, v₂).

d(v) = Σ w_j (q_j(v) − s_j)² along the branch, q(v) the solution at v nearest the last one; its
Jacobian dq/dv by forward differences along the branch. The steps are the least-squares ones of the
residual q − s (a small residual near the seed: about quadratic convergence), cut and halved until
d falls.
"""

import math

from robot_stand_in import DOF, FREE_JOINTS, JOINT_KINDS, LIMITS
from seed import _distance, _nearest

# ---- runtime ----

_PAIR_STEPS = 30  # at most this many Gauss-Newton steps
_DIFF_STEP = 1e-6  # radians or metres: the difference step of dq/dv along the branch
_MAX_STEP = 0.25  # radians or metres: the largest step in a free joint
_HALVINGS = 8  # ... halved this many times at most, until the distance falls
_PAIR_TOL = 1e-7  # radians or metres: a step this small ends the refinement


def _refine_nearest(at, best, seed, ranges, weights=None):
    """The solution nearest `seed` near `best` with two free joints v = (v₁, v₂): Gauss-Newton on
    d(v) = Σ w_j (q_j(v) − s_j)² along best's branch, q(v) the solution at v nearest the last one.
    dq/dv by forward differences (the columns c₁, c₂), then the step solves
    (CᵀWC)·Δv = −CᵀW·(q − s), cut to _MAX_STEP and halved until d falls (each trial takes the
    least distance over every branch at v + Δv); a free joint at a limit the step pushes past is held
    there, and the other takes its own step (the minimum along the limit)."""
    d_best = _distance(best, seed, weights)
    w = [1.0] * DOF if weights is None else weights
    for _ in range(_PAIR_STEPS):
        v = [best[j] for j in FREE_JOINTS]
        columns = []
        for k, (_, hi) in enumerate(ranges):
            h = _DIFF_STEP if LIMITS[FREE_JOINTS[k]] is None or v[k] + _DIFF_STEP <= hi else -_DIFF_STEP
            moved = _nearest(at([*v[:k], v[k] + h, *v[k + 1 :]]), best)  # the same branch
            if moved is None:
                return best
            columns.append([_difference(moved, best, j, True) / h for j in range(DOF)])
        r = [_difference(best, seed, j, False) for j in range(DOF)]
        (c1, c2) = columns
        a11, a12, a22 = (
            sum(w[j] * x[j] * y[j] for j in range(DOF)) for x, y in ((c1, c1), (c1, c2), (c2, c2))
        )
        g1, g2 = sum(w[j] * c1[j] * r[j] for j in range(DOF)), sum(w[j] * c2[j] * r[j] for j in range(DOF))
        det = a11 * a22 - a12 * a12
        if not det > 0.0:
            return best
        step = [-(a22 * g1 - a12 * g2) / det, -(a11 * g2 - a12 * g1) / det]
        held = [k for k in (0, 1) if _pushed_out(v, step, k, ranges)]
        if held:  # a free joint at a limit the step pushes past stays there: the other's own step
            k = 1 - held[0]
            step = [0.0, 0.0]
            step[k] = -(g1, g2)[k] / (a11, a22)[k]
            if len(held) == 2 or _pushed_out(v, step, k, ranges):
                return best
        scale = min(1.0, _MAX_STEP / max(abs(step[0]), abs(step[1]), 1e-300))
        for _ in range(_HALVINGS):
            trial = [x + scale * dx for x, dx in zip(v, step, strict=True)]
            trial = [
                x if LIMITS[j] is None else min(max(x, lo), hi)
                for x, j, (lo, hi) in zip(trial, FREE_JOINTS, ranges, strict=True)
            ]
            s = _nearest(at(trial), seed, weights)
            if s is not None and _distance(s, seed, weights) < d_best:
                break
            scale *= 0.5
        else:
            return best
        best, d_best = s, _distance(s, seed, weights)
        if not scale * max(abs(step[0]), abs(step[1])) > _PAIR_TOL:
            return best
    return best


def _pushed_out(v, step, k, ranges):
    """Free joint k at a limit of its range, and the step pushing it past that limit."""
    lo, hi = ranges[k]
    return LIMITS[FREE_JOINTS[k]] is not None and (
        (v[k] <= lo and step[k] < 0.0) or (v[k] >= hi and step[k] > 0.0)
    )


def _difference(a, b, j, any_turn):
    """a_j − b_j, modulo 2π for a continuous revolute joint (any revolute joint when `any_turn`)."""
    d = a[j] - b[j]
    if JOINT_KINDS[j] == "revolute" and (any_turn or LIMITS[j] is None):
        d = math.remainder(d, 2.0 * math.pi)
    return d
