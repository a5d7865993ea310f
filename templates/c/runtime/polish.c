/* The polish: Gauss-Newton on the exact fk, for candidates above the polish level. */
#include "robot_stand_in.h" /* the robot's part of a solver, for the unit test: not copied */

/* ---- runtime ---- */

/* Zeroes the Jacobian's columns of the joints in the mask `held`: the step leaves them be. */
static void hold_columns(double J[ROWS][DOF], unsigned held)
{
    for (int row = 0; row < ROWS; ++row)
        for (int k = 0; k < DOF; ++k)
            if (held >> k & 1u) J[row][k] = 0.0;
}

/* The larger of the two residuals in units of their acceptance levels; NaN when either is NaN (fmax
 * would drop it), so that a NaN candidate fails every comparison. */
static double badness(double position, double rotation)
{
    const double a = position / ACCEPT_POSITION, b = rotation / ACCEPT_ROTATION;
    return (a > b || a != a) ? a : b;
}

/* The residual as a fraction: position over the length scale, rotation in radians. */
static double relative(double position, double rotation)
{
    return badness(position, rotation) * ACCEPT_ROTATION;
}

/* |e|^2 of q's task error, with the fk entries into f and the error into e. */
static double merit_of(const double *q, const double *in, double *f, double *e)
{
    double total = 0.0;
    fk_flat(q, f);
    task_error(f, in, e);
    for (int k = 0; k < ROWS; ++k) total += e[k] * e[k];
    return total;
}

/* At most `steps` Gauss-Newton steps on the exact fk, each with a backtracking line search on |e|^2
 * (halving the step up to six times), damped Levenberg-Marquardt style when that fails; q, position
 * and rotation become the best seen. Next to a singularity the full step overshoots along the nearly
 * null direction and a fraction of it follows the narrow valley of the residual; where no fraction
 * lowers |e|^2, a look-ahead (one more Gauss-Newton step from the full one, judged as a pair) crosses
 * a curved valley (a fold), and else the damping grows by 1000 (towards steepest descent). The joints
 * in the mask `held` keep their values (a redundant arm's free joints, FREE_MASK, wherever a solution
 * at their values is polished). */
static void polish(double *q, const double *in, double *position, double *rotation, int steps, unsigned held)
{
    double x[DOF], dq[DOF], trial[DOF], f[FK], ft[FK], J[ROWS][DOF], e[ROWS], et[ROWS];
    double damping = 1e-12, merit = 0.0, candidate = 0.0, p, r;
    if (!(relative(*position, *rotation) <= POLISH_CAP)) return;
    for (int k = 0; k < DOF; ++k) x[k] = q[k];
    fk_jacobian(x, in, f, J);
    task_error(f, in, e);
    for (int k = 0; k < ROWS; ++k) merit += e[k] * e[k];
    for (int step = 0; step < steps; ++step) {
        double t = 1.0;
        int improved = 0;
        hold_columns(J, held);
        least_squares_step(J, e, damping, dq);
        for (int halving = 0; halving < 7 && !improved; ++halving, t *= 0.5) {
            for (int k = 0; k < DOF; ++k) trial[k] = x[k] + t * dq[k];
            candidate = merit_of(trial, in, ft, et);
            improved = candidate < merit;
        }
        if (!improved) { /* the look-ahead pair */
            double f2[FK], J2[ROWS][DOF], e2[ROWS], dq2[DOF];
            for (int k = 0; k < DOF; ++k) trial[k] = x[k] + dq[k];
            fk_jacobian(trial, in, f2, J2);
            hold_columns(J2, held);
            task_error(f2, in, e2);
            least_squares_step(J2, e2, 1e-12, dq2);
            for (int k = 0; k < DOF; ++k) trial[k] += dq2[k];
            candidate = merit_of(trial, in, ft, et);
            improved = candidate < merit;
        }
        if (!improved) {
            damping *= 1e3;
            if (damping > 1e3) break;
            continue;
        }
        for (int k = 0; k < DOF; ++k) x[k] = trial[k];
        for (int k = 0; k < ROWS; ++k) e[k] = et[k];
        merit = candidate;
        damping = fmax(damping * 1e-3, 1e-12);
        residual(ft, in, &p, &r);
        if (badness(p, r) < badness(*position, *rotation)) {
            for (int k = 0; k < DOF; ++k) q[k] = x[k];
            *position = p;
            *rotation = r;
        }
        if (p <= POLISH_POSITION && r <= POLISH_ROTATION) break;
        fk_jacobian(x, in, f, J);
    }
}
