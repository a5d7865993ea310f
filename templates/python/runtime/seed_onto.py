"""A configuration of a redundant arm inside its limits that reaches the pose, for its seed search to
sample at (the Python module's; the compiled solver's is NAME_ik_seed_onto): the numeric solver's
damped Newton from the seed, then from its pseudo-random starts; such a configuration slid along
its self-motion to the point nearest the seed; and the search along the seed's own branch that
these two make (_near_search, the default of solve(T, seed=q); free_search.py searches the range).

Slide: minimise d(q) = Σ w_j (s_j − q_j)² over the self-motion through q. Its tangents are
t_k = e_k − J⁺J e_k (free joint k's unit vector less the part the task Jacobian J sees). With one
free joint, a step along the unit tangent n is alpha = g / h: g = nᵀW(s − q) is the residual along
the curve and h its fall per unit step, measured over the step before (a secant step; h = 1, Gauss–
Newton's, on the first and where the measure is implausible): the curvature of the self-motion
makes Gauss–Newton alone converge only linearly when the seed is far. With two, Gauss–Newton over
their span: (TᵀWT) a = TᵀW (s − q). Each step is landed back on the pose by Newton; one that does not
come nearer is halved, and the slide ends where a step promises a fall below _SLIDE_GAIN of d.
"""

import math

from accept import _acceptable, _polish, _relative
from free_one import _refine_nearest
from free_search import _free_range, _held_free_values, _in_order, _with_refined
from free_values import _free_values, _near_turn
from limits import _expand
from linear import _least_squares_step
from numeric import _CONTINUOUS, _newton, _starts
from result import IKResult
from robot_stand_in import _TWO_PI, DOF, FREE_JOINTS, LIMITS, _fk_jacobian, _residual_of
from seed import _distance, _nearest

# ---- runtime ----

# the damping of the landing's Newton steps: with n > m joints the step's part along the self-motion
# is left to the damping, which a larger one makes well-defined (the same landing in C and Python)
_ONTO_DAMPING = 1e-6
_SLIDE_STEPS = 40  # the steps of one slide along the self-motion
_SLIDE_GAIN = 1e-14  # a step promising a fall of the distance below this share of it ends the slide
_SLIDE_STRIDE = 0.5  # radians or metres: the largest joint move of a step
_SLIDE_HALVINGS = 4  # a step that does not come nearer the seed is halved this many times
_SLIDE_TANGENT = 1e-9  # a free joint's share of the self-motion's tangent (|t|²) below this: none
_NEAR_RESTARTS = 128  # the starts that land the seed of _near_search (next to a straight elbow ~100)
_STALLED_NEAR = 1e-6  # a landing stalled this near the pose (relative residual) is finished undamped
_SLIDES = 3  # the slides of _near_search (another branch nearer: once more)
_STALLED_SEARCH = 1e-3  # a seed whose landing stalls this near the pose (relative) is searched over the range
_SAME_BRANCH = 1e-6  # radians or metres: the closed form's solution this near the slid point is its own
_POLISH_MOVE = 0.1  # radians or metres: a polished point farther from the slid one is not its own
_AT_LIMIT = 1e-6  # radians or metres: a joint this near a limit is against it (the slide stops there)
# the branch's end landed on (_onto_the_limit) this much farther from the seed than the slid point,
# relative: the two are one point (a valley's floor rises by ~d''·(_AT_LIMIT)², far below it)
_END_ROUNDING = 1e-9
_SECANT = (0.05, 20.0)  # the curvature a secant step trusts: the fall of the residual per step, relative


def _land(q, padded):
    """Newton with the landing's damping from q: (q, landed), finished with the numeric solver's light
    damping where it stalls next to the pose (within _STALLED_NEAR, relative): next to a straight
    elbow the damping holds back the step along the nearly null direction, and the run ends at a
    residual of 1e-7 a few milliradians from the solution."""
    q, landed = _newton(q, padded, damping=_ONTO_DAMPING)
    if not landed and _relative(*_residual_of(q, padded)) <= _STALLED_NEAR:
        q, landed = _newton(q, padded)
    return q, landed


def _seed_onto(values, seed, restarts):
    """The first configuration that reaches the pose entries `values` inside the limits from the seed,
    then from up to restarts - 1 pseudo-random starts (_land); None where none converges."""
    padded = values + (0.0,) * len(FREE_JOINTS)  # the closed form's inputs: the free values unread
    for start in _starts(seed, restarts):
        q, landed = _land(start, padded)
        if landed:
            return q
    return None


def _near_search(values, seed, ignore_limits, solve_at, weights):
    """IKResult of the solutions nearest `seed` along its own branch, as free_search.py's: the seed
    landed on the pose (_land; where it stalls next to the pose, None; where it runs off, the closed
    form's solution at the seed's own free values nearest it, else _seed_onto's _NEAR_RESTARTS
    starts), slid along its self-motion to the point
    nearest the seed (_slide_nearest), and every solution at that point's free values
    (``solve_at(values, all_turns, ignore_limits)``, the closed form). Where the nearest of those is
    another branch's, that one slides in turn (_SLIDES times at most); where a limit cuts the branch
    next to the slid point, the branch's end (_onto_the_limit); where the closed form has none on the
    slid point's branch (a family's representative elsewhere), the point itself, polished with the
    free joints held. None where nothing was found (the caller searches the ranges)."""
    seed, ranges = list(_free_values(seed, DOF, "seed")), [_free_range(j) for j in FREE_JOINTS]

    def at(free):  # the solutions at free values `free`, each turned nearest the seed
        return [_near_turn(s, seed) for s in solve_at(values + tuple(free), False, ignore_limits).solutions]

    found, free = [], None
    padded = values + (0.0,) * len(FREE_JOINTS)
    q, landed = _land(list(seed), padded)
    if not landed:
        if _relative(*_residual_of(q, padded)) <= _STALLED_SEARCH:
            # the seed stalls next to the pose (a singular pose next to it: an elbow next to straight;
            # a limit in the way), where a slide cannot tell its branch: the search over the range
            return None
        # the seed runs off: the closed form's solution at the seed's own free values nearest it
        # starts the slide (a pseudo-random start's landing may lie on any branch); else those
        found = at(_held_free_values(seed, ranges))
        q = _nearest(found, seed, weights) if found else _seed_onto(values, seed, _NEAR_RESTARTS)
    landed = q
    if landed is None:
        return None
    for _ in range(_SLIDES):
        q = _slide_nearest(values, q, seed, weights)
        if _held_free_values(q, ranges) == free:  # the slide did not move the free joints: those again
            break
        free = _held_free_values(q, ranges)
        here, own = at(free), _near_turn(q, seed)
        found += here
        nearest = _nearest(here, seed, weights)
        if here and max(abs(a - b) for a, b in zip(nearest, own, strict=True)) <= _SAME_BRANCH:
            if len(FREE_JOINTS) == 1 and _at_a_limit(nearest):
                # a limit cuts the branch there, and the slide stops a little short of it: the
                # branch's end, landed on (else refined over the free joint)
                refined = _onto_the_limit(nearest, values, at, seed, ranges, weights)
                if refined is None:
                    refined = _refine_nearest(at, nearest, seed, ranges, weights)
                found = _with_refined(found, refined, seed, weights)
            break
        if not here or _distance(nearest, seed, weights) >= _distance(own, seed, weights):
            one = len(FREE_JOINTS) == 1 and _at_a_limit(own)
            end = _onto_the_limit(own, values, at, seed, ranges, weights) if one else None
            if end is not None:
                # the slide ended against a limit where the closed form's solution at its free value
                # lies past it (a rounding of the landing): the branch's end, landed on
                found = _with_refined(found, end, seed, weights)
                break
            # none there, or none on its branch (a family's representative elsewhere): the point itself
            polished = _polished_on_pose(own, values + tuple(free), seed, ignore_limits)
            found = _with_refined(found, polished, seed, weights)
            if here and len(FREE_JOINTS) == 1:
                # or the point lies off the branch along a nearly null direction (an elbow next to
                # straight: the pose fixes the split of two nearly lined-up joints only to ~1e-4),
                # and the closed form's branch passes nearest the seed at a free value next to it
                refined = _refine_nearest(at, nearest, seed, ranges, weights)
                found = _with_refined(found, refined, seed, weights)
            break
        q = nearest  # another branch is nearer: slide it
    if not found:
        found = at(_held_free_values(landed, ranges))
    if not found:
        return None
    if len(FREE_JOINTS) > 1:  # over two, Gauss-Newton's slide ends short: refined over both
        best = _refine_nearest(at, _in_order(found, seed, weights)[0], seed, ranges, weights)
        found = _with_refined(found, best, seed, weights)
    solutions = _in_order(found, seed, weights)
    return IKResult(solutions, "infinite", False, list(FREE_JOINTS), solutions[0])


def _at_a_limit(q):
    """Whether a joint of q is within _AT_LIMIT of one of its limits."""
    return any(lim and min(abs(v - lim[0]), abs(v - lim[1])) <= _AT_LIMIT for v, lim in zip(q, LIMITS))


def _onto_the_limit(q, values, at, seed, ranges, weights):
    """The end of q's branch where the limit next to q cuts it: q with the joint nearest a limit set
    to that limit and polished with it held (the free joint moves instead, as many joints as task
    dimensions: Newton converges in a few steps, where a search over the free joint takes dozens
    of closed-form solves), then the closed form's solution at the free value reached that is this
    point. None where the polish or the closed form does not reach it, or it is farther from the
    seed than q by more than _END_ROUNDING of q's distance (the caller then refines over the free
    joint): within that, q lies on the end already, or on a minimum next to it."""
    joint, limit = min(
        ((j, v) for j, lim in enumerate(LIMITS) if lim for v in lim), key=lambda end: abs(q[end[0]] - end[1])
    )
    x = list(q)
    x[joint] = limit
    padded = values + (0.0,) * len(FREE_JOINTS)
    x = _near_turn(_polish(x, padded, *_residual_of(x, padded), held=(joint,))[0], seed)
    if not _acceptable(*_residual_of(x, padded), False):
        return None
    ends = at(_held_free_values(x, ranges))
    end = min(ends, key=lambda s: _distance(s, x)) if ends else None
    if end is None or max(abs(a - b) for a, b in zip(end, x, strict=True)) > _SAME_BRANCH:
        return None
    nearer = _distance(end, seed, weights) <= _distance(q, seed, weights) * (1.0 + _END_ROUNDING)
    return end if nearer else None


def _polished_on_pose(q, values, seed, ignore_limits):
    """q polished with the free joints held, inside the limits as every solution is (_expand) and
    turned nearest the seed, where its own fk accepts it; else None. Where that polish leaves the
    limits (a slide ended against a joint's limit, whose exact solution at the free values lies a
    rounding beyond it), q polished with the joints at their limits held instead, and else q
    itself, which landed inside them."""
    at_limits = tuple(j for j, (v, lim) in enumerate(zip(q, LIMITS)) if lim and not lim[0] < v < lim[1])
    for held in (FREE_JOINTS, at_limits, None):
        x = q if held is None else _polish(list(q), values, *_residual_of(q, values), held=held)[0]
        inside = _expand(x, False, ignore_limits)
        if inside:
            x = _near_turn(inside[0], seed)
            # (a polish past a limit that a turn brought back inside left the point: a turn away)
            moved = max(abs(a - b) for a, b in zip(x, q, strict=True))
            if moved <= _POLISH_MOVE and _acceptable(*_residual_of(x, values), False):
                return x
    return None


def _slide_nearest(values, q, seed, weights):
    """q (on the pose entries `values`, inside the limits) slid along its self-motion to the point
    nearest `seed` by Σ w_j Δq_j² (`weights` w, None: all 1); see the module docstring."""
    padded = values + (0.0,) * len(FREE_JOINTS)
    w = [1.0] * DOF if weights is None else weights
    d, previous = _distance(q, seed, weights), None
    for _ in range(_SLIDE_STEPS):
        r = [s - v for s, v in zip(seed, q, strict=True)]  # a continuous joint's modulo 2π
        r = [math.remainder(x, _TWO_PI) if c else x for x, c in zip(r, _CONTINUOUS, strict=True)]
        tangents = _tangents(q, padded)
        step = None if tangents is None else _slide_step(tangents, r, w, previous)
        if step is None:  # no self-motion the free joints drive, or none the distance depends on
            return q
        move, along = step
        gain = sum(wj * m * rj for wj, m, rj in zip(w, move, r, strict=True))  # the fall it promises, about
        if not gain > _SLIDE_GAIN * d:  # at the nearest point (or a step that is not finite)
            return q
        size = max(abs(m) for m in move)
        for halving in range(_SLIDE_HALVINGS + 1):
            fraction = math.ldexp(_SLIDE_STRIDE / size if size > _SLIDE_STRIDE else 1.0, -halving)
            trial = [v + fraction * m for v, m in zip(q, move, strict=True)]
            trial, landed = _newton(trial, padded, damping=_ONTO_DAMPING)
            d_trial = _distance(trial, seed, weights) if landed else math.inf
            if d_trial < d:
                q, d = trial, d_trial
                previous = None if along is None else (along[0], along[1], fraction * along[2])
                break
        else:
            return q
    return q


def _tangents(q, padded):
    """The self-motion's tangents at q: t_k = e_k − J⁺J e_k for each free joint k; None where a free
    joint drives no self-motion there (its own entry |t_k|² at most _SLIDE_TANGENT: rounding's)."""
    J = _fk_jacobian(q, padded)[1]
    tangents = []
    for joint in FREE_JOINTS:
        t = _least_squares_step(J, [row[joint] for row in J], 1e-12)  # J⁺J e_k
        tangents.append([(1.0 if j == joint else 0.0) - t[j] for j in range(DOF)])
        if not tangents[-1][joint] > _SLIDE_TANGENT:
            return None
    return tangents


def _slide_step(tangents, r, w, previous):
    """(move, along) towards the seed (r = s − q, weights w): with one tangent, along the unit tangent
    n (Σ w n² = 1) by alpha = g / h, g = nᵀW r the residual along it and h its fall per unit step
    since `previous` (the secant; Gauss–Newton's h = 1 where that is not in _SECANT), along =
    (n, g, alpha); with two, Gauss–Newton's step over their span, along None. None where the
    distance does not depend on the self-motion."""
    A = [[sum(wj * a * b for wj, a, b in zip(w, tk, tl, strict=True)) for tl in tangents] for tk in tangents]
    b = [sum(wj * a * rj for wj, a, rj in zip(w, tk, r, strict=True)) for tk in tangents]
    if len(tangents) == 2:
        a = _solve_small(A, b)
        return None if a is None else ([a[0] * x + a[1] * y for x, y in zip(*tangents, strict=True)], None)
    if not A[0][0] > 1e-300:
        return None
    norm = math.sqrt(A[0][0])
    n, g, alpha = [v / norm for v in tangents[0]], b[0] / norm, b[0] / norm
    if previous is not None:
        if sum(wj * x * y for wj, x, y in zip(w, n, previous[0], strict=True)) < 0.0:
            n, g, alpha = [-v for v in n], -g, -g  # the same way along the curve as the step before
        h = (previous[1] - g) / previous[2]  # 1 where the curve is straight
        if _SECANT[0] <= h <= _SECANT[1]:
            alpha = g / h
    return [alpha * v for v in n], (n, g, alpha)


def _solve_small(A, b):
    """a of the 2 × 2 system A a = b (A symmetric positive semi-definite) by Cramer's rule; None where
    A is singular."""
    det = A[0][0] * A[1][1] - A[0][1] * A[1][0]
    if not det > 1e-300:
        return None
    return [(b[0] * A[1][1] - A[0][1] * b[1]) / det, (A[0][0] * b[1] - A[1][0] * b[0]) / det]
