/* Linear algebra of the polish: the damped normal equations (J^T J + mu I) dq = J^T e, solved by
 * Gaussian elimination with partial pivoting. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* x of (A + damping * max diag * I) x = b, by Gaussian elimination with partial pivoting (A symmetric
 * positive semi-definite; A and b are not changed). */
static void solve_damped(double A_in[DOF][DOF], const double *b_in, double damping, double *x)
{
    double A[DOF][DOF], b[DOF], top = 1e-300;
    for (int i = 0; i < DOF; ++i) {
        b[i] = b_in[i];
        for (int j = 0; j < DOF; ++j) A[i][j] = A_in[i][j];
        if (A[i][i] > top) top = A[i][i];
    }
    for (int i = 0; i < DOF; ++i) A[i][i] += damping * top;
    for (int c = 0; c < DOF; ++c) {
        int p = c;
        for (int r = c + 1; r < DOF; ++r)
            if (fabs(A[r][c]) > fabs(A[p][c])) p = r;
        if (p != c) {
            for (int k = 0; k < DOF; ++k) {
                const double t = A[c][k];
                A[c][k] = A[p][k];
                A[p][k] = t;
            }
            {
                const double t = b[c];
                b[c] = b[p];
                b[p] = t;
            }
        }
        for (int r = c + 1; r < DOF; ++r) {
            const double factor = A[r][c] / A[c][c];
            for (int k = c; k < DOF; ++k) A[r][k] -= factor * A[c][k];
            b[r] -= factor * b[c];
        }
    }
    for (int i = DOF - 1; i >= 0; --i) {
        double v = b[i];
        for (int k = i + 1; k < DOF; ++k) v -= A[i][k] * x[k];
        x[i] = v / A[i][i];
    }
}

static void normal_matrix(double J[ROWS][DOF], double A[DOF][DOF])
{
    for (int i = 0; i < DOF; ++i)
        for (int j = 0; j < DOF; ++j) {
            A[i][j] = 0.0;
            for (int r = 0; r < ROWS; ++r) A[i][j] += J[r][i] * J[r][j];
        }
}

/* dq of the damped normal equations (J^T J + damping * max diag * I) dq = J^T e. */
static void least_squares_step(double J[ROWS][DOF], const double *e, double damping, double *dq)
{
    double A[DOF][DOF], b[DOF];
    normal_matrix(J, A);
    for (int i = 0; i < DOF; ++i) {
        b[i] = 0.0;
        for (int r = 0; r < ROWS; ++r) b[i] += J[r][i] * e[r];
    }
    solve_damped(A, b, damping, dq);
}
