"""The joint directions a Jacobian moves least, for a family's free joints and a fold's starts.

Block inverse iteration: V ← orth((JᵀJ + μI)⁻¹ V), eight times from a fixed start, converges to the
right singular vectors of J's smallest singular values (the null space where J is rank-deficient).
"""

import math

from linear import _solve_damped

# ---- runtime ----


def _weak_directions(J, count):
    """The `count` orthonormal joint directions that J moves least (right singular vectors of its
    smallest singular values): block inverse iteration, V <- orth((J^T J + mu I)^-1 V), eight times."""
    n = len(J[0])
    A = [[sum(row[i] * row[j] for row in J) for j in range(n)] for i in range(n)]
    V = [[1.0 / math.sqrt(n) if i == k or k == 0 else 0.0 for i in range(n)] for k in range(count)]
    for _ in range(8):
        out = []
        for v in V:
            w = _solve_damped(A, v, 1e-14)
            for u in out:  # Gram-Schmidt against the directions before it
                dot = sum(x * y for x, y in zip(w, u))
                w = [x - dot * y for x, y in zip(w, u)]
            norm = math.sqrt(sum(x * x for x in w)) or 1.0
            out.append([x / norm for x in w])
        V = out
    return V
