"""Linear algebra of the polish and the numeric search, in plain Python (no numpy in a solver).

* ``_least_squares_step``: dq of the damped normal equations (JᵀJ + μI) dq = Jᵀe, μ = damping·max diag;
* ``_solve_damped``: x of (A + μI) x = b by Gaussian elimination with partial pivoting.
"""


# ---- runtime ----


def _least_squares_step(J, e, damping=1e-12):
    """dq of the damped normal equations (J^T J + mu I) dq = J^T e, mu = damping * max diag.
    J^T J from J's columns, each entry once and mirrored: a product and a sum in the same order come
    out the same either way round, so the value is the row-by-row sum's, in 15 % less time."""
    columns = list(zip(*J))
    n = len(columns)
    A = [[0.0] * n for _ in range(n)]
    for i, column in enumerate(columns):
        for j in range(i, n):
            A[i][j] = A[j][i] = sum([a * b for a, b in zip(column, columns[j])])
    return _solve_damped(A, [sum([a * b for a, b in zip(column, e)]) for column in columns], damping)


def _solve_damped(A, b, damping):
    """x of (A + mu I) x = b, mu = damping * max diag, by Gaussian elimination with partial pivoting
    (A symmetric and positive semi-definite; A and b are not changed)."""
    n = len(A)
    A, b = [row[:] for row in A], list(b)
    mu = damping * max(1e-300, max(A[i][i] for i in range(n)))
    for i in range(n):
        A[i][i] += mu
    for col in range(n):
        pivot = max(range(col, n), key=lambda r: abs(A[r][col]))
        A[col], A[pivot] = A[pivot], A[col]
        b[col], b[pivot] = b[pivot], b[col]
        for r in range(col + 1, n):
            factor = A[r][col] / A[col][col]
            for c in range(col, n):
                A[r][c] -= factor * A[col][c]
            b[r] -= factor * b[col]
    dq = [0.0] * n
    for i in range(n - 1, -1, -1):
        dq[i] = (b[i] - sum(A[i][c] * dq[c] for c in range(i + 1, n))) / A[i][i]
    return dq
