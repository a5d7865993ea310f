/* The refinement of a seed search over one free joint (n = m + 1; the same steps as
 * templates/python/runtime/free_one.py): the least distance over every branch followed from the
 * nearest sample by doubling steps while it falls, then Brent's steps. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

#define FIRST_STEP 1e-4 /* radians: the first step of the refinement along the branch (doubling downhill) */
#define BRACKET_TOL 1e-7 /* radians or metres: Brent's steps stop at a bracket this wide */
#define BRENT_STEPS 60 /* ... or after this many */
#define EDGE_HALVINGS 60 /* bisection steps onto a branch's end at most (from BRACKET_TOL to a rounding) */
#define SEEN (2 * BRENT_STEPS + EDGE_HALVINGS + 64) /* the evaluations remembered: every one */
#define STEEP_RISE 1e-2 /* a rise of the distance above this share of fx inside Brent's last bracket: ... */
#define BRACKET_FINER 1e-3 /* ... Brent's steps again there, the bracket this many times as narrow */
#define EDGE_JUMP 1e-6 /* the rise of the squared distance that is a jump to another branch (see free_one.py) */

/* Whether a joint of q is exactly at a limit: a value a rounding past it, clamped (expand_found). */
static int clamped(const double *q)
{
    for (int j = 0; j < DOF; ++j)
        if (limited[j] && (q[j] == lower[j] || q[j] == upper[j])) return 1;
    return 0;
}

/* best moved to the solution nearest the seed next to it: the least distance over every branch,
 * followed from best's free value by doubling steps while it falls, then Brent's steps in the bracket
 * found (one evaluation a step; see free_one.py), then bisection onto the end of the branch where a
 * limit cuts it next to Brent's best (_onto_the_edge in free_one.py). Every evaluation that comes nearer
 * replaces best. */
static void refine_nearest(free_search *s, double *best, const double *lo, const double *hi)
{
    const double golden = 0.3819660112501051; /* (3 − √5) / 2 */
    const int joint = free_joints[0];
    const int turning = revolute[joint] && !limited[joint]; /* a continuous free joint: a circle */
    double x = best[joint], fx = seed_distance(best, s->seed, s->weights); /* x a turn from the value solved at */
    double a = turning ? x - FIRST_STEP : fmax(lo[0], x - FIRST_STEP), b = turning ? x + FIRST_STEP : fmin(hi[0], x + FIRST_STEP);
    double kept = fx, at[DOF], seen_v[SEEN], seen_d[SEEN];
    int seen = 0;
#define FREE_TRY(v, d) \
    do { \
        d = nearest_at(s, &(v), lo, hi, 0, 0, at); \
        if (seen < SEEN) seen_v[seen] = (v), seen_d[seen++] = d; \
        if (d < kept) { \
            kept = d; \
            for (int j = 0; j < DOF; ++j) best[j] = at[j]; \
        } \
    } while (0)
    for (int sign = 1; sign >= -1; sign -= 2) {
        double step = FIRST_STEP, previous = x, v = x + sign * FIRST_STEP, d, d_after;
        FREE_TRY(v, d);
        if (!(d < fx)) continue;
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
        x = v;
        fx = d;
        break;
    }
    /* Brent's minimisation in [a, b] from x: a parabola through the three best points (x, w, v) where
     * it falls inside the bracket and shrinks the steps, else a golden-section step */
    for (int pass = 0; pass < 2; ++pass) { /* the second where the valley is narrower than the bracket */
        const double tol = 0.25 * (pass ? BRACKET_FINER * BRACKET_TOL : BRACKET_TOL);
        double w = x, fw = fx, v = x, fv = fx, d = 0.0, e = 0.0;
        for (int k = 0; k < BRENT_STEPS; ++k) {
            const double m = 0.5 * (a + b);
            int parabolic = 0;
            if (fabs(x - m) <= 2.0 * tol - 0.5 * (b - a)) break;
            if (fabs(e) > tol) { /* the parabola's vertex at x + p / q */
                const double r = (x - w) * (fx - fv);
                double q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
                q = 2.0 * (q - r);
                if (q > 0.0) p = -p;
                else q = -q;
                if (fabs(p) < fabs(0.5 * q * e) && q * (a - x) < p && p < q * (b - x)) {
                    e = d;
                    d = p / q;
                    parabolic = 1;
                    if (x + d - a < 2.0 * tol || b - (x + d) < 2.0 * tol) d = m >= x ? tol : -tol; /* not onto the ends */
                }
            }
            if (!parabolic) {
                e = (x >= m ? a : b) - x;
                d = golden * e;
            }
            double u = x + (fabs(d) >= tol ? d : d > 0.0 ? tol : -tol), fu;
            FREE_TRY(u, fu);
            if (fu <= fx) { /* u is the new best: the bracket closes on the side of x away from it */
                if (u >= x) a = x;
                else b = x;
                v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
            } else {
                if (u < x) a = u;
                else b = u;
                if (fu <= fw || w == x) v = w, fv = fw, w = u, fw = fu;
                else if (fu <= fv || v == x || v == w) v = u, fv = fu;
            }
        }
        int steep = 0; /* a rise above STEEP_RISE fx at a value seen in [a, b] on x's branch (not past a jump) */
        for (int k = 0; k < seen && !steep; ++k)
            steep = seen_v[k] >= a && seen_v[k] <= b && seen_v[k] != x && STEEP_RISE * fx < seen_d[k] - fx
                    && seen_d[k] <= 2.0 * fx + EDGE_JUMP;
        if (!steep) break; /* next to a straight elbow the other joints move thousands of times faster */
    }
    /* onto the branch's end: bisection between x and the nearest value seen past a jump of the distance
     * (above 2 fx + EDGE_JUMP, or none) within 4 BRACKET_TOL, keeping each midpoint that comes nearer and whose
     * solution is not clamped onto a limit */
    double past = x;
    for (int k = 0; k < seen; ++k)
        if (!(seen_d[k] <= 2.0 * fx + EDGE_JUMP) && seen_v[k] != x && fabs(seen_v[k] - x) <= 4.0 * BRACKET_TOL
            && (past == x || fabs(seen_v[k] - x) < fabs(past - x)))
            past = seen_v[k];
    for (int k = 0; k < EDGE_HALVINGS && past != x; ++k) {
        double m = 0.5 * (x + past), fm;
        if (m == x || m == past) break;
        fm = nearest_at(s, &m, lo, hi, 0, 0, at);
        if (seen < SEEN) seen_v[seen] = m, seen_d[seen++] = fm;
        if (!(fm < fx) || clamped(at)) { /* past the end: a clamp onto a limit moved the solution off the pose */
            past = m;
            continue;
        }
        x = m, fx = fm;
        if (fm < kept) {
            kept = fm;
            for (int j = 0; j < DOF; ++j) best[j] = at[j];
        }
    }
#undef FREE_TRY
}
