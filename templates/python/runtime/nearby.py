"""Poses a little way from the target, for a root finder that doubts the target itself.

An eigenvalue root finder can be degenerate at a special target (the general 6R's elimination
singular for every value of its unknown, or a multiple root whose null vectors lose their shape),
where it may miss solutions. Each non-singular solution q of T moves smoothly with the pose (the
implicit function theorem): at T·E, E a rigid motion of size ε, there is a solution within O(ε) of
q, and the root finder, no longer degenerate there, finds it; the polish on T's own fk finishes it.
Four sizes, on the tool's side and on the base's, each pass adding what it finds: small ones for
solutions next to a singular configuration (where O(ε) is amplified), larger ones where the
degeneracy spreads to the poses next to T (a whole set of configurations degenerates, as the
HC10's with q1 = q5 = q6 = 0 and q2 = q3).
"""

import math

# ---- runtime ----

_NEARBY = (1e-6, 1e-4, 1e-3, 1e-2)  # sizes ε of the moves (radians of turn, metres along _NEARBY_SHIFT)
_NEARBY_AXIS = (0.6, -0.48, 0.64)  # a fixed, generic unit axis (in the tool frame)
_NEARBY_SHIFT = (0.3, 0.5, -0.2)  # a fixed, generic direction of shift (in the tool frame), per ε


def _nearby_pose(values, size, side="tool"):
    """The pose entries of T·E ("tool") or E·T ("base") for each target T in `values`: E = (R,
    size·_NEARBY_SHIFT), R the turn by `size` about _NEARBY_AXIS (Rodrigues: R = I + sin ε·K +
    (1 − cos ε)·K²), so A' = A·R and p' = p + A·shift, or A' = R·A and p' = R·p + shift. A redundant
    arm's free values ride along."""
    (x, y, z), s, c = _NEARBY_AXIS, math.sin(size), math.cos(size)
    t = 1.0 - c
    R = (
        (c + x * x * t, x * y * t - z * s, x * z * t + y * s),
        (y * x * t + z * s, c + y * y * t, y * z * t - x * s),
        (z * x * t - y * s, z * y * t + x * s, c + z * z * t),
    )
    shift = [size * d for d in _NEARBY_SHIFT]
    out = []
    for b in range(0, len(values) - len(values) % 12, 12):
        A = [values[b + 3 * i : b + 3 * i + 3] for i in range(3)]
        p = values[b + 9 : b + 12]
        if side == "tool":
            out += [sum(A[i][k] * R[k][j] for k in range(3)) for i in range(3) for j in range(3)]
            out += [p[i] + sum(A[i][k] * shift[k] for k in range(3)) for i in range(3)]
        else:
            out += [sum(R[i][k] * A[k][j] for k in range(3)) for i in range(3) for j in range(3)]
            out += [sum(R[i][k] * p[k] for k in range(3)) + shift[i] for i in range(3)]
    return out + list(values[len(out) :])
