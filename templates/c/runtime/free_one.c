/* The refinement of a seed search over one free joint (n = m + 1; the same steps as
 * templates/python/runtime/free_one.py): the least distance over every branch followed from the
 * nearest sample by doubling steps while it falls, then golden-section steps. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

#define FIRST_STEP 1e-4 /* radians: the first step of the refinement along the branch (doubling downhill) */
#define GOLDEN_TOL 1e-7 /* radians or metres: the golden-section steps stop at a bracket this wide */
#define GOLDEN_STEPS 60 /* ... or after this many */

/* best moved to the solution nearest the seed next to it: the least distance over every branch,
 * followed from best's free value by doubling steps while it falls, then golden-section steps in the
 * bracket found (one evaluation a step). Every evaluation that comes nearer replaces best. */
static void refine_nearest(free_search *s, double *best, const double *lo, const double *hi)
{
    const double ratio = 0.6180339887498949; /* (√5 − 1) / 2 */
    const int joint = free_joints[0];
    const double v0 = best[joint], d0 = seed_distance(best, s->seed, s->weights);
    const int turning = revolute[joint] && !limited[joint]; /* a continuous free joint: a circle */
    double a = turning ? v0 - FIRST_STEP : fmax(lo[0], v0 - FIRST_STEP), b = turning ? v0 + FIRST_STEP : fmin(hi[0], v0 + FIRST_STEP);
    double kept = d0, at[DOF];
#define FREE_TRY(v, d) \
    do { \
        d = nearest_at(s, &(v), lo, hi, 0, 0, at); \
        if (d < kept) { \
            kept = d; \
            for (int j = 0; j < DOF; ++j) best[j] = at[j]; \
        } \
    } while (0)
    for (int sign = 1; sign >= -1; sign -= 2) {
        double step = FIRST_STEP, previous = v0, v = v0 + sign * FIRST_STEP, d, d_after;
        FREE_TRY(v, d);
        if (!(d < d0)) continue;
        for (;;) { /* downhill: double the step while the distance keeps falling */
            step *= 2.0;
            const double after = v + sign * step;
            FREE_TRY(after, d_after);
            if (!(d_after < d)) {
                a = fmin(previous, after);
                b = fmax(previous, after);
                break;
            }
            previous = v;
            v = after;
            d = d_after;
        }
        break;
    }
    double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a), f1, f2;
    FREE_TRY(x1, f1);
    FREE_TRY(x2, f2);
    for (int k = 0; k < GOLDEN_STEPS && b - a > GOLDEN_TOL; ++k) {
        if (f1 <= f2) { /* the minimum is in [a, x2] */
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - ratio * (b - a);
            FREE_TRY(x1, f1);
        } else { /* in [x1, b] */
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + ratio * (b - a);
            FREE_TRY(x2, f2);
        }
    }
#undef FREE_TRY
}
