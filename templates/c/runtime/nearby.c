/* Poses a little way from the target, for a root finder that doubts the target itself (the same
 * steps as templates/python/runtime/nearby.py, whose docstring gives the reason). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

#define NEARBY 4
static const double nearby_sizes[NEARBY] = { 1e-6, 1e-4, 1e-3, 1e-2 }; /* turn (rad), shift (m per unit) */
static const double nearby_axis[3] = { 0.6, -0.48, 0.64 }; /* fixed and generic, in the tool frame */
static const double nearby_shift[3] = { 0.3, 0.5, -0.2 };

/* The entries of T E (at_tool) or E T for each target T of in, into out: E = (R, size nearby_shift), R
 * the turn by size about nearby_axis (Rodrigues), so A' = A R and p' = p + A shift, or A' = R A and
 * p' = R p + shift; free values ride along. */
static void nearby_pose(const double *in, double size, int at_tool, double *out)
{
    const double *h = nearby_axis, s = sin(size), c = cos(size), t = 1.0 - c;
    const double R[3][3] = { { c + h[0] * h[0] * t, h[0] * h[1] * t - h[2] * s, h[0] * h[2] * t + h[1] * s },
                             { h[1] * h[0] * t + h[2] * s, c + h[1] * h[1] * t, h[1] * h[2] * t - h[0] * s },
                             { h[2] * h[0] * t - h[1] * s, h[2] * h[1] * t + h[0] * s, c + h[2] * h[2] * t } };
    for (int k = 12 * TARGETS; k < INPUTS; ++k) out[k] = in[k];
    for (int b = 0; b < 12 * TARGETS; b += 12) {
        const double *A = in + b, *p = in + b + 9;
        for (int a = 0; a < 3; ++a) {
            for (int j = 0; j < 3; ++j)
                out[b + 3 * a + j] = at_tool ? A[3 * a] * R[0][j] + A[3 * a + 1] * R[1][j] + A[3 * a + 2] * R[2][j]
                                             : R[a][0] * A[j] + R[a][1] * A[3 + j] + R[a][2] * A[6 + j];
            out[b + 9 + a] = at_tool ? p[a] + size * (A[3 * a] * nearby_shift[0] + A[3 * a + 1] * nearby_shift[1]
                                                      + A[3 * a + 2] * nearby_shift[2])
                                     : R[a][0] * p[0] + R[a][1] * p[1] + R[a][2] * p[2] + size * nearby_shift[a];
        }
    }
}

static void closed_form(ik_sink *sink, const double *in);

/* The closed form at poses a little way from the sink's target, each candidate judged on the target's
 * own fk (after a root finder doubted the target itself: sink->doubt). */
static void solve_nearby(ik_sink *s)
{
    double moved[INPUTS];
    for (int k = 0; k < 2 * NEARBY; ++k) { /* each size on the tool's side, then on the base's */
        nearby_pose(s->in, nearby_sizes[k / 2], k % 2 == 0, moved);
        closed_form(s, moved);
#if !RECOVERS
        settle(s);
#endif
    }
}
