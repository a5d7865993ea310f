"""The refinement of a seed search over one free joint (n = m + 1): the solution nearest the seed
next to the nearest sample.

Along the branch, d(v), the least distance over every branch at v, is followed downhill from the
sample's value by steps of doubling size until they bracket a minimum (the valley is narrow next to
a singular configuration, where the other joints move fast with v), then golden-section steps.
"""

import math

from robot_stand_in import FREE_JOINTS, JOINT_KINDS, LIMITS
from seed import _distance, _nearest

# ---- runtime ----

_FIRST_STEP = 1e-4  # radians: the first step of the refinement along the branch (doubling downhill)
_GOLDEN_TOL = 1e-7  # radians or metres: the golden-section steps stop at a bracket this wide
_GOLDEN_STEPS = 60  # ... or after this many (the bracket shrinks by 0.618 a step)


def _refine_nearest(at, best, seed, ranges, weights=None):
    """The solution nearest `seed` next to `best`, at(v) the solutions at free values v (a list)."""
    return _refined(lambda v: at([v]), best, seed, FREE_JOINTS[0], *ranges[0], weights)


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
