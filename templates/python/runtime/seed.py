"""A seed: how far a joint vector is from it, and the weights of that distance.

Distance: d(a, b) = Σ w_j (a_j − b_j)², a continuous revolute joint's difference taken modulo 2π
(w_j = 1 without weights). Weights favour keeping some joints still (a heavy base joint, say): the
solutions come nearest the seed in that metric.
"""

import math

from robot_stand_in import DOF, JOINT_KINDS, LIMITS

# ---- runtime ----


def _distance(a, b, weights=None):
    """Σ w_j (a_j − b_j)², a continuous revolute joint's difference taken modulo 2π."""
    total = 0.0
    for j in range(DOF):
        d = a[j] - b[j]
        if JOINT_KINDS[j] == "revolute" and LIMITS[j] is None:
            d = math.remainder(d, 2.0 * math.pi)
        total += d * d if weights is None else weights[j] * d * d
    return total


def _weights(weights):
    """None, or DOF finite real numbers ≥ 0, not all zero, as floats scaled to a largest of 1 (the
    order they give is the same, and no product overflows); a ValueError naming them otherwise."""
    if weights is None:
        return None
    if isinstance(weights, (str, bytes, dict, set, frozenset)) or not hasattr(weights, "__len__"):
        raise ValueError(f"weights: expected a sequence of {DOF} numbers, got {type(weights).__name__}")
    if len(weights) != DOF:
        raise ValueError(f"weights: expected {DOF} numbers, got {len(weights)}")
    try:
        out = [float(w) for w in weights if not isinstance(w, (str, bytes))]
    except (TypeError, ValueError, OverflowError):
        out = []
    if len(out) != DOF or not all(math.isfinite(w) and w >= 0.0 for w in out) or not any(out):
        raise ValueError("weights: finite numbers >= 0, not all zero")
    largest = max(out)
    return [w / largest for w in out]


def _nearest(solutions, q, weights=None):
    """The solution nearest q (None for none)."""
    return min(solutions, key=lambda s: _distance(s, q, weights)) if solutions else None
