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

from turned import _turned_pose

# ---- runtime ----

_NEARBY = (1e-6, 1e-4, 1e-3, 1e-2)  # sizes ε of the moves: radians of turn about _NEARBY_LINE
_NEARBY_LINE = ((0.6, -0.48, 0.64), (0.3, 0.5, -0.2))  # a fixed, generic line: unit axis, point (m)


def _nearby_pose(values, size, side="tool"):
    """The pose entries of T·E ("tool") or E·T ("base") for each target T in `values`, E the turn by
    `size` about _NEARBY_LINE (in the tool frame or the base frame): a rigid motion of size ε in
    rotation and of ε·|axis × point| in translation. A redundant arm's free values ride along."""
    return _turned_pose(values, side, *_NEARBY_LINE, size)
