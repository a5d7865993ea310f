"""The refinement of a seed search over one free joint (n = m + 1): the solution nearest the seed
next to the nearest sample.

Along the branch, d(v), the least distance over every branch at v, is followed downhill from the
sample's value by steps of doubling size until they bracket a minimum (the valley is narrow next to
a singular configuration, where the other joints move fast with v), then Brent's steps: parabolic
where the parabola through the three best points is trusted, golden-section where not.
"""

import math

from robot_stand_in import FREE_JOINTS, JOINT_KINDS, LIMITS
from seed import _distance, _nearest

# ---- runtime ----

_FIRST_STEP = 1e-4  # radians: the first step of the refinement along the branch (doubling downhill)
_BRACKET_TOL = 1e-7  # radians or metres: Brent's steps stop at a bracket this wide
_BRENT_STEPS = 60  # ... or after this many
_EDGE_HALVINGS = 60  # bisection steps onto a branch's end at most (from _BRACKET_TOL to a rounding)
# the rise of the squared distance that is a jump to another branch, or to none, within 4·_BRACKET_TOL
# of Brent's best (a smooth valley rises by about |dq/dv|²·(4·_BRACKET_TOL)², 1e-9 at a speed of 100)
_EDGE_JUMP = 1e-6
# a valley whose distance rises by more than this share of d(x) inside Brent's last bracket is
# narrower than the bracket: Brent's steps again there, the bracket _BRACKET_FINER times as narrow
_STEEP_RISE = 1e-2
_BRACKET_FINER = 1e-3


def _refine_nearest(at, best, seed, ranges, weights=None):
    """The solution nearest `seed` next to `best`, at(v) the solutions at free values v (a list)."""
    return _refined(lambda v: at([v]), best, seed, FREE_JOINTS[0], *ranges[0], weights)


def _refined(at, best, seed, joint, lo, hi, weights=None):
    """The solution nearest `seed` near `best`: d(v), the least distance over every branch at v, from
    best's free value by steps of growing size (from _FIRST_STEP, doubling) while it falls, then
    Brent's steps inside the bracket found (one evaluation a step, down to _BRACKET_TOL)."""
    kept, seen = [best], []  # the best solution, and (v, d(v)) of every evaluation
    turning = JOINT_KINDS[joint] == "revolute" and LIMITS[joint] is None  # a continuous free joint

    def distance_at(v, unclamped=False):
        d = _distance_at(v, unclamped)
        seen.append((v, d))
        return d

    def _distance_at(v, unclamped):
        if turning:  # its range is a circle: the search goes on across ±π
            v = math.remainder(v, 2.0 * math.pi)
        elif not lo <= v <= hi:
            return math.inf
        s = _nearest(at(v), seed, weights)
        if s is None or (unclamped and _clamped(s)):
            return math.inf
        if _distance(s, seed, weights) < _distance(kept[0], seed, weights):
            kept[0] = s
        return _distance(s, seed, weights)

    x, fx = best[joint], _distance(best, seed, weights)  # x a turn from the value solved at (continuous)
    # the first bracket: the steps either side, inside the range unless it is a circle
    a, b = (
        (x - _FIRST_STEP, x + _FIRST_STEP)
        if turning
        else (max(lo, x - _FIRST_STEP), min(hi, x + _FIRST_STEP))
    )
    for sign in (1.0, -1.0):
        step, previous, v = _FIRST_STEP, x, x + sign * _FIRST_STEP
        d = distance_at(v)
        if not d < fx:
            continue
        while True:  # downhill: double the step while the distance keeps falling
            step *= 2.0
            after = v + sign * step
            d_after = distance_at(after)
            if not d_after < d:
                a, b = min(previous, after), max(previous, after)
                break
            previous, v, d = v, after, d_after
        x, fx = v, d
        break
    x, fx, a, b = _brent(distance_at, a, b, x, fx, _BRACKET_TOL)
    if _steep(seen, x, fx, a, b):
        # next to a straight elbow the other joints move thousands of times faster than the free one
        x, fx, a, b = _brent(distance_at, a, b, x, fx, _BRACKET_FINER * _BRACKET_TOL)
    _onto_the_edge(lambda v: distance_at(v, unclamped=True), seen, x, fx)
    return kept[0]


def _steep(seen, x, fx, a, b):
    """Whether the distance rises by more than _STEEP_RISE·d(x) at a value seen in [a, b] on x's branch
    (a rise of at most 2·d(x) + _EDGE_JUMP: past a jump is another branch's)."""
    return any(
        a <= v <= b and v != x and _STEEP_RISE * fx < d - fx and d <= 2.0 * fx + _EDGE_JUMP for v, d in seen
    )


def _clamped(q):
    """Whether a joint of q is exactly at a limit: a value a rounding past it, clamped (_expand)."""
    return any(lim and v in lim for v, lim in zip(q, LIMITS))


def _onto_the_edge(f, seen, x, fx):
    """Brent's best value x moved onto the end of its branch where one lies next to it. The nearest
    solution often sits where a joint limit cuts the branch: d jumps there (another branch, or none,
    is nearest past it), and Brent's bracket stops up to _BRACKET_TOL short of the end. Bisection
    between x and the nearest value seen past the jump (d above 2·d(x) + _EDGE_JUMP), keeping each
    midpoint that comes nearer, ends on the branch's last value to a rounding. A midpoint whose
    nearest solution was clamped onto a limit counts as past the end (the clamp moves it off the
    pose by up to the slack)."""
    jump = 2.0 * fx + _EDGE_JUMP
    past = [v for v, d in seen if not d <= jump and 0.0 < abs(v - x) <= 4.0 * _BRACKET_TOL]
    if not past:
        return
    u = min(past, key=lambda v: abs(v - x))
    for _ in range(_EDGE_HALVINGS):
        m = 0.5 * (x + u)
        if m in (x, u):
            return
        d = f(m)
        if d < fx:
            x, fx = m, d
        else:
            u = m


def _brent(f, a, b, x, fx, bracket):
    """Brent's minimisation of f in the bracket [a, b] from x (fx = f(x), the least seen): a parabola
    through the three best points where it falls inside the bracket and shrinks the steps, else a
    golden-section step into the larger part; until the bracket is `bracket` wide (or _BRENT_STEPS
    evaluations). Returns (x, f(x), a, b): the least seen and the last bracket; the caller keeps
    what each evaluation finds."""
    golden = 0.3819660112501051  # (3 − √5) / 2
    tol = 0.25 * bracket
    w, fw, v, fv = x, fx, x, fx  # the second and third best points
    d = e = 0.0  # the last step, and the one before it
    for _ in range(_BRENT_STEPS):
        m = 0.5 * (a + b)
        if abs(x - m) <= 2.0 * tol - 0.5 * (b - a):
            return x, fx, a, b
        parabolic = False
        if abs(e) > tol:  # the parabola through x, w and v: its vertex at x + p / q
            r, q = (x - w) * (fx - fv), (x - v) * (fx - fw)
            p, q = (x - v) * q - (x - w) * r, 2.0 * (q - r)
            p, q = (-p, q) if q > 0.0 else (p, -q)
            if abs(p) < abs(0.5 * q * e) and q * (a - x) < p < q * (b - x):
                e, d = d, p / q
                parabolic = True
                if x + d - a < 2.0 * tol or b - (x + d) < 2.0 * tol:  # not onto the bracket's ends
                    d = tol if m >= x else -tol
        if not parabolic:
            e = (a if x >= m else b) - x
            d = golden * e
        u = x + (d if abs(d) >= tol else (tol if d > 0.0 else -tol))
        fu = f(u)
        if fu <= fx:  # u is the new best: the bracket closes on the side of x away from it
            a, b = (x, b) if u >= x else (a, x)
            v, fv, w, fw, x, fx = w, fw, x, fx, u, fu
        else:
            a, b = (u, b) if u < x else (a, u)
            if fu <= fw or w == x:
                v, fv, w, fw = w, fw, u, fu
            elif fu <= fv or v in (x, w):
                v, fv = u, fu
    return x, fx, a, b
