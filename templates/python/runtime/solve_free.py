"""The public solve of a redundant arm's closed form: its free joints' values (``FREE_JOINTS``) come
after the pose entries. ``free=[v, ...]`` solves at those values (each solution with the free joints
held at the values asked: ``_held_as_asked``); without, ``_seed_search`` finds the solutions nearest
the seed, along its branch or over them (free_search.py, or an SRS arm's arm angle); the self-motion
and the free joint's feasible ranges sample them.
"""

from branches import _branch_of
from free_search import _REPEAT, _held_seed, _search_is_local, _seed_search
from free_values import _free_values
from robot_stand_in import DOF, FREE_JOINTS, LIMITS, _read_pose
from seed import _distance, _weights
from seed_onto import _near_search, _seed_onto
from self_motion import _free_ranges, _self_motion
from solve import _ordered, _solve_values

# ---- runtime ----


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


def _solve_at(values, all_turns, ignore_limits):
    """solve_all of the pose entries and the free joints' values after them, each solution with the
    free joints at the values asked."""
    result = _solve_values(values, all_turns, ignore_limits)
    asked = values[len(values) - len(FREE_JOINTS) :]
    result.solutions, result.representative = _held_as_asked(
        result.solutions, result.representative, asked, ignore_limits
    )
    if not result.solutions:
        result.status, result.singular, result.free_joints, result.branch_of = "none", False, [], None
    return result


def solve_all(pose, *, free=None, seed=None, weights=None, all_turns=False, ignore_limits=False, search=None):
    """Every solution of `pose`, with the status of the solution set (as a closed form's without free
    joints: 'none', 'finite' or 'infinite', singular, free_joints, representative; with `seed`, the
    nearest first by Σ w_j Δq_j², `weights` w). With `free` (the free joints' values) every solution
    there; without, the solutions nearest `seed` (default mid-range), status 'infinite': with a
    seed, along its own branch (search='local', the default: the seed slid along its self-motion to
    the point nearest it, and every solution there), else, or with search='global', all_turns or
    ignore_limits, searched over the free joints' range (every branch; an SRS arm's arm angle, its
    feasible arcs); search='global' with a seed keeps what its branch gives too (a branch that lives
    in a window of the range narrower than the samples, or next to the end of it).
    The result's ``free_ranges`` are the free joints' feasible ranges at the pose (free_ranges).
    """
    values, weights, local = _read_pose(pose), _weights(weights), _search_is_local(search)
    if free is None:
        near = None
        if seed is not None and not (all_turns or ignore_limits):  # along its branch, then the range
            near = _near_search(values, seed, ignore_limits, _solve_at, weights)
        result = near
        if near is None or not local:
            result = _seed_search(values, seed, all_turns, ignore_limits, _solve_at, weights, _seed_onto)
        if near is not None and not local and result.solutions:  # the range's, with the branch's
            seed_list = list(_free_values(seed, DOF, "seed"))
            merged = _merged(result.solutions, near.solutions, seed_list, weights)
            result.solutions, result.representative = merged, merged[0]
        elif near is not None and not local:
            result = near
        result.branch_of = lambda q: _branch_of(values + tuple(q[j] for j in FREE_JOINTS), q)
    else:
        asked = _free_values(free)
        result = _ordered(
            _solve_at(values + asked, all_turns, ignore_limits), _held_seed(seed, asked), weights, all_turns
        )
    result.ranges_of = lambda: _free_ranges(values, 64, 1e-7, _solve_at)  # the free joints' feasible ranges
    return result


def solve(pose, *, free=None, seed=None, weights=None, all_turns=False, ignore_limits=False, search=None):
    """Every solution of `pose` as a list of joint vectors (empty when there is none); see solve_all."""
    options = {"all_turns": all_turns, "ignore_limits": ignore_limits, "search": search}
    return solve_all(pose, free=free, seed=seed, weights=weights, **options).solutions


def self_motion(pose, *, samples=64):
    """The self-motion at `pose`: curves of joint vectors (lists) along the free joint's range, each
    cut at the joint limits (see the runtime's _self_motion)."""
    return _self_motion(_read_pose(pose), samples, _solve_at)


def free_ranges(pose, *, samples=64, tol=1e-7):
    """The feasible values of the free joint at `pose`: the intervals [(a, b), ...] where a solution
    exists inside the limits (sampled, then each end bisected to `tol`; see the runtime's
    _free_ranges)."""
    return _free_ranges(_read_pose(pose), samples, tol, _solve_at)


def _merged(solutions, extra, seed, weights):
    """The range's solutions with the branch's `extra` ones that are not within _REPEAT of one of
    them, nearest the seed first (ties in the order of their joint values, as C's merge_found)."""
    new = [
        s
        for s in extra
        if not any(max(abs(a - b) for a, b in zip(s, t, strict=True)) <= _REPEAT for t in solutions)
    ]
    return sorted(solutions + new, key=lambda s: (_distance(s, seed, weights), list(s)))
