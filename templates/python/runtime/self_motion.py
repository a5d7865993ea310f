"""A redundant arm's self-motion and its free joints' feasible ranges, sampled.

Self-motion: sample v evenly along the first free joint (at each grid value of the others); link each
solution to the curve whose last point is nearest (a joint step of at most _SELF_MOTION_JUMP plus the
sample spacing), else it starts a curve; solutions outside the limits are not returned, so the curves
stop there. Feasible ranges: the values of each free joint where the pose has a solution, sampled,
each change bisected. ``solve_at`` is the closed form's solve at the pose entries and free values.
"""

import math

from free_search import _free_range, _product
from robot_stand_in import FREE_JOINTS
from seed import _distance, _nearest

# ---- runtime ----

_SELF_MOTION_JUMP = 0.5  # radians: a larger joint step between samples starts another curve
_MOST_SAMPLES = 100_000  # samples a free joint at most (two free joints: their square is solved)


def _free_ranges(values, samples, tol, solve_at):
    """The intervals [(a, b), ...] of the free joint's values at which the pose has a solution inside
    the limits (with two or more free joints, a list of them for each: the values at which a solution
    exists at some value of the others, those sampled on a grid of `samples` values each).
    `samples` values evenly over the joint's range (ends included), then each change between a
    value with solutions and one without bisected to `tol`, each end a value with solutions. A window
    narrower than the spacing of the samples may be missed; a continuous joint's window across ±π is
    given as two intervals, one at each end of [-π, π]."""
    samples = _sample_count(samples)
    try:  # a string is refused, never parsed
        tol = float(tol) if not isinstance(tol, (str, bytes, bool)) else math.nan
    except (TypeError, ValueError):
        tol = math.nan
    if not 0.0 < tol < math.inf:
        raise ValueError("tol: a positive number")
    ranges = [_free_range(j) for j in FREE_JOINTS]
    grid = [_even(lo, hi, samples) for lo, hi in ranges]

    def reaches(k, v):
        others = _product([*grid[:k], [v], *grid[k + 1 :]])
        return any(solve_at(values + tuple(free), False, False).solutions for free in others)

    out = [_intervals(lambda v, k=k: reaches(k, v), grid[k], hi, tol) for k, (_, hi) in enumerate(ranges)]
    return out[0] if len(FREE_JOINTS) == 1 else out


def _sample_count(samples):
    """`samples` as an int from 2 to _MOST_SAMPLES; a ValueError naming it otherwise (a float, a
    string or a bool is refused, as numbers elsewhere)."""
    try:
        if isinstance(samples, bool):
            raise TypeError
        count = samples.__index__()  # an int (or numpy's), never a float rounded
    except (AttributeError, TypeError):
        raise ValueError(f"samples: expected an integer, got {type(samples).__name__}") from None
    if not 2 <= count <= _MOST_SAMPLES:
        raise ValueError(f"samples: from 2 to {_MOST_SAMPLES}, got {count}")
    return count


def _even(lo, hi, samples):
    """`samples` values evenly from lo to hi, both included."""
    return [lo + (hi - lo) * k / (samples - 1) for k in range(samples)]


def _intervals(reaches, grid, hi, tol):
    """The intervals of the values where `reaches` holds: its changes along `grid` (up to hi) bisected
    to `tol`."""

    def edge(inside, outside):  # the last value with solutions between the two
        while abs(outside - inside) > tol:
            middle = 0.5 * (inside + outside)
            if middle in (inside, outside):  # adjacent floats: a `tol` below their spacing is met
                break
            inside, outside = (middle, outside) if reaches(middle) else (inside, middle)
        return inside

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
    values of the first free joint (with more free joints, the curves at each of `samples` values of
    the others, evenly over their ranges), cut at the joint limits."""
    samples = _sample_count(samples)
    ranges = [_free_range(j) for j in FREE_JOINTS]
    others = _product([_even(lo, hi, samples) for lo, hi in ranges[1:]])
    return [curve for held in others for curve in _curves(values, samples, solve_at, ranges[0], held)]


def _curves(values, samples, solve_at, first_range, held):
    """The self-motion's curves along the first free joint, the others at `held`."""
    lo, hi = first_range
    step = (hi - lo) / (samples - 1)
    curves, growing = [], []
    for k in range(samples):
        solutions = list(solve_at(values + (lo + k * step, *held), False, False).solutions)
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
