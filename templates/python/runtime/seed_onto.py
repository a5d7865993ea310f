"""The seed of a redundant arm's search moved onto its self-motion (the Python module's; the compiled
solver's is NAME_ik_seed_onto): a few Gauss-Newton steps on the exact fk with every joint moving.
"""

from accept import _relative
from linear import _least_squares_step
from robot_stand_in import FREE_JOINTS, _fk_jacobian, _residual_of, _task_error

# ---- runtime ----

_ONTO_STEPS = 8  # Gauss-Newton steps of the seed onto the self-motion
_ONTO_LANDS = 1e-6  # ... which lands when its relative residual is within this


def _seed_onto(values, seed):
    """The seed moved onto the self-motion, or None: _ONTO_STEPS Gauss-Newton steps
    q ← q + Δq, Δq the damped least-norm solution of J·Δq = e with every joint moving (so that q
    stays next to the seed), landing within _ONTO_LANDS. Two free joints leave a plane of free values
    where a branch can live in a sliver next to a fold or a limit, narrower than any sampling; the
    seed's own branch is found there."""
    q, padded = list(seed), values + (0.0,) * len(FREE_JOINTS)  # the closed form's inputs: free values unread
    for _ in range(_ONTO_STEPS):
        f, J = _fk_jacobian(q, padded)
        q = [a + b for a, b in zip(q, _least_squares_step(J, _task_error(f, padded), 1e-9), strict=True)]
    return q if _relative(*_residual_of(q, padded)) <= _ONTO_LANDS else None
