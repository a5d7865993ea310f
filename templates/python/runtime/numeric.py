"""The numeric solver: damped Newton with restarts, for robots no closed form serves.

Each run starts from the seed (or mid-range), then from reproducible pseudo-random points inside the
limits (Knuth's 64-bit LCG, the same sequence as the C solver's); a run that has not cut its merit
|e|^2 by 4 in 10 steps is abandoned for a fresh start.
"""

import math

from linear import _least_squares_step
from robot_stand_in import (
    _ACCEPT_POSITION,
    _ACCEPT_ROTATION,
    _NEWTON_STEPS,
    _TWO_PI,
    DOF,
    JOINT_KINDS,
    LIMITS,
    _fk_flat,
    _fk_jacobian,
    _residual,
    _task_error,
)

# ---- runtime ----


def _limits():
    """(lower, upper) per joint for the numeric search; a continuous joint gets (-inf, inf)."""
    lo, hi = [], []
    for lim in LIMITS:
        lo.append(-math.inf if lim is None else lim[0])
        hi.append(math.inf if lim is None else lim[1])
    return lo, hi


_MAX_TURN = 0.5 * math.pi  # the largest turn of a revolute joint in one Newton step
_CONTINUOUS = [k == "revolute" and lim is None for k, lim in zip(JOINT_KINDS, LIMITS)]


def _newton(q, values, steps=_NEWTON_STEPS, damping=1e-12):
    """Damped Newton from q: (q, converged). Generic runtime code, the same for every robot.

    Each step: joints pinned at a limit (and pushed outwards by the error) get a zero Jacobian column;
    dq solves the damped normal equations (J^T J + mu I) dq = J^T e, scaled so that no revolute joint
    turns more than _MAX_TURN (next to a singularity dq is huge along the nearly null direction); the
    step is halved until the merit |e|^2 decreases (never accepting an increase), q is projected onto
    the limits and continuous joints are wrapped to [-pi, pi], so a start never runs away. A run
    whose merit has not fallen by 4 in 10 steps is abandoned. Converged: both residuals at most the
    acceptance levels.
    """
    lo, hi = _limits()
    q = [min(max(v, a), b) for v, a, b in zip(q, lo, hi)]
    f = _fk_flat(q)
    e = _task_error(f, values)
    merit = checkpoint = sum(x * x for x in e)
    for it in range(steps):
        position, rotation = _residual(f, values)
        if position <= _ACCEPT_POSITION and rotation <= _ACCEPT_ROTATION:
            return q, True
        if it and it % 10 == 0:  # stalled (a local minimum, a limit): a fresh start is cheaper
            if merit > 0.25 * checkpoint:
                break
            checkpoint = merit
        J = [list(row) for row in _fk_jacobian(q, values)[1]]
        for j in range(DOF):
            push = sum(J[r][j] * e[r] for r in range(len(e)))
            if (q[j] <= lo[j] and push < 0.0) or (q[j] >= hi[j] and push > 0.0):
                for row in J:
                    row[j] = 0.0
        dq = _least_squares_step(J, e, damping)
        turn = max((abs(d) for d, kind in zip(dq, JOINT_KINDS) if kind == "revolute"), default=0.0)
        step = min(1.0, _MAX_TURN / turn) if turn > 0.0 else 1.0
        while step > 1e-6:
            trial = [min(max(v + step * d, a), b) for v, d, a, b in zip(q, dq, lo, hi)]
            trial = [math.remainder(v, _TWO_PI) if w else v for v, w in zip(trial, _CONTINUOUS)]
            f_trial = _fk_flat(trial)
            e_trial = _task_error(f_trial, values)
            merit_trial = sum(x * x for x in e_trial)
            if merit_trial < merit:
                q, f, e, merit = trial, f_trial, e_trial, merit_trial
                break
            step *= 0.5
        else:
            break
    position, rotation = _residual(f, values)
    return q, position <= _ACCEPT_POSITION and rotation <= _ACCEPT_ROTATION


def _starts(seed, restarts):
    """The seed (or mid-range), then uniform pseudo-random starts within the limits (reproducible)."""
    lo, hi = _limits()
    lo = [-math.pi if math.isinf(a) else a for a in lo]
    hi = [math.pi if math.isinf(b) else b for b in hi]
    yield list(seed) if seed is not None else [0.5 * (a + b) for a, b in zip(lo, hi)]
    state = 0x9E3779B97F4A7C15
    for _ in range(restarts - 1):
        q = []
        for a, b in zip(lo, hi):
            state = (state * 6364136223846793005 + 1442695040888963407) % (1 << 64)  # Knuth's LCG
            q.append(a + (b - a) * ((state >> 11) / float(1 << 53)))
        yield q


def _numeric_candidates(values, seed, restarts, first_only, stored=(), damping=1e-12):
    """The joint vectors of converged damped-Newton runs from the starts: the `stored` ones (a
    database's, seed_from=) first, then the seed's and the pseudo-random ones."""
    for starts in (stored, _starts(seed, restarts)):  # a generated module imports math alone
        for start in starts:
            q, converged = _newton(start, values, damping=damping)
            if converged:
                yield q
                if first_only:
                    return
