"""Acceptance of closed-form candidates, judged on the forward kinematics of the returned vector.

A candidate q is wrapped (revolute joints into [-π, π]) and its task residual computed from sin(q)
and cos(q), never from the closed form's own intermediate values. Above the polish level it gets
Gauss-Newton steps on the exact fk; it is a solution when both residuals are within the acceptance
levels (a flagged candidate of a snapped model: within _ACCEPT_SINGULAR of them), and a new one
unless it repeats a solution found already.
"""

import math

from limits import _REVOLUTE, _same, _wrapped
from linear import _least_squares_step
from robot_stand_in import (
    _ACCEPT_POSITION,
    _ACCEPT_ROTATION,
    _ACCEPT_SINGULAR,
    _APPROXIMATE,
    _POLISH_CAP,
    _POLISH_POSITION,
    _POLISH_ROTATION,
    _POLISH_STEPS,
    _RECOVERS,
    _SAME,
    _TWO_PI,
    FREE_JOINTS,
    _fk_flat,
    _fk_jacobian,
    _residual,
    _residual_of,
    _task_error,
)

# ---- runtime ----


def _badness(position, rotation):
    """The larger residual in units of its acceptance level."""
    return max(position / _ACCEPT_POSITION, rotation / _ACCEPT_ROTATION)


def _acceptable(position, rotation, flagged):
    """Within the acceptance levels (a flagged candidate of a snapped model: within their multiple)."""
    if position <= _ACCEPT_POSITION and rotation <= _ACCEPT_ROTATION:
        return True
    return flagged and _ACCEPT_SINGULAR > 1.0 and _badness(position, rotation) <= _ACCEPT_SINGULAR


def _relative(position, rotation):
    """The residual as a fraction: position over the length scale, rotation in radians."""
    return _badness(position, rotation) * _ACCEPT_ROTATION


def _polish(q, values, position, rotation, steps=_POLISH_STEPS, held=FREE_JOINTS):
    """Gauss-Newton steps on the exact fk, each with a backtracking line search on |e|^2 (halving the
    step up to six times), damped Levenberg-Marquardt style when that fails; returns the best
    (q, position, rotation) seen.

    Next to a singularity the full step overshoots along the nearly null direction and a fraction of
    it follows the narrow valley of the residual; where no fraction lowers |e|^2, a look-ahead (one
    more Gauss-Newton step from the full one, judged as a pair) crosses a curved valley (a fold), and
    else the damping grows by 1000 (the step turns towards steepest descent). The joints `held`
    keep their values (a redundant arm's free joints, FREE_JOINTS, wherever a solution at their values
    is polished).
    """
    if not _relative(position, rotation) <= _POLISH_CAP:
        return q, position, rotation  # not near a solution: no use polishing
    best, x, damping = (q, position, rotation), q, 1e-12
    f, J = _fk_jacobian(x, values)
    e = _task_error(f, values)
    merit = sum(v * v for v in e)
    for _ in range(steps):
        if held:
            J = [[0.0 if j in held else v for j, v in enumerate(row)] for row in J]
        dq, t = _least_squares_step(J, e, damping), 1.0
        for _halving in range(7):
            trial = [a + t * b for a, b in zip(x, dq)]
            f_trial = _fk_flat(trial)
            e_trial = _task_error(f_trial, values)
            merit_trial = sum(v * v for v in e_trial)
            if merit_trial < merit:
                break
            t *= 0.5
        else:
            f2, J2 = _fk_jacobian([a + b for a, b in zip(x, dq)], values)
            if held:
                J2 = [[0.0 if j in held else v for j, v in enumerate(row)] for row in J2]
            trial = [a + b + c for a, b, c in zip(x, dq, _least_squares_step(J2, _task_error(f2, values)))]
            f_trial = _fk_flat(trial)
            e_trial = _task_error(f_trial, values)
            merit_trial = sum(v * v for v in e_trial)
            if not merit_trial < merit:
                damping *= 1e3
                if damping > 1e3:
                    break
                continue
        x, e, merit = trial, e_trial, merit_trial
        damping = max(damping * 1e-3, 1e-12)
        p, r = _residual(f_trial, values)
        if _badness(p, r) < _badness(best[1], best[2]):
            best = (x, p, r)
        if p <= _POLISH_POSITION and r <= _POLISH_ROTATION:
            break
        J = _fk_jacobian(x, values)[1]
    return best


def _finish(q, values):
    """(q, position, rotation, polished?): q wrapped, polished on the exact fk if it is not exact,
    wrapped again, with the residual of that vector itself."""
    q = _wrapped(q)
    position, rotation = _residual_of(q, values)
    if position <= _POLISH_POSITION and rotation <= _POLISH_ROTATION:
        return q, position, rotation, False
    return (*_polished(q, values, position, rotation), True)


def _polished(q, values, position, rotation):
    """(q, position, rotation) of q polished on the exact fk, wrapped, with its own residual."""
    q, position, rotation = _polish(q, values, position, rotation)
    if (
        not (position <= _POLISH_POSITION and rotation <= _POLISH_ROTATION)
        and _badness(position, rotation) <= 1e3
    ):
        # next to the pose but stalled (the damping ran up in a valley): once more, afresh from the best point
        q, position, rotation = _polish(q, values, position, rotation)
    q = _wrapped(q)
    return (q, *_residual_of(q, values))


def _accept(found, q, is_singular, free, values, same=_SAME):
    """Finish q and keep it when it meets the pose and is not one found already (within `same`).
    Returns (the finished q or None when it misses, whether it was new)."""
    q = _wrapped(q)
    position, rotation = _residual_of(q, values)
    flagged = is_singular or True in free
    polished = not (position <= _POLISH_POSITION and rotation <= _POLISH_ROTATION)
    if polished:
        q, position, rotation = _polished(q, values, position, rotation)
        if not _acceptable(position, rotation, flagged):
            return None, False
    # distinct branches of an exact closed form are distinct solutions, except where it flags them
    # (they meet at a singular pose); a polished candidate, or any of a snapped model's or of an
    # eigenvalue solver's, may repeat one
    if (_RECOVERS or _APPROXIMATE or polished or flagged) and any(
        _same(q, other, False, same) or _one_valley(q, other, values, same) for other, _, _ in found
    ):
        return q, False
    found.append((q, is_singular, free))
    return q, True


def _one_valley(a, b, values, same):
    """Two accepted vectors next to a (near) double root are one solution when the point halfway
    between them meets the pose too: they lie in one valley of the residual, not on two sides of a
    ridge (two true solutions of a fold). Only looser than `same` apart, at most 1e-2."""
    if same <= _SAME or not _same(a, b, False, 1e-2):
        return False
    middle = [0.5 * (x + y) for x, y in zip(a, _nearest_turns(b, a))]
    return _acceptable(*_residual_of(middle, values), True)


def _nearest_turns(b, a):
    """b with each revolute joint moved by whole turns to the value nearest a's."""
    return [x + math.remainder(y - x, _TWO_PI) if r else y for x, y, r in zip(a, b, _REVOLUTE)]
