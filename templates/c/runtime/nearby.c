/* Poses a little way from the target, for a root finder that doubts the target itself (the same
 * steps as templates/python/runtime/nearby.py, whose docstring gives the reason). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

#define NEARBY 4
static const double nearby_sizes[NEARBY] = { 1e-6, 1e-4, 1e-3, 1e-2 }; /* radians of turn about the line */
static const double nearby_axis[3] = { 0.6, -0.48, 0.64 }; /* a fixed, generic line: unit axis, point (m) */
static const double nearby_point[3] = { 0.3, 0.5, -0.2 };

static void closed_form(ik_sink *sink, const double *in);

/* The closed form at poses a little way from the sink's target, each candidate judged on the target's
 * own fk (after a root finder doubted the target itself: sink->doubt). Their candidates, polished
 * onto a degenerate target, spread along its flat valley: within SAME_RECOVERED, or in one valley,
 * they are one solution. */
static void solve_nearby(ik_sink *s)
{
    double moved[INPUTS];
    s->same = SAME_RECOVERED;
    for (int k = 0; k < 2 * NEARBY; ++k) /* each size on the tool's side, then on the base's */
        for (int way = 1; way >= -1; way -= 2) {
            const int emitted = s->emitted;
            turned_about(s->in, nearby_axis, nearby_point, k % 2 == 0, way * nearby_sizes[k / 2], moved);
            closed_form(s, moved);
#if !RECOVERS
            settle(s);
#endif
            if (s->emitted > emitted) break; /* else this way is out of reach: the other way */
        }
    s->same = SAME;
}
