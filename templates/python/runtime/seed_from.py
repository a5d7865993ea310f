"""The starts a database of configurations gives a numeric solve (``seed_from=``).

``seed_from`` is any object whose ``nearest(pose, k)`` returns the configurations stored with the
k poses nearest the target, or a pair (configurations, distances) as ikgen.database.IKDatabase
does; the numeric solvers start from them, the nearest pose's first, before their own starts.
"""

import math

from robot_stand_in import DOF

# ---- runtime ----

_SEEDS_FROM = 8  # the stored configurations a numeric solve starts from


def _seeds_from(database, pose, k=_SEEDS_FROM):
    """The first k configurations ``database.nearest(pose, k)`` stores, as lists of DOF floats (it may
    give them alone, or as the first of a pair (configurations, distances)); a ValueError naming
    seed_from where they are not configurations of DOF finite numbers."""
    found = database.nearest(pose, k)
    if isinstance(found, tuple) and len(found) == 2 and not _is_configuration(found[0]):
        found = found[0]  # (configurations, distances)
    try:
        starts = [[float(v) for v in q] for q in list(found)[:k]]
    except (TypeError, ValueError, OverflowError):
        starts = None
    if not starts or not all(len(q) == DOF and all(math.isfinite(v) for v in q) for q in starts):
        raise ValueError(f"seed_from: nearest(pose, k) must give configurations of {DOF} finite joint values")
    return starts


def _is_configuration(q):
    """q is one joint vector (numbers), not a list of them."""
    try:
        return len(q) == DOF and all(isinstance(float(v), float) for v in q)
    except (TypeError, ValueError, OverflowError):
        return False
