"""Stand-ins for the names a generated module defines before its runtime: a planar 2R arm.

The runtime files in this folder are copied into every generated module after its own definitions
(constants, fk, Jacobian, residual, closed form). Each imports what it uses from here, so that it
is a real module that ruff checks and the unit tests (tests/test_runtime.py) call; the generator
copies only what follows a file's marker line (ikgen.codegen.runtime.MARK), so the imports never
reach a generated module. The arm: joints about z at the origin and at (L1, 0, 0), tool point at
(L1 + L2, 0, 0), task translation_xy2d (px, py), limits on joint 2 only.
"""

import math

from read_pose import _entries, _read_rows

L1, L2 = 1.0, 0.5
DOF = 2
JOINT_KINDS = ("revolute", "revolute")
LIMITS = (None, (-2.5, 2.5))
FREE_VALUES = (0.0, 0.0)
FREE_JOINTS = ()
_ARM_ANGLE = None
_TWO_PI = 2.0 * math.pi
_LIMIT_SLACK = 1e-9
_SAME = 1e-7
_SAME_RECOVERED = 1e-5
_TURNS_LISTED = 8
_ACCEPT_POSITION = 1.5e-10
_ACCEPT_ROTATION = 1e-10
_ACCEPT_SINGULAR = 1.0
_POLISH_POSITION = 1.5e-12
_POLISH_ROTATION = 1e-12
_POLISH_STEPS = 30
_POLISH_CAP = 1e-2
_RECOVERS = False
_APPROXIMATE = False
_COMPLETIONS = ()  # what the closed form needs after its candidates (solve.py)
_NEWTON_STEPS = 100
_RESTARTS = 8
_AS_VALUES = (0, 1, 2, 4, 5, 6, 8, 9, 10, 3, 7, 11)
_END_TURNS = ((0, "base", (0.0, 0.0, 1.0), (0.0, 0.0, 0.0)),)


def _fk_flat(q):
    """The fk entries: the tool frame's top 3x4, row-major."""
    s1, c1, s12, c12 = math.sin(q[0]), math.cos(q[0]), math.sin(q[0] + q[1]), math.cos(q[0] + q[1])
    return [c12, -s12, 0.0, L1 * c1 + L2 * c12, s12, c12, 0.0, L1 * s1 + L2 * s12, 0.0, 0.0, 1.0, 0.0]


def _residual_of(q, values):
    """The task residual of the joint vector q itself (the acceptance test's fk walk and residual)."""
    return _residual(_fk_flat(q), values)


def _fk_jacobian(q, values):
    """(fk entries, the task Jacobian d(px, py)/dq)."""
    f = _fk_flat(q)
    x1, y1 = f[3] - L1 * math.cos(q[0]), f[7] - L1 * math.sin(q[0])
    return f, [[-f[7], -y1], [f[3], x1]]


def _task_error(f, values):
    """Target minus current in the Jacobian's rows."""
    return [values[9] - f[3], values[10] - f[7]]


def _residual(f, values):
    """(max |position entry|, max |rotation entry|) of fk entries f against the pose values."""
    dx, dy = f[3] - values[9], f[7] - values[10]
    return (max(abs(dx), abs(dy)) if dx + dy < math.inf else math.inf), 0.0


def _as_is_inside(q):
    """True where the wrapped vector q is inside the limits as it is (_expand's usual case)."""
    return all(lim is None or max(lim[0], -math.pi) <= v <= min(lim[1], math.pi) for v, lim in zip(q, LIMITS))


def _outside_every_turn(q):
    """True where a value of the wrapped vector q is outside its limits at every 2π turn."""
    slack = _LIMIT_SLACK
    return not all(lim is None or lim[0] - slack <= v <= lim[1] + slack for v, lim in zip(q, LIMITS))


def _exact_at(f, values):
    """True where fk entries f are within the polish level of the pose values, entry by entry."""
    return abs(f[3] - values[9]) <= _POLISH_POSITION and abs(f[7] - values[10]) <= _POLISH_POSITION


def _candidates(r11, r12, r13, r21, r22, r23, r31, r32, r33, px, py, pz, notes=None, codes=None):
    """The closed form: elbow up and down (law of cosines), one branch (q2) of two options."""
    c2 = (px * px + py * py - L1 * L1 - L2 * L2) / (2.0 * L1 * L2)
    if not -1.0 <= c2 <= 1.0:
        return
    for b0, sign in enumerate((1.0, -1.0)):
        q2 = sign * math.acos(c2)
        q1 = math.atan2(py, px) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
        if codes is not None:
            codes.append(b0)
        yield (q1, q2), abs(c2) == 1.0, (False, False)


BRANCHES = (("q2", 2),)  # the closed form's branches: (name, options), in the order they nest
_BRANCH_STRIDES = (1,)


_TANGENCY = 1e-9


def _read_pose(pose):
    """The 12 entries r11..r33, px, py, pz of the pose (the generated module's reader)."""
    return _entries(_read_rows(pose, "pose"))
