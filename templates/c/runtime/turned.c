/* Target poses moved rigidly by a turn about a line (the same steps as
 * templates/python/runtime/turned.py): the family scan of a snapped model turns an end joint's line
 * (family_scan.c), a doubting root finder's solver moves the target a little (nearby.c). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* The target poses moved by the rotation E by `angle` about the line (axis h, point c): T E (at_tool:
 * the line in the task frame of a single target) or E T (the line in the base frame). */
static void turned_about(const double *in, const double *h, const double *c, int at_tool, double angle, double *out)
{
    double R[3][3], shift[3]; /* E x = R x + shift */
    rot3(h, angle, R);
    for (int a = 0; a < 3; ++a) shift[a] = c[a] - (R[a][0] * c[0] + R[a][1] * c[1] + R[a][2] * c[2]);
    for (int k = 12 * TARGETS; k < INPUTS; ++k) out[k] = in[k]; /* a redundant arm's free values */
    for (int b = 0; b < 12 * TARGETS; b += 12) {
        const double *A = in + b, *p = in + b + 9;
        for (int a = 0; a < 3; ++a) {
            for (int j = 0; j < 3; ++j) {
                double v = 0.0;
                for (int k = 0; k < 3; ++k) v += at_tool ? A[3 * a + k] * R[k][j] : R[a][k] * A[3 * k + j];
                out[b + 3 * a + j] = v;
            }
            out[b + 9 + a] = at_tool ? A[3 * a] * shift[0] + A[3 * a + 1] * shift[1] + A[3 * a + 2] * shift[2] + p[a]
                             : R[a][0] * p[0] + R[a][1] * p[1] + R[a][2] * p[2] + shift[a];
        }
    }
}
