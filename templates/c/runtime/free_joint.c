/* A redundant arm's free joints in the solutions: at the values asked. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* The solutions with the free joints at the values asked[FREE_COUNT]: the closed form's value of each,
 * wrapped or turned into the limits, is the same joint position. A repeat (another turn of one) is
 * dropped; none is left when a value asked lies outside its joint's limits (unless flags & 2,
 * IGNORE_LIMITS). */
static void free_as_asked(ik_sink *s, const double *asked)
{
    int kept = 0, representative = -1;
    for (int k = 0; k < FREE_COUNT; ++k) {
        const int joint = free_joints[k];
        if (!(s->flags & 2) && limited[joint]
            && !(asked[k] >= lower[joint] - LIMIT_SLACK && asked[k] <= upper[joint] + LIMIT_SLACK)) {
            s->count = s->found = 0;
            s->representative = -1;
            return;
        }
    }
    for (int i = 0; i < s->count; ++i) {
        double *row = s->out + DOF * i;
        int repeat = -1;
        for (int k = 0; k < FREE_COUNT; ++k) row[free_joints[k]] = asked[k];
        for (int k = 0; k < kept && repeat < 0; ++k) {
            int j = 0;
            while (j < DOF && s->out[DOF * k + j] == row[j]) ++j;
            if (j == DOF) repeat = k;
        }
        if (repeat >= 0) {
            if (i == s->representative) representative = repeat;
            s->found -= 1;
            continue;
        }
        for (int j = 0; j < DOF && kept != i; ++j) s->out[DOF * kept + j] = row[j];
        if (i == s->representative) representative = kept;
        ++kept;
    }
    s->count = kept;
    s->representative = representative;
}
