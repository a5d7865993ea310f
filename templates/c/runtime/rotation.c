/* The rotation block of a pose: checked, and replaced by the nearest rotation. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* The rotation block in[0..8] checked (orthonormal within 1e-6, determinant +1; else 0) and replaced
 * by the nearest rotation, so that a pose off by rounding loses no solution: two Newton steps of the
 * polar decomposition, R <- R (3I - R^T R) / 2, take an error of 1e-6 below 1e-18. */
static int nearest_rotation(double *in)
{
    double worst = 0.0; /* the largest deviation of R^T R from I */
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double dot = in[i] * in[j] + in[3 + i] * in[3 + j] + in[6 + i] * in[6 + j];
            const double off = fabs(dot - (i == j ? 1.0 : 0.0));
            if (off > 1e-6) return 0;
            worst = off > worst ? off : worst;
        }
    if (in[0] * (in[4] * in[8] - in[5] * in[7]) - in[1] * (in[3] * in[8] - in[5] * in[6])
            + in[2] * (in[3] * in[7] - in[4] * in[6])
        < 0.0)
        return 0;
    for (int step = 0; step < 2 && worst > 1e-14; ++step) {
        double G[3][3], R[9];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                G[i][j] = in[i] * in[j] + in[3 + i] * in[3 + j] + in[6 + i] * in[6 + j];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                R[3 * i + j] = 0.5 * (in[3 * i] * ((j == 0 ? 3.0 : 0.0) - G[0][j])
                                      + in[3 * i + 1] * ((j == 1 ? 3.0 : 0.0) - G[1][j])
                                      + in[3 * i + 2] * ((j == 2 ? 3.0 : 0.0) - G[2][j]));
        for (int k = 0; k < 9; ++k) in[k] = R[k];
    }
    return 1;
}
