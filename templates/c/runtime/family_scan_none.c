/* No end joint turns this robot's families rigidly: no family scan. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

static void family_scan(ik_sink *s, const double *at, int *recovered)
{
    (void)s;
    (void)at;
    (void)recovered;
}
