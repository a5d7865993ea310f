/* The runtime of the general 6R eliminant: every real root of the loop-closure equations (the same
 * steps as templates/python/runtime/general_6r.py, whose docstring derives them). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* ---- The general 6R eliminant (generic runtime code): allocation-free, no state. ----
 * table: the rank r of B, A (14 x 9 x 3: monomial of the middle and inner joints, then cos, sin, 1 of
 * the outer joint), the basis of the spurious roots (its real vectors, its pairs, T 12 x 12), the mixing
 * weights (12 x 2(14 - r)) where 2(14 - r) > 12. in: B (14 x 8), c (14).
 * out: 3 x 24 angles (outer, middle, inner), NaN-padded; *roots += the count of those whose eigenvalue
 * is real to 1e-7 (each one a solution, away from degeneracy; a near-real pair's may be none). *doubt set to 1 where
 * the eliminant is degenerate at this pose (singular for every x, or a null space of more than one
 * dimension), where roots may be missed (the solver then also solves poses next to it: nearby.c). */

#define G6R_ROWS 14
#define G6R_N 12
#define G6R_C 24
#define G6R_EPS 2.220446049250313e-16
#define G6R_NULL 6 /* the largest null space searched for monomial-shaped vectors */
#define G6R_NUDGES 4
#define G6R_BASIS (1 + 27 * G6R_ROWS) /* the table's basis of the spurious roots: r, p, T */
#define G6R_WEIGHTS (G6R_BASIS + 2 + G6R_N * G6R_N)
/* |Im mu| / (1 + |mu|) under which an eigenvalue counts as real: two real roots next to each other (a
 * near-singular configuration) may come out as a complex pair this close to the real axis */
#define G6R_NEAR_REAL 1e-4
#define G6R_GOOD_SHIFT 1e-2 /* min |pivot| / max |entry| of M(x0) that needs no other shift tried */

/* the trig factors of the monomials times (1 + x^2): coefficients of 1, x, x^2 of sin, cos, 1 */
static const double g6r_factor[3][3] = { { 0.0, 2.0, 0.0 }, { 1.0, 0.0, -1.0 }, { 1.0, 0.0, 1.0 } };
/* the (middle, inner) factor of each of the nine monomials: 0 sin, 1 cos, 2 one */
static const int g6r_monomial[9][2] = { { 0, 0 }, { 0, 1 }, { 1, 0 }, { 1, 1 }, { 0, 2 }, { 1, 2 }, { 2, 0 }, { 2, 1 }, { 2, 2 } };

/* a := (I - scale v v^T) a on rows r0..r1-1 and columns c0..c1-1 of the row-major a (row length
 * stride): w = v^T a, then a -= scale v w^T, both along rows (contiguous, so the compiler vectorises). */
static void g6r_reflect(double *a, int stride, int r0, int r1, int c0, int c1, const double *v, double scale)
{
    double w[3 * G6R_N]; /* c1 - c0 <= 36: the 27 numbers of an equation, the 3 x 12 of a pencil's columns */
    for (int c = c0; c < c1; ++c) w[c - c0] = 0.0;
    for (int i = r0; i < r1; ++i)
        for (int c = c0; c < c1; ++c) w[c - c0] += v[i] * a[i * stride + c];
    for (int i = r0; i < r1; ++i) {
        const double f = scale * v[i];
        for (int c = c0; c < c1; ++c) a[i * stride + c] -= f * w[c - c0];
    }
}

/* The 14 - r rows of Q^T (A - c) past the rank r of B (Householder with column pivoting): E[k][27]. */
static int g6r_equations(const double *table, const double *in, double E[G6R_ROWS][27])
{
    double B[G6R_ROWS][8];
    const int rank = (int)table[0];
    for (int k = 0; k < G6R_ROWS; ++k) {
        for (int c = 0; c < 8; ++c) B[k][c] = in[8 * k + c];
        for (int c = 0; c < 27; ++c) E[k][c] = table[1 + 27 * k + c];
        E[k][26] -= in[8 * G6R_ROWS + k];
    }
    for (int j = 0; j < rank; ++j) {
        int best = j;
        double best_norm = -1.0;
        for (int c = j; c < 8; ++c) {
            double s = 0.0;
            for (int i = j; i < G6R_ROWS; ++i) s += B[i][c] * B[i][c];
            if (s > best_norm) best_norm = s, best = c;
        }
        for (int i = 0; i < G6R_ROWS; ++i) {
            const double t = B[i][j];
            B[i][j] = B[i][best];
            B[i][best] = t;
        }
        const double norm = sqrt(best_norm);
        if (norm == 0.0) break;
        const double alpha = B[j][j] >= 0.0 ? -norm : norm;
        double v[G6R_ROWS], vv = 0.0;
        for (int i = j; i < G6R_ROWS; ++i) v[i] = i == j ? B[j][j] - alpha : B[i][j];
        for (int i = j; i < G6R_ROWS; ++i) vv += v[i] * v[i];
        /* H = I - 2 v v^T / v^T v on B's later columns and on E */
        g6r_reflect(&B[0][0], 8, j, G6R_ROWS, j + 1, 8, v, 2.0 / vv);
        g6r_reflect(&E[0][0], 27, j, G6R_ROWS, 0, 27, v, 2.0 / vv);
    }
    return rank;
}

/* M[d] (d = 0, 1, 2): the 12 x 12 coefficients of xo^d. */
static void g6r_pencil(const double *table, double E[G6R_ROWS][27], int rank, double M[3][G6R_N][G6R_N])
{
    const int k = G6R_ROWS - rank;
    double full[3][2 * G6R_ROWS][G6R_N];
    for (int d = 0; d < 3; ++d)
        for (int r = 0; r < 2 * k; ++r)
            for (int c = 0; c < G6R_N; ++c) full[d][r][c] = 0.0;
    for (int r = 0; r < k; ++r) {
        const double *e = E[rank + r];
        for (int mono = 0; mono < 9; ++mono) {
            const double co = e[3 * mono], si = e[3 * mono + 1], one = e[3 * mono + 2];
            const double by_degree[3] = { one + co, 2.0 * si, one - co };
            const double *fm = g6r_factor[g6r_monomial[mono][0]], *fi = g6r_factor[g6r_monomial[mono][1]];
            for (int p = 0; p < 3; ++p)
                for (int q = 0; q < 3; ++q) {
                    const double f = fm[p] * fi[q];
                    if (f == 0.0) continue;
                    for (int d = 0; d < 3; ++d) {
                        full[d][r][3 * p + q] += by_degree[d] * f;
                        full[d][k + r][3 * p + 3 + q] += by_degree[d] * f;
                    }
                }
        }
    }
    const double *weights = table + G6R_WEIGHTS;
    for (int d = 0; d < 3; ++d)
        for (int i = 0; i < G6R_N; ++i)
            for (int c = 0; c < G6R_N; ++c) {
                if (2 * k == G6R_N) {
                    M[d][i][c] = full[d][i][c];
                    continue;
                }
                double s = 0.0;
                for (int j = 0; j < 2 * k; ++j) s += weights[2 * k * i + j] * full[d][j][c];
                M[d][i][c] = s;
            }
}

/* LU with partial pivoting of the leading n x n of a (in place): the row order in order, min |pivot|
 * / max |a|. */
static double g6r_lu(double a[G6R_C][G6R_C], int n, int *order)
{
    double size = 0.0, smallest = HUGE_VAL;
    for (int i = 0; i < n; ++i) {
        order[i] = i;
        for (int j = 0; j < n; ++j) size = fabs(a[i][j]) > size ? fabs(a[i][j]) : size;
    }
    if (size == 0.0) size = 1.0;
    for (int j = 0; j < n; ++j) {
        int p = j;
        for (int i = j + 1; i < n; ++i)
            if (fabs(a[i][j]) > fabs(a[p][j])) p = i;
        for (int c = 0; c < n; ++c) {
            const double t = a[j][c];
            a[j][c] = a[p][c];
            a[p][c] = t;
        }
        const int t = order[j];
        order[j] = order[p];
        order[p] = t;
        smallest = fmin(smallest, fabs(a[j][j]) / size);
        if (a[j][j] == 0.0) continue;
        for (int i = j + 1; i < n; ++i) {
            const double f = a[i][j] / a[j][j];
            a[i][j] = f;
            if (f == 0.0) continue;
            for (int c = j + 1; c < n; ++c) a[i][c] -= f * a[j][c];
        }
    }
    return smallest;
}

static void g6r_lu_solve(double lu[G6R_C][G6R_C], int n, const int *order, const double *b, double *x)
{
    for (int i = 0; i < n; ++i) {
        double s = b[order[i]];
        for (int j = 0; j < i; ++j) s -= lu[i][j] * x[j];
        x[i] = s;
    }
    for (int i = n - 1; i >= 0; --i) {
        double s = x[i];
        for (int j = i + 1; j < n; ++j) s -= lu[i][j] * x[j];
        x[i] = lu[i][i] != 0.0 ? s / lu[i][i] : 0.0;
    }
}

/* The pencil lin0 + x lin1 of M(x) T with the spurious roots x = +-i divided out (step 3 of the Python
 * runtime's docstring): r constant columns (1 + x^2) M2 n projected out with their rows (Householder),
 * 2p linear ones x M2 a - M0 b and x M2 b + M0 a, m quadratic ones; the unknowns of the columns, then
 * x times the quadratic columns' ones. Returns its size (16 with the table's basis, 24 without); 0
 * where M(x) is singular for every x (a real null vector's column vanishes). */
static int g6r_linearised(const double *table, double M[3][G6R_N][G6R_N], double lin0[G6R_C][G6R_C],
                          double lin1[G6R_C][G6R_C])
{
    const int r = (int)table[G6R_BASIS], p = (int)table[G6R_BASIS + 1], m = G6R_N - r - 2 * p, s = G6R_N - r;
    const double *T = table + G6R_BASIS + 2;
    /* P[i][3 c + d]: row i of column c's coefficient of x^d (r constant columns, 2p linear, m quadratic) */
    double MT[3][G6R_N][G6R_N], P[G6R_N][3 * G6R_N], scale = 0.0, size = 0.0;
    for (int d = 0; d < 3; ++d)
        for (int i = 0; i < G6R_N; ++i) {
            for (int c = 0; c < G6R_N; ++c) MT[d][i][c] = 0.0;
            for (int k = 0; k < G6R_N; ++k) {
                scale = fmax(scale, fabs(M[d][i][k]));
                for (int c = 0; c < G6R_N; ++c) MT[d][i][c] += M[d][i][k] * T[G6R_N * k + c];
            }
        }
    for (int i = 0; i < G6R_N; ++i) {
        for (int c = 0; c < r; ++c) P[i][3 * c] = MT[2][i][c], P[i][3 * c + 1] = P[i][3 * c + 2] = 0.0;
        for (int j = 0; j < p; ++j) {
            const int a = r + j, b = r + p + j, ca = 3 * (r + 2 * j), cb = ca + 3;
            P[i][ca] = -MT[0][i][b], P[i][ca + 1] = MT[2][i][a], P[i][ca + 2] = 0.0;
            P[i][cb] = MT[0][i][a], P[i][cb + 1] = MT[2][i][b], P[i][cb + 2] = 0.0;
        }
        for (int c = r + 2 * p; c < G6R_N; ++c)
            for (int d = 0; d < 3; ++d) P[i][3 * c + d] = MT[d][i][c];
    }
    for (int j = 0; j < r; ++j) { /* Householder on rows j.. of constant column j, applied to the later columns */
        double v[G6R_N], vv = 0.0, norm = 0.0;
        for (int i = j; i < G6R_N; ++i) norm += P[i][3 * j] * P[i][3 * j];
        norm = sqrt(norm);
        if (!(norm > 1e-14 * scale)) return 0;
        const double alpha = P[j][3 * j] >= 0.0 ? -norm : norm;
        for (int i = j; i < G6R_N; ++i) v[i] = i == j ? P[j][3 * j] - alpha : P[i][3 * j];
        for (int i = j; i < G6R_N; ++i) vv += v[i] * v[i];
        g6r_reflect(&P[0][0], 3 * G6R_N, j, G6R_N, 3 * (j + 1), 3 * G6R_N, v, 2.0 / vv);
    }
    for (int i = r; i < G6R_N; ++i)
        for (int k = 3 * r; k < 3 * G6R_N; ++k) size = fmax(size, fabs(P[i][k]));
    if (size == 0.0) size = 1.0;
    for (int i = 0; i < s + m; ++i)
        for (int j = 0; j < s + m; ++j) lin0[i][j] = lin1[i][j] = 0.0;
    for (int i = 0; i < s; ++i) {
        for (int c = 0; c < s; ++c) {
            lin0[i][c] = P[r + i][3 * (r + c)] / size;
            lin1[i][c] = P[r + i][3 * (r + c) + 1] / size;
        }
        for (int k = 0; k < m; ++k) lin1[i][s + k] = P[r + i][3 * (r + 2 * p + k) + 2] / size;
    }
    for (int k = 0; k < m; ++k) { /* y - x w = 0 */
        lin0[s + k][s + k] = 1.0;
        lin1[s + k][2 * p + k] = -1.0;
    }
    return s + m;
}

/* -(lin0 + x0 lin1)^-1 lin1 (n x n; step 4 of the Python runtime's docstring) at the first shift x0 whose
 * lin0 + x0 lin1 is well conditioned (min |pivot| / max |entry| >= G6R_GOOD_SHIFT), else the best of them:
 * its size n; 0 where the pencil is singular at every shift tried. */
static int g6r_companion(const double *table, double M[3][G6R_N][G6R_N], double *x0_out, double C[G6R_C][G6R_C])
{
    static const double shifts[3] = { 0.2679491924311228, -0.5773502691896257, 1.7320508075688772 };
    double lin0[G6R_C][G6R_C], lin1[G6R_C][G6R_C], lu[G6R_C][G6R_C], trial[G6R_C][G6R_C];
    int order[G6R_C], trial_order[G6R_C];
    double best = -1.0, x0 = shifts[0];
    const int n = g6r_linearised(table, M, lin0, lin1);
    *x0_out = x0;
    if (n == 0) return 0;
    for (int s = 0; s < 3; ++s) {
        const double x = shifts[s];
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) trial[i][j] = lin0[i][j] + x * lin1[i][j];
        const double quality = g6r_lu(trial, n, trial_order);
        if (quality > best) {
            best = quality, x0 = x;
            for (int i = 0; i < n; ++i) {
                order[i] = trial_order[i];
                for (int j = 0; j < n; ++j) lu[i][j] = trial[i][j];
            }
        }
        if (best >= G6R_GOOD_SHIFT) break;
    }
    *x0_out = x0;
    if (!(best > 1e-14)) return 0;
    /* solved for all n columns at once along rows */
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) C[i][j] = -lin1[order[i]][j];
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < i; ++k)
            for (int j = 0; j < n; ++j) C[i][j] -= lu[i][k] * C[k][j];
    for (int i = n - 1; i >= 0; --i) {
        for (int k = i + 1; k < n; ++k)
            for (int j = 0; j < n; ++j) C[i][j] -= lu[i][k] * C[k][j];
        const double pivot = lu[i][i];
        for (int j = 0; j < n; ++j) C[i][j] = pivot != 0.0 ? C[i][j] / pivot : 0.0;
    }
    return n;
}

/* Scale the leading n x n's rows and columns by powers of two until each row and column are of a size. */
static void g6r_balance(double a[G6R_C][G6R_C], int n)
{
    int done = 0;
    while (!done) {
        done = 1;
        for (int i = 0; i < n; ++i) {
            double col = 0.0, row = 0.0;
            for (int j = 0; j < n; ++j)
                if (j != i) col += fabs(a[j][i]), row += fabs(a[i][j]);
            if (col == 0.0 || row == 0.0) continue;
            double f = 1.0;
            const double s = col + row;
            while (col < row / 4.0) col *= 4.0, row /= 4.0, f *= 2.0;
            while (col > row * 4.0) col /= 4.0, row *= 4.0, f /= 2.0;
            if (col + row < 0.95 * s) {
                done = 0;
                for (int j = 0; j < n; ++j) a[i][j] /= f, a[j][i] *= f;
            }
        }
    }
}

/* Reduce the leading n x n of a to upper Hessenberg form by Householder similarity transforms. */
static void g6r_hessenberg(double a[G6R_C][G6R_C], int n)
{
    for (int k = 0; k < n - 2; ++k) {
        double norm = 0.0;
        for (int i = k + 1; i < n; ++i) norm += a[i][k] * a[i][k];
        norm = sqrt(norm);
        if (norm == 0.0) continue;
        const double alpha = a[k + 1][k] > 0.0 ? -norm : norm;
        double v[G6R_C], vv = 0.0;
        for (int i = k + 1; i < n; ++i) v[i] = i == k + 1 ? a[k + 1][k] - alpha : a[i][k];
        for (int i = k + 1; i < n; ++i) vv += v[i] * v[i];
        g6r_reflect(&a[0][0], G6R_C, k + 1, n, k, n, v, 2.0 / vv);
        for (int i = 0; i < n; ++i) {
            double f = 0.0;
            for (int j = k + 1; j < n; ++j) f += a[i][j] * v[j];
            f *= 2.0 / vv;
            for (int j = k + 1; j < n; ++j) a[i][j] -= f * v[j];
        }
        for (int i = k + 2; i < n; ++i) a[i][k] = 0.0;
    }
}

/* The eigenvalues of the leading n x n, upper Hessenberg, of a (overwritten) by Francis double-shift QR with deflation:
 * their count (fewer where 60 steps find no one). */
static int g6r_eigenvalues(double a[G6R_C][G6R_C], int n, double *re, double *im)
{
    int count = 0, hi = n - 1, steps = 0;
    double norm = 0.0, shift = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = i > 0 ? i - 1 : 0; j < n; ++j) norm += fabs(a[i][j]);
    if (norm == 0.0) norm = 1.0;
    while (hi >= 0) {
        int lo = hi;
        while (lo > 0) {
            double s = fabs(a[lo - 1][lo - 1]) + fabs(a[lo][lo]);
            if (s == 0.0) s = norm;
            if (fabs(a[lo][lo - 1]) <= G6R_EPS * s) {
                a[lo][lo - 1] = 0.0;
                break;
            }
            --lo;
        }
        double x = a[hi][hi];
        if (lo == hi) { /* a 1 x 1 block */
            re[count] = x + shift, im[count++] = 0.0;
            --hi, steps = 0;
            continue;
        }
        double y = a[hi - 1][hi - 1], w = a[hi][hi - 1] * a[hi - 1][hi];
        if (lo == hi - 1) { /* a 2 x 2 block: a real or a complex pair */
            const double p = 0.5 * (y - x), q = p * p + w;
            double z = sqrt(fabs(q));
            x += shift;
            if (q >= 0.0) {
                z = p + copysign(z, p);
                re[count] = x + z, im[count++] = 0.0;
                re[count] = z != 0.0 ? x - w / z : x + z, im[count++] = 0.0;
            } else {
                re[count] = x + p, im[count++] = z;
                re[count] = x + p, im[count++] = -z;
            }
            hi -= 2, steps = 0;
            continue;
        }
        if (steps == 60) return count;
        if (steps == 10 || steps == 20) { /* an exceptional shift breaks a cycle */
            shift += x;
            for (int i = 0; i <= hi; ++i) a[i][i] -= x;
            const double s = fabs(a[hi][hi - 1]) + fabs(a[hi - 1][hi - 2]);
            x = y = 0.75 * s;
            w = -0.4375 * s * s;
        }
        ++steps;
        int m = hi - 2;
        double p, q, r, z;
        for (;;) { /* the double shift's first column, started where two small subdiagonals allow */
            z = a[m][m];
            r = x - z;
            double s = y - z;
            p = (r * s - w) / a[m + 1][m] + a[m][m + 1];
            q = a[m + 1][m + 1] - z - r - s;
            r = a[m + 2][m + 1];
            s = fabs(p) + fabs(q) + fabs(r);
            p /= s, q /= s, r /= s;
            if (m == lo) break;
            const double left = fabs(a[m][m - 1]) * (fabs(q) + fabs(r));
            const double right = fabs(p) * (fabs(a[m - 1][m - 1]) + fabs(z) + fabs(a[m + 1][m + 1]));
            if (left <= G6R_EPS * right) break;
            --m;
        }
        for (int i = m + 2; i <= hi; ++i) {
            a[i][i - 2] = 0.0;
            if (i != m + 2) a[i][i - 3] = 0.0;
        }
        for (int k = m; k < hi; ++k) { /* chase the bulge with 3 x 3 (last: 2 x 2) reflections */
            const int last = k == hi - 1;
            if (k != m) {
                p = a[k][k - 1], q = a[k + 1][k - 1];
                r = last ? 0.0 : a[k + 2][k - 1];
                x = fabs(p) + fabs(q) + fabs(r);
                if (x != 0.0) {
                    const double inv = 1.0 / x; /* a product costs less than a quotient */
                    p *= inv, q *= inv, r *= inv;
                }
            }
            const double s = copysign(sqrt(p * p + q * q + r * r), p);
            if (s == 0.0) continue;
            if (k == m) {
                if (lo != m) a[k][k - 1] = -a[k][k - 1];
            } else {
                a[k][k - 1] = -s * x;
            }
            p += s;
            const double inv_s = 1.0 / s, inv_p = 1.0 / p;
            x = p * inv_s, y = q * inv_s, z = r * inv_s;
            q *= inv_p, r *= inv_p;
            for (int j = k; j <= hi; ++j) {
                p = a[k][j] + q * a[k + 1][j];
                if (!last) {
                    p += r * a[k + 2][j];
                    a[k + 2][j] -= p * z;
                }
                a[k + 1][j] -= p * y;
                a[k][j] -= p * x;
            }
            const int top = hi < k + 3 ? hi : k + 3;
            for (int i = lo; i <= top; ++i) {
                p = x * a[i][k] + y * a[i][k + 1];
                if (!last) {
                    p += z * a[i][k + 2];
                    a[i][k + 2] -= p * r;
                }
                a[i][k + 1] -= p * q;
                a[i][k] -= p;
            }
        }
    }
    return count;
}

/* The null vector of a (12 x 12, nearly singular, copied) where the dependency takes in its last
 * column: LU with partial pivoting (rows only, so along rows). 1 with the vector in v where every pivot
 * but the last is above 1e-4 of a's largest entry (a one-dimensional null space, three orders short of
 * g6r_null_space's rank threshold), else 0 (the caller then pivots completely). */
static int g6r_simple_null_vector(double a[G6R_N][G6R_N], double v[G6R_N])
{
    double lu[G6R_N][G6R_N], size = 0.0;
    for (int i = 0; i < G6R_N; ++i)
        for (int c = 0; c < G6R_N; ++c) lu[i][c] = a[i][c], size = fabs(a[i][c]) > size ? fabs(a[i][c]) : size;
    for (int j = 0; j < G6R_N - 1; ++j) {
        int p = j;
        for (int i = j + 1; i < G6R_N; ++i)
            if (fabs(lu[i][j]) > fabs(lu[p][j])) p = i;
        if (!(fabs(lu[p][j]) > 1e-4 * size)) return 0;
        for (int c = j; c < G6R_N; ++c) {
            const double t = lu[j][c];
            lu[j][c] = lu[p][c];
            lu[p][c] = t;
        }
        for (int i = j + 1; i < G6R_N; ++i) {
            const double f = lu[i][j] / lu[j][j];
            for (int c = j + 1; c < G6R_N; ++c) lu[i][c] -= f * lu[j][c];
        }
    }
    v[G6R_N - 1] = 1.0; /* U v = (0, ..., 0, u_nn) ~ 0 */
    for (int i = G6R_N - 2; i >= 0; --i) {
        double s = 0.0;
        for (int c = i + 1; c < G6R_N; ++c) s += lu[i][c] * v[c];
        v[i] = -s / lu[i][i];
    }
    return 1;
}

/* A basis of the near null space of the leading n x n of a (overwritten): as many vectors as the
 * elimination with complete pivoting leaves pivots below 1e-7 of the first (at least one, at most
 * most); where there are more than one, then also the null vector of the smallest pivot alone. Returns
 * the number of vectors written to basis. */
static int g6r_null_space(double a[G6R_N][G6R_N], int n, int most, double basis[G6R_NULL + 1][G6R_N])
{
    int cols[G6R_N], free = 0;
    double pivots[G6R_N], largest[G6R_N]; /* largest: max |a[i][c]| over the columns still free */
    for (int i = 0; i < n; ++i) {
        cols[i] = i, pivots[i] = 0.0, largest[i] = 0.0;
        for (int c = 0; c < n; ++c) largest[i] = fabs(a[i][c]) > largest[i] ? fabs(a[i][c]) : largest[i];
    }
    for (int j = 0; j < n; ++j) {
        int pi = j, pc = j; /* the first largest entry in row-major order, by row maxima */
        for (int i = j + 1; i < n; ++i)
            if (largest[i] > largest[pi]) pi = i;
        for (int c = j + 1; c < n; ++c)
            if (fabs(a[pi][c]) > fabs(a[pi][pc])) pc = c;
        for (int c = 0; c < n; ++c) {
            const double t = a[j][c];
            a[j][c] = a[pi][c];
            a[pi][c] = t;
        }
        largest[pi] = largest[j];
        for (int i = 0; i < n; ++i) {
            const double t = a[i][j];
            a[i][j] = a[i][pc];
            a[i][pc] = t;
        }
        const int t = cols[j];
        cols[j] = cols[pc];
        cols[pc] = t;
        pivots[j] = fabs(a[j][j]);
        if (a[j][j] == 0.0) break;
        for (int i = j + 1; i < n; ++i) {
            const double f = a[i][j] / a[j][j];
            double most_left = 0.0;
            for (int c = j + 1; c < n; ++c) {
                a[i][c] -= f * a[j][c];
                most_left = fabs(a[i][c]) > most_left ? fabs(a[i][c]) : most_left;
            }
            largest[i] = most_left;
        }
    }
    for (int j = 0; j < n; ++j) free += pivots[j] <= 1e-7 * pivots[0];
    free = free < 1 ? 1 : free > most ? most : free;
    const int count = free == 1 ? 1 : free + 1;
    for (int k = 0; k < count; ++k) {
        /* the last `width` unknowns 0 but unknown f = 1, the others from U */
        const int width = k < free ? free : 1, f = k < free ? n - free + k : n - 1;
        double y[G6R_N];
        for (int i = 0; i < n; ++i) y[i] = 0.0;
        y[f] = 1.0;
        for (int i = n - width - 1; i >= 0; --i) {
            double s = 0.0;
            for (int c = i + 1; c < n; ++c) s += a[i][c] * y[c];
            y[i] = a[i][i] != 0.0 ? -s / a[i][i] : 0.0;
        }
        for (int i = 0; i < n; ++i) basis[k][cols[i]] = y[i];
    }
    return count;
}

/* The vectors of the null space's span shaped like the monomials, v[p + 1, q] = xm v[p, q]: one per
 * real xm of the least-squares problem (A1 - xm A0) c = 0 (A0, A1 the span's rows at p = 0..2 and
 * p = 1..3), then the smallest pivot's null vector; a one-dimensional space is its own vector. Returns
 * the number of vectors written to out. */
static int g6r_structured(double basis[G6R_NULL + 1][G6R_N], int count, double out[G6R_NULL + 1][G6R_N])
{
    if (count == 1) {
        for (int i = 0; i < G6R_N; ++i) out[0][i] = basis[0][i];
        return 1;
    }
    const int d = count - 1;
    double G[G6R_C][G6R_C], X[G6R_N][G6R_N], H[G6R_C][G6R_C], re[G6R_C], im[G6R_C];
    int order[G6R_N], written = 0;
    for (int r = 0; r < d; ++r)
        for (int c = 0; c < d; ++c) {
            double g = 0.0;
            for (int i = 0; i < 9; ++i) g += basis[r][i] * basis[c][i];
            G[r][c] = g;
        }
    g6r_lu(G, d, order);
    for (int c = 0; c < d; ++c) { /* X = (A0^T A0)^-1 A0^T A1 */
        double b[G6R_N], x[G6R_N];
        for (int r = 0; r < d; ++r) {
            double h = 0.0;
            for (int i = 0; i < 9; ++i) h += basis[r][i] * basis[c][i + 3];
            b[r] = h;
        }
        g6r_lu_solve(G, d, order, b, x);
        for (int r = 0; r < d; ++r) X[r][c] = H[r][c] = x[r];
    }
    g6r_hessenberg(H, d);
    const int values = g6r_eigenvalues(H, d, re, im);
    for (int e = 0; e < values; ++e) {
        if (fabs(im[e]) > 1e-7 * (1.0 + fabs(re[e]))) continue;
        double shifted[G6R_N][G6R_N], c[G6R_NULL + 1][G6R_N];
        for (int r = 0; r < d; ++r)
            for (int k = 0; k < d; ++k) shifted[r][k] = X[r][k] - (r == k ? re[e] : 0.0);
        const int got = g6r_null_space(shifted, d, 1, c);
        for (int i = 0; i < G6R_N; ++i) {
            double v = 0.0;
            for (int k = 0; k < d; ++k) v += basis[k][i] * c[got - 1][k];
            out[written][i] = v;
        }
        ++written;
    }
    for (int i = 0; i < G6R_N; ++i) out[written][i] = basis[d][i];
    return written + 1;
}

/* theta with tan(theta / 2) = num / den, in (-pi, pi] (pi where den = 0). */
static double g6r_half_angle(double num, double den)
{
    if (den == 0.0) return PI;
    return 2.0 * atan2(den > 0.0 ? num : -num, fabs(den));
}

/* theta from the ratio v[k + step] / v[k] whose entries are largest (k over rows of p, q). */
static double g6r_ratio_angle(const double *v, int middle)
{
    int num = 0, den = 0;
    double size = -1.0;
    for (int p = 0; p < 4; ++p)
        for (int q = 0; q < 3; ++q) {
            if (middle ? p == 3 : q == 2) continue;
            const int k = 3 * p + q, n = middle ? k + 3 : k + 1;
            if (fabs(v[n]) + fabs(v[k]) > size) size = fabs(v[n]) + fabs(v[k]), num = n, den = k;
        }
    return g6r_half_angle(v[num], v[den]);
}

static void general_6r_roots(const double *table, const double *in, double *out, int *roots, int *doubt)
{
    /* nudges of the pose's terms (zeros too) where M(x) is singular for every x (a singular
     * configuration of some arms): roots near the true ones, which the polish on the true fk finishes */
    static const double nudges[G6R_NUDGES] = { 0.0, 1e-9, 1e-7, 1e-5 };
    double scale = 0.0;
    double E[G6R_ROWS][27], M[3][G6R_N][G6R_N], C[G6R_C][G6R_C], re[G6R_C], im[G6R_C], x0;
    double nudged[9 * G6R_ROWS];
    int found = 0, counted = 0; /* counted: roots of eigenvalues real to 1e-7, each one a solution */
    for (int k = 0; k < 3 * G6R_C; ++k) out[k] = NAN;
    for (int k = 0; k < 9 * G6R_ROWS; ++k) {
        if (!isfinite(in[k])) return;
        scale = fmax(scale, fabs(in[k]));
    }
    for (int attempt = 0; attempt < G6R_NUDGES; ++attempt) {
        for (int k = 0; k < 9 * G6R_ROWS; ++k) /* the first attempt's as they are: no sines to compute */
            nudged[k] = attempt == 0 ? in[k]
                                     : in[k] + nudges[attempt] * (in[k] * sin(2.399963229728653 * (k + 1))
                                                                  + scale * cos(1.6180339887498949 * (k + 1)));
        const int rank = g6r_equations(table, nudged, E);
        g6r_pencil(table, E, rank, M);
        const int n = g6r_companion(table, M, &x0, C);
        if (!n) {
            *doubt = 1; /* singular for every x here: the nudged terms' roots may miss some */
            continue;
        }
        g6r_balance(C, n);
        g6r_hessenberg(C, n);
        const int count = g6r_eigenvalues(C, n, re, im);
        for (int e = 0; e < count && found < G6R_C; ++e) {
            const double mu = re[e];
            if (fabs(im[e]) > G6R_NEAR_REAL * (1.0 + fabs(mu))) continue;
            double pencil[G6R_N][G6R_N], basis[G6R_NULL + 1][G6R_N], shaped[G6R_NULL + 1][G6R_N];
            for (int i = 0; i < G6R_N; ++i)
                for (int j = 0; j < G6R_N; ++j)
                    pencil[i][j] = mu * mu * (M[0][i][j] + x0 * (M[1][i][j] + x0 * M[2][i][j]))
                                 + mu * (2.0 * x0 * M[2][i][j] + M[1][i][j]) + M[2][i][j];
            const double outer = g6r_half_angle(x0 * mu + 1.0, mu); /* xo = x0 + 1 / mu */
            const int found_basis = g6r_simple_null_vector(pencil, basis[0]) ? 1
                                  : g6r_null_space(pencil, G6R_N, G6R_NULL, basis);
            if (found_basis > 1) *doubt = 1; /* a null space of more dimensions may hide solutions */
            const int vectors = g6r_structured(basis, found_basis, shaped);
            for (int k = 0; k < vectors && found < G6R_C; ++k) {
                const double middle = g6r_ratio_angle(shaped[k], 1), inner = g6r_ratio_angle(shaped[k], 0);
                int repeated = 0; /* a multiple eigenvalue gives its shaped vectors once per copy */
                for (int r = 0; r < found && !repeated; ++r)
                    repeated = fabs(remainder(outer - out[r], TWO_PI)) <= 1e-9
                            && fabs(remainder(middle - out[G6R_C + r], TWO_PI)) <= 1e-9
                            && fabs(remainder(inner - out[2 * G6R_C + r], TWO_PI)) <= 1e-9;
                if (repeated) continue;
                out[found] = outer;
                out[G6R_C + found] = middle;
                out[2 * G6R_C + found] = inner;
                ++found;
                counted += fabs(im[e]) <= 1e-7 * (1.0 + fabs(mu));
            }
        }
        *roots += counted;
        return;
    }
}
