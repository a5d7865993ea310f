/* Accepting a candidate at once (the numeric search and the recovery need to know at once). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* Finish q and keep it when it meets the pose and is not one found already (within tol): 1 when it meets the pose
 * (q is then the finished vector), with *is_new set when it was kept. */
static int accept(ik_sink *s, double *q, int singular, int free_mask, double tol, int *is_new)
{
    double position, rotation;
    const int polished = finish(q, s->in, &position, &rotation);
    *is_new = 0;
    if (!acceptable(position, rotation, singular || free_mask)) return 0;
    keep(s, q, singular, free_mask, polished, tol, is_new);
    return 1;
}
