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
    """The configurations ``database.nearest(pose, k)`` stores, as lists of DOF finite floats."""
    found = database.nearest(pose, k)
    if isinstance(found, tuple):  # (configurations, distances)
        found = found[0]
    starts = [[float(v) for v in q] for q in found]
    if not all(len(q) == DOF and all(math.isfinite(v) for v in q) for q in starts):
        raise ValueError(f"seed_from: nearest() must give configurations of {DOF} finite joint values")
    return starts
