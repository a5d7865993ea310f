"""The public solve of a closed form with no free joint: every solution of a pose, and the status
of the set (the work is solve.py's ``_solve_values``).
"""

from free_values import _free_values
from robot_stand_in import _read_pose
from seed import _weights
from solve import _ordered, _solve_values

# ---- runtime ----


def solve_all(pose, *, free=None, seed=None, weights=None, all_turns=False, ignore_limits=False):
    """Every solution of `pose`, with the status of the solution set.

    status is 'none' (unreachable or outside the limits), 'finite', or 'infinite' (some joints are
    free: free_joints lists them and representative is one member of the family, the free joints at
    FREE_VALUES where the family allows it). singular is True when the pose is a singular one
    (branches meet or a family opens). With `seed` (a joint vector) the solutions come nearest it
    first, by Σ w_j Δq_j² with `weights` w (default all 1). `free` must be None (no free joints).
    """
    values, weights = _read_pose(pose), _weights(weights)
    _free_values(free)  # none: a ValueError unless free is None
    return _ordered(_solve_values(values, all_turns, ignore_limits), seed, weights, all_turns)


def solve(pose, *, free=None, seed=None, weights=None, all_turns=False, ignore_limits=False):
    """Every solution of `pose` as a list of joint vectors (empty when there is none); see solve_all."""
    options = {"all_turns": all_turns, "ignore_limits": ignore_limits}
    return solve_all(pose, free=free, seed=seed, weights=weights, **options).solutions


def self_motion(pose, *, samples=64):
    """A redundant arm's self-motion: this solver has no free joints (ValueError)."""
    raise ValueError("self_motion: this solver has no free joints")


def free_ranges(pose, *, samples=64, tol=1e-7):
    """A redundant arm's feasible ranges of its free joint: this solver has none (ValueError)."""
    raise ValueError("free_ranges: this solver has no free joints")
