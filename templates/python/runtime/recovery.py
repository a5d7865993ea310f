"""Recovery on a snapped model: candidates next to folds and families are never dropped.

The closed form is derived on the snapped model (axes rounded to exactly parallel or intersecting);
the true model's solutions lie near its candidates, except next to a fold, where a candidate may
stall or slide to the other solution of a near double root, and along a family of the snapped model,
which the true model may have as isolated solutions. _recover follows each candidate onto the true
model: target correction (_corrected), starts either side of a fold (_fold_seeds), and starts along
a failed family (_weak_seeds, then _family_scan over turns of an end joint).
"""

import math

from accept import _accept, _acceptable, _badness, _finish, _polish, _relative, _residual_of
from limits import _wrapped
from robot_stand_in import (
    _AS_VALUES,
    _END_TURNS,
    _POLISH_CAP,
    _SAME,
    _SAME_RECOVERED,
    _TWO_PI,
    DOF,
    FREE_JOINTS,
    JOINT_KINDS,
    _candidates,
    _fk_flat,
    _fk_jacobian,
    _residual,
    _task_error,
)
from turned import _turned_pose
from weak_directions import _weak_directions

# ---- runtime ----


def _weak_direction(J):
    """The unit joint direction v that J moves least (right singular vector of the smallest singular
    value); a redundant arm's free joints do not move (their columns made stiff, then dropped)."""
    if not FREE_JOINTS:
        return _weak_directions(J, 1)[0]
    stiff = [[1e8 * v if k in FREE_JOINTS else v for k, v in enumerate(row)] for row in J]
    v = [0.0 if k in FREE_JOINTS else x for k, x in enumerate(_weak_directions(stiff, 1)[0])]
    size = math.sqrt(sum(x * x for x in v))
    return [x / size for x in v] if size > 0.0 else v


def _fold_seeds(s, values):
    """Two starts either side of a fold at s (a least-squares stall or a near double root).

    Along the weakest direction v, the error's component on u = Jv/|Jv| is e(t) ~ a + c t + b t^2/2
    (a at s, c and b by central differences, step h): its roots t = (-c +- sqrt(c^2 - 2ab))/b, or
    with no real root the points |c^2 - 2ab|^(1/2)/|b| either side of the vertex -c/b.
    """
    _, J = _fk_jacobian(s, values)
    v = _weak_direction(J)
    Jv = [sum(x * y for x, y in zip(row, v)) for row in J]
    norm = math.sqrt(sum(x * x for x in Jv)) or 1e-300
    u = [x / norm for x in Jv]
    h = 1e-3

    def along(t):
        return sum(x * y for x, y in zip(u, _task_error(_fk_flat([a + t * w for a, w in zip(s, v)]), values)))

    a, plus, minus = along(0.0), along(h), along(-h)
    b, c = (plus + minus - 2.0 * a) / (h * h), (plus - minus) / (2.0 * h)
    if not b:
        return []
    centre, half = -c / b, math.sqrt(abs(c * c - 2.0 * a * b)) / abs(b)
    return [[x + t * w for x, w in zip(s, v)] for t in (centre + half, centre - half) if abs(t) < 1.0]


_CORRECTIONS = 8  # target-correction steps at most per candidate
_MOVED = 1e-3  # a polish that moved a candidate farther than this may have left its branch


def _gap(a, b):
    """max |a_k - b_k| over the joints, a revolute joint's difference taken modulo 2*pi."""
    return max(
        abs(math.remainder(x - y, _TWO_PI)) if k == "revolute" else abs(x - y)
        for x, y, k in zip(a, b, JOINT_KINDS)
    )


def _corrected(q, values):
    """q's branch of the closed form, solved again on the true model by target correction:

        T_(k+1) = T_k + (T - f(q_k)),  q_(k+1) = the candidate at T_(k+1) nearest q_k,  T_0 = T, q_0 = q

    (f the true fk). The snapped model reaches T_k at q_k exactly, so each step takes its error at q_k
    off the target, and the branch stays q's where a polish from q can slide to the other solution of
    a near double root. None when the branch ends (no candidate) or the steps do not converge."""
    target = list(values)
    for _ in range(_CORRECTIONS):
        f = _fk_flat(q)
        if _acceptable(*_residual(f, values), False):
            return q
        target = [t + v - f[k] for t, v, k in zip(target, values, _AS_VALUES)]
        target += values[len(_AS_VALUES) :]  # a redundant arm's free values ride along
        try:
            options = [c for c, _, _ in _candidates(*target) if all(math.isfinite(v) for v in c)]
        except (OverflowError, ValueError):
            return None
        if not options:
            return None
        q = _wrapped(min(options, key=lambda c: _gap(c, q)))
    return q if _acceptable(*_residual_of(q, values), True) else None


_SCAN = 24  # turns of an end joint per revolution when a failed family is scanned
_SCAN_STEPS = 300  # polishing steps at most from each start of the scan
_HELD_STEPS = 8  # polishing steps with the turned joint held, per point of the scan


def _family_member(values, turn, d, near):
    """The member of the snapped family at turn d of end joint `turn` nearest `near` (None if none):
    the closed form at the E(-d)-moved poses, joint k turned back by d."""
    joint, side, axis, point = turn
    try:
        options = [list(c) for c, _, f in _candidates(*_turned_pose(values, side, axis, point, -d)) if any(f)]
    except (OverflowError, ValueError):
        return None
    options = [c for c in options if all(math.isfinite(v) for v in c)]
    for c in options:
        c[joint] += d
    return min(options, key=lambda c: _gap(c, near)) if options else None


def _held_fit(member, values, joint):
    """(badness, q): the member polished on the true model with `joint` held."""
    held = (joint, *FREE_JOINTS)
    fit = _polish(member, values, *_residual_of(member, values), steps=_HELD_STEPS, held=held)
    return _badness(fit[1], fit[2]), fit[0]


def _minima(track):
    """The indices where a cyclic profile of (value, q) or None is locally least."""
    n = len(track)
    return [
        i
        for i, here in enumerate(track)
        if here is not None
        and all(other is None or here[0] <= other[0] for other in (track[i - 1], track[(i + 1) % n]))
    ]


def _family_scan(at, values):
    """Starts for the isolated solutions the true model has where the snapped one has a family through
    `at`. Turning end joint k by d maps the solutions of E(-d)-moved poses onto those of T (q + d e_k),
    so the closed form at each turn d = 2 pi i / _SCAN gives a member of the family (tracked by the
    nearest). Two profiles along it point at the true solutions: the members' own residual, and the
    least residual at each turn (the member polished with joint k held), which vanishes there. The
    local minima of each and their neighbours are the starts, and the held profile is sampled four
    times finer around its minima: a valley may hold the two solutions of a fold."""
    seeds = []
    step = _TWO_PI / _SCAN
    for turn in _END_TURNS:
        members, previous = [], at
        for i in range(_SCAN):
            member = _family_member(values, turn, i * step, previous)
            members.append(None if member is None else (_badness(*_residual_of(member, values)), member))
            previous = member if member is not None else previous
        points = [p[1] for p in members if p is not None]
        if not points or all(_gap(p, points[0]) <= 1e-6 for p in points):
            continue  # turning this joint does not move along the family
        held = [None if p is None else _held_fit(p[1], values, turn[0]) for p in members]
        for track in (members, held):
            for i in _minima(track):
                seeds += [p[1] for p in (track[i], track[i - 1], track[(i + 1) % _SCAN]) if p is not None]
        for i in _minima(held):
            fine = []
            for k in range(-3, 4):
                member = (
                    _family_member(values, turn, (i + k / 4) * step, members[i][1]) if k else members[i][1]
                )
                fine.append(None if member is None else _held_fit(member, values, turn[0]))
            seeds += [fine[j][1] for j in _minima(fine) if j not in (0, 3, 6)]
    return seeds


def _weak_seeds(s, values):
    """Starts an eighth of a turn apart along the weakest direction of s: a family of the snapped
    model that the true model does not have, or a fold it has, keeps its solutions somewhere along it."""
    _, J = _fk_jacobian(s, values)
    v = _weak_direction(J)
    step = 0.25 * math.pi / (max(abs(x) for x in v) or 1.0)
    return [[x + k * step * w for x, w in zip(s, v)] for k in (-3, -2, -1, 1, 2, 3, 4)]


def _recover(found, q, is_singular, free, values, same=_SAME):
    """One candidate of the closed form into `found`, never dropped while the true model has a
    solution near it.

    The closed form is derived on the snapped model: next to a fold its candidate may stall (a
    double root the polish cannot split, a branch the snapped discriminant lost) or slide to the
    other solution of a near double root, and a free family of the snapped model may be isolated
    solutions of the true one. A candidate the polish failed or moved far is followed onto the true
    model by target correction (_corrected); one at a fold gets starts either side of it
    (_fold_seeds); a failed family, starts along it (_weak_seeds, then _family_scan).
    """
    q = _wrapped(q)
    position, rotation = _residual_of(q, values)
    if not _relative(position, rotation) <= _POLISH_CAP:
        return  # no solution near this branch
    finished, new = _accept(found, q, is_singular, free, values, same)
    if finished is None or _gap(finished, q) > _MOVED:
        # the polish failed, or went far enough to have reached a neighbouring solution: follow q's own
        # branch onto the true model
        corrected = _corrected(q, values)
        if corrected is not None and _accept(found, corrected, is_singular, free, values, same)[0]:
            finished = finished if finished is not None else corrected
    if finished is not None and (any(free) or (new and not is_singular)):
        return  # the common case
    at = finished if finished is not None else _finish(q, values)[0]
    if any(free):  # the family failed: its true solutions are isolated, and singular
        recovered = False
        for seed in _weak_seeds(at, values):
            recovered = (
                _accept(found, seed, True, (False,) * DOF, values, _SAME_RECOVERED)[0] is not None
                or recovered
            )
        if not recovered:
            for seed in _family_scan(at, values):
                # a start along the family lies in a narrow valley of the true residual: the line search
                # crawls along it, so it gets more steps
                seed = _polish(seed, values, *_residual_of(seed, values), steps=_SCAN_STEPS)[0]
                _accept(found, seed, True, (False,) * DOF, values, _SAME_RECOVERED)
        return
    recovered = False
    for seed in _fold_seeds(at, values) + (_fold_seeds(_wrapped(q), values) if is_singular else []):
        recovered = (
            _accept(found, seed, is_singular, free, values, _SAME_RECOVERED)[0] is not None or recovered
        )
    if finished is None and not recovered:
        for seed in _weak_seeds(at, values):
            _accept(found, seed, True, free, values, _SAME_RECOVERED)


def _complete_odd_count(found, values, notes):
    """An odd count of a closed form whose branches come in pairs completed (_complete_pairs); `notes`
    (the root finder's) are not read."""
    if len(found) % 2:
        _complete_pairs(found, values)


def _complete_pairs(found, values):
    """This closed form's branches come in pairs away from singular poses: an odd count (and no
    family) means a fold of the true model hid one, next to one of those found: starts either side
    of each look for it."""
    if any(any(free) for _, _, free in found):
        return
    for q, _, free in list(found):
        for seed in _fold_seeds(q, values) if len(found) % 2 else ():
            _accept(found, seed, True, free, values, _SAME_RECOVERED)
