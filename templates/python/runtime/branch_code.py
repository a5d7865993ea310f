"""A branch code decoded: the mixed-radix number Σ b_i·stride_i of a closed form's candidate (see
branches.py) back into the option b_i it took at each entry of BRANCHES."""

from robot_stand_in import _BRANCH_STRIDES, BRANCHES

# ---- runtime ----


def _branch_options(code):
    """The options (one per entry of BRANCHES) of the branch code `code`; None for a negative one."""
    if code is None or code < 0:
        return None
    return tuple((code // stride) % options for (_, options), stride in zip(BRANCHES, _BRANCH_STRIDES))
