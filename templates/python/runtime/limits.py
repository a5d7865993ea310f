"""Joint limits: each solution's values inside the limits, every 2π turn of a revolute joint on request.

A revolute value v stands for v + 2πk for every integer k; the solver returns the turn nearest zero
inside the limits (all_turns: every turn inside them, at most _TURNS_LISTED per joint, the nearest
zero first). A slide's value is kept when it is inside its limits (within _LIMIT_SLACK, clamped).
"""

import math

from robot_stand_in import _LIMIT_SLACK, _SAME, _TURNS_LISTED, _TWO_PI, JOINT_KINDS, LIMITS

# ---- runtime ----


def _as_is(kind, lim):
    """The interval of values a joint returns as they are: a revolute value in [-pi, pi] inside the
    limits (its own nearest turn), a slide's value inside its limits."""
    lo, hi = (-math.inf, math.inf) if lim is None else lim
    return (max(lo, -math.pi), min(hi, math.pi)) if kind == "revolute" else (lo, hi)


_AS_IS = tuple(_as_is(kind, lim) for kind, lim in zip(JOINT_KINDS, LIMITS))
_REVOLUTE = tuple(kind == "revolute" for kind in JOINT_KINDS)
_PERIODS = tuple(_TWO_PI if r else math.inf for r in _REVOLUTE)  # a slide's remainder by ∞ is itself


def _wrapped(q):
    """Revolute joints in [-pi, pi], slides as they are: v − 2π·round(v / 2π) (IEEE remainder, which
    leaves a value in [-π, π] as it is); an infinite revolute value gives NaN."""
    try:
        return list(map(math.remainder, q, _PERIODS))
    except ValueError:  # math.remainder refuses an infinite value
        return [
            v if p == math.inf else math.remainder(v, p) if math.isfinite(v) else math.nan
            for v, p in zip(q, _PERIODS)
        ]


def _turns(value, joint, all_turns, ignore_limits):
    """The values of one joint inside its limits: 2*pi turns of a revolute joint, the value of a slide."""
    lim = LIMITS[joint]
    if JOINT_KINDS[joint] != "revolute":
        if ignore_limits or lim is None:
            return [value]
        if lim[0] - _LIMIT_SLACK <= value <= lim[1] + _LIMIT_SLACK:
            return [min(max(value, lim[0]), lim[1])]
        return []
    principal = value if abs(value) <= math.pi else math.remainder(value, _TWO_PI)  # in [-pi, pi]
    if ignore_limits or lim is None:
        return [principal]
    if not all_turns and lim[0] <= principal <= lim[1]:
        return [principal]  # inside the limits, and no other turn is nearer zero
    low = math.ceil((lim[0] - _LIMIT_SLACK - principal) / _TWO_PI)
    high = math.floor((lim[1] + _LIMIT_SLACK - principal) / _TWO_PI)
    if low > high:
        return []
    # the turn nearest zero, then (all_turns) the nearest ones around it, at most _TURNS_LISTED
    first = last = min(max(0, low), high)  # principal is in [-pi, pi]: turn 0 is nearest zero
    while all_turns and last - first + 1 < _TURNS_LISTED and (first > low or last < high):
        down, up = abs(principal + (first - 1) * _TWO_PI), abs(principal + (last + 1) * _TWO_PI)
        if last >= high or (first > low and down <= up):
            first -= 1
        else:
            last += 1
    return [min(max(principal + k * _TWO_PI, lim[0]), lim[1]) for k in range(first, last + 1)]


def _expand(q, all_turns, ignore_limits):
    """Every joint vector q stands for inside the limits (ignore_limits: q wrapped, the principal turns)."""
    if ignore_limits:
        return [_wrapped(q)]
    if not all_turns:  # one vector at most: each joint's turn nearest zero
        for v, (lo, hi) in zip(q, _AS_IS):
            if not lo <= v <= hi:
                break
        else:
            return [list(q)]  # the usual case: every value as it is
        out = []
        for joint, (value, (lo, hi)) in enumerate(zip(q, _AS_IS)):
            choices = (value,) if lo <= value <= hi else _turns(value, joint, False, ignore_limits)
            if not choices:
                return []  # outside the limits at every turn
            out.append(choices[0])
        return [out]
    out = [[]]
    for joint, value in enumerate(q):
        choices = _turns(value, joint, True, ignore_limits)
        if not choices:
            return []  # outside the limits at every turn
        out = [prefix + [v] for prefix in out for v in choices]
    return out


def _same(a, b, all_turns, same=_SAME):
    """a and b within `same` at every joint (a revolute joint modulo 2 pi unless all_turns)."""
    for x, y, r in zip(a, b, _REVOLUTE):
        diff = abs(x - y)
        if diff > math.pi and r and not all_turns:
            diff = abs(math.remainder(x - y, _TWO_PI))
        if diff > same:
            return False
    return True
