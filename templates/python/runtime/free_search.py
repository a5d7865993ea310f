"""A redundant arm's free joint: its value read, the solutions nearest a seed, the self-motion.

Problem: the closed form gives every solution with the free joint (FREE_JOINTS, one for n = m + 1)
at a value v; a caller with a current configuration (the seed) wants the solutions nearest it, and a
planner the self-motion: the solutions as v sweeps its range.

Search: along one branch, the distance d(v) from the seed to the solution at v is continuous. Sample
v at the seed's own value and six values next to it (_NEAR_SEED: next to a joint limit the window
of v where the seed's branch stays inside the limits can be narrower than the samples), and at
_FREE_SAMPLES values across the joint's range (its limits, or one turn); where none has a solution
(a narrow window of v), four times finer once. Then refine the
nearest solution: d(v), the least distance over every branch at v, is followed downhill from its
value of v by steps of doubling size until they bracket a minimum (the valley is narrow next to a
singular configuration, where the other joints move fast with v), then golden-section steps.
Every solution found is returned, nearest the seed first. ``solve_at(values, all_turns,
ignore_limits)`` is the closed form's solve at the pose entries with v after them: the Python
module's, or the compiled solver's.

Self-motion: sample v evenly; link each solution to the curve whose last point is nearest (a joint
step of at most _SELF_MOTION_JUMP plus the sample spacing), else it starts a curve; solutions
outside the limits are not returned, so the curves stop there.
"""

import math

from free_values import _free_values, _near_turn
from result import IKResult
from robot_stand_in import DOF, FREE_JOINTS, JOINT_KINDS, LIMITS
from seed import _distance

# ---- runtime ----

_FREE_SAMPLES = 24  # samples of the free joint's range for seed=
# ... and the seed's own free value with six next to it, in sample spacings: next to a joint limit the
# window of v where the seed's branch stays inside the limits can be narrower than the spacing
_NEAR_SEED = (0.0, -0.125, 0.125, -0.25, 0.25, -0.5, 0.5)
_FIRST_STEP = 1e-4  # radians: the first step of the refinement along the branch (doubling downhill)
_GOLDEN_TOL = 1e-7  # radians or metres: the golden-section steps stop at a bracket this wide
_GOLDEN_STEPS = 60  # ... or after this many (the bracket shrinks by 0.618 a step)
_SELF_MOTION_JUMP = 0.5  # radians: a larger joint step between samples starts another curve


def _held_as_asked(solutions, representative, asked, ignore_limits):
    """(solutions, representative) with each free joint at the value asked: the closed form's value
    of it, wrapped or turned into the limits, is the same joint position. A repeat (another turn of
    it) is dropped; none is left when a value asked lies outside its joint's limits (unless
    ignore_limits)."""
    for j, v in zip(FREE_JOINTS, asked, strict=True):
        limits = LIMITS[j]
        if not ignore_limits and limits is not None and not (limits[0] - 1e-9 <= v <= limits[1] + 1e-9):
            return [], None
    out, chosen = [], None
    for s in solutions:
        held = list(s)
        for j, v in zip(FREE_JOINTS, asked, strict=True):
            held[j] = v
        if held not in out:
            out.append(held)
        if s is representative:
            chosen = held
    return out, chosen


def _free_range(joint):
    """The free joint's range: its limits, or one turn."""
    limits = LIMITS[joint]
    return (-math.pi, math.pi) if limits is None else limits


def _mid_range():
    return [0.0 if lim is None else 0.5 * (lim[0] + lim[1]) for lim in LIMITS]


def _nearest(solutions, q, weights=None):
    return min(solutions, key=lambda s: _distance(s, q, weights)) if solutions else None


def _free_search(values, seed, all_turns, ignore_limits, solve_at, weights=None):
    """IKResult of the solutions nearest `seed` (default mid-range; the distance weighted by
    `weights`) over the free joint's range: status 'infinite' with the free joint named, the
    nearest solution first and as representative."""
    (joint,) = FREE_JOINTS
    seed = _mid_range() if seed is None else list(_free_values(seed, DOF, "seed"))
    lo, hi = _free_range(joint)
    spacing = (hi - lo) / _FREE_SAMPLES

    def at(v):
        solutions = solve_at(values + (v,), all_turns, ignore_limits).solutions
        return solutions if all_turns else [_near_turn(s, seed) for s in solutions]

    found, near = [], []
    for offset in _NEAR_SEED:  # the seed's own value first, then values next to it (inside the range)
        v = min(max(seed[joint] + offset * spacing, lo), hi)
        if v not in near:
            near.append(v)
    for v in near + [lo + spacing * (k + 0.5) for k in range(_FREE_SAMPLES)]:
        found += at(v)
    if not found:
        found = [s for k in range(4 * _FREE_SAMPLES) for s in at(lo + spacing * (k + 0.5) / 4)]
    if not found:
        return IKResult([], "none", False, [], None)
    best = _refined(at, _nearest(found, seed, weights), seed, joint, lo, hi, weights)
    solutions = sorted(found if best in found else [*found, best], key=lambda s: _distance(s, seed, weights))
    return IKResult(solutions, "infinite", False, [joint], solutions[0])


_seed_search = _free_search  # seed= searches over the free joint (an SRS arm: over its arm angle)


def _refined(at, best, seed, joint, lo, hi, weights=None):
    """The solution nearest `seed` near `best`: d(v), the least distance over every branch at v, from
    best's free value by steps of growing size (from _FIRST_STEP, doubling) while it falls, then
    golden-section steps inside the bracket found (one evaluation a step, down to _GOLDEN_TOL)."""
    kept = [best]
    turning = JOINT_KINDS[joint] == "revolute" and LIMITS[joint] is None  # a continuous free joint

    def distance_at(v):
        if turning:  # its range is a circle: the search goes on across ±π
            v = math.remainder(v, 2.0 * math.pi)
        elif not lo <= v <= hi:
            return math.inf
        s = _nearest(at(v), seed, weights)
        if s is None:
            return math.inf
        if _distance(s, seed, weights) < _distance(kept[0], seed, weights):
            kept[0] = s
        return _distance(s, seed, weights)

    v0, d0 = (
        best[joint],
        _distance(best, seed, weights),
    )  # v0 a turn from the value solved at, for a continuous joint
    # the first bracket: the steps either side, inside the range unless it is a circle
    bracket = (
        (v0 - _FIRST_STEP, v0 + _FIRST_STEP)
        if turning
        else (max(lo, v0 - _FIRST_STEP), min(hi, v0 + _FIRST_STEP))
    )
    for sign in (1.0, -1.0):
        step, previous, v = _FIRST_STEP, v0, v0 + sign * _FIRST_STEP
        d = distance_at(v)
        if not d < d0:
            continue
        while True:  # downhill: double the step while the distance keeps falling
            step *= 2.0
            after = v + sign * step
            d_after = distance_at(after)
            if not d_after < d:
                bracket = (min(previous, after), max(previous, after))
                break
            previous, v, d = v, after, d_after
        break
    a, b = bracket
    ratio = 0.6180339887498949  # (√5 − 1) / 2
    x1, x2 = b - ratio * (b - a), a + ratio * (b - a)
    f1, f2 = distance_at(x1), distance_at(x2)
    for _ in range(_GOLDEN_STEPS):
        if not b - a > _GOLDEN_TOL:
            break
        if f1 <= f2:  # the minimum is in [a, x2]
            b, x2, f2 = x2, x1, f1
            x1 = b - ratio * (b - a)
            f1 = distance_at(x1)
        else:  # in [x1, b]
            a, x1, f1 = x1, x2, f2
            x2 = a + ratio * (b - a)
            f2 = distance_at(x2)
    return kept[0]


def _free_ranges(values, samples, tol, solve_at):
    """The intervals [(a, b), ...] of the free joint's values at which the pose has a solution inside
    the limits: `samples` values evenly over the joint's range (ends included), then each change
    between a value with solutions and one without bisected to `tol`, each end a value with
    solutions. A window narrower than the spacing of the samples may be missed; a continuous joint's
    window across ±π is given as two intervals, one at each end of [-π, π]."""
    (joint,) = FREE_JOINTS
    if int(samples) < 2:
        raise ValueError("samples: at least 2")
    if not tol > 0:
        raise ValueError("tol: a positive number")
    lo, hi = _free_range(joint)

    def reaches(v):
        return bool(solve_at(values + (v,), False, False).solutions)

    def edge(inside, outside):  # the last value with solutions between the two
        while abs(outside - inside) > tol:
            middle = 0.5 * (inside + outside)
            inside, outside = (middle, outside) if reaches(middle) else (inside, middle)
        return inside

    grid = [lo + (hi - lo) * k / (int(samples) - 1) for k in range(int(samples))]
    ranges, start, before = [], None, False
    for k, v in enumerate(grid):
        now = reaches(v)
        if now and not before:
            start = v if k == 0 else edge(v, grid[k - 1])
        elif before and not now:
            ranges.append((start, edge(grid[k - 1], v)))
        before = now
    if before:
        ranges.append((start, hi))
    return ranges


def _self_motion(values, samples, solve_at):
    """The self-motion at the pose: a list of curves, each a list of joint vectors along increasing
    values of the free joint, cut at the joint limits."""
    (joint,) = FREE_JOINTS
    if int(samples) < 2:
        raise ValueError("samples: at least 2")
    lo, hi = _free_range(joint)
    step = (hi - lo) / (int(samples) - 1)
    curves, growing = [], []
    for k in range(int(samples)):
        solutions = list(solve_at(values + (lo + k * step,), False, False).solutions)
        still = []
        for curve in growing:
            nearest = _nearest(solutions, curve[-1])
            if nearest is not None and math.sqrt(_distance(nearest, curve[-1])) <= _SELF_MOTION_JUMP + step:
                curve.append(nearest)
                solutions.remove(nearest)
                still.append(curve)
        for s in solutions:
            curve = [s]
            curves.append(curve)
            still.append(curve)
        growing = still
    return curves
