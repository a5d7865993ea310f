"""The runtime of the general 6R eliminant: every real root of the loop-closure equations.

The generator writes fourteen equations of the chain split into a three-joint side (outer joint o,
middle m, inner i) and a two-joint side (``ikgen.subproblems.loop_equations``):

    A(θo)·[sm·si, sm·ci, cm·si, cm·ci, sm, cm, si, ci, 1]ᵀ − c = B·[the eight products of the two]

A (14 × 9, each entry α·cos θo + β·sin θo + γ) is the robot's (``table``); B (14 × 8) and c (14) are
read from the pose (``args``). Then:

1. Rows of Qᵀ past the rank of B (Householder with column pivoting) kill the right side: 14 − r
   equations in the nine monomials of θm, θi alone.
2. Half-angle tangents x = tan(θ/2): each equation times (1 + xo²)(1 + xm²)(1 + xi²) is quadratic in
   xo and in xm^p·xi^q (p, q ≤ 2); the equations again times xm give 2(14 − r) rows over the twelve
   xm^p·xi^q (p ≤ 3, q ≤ 2), mixed down to twelve by the table's weights where there are more:
   M(xo)·v = (M2·xo² + M1·xo + M0)·v = 0.
3. det M(x) has degree 24, eight of its roots the half-angle's spurious xo = ±i: the constant term γ
   of every equation cancels there ((γ + α) + (γ − α)·i² = 2α), so the pose drops out and M(±i) has the
   robot's own four null vectors (the table's basis T, found at generation time). Divided out:
   a real null vector n (M1·n = 0, M0·n = M2·n) makes its column of M(x)·T (1 + x²)·M2·n, a constant,
   projected out with its row (Householder); a pair a ± i·b makes two columns (x − i)·(x·M2 + i·M0)·
   (a + i·b) and its conjugate, whose real and imaginary parts x·M2·a − M0·b and x·M2·b + M0·a are
   linear. The other columns stay quadratic. The pencil L0 + x·L1 of that reduced matrix (its unknowns,
   and x times the quadratic columns' ones) is 16 × 16 (24 × 24 without a basis).
4. xo = x0 + 1/μ with the pencil regular at x0: −(L0 + x0·L1)⁻¹·L1 has eigenvalues μ (balanced,
   Hessenberg form, Francis double-shift QR). μ = 0 is xo = ∞, θo = π; complex μ are dropped.
5. At each real μ the null vector v (Gaussian elimination with complete pivoting) has v[p, q] ∝
   xm^p·xi^q: xm and xi are ratios of its entries. Where the null space has more dimensions (two
   solutions sharing θo, or an arm whose eliminant is singular at this pose), the vectors of that
   shape within it: xm from a small least-squares eigenproblem.

The roots are finished by the solver's polish on the true fk; a candidate counts only on that fk.
"""

import math

# ---- runtime ----

_G6R_ROWS = 14  # loop-closure equations
# the table: the rank of B, A (14 × 27), then the spurious roots' basis (its real vectors r, its pairs
# p, the 12 × 12 T, row-major: r real vectors, p real parts, p imaginary parts, the other columns),
# then the mixing weights
_G6R_BASIS = 1 + 27 * _G6R_ROWS
_G6R_WEIGHTS = _G6R_BASIS + 2 + 144
_TWO_PI_G6R = 2.0 * math.pi
_G6R_SHIFTS = (0.2679491924311228, -0.5773502691896257, 1.7320508075688772)  # x0: tan 15°, -tan 30°, tan 60°
# |Im μ| / (1 + |μ|) under which an eigenvalue counts as real: two real roots next to each other (a
# near-singular configuration) are ill-conditioned and may come out as a complex pair this close to
# the real axis; its real part is a candidate, which the polish on the true fk accepts or drops
_G6R_NEAR_REAL = 1e-4
_G6R_GOOD_SHIFT = 1e-2  # min |pivot| / max |entry| of M(x0) that needs no other shift tried
_G6R_ROOTS = 24  # eigenvalues of the companion matrix, so at most this many real roots
_G6R_NUDGES = (0.0, 1e-9, 1e-7, 1e-5)  # nudges of the pose's terms where M(x) is singular for every x
# trig factors of the monomials in (θm, θi) times (1 + x²): the coefficients of 1, x, x²
_G6R_SIN, _G6R_COS, _G6R_ONE = (0.0, 2.0, 0.0), (1.0, 0.0, -1.0), (1.0, 0.0, 1.0)
_G6R_FACTORS = (
    (_G6R_SIN, _G6R_SIN),
    (_G6R_SIN, _G6R_COS),
    (_G6R_COS, _G6R_SIN),
    (_G6R_COS, _G6R_COS),
    (_G6R_SIN, _G6R_ONE),
    (_G6R_COS, _G6R_ONE),
    (_G6R_ONE, _G6R_SIN),
    (_G6R_ONE, _G6R_COS),
    (_G6R_ONE, _G6R_ONE),
)


def _g6r_equations(table, args):
    """The 14 − r rows of Qᵀ·(A − c) past the rank r of B: 27 numbers each, (monomial, [cos θo,
    sin θo, 1])."""
    rank = int(table[0])
    B = [list(args[8 * k : 8 * k + 8]) for k in range(_G6R_ROWS)]
    E = [list(table[1 + 27 * k : 28 + 27 * k]) for k in range(_G6R_ROWS)]
    for k in range(_G6R_ROWS):
        E[k][26] -= args[8 * _G6R_ROWS + k]
    for j in range(rank):
        norms = [sum(B[i][c] * B[i][c] for i in range(j, _G6R_ROWS)) for c in range(j, 8)]
        best = j + max(range(len(norms)), key=norms.__getitem__)
        for row in B:
            row[j], row[best] = row[best], row[j]
        norm = math.sqrt(norms[best - j])
        if norm == 0.0:
            break
        alpha = -norm if B[j][j] >= 0.0 else norm
        v = [0.0] * j + [B[j][j] - alpha] + [B[i][j] for i in range(j + 1, _G6R_ROWS)]
        vv = sum(x * x for x in v)
        for M, width in ((B, 8), (E, 27)):  # H = I − 2vvᵀ/vᵀv on B's later columns and on E
            for c in range(j + 1 if M is B else 0, width):
                f = 2.0 * sum(v[i] * M[i][c] for i in range(j, _G6R_ROWS)) / vv
                for i in range(j, _G6R_ROWS):
                    M[i][c] -= f * v[i]
    return E[rank:]


def _g6r_pencil(table, rows):
    """(M0, M1, M2): the 12 × 12 coefficients of xo⁰, xo¹, xo² (step 2 of the module's docstring)."""
    full = _g6r_stacked(rows)
    k = len(rows)
    if 2 * k == 12:
        return full
    weights = table[_G6R_WEIGHTS:]  # 12 × 2k, row-major
    return [
        [[sum(weights[2 * k * i + j] * Md[j][c] for j in range(2 * k)) for c in range(12)] for i in range(12)]
        for Md in full
    ]


def _g6r_stacked(rows):
    """The 2k × 12 coefficients of xo⁰, xo¹, xo² of the k equations `rows` and of them times xm."""
    k = len(rows)
    full = [[[0.0] * 12 for _ in range(2 * k)] for _ in range(3)]
    for r, e in enumerate(rows):
        for mono, (fm, fi) in enumerate(_G6R_FACTORS):
            co, si, one = e[3 * mono], e[3 * mono + 1], e[3 * mono + 2]
            by_degree = (one + co, 2.0 * si, one - co)  # α cos + β sin + γ times (1 + xo²)
            for p in range(3):
                for q in range(3):
                    f = fm[p] * fi[q]
                    if f == 0.0:
                        continue
                    for d in range(3):
                        full[d][r][3 * p + q] += by_degree[d] * f
                        full[d][k + r][3 * p + 3 + q] += by_degree[d] * f
    return full


def _g6r_lu(a):
    """LU with partial pivoting of the square a (copied): (rows, pivot order, min |pivot| / max |a|)."""
    n = len(a)
    a = [list(r) for r in a]
    size = max(max(abs(x) for x in r) for r in a) or 1.0
    order = list(range(n))
    smallest = math.inf
    for j in range(n):
        p = max(range(j, n), key=lambda i: abs(a[i][j]))
        a[j], a[p] = a[p], a[j]
        order[j], order[p] = order[p], order[j]
        smallest = min(smallest, abs(a[j][j]) / size)
        if a[j][j] == 0.0:
            continue
        for i in range(j + 1, n):
            f = a[i][j] / a[j][j]
            if f != 0.0:
                a[i][j] = f
                for c in range(j + 1, n):
                    a[i][c] -= f * a[j][c]
    return a, order, smallest


def _g6r_lu_solve(lu, order, b):
    """x with a·x = b from ``_g6r_lu``."""
    n = len(lu)
    x = [b[i] for i in order]
    for i in range(n):
        x[i] -= sum(lu[i][j] * x[j] for j in range(i))
    for i in range(n - 1, -1, -1):
        x[i] = (x[i] - sum(lu[i][j] * x[j] for j in range(i + 1, n))) / lu[i][i] if lu[i][i] else 0.0
    return x


def _g6r_reduced(table, M0, M1, M2):
    """The columns of M(x)·T with the spurious roots divided out (step 3 of the module's docstring),
    the constant ones projected out with their rows: (linear, quadratic), each column a tuple of its
    coefficients of x⁰, x¹ (and x²), 12 − r entries each, scaled to a largest entry of 1; None where
    M(x) is singular for every x (a real null vector's column vanishes)."""
    r, p = int(table[_G6R_BASIS]), int(table[_G6R_BASIS + 1])
    T = table[_G6R_BASIS + 2 : _G6R_WEIGHTS]

    def times(M, c):  # M·(column c of T)
        return [sum(M[i][k] * T[12 * k + c] for k in range(12)) for i in range(12)]

    constant = [times(M2, c) for c in range(r)]  # (1 + x²)·M2·n for a real null vector n
    scale = max(abs(x) for M in (M0, M1, M2) for row in M for x in row)
    linear = []
    for j in range(p):  # (x·M2 + i·M0)·(a + i·b): x·M2·a − M0·b and x·M2·b + M0·a
        M0a, M0b, M2a, M2b = (times(M, c) for M in (M0, M2) for c in (r + j, r + p + j))
        linear += [([-v for v in M0b], M2a), (M0a, M2b)]
    quadratic = [tuple(times(M, c) for M in (M0, M1, M2)) for c in range(r + 2 * p, 12)]
    vectors = [v for column in linear + quadratic for v in column]
    for j in range(r):  # Householder on rows j.. of the constant column j, applied to every other column
        u = constant[j]
        norm = math.sqrt(sum(u[i] * u[i] for i in range(j, 12)))
        if not norm > 1e-14 * scale:  # M(x)·n = 0 for every x: singular everywhere
            return None
        alpha = -norm if u[j] >= 0.0 else norm
        v = [0.0] * j + [u[j] - alpha] + u[j + 1 :]
        vv = sum(x * x for x in v)
        for w in constant[j + 1 :] + vectors:
            f = 2.0 * sum(v[i] * w[i] for i in range(j, 12)) / vv
            for i in range(j, 12):
                w[i] -= f * v[i]
    size = max((abs(x) for w in vectors for x in w[r:]), default=0.0) or 1.0
    for w in vectors:
        w[:] = [x / size for x in w[r:]]
    return linear, quadratic


def _g6r_linearised(linear, quadratic):
    """(L0, L1) of L0 + x·L1 over the unknowns (those of the columns, then x times the quadratic
    columns' ones y): n = 2p + 2m square (step 3 of the module's docstring)."""
    s, m = len(linear) + len(quadratic), len(quadratic)
    n = s + m
    L0 = [[0.0] * n for _ in range(n)]
    L1 = [[0.0] * n for _ in range(n)]
    for c, column in enumerate(linear + quadratic):
        for i in range(s):
            L0[i][c] = column[0][i]
            L1[i][c] = column[1][i]
    for k, column in enumerate(quadratic):
        for i in range(s):
            L1[i][s + k] = column[2][i]
        L0[s + k][s + k] = 1.0  # y − x·w = 0
        L1[s + k][len(linear) + k] = -1.0
    return L0, L1


def _g6r_companion(table, M0, M1, M2):
    """(x0, C): the n × n matrix −(L0 + x0·L1)⁻¹·L1 (step 4 of the module's docstring) at the first
    shift x0 whose L0 + x0·L1 is well conditioned (min |pivot| / max |entry| at least
    ``_G6R_GOOD_SHIFT``), else the best of them, or (x0, None) where it is singular at all of them."""
    reduced = _g6r_reduced(table, M0, M1, M2)
    if reduced is None:
        return _G6R_SHIFTS[0], None
    L0, L1 = _g6r_linearised(*reduced)
    n = len(L0)
    best = None
    for x0 in _G6R_SHIFTS:
        lu, order, quality = _g6r_lu([[a + x0 * b for a, b in zip(r0, r1)] for r0, r1 in zip(L0, L1)])
        if best is None or quality > best[0]:
            best = (quality, x0, lu, order)
        if best[0] >= _G6R_GOOD_SHIFT:
            break
    quality, x0, lu, order = best
    if not quality > 1e-14:
        return x0, None
    columns = [_g6r_lu_solve(lu, order, [-L1[i][j] for i in range(n)]) for j in range(n)]
    return x0, [[columns[j][i] for j in range(n)] for i in range(n)]


def _g6r_balance(a):
    """Scale rows and columns of a (in place) by powers of two until each row and column are of a size:
    the same eigenvalues, computed more accurately."""
    n = len(a)
    done = False
    while not done:
        done = True
        for i in range(n):
            col = sum(abs(a[j][i]) for j in range(n) if j != i)
            row = sum(abs(a[i][j]) for j in range(n) if j != i)
            if col == 0.0 or row == 0.0:
                continue
            f, s = 1.0, col + row
            while col < row / 4.0:
                col, row, f = col * 4.0, row / 4.0, f * 2.0
            while col > row * 4.0:
                col, row, f = col / 4.0, row * 4.0, f / 2.0
            if (col + row) < 0.95 * s:
                done = False
                for j in range(n):
                    a[i][j] /= f
                    a[j][i] *= f


def _g6r_hessenberg(a):
    """Reduce a (in place) to upper Hessenberg form by Householder similarity transforms."""
    n = len(a)
    for k in range(n - 2):
        norm = math.sqrt(sum(a[i][k] * a[i][k] for i in range(k + 1, n)))
        if norm == 0.0:
            continue
        alpha = -norm if a[k + 1][k] > 0.0 else norm
        v = [0.0] * (k + 1) + [a[k + 1][k] - alpha] + [a[i][k] for i in range(k + 2, n)]
        vv = sum(x * x for x in v)
        for j in range(k, n):  # H·a
            f = 2.0 * sum(v[i] * a[i][j] for i in range(k + 1, n)) / vv
            for i in range(k + 1, n):
                a[i][j] -= f * v[i]
        for row in a:  # (H·a)·H
            f = 2.0 * sum(row[j] * v[j] for j in range(k + 1, n)) / vv
            for j in range(k + 1, n):
                row[j] -= f * v[j]
        for i in range(k + 2, n):
            a[i][k] = 0.0


def _g6r_eigenvalues(a):
    """The eigenvalues (re, im) of the upper Hessenberg a (overwritten), by Francis double-shift QR
    with deflation; exceptional shifts after 10 and 20 steps without one. Fewer where it fails to
    converge (60 steps on one eigenvalue)."""
    n = len(a)
    out = []
    norm = sum(abs(a[i][j]) for i in range(n) for j in range(max(i - 1, 0), n)) or 1.0
    hi, shift = n - 1, 0.0
    steps = 0
    while hi >= 0:
        lo = hi  # the active block is lo..hi: the last negligible subdiagonal entry splits it
        while lo > 0:
            s = abs(a[lo - 1][lo - 1]) + abs(a[lo][lo]) or norm
            if abs(a[lo][lo - 1]) <= 2.220446049250313e-16 * s:
                a[lo][lo - 1] = 0.0
                break
            lo -= 1
        x = a[hi][hi]
        if lo == hi:  # a 1×1 block: one real eigenvalue
            out.append((x + shift, 0.0))
            hi, steps = hi - 1, 0
            continue
        y, w = a[hi - 1][hi - 1], a[hi][hi - 1] * a[hi - 1][hi]
        if lo == hi - 1:  # a 2×2 block: a real pair or a complex pair
            p = 0.5 * (y - x)
            q = p * p + w
            z = math.sqrt(abs(q))
            x += shift
            if q >= 0.0:
                z = p + math.copysign(z, p)
                out.append((x + z, 0.0))
                out.append((x - w / z if z != 0.0 else x + z, 0.0))
            else:
                out.append((x + p, z))
                out.append((x + p, -z))
            hi, steps = hi - 2, 0
            continue
        if steps == 60:
            return out
        if steps in (10, 20):  # an exceptional shift breaks a cycle
            shift += x
            for i in range(hi + 1):
                a[i][i] -= x
            s = abs(a[hi][hi - 1]) + abs(a[hi - 1][hi - 2])
            x = y = 0.75 * s
            w = -0.4375 * s * s
        steps += 1
        # the double shift's first column (p, q, r), started where two small subdiagonals allow
        m = hi - 2
        while True:
            z = a[m][m]
            r, s = x - z, y - z
            p = (r * s - w) / a[m + 1][m] + a[m][m + 1]
            q = a[m + 1][m + 1] - z - r - s
            r = a[m + 2][m + 1]
            s = abs(p) + abs(q) + abs(r)
            p, q, r = p / s, q / s, r / s
            if m == lo:
                break
            left = abs(a[m][m - 1]) * (abs(q) + abs(r))
            right = abs(p) * (abs(a[m - 1][m - 1]) + abs(z) + abs(a[m + 1][m + 1]))
            if left <= 2.220446049250313e-16 * right:
                break
            m -= 1
        for i in range(m + 2, hi + 1):
            a[i][i - 2] = 0.0
            if i != m + 2:
                a[i][i - 3] = 0.0
        for k in range(m, hi):  # chase the bulge with 3×3 (last: 2×2) Householder reflections
            last = k == hi - 1
            if k != m:
                p, q = a[k][k - 1], a[k + 1][k - 1]
                r = 0.0 if last else a[k + 2][k - 1]
                x = abs(p) + abs(q) + abs(r)
                if x != 0.0:
                    p, q, r = p / x, q / x, r / x
            s = math.copysign(math.sqrt(p * p + q * q + r * r), p)
            if s == 0.0:
                continue
            if k == m:
                if lo != m:
                    a[k][k - 1] = -a[k][k - 1]
            else:
                a[k][k - 1] = -s * x
            p += s
            x, y, z = p / s, q / s, r / s
            q, r = q / p, r / p
            for j in range(k, hi + 1):
                p = a[k][j] + q * a[k + 1][j]
                if not last:
                    p += r * a[k + 2][j]
                    a[k + 2][j] -= p * z
                a[k + 1][j] -= p * y
                a[k][j] -= p * x
            for i in range(lo, min(hi, k + 3) + 1):
                p = x * a[i][k] + y * a[i][k + 1]
                if not last:
                    p += z * a[i][k + 2]
                    a[i][k + 2] -= p * r
                a[i][k + 1] -= p * q
                a[i][k] -= p
    return out


def _g6r_simple_null_vector(a):
    """The null vector of the nearly singular square a where the dependency takes in its last column,
    by LU with partial pivoting (rows only): None unless every pivot but the last is above 1e-4 of a's
    largest entry (a one-dimensional null space, three orders short of ``_g6r_null_space``'s rank
    threshold; the caller then pivots completely)."""
    n = len(a)
    a = [list(r) for r in a]
    size = max(max(abs(x) for x in r) for r in a)
    for j in range(n - 1):
        p = max(range(j, n), key=lambda i: abs(a[i][j]))
        if not abs(a[p][j]) > 1e-4 * size:
            return None
        a[j], a[p] = a[p], a[j]
        for i in range(j + 1, n):
            f = a[i][j] / a[j][j]
            for c in range(j + 1, n):
                a[i][c] -= f * a[j][c]
    v = [0.0] * (n - 1) + [1.0]  # U·v = (0, …, 0, u_nn) ≈ 0
    for i in range(n - 2, -1, -1):
        v[i] = -sum(a[i][c] * v[c] for c in range(i + 1, n)) / a[i][i]
    return v


def _g6r_null_space(a, most=6):
    """A basis of the near null space of the square a: as many vectors as the elimination with
    complete pivoting leaves pivots below 1e-7 of the first (at least one, at most ``most``); where
    there are more than one, then also the null vector of the smallest pivot alone."""
    n = len(a)
    a = [list(r) for r in a]
    cols = list(range(n))
    pivots = []
    for j in range(n):
        pi, pc = max(((i, c) for i in range(j, n) for c in range(j, n)), key=lambda ic: abs(a[ic[0]][ic[1]]))
        a[j], a[pi] = a[pi], a[j]
        for row in a:
            row[j], row[pc] = row[pc], row[j]
        cols[j], cols[pc] = cols[pc], cols[j]
        pivots.append(abs(a[j][j]))
        if a[j][j] == 0.0:
            break
        for i in range(j + 1, n):
            f = a[i][j] / a[j][j]
            for c in range(j + 1, n):
                a[i][c] -= f * a[j][c]
    pivots += [0.0] * (n - len(pivots))
    free = min(most, max(1, sum(p <= 1e-7 * pivots[0] for p in pivots)))

    def solved(free, f):  # the last ``free`` unknowns 0 but unknown f = 1, the others from U
        y = [0.0] * n
        y[f] = 1.0
        for i in range(n - free - 1, -1, -1):
            y[i] = -sum(a[i][c] * y[c] for c in range(i + 1, n)) / a[i][i] if a[i][i] else 0.0
        v = [0.0] * n
        for i in range(n):
            v[cols[i]] = y[i]
        return v

    basis = [solved(free, f) for f in range(n - free, n)]
    return basis if free == 1 else [*basis, solved(1, n - 1)]


def _g6r_structured(basis):
    """The vectors v of the null space's span with v[p + 1, q] = xm·v[p, q] (the monomials' shape):
    one per real xm of the least-squares problem (A1 − xm·A0)·c = 0, A0 and A1 the span's rows at
    p = 0..2 and p = 1..3; and the smallest pivot's null vector. A one-dimensional space is its own
    vector."""
    if len(basis) == 1:
        return basis
    basis, smallest = basis[:-1], basis[-1]
    d = len(basis)
    A0 = [[basis[k][i] for k in range(d)] for i in range(9)]
    A1 = [[basis[k][i + 3] for k in range(d)] for i in range(9)]
    G = [[sum(A0[i][r] * A0[i][c] for i in range(9)) for c in range(d)] for r in range(d)]
    lu, order, _ = _g6r_lu(G)
    columns = [
        _g6r_lu_solve(lu, order, [sum(A0[i][r] * A1[i][c] for i in range(9)) for r in range(d)])
        for c in range(d)
    ]
    X = [[columns[c][r] for c in range(d)] for r in range(d)]  # X = (A0ᵀA0)⁻¹·A0ᵀA1
    H = [list(r) for r in X]
    _g6r_hessenberg(H)
    out = []
    for xm, im in _g6r_eigenvalues(H):
        if abs(im) > 1e-7 * (1.0 + abs(xm)):
            continue
        c = _g6r_null_space([[X[r][k] - (xm if r == k else 0.0) for k in range(d)] for r in range(d)], 1)[-1]
        out.append([sum(basis[k][i] * c[k] for k in range(d)) for i in range(12)])
    return [*out, smallest]


def _g6r_half_angle(num, den):
    """θ with tan(θ/2) = num/den, in (−π, π] (π where den = 0)."""
    if den == 0.0:
        return math.pi
    return 2.0 * math.atan2(num if den > 0.0 else -num, abs(den))


def _g6r_ratio_angle(v, pairs):
    """θ from the (numerator, denominator) index pair of v whose entries are largest."""
    num, den = max(pairs, key=lambda nd: abs(v[nd[0]]) + abs(v[nd[1]]))
    return _g6r_half_angle(v[num], v[den])


_G6R_MIDDLE_PAIRS = tuple((3 * p + 3 + q, 3 * p + q) for p in range(3) for q in range(3))
_G6R_INNER_PAIRS = tuple((3 * p + q + 1, 3 * p + q) for p in range(4) for q in range(2))


def _general_6r_roots(table, args, notes=None):
    """(θo, θm, θi) at every real root of the general 6R eliminant: 3 × 24 values (the outer angles,
    the middle ones, the inner ones), NaN-padded (generic runtime code, the same for every robot).
    ``notes`` (a dict) counts the roots of real eigenvalues ("roots"), each one a solution away from
    degeneracy; where the eliminant is degenerate at this pose (singular for every x, or a null space
    of more than one dimension), roots may be missed: "doubt" says why. The solver then also solves
    poses next to this one (``_nearby_pose``)."""
    roots, counted = [], 0
    if not all(math.isfinite(x) for x in args):
        return (math.nan,) * (3 * _G6R_ROOTS)
    scale = max(abs(a) for a in args)
    for size in _G6R_NUDGES:
        # at a pose where the eliminant is singular for every x (a singular configuration of some arms),
        # the pose's terms nudged (zeros too): roots near the true ones, which the polish on the true fk
        # finishes; the first attempt's as they are (no sines to compute)
        nudged = args
        if size:
            nudged = [
                a
                + size
                * (a * math.sin(2.399963229728653 * (k + 1)) + scale * math.cos(1.6180339887498949 * (k + 1)))
                for k, a in enumerate(args)
            ]
        M0, M1, M2 = _g6r_pencil(table, _g6r_equations(table, nudged))
        x0, C = _g6r_companion(table, M0, M1, M2)
        if C is None and notes is not None:
            notes["doubt"] = "the general 6R eliminant is singular for every value here"
        if C is not None:
            _g6r_balance(C)
            _g6r_hessenberg(C)
            for mu, im in _g6r_eigenvalues(C):
                if abs(im) > _G6R_NEAR_REAL * (1.0 + abs(mu)):
                    continue
                pencil = [
                    [
                        mu * mu * (M0[i][j] + x0 * (M1[i][j] + x0 * M2[i][j]))
                        + mu * (2.0 * x0 * M2[i][j] + M1[i][j])
                        + M2[i][j]
                        for j in range(12)
                    ]
                    for i in range(12)
                ]
                outer = _g6r_half_angle(x0 * mu + 1.0, mu)  # xo = x0 + 1/μ = (x0·μ + 1)/μ
                basis = [simple] if (simple := _g6r_simple_null_vector(pencil)) else _g6r_null_space(pencil)
                if len(basis) > 1 and notes is not None:
                    notes["doubt"] = (
                        "a null space of the general 6R eliminant has more than one dimension here"
                    )
                for v in _g6r_structured(basis):
                    root = (
                        outer,
                        _g6r_ratio_angle(v, _G6R_MIDDLE_PAIRS),
                        _g6r_ratio_angle(v, _G6R_INNER_PAIRS),
                    )
                    # a multiple eigenvalue gives its shaped vectors once per copy: keep each root once
                    if not any(
                        max(abs(math.remainder(a - b, _TWO_PI_G6R)) for a, b in zip(root, r)) <= 1e-9
                        for r in roots
                    ):
                        roots.append(root)
                        counted += abs(im) <= 1e-7 * (1.0 + abs(mu))
            break
    roots = roots[:_G6R_ROOTS]
    if (
        notes is not None
    ):  # the roots of eigenvalues real to 1e-7: each one a solution (a near-real pair's may be none)
        notes["roots"] = notes.get("roots", 0) + min(counted, _G6R_ROOTS)
    pad = [math.nan] * (_G6R_ROOTS - len(roots))
    return tuple([r[0] for r in roots] + pad + [r[1] for r in roots] + pad + [r[2] for r in roots] + pad)
