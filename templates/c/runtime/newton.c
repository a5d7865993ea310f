/* Damped Newton from a start inside the limits, and the reproducible starts: the numeric solver's
 * steps (numeric.c runs them with restarts; a redundant arm's search lands its seed with them). */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* Damped Newton from q (updated in place), the normal equations damped by `damping` times their largest
 * diagonal entry; returns 1 when both residuals reach the acceptance levels.
 * Each step: joints pinned at a limit (and pushed outwards by the error) get a zero Jacobian column;
 * dq solves the damped normal equations (J^T J + mu I) dq = J^T e, scaled so that no revolute joint
 * turns more than MAX_TURN (next to a singularity dq is huge along the nearly null direction); the step
 * is halved until the merit |e|^2 decreases (never accepting an increase), q is projected onto the
 * limits and continuous joints are wrapped to [-pi, pi], so a start never runs away. A run whose merit
 * has not fallen by 4 in 10 steps is abandoned. */
#define MAX_TURN 1.5707963267948966
static int newton(double *q, const double *in, double damping)
{
    double f[FK], J[ROWS][DOF], e[ROWS], dq[DOF], trial[DOF], e_trial[ROWS], p, r, merit = 0.0, checkpoint, start;
    for (int j = 0; j < DOF; ++j)
        if (limited[j]) q[j] = fmin(fmax(q[j], lower[j]), upper[j]);
    fk_flat(q, f);
    task_error(f, in, e);
    for (int k = 0; k < ROWS; ++k) merit += e[k] * e[k];
    checkpoint = merit;
    for (int it = 0; it < NEWTON_STEPS; ++it) {
        int improved = 0;
        residual(f, in, &p, &r);
        if (p <= ACCEPT_POSITION && r <= ACCEPT_ROTATION) return 1;
        if (it && it % 10 == 0) { /* stalled (a local minimum, a limit): a fresh start is cheaper */
            if (merit > 0.25 * checkpoint) break;
            checkpoint = merit;
        }
        fk_jacobian(q, in, f, J);
        for (int j = 0; j < DOF; ++j) {
            double push = 0.0;
            for (int k = 0; k < ROWS; ++k) push += J[k][j] * e[k];
            if (limited[j] && ((q[j] <= lower[j] && push < 0.0) || (q[j] >= upper[j] && push > 0.0)))
                for (int k = 0; k < ROWS; ++k) J[k][j] = 0.0;
        }
        least_squares_step(J, e, damping, dq);
        {
            double turn = 0.0;
            for (int j = 0; j < DOF; ++j)
                if (revolute[j] && fabs(dq[j]) > turn) turn = fabs(dq[j]);
            start = turn > MAX_TURN ? MAX_TURN / turn : 1.0;
        }
        for (double t = start; t > 1e-6 && !improved; t *= 0.5) {
            double f_trial[FK], merit_trial = 0.0;
            for (int j = 0; j < DOF; ++j) {
                trial[j] = q[j] + t * dq[j];
                if (limited[j]) trial[j] = fmin(fmax(trial[j], lower[j]), upper[j]);
                else if (revolute[j]) trial[j] = wrap(trial[j]);
            }
            fk_flat(trial, f_trial);
            task_error(f_trial, in, e_trial);
            for (int k = 0; k < ROWS; ++k) merit_trial += e_trial[k] * e_trial[k];
            if (merit_trial < merit) {
                for (int j = 0; j < DOF; ++j) q[j] = trial[j];
                for (int k = 0; k < FK; ++k) f[k] = f_trial[k];
                for (int k = 0; k < ROWS; ++k) e[k] = e_trial[k];
                merit = merit_trial;
                improved = 1;
            }
        }
        if (!improved) break;
    }
    residual(f, in, &p, &r);
    return p <= ACCEPT_POSITION && r <= ACCEPT_ROTATION;
}

/* Start k of the search: the seed (or mid-range) first, then uniform pseudo-random points inside the
 * limits (continuous joints in [-pi, pi]) from Knuth's 64-bit LCG, the same sequence as the Python
 * module's. */
static void start_point(const double *seed, unsigned long long *state, int k, double *q)
{
    for (int j = 0; j < DOF; ++j) {
        const double lo = limited[j] ? lower[j] : -PI, hi = limited[j] ? upper[j] : PI;
        if (k == 0) {
            q[j] = seed ? seed[j] : 0.5 * (lo + hi);
            continue;
        }
        *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
        q[j] = lo + (hi - lo) * ((double)(*state >> 11) / 9007199254740992.0);
    }
}
