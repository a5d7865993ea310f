"""Solving a pose with the closed form: every candidate judged on its own fk, each distinct solution
expanded into the limits, and the status of the set.

The closed form's candidates (``_candidates``) are accepted by ``_recover`` (``_accept`` itself on
an exact model, whose closed form is complete); then the steps this closed form needs after them
(``_COMPLETIONS``: an eigenvalue root finder's look at poses next to a target it doubts, nearby.py's
``_look_nearby``; an odd count of a closed form whose branches come in pairs completed,
recovery.py's ``_complete_odd_count``); then each solution is expanded into the joint limits
(``_expand``), and a value a turn or a clamp moved is judged again on its own fk; where none is
inside the limits, a family's member inside them (``_member_inside``).

``seed`` orders the solutions nearest it first (wrapped for continuous joints, ``_ordered``). The
public ``solve_all`` is solve_one.py's, or a redundant arm's solve_free.py's.
"""

import math

from accept import _acceptable
from branches import _branch_of
from family_limits import _member_inside
from free_values import _free_values, _near_turn
from limits import _expand, _same, _wrapped
from recovery import _recover
from result import IKResult
from robot_stand_in import (
    _APPROXIMATE,
    _COMPLETIONS,
    _RECOVERS,
    DOF,
    _as_is_inside,
    _candidates,
    _exact_at,
    _fk_flat,
    _outside_every_turn,
    _residual_of,
)
from seed import _distance

# ---- runtime ----

# an exact model: each candidate the closed form gives is a solution as it is, or a polish away
_EXACT = not (_RECOVERS or _APPROXIMATE or _COMPLETIONS)


def _plain_solutions(candidates, values, ignore_limits):
    """The solutions of an exact model's candidates where each is plain: not flagged, and exact as it
    is once wrapped and moved into the limits; None where one is not (a polish, a family, a singular
    pose), which the full path gives. Each is judged on the fk of the vector returned, after the move
    into the limits, so a candidate outside them at every turn costs no fk at all."""
    solutions = []
    for q, is_singular, free in candidates:
        if is_singular or True in free:
            return None
        if not math.isfinite(sum(q)):
            continue  # a NaN where a root finder found fewer roots
        q = _wrapped(q)
        if not ignore_limits and not _as_is_inside(q):  # ignore_limits: the wrapped vector as it is
            if _outside_every_turn(q):
                continue  # (the usual case here: no search of the turns)
            inside = _expand(q, False, ignore_limits)
            if not inside:
                continue  # outside the limits at every turn
            q = inside[0]
        if not _exact_at(_fk_flat(q), values):
            return None
        solutions.append(q)
    return solutions


def _ordered(result, seed, weights, all_turns):
    """result with each solution turned nearest `seed` (unless all_turns) and the nearest first, by
    Σ w_j Δq_j²; as it is without a seed."""
    if seed is not None and result.solutions:
        seed = _free_values(seed, DOF, "seed")
        if not all_turns:
            result.solutions[:] = [_near_turn(s, seed) for s in result.solutions]
        result.solutions.sort(key=lambda s: _distance(s, seed, weights))
    return result


def _solve_values(values, all_turns, ignore_limits):
    """solve_all of the pose entries `values` (and the free joints' values after them)."""
    notes = {}  # an eigenvalue root finder's count of roots, and why it doubts this pose (if it does)
    try:
        candidates = list(_candidates(*values, notes=notes))
    except OverflowError:  # a target so far away that its squares overflow: out of reach
        candidates = []
    plain = _plain_solutions(candidates, values, ignore_limits) if _EXACT and not all_turns else None
    if plain is None:
        return _candidates_judged(candidates, notes, values, all_turns, ignore_limits)
    if not plain:
        return IKResult([], "none", False, [], None)
    return IKResult(plain, "finite", False, [], None, lambda q: _branch_of(values, q))


def _candidates_judged(candidates, notes, values, all_turns, ignore_limits):
    """solve_all of the closed form's candidates for the pose entries `values`, the full path: each
    accepted (polished where it needs it), completed, expanded into the limits and judged there."""
    solutions, singular, free_joints, representative = [], False, set(), None
    found = []  # distinct solutions, each judged on its own fk: (q, singular?, free flag per joint)
    for q, is_singular, free in candidates:
        if math.isfinite(sum(q)):  # a NaN where a root finder found fewer roots
            _recover(found, q, is_singular, free, values)
    for complete in _COMPLETIONS:
        complete(found, values, notes)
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
    if not solutions:
        return IKResult([], "none", False, [], None)
    status = "infinite" if free_joints else "finite"
    return IKResult(
        solutions, status, singular, sorted(free_joints), representative, lambda q: _branch_of(values, q)
    )
