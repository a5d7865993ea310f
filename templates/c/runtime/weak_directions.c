/* The joint directions a Jacobian moves least: a family's free joints, a fold's starts. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* The `count` orthonormal joint directions that J moves least (right singular vectors of its smallest
 * singular values): block inverse iteration, V <- orth((J^T J + mu I)^-1 V), eight times. */
static void weak_directions(double J[ROWS][DOF], int count, double V[][DOF])
{
    double A[DOF][DOF], w[DOF];
    normal_matrix(J, A);
    for (int i = 0; i < count; ++i)
        for (int k = 0; k < DOF; ++k) V[i][k] = k == i || i == 0 ? 1.0 / sqrt((double)DOF) : 0.0;
    for (int it = 0; it < 8; ++it)
        for (int i = 0; i < count; ++i) {
            double norm = 0.0;
            solve_damped(A, V[i], 1e-14, w);
            for (int p = 0; p < i; ++p) { /* Gram-Schmidt against the directions before it */
                double dot = 0.0;
                for (int k = 0; k < DOF; ++k) dot += w[k] * V[p][k];
                for (int k = 0; k < DOF; ++k) w[k] -= dot * V[p][k];
            }
            for (int k = 0; k < DOF; ++k) norm += w[k] * w[k];
            norm = norm > 0.0 ? sqrt(norm) : 1.0;
            for (int k = 0; k < DOF; ++k) V[i][k] = w[k] / norm;
        }
}
