"""Values a caller gives a closed form's solver besides the pose: a redundant arm's free joints
(``free=[v, ...]``) and a seed, read and checked; and a solution turned by whole turns nearest the
seed (every solver with a seed orders its solutions by the distance to it).
"""

import math

from robot_stand_in import DOF, FREE_JOINTS, JOINT_KINDS, LIMITS

# ---- runtime ----

_FAR_SEED = 1e3  # radians: a seed farther than this from a joint's value is not turned towards


def _free_values(values, count=None, what="free"):
    """`values` as a tuple of `count` finite floats (default: one a free joint); () for None."""
    count = len(FREE_JOINTS) if count is None else count
    if values is None:
        return ()
    if count == 0:
        raise ValueError(f"{what}: this solver has no free joints")
    try:  # a string is refused, never parsed (as the pose reader's entries); a set has no order
        if isinstance(values, (str, bytes, set, frozenset, dict)) or any(
            isinstance(v, (str, bytes, bool)) for v in values
        ):
            raise TypeError
        out = tuple(float(v) for v in values)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{what}: expected {count} numbers") from None
    if len(out) != count:
        raise ValueError(f"{what}: expected {count} numbers, got {len(out)}")
    if not all(math.isfinite(v) for v in out):
        raise ValueError(f"{what}: expected {count} finite numbers, got {', '.join(map(repr, out))}")
    return out


def _near_turn(q, seed):
    """q with each revolute joint turned by whole turns nearest the seed, inside its limits (a joint
    whose limits span more than a turn, or a continuous one): the same joint positions. A seed more
    than _FAR_SEED from the joint's value turns nothing (so many turns would round the angle)."""
    out = list(q)
    for j in range(DOF):
        if JOINT_KINDS[j] != "revolute" or not abs(seed[j] - out[j]) <= _FAR_SEED:
            continue
        v = out[j] + round((seed[j] - out[j]) / (2.0 * math.pi)) * 2.0 * math.pi
        limits = LIMITS[j]
        if limits is not None:
            if v > limits[1] + 1e-9:  # whole turns back below the upper limit
                v -= math.ceil((v - limits[1] - 1e-9) / (2.0 * math.pi)) * 2.0 * math.pi
            if v < limits[0] - 1e-9:
                v += math.ceil((limits[0] - 1e-9 - v) / (2.0 * math.pi)) * 2.0 * math.pi
            if not limits[0] - 1e-9 <= v <= limits[1] + 1e-9:
                v = out[j]
        out[j] = v
    return out
