"""A redundant arm's solutions nearest a seed, searched over its free joints.

Problem: the closed form gives every solution with the free joints (FREE_JOINTS, one for n = m + 1,
two for n = m + 2) at values v; a caller with a current configuration (the seed) wants the
solutions nearest it.

Along the seed's own branch (the default with a seed, seed_onto.py's _near_search): land the seed on the pose
(the numeric solver's damped Newton, from the seed, then from pseudo-random starts), slide it along
its self-motion to the point nearest the seed (seed_onto.py's Gauss–Newton steps, each landed back
on the pose), and return every solution at that point's free values: the closed form's, exact. This
is what a planner tracking a path asks for, at the cost of a few Newton steps and one closed-form
solve.

Over the free joints' ranges (search='global', no seed, every turn, or nothing found along the
branch): along one branch, the distance d(v) from the seed to the solution at v is continuous.
Sample v first where the seed lands on the pose (``onto(values, seed, restarts)``: the numeric
solver's damped Newton from the seed; next to a fold or a limit the seed's branch can live in a
sliver of v narrower than any sampling), then at the seed's own values and six next to each
(_NEAR_SEED: next to a joint limit the window of v where the seed's branch stays inside the limits
can be narrower than the samples), and on a grid across the free joints' ranges (their limits, or
one turn: _FREE_SAMPLES values for one free joint, _GRID_SAMPLES a joint for two); where none has a
solution (a narrow window of v), finer once, then where one of _RESTARTS starts lands. Then refine the
nearest solution (``_refine_nearest``: free_one.py along one free joint, free_pair.py over two).
Every solution found is returned, nearest the seed first. ``solve_at(values, all_turns,
ignore_limits)`` is the closed form's solve at the pose entries with v after them: the Python
module's, or the compiled solver's.
"""

import math

from free_one import _refine_nearest
from free_values import _free_values, _near_turn
from result import IKResult
from robot_stand_in import DOF, FREE_JOINTS, JOINT_KINDS, LIMITS
from seed import _distance, _nearest

# ---- runtime ----

_FREE_SAMPLES = 24  # samples of the free joint's range for seed=
_GRID_SAMPLES = 10  # ... and of each free joint's with two (a grid of 100)
# ... and the seed's own free value with six next to it, in sample spacings: next to a joint limit the
# window of v where the seed's branch stays inside the limits can be narrower than the spacing
_NEAR_SEED = (0.0, -0.125, 0.125, -0.25, 0.25, -0.5, 0.5)
_RESTARTS = 32  # where no sample has a solution: the numeric solver's starts, for one that does
# radians or metres: a solution this near one found is that one (the refinement's bracket, 1e-7 in
# the free values, moves the other joints by a few times that)
_REPEAT = 1e-6


def _free_range(joint):
    """The free joint's range: its limits, or one turn."""
    limits = LIMITS[joint]
    return (-math.pi, math.pi) if limits is None else limits


def _mid_range():
    return [0.0 if lim is None else 0.5 * (lim[0] + lim[1]) for lim in LIMITS]


def _free_search(values, seed, all_turns, ignore_limits, solve_at, weights, onto):
    """IKResult of the solutions nearest `seed` (default mid-range; the distance weighted by
    `weights`) over the free joints' ranges: status 'infinite' with the free joints named, the
    nearest solution first and as representative."""
    seed = _mid_range() if seed is None else list(_free_values(seed, DOF, "seed"))
    ranges = [_free_range(j) for j in FREE_JOINTS]
    samples, fineness = _sampling()
    spacings = [(hi - lo) / samples for lo, hi in ranges]

    def at(free):
        solutions = solve_at(values + tuple(free), all_turns, ignore_limits).solutions
        return solutions if all_turns else [_near_turn(s, seed) for s in solutions]

    def held(q):  # the free values of q, each inside its range
        return _held_free_values(q, ranges)

    # where the seed lands on the pose, then the seed's own values and those next to them (inside the
    # ranges, each once)
    landed = onto(values, seed, 1)
    near = _product(
        [
            _once([_inside_free_range(j, seed[j] + offset * spacing, lo, hi) for offset in _NEAR_SEED])
            for j, (lo, hi), spacing in zip(FREE_JOINTS, ranges, spacings, strict=True)
        ]
    )
    if landed is not None:  # first, and once (a seed on the pose lands where it is)
        near = _once([held(landed), *near])
    found = [s for v in _once(near + _grid(ranges, samples)) for s in at(v)]
    if not found:  # a narrow window: finer once
        found = [s for v in _grid(ranges, samples, fineness) for s in at(v)]
    if not found:  # a sliver no sample hits: where one of the numeric solver's starts lands
        landed = onto(values, seed, _RESTARTS)
        found = [] if landed is None else at(held(landed))
    if not found:
        return IKResult([], "none", False, [], None)
    best = _refine_nearest(at, _nearest(found, seed, weights), seed, ranges, weights)
    solutions = _in_order(_with_refined(found, best, seed, weights), seed, weights)
    return IKResult(solutions, "infinite", False, list(FREE_JOINTS), solutions[0])


def _in_order(solutions, seed, weights):
    """The solutions nearest the seed first, a tie in the order of their joint values (a total order:
    the C search lists ties alike), each once: one within _REPEAT of the one before it is dropped (a
    free joint whose range spans more than a turn gives its solutions at v and v + 2π alike)."""
    out = []
    for s in sorted(solutions, key=lambda s: (_distance(s, seed, weights), list(s))):
        if not out or max(abs(a - b) for a, b in zip(s, out[-1], strict=True)) > _REPEAT:
            out.append(s)
    return out


def _held_free_values(q, ranges):
    """The free values of q, each inside its range (see _inside_free_range)."""
    return [_inside_free_range(j, q[j], lo, hi) for j, (lo, hi) in zip(FREE_JOINTS, ranges, strict=True)]


def _inside_free_range(joint, value, lo, hi):
    """value inside the free joint's range [lo, hi]: a continuous joint's wrapped to [-π, π] (the same
    position), a limited one's clamped."""
    if LIMITS[joint] is None and JOINT_KINDS[joint] == "revolute":
        return math.remainder(value, 2.0 * math.pi)
    return min(max(value, lo), hi)


def _with_refined(found, best, seed, weights):
    """found, with best after them unless it is None; where one of them is it (within _REPEAT), the
    nearer of the two to the seed (a refinement ends nearer than the sample it started from)."""
    if best is None:
        return found
    for k, s in enumerate(found):
        if max(abs(a - b) for a, b in zip(s, best, strict=True)) <= _REPEAT:
            nearer = _distance(best, seed, weights) < _distance(s, seed, weights)
            return [*found[:k], best, *found[k + 1 :]] if nearer else found
    return [*found, best]


_seed_search = _free_search  # seed= searches over the free joints (an SRS arm: over its arm angle)


def _search_is_local(search):
    """search=None or 'local': along the seed's branch; 'global': over the free joints' range."""
    if search is None or (isinstance(search, str) and search in ("local", "global")):
        return search != "global"
    raise ValueError(f"search: expected 'local' or 'global', got {search!r}")


def _held_seed(seed, asked):
    """The seed with the free joints at the values asked: no solution's free joint is turned towards
    the seed's (they stay where they were asked), and the order by distance is the same."""
    if seed is None:
        return None
    held = list(_free_values(seed, DOF, "seed"))
    for j, v in zip(FREE_JOINTS, asked, strict=True):
        held[j] = v
    return held


def _sampling():
    """(samples a free joint, how many times finer the second try): _FREE_SAMPLES and 4 for one free
    joint, _GRID_SAMPLES and 2 a joint for more."""
    return (_FREE_SAMPLES, 4) if len(FREE_JOINTS) == 1 else (_GRID_SAMPLES, 2)


def _most_found(max_solutions):
    """The most solutions the search finds: max_solutions at each sample (the seed's and the grid's,
    or the finer grid's), and the refined one."""
    (samples, fineness), k = _sampling(), len(FREE_JOINTS)
    return max_solutions * max(len(_NEAR_SEED) ** k + samples**k, (fineness * samples) ** k) + 1


def _grid(ranges, samples, fineness=1):
    """Every combination of fineness·samples values a range, each at the middle of its slot (a range
    of one value: that value once)."""
    return _product(
        [
            _once([lo + (hi - lo) / samples * (k + 0.5) / fineness for k in range(fineness * samples)])
            for lo, hi in ranges
        ]
    )


def _once(values):
    """The values in order, each once."""
    return [v for k, v in enumerate(values) if v not in values[:k]]


def _product(axes):
    """Every combination of one value from each axis, as lists (the first axis varying slowest)."""
    out = [[]]
    for axis in axes:
        out = [[*c, v] for c in out for v in axis]
    return out
