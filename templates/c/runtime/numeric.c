/* The numeric search: damped Newton from the seed (or mid-range), then pseudo-random starts. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* ---- Numeric search (generic runtime code): damped Newton (newton.c) with restarts. ---- */

/* Runs Newton from up to `restarts` starts; stores each new solution (all of them with ALL_STARTS,
 * else the first). */
static void numeric_search(ik_sink *sink, const double *seed, int restarts)
{
    unsigned long long state = 0x9E3779B97F4A7C15ULL;
    double q[DOF], w[DOF];
    for (int k = 0; k < restarts; ++k) {
        int dup = 0;
        start_point(seed, &state, k, q);
        if (!newton(q, sink->in, 1e-12)) continue;
        for (int j = 0; j < DOF; ++j) w[j] = revolute[j] ? wrap(q[j]) : q[j];
        for (int m = 0; m < sink->distinct && !dup; ++m) dup = same(w, sink->q[m], 0);
        if (!dup) emit(sink, q, 0, 0);
        if ((!(sink->flags & ALL_STARTS) && sink->distinct > 0) || sink->distinct >= sink->capacity
            || sink->distinct >= MAX_FOUND)
            return;
    }
}
