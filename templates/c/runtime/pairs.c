/* Pairs: a closed form whose branches come in pairs away from singular poses. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* This closed form's branches come in pairs away from singular poses: where an odd number of distinct
 * solutions was found (and no family), starts either side of each one look for the one that a fold
 * of the true model hid. */
static void complete_pairs(ik_sink *s)
{
    const int found = s->distinct;
    for (int i = 0; i < found; ++i)
        if (s->q_free[i]) return;
    for (int i = 0; i < found && s->distinct % 2; ++i) {
        double seeds[2][DOF];
        int recovered = 0;
        const int n = fold_seeds(s->q[i], s->in, seeds);
        for (int k = 0; k < n; ++k) accept_seed(s, seeds[k], 1, 0, &recovered);
    }
}
