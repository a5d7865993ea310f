/* The numeric search's solutions: each accepted at once. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

static void emit(ik_sink *s, const double *candidate, int singular, int free_mask)
{
    double q[DOF];
    int is_new;
    for (int k = 0; k < DOF; ++k) q[k] = candidate[k];
    (void)accept(s, q, singular, free_mask, SAME, &is_new);
}
