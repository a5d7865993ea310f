/* The refinement of a seed search over two free joints (n = m + 2; the same steps as
 * templates/python/runtime/free_pair.py, whose docstring gives them): Gauss-Newton over the plane of
 * the free values along the nearest sample's branch. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

#define PAIR_STEPS 30 /* at most this many Gauss-Newton steps */
#define DIFF_STEP 1e-6 /* radians or metres: the difference step of dq/dv along the branch */
#define MAX_STEP 0.25  /* radians or metres: the largest step in a free joint */
#define HALVINGS 8     /* ... halved this many times at most, until the distance falls */
#define PAIR_TOL 1e-7  /* radians or metres: a step this small ends the refinement */

/* a_j − b_j, modulo 2π for any revolute joint (a difference along a branch, its turns aside). */
static double branch_difference(const double *a, const double *b, int j)
{
    return revolute[j] ? remainder(a[j] - b[j], TWO_PI) : a[j] - b[j];
}

/* Free joint k at a limit of its range, and the step dv pushing it past that limit. */
static int pushed_out(const double *v, const double *dv, int k, const double *lo, const double *hi)
{
    return limited[free_joints[k]] && ((v[k] <= lo[k] && dv[k] < 0.0) || (v[k] >= hi[k] && dv[k] > 0.0));
}

/* best moved to the solution nearest the seed next to it with two free joints v: Gauss-Newton on
 * d(v) = Σ w_j (q_j(v) − s_j)² along best's branch (q(v) the solution at v nearest the last one):
 * dq/dv by forward differences (columns c1, c2), the step solving (CᵀWC)·Δv = −CᵀW·(q − s), cut to
 * MAX_STEP and halved until d falls (each trial the least distance over every branch); a free joint at
 * a limit the step pushes past is held there, and the other takes its own step. */
static void refine_nearest(free_search *s, double *best, const double *lo, const double *hi)
{
    double d_best = seed_distance(best, s->seed, s->weights), at[DOF];
    for (int step = 0; step < PAIR_STEPS; ++step) {
        double v[2], c[2][DOF], a11 = 0.0, a12 = 0.0, a22 = 0.0, g1 = 0.0, g2 = 0.0;
        for (int k = 0; k < 2; ++k) v[k] = best[free_joints[k]];
        for (int k = 0; k < 2; ++k) {
            const int joint = free_joints[k];
            const double h = !limited[joint] || v[k] + DIFF_STEP <= hi[k] ? DIFF_STEP : -DIFF_STEP;
            double moved[2] = { v[0], v[1] };
            moved[k] += h;
            if (nearest_at(s, moved, lo, hi, 0, best, at) == HUGE_VAL) return; /* the same branch: nearest best */
            for (int j = 0; j < DOF; ++j) c[k][j] = branch_difference(at, best, j) / h;
        }
        for (int j = 0; j < DOF; ++j) {
            double r = best[j] - s->seed[j];
            const double w = s->weights ? s->weights[j] : 1.0;
            if (revolute[j] && !limited[j]) r = remainder(r, TWO_PI);
            a11 += w * c[0][j] * c[0][j];
            a12 += w * c[0][j] * c[1][j];
            a22 += w * c[1][j] * c[1][j];
            g1 += w * c[0][j] * r;
            g2 += w * c[1][j] * r;
        }
        const double det = a11 * a22 - a12 * a12;
        if (!(det > 0.0)) return;
        double dv[2] = { -(a22 * g1 - a12 * g2) / det, -(a11 * g2 - a12 * g1) / det };
        const int held0 = pushed_out(v, dv, 0, lo, hi), held1 = pushed_out(v, dv, 1, lo, hi);
        if (held0 || held1) { /* a free joint at a limit the step pushes past stays there: the other's own step */
            const int k = held0 ? 1 : 0;
            dv[0] = dv[1] = 0.0;
            dv[k] = k == 0 ? -g1 / a11 : -g2 / a22;
            if ((held0 && held1) || pushed_out(v, dv, k, lo, hi)) return;
        }
        const double size = fmax(fmax(fabs(dv[0]), fabs(dv[1])), 1e-300);
        double scale = fmin(1.0, MAX_STEP / size), d = HUGE_VAL;
        int halving = 0;
        for (; halving < HALVINGS; ++halving, scale *= 0.5) {
            double trial[2];
            for (int k = 0; k < 2; ++k) {
                trial[k] = v[k] + scale * dv[k];
                if (limited[free_joints[k]]) trial[k] = fmin(fmax(trial[k], lo[k]), hi[k]);
            }
            d = nearest_at(s, trial, lo, hi, 0, 0, at);
            if (d < d_best) break;
        }
        if (halving == HALVINGS) return;
        d_best = d;
        for (int j = 0; j < DOF; ++j) best[j] = at[j];
        if (!(scale * size > PAIR_TOL)) return;
    }
}
