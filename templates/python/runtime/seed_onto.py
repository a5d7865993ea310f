"""A configuration of a redundant arm inside its limits that reaches the pose, for its seed search to
sample at (the Python module's; the compiled solver's is NAME_ik_seed_onto): the numeric solver's
damped Newton from the seed, then from its pseudo-random starts.
"""

from numeric import _numeric_candidates
from robot_stand_in import FREE_JOINTS

# ---- runtime ----

# the damping of the landing's Newton steps: with n > m joints the step's part along the self-motion
# is left to the damping, which a larger one makes well-defined (the same landing in C and Python)
_ONTO_DAMPING = 1e-6


def _seed_onto(values, seed, restarts):
    """The first configuration that reaches the pose entries `values` inside the limits from the seed,
    then from up to restarts - 1 pseudo-random starts; None where none converges."""
    padded = values + (0.0,) * len(FREE_JOINTS)  # the closed form's inputs: the free values unread
    return next(_numeric_candidates(padded, seed, restarts, True, damping=_ONTO_DAMPING), None)
