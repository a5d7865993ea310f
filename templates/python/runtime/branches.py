"""The branch of the closed form a solution lies on (``solve_all(T).branches``).

The closed form's candidates are the leaves of a tree: each of its branches (BRANCHES, in the
order they nest: the symbol that takes each option in turn and the number of options) picks one
option, and a candidate's code is the mixed-radix number Σ b_i·stride_i of the options b_i it took
(_BRANCH_STRIDES). A solution's branch is the candidate nearest it at its pose (each revolute
difference taken modulo 2π): the one it was finished from, polished or turned into the limits.
Along a path that meets no singularity the branch stays the same: a planner holds one by its
code. Computed when asked for, by one more run of the closed form.
"""

import math

from branch_code import _branch_options
from robot_stand_in import DOF, JOINT_KINDS, _candidates

# ---- runtime ----


def _branch_of(values, q):
    """The options (one per entry of BRANCHES) of the candidate nearest q at the pose entries
    `values`, or None where the closed form gives none there."""
    codes = []
    best, best_gap = None, math.inf
    for k, (c, _, _) in enumerate(_candidates(*values, notes={}, codes=codes)):
        gap = 0.0
        for j in range(DOF):
            d = c[j] - q[j]
            gap = max(gap, abs(math.remainder(d, 2.0 * math.pi) if JOINT_KINDS[j] == "revolute" else d))
        if gap < best_gap:  # False for a NaN candidate
            best, best_gap = codes[k], gap
    return _branch_options(best)
