"""Solving a pose with the closed form: every candidate judged on its own fk, each distinct solution
expanded into the limits, and the status of the set.

The closed form's candidates (``_candidates``) are accepted by ``_recover`` (``_accept`` itself on
an exact model, whose closed form is complete); an odd count of a closed form whose branches come in
pairs is completed (``_complete_pairs``); then each solution is expanded into the joint limits
(``_expand``), and a value a turn or a clamp moved is judged again on its own fk; where none is
inside the limits, a family's member inside them (``_member_inside``).
An eigenvalue root finder (the general 6R) counts its real roots and says where it doubts the pose
(degenerate there); where it doubts it, or a real root gave no solution, the closed form also runs
at poses next to the target (``_nearby_pose``), each candidate judged on the target's own fk.

A redundant arm's closed form takes its free joints' values after the pose entries (``FREE_JOINTS``):
``free=[v, ...]`` solves at those values, else ``_seed_search`` looks for the solutions nearest the
seed over them. ``seed`` orders the solutions nearest it first (wrapped for continuous joints).
"""

import math

from accept import _acceptable
from branches import _branch_of
from family_limits import _member_inside
from free_search import (
    _free_ranges,
    _free_values,
    _held_as_asked,
    _near_turn,
    _seed_search,
    _self_motion,
)
from limits import _expand, _same
from nearby import _NEARBY, _nearby_pose
from recovery import _complete_pairs, _recover
from result import IKResult
from robot_stand_in import (
    _APPROXIMATE,
    _PAIRS,
    _SAME_RECOVERED,
    DOF,
    FREE_JOINTS,
    _candidates,
    _read_pose,
    _residual_of,
)
from seed import _distance, _weights

# ---- runtime ----


def solve_all(pose, *, free=None, seed=None, weights=None, all_turns=False, ignore_limits=False):
    """Every solution of `pose`, with the status of the solution set.

    status is 'none' (unreachable or outside the limits), 'finite', or 'infinite' (some joints are
    free: free_joints lists them and representative is one member of the family, the free joints at
    FREE_VALUES where the family allows it). singular is True when the pose is a singular one
    (branches meet or a family opens). With `seed` (a joint vector) the solutions come nearest it
    first, by Σ w_j Δq_j² with `weights` w (default all 1). A redundant arm (FREE_JOINTS): with
    `free` (their values) every solution there; without, the solutions nearest `seed` (default
    mid-range) over the free joints' range, status 'infinite'.
    """
    values = _read_pose(pose)
    weights = _weights(weights)
    if FREE_JOINTS and free is None:
        result = _seed_search(values, seed, all_turns, ignore_limits, _solve_values, weights)
        result.branch_of = lambda q: _branch_of(values + tuple(q[j] for j in FREE_JOINTS), q)
        return result
    result = _solve_values(values + _free_values(free), all_turns, ignore_limits)
    if seed is not None and result.solutions:  # each turn nearest the seed, the nearest solution first
        seed = _free_values(seed, DOF, "seed")
        if not all_turns:
            result.solutions[:] = [_near_turn(s, seed) for s in result.solutions]
        result.solutions.sort(key=lambda s: _distance(s, seed, weights))
    return result


def _solve_values(values, all_turns, ignore_limits):
    """solve_all of the pose entries `values` (and the free joints' values after them)."""
    solutions, singular, free_joints, representative = [], False, set(), None
    notes = {}  # an eigenvalue root finder's count of roots, and why it doubts this pose (if it does)
    try:
        candidates = list(_candidates(*values, notes=notes) if _APPROXIMATE else _candidates(*values))
    except OverflowError:  # a target so far away that its squares overflow: out of reach
        candidates = []
    found = []  # distinct solutions, each judged on its own fk: (q, singular?, free flag per joint)
    for q, is_singular, free in candidates:
        if math.isfinite(sum(q)):  # a NaN where a root finder found fewer roots
            _recover(found, q, is_singular, free, values)
    # the root finder doubted this pose, or one of its roots gave no solution: look next to it (each
    # solution lies next to one of a nearby pose's); polished onto a degenerate target, their
    # candidates spread along its flat valley: within _SAME_RECOVERED, or in one valley, they are one
    for size in _NEARBY if "doubt" in notes or len(found) < notes.get("roots", 0) else ():
        for side in ("tool", "base"):
            for turn in (size, -size):  # the other way where this way is out of reach (no candidate)
                moved = _candidates(*_nearby_pose(values, turn, side))
                moved = [(q, is_singular, free) for q, is_singular, free in moved if math.isfinite(sum(q))]
                for q, is_singular, free in moved:
                    _recover(found, q, is_singular, free, values, _SAME_RECOVERED)
                if moved:
                    break
    if _PAIRS and len(found) % 2:
        _complete_pairs(found, values)
    for group in (found, None):
        if group is None:  # nothing inside the limits: a family may pass there nonetheless
            if solutions or ignore_limits:
                break
            group = []
            for q, is_singular, free in found:
                member = _member_inside(q, free, values) if True in free else None
                if member is not None:
                    group = [(member, is_singular, free)]
                    break
        for q, is_singular, free in group:
            in_family = True in free
            for candidate in _expand(q, all_turns, ignore_limits):
                # found holds distinct solutions: only other turns (all_turns) can meet another one
                same = [s for s in solutions if _same(candidate, s, all_turns)] if all_turns else ()
                flagged = is_singular or in_family
                if not same and candidate != q and not _acceptable(*_residual_of(candidate, values), flagged):
                    continue  # a turn or a clamp into the limits moved it off the pose
                if not same:
                    solutions.append(candidate)
                singular = singular or is_singular
                if in_family:
                    free_joints.update(j for j, f in enumerate(free) if f)
                    if representative is None:
                        representative = same[0] if same else candidate
    if FREE_JOINTS:
        asked = values[len(values) - len(FREE_JOINTS) :]
        solutions, representative = _held_as_asked(solutions, representative, asked, ignore_limits)
    if not solutions:
        return IKResult([], "none", False, [], None)
    status = "infinite" if free_joints else "finite"
    return IKResult(
        solutions, status, singular, sorted(free_joints), representative, lambda q: _branch_of(values, q)
    )


def solve(pose, *, free=None, seed=None, weights=None, all_turns=False, ignore_limits=False):
    """Every solution of `pose` as a list of joint vectors (empty when there is none); see solve_all."""
    options = {"all_turns": all_turns, "ignore_limits": ignore_limits}
    return solve_all(pose, free=free, seed=seed, weights=weights, **options).solutions


def self_motion(pose, *, samples=64):
    """A redundant arm's self-motion at `pose`: curves of joint vectors (lists) along the free joint's
    range, each cut at the joint limits (see the runtime's _self_motion)."""
    if not FREE_JOINTS:
        raise ValueError("self_motion: this solver has no free joints")
    return _self_motion(_read_pose(pose), samples, _solve_values)


def free_ranges(pose, *, samples=64, tol=1e-7):
    """A redundant arm's feasible values of its free joint at `pose`: the intervals [(a, b), ...]
    where a solution exists inside the limits (sampled, then each end bisected to `tol`; see the
    runtime's _free_ranges)."""
    if not FREE_JOINTS:
        raise ValueError("free_ranges: this solver has no free joints")
    return _free_ranges(_read_pose(pose), samples, tol, _solve_values)
