"""Poses a little way from the target, for a root finder that doubts the target itself.

An eigenvalue root finder can be degenerate at a special target (the general 6R's elimination
singular for every value of its unknown, or a multiple root whose null vectors lose their shape),
where it may miss solutions. Each non-singular solution q of T moves smoothly with the pose (the
implicit function theorem): at T·E, E a rigid motion of size ε, there is a solution within O(ε) of
q, and the root finder, no longer degenerate there, finds it; the polish on T's own fk finishes it.
Four sizes, on the tool's side and on the base's, each pass adding what it finds (turned the other
way where this way gives no candidate: on the boundary of the workspace, as a stretched arm's, the
poses next to the target are reachable on one side only): small ones for solutions next to a
singular configuration (where O(ε) is amplified), larger ones where the degeneracy spreads to the
poses next to T (a whole set of configurations degenerates, as the HC10's with q1 = q5 = q6 = 0 and
q2 = q3).
"""

import math

from recovery import _recover
from robot_stand_in import _SAME_RECOVERED, _candidates
from turned import _turned_pose

# ---- runtime ----

_NEARBY = (1e-6, 1e-4, 1e-3, 1e-2)  # sizes ε of the moves: radians of turn about _NEARBY_LINE
_NEARBY_LINE = ((0.6, -0.48, 0.64), (0.3, 0.5, -0.2))  # a fixed, generic line: unit axis, point (m)


def _nearby_pose(values, size, side="tool"):
    """The pose entries of T·E ("tool") or E·T ("base") for each target T in `values`, E the turn by
    `size` about _NEARBY_LINE (in the tool frame or the base frame): a rigid motion of size ε in
    rotation and of ε·|axis × point| in translation. A redundant arm's free values ride along."""
    return _turned_pose(values, side, *_NEARBY_LINE, size)


def _look_nearby(found, values, notes):
    """Where the root finder doubted the pose, or one of its roots gave no solution (`notes`), the
    solutions the closed form finds at the poses next to it, each judged on the target's own fk and
    added to `found` (each solution lies next to one of a nearby pose's); polished onto a degenerate
    target, their candidates spread along its flat valley: within _SAME_RECOVERED, or in one valley,
    they are one."""
    for size in _NEARBY if "doubt" in notes or len(found) < notes.get("roots", 0) else ():
        for side in ("tool", "base"):
            for turn in (size, -size):  # the other way where this way is out of reach (no candidate)
                moved = _candidates(*_nearby_pose(values, turn, side))
                moved = [(q, is_singular, free) for q, is_singular, free in moved if math.isfinite(sum(q))]
                for q, is_singular, free in moved:
                    _recover(found, q, is_singular, free, values, _SAME_RECOVERED)
                if moved:
                    break
